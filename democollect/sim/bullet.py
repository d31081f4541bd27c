"""A pybullet physics client bound to one simulation, without pybullet_utils' overhead.

`pybullet_utils.BulletClient` wraps every call in `functools.partial` (slow in a loop
run thousands of times a second) and connects with an options string, which makes
pybullet print `argv[0]=` to stdout; that would corrupt `--json` output. This client
binds `physicsClientId` once per function name and keeps stdout clean. The import's
"pybullet build time" banner (on stderr, once per process) is silenced too.
"""

from __future__ import annotations

import functools
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any


@contextmanager
def _quiet_stdout(fd: int = 1) -> Iterator[None]:
    """Send C-level writes to `fd` (1: stdout) to /dev/null for the duration (pybullet prints from C)."""
    stream = sys.stdout if fd == 1 else sys.stderr
    try:
        stream.flush()
        saved = os.dup(fd)
    except (OSError, ValueError, AttributeError):  # no real fd (embedded interpreters): nothing to guard
        yield
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)


with _quiet_stdout(1), _quiet_stdout(2):  # an import error still raises, with its message
    import pybullet
    import pybullet_data

DATA_PATH = pybullet_data.getDataPath()


class BulletClient:
    """One headless (DIRECT) pybullet simulation; `client.f(...)` calls `pybullet.f(..., physicsClientId=id)`."""

    def __init__(self) -> None:
        with _quiet_stdout():
            self.id: int = pybullet.connect(pybullet.DIRECT)
        if self.id < 0:
            raise RuntimeError("pybullet could not start a DIRECT physics client")
        pybullet.setAdditionalSearchPath(DATA_PATH, physicsClientId=self.id)

    def __getattr__(self, name: str) -> Any:
        attr = getattr(pybullet, name)
        if not callable(attr):
            return attr  # a constant such as POSITION_CONTROL
        if self.id < 0:
            raise RuntimeError("the pybullet client is closed")
        fn = functools.partial(attr, physicsClientId=self.id)
        self.__dict__[name] = fn  # later lookups skip __getattr__
        return fn

    @property
    def connected(self) -> bool:
        """True until `disconnect` is called."""
        return self.id >= 0 and pybullet.isConnected(physicsClientId=self.id)

    def disconnect(self) -> None:
        """Close the simulation; safe to call twice."""
        if self.id >= 0:
            try:
                pybullet.disconnect(physicsClientId=self.id)
            except pybullet.error:
                pass
            self.id = -1
            # drop the bound functions so a call after close fails clearly
            for k in [k for k, v in self.__dict__.items() if isinstance(v, functools.partial)]:
                del self.__dict__[k]

    def __del__(self) -> None:
        try:
            self.disconnect()
        except Exception:
            pass
