"""The reference headset app drives democollect unchanged: its text protocol over real UDP.

The client (tests/openvr_reference_client.py) is written from the protocol's description,
not from democollect's codec; the station is the real one (auto-detecting the protocol on
its port), the sim Panda, the recorder.
"""

from __future__ import annotations

import math
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from democollect.episodes.channels import HEADSET_GOAL, ROBOT_STATE
from democollect.episodes.reader import read_episode
from democollect.recipes import load_recipe
from democollect.session import run_record
from tests.openvr_reference_client import ReferenceClient, unity_quat_to_robot, unity_to_robot

RECIPE = load_recipe("stack_blocks")
PATH_M = 0.10  # the client moves the goal this far along robot +x (Unity +z)


def _wait(client: ReferenceClient, until, timeout_s: float = 120.0, frame=None):  # type: ignore[no-untyped-def]
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if frame is not None:
            frame()
        client.receive()
        if until():
            return
        time.sleep(1 / 90)
    raise AssertionError("timed out waiting for the station")


def test_a_reference_client_drives_stack_blocks_over_udp(tmp_path: Path) -> None:
    box: dict = {}
    listening, managed = threading.Event(), threading.Event()
    notices: list[str] = []

    def on_listening(address):  # type: ignore[no-untyped-def]
        box["address"] = address
        listening.set()

    def on_manager(m):  # type: ignore[no-untyped-def]
        box["manager"] = m
        managed.set()

    def session() -> None:
        box["summary"] = run_record(RECIPE, headset="udp", host="127.0.0.1", port=0, out_dir=tmp_path,
                                    on_listening=on_listening, on_manager=on_manager, on_event=notices.append)

    thread = threading.Thread(target=session, daemon=True)
    thread.start()
    assert listening.wait(60) and managed.wait(60)
    manager = box["manager"]
    client = ReferenceClient(("127.0.0.1", box["address"][1]))
    try:
        # Until the hand is known: the app's idle goal would be far off; send the station's own idea later.
        hello = ((0.0, 0.3, -0.1), (1.0, 0.0, 0.0, 0.0))
        _wait(client, lambda: client.messages and client.messages[-1].hand is not None,
              frame=lambda: client.send(*hello, "0.02000\t"))
        first = client.messages[0]
        keys = set(RECIPE.object_keys) | {t.key for t in RECIPE.targets}
        created = {k for m in client.messages for k in m.creates}
        assert created == keys  # a _newItem for every object and target
        for k, (typ, size, rgba) in client.inventory.items():
            assert typ == "block" and size == pytest.approx((0.04, 0.04, 0.04))
        hand_pos, hand_rot, width = first.hand
        # the right frame: the reported hand, mapped back with the reference's formulas, is the sim arm's
        arm = np.asarray(unity_to_robot(hand_pos))
        assert RECIPE.workspace.contains(arm) and 0.0 < width <= 0.081
        # objects: blocks rest on the table (Unity y = robot z = 0.02) at their recipe places (+- randomisation)
        _wait(client, lambda: keys <= set(client.messages[-1].objects), frame=lambda: client.send(hand_pos, hand_rot, "0.02000\t"))
        last = client.messages[-1]
        for key in RECIPE.object_keys:
            pos = unity_to_robot(last.objects[key][0])
            nominal = RECIPE.object(key).pose.position
            assert abs(pos[2] - 0.02) < 0.005 and abs(pos[0] - nominal[0]) < 0.05 and abs(pos[1] - nominal[1]) < 0.04
        # Creates stop once the inventory reports them.
        n = len(client.messages)
        _wait(client, lambda: len(client.messages) > n + 10, frame=lambda: client.send(hand_pos, hand_rot, "0.02000\t"))
        assert not any(m.creates for m in client.messages[-5:])

        manager.submit("start_stop")
        hold = lambda: client.send(hand_pos, hand_rot, "0.02000\t")  # noqa: E731
        _wait(client, lambda: manager.state.name == "RECORDING" and manager.station.recording, frame=hold)
        # a few ticks recorded at the start before the goal moves (the recorder starts after the state says so)
        started = manager.station.stats.robot_time_s
        _wait(client, lambda: manager.station.stats.robot_time_s > started + 0.1, frame=hold)
        # The goal path: from the hand along Unity +z (robot +x), 2 s, then hold 1.5 s.
        t0 = time.monotonic()
        sent_path: list[tuple[float, float]] = []

        def along() -> None:
            s = min((time.monotonic() - t0) / 2.0, 1.0)
            goal = (hand_pos[0], hand_pos[1], hand_pos[2] + PATH_M * s)
            client.send(goal, hand_rot, "0.02000\t")
            sent_path.append((time.monotonic(), goal[2]))

        end = np.array((hand_pos[0], hand_pos[1], hand_pos[2] + PATH_M))

        def arrived() -> bool:  # 2 s along, 1.5 s held, and on until the reported hand is there (a loaded loop lags)
            return time.monotonic() - t0 > 3.5 and np.linalg.norm(np.array(client.messages[-1].hand[0]) - end) < 0.002

        _wait(client, arrived, frame=along)
        manager.submit("start_stop")
        _wait(client, lambda: manager.state.name != "RECORDING", frame=lambda: client.send(sent_path[-1:] and
              (hand_pos[0], hand_pos[1], sent_path[-1][1]) or hand_pos, hand_rot, "0.02000\t"))
        manager.submit("quit")
        thread.join(60)
        assert not thread.is_alive()
    finally:
        client.close()

    indexes = [m.index for m in client.messages]
    assert indexes == sorted(indexes) and len(set(indexes)) == len(indexes) and indexes[0] >= 1
    assert all(m.size <= 65507 for m in client.messages)
    assert any("speaks the reference app's text protocol (openvr)" in n for n in notices)

    summary = box["summary"]
    assert summary.error is None and len(summary.kept) == 1
    episode = read_episode(summary.kept[0].path)
    goals = episode.topic(HEADSET_GOAL)
    assert goals and all(g["gripper_width"] == pytest.approx(0.04) for _, g in goals)
    # the goals as recorded are the client's, mapped with the reference's formulas
    _, g = goals[-1]
    expect = unity_to_robot((hand_pos[0], hand_pos[1], hand_pos[2] + PATH_M))
    assert np.allclose(g["goal_pose"]["position"], expect, atol=1e-4)
    q = np.asarray(g["goal_pose"]["orientation"])
    r = np.asarray(unity_quat_to_robot(hand_rot))
    assert abs(abs(float(q @ r / np.linalg.norm(r))) - 1.0) < 1e-6
    # the recorded robot state follows the goal path: from the start pose to +10 cm in x
    xs = np.array([s["ee_pose"]["position"][0] for _, s in episode.topic(ROBOT_STATE)])
    assert xs[0] == pytest.approx(arm[0], abs=0.005)
    assert xs[-1] == pytest.approx(arm[0] + PATH_M, abs=0.005)
    assert np.all(np.diff(xs) > -0.002)  # it moved along the path, not back and forth
    mid = np.array([s["ee_pose"]["position"] for _, s in episode.topic(ROBOT_STATE)])
    assert np.max(np.abs(mid[:, 1:] - arm[1:])) < 0.01  # and stayed on it in y and z
    assert math.isclose(float(np.ptp(xs)), PATH_M, abs_tol=0.006)


