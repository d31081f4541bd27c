"""`bench overload` on loopback, small: the paper's test reaches its count without an error, both protocols;
the recording of a scene tracked as one array; the staleness the headset and the status view report."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from democollect.bench.kinematic_scene import KinematicScene
from democollect.bench.overload_bench import bench_overload
from democollect.episodes.channels import OBJECT_STATES, decode_message, encode_message, object_state_entries
from democollect.episodes.reader import read_episode
from democollect.session.status_view import _line
from democollect.streams import object_states
from tests.test_recording_schemas import invalid_messages


@pytest.mark.parametrize("protocol", ["v1", "openvr"])
def test_a_small_overload_run_reaches_its_count_without_an_error(protocol: str) -> None:
    r = bench_overload(protocol=protocol, max_objects=40, spawn_rate=400.0, hold_s=1.0)
    assert r["errors"] == 0 and r["error"] is None and r["max_objects_reached"] == 40
    assert [c["objects"] for c in r["counts"]] == [10, 30, 40]
    last = r["counts"][-1]
    assert last["headset_objects"] == 40  # every block was created on the headset
    assert last["pose_age_ms_p99"] is not None and last["pose_age_ms_p99_near_hand"] is not None
    assert r["goals_applied_ratio"] > 0.9  # goals flow (the figure itself is the benchmark's, not a test's)
    assert "recording" not in r and "recorder_cpu_share" not in last  # not recorded: no recorder figures


def test_the_bandwidth_cap_holds_at_every_count(tmp_path: Path) -> None:
    cap = 400_000.0  # bits/s: a 60-object scene at 90 Hz would need about 2.7 Mbit/s
    r = bench_overload(max_objects=60, spawn_rate=400.0, hold_s=1.5, bandwidth_bits=cap, record_dir=tmp_path)
    assert r["errors"] == 0 and r["max_objects_reached"] == 60
    assert r["under_cap_at_every_count"] and all(c["bytes_per_s"] * 8 <= cap for c in r["counts"])
    assert r["counts"][-1]["refreshed_share"] < 1.0  # the cap made it spread the scene over updates
    rec = r["recording"]
    assert rec["dropped"] == 0 and rec["objects_state_written"] == rec["control_ticks"] > 0
    for c in r["counts"]:  # the writer's own CPU time, at each count: its share of a core and what it could write
        assert 0.0 < c["recorder_cpu_share"] < 1.5 and c["recorder_capacity_ticks_per_s"] > 0
    assert r["recorder_capacity_ticks_per_s_at_max"] == r["counts"][-1]["recorder_capacity_ticks_per_s"]
    problems, counts, _ = invalid_messages(Path(rec["path"]))
    assert problems == [] and counts[OBJECT_STATES] == rec["control_ticks"]
    episode = read_episode(Path(rec["path"]), topics=[OBJECT_STATES])
    _, last = episode.topic(OBJECT_STATES)[-1]
    assert "packed" in last and len(object_state_entries(last)) == 60


def test_packed_object_states_read_back_as_entries() -> None:
    kin = KinematicScene([0.3, -0.3, 0.0], [0.7, 0.3, 0.4])
    kin.spawn(5)
    table = kin.update(0.0)
    msg = decode_message(encode_message(object_states(table)))
    entries = object_state_entries(msg)
    assert [e["key"] for e in entries] == table.keys and all(e["visible"] for e in entries)
    assert np.allclose([e["pose"]["position"] for e in entries], table.rows[:, 0:3], atol=1e-6)
    assert np.allclose([e["angular_velocity"] for e in entries], table.rows[:, 10:13], atol=1e-6)
    with pytest.raises(ValueError):
        object_state_entries({"keys": ["a", "b"], "packed": msg["packed"]})  # 5 rows for 2 keys


def test_the_status_line_says_how_stale_the_scene_is() -> None:
    status = {"task": "t", "objects": 10_000, "scene": {"refreshed": 0.04, "age_ms_p50": 200.0, "age_ms_p99": 410.0,
                                                        "age_ms_max": 900.0, "creates_waiting": 0}}
    line = _line(status)
    assert "objects 10000 (scene 4% refreshed an update, pose age p99 410 ms, oldest 900 ms)" in line
    status["scene"] = {"refreshed": 1.0, "age_ms_p50": 5.0, "age_ms_p99": 9.0, "age_ms_max": 11.0, "creates_waiting": 0}
    assert "scene" not in _line(status)  # the whole scene in every update: nothing to say
