"""Real-time priority for the station's loop thread (`--realtime`).

The station shares its machine with camera drivers, encoders and policies. On Linux the
loop thread can ask for SCHED_FIFO: it then runs whenever it is ready, ahead of every
normal process, and since the loop blocks in select() between ticks it takes no more CPU
than before. The policy is set with SCHED_RESET_ON_FORK, so threads and processes started
from the loop (recorder writer, renderer, headset child) stay normal. Where the system does
not permit it (not root, no CAP_SYS_NICE, no rtprio limit), a high nice level is tried,
and failing that a clear error says what to change.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Iterator
from contextlib import contextmanager

from democollect.errors import DemocollectError

FIFO_PRIORITY = 50  # of 1..99: above the default of threaded IRQ handlers' users, below the kernel's own
NICE_LEVEL = -15


class RealtimeUnavailable(DemocollectError):
    """The system refused both real-time scheduling and a raised priority."""


@contextmanager
def realtime_priority(priority: int = FIFO_PRIORITY) -> Iterator[str]:
    """Run the calling thread at real-time priority inside the block; yields what was granted.

    Restores the thread's previous scheduling on exit. Raises RealtimeUnavailable when
    nothing could be raised.
    """
    if not hasattr(os, "sched_setscheduler"):
        raise RealtimeUnavailable("--realtime needs Linux scheduling (os.sched_setscheduler is not available here)")
    tid = 0  # the calling thread
    previous_policy, previous_param = os.sched_getscheduler(tid), os.sched_getparam(tid)
    native = threading.get_native_id()
    previous_nice = os.getpriority(os.PRIO_PROCESS, native)
    try:
        os.sched_setscheduler(tid, os.SCHED_FIFO | os.SCHED_RESET_ON_FORK, os.sched_param(priority))
        granted = f"SCHED_FIFO priority {priority}"
        restore = lambda: os.sched_setscheduler(tid, previous_policy, previous_param)  # noqa: E731
    except PermissionError:
        try:
            os.setpriority(os.PRIO_PROCESS, native, NICE_LEVEL)
        except PermissionError:
            raise RealtimeUnavailable(
                "--realtime: the system allows neither SCHED_FIFO nor a raised priority for this user; run as root, "
                "grant CAP_SYS_NICE (setcap cap_sys_nice+ep on the python binary), or set an rtprio limit in "
                "/etc/security/limits.conf"
            ) from None
        granted = f"nice {NICE_LEVEL} (SCHED_FIFO not permitted)"
        restore = lambda: os.setpriority(os.PRIO_PROCESS, native, previous_nice)  # noqa: E731
    try:
        yield granted
    finally:
        try:
            restore()
        except PermissionError:  # lowering back may itself need no privilege; raising did
            pass
