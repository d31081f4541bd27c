"""The reference rig's Raspberry Pi hand: the client against a fake Pi on loopback, and in a recording."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import numpy as np
import pytest

from democollect.recipes import RecipeError, load_recipe, parse_recipe
from democollect.robots.pi_hand import PiHand
from democollect.robots.registry import hand_kinds, make_hand
from tests.fake_pi import FakePi


def _wait(cond, timeout_s: float = 60.0) -> None:  # type: ignore[no-untyped-def] - a hang guard: returns once cond holds
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if cond():
            return
        time.sleep(0.005)
    raise AssertionError("timed out")


def _recipe_with_pi(pi: FakePi):  # type: ignore[no-untyped-def]
    data = load_recipe("stack_blocks").model_dump(mode="json", exclude={"source"})
    data["hand"] = {"kind": "pi_udp", "address": "127.0.0.1", "angles_port": pi.address[1],
                    "counter_host": "127.0.0.1", "counter_port": 0}
    return parse_recipe(data)


def test_angles_reach_the_pi_in_its_format_and_the_counter_comes_back() -> None:
    pi = FakePi()
    assert "pi_udp" in hand_kinds()
    hand = make_hand(_recipe_with_pi(pi).hand)
    try:
        assert isinstance(hand, PiHand) and hand.counter is None
        hand.set_finger_bends(np.array([0.0, 0.25, 0.5, 0.75, 1.0]))
        _wait(lambda: pi.raw)
        # bend 0 is the open angle, 1 the closed one, each with five decimals and a tab after it
        assert pi.raw[0] == b"1.00000\t1.17500\t1.85000\t2.52500\t3.20000\t"
        assert np.allclose(pi.portions[0], [1.0, 0.75, 0.5, 0.25, 0.0])  # the Pi's own percentages
        _wait(lambda: hand.read_counter() == 1)
        for k in range(5):
            hand.set_finger_bends(np.full(5, k / 4))
        _wait(lambda: hand.read_counter() == 6)
        assert hand.status()["sent"] == 6 and hand.status()["bad_counter"] == 0
        assert np.allclose(hand.get_finger_bends(), 1.0)
        with pytest.raises(ValueError):
            hand.set_finger_bends(np.array([0.0, np.nan, 0, 0, 0]))
        assert hand.sent == 6  # nothing sent for a bad goal
    finally:
        hand.close()
        pi.close()


def test_a_bad_hand_section_fails_at_load() -> None:
    data = load_recipe("stack_blocks").model_dump(mode="json", exclude={"source"})
    data["hand"] = {"kind": "pi_udp", "address": "10.0.0.2", "open_angles": [1, 1, 1, 1, 1], "closed_angles": [1, 2, 2, 2, 2]}
    with pytest.raises(RecipeError, match="open and closed angles must differ"):
        parse_recipe(data)


def test_finger_bends_from_the_headset_reach_the_pi_and_are_recorded_and_exported(tmp_path: Path) -> None:
    from democollect.episodes.channels import HAND_COMMAND
    from democollect.episodes.reader import read_episode
    from democollect.export.lerobot_export import export_lerobot
    from democollect.session import run_record
    from tests.openvr_reference_client import ReferenceClient

    pi = FakePi()
    recipe = _recipe_with_pi(pi)
    box: dict = {}
    ready = threading.Event()

    def session() -> None:
        box["summary"] = run_record(recipe, headset="udp", host="127.0.0.1", port=0, out_dir=tmp_path / "rec",
                                    on_listening=lambda a: box.setdefault("address", a),
                                    on_manager=lambda m: (box.setdefault("manager", m), ready.set()))

    thread = threading.Thread(target=session, daemon=True)
    thread.start()
    assert ready.wait(60)
    _wait(lambda: "address" in box, 30)
    client = ReferenceClient(("127.0.0.1", box["address"][1]))
    manager = box["manager"]
    try:
        client.send((0.0, 0.3, -0.1), (1.0, 0.0, 0.0, 0.0), "0.02000\t")
        _wait(lambda: client.receive() or client.messages, 30)
        hand_pos, hand_rot, _ = client.messages[-1].hand
        # hand tracking: five angles (rad), the thumb closing from open (1.0) to closed (2.0)
        def fingers(s: float) -> str:
            return "".join(f"{a:.5f}\t" for a in [1.0 + s, 0.5, 1.85, 0.5, 3.2])

        manager.submit("start_stop")
        _wait(lambda: manager.state.name == "RECORDING", 30)
        # the thumb closes in 60 steps, each sent (at 90 frames a second) until the Pi has it, then stays
        # closed a while: stepped by what reached the Pi, not by the clock (a loaded machine's station
        # takes fewer of the frames a second, and the hand sends a changed goal only)
        for k in [*range(61), *[60] * 45]:
            seen, end = pi.count, time.monotonic() + 60
            while True:
                client.send(hand_pos, hand_rot, fingers(k / 60))
                client.receive()
                time.sleep(1 / 90)
                if k == 60 and seen >= 61 or pi.count > seen:  # (closed: no new goal to wait for)
                    break
                assert time.monotonic() < end, f"step {k}: {pi.count} goals reached the Pi"
        manager.submit("start_stop")
        _wait(lambda: manager.state.name != "RECORDING", 30)
        manager.submit("quit")
        thread.join(60)
    finally:
        client.close()
        pi.close()
    summary = box["summary"]
    assert summary.error is None and len(summary.kept) == 1
    # the Pi got the app's angles unchanged (same calibration), as the reference station passed them on
    last = np.array([float(a) for a in pi.raw[-1].decode()[:-1].split("\t")])
    assert np.allclose(last, [2.0, 0.5, 1.85, 0.5, 3.2], atol=1e-5) and pi.count > 50
    episode = read_episode(summary.kept[0].path)
    cmds = episode.topic(HAND_COMMAND)
    assert len(cmds) > 50 and cmds[0][1]["names"] == ["thumb", "index", "middle", "ring", "little"]
    assert np.allclose(cmds[-1][1]["bends"], [1.0, 0.0, 0.5, 0.0, 1.0])
    out = export_lerobot([summary.kept[0].path], tmp_path / "ds", only="all", keep_gappy=True)  # load is no concern here
    assert out.to_dict()["episodes"] == 1
    import json

    info = json.loads((tmp_path / "ds" / "meta" / "info.json").read_text())
    names = info["features"]["action"]["names"]
    assert names[-5:] == ["hand.thumb", "hand.index", "hand.middle", "hand.ring", "hand.little"]
    import pandas as pd

    df = pd.concat(pd.read_parquet(p) for p in sorted((tmp_path / "ds" / "data").rglob("*.parquet")))
    action = np.stack(df.sort_values("frame_index")["action"].to_numpy())
    assert action.shape[1] == 13, action.shape
    assert action[-1, 8] == pytest.approx(1.0, abs=1e-6) and action[-1, 10] == pytest.approx(0.5, abs=1e-6)
    assert action[:, 8].min() < 0.3  # the thumb closed during the episode: the bends follow the headset
