"""`record --dataset`: episodes appended to a LeRobot dataset by a child process, as they are labelled.

Writing an episode (resampling, video encoding) takes seconds of CPU; in the station's
process it would stall the teleop loop. The child takes the kept episodes' files in
order and appends each with `append.append_episode` (LeRobot's resume, then finalize),
so the dataset on disk is complete after every episode. Ctrl-C is the parent's: the
child ignores it and finishes the episodes it was given before the command exits.
"""

from __future__ import annotations

import importlib.util
import multiprocessing as mp
import queue
import signal
import threading
from pathlib import Path

from democollect.export.append import INFO, AppendResult, default_repo_id
from democollect.export.lerobot_export import LEROBOT_MISSING, ExportError


def _worker(root: str, repo_id: str, jobs, results) -> None:  # noqa: ANN001 - multiprocessing queues
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    from democollect.export.append import append_episode

    while True:
        path = jobs.get()
        if path is None:
            break
        try:
            results.put(append_episode(Path(path), Path(root), repo_id))
        except ExportError as e:
            results.put(AppendResult(path, None, reason=str(e)))
        except Exception as e:  # noqa: BLE001 - reported, the session goes on
            results.put(AppendResult(path, None, reason=f"{type(e).__name__}: {e}"))


class DatasetAppender:
    """A child process appending recordings to the LeRobot dataset at `root`."""

    def __init__(self, root: Path, repo_id: str | None = None) -> None:
        self.root = Path(root).resolve()
        self.repo_id = repo_id or default_repo_id(self.root)
        if importlib.util.find_spec("lerobot") is None:
            raise ExportError(LEROBOT_MISSING)
        if self.root.exists() and not (self.root / INFO).is_file() and any(self.root.iterdir()):
            raise ExportError(f"{self.root} is not empty and holds no LeRobot dataset ({INFO} is missing)")
        ctx = mp.get_context("spawn")
        self._jobs = ctx.Queue()
        self._results = ctx.Queue()
        self.submitted = 0
        self.done: list[AppendResult] = []
        self._proc = ctx.Process(target=_worker, args=(str(self.root), self.repo_id, self._jobs, self._results),
                                 name="dataset-append")
        main = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
        try:
            self._proc.start()  # inherits SIGINT ignored: no traceback of its own on Ctrl-C
        finally:
            if main:
                signal.signal(signal.SIGINT, previous)

    def submit(self, path: Path) -> None:
        """Append this recording (in the order submitted)."""
        self.submitted += 1
        self._jobs.put(str(path))

    def poll(self) -> list[AppendResult]:
        """Results that arrived since the last call (never waits)."""
        out = []
        while True:
            try:
                out.append(self._results.get_nowait())
            except queue.Empty:
                break
        self.done.extend(out)
        return out

    def close(self) -> list[AppendResult]:
        """Wait until every submitted recording is handled; the results not yet polled."""
        self._jobs.put(None)
        out = []
        while len(self.done) + len(out) < self.submitted:
            try:
                out.append(self._results.get(timeout=1.0))
            except queue.Empty:
                if not self._proc.is_alive():
                    break
        self._proc.join()
        self.done.extend(out)
        return out
