"""Every message of a real recording validates against the JSON Schema embedded in its own file.

An episode is recorded through the real station: loopback UDP, the scripted headset of
tests/loop_harness.py and the pybullet sim (stack_blocks, so the camera channels are in it
too) with vision objects (so /objects/detections is in it). The hand pushes through a wall in reject mode and again in clamp mode, goes silent,
and pauses, so the file holds blocked, clamped, held and re-engaged safety decisions.
"""

from __future__ import annotations

import json
import math
import time
from collections import Counter
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from mcap.reader import make_reader

from democollect import streams
from democollect.episodes import channels as ch
from democollect.episodes.mcap_tap import McapTap
from democollect.episodes.recorder import Recorder
from democollect.geometry import Pose, quat_from_euler
from democollect.recipes import load_recipe
from democollect.safety import OUTCOMES, STATES, SafetyFilter
from tests.loop_harness import Driver, engage, offset, station_and_driver

WALL_X = 0.85  # stack_blocks' x max
SPEED = 0.4  # m/s of the hand's push
ALWAYS = [
    ch.HEADSET_GOAL, ch.ROBOT_COMMAND, ch.ROBOT_STATE, ch.OBJECT_STATES, ch.OBJECT_LIFECYCLE,
    ch.SAFETY_DECISION, ch.LINK_EVENT, ch.LINK_STATS, ch.EPISODE_EVENT, ch.TF, ch.SCENE,
]


