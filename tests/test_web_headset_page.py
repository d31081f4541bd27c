"""The web headset page in headless Chromium against a real station (sim Panda, real
sockets, TLS): it loads, connects and draws the objects where the station put them; its
link codec is the Python codec's, byte for byte; the desktop gizmo drives the sim arm;
an emulated XR session's controller and buttons work the goal and the episode."""

from __future__ import annotations

import io
import re
from pathlib import Path

import numpy as np
import pytest

from democollect.episodes import channels as ch
from democollect.episodes.reader import read_episode
from democollect.geometry import Pose
from democollect.link.codec import decode_datagram, encode_datagrams, to_wire_frame
from democollect.link.messages import (EpisodeLabel, EpisodeState, EpisodeStatus, GoalFeedback, GoalStatus, BlockReason,
                                       LinkState, ObjectCreate, ObjectDescriptor, ObjectUpdate, StationUpdate)
from tests.web_browser import browser_page, web_record_session

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(autouse=True)
def _cert_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DEMOCOLLECT_CERT_DIR", str(tmp_path / "cert"))


def _open(page, url: str) -> None:  # noqa: ANN001 - a Playwright page
    page.goto(url)
    page.wait_for_function("window.democollect && window.democollect.ready && window.democollect.state.update !== null",
                           timeout=60_000)


def _three_to_world(p: list[float]) -> np.ndarray:
    """three.js root coordinates -> the station's world frame (web/src/frames.js)."""
    return np.array([-p[2], -p[0], p[1]])


def _png(page) -> np.ndarray:  # noqa: ANN001
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(page.screenshot())).convert("RGB")).astype(float)


def _frames(page, n: int = 2) -> None:  # noqa: ANN001
    """Wait until the page has drawn `n` more frames (a loaded machine draws few a second)."""
    drawn = page.evaluate("window.democollect.frameStats.frames")
    page.wait_for_function(f"window.democollect.frameStats.frames >= {drawn + n}", timeout=60_000)


def _until(page, done, what: str, timeout_s: float = 60.0) -> None:  # noqa: ANN001
    """Wait (letting the page run) until `done()`: for what must happen, however slowly."""
    for _ in range(int(timeout_s * 10)):
        if done():
            return
        page.wait_for_timeout(100)
    raise AssertionError(f"{what}: not after {timeout_s:.0f} s")


def _hold(page, button: str, done, what: str) -> None:  # noqa: ANN001
    """Press an emulated controller button ("right.a-button") and hold it until `done()`, then let go
    (and let the page see it let go). The page reads the buttons once a drawn frame: a press of a
    fixed 200 ms can fall between two frames of a loaded machine."""
    hand, name = button.split(".")
    pad = f"window.democollect.xrDevice.controllers.{hand}"
    page.evaluate(f"{pad}.updateButtonValue('{name}', 1)")
    try:
        _until(page, done, what)
    finally:
        page.evaluate(f"{pad}.updateButtonValue('{name}', 0)")
    _frames(page)


def test_the_page_draws_every_object_where_the_station_placed_it(tmp_path: Path) -> None:
    with web_record_session(tmp_path) as s, browser_page() as page:
        _open(page, s.url)
        page.wait_for_function("window.democollect.world.objects.size >= 4", timeout=60_000)
        page.evaluate("window.democollect.desktop.gizmo.getHelper().visible = false")  # the gizmo may cover a block
        _frames(page)  # drawn without it
        drawn = page.evaluate("""() => Object.fromEntries([...window.democollect.world.objects].map(([k, m]) =>
            [k, {p: m.position.toArray(), color: m.userData.color, screen: window.democollect.project(k)}]))""")
        placed = {o.key: o.pose.position for o in s.manager.station.objects()}
        assert set(drawn) == set(placed) == {"block_1", "block_2", "target_1", "target_2"}
        for key, d in drawn.items():
            assert np.allclose(_three_to_world(d["p"]), placed[key], atol=2e-3), key  # blocks at rest: float32 and a tick
        image = _png(page)
        assert image.std() > 10 and len(np.unique(image.reshape(-1, 3), axis=0)) > 100  # not blank
        for key, d in drawn.items():
            color = np.array(d["color"][:3])
            if d["color"][3] < 1:
                continue  # the translucent targets blend with what is behind them
            x, y = int(round(d["screen"]["x"])), int(round(d["screen"]["y"]))
            pixel = image[y - 1 : y + 2, x - 1 : x + 2].reshape(-1, 3).mean(axis=0)
            main = int(np.argmax(color))
            others = [pixel[i] for i in range(3) if i != main]
            assert pixel[main] > 1.8 * max(others), (key, pixel)  # the block's own colour is drawn there
        assert page.errors == []  # type: ignore[attr-defined]


