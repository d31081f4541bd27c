"""`democollect bench record`: recorder throughput, and the loop's rate with recording on vs off.

The loop half runs the station of stack_blocks (sim Panda, two blocks, two targets, the
recipe's camera rendered aside) against a simulated headset process at the recipe's rate,
and switches recording on and off in alternating segments of one run, so the machine's
slow drifts fall on both sides equally. The ratio compares the station's update rates.
"""

from __future__ import annotations

import multiprocessing as mp
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from democollect.bench.latency_bench import headset_process, pairing_code, rate_figures
from democollect.bench.record_bench import bench_recorder
from democollect.episodes.mcap_tap import McapTap
from democollect.episodes.recorder import Recorder
from democollect.link.messages import EpisodeState, EpisodeStatus
from democollect.recipes import load_recipe


def bench_record(seconds: float = 5.0, segments: int = 6, task: str = "stack_blocks") -> dict[str, Any]:
    """messages_per_s of the recorder alone; rate_ratio_on_off of the loop (segments of `seconds`)."""
    recorder_figures = bench_recorder(seconds=seconds)
    recipe = load_recipe(task)
    from democollect.session import open_station

    import sys

    sys.setswitchinterval(0.0005)
    ctx = mp.get_context("spawn")
    results = ctx.Queue()
    rates: dict[bool, list[float]] = {True: [], False: []}
    lows: dict[bool, list[float]] = {True: [], False: []}
    written = 0
    with tempfile.TemporaryDirectory() as tmp, open_station(recipe, seed=0, host="127.0.0.1", port=0) as station:
        station.publish_episode(EpisodeStatus(state=EpisodeState.RECORDING, index=1))
        total = seconds * segments + 3.0
        proc = ctx.Process(
            target=headset_process,
            args=(recipe.to_yaml(), station.transport.address[1], recipe.rates.headset_hz, total, False, results,
                  pairing_code(station)),
            daemon=True,
        )
        proc.start()
        # warm up until goals flow
        end = time.monotonic() + 30.0
        while station.stats.goals_received < 90 and time.monotonic() < end:
            station.step(time.monotonic() + 0.05)
        for i in range(segments):
            on = i % 2 == 1
            recorder = Recorder(Path(tmp) / f"segment_{i}.mcap", {"task": recipe.name}) if on else None
            if recorder is not None:
                station.begin_recording(McapTap(recorder, recipe, station.rig.cameras))
            start_ns = time.monotonic_ns()
            seg_end = time.monotonic() + seconds
            while time.monotonic() < seg_end:
                station.step(seg_end)
            station.end_recording()
            if recorder is not None:
                written += recorder.close({"label": "bench"}).written
            times = [t for t in station.stats.update_times_ns if t >= start_ns]
            mean, low = rate_figures(times)
            rates[on].append(mean)
            lows[on].append(low)
        proc.join(timeout=total + 30)
    on_rate, off_rate = float(np.mean(rates[True])), float(np.mean(rates[False]))
    on_low, off_low = float(np.mean(lows[True])), float(np.mean(lows[False]))
    return {
        "messages_per_s": recorder_figures["messages_per_s"],
        "loop_rate_hz_recording": on_rate,
        "loop_rate_hz_not_recording": off_rate,
        "rate_ratio_on_off": on_rate / off_rate if off_rate else 0.0,
        "loop_p1_low_hz_recording": on_low,
        "loop_p1_low_hz_not_recording": off_low,
        "p1_low_ratio_on_off": on_low / off_low if off_low else 0.0,
        "messages_recorded": written,
        "segments": segments,
        "segment_s": seconds,
    }