def invalid_messages(path: Path) -> tuple[list[str], Counter, dict[str, list[dict]]]:
    """Validate every message of an MCAP file against its channel's embedded Schema record; a packed
    /objects/state in CBOR (no schema record: self-describing) against its topic's schema, as JSON.

    Returns (one line per invalid message: topic, index on the topic, the error),
    messages per topic, and the decoded messages of /safety/decision.
    """
    validators: dict[int, jsonschema.protocols.Validator] = {}
    problems: list[str] = []
    counts: Counter = Counter()
    decisions: dict[str, list[dict]] = {ch.SAFETY_DECISION: []}
    with open(path, "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages():
            topic = channel.topic
            index = counts[topic]
            counts[topic] += 1
            if channel.message_encoding == ch.PACKED_ENCODING and schema is None:
                packed = ch.decode_record(channel.message_encoding, message.data)
                if topic != ch.OBJECT_STATES or not isinstance(packed.get("packed"), bytes):
                    problems.append(f"{topic}[{index}]: CBOR that is not a packed {ch.OBJECT_STATES}")
                    continue
                try:
                    ch.validate_message(topic, packed)  # as JSON: the same contract, `packed` in base64
                except ValueError as e:
                    problems.append(f"{topic}[{index}]: {e}")
                continue
            if schema is None or schema.encoding != "jsonschema" or channel.message_encoding != "json":
                problems.append(f"{topic}[{index}]: no embedded JSON Schema / not JSON")
                continue
            if schema.id not in validators:
                embedded = json.loads(schema.data)
                cls = jsonschema.validators.validator_for(embedded, default=jsonschema.Draft202012Validator)
                cls.check_schema(embedded)
                validators[schema.id] = cls(embedded)
            msg = json.loads(message.data)
            errors = sorted(validators[schema.id].iter_errors(msg), key=lambda e: [str(p) for p in e.absolute_path])
            if errors:
                said = "; ".join(f"{'.'.join(map(str, e.absolute_path)) or '(message)'}: {e.message}" for e in errors)
                problems.append(f"{topic}[{index}] ({schema.name}): {said}")
            if topic == ch.SAFETY_DECISION:
                decisions[topic].append(msg)
    return problems, counts, decisions


def _record(path: Path) -> None:
    """One episode: pushes through x_max (reject, then clamp), a link silence, a pause."""
    recipe = load_recipe("stack_blocks")
    with station_and_driver(recipe, objects="vision") as (station, driver):
        hand = engage(driver)
        start = offset(hand, dz=-0.2)
        driver.run(1.0, lambda t, last: (start.interpolate(hand, max(0.0, 1 - t / 0.8)), 0.06))
        recorder = Recorder(path, {"task": recipe.name, "recipe": recipe.to_yaml(), "start_time_ns": str(time.time_ns())})
        recorder.log(ch.EPISODE_EVENT, streams.episode_event("start", 1), time.time_ns())
        station.begin_recording(McapTap(recorder, recipe, station.rig.cameras))
        counts = station.rig.tracker.tracker.counts  # the tag tracker's, on the detector process's detections
        detected = counts.detections

        span = WALL_X + 0.08 - start.position[0]  # 8 cm beyond the wall: less than the jump threshold
        out_s = span / SPEED

        def push(t: float, last) -> tuple[Pose, float]:
            return offset(start, dx=span * (t / out_s if t < out_s else max(0.0, 2 - t / out_s))), 0.06

        assert station.safety.mode == "reject"
        driver.run(2 * out_s + 0.3, push)  # rejected_wall: blocked at the wall
        station.safety.mode = "clamp"  # the same filter, now clamping (read per goal)
        driver.run(2 * out_s + 0.3, push)  # clamped: stopped at the wall, sliding
        # each of these on until the loop has done it, however slowly a loaded machine gets there
        driver.run_until(lambda: station.safety.state == "link_lost", min_s=0.5)  # silence beyond link_timeout: held_link_lost
        _follow_hand(driver, 0.4, lambda: station.safety.state == "engaged")  # reengaged
        station.set_paused(True)
        goals = station.stats.goals_received
        _follow_hand(driver, 0.2, lambda: station.stats.goals_received > goals)  # held_paused
        station.set_paused(False)
        _follow_hand(driver, 0.4, lambda: station.safety.state == "engaged")  # unpaused, then reengaged
        _follow_hand(driver, 0.0, lambda: counts.detections > detected)  # the detector's finds are recorded too

        station.end_recording()
        t_ns = time.time_ns()
        recorder.log(ch.EPISODE_EVENT, streams.episode_event("label", 1, "failure", "test"), t_ns)
        recorder.log(ch.EPISODE_EVENT, streams.episode_event("stop", 1, "failure", "test"), t_ns)
        summary = recorder.close({"stop_time_ns": str(t_ns), "label": "failure"})
    assert summary.complete and not summary.failed


def _follow_hand(driver: Driver, seconds: float, done=lambda: True) -> None:  # noqa: ANN001
    driver.run_until(done, lambda t, last: (last.hand_pose, last.gripper_width) if last else None, min_s=seconds)


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("schemas") / "episode.mcap"
    _record(path)
    return path


def test_every_message_of_a_recording_validates_against_its_embedded_schema(recording: Path) -> None:
    problems, counts, decisions = invalid_messages(recording)
    cam = load_recipe("stack_blocks").cameras[0].name
    for topic in [*ALWAYS, ch.OBJECT_DETECTIONS, ch.camera_image_topic(cam), ch.camera_calibration_topic(cam)]:
        assert counts[topic] > 0, f"no {topic} in the recording"
    assert counts[ch.camera_image_topic("tags")] == 0  # a detection-only camera (record: false) is not recorded
    shown = "\n".join(problems[:20])
    assert not problems, f"{len(problems)} of {sum(counts.values())} messages do not validate:\n{shown}"

    outcomes = Counter(d["outcome"] for d in decisions[ch.SAFETY_DECISION])
    assert outcomes["rejected_wall"] > 0 and outcomes["clamped"] > 0, outcomes  # blocked and clamped
    assert {"held_link_lost", "held_paused", "unpaused", "reengaged"} <= set(outcomes), outcomes


def test_decisions_write_every_field_of_the_schema(recording: Path) -> None:
    _problems, _counts, decisions = invalid_messages(recording)
    fields = set(ch.load_schema("democollect.SafetyDecision")["properties"])
    hits = 0
    for d in decisions[ch.SAFETY_DECISION]:
        assert set(d) == fields
        for key in ("goal_pose", "command_pose", "target_pose"):
            assert len(d[key]["position"]) == 3 and len(d[key]["orientation"]) == 4
        if d["violated_walls"]:
            hits += 1
            assert len(d["vertex_indices"]) == len(d["violating_vertices"]) > 0
    assert hits > 0


def test_decisions_not_made_over_the_link_validate_too() -> None:
    """A reset outside the walls and a non-finite goal: the filter's rarer records."""
    schema = ch.load_schema("democollect.SafetyDecision")
    assert schema["properties"]["outcome"]["enum"] == list(OUTCOMES)
    assert schema["properties"]["state"]["enum"] == list(STATES)
    recipe = load_recipe("stack_blocks")
    f = SafetyFilter(recipe.workspace, recipe.safety, recipe.robot.gripper_max_width)
    down = quat_from_euler(math.pi, 0.0, 0.0)
    outside = f.reset(Pose([0.95, 0.0, 0.3], down), 0.04, 0.0)
    assert outside.outcome == "reset" and outside.violated_walls
    invalid = f.on_goal(Pose([math.nan, 0.0, 0.3], down), math.inf, 0.01, 1)
    assert invalid.outcome == "rejected_invalid"
    for d in (outside, invalid):
        ch.validate_message(ch.SAFETY_DECISION, d.to_dict())
    assert invalid.to_dict()["goal_pose"] is None and invalid.to_dict()["goal_width"] is None


def test_the_check_reports_a_message_that_does_not_validate(tmp_path: Path) -> None:
    path = tmp_path / "bad.mcap"
    rec = Recorder(path, {"task": "t"})
    good = {"t_s": 0.0, "seq": 0, "outcome": "accepted", "reason": "", "goal_pose": None, "goal_width": 0.04,
            "command_pose": None, "command_width": 0.04, "violating_vertices": [], "violated_walls": [],
            "state": "engaged", "target_pose": None, "target_width": 0.04, "vertex_indices": []}
    rec.log(ch.SAFETY_DECISION, good, 1)
    rec.log(ch.SAFETY_DECISION, good | {"command_pose": np.zeros(7)}, 2)  # the old 7-list pose
    rec.close()
    problems, counts, _ = invalid_messages(path)
    assert counts[ch.SAFETY_DECISION] == 2
    assert len(problems) == 1 and problems[0].startswith("/safety/decision[1]") and "command_pose" in problems[0]