def _docs_hex_example() -> bytes:
    text = (ROOT / "docs" / "protocol.md").read_text()
    block = re.search(r"<!-- hex-example -->\s*```text\n(.*?)```", text, re.S)
    assert block
    return bytes.fromhex("".join(re.sub(r"^\s*[0-9a-f]{4}:", "", line) for line in block.group(1).splitlines()))


def _station_update() -> StationUpdate:
    objects = [ObjectUpdate(f"block_{i}", Pose([0.4 + 0.01 * i, -0.1, 0.02], [0.0, 0.0, 0.258819, 0.965926]),
                            np.array([0.05, 0.0, 0.0]), np.array([0.0, 0.0, 0.3])) for i in range(40)]
    creates = [ObjectCreate("block_3", ObjectDescriptor("block", (0.04, 0.05, 0.06), (0.85, 0.1, 0.1, 1.0), "red é"))]
    u = StationUpdate(hand_pose=Pose([0.55, 0.02, 0.25], [1.0, 0.0, 0.0, 0.0]), gripper_width=0.07,
                      goal=GoalFeedback(GoalStatus.BLOCKED, BlockReason.WORKSPACE, "x_max wall", 17, 1_700_000_000_123_456_789),
                      objects=objects, creates=creates, deletes=["gone"],
                      episode=EpisodeStatus(EpisodeState.RECORDING, 3, 10, 12.5, EpisodeLabel.NONE, True, LinkState.LIVE))
    u.session_id, u.seq, u.sent_ns = 0xABCDEF01, 9, 1_700_000_000_000_000_001
    return u


