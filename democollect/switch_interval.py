"""The interpreter's thread switch interval, shortened while a thread shares the GIL with the loop.

Python hands the interpreter lock to a waiting thread only every "switch interval" (5 ms by
default), so a busy helper thread (the recorder's writer, the web headset's server, a
simulated headset) can make the station's loop wait that long after each system call.
Whoever runs such a thread holds a shorter interval for its lifetime; the interval in force
is the shortest one held, and Python's own comes back when the last hold is released. One
shared holder, so that holds opened and closed in any order never restore a stale value.
"""

from __future__ import annotations

import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager

_lock = threading.Lock()
_holds: dict[int, float] = {}  # hold token -> the interval it asks for (s)
_original: float | None = None  # the interval before the first hold
_next_token = 0


def hold_switch_interval(seconds: float) -> Callable[[], None]:
    """Hold the switch interval at most `seconds` until the returned release is called
    (calling it again does nothing)."""
    global _original, _next_token
    with _lock:
        if not _holds:
            _original = sys.getswitchinterval()
        token, _next_token = _next_token, _next_token + 1
        _holds[token] = seconds
        _apply()

    def release() -> None:
        with _lock:
            if _holds.pop(token, None) is not None:
                _apply()

    return release


@contextmanager
def short_switch_interval(seconds: float) -> Iterator[None]:
    """`hold_switch_interval` for the duration of a block."""
    release = hold_switch_interval(seconds)
    try:
        yield
    finally:
        release()


def _apply() -> None:
    assert _original is not None
    sys.setswitchinterval(min([_original, *_holds.values()]))
