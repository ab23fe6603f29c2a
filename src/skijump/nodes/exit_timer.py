"""End the process with a given exit code after a delay, from a thread that needs no GIL.

A node's ROS teardown (:func:`skijump.nodes.runtime._teardown`) can block inside a call that holds
the GIL (``Node.destroy_node`` was seen to hang so, about one run in ten of a test on a busy
machine): then no Python thread runs, neither a ``threading.Timer`` nor a signal handler, and the
process would hang with its work done. :func:`exit_later` arms a POSIX timer whose expiry runs the
C library's ``_exit(code)`` in a thread of the C library's own (``timer_create`` with
``SIGEV_THREAD``: the timer's value is the function's argument), so the process ends with the
node's own exit code whatever Python is doing.

Linux (glibc) only; elsewhere :func:`exit_later` returns False and the caller falls back to
``faulthandler`` (which exits with code 1).
"""

from __future__ import annotations

import ctypes
import ctypes.util

CLOCK_MONOTONIC = 1  # <time.h>
SIGEV_THREAD = 2  # <signal.h>: deliver by calling sigev_notify_function in a new thread

_armed: list[ctypes.c_void_p] = []  # the timers armed (kept for the life of the process)


class _SigEvent(ctypes.Structure):
    """``struct sigevent`` (64 bytes on Linux): the value, the signal, the kind of notification,
    and for SIGEV_THREAD the function and its thread attributes (the rest of a 48-byte union)."""

    _fields_ = [
        ("sigev_value", ctypes.c_void_p),  # union sigval: the int code, passed to the function
        ("sigev_signo", ctypes.c_int),
        ("sigev_notify", ctypes.c_int),
        ("sigev_notify_function", ctypes.c_void_p),
        ("sigev_notify_attributes", ctypes.c_void_p),
        ("_pad", ctypes.c_int * 8),
    ]


class _TimeSpec(ctypes.Structure):
    _fields_ = [("tv_sec", ctypes.c_long), ("tv_nsec", ctypes.c_long)]


class _ITimerSpec(ctypes.Structure):
    _fields_ = [("it_interval", _TimeSpec), ("it_value", _TimeSpec)]


def exit_later(seconds: float, code: int) -> bool:
    """Arm a one-shot timer that calls ``_exit(code)`` ``seconds`` from now (wall time, monotonic
    clock); True if armed. It cannot be disarmed: call it when the process is to end anyway."""
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or None, use_errno=True)
        exit_fn = ctypes.cast(libc._exit, ctypes.c_void_p)
        event = _SigEvent(sigev_value=code, sigev_notify=SIGEV_THREAD, sigev_notify_function=exit_fn)
        timer = ctypes.c_void_p()
        if libc.timer_create(CLOCK_MONOTONIC, ctypes.byref(event), ctypes.byref(timer)) != 0:
            return False
        whole = int(seconds)
        spec = _ITimerSpec(it_value=_TimeSpec(whole, int((seconds - whole) * 1e9)))
        if libc.timer_settime(timer, 0, ctypes.byref(spec), None) != 0:
            return False
    except (OSError, AttributeError):  # no C library by that name, or no timer_create in it
        return False
    _armed.append(timer)
    return True