def test_the_page_codec_is_the_station_codec_byte_for_byte(tmp_path: Path) -> None:
    with web_record_session(tmp_path) as s, browser_page() as page:
        _open(page, s.url)
        # headset -> station: the worked example of docs/protocol.md, encoded by the page
        js = page.evaluate("""() => Array.from(window.democollect.codec.encodeHeadsetFrame(0x01020304, 42,
            1700000000000000000n, {goal: {position: [0, 0.25, 0.5], quaternion: [0, 0, -1, 0]}, width: 0.04,
            controller: {position: [0, 0.25, 0.5], quaternion: [0, 0, 0, 1]}, held: 4, presses: [0, 1, 1, 0, 0],
            bends: null, ack: 41, known: ["b1"], unknown: []})[0])""")
        assert bytes(js) == _docs_hex_example()
        frame = decode_datagram(bytes(js))
        assert np.allclose(frame.goal_pose.position, [0.5, 0.0, 0.25]) and frame.buttons.held("success")
        # with finger bends, unknown keys and a payload past one fragment
        js = page.evaluate("""() => window.democollect.codec.encodeHeadsetFrame(7, 3, 5n, {goal: {position: [0.1, 0.2, 0.6],
            quaternion: [0, 0.7071068, 0, 0.7071068]}, width: 0.03, controller: {position: [0, 0, 0], quaternion: [0, 0, 0, 1]},
            held: 1, presses: [255, 0, 0, 0, 9], bends: [0.1, 0.2, 0.3, 0.4, 0.5], ack: 0,
            known: Array.from({length: 120}, (_, i) => `object_${i}`), unknown: ["ü"], goalValid: false}).map((d) => Array.from(d))""")
        assert len(js) == 2  # 120 keys pass 1200 bytes
        from democollect.link.codec import decode_header, decode_headset_frame

        payload = b"".join(decode_header(bytes(d))[1] for d in js)
        f = decode_headset_frame(payload)
        assert np.allclose(f.finger_bends, [0.1, 0.2, 0.3, 0.4, 0.5]) and f.unknown_keys == ["ü"] and not f.goal_valid
        assert len(f.known_keys) == 120 and f.buttons.presses == (255, 0, 0, 0, 9) and f.buttons.held("pause")
        # station -> headset: a fragmented update through the page's receiver
        u = _station_update()
        datagrams = [list(d) for d in encode_datagrams(u)]
        assert len(datagrams) > 1
        got = page.evaluate("""(ds) => { const r = new window.democollect.codec.UpdateReceiver(); let out = null;
            r.feed(new Uint8Array([1, 2, 3]), 0);
            for (const d of ds) { const m = r.feed(new Uint8Array(d), 0); if (m) out = m; }
            out.goal.sentNs = out.goal.sentNs.toString(); out.sentNs = out.sentNs.toString();
            return {u: out, counts: r.counts}; }""", datagrams)
        assert got["counts"]["malformed"] == 1 and got["counts"]["accepted"] == 1
        m = got["u"]
        wire = to_wire_frame(np.array([np.concatenate((o.pose.position, o.pose.orientation, o.velocity, o.angular_velocity))
                                       for o in u.objects]))
        assert [o["key"] for o in m["updates"]] == [o.key for o in u.objects]
        for row, o in zip(wire, m["updates"]):
            assert np.allclose(o["position"] + o["quaternion"] + o["velocity"] + o["angular"], row, atol=1e-6)
        hand = to_wire_frame(np.array([np.concatenate((u.hand_pose.position, u.hand_pose.orientation))]))[0]
        assert np.allclose(m["hand"]["position"] + m["hand"]["quaternion"], hand, atol=1e-6)
        assert m["goal"] == {"status": "blocked", "reason": "workspace walls", "text": "x_max wall", "seq": 17,
                             "sentNs": "1700000000123456789"}
        assert m["episode"] == {"state": "recording", "label": "none", "paused": True, "link": "live", "index": 3,
                                "count": 10, "elapsed": 12.5}
        assert m["creates"][0]["name"] == "red é" and np.allclose(m["creates"][0]["size"], [0.04, 0.05, 0.06])
        assert m["deletes"] == ["gone"] and m["seq"] == 9
        # a page with a wrong pairing code is refused, says so, and the station counts it
        intruder = page.context.new_page()
        intruder.goto(re.sub(r"token=[\w-]+", "token=WRONG-2222", s.url))
        intruder.wait_for_function("document.getElementById('hud').textContent.includes('cannot connect')", timeout=60_000)
        assert s.manager.station.transport.web.refused >= 1


def _goals_and_states(path: Path) -> tuple[np.ndarray, np.ndarray, list[dict]]:
    ep = read_episode(path)
    goals = np.array([g["goal_pose"]["position"] for _t, g in ep.topic(ch.HEADSET_GOAL)])
    states = np.array([r["ee_pose"]["position"] for _t, r in ep.topic(ch.ROBOT_STATE)])
    events = [m for _t, m in ep.topic(ch.EPISODE_EVENT)]
    return goals, states, events


def _wait_state(s, state: EpisodeState, page, timeout_s: float = 60.0) -> None:  # noqa: ANN001
    for _ in range(int(timeout_s * 10)):
        if s.manager.state == state:
            return
        page.wait_for_timeout(100)
    raise AssertionError(f"the episode never reached {state.name} (it is {s.manager.state.name})")


def _start_from_terminal(s, page) -> None:  # noqa: ANN001
    """Press s on the station's terminal until the episode starts (it refuses while the link is
    on hold, which a loaded machine drawing a few frames a second can make it for a moment)."""
    for _ in range(60):
        s.manager.submit("start_stop")
        for _ in range(10):
            page.wait_for_timeout(100)
            if s.manager.state == EpisodeState.RECORDING:
                return
    raise AssertionError("the episode never started")


