"""A call run in a forked child process, on the other core, while the caller goes on.

The child inherits the caller's memory (fork: nothing is copied or pickled on the way in), runs the
call, sends its result or its error back on a pipe (pickled) and exits without clean-up. The caller
takes the result with :meth:`Forked.wait`, which raises the child's ``OSError`` as it was (a full
disk keeps its errno and file name) and any other failure as :class:`ChildFailed` naming it. Used by
the in-process run (its bag written beside the analysis) and by the figures (half of them drawn in
the child).
"""

from __future__ import annotations

import os
import pickle
from collections.abc import Callable
from typing import Any

from skijump.errors import SkijumpError


class ChildFailed(SkijumpError):
    """The child's call raised (the message names the exception), or the child ended without a report."""


class Forked:
    """``call`` run in a forked child from construction on; :meth:`wait` for its result."""

    def __init__(self, call: Callable[[], Any]) -> None:
        read_fd, write_fd = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: run the call, report on the pipe, exit without clean-up
            os.close(read_fd)
            code = 0
            try:
                report: tuple[Any, ...] = ("result", call())
            except BaseException as exc:  # an OSError with its errno as it was; anything else named
                code = 1
                if isinstance(exc, OSError) and exc.errno is not None:
                    report = ("oserror", exc.errno, exc.strerror, exc.filename)
                else:
                    report = ("failed", f"{type(exc).__name__}: {exc}")
            try:
                with os.fdopen(write_fd, "wb") as pipe:
                    pickle.dump(report, pipe)
            finally:
                os._exit(code)
        os.close(write_fd)
        self._pid, self._fd = pid, read_fd
        self._report: tuple[Any, ...] | None = None

    def wait(self) -> Any:
        """The call's result once the child has ended (at once when already waited for); the
        child's OSError, or ChildFailed for any other failure."""
        if self._report is None:
            with os.fdopen(self._fd, "rb") as pipe:
                data = pipe.read()
            _, status = os.waitpid(self._pid, 0)
            self._report = pickle.loads(data) if data else ("failed", f"it ended with status {status} without a report")
        kind, *rest = self._report
        if kind == "oserror":
            errno_, strerror, filename = rest
            raise OSError(errno_, strerror, filename)
        if kind == "failed":
            raise ChildFailed(rest[0])
        return rest[0]