class _ManyObjects:
    """A tracker reporting n objects (as a camera tracker of a cluttered table would): a grid on
    the table, every tenth one moving. The sim has room for 49 blocks, not 1000."""

    def __init__(self, n: int) -> None:
        side = int(math.ceil(math.sqrt(n)))
        self.base = [(0.3 + 0.6 * (i // side) / side, -0.3 + 0.6 * (i % side) / side, 0.02) for i in range(n)]
        self.quats = np.random.default_rng(0).normal(size=(n, 4))  # lying every which way: full-length lines

    def update(self, now_s: float) -> list:
        from democollect.geometry import Pose
        from democollect.vision.base import ObjectState

        out = []
        for i, (x, y, z) in enumerate(self.base):
            moving = i % 10 == 0
            v = np.array([0.02, 0.0, 0.0]) if moving else np.zeros(3)
            pose = Pose([x + (0.02 * math.sin(now_s) if moving else 0.0), y, z], self.quats[i])
            out.append(ObjectState(f"tracked_object_{i:04d}", pose, v))
        return out


def test_a_thousand_objects_fit_the_apps_datagrams_and_all_get_updates() -> None:
    from democollect.core.clock import WallClock
    from democollect.core.station import StationCore
    from democollect.link.messages import ObjectDescriptor
    from democollect.link.station_link import StationLink
    from democollect.rig import make_rig
    from democollect.session.stations import openvr_options

    n = 1000
    rig = make_rig(RECIPE, cameras=False)
    rig.tracker = _ManyObjects(n)
    notices: list[str] = []
    link = StationLink("127.0.0.1", 0, openvr=openvr_options(RECIPE), on_notice=notices.append)
    core = StationCore(rig, link, WallClock())
    core.sync.default = ObjectDescriptor("block", (0.03, 0.03, 0.03), (0.2, 0.6, 0.2, 1.0))
    stop = threading.Event()
    errors: list[BaseException] = []

    def loop() -> None:
        try:
            while not stop.is_set():
                core.step(time.monotonic() + 0.02)
        except BaseException as e:  # noqa: BLE001 - the test reports it
            errors.append(e)

    thread = threading.Thread(target=loop, daemon=True)
    thread.start()
    client = ReferenceClient(("127.0.0.1", link.address[1]))
    counts: dict[str, int] = {}
    try:
        goal = ((0.0, 0.3, -0.1), (1.0, 0.0, 0.0, 0.0))
        # run until enough datagrams arrived, not for a fixed time: a stalled shared machine
        # sends fewer a second, and what is checked below are shares of what arrived
        end = time.monotonic() + 120.0
        while time.monotonic() < end and (len(client.messages) < 200 or len(counts) < n or min(counts.values()) < 5):
            client.send(*goal, "0.02000\t")
            for m in client.receive():
                for k in m.objects:
                    counts[k] = counts.get(k, 0) + 1
            time.sleep(1 / 90)
    finally:
        stop.set()
        thread.join(10)
        client.close()
        link.close()
        rig.close()
    assert not errors and not thread.is_alive()
    sizes = [m.size for m in client.messages]
    assert len(sizes) > 100 and max(sizes) <= 65507
    # the budget is used, not wasted (the scene sync prices an object line at its longest, so a
    # datagram never overflows: lines of short numbers leave part of it free)
    assert max(sizes) > 0.75 * 65507
    keys = {f"tracked_object_{i:04d}" for i in range(n)}
    assert set(client.inventory) == keys  # every object was created on the headset
    # ... and every one kept getting updates: an unchanged one is sent again every second (scene_sync.REFRESH_S)
    assert set(counts) == keys and min(counts.values()) >= 5
    moving = [counts[f"tracked_object_{i:04d}"] for i in range(0, n, 10)]
    still = [counts[f"tracked_object_{i:04d}"] for i in range(n) if i % 10]
    n_msgs = len(client.messages)
    # moving ones first: a moving object's wait counts four times a still one's (scene_sync), so each
    # moving one is sent several times as often as the still ones (measured here: 60 against a median 9).
    # Their share of the datagrams shrinks when the loop stalls (the still ones' refresh is due each
    # second of wall time, whatever the datagram rate): about 0.3 when quiet, 0.27 at 10 datagrams/s
    assert min(moving) >= 4 * np.median(still) and min(moving) >= 0.2 * n_msgs
    assert np.median(still) < 0.7 * n_msgs  # the still ones take turns
    assert sum("does not fit" in t for t in notices) == 1  # warned once
    assert core.stats.updates_sent >= n_msgs  # each datagram the client got, the station counted


def test_record_with_an_openvr_sim_headset_exports_and_replays(tmp_path: Path) -> None:
    from click.testing import CliRunner

    from democollect.cli import main
    from democollect.episodes.reader import read_metadata
    from democollect.export.lerobot_export import export_lerobot
    from democollect.replay import replay_mcap

    result = CliRunner().invoke(main, ["record", "--task", "stack_blocks", "--headset", "sim", "--protocol", "openvr",
                                       "--episodes", "2", "--out", str(tmp_path / "rec"), "--json"])
    assert result.exit_code == 0, result.output
    paths = sorted((tmp_path / "rec" / "stack_blocks").glob("*.mcap"))
    assert len(paths) == 2
    for p in paths:
        assert read_metadata(p)["headset_protocol"] == "openvr"
        episode = read_episode(p, topics=[HEADSET_GOAL])
        goals = episode.topic(HEADSET_GOAL)
        seqs = [g["seq"] for _, g in goals]
        assert len(goals) > 1 and seqs == sorted(seqs) and len(set(seqs)) == len(seqs)
        # the goals came all through the episode (how many a second is the machine's: fewer when loaded)
        start_ns, stop_ns = (int(episode.metadata[k]) for k in ("start_time_ns", "stop_time_ns"))
        assert goals[-1][0] - goals[0][0] >= 0.8 * (stop_ns - start_ns)
        assert not any(any(g["buttons"].values()) for _, g in goals)  # the protocol has no buttons
    # keep_gappy: on a loaded machine the camera process (or the loop) can miss a few frames,
    # which says nothing about the protocol
    summary = export_lerobot([tmp_path / "rec" / "stack_blocks"], tmp_path / "ds", only="all", keep_gappy=True)
    assert summary.to_dict()["episodes"] == 2 and summary.to_dict()["frames"] > 300
    replay = replay_mcap(paths[0], speed=0)
    assert replay["label"] == "success" and all(line.startswith("ok") for line in replay["success_details"])