def test_the_desktop_gizmo_drives_the_sim_arm_and_the_recording_follows(tmp_path: Path) -> None:
    with web_record_session(tmp_path, episodes=1) as s, browser_page(800, 600) as page:  # room beside the panel
        _open(page, s.url)
        _until(page, lambda: s.manager.station.link_state == LinkState.LIVE, "the page's goals heard")
        page.keyboard.press("s")  # start, as on the terminal
        _wait_state(s, EpisodeState.RECORDING, page)
        # the mouse: drag the gizmo's x arrow (three +x: world right, -y) 30 px
        centre = page.evaluate("window.democollect.project('goal')")
        x, y = centre["x"] + 40, centre["y"]
        page.mouse.move(x, y)
        page.wait_for_function("window.democollect.desktop.gizmo.axis === 'X'", timeout=60_000)
        before = page.evaluate("window.democollect.world.goal.position.toArray()")
        page.mouse.down()
        for i in range(1, 11):
            page.mouse.move(x + 3 * i, y)
            page.wait_for_timeout(60)
        page.mouse.up()
        dragged = np.array(page.evaluate("window.democollect.world.goal.position.toArray()")) - before
        assert dragged[0] > 0.02 and abs(dragged[1]) < 1e-6 and abs(dragged[2]) < 1e-6
        # the keys: forward (world +x = three -z) at 0.15 m/s, then close the gripper: each held for its
        # time and on until it has done so (each frame moves the goal at most 0.1 s worth: less when late)
        z = page.evaluate("window.democollect.world.goal.position.z")
        page.keyboard.down("ArrowUp")
        page.wait_for_timeout(1000)
        page.wait_for_function(f"window.democollect.world.goal.position.z < {z - 0.06}", timeout=60_000)
        page.keyboard.up("ArrowUp")
        width = page.evaluate("window.democollect.desktop.width")
        page.keyboard.down("[")
        page.wait_for_timeout(600)
        page.wait_for_function(f"window.democollect.desktop.width < {width - 0.03}", timeout=60_000)
        page.keyboard.up("[")
        # the arm catches up: the hand the station reports is at the goal
        page.wait_for_function("window.democollect.world.hand.position.distanceTo(window.democollect.world.goal.position)"
                               " < 0.01", timeout=60_000)
        page.keyboard.press("s")  # stop: the sim labels it
        s.thread.join(60)
    assert s.error is None and s.summary.error is None
    (episode,) = s.summary.kept
    goals, states, events = _goals_and_states(episode.path)
    assert goals[:, 1].min() < goals[0, 1] - 0.015  # the drag moved the goal right
    moved = goals[-1] - goals[0]
    assert moved[0] > 0.04 and abs(moved[2]) < 0.01  # the keys moved it forward (less when frames are late: dt <= 0.1 s)
    assert np.linalg.norm(states[-1] - goals[-1]) < 0.015  # the arm followed it there
    assert np.linalg.norm(states[-1] - states[0]) > 0.04
    widths = [g["gripper_width"] for _t, g in read_episode(episode.path).topic(ch.HEADSET_GOAL)]
    assert widths[-1] < widths[0] - 0.01  # [ closed the gripper
    assert [e["event"] for e in events][0] == "start"


