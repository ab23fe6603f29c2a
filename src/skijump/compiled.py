"""The compiled per-step core: numba ``njit`` with an on-disk cache the project owns.

Every hot function of the models (the aircraft's right-hand side and RK4 loop, the gear, aero and
deck-contact formulas, the carrier-motion synthesis, the airwake and the LSO predictor) is written
once, in the numba subset of Python, and decorated with :func:`kernel`. There is no Python twin:
the Python classes of the models call the same compiled functions.

Cache: compiled machine code is kept in ``$SKIJUMP_NUMBA_CACHE`` (default ``<repository>/.cache/numba``,
created on first use; ``setup/bootstrap.sh`` fills it), so a CLI call loads it instead of compiling
again (numba checks each entry against its source file's time stamp). ``NUMBA_DISABLE_JIT=1``
runs the same functions as plain Python (for debugging; ~100x slower).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar, cast

_ROOT = Path(__file__).resolve().parents[2]


def cache_dir() -> Path:
    """Directory of the compiled-code cache."""
    return Path(os.environ.get("SKIJUMP_NUMBA_CACHE", _ROOT / ".cache" / "numba"))


os.environ.setdefault("NUMBA_CACHE_DIR", str(cache_dir()))

import numba  # noqa: E402  (after NUMBA_CACHE_DIR: numba reads it on import)

F = TypeVar("F", bound=Callable[..., Any])


def kernel(fn: F) -> F:
    """Compile ``fn`` in nopython mode, cached on disk, IEEE semantics (no fastmath: results equal
    the reference arithmetic, so the distributed and in-process runs stay byte-identical).
    ``error_model="numpy"``: a float division by zero gives inf or nan instead of raising (no
    zero test before every division; no kernel divides by zero on purpose), the same bits otherwise."""
    return cast(F, numba.njit(cache=True, fastmath=False, nogil=True, error_model="numpy")(fn))


def specialization(fn: F, *args: Any) -> F:
    """The compiled code of kernel ``fn`` for the types of ``args`` (compiled or loaded from the
    cache now), callable without the dispatcher's type resolution of every call (~4 us for a named
    tuple argument). Call it only with arguments of those types (the model's own arrays); ``fn``
    itself when compilation is disabled (``NUMBA_DISABLE_JIT=1``)."""
    if not is_compiled(fn):
        return fn
    disp = cast(Any, fn)
    return cast(F, disp.compile(tuple(disp.typeof_pyval(a) for a in args)))


def is_compiled(fn: Any) -> bool:
    """True when ``fn`` is a numba dispatcher (the compiled path is in use)."""
    return isinstance(fn, numba.core.registry.CPUDispatcher)
