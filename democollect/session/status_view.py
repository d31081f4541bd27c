"""The live status view of a recording session, and the terminal's control keys.

On a terminal: a panel redrawn a few times a second (rich) and single-key controls read
in cbreak mode. Otherwise (a pipe, CI, a log file): plain log lines, with a status line
every few seconds. Part of the CLI layer: it is the only printing piece besides cli.py.
"""

from __future__ import annotations

import os
import select
import sys
import threading
import time
from typing import Any

KEYS = {"s": "start_stop", " ": "start_stop", "y": "success", "n": "failure", "d": "discard", "p": "pause", "q": "quit"}
KEY_HELP = "[s] start/stop  [y] success  [n] failure  [d] discard & re-record  [p] pause  [q] quit"


class StatusView:
    """Shows the session's status; forwards keys to the episode manager."""

    def __init__(self, enabled: bool = True, interactive: bool = True, log_every_s: float = 5.0) -> None:
        self.enabled = enabled
        self.tty = enabled and sys.stdout.isatty()
        self.interactive = interactive and self.tty and sys.stdin.isatty()
        self.log_every_s = log_every_s
        self._live = None
        self._last_draw = 0.0
        self._last_log = 0.0
        self._manager = None
        self._stop = threading.Event()
        self._keys_thread: threading.Thread | None = None
        self._listening: list[str] = []
        self._status: dict | None = None

    @property
    def listening_lines(self) -> list[str]:
        """The `listening` rows shown now."""
        return list(self._listening)

    def listening(self, lines: list[str]) -> None:
        """Where the station listens (one line per address): the panel's `listening` row.

        The one place the waiting screen says where to point the headset."""
        self._listening = list(lines)
        if self._status is not None:
            self.update(self._status, force=True)

    def __enter__(self) -> "StatusView":
        if self.tty:
            from rich.live import Live

            self._live = Live(auto_refresh=False, transient=False)
            self._live.__enter__()
        return self

    def __exit__(self, *exc: Any) -> None:
        self._stop.set()
        if self._keys_thread is not None:
            self._keys_thread.join(timeout=1.0)  # puts the terminal mode back before the last draw
        if self._live is not None:
            if self._status is not None:  # the final state, drawn once as the panel that stays
                self._live.update(_panel(self._status, self.interactive, self._listening), refresh=False)
            self._live.__exit__(None, None, None)

    def attach(self, manager: Any) -> None:
        """Start reading control keys for this manager (terminal only)."""
        self._manager = manager
        if self.interactive:
            self._keys_thread = threading.Thread(target=self._read_keys, name="keys", daemon=True)
            self._keys_thread.start()

    def event(self, message: str) -> None:
        """A line that stays (episode started, labelled, errors)."""
        if not self.enabled:
            return
        stamp = time.strftime("%H:%M:%S")
        if self._live is not None:
            self._live.console.print(f"[dim]{stamp}[/dim] {message}")
        else:
            print(f"{stamp} {message}", flush=True)

    def update(self, status: dict, force: bool = False) -> None:
        """The latest status snapshot (called often; drawn at most ~4 times a second)."""
        if not self.enabled:
            return
        self._status = status
        now = time.monotonic()
        if self._live is not None:
            if force or now - self._last_draw >= 0.25:
                self._last_draw = now
                self._live.update(_panel(status, self.interactive, self._listening), refresh=True)
        elif now - self._last_log >= self.log_every_s:
            self._last_log = now
            print(time.strftime("%H:%M:%S") + " " + _line(status), flush=True)

    def _read_keys(self) -> None:
        import termios
        import tty

        fd = sys.stdin.fileno()
        old = termios.tcgetattr(fd)
        try:
            tty.setcbreak(fd)
            while not self._stop.is_set():
                ready, _, _ = select.select([fd], [], [], 0.2)
                if not ready:
                    continue
                key = os.read(fd, 1).decode(errors="ignore").lower()
                command = KEYS.get(key)
                if command and self._manager is not None:
                    self._manager.submit(command)
        finally:
            termios.tcsetattr(fd, termios.TCSADRAIN, old)


def _episode_text(s: dict) -> str:
    return f"{s.get('episode', 0)}"  # the file's number: it continues across sessions


def _kept_text(s: dict) -> str:
    n = s.get("episodes")
    kept = f"{s.get('kept', 0)} of {n}" if n else f"{s.get('kept', 0)}"
    return kept + (f" ({s['empty']} empty, not counted)" if s.get("empty") else "")


def _line(s: dict) -> str:
    return (
        f"{s.get('task')} episode {_episode_text(s)} [{s.get('state')}] {s.get('elapsed_s', 0):.1f} s, "
        f"loop {s.get('loop_hz', 0):.0f} Hz, link {s.get('link')}{' (paused)' if s.get('paused') else ''}"
        f"{' ' + str(s.get('protocol')) if s.get('protocol') else ''}"
        f"{' [' + str(s['security']).split(' (code ')[0] + ']' if s.get('security') else ''}, "  # no code in logs
        f"wall hits {s.get('wall_hits', 0)}, objects {s.get('objects', 0)}{_scene_text(s)}, kept {_kept_text(s)}"
    )


def _scene_text(s: dict) -> str:
    """How stale the headset's scene is, once the scene outgrows an update (else nothing)."""
    sc = s.get("scene")
    if not sc or not s.get("objects") or (sc["refreshed"] >= 1.0 and not sc.get("creates_waiting")):
        return ""
    oldest = sc["age_ms_max"]
    text = (f" (scene {100 * sc['refreshed']:.0f}% refreshed an update, pose age p99 {sc['age_ms_p99']:.0f} ms, "
            f"oldest {'never sent' if oldest == float('inf') else f'{oldest:.0f} ms'}")
    return text + (f", {sc['creates_waiting']} to create)" if sc.get("creates_waiting") else ")")


def _panel(s: dict, interactive: bool, listening: list[str] = ()):
    from rich.markup import escape
    from rich.panel import Panel
    from rich.table import Table

    t = Table.grid(padding=(0, 2))
    t.add_column(style="bold")
    t.add_column()
    for i, line in enumerate(listening):
        t.add_row("listening" if i == 0 else "", escape(line))
    t.add_row("episode", escape(f"{_episode_text(s)}  [{s.get('state')}]"))
    t.add_row("elapsed", f"{s.get('elapsed_s', 0):.1f} s")
    t.add_row("loop rate", f"{s.get('loop_hz', 0):.1f} Hz")
    link = str(s.get("link")) + (f" ({s.get('peer')})" if s.get("peer") else "") + ("  PAUSED" if s.get("paused") else "")
    link += f"  protocol {s.get('protocol')}" if s.get("protocol") else ""
    t.add_row("link", escape(link))
    if s.get("security"):
        t.add_row("security", escape(str(s["security"])))
    t.add_row("wall hits", str(s.get("wall_hits", 0)))
    t.add_row("objects", str(s.get("objects", 0)) + escape(_scene_text(s)))
    t.add_row("kept", escape(_kept_text(s)))
    if s.get("next"):
        t.add_row("next", escape(str(s["next"])))
    t.add_row("keys", escape(KEY_HELP if interactive else "(keys need a terminal on stdin)"))
    return Panel(t, title=f"democollect record {s.get('task')}", expand=False)