def test_an_emulated_xr_session_maps_the_controller_to_the_goal_and_works_the_buttons(tmp_path: Path) -> None:
    with web_record_session(tmp_path, episodes=1) as s, browser_page() as page:
        page.goto(s.url + "&emulate=quest3")
        page.wait_for_function("window.democollect && window.democollect.ready", timeout=60_000)
        page.click("#enter-vr")
        page.wait_for_function("window.democollect.state.immersive === 'immersive-vr'", timeout=60_000)
        page.wait_for_function("window.democollect.state.update !== null", timeout=60_000)
        dev = "window.democollect.xrDevice.controllers"
        page.evaluate(f"{dev}.right.position.set(0.2, 1.1, -0.3)")
        _until(page, lambda: s.manager.station.link_state == LinkState.LIVE, "the page's goals heard")
        _hold(page, "right.a-button", lambda: s.manager.state == EpisodeState.RECORDING, "A: start")
        page.evaluate(f"{dev}.right.updateButtonValue('squeeze', 1)")  # the clutch closes: the goal keeps its offset
        page.wait_for_function("window.democollect.xr.offset !== null", timeout=60_000)
        before = page.evaluate("window.democollect.world.goal.position.toArray()")
        # forward 8 cm (three -z = world +x), up 5 cm; trigger fully: gripper closed
        page.evaluate(f"{dev}.right.position.set(0.2, 1.15, -0.38); {dev}.right.updateButtonValue('trigger', 1)")
        page.wait_for_function(f"window.democollect.world.goal.position.clone().fromArray({before})"
                               ".distanceTo(window.democollect.world.goal.position) > 0.09", timeout=60_000)
        _frames(page)  # (and sent)
        after = page.evaluate("window.democollect.world.goal.position.toArray()")
        page.evaluate(f"{dev}.right.updateButtonValue('squeeze', 0)")  # released: the goal stays
        page.evaluate(f"{dev}.right.position.set(0.0, 1.0, 0.0)")
        page.wait_for_function("window.democollect.xr.offset === null", timeout=60_000)
        _frames(page)
        held = page.evaluate("window.democollect.world.goal.position.toArray()")
        paused = "window.democollect.state.update.episode.paused"
        _hold(page, "right.b-button", lambda: page.evaluate(f"{paused} === true"), "B: pause")
        _hold(page, "right.b-button", lambda: page.evaluate(f"{paused} === false"), "B: on again")
        _hold(page, "left.x-button", lambda: s.manager.state != EpisodeState.RECORDING, "X: success (labels and ends it)")
        s.thread.join(60)
    assert np.allclose(np.array(after) - np.array(before), [0.0, 0.05, -0.08], atol=2e-3)
    assert np.allclose(held, after, atol=1e-6)
    assert s.error is None and s.summary.error is None
    (episode,) = s.summary.kept
    assert episode.label == "success"
    goals, _states, events = _goals_and_states(episode.path)
    ep = read_episode(episode.path)
    recorded = [g for _t, g in ep.topic(ch.HEADSET_GOAL)]
    moved = goals[-1] - goals[0]
    assert np.allclose(moved, [0.08, 0.0, 0.05], atol=3e-3)  # world: forward 8 cm, up 5 cm
    assert min(g["gripper_width"] for g in recorded) < 1e-3  # the trigger closed the gripper
    names = [e["event"] for e in events]
    assert names[0] == "start" and names.count("pause") >= 1 and "label" in names


