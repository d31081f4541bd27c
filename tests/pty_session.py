"""A command run on a real pseudo-terminal: what an operator at a terminal sees and types."""

from __future__ import annotations

import os
import pty
import re
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
_ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]|\x1b[()][A-Z0-9]|\r")


class PtySession:
    """`python -m democollect.cli ARGS` with stdin, stdout and stderr on one pty."""

    def __init__(self, args: list[str], cwd: Path, columns: int = 120) -> None:
        master, slave = pty.openpty()
        import fcntl
        import struct
        import termios

        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 40, columns, 0, 0))
        env = {**os.environ, "PYTHONPATH": str(ROOT), "HF_HUB_OFFLINE": "1", "TERM": "xterm-256color",
               "COLUMNS": str(columns)}
        env.pop("NO_COLOR", None)
        self.proc = subprocess.Popen([sys.executable, "-m", "democollect.cli", *args], cwd=cwd, env=env,
                                     stdin=slave, stdout=slave, stderr=slave, start_new_session=True)
        os.close(slave)
        self.master = master
        self.raw = b""

    @property
    def text(self) -> str:
        """Everything printed so far, without terminal control sequences."""
        return _ANSI.sub("", self.raw.decode(errors="replace"))

    def read(self, timeout: float = 0.1) -> None:
        while True:
            ready, _, _ = select.select([self.master], [], [], timeout)
            if not ready:
                return
            try:
                chunk = os.read(self.master, 65536)
            except OSError:  # the child closed the pty
                return
            if not chunk:
                return
            self.raw += chunk
            timeout = 0.0

    def expect(self, pattern: str, timeout: float = 120.0) -> None:
        """Wait until `pattern` (a regex) is on the screen; AssertionError with the screen if not."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self.read(0.2)
            if re.search(pattern, self.text):
                return
            if self.proc.poll() is not None:
                self.read(0.2)
                break
        if re.search(pattern, self.text):
            return
        raise AssertionError(f"{pattern!r} not seen; the screen so far:\n{self.text[-4000:]}")

    def send(self, keys: str) -> None:
        os.write(self.master, keys.encode())

    def ctrl_c(self) -> None:
        """Ctrl-C as a terminal sends it: SIGINT to the whole foreground process group."""
        os.killpg(self.proc.pid, signal.SIGINT)

    def wait(self, timeout: float = 60.0) -> int:
        end = time.monotonic() + timeout
        while self.proc.poll() is None and time.monotonic() < end:
            self.read(0.2)
        if self.proc.poll() is None:
            self.proc.kill()
            raise AssertionError(f"still running after {timeout} s; the screen:\n{self.text[-4000:]}")
        self.read(0.2)
        time.sleep(0.3)  # a child's last words
        self.read(0.2)
        return self.proc.returncode

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        os.close(self.master)
