"""Shared fixtures: episodes recorded once per test session through the real station."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("HF_DATASETS_OFFLINE", "1")


@pytest.fixture(scope="session")
def stack_blocks_recordings(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    """Three stack_blocks episodes recorded with the simulated headset over UDP (with camera)."""
    from democollect.recipes import load_recipe
    from democollect.session import run_record

    out = tmp_path_factory.mktemp("recordings")
    summary = run_record(load_recipe("stack_blocks"), headset="sim", operator="scripted", seed=0, episodes=3, out_dir=out)
    assert summary.error is None, summary.error
    paths = [e.path for e in summary.kept]
    assert len(paths) == 3 and all(p is not None and p.exists() for p in paths)
    return paths  # type: ignore[return-value]