def test_a_blocked_goal_turns_red_and_pulses_and_tracked_hands_send_finger_bends(tmp_path: Path) -> None:
    with web_record_session(tmp_path, episodes=1) as s, browser_page() as page:
        page.goto(s.url + "&emulate=quest3")
        page.wait_for_function("window.democollect && window.democollect.ready", timeout=60_000)
        page.click("#enter-vr")
        page.wait_for_function("window.democollect.state.immersive === 'immersive-vr' && window.democollect.state.update",
                               timeout=60_000)
        dev = "window.democollect.xrDevice"
        page.evaluate(f"{dev}.controllers.right.position.set(0.2, 1.1, -0.3)")
        _frames(page)
        _start_from_terminal(s, page)  # from the station's terminal this time
        page.evaluate(f"{dev}.controllers.right.updateButtonValue('squeeze', 1)")
        page.wait_for_function("window.democollect.xr.offset !== null", timeout=60_000)
        y = page.evaluate("window.democollect.world.goal.position.y")
        for i in range(1, 13):  # down through the table, 4 cm a step (no jump): the floor wall rejects it
            page.evaluate(f"{dev}.controllers.right.position.set(0.2, {1.1 - 0.04 * i}, -0.3)")
            # each step drawn and sent before the next (a loaded machine's frames are far apart)
            page.wait_for_function(f"window.democollect.world.goal.position.y < {y - 0.04 * i + 0.005}", timeout=60_000)
            _frames(page, 1)
        # the first goal past the floor is rejected at the wall; those after it, further from the held
        # pose, as jumps: blocked either way
        shown = page.wait_for_function("""() => { const d = window.democollect;
            if (d.state.update.goal.status !== 'blocked' || !d.xr.pulses) return null;
            return {color: d.world.goal.userData.material.color.getHex(), reason: d.state.update.goal.reason}; }""",
                                       timeout=60_000).json_value()
        assert shown["color"] == 0xFF2222 and shown["reason"] in ("workspace walls", "jump")
        page.wait_for_function("document.getElementById('hud').textContent.includes('goal blocked: ')", timeout=60_000)
        page.evaluate(f"{dev}.controllers.right.updateButtonValue('squeeze', 0)")
        # hand tracking: the right hand is the controller, its pinch the gripper
        page.evaluate(f"{dev}.primaryInputMode = 'hand'; {dev}.hands.right.updatePinchValue(0)")
        page.wait_for_timeout(600)
        page.wait_for_function("window.democollect.xr.bends !== null", timeout=60_000)
        open_bends = page.evaluate("window.democollect.xr.bends")
        page.evaluate(f"{dev}.hands.right.updatePinchValue(1)")
        page.wait_for_timeout(600)
        bends = "window.democollect.xr.bends"
        page.wait_for_function(f"{bends} !== null && {bends}[0] + {bends}[1] > {open_bends[0] + open_bends[1] + 0.1}",
                               timeout=60_000)
        _frames(page)
        pinched = page.evaluate("window.democollect.xr.bends")
        # the station has taken the frames sent since (in order: the pinched ones too) before it is labelled
        goals = s.manager.station.stats.goals_received
        _until(page, lambda: s.manager.station.stats.goals_received >= goals + 3, "the pinch heard")
        s.manager.submit("failure")
        s.thread.join(60)
    assert open_bends is not None and pinched is not None
    assert pinched[0] + pinched[1] > open_bends[0] + open_bends[1] + 0.1  # thumb and index curl to pinch
    (episode,) = s.summary.kept
    ep = read_episode(episode.path)
    walls = [d for _t, d in ep.topic(ch.SAFETY_DECISION) if d["outcome"] == "rejected_wall"]
    assert walls and all(d["goal_pose"]["position"][2] < 0.05 for d in walls)  # the floor rejected the goal
    recorded = [g for _t, g in ep.topic(ch.HEADSET_GOAL)]
    bends = [g["finger_bends"] for g in recorded if g["finger_bends"] is not None]
    assert bends, "no frame carried finger bends"
    assert np.allclose(bends[-1], pinched, atol=1e-5)
    widths = [g["gripper_width"] for g in recorded if g["finger_bends"] is not None]
    assert widths[-1] < widths[0]  # the pinch closes the gripper


def test_an_emulated_passthrough_session_enters_ar_without_a_background(tmp_path: Path) -> None:
    with web_record_session(tmp_path) as s, browser_page() as page:
        page.goto(s.url + "&emulate=quest3")
        page.wait_for_function("window.democollect && window.democollect.ready", timeout=60_000)
        assert page.is_visible("#enter-ar")  # offered where the device has immersive-ar
        page.click("#enter-ar")
        page.wait_for_function("window.democollect.state.immersive === 'immersive-ar'", timeout=60_000)
        shown = page.evaluate("""() => ({background: window.democollect.world.scene.background,
            root: window.democollect.world.root.position.toArray()})""")
        assert shown["background"] is None  # the room shows through
        assert shown["root"] == [0, 0.8, -0.3]  # the robot base placed in front of the operator
        page.wait_for_function("window.democollect.state.update !== null", timeout=60_000)
        page.evaluate("window.democollect.xrDevice.activeSession.end()")
        page.wait_for_function("window.democollect.state.immersive === null", timeout=60_000)
        # back on the desktop: the view and its background again
        assert page.evaluate("[window.democollect.world.scene.background !== null, "
                             "window.democollect.world.root.position.toArray()]") == [True, [0, 0, 0]]
