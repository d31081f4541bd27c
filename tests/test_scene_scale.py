"""Scenes of thousands of objects: budgeted updates, priorities, reliable creates, the bandwidth cap, staleness."""

from __future__ import annotations

import numpy as np
import pytest

from democollect.bench.kinematic_scene import KinematicScene, block_key
from democollect.link import codec
from democollect.link.bandwidth import BandwidthCap
from democollect.link.datagrams import memory_pipe
from democollect.link.endpoint import HeadsetEndpoint
from democollect.link.messages import HeadsetFrame, StationUpdate
from democollect.link.object_rows import ObjectRows
from democollect.link.scene_budget import V1_BUDGET, SceneBudget
from democollect.link.scene_sync import HeadsetScene, SceneSync
from democollect.link.station_link import StationLink
from democollect.link.text_codec import decode_station_update_text, encode_station_update_text

HAND = np.array([0.5, 0.0, 0.2])


def scene(n: int, seed: int = 0) -> KinematicScene:
    s = KinematicScene([0.3, -0.3, 0.0], [0.7, 0.3, 0.4], seed=seed)
    s.spawn(n)
    return s


def sync_for(kin: KinematicScene, **options) -> SceneSync:  # type: ignore[no-untyped-def]
    sync = SceneSync(**options)
    sync.descriptors = kin.descriptors  # shared: blocks spawned later are described too (as the bench does)
    return sync


def exchange(sync: SceneSync, headset: HeadsetScene, objects, t: float, budget: SceneBudget | None = None,
             lost: bool = False) -> tuple[StationUpdate, int]:
    """One station update through the v1 codec to the headset (unless lost); (what arrived, its payload bytes)."""
    delta = sync.step(objects, headset.known_keys, headset.unknown_keys, now=t, hand=HAND, budget=budget)
    payload = codec.encode_station_update(delta.apply_to(StationUpdate()))
    got = codec.decode_station_update(payload)
    got.sent_ns = int(t * 1e9)
    if not lost:
        headset.apply(got)
    return got, len(payload)


def test_block_keys_are_short_and_distinct() -> None:
    keys = [block_key(i) for i in range(10_000)]
    assert len(set(keys)) == 10_000 and max(map(len, keys)) == 4 and keys[:2] == ["o0", "o1"]


def test_an_update_stays_within_its_budget_and_every_object_comes_round() -> None:
    kin, headset = scene(3000), HeadsetScene()
    sync = sync_for(kin)
    budget = SceneBudget(20_000)
    seen: set[str] = set()
    t = 0.0
    for _ in range(80):
        t += 1 / 90
        got, size = exchange(sync, headset, kin.update(t), t, budget)
        assert size <= budget.bytes + 128  # the fixed part of the update besides the budget
        seen.update(u.key for u in got.objects)
    assert set(headset.known_keys) == set(kin.keys)  # every create went, spread over updates
    assert seen == set(kin.keys)  # and every object was updated
    assert sync.last.sent < 3000 and sync.last.deferred > 0  # the scene outgrew one update


def test_the_objects_nearest_the_hand_are_refreshed_in_every_update() -> None:
    kin = scene(5000)
    sync, headset = sync_for(kin), HeadsetScene()
    t = 0.0
    for _ in range(200):  # until every object exists on the headset
        t += 1 / 90
        exchange(sync, headset, kin.update(t), t, SceneBudget(30_000))
    assert len(headset.objects) == 5000
    for _ in range(10):
        t += 1 / 90
        table = kin.update(t)
        got, _ = exchange(sync, headset, table, t, SceneBudget(30_000))
        nearest = np.argsort(np.linalg.norm(table.rows[:, 0:3] - HAND, axis=1))[:10]
        assert {table.keys[i] for i in nearest} <= {u.key for u in got.objects}
    ages = headset.ages(int(t * 1e9), hand=HAND)
    assert ages.objects == 5000 and max(ages.near_hand_ms) < 1.0  # sent in this very update
    assert ages.p99_ms > 20.0  # the others wait their turn


def test_only_changed_objects_are_sent_once_the_scene_outgrows_an_update() -> None:
    kin = scene(2000)
    sync, headset = sync_for(kin, refresh_s=5.0), HeadsetScene()
    t, budget = 0.0, SceneBudget(40_000)
    still = kin.update(0.0)  # the same states over and over: nothing moves
    for _ in range(100):
        t += 1 / 90
        exchange(sync, headset, still, t, budget)
    assert len(headset.objects) == 2000
    got, _ = exchange(sync, headset, still, t + 0.01, budget)
    assert len(got.objects) == 0  # nothing changed, nothing due a refresh
    moved = ObjectRows(list(still.keys), still.rows.copy())
    moved.rows[7, 0] += 0.01
    got, _ = exchange(sync, headset, moved, t + 0.02, budget)
    assert [u.key for u in got.objects] == [still.keys[7]]
    got, _ = exchange(sync, headset, still, t + 6.0, budget)  # refresh due: unchanged objects come round again
    assert len(got.objects) > 0


def test_a_lost_create_is_sent_again_until_the_headset_has_the_object() -> None:
    kin = scene(50)
    sync, headset = sync_for(kin), HeadsetScene()
    got, _ = exchange(sync, headset, kin.update(0.0), 0.0, lost=True)  # the update with every create is lost
    assert len(got.creates) == 50 and headset.known_keys == []
    got, _ = exchange(sync, headset, kin.update(0.01), 0.01)
    assert len(got.creates) == 50 and set(headset.known_keys) == set(kin.keys)
    new = kin.spawn(1)[0]
    got, _ = exchange(sync, headset, kin.update(0.02), 0.02, lost=True)
    assert [c.key for c in got.creates] == [new]
    for i in range(3):  # the headset's frames do not show it yet: the create repeats
        got, _ = exchange(sync, headset, kin.update(0.03 + i * 0.01), 0.03 + i * 0.01, lost=i < 2)
        assert [c.key for c in got.creates] == [new]
    got, _ = exchange(sync, headset, kin.update(0.1), 0.1)
    assert got.creates == [] and new in headset.objects and headset.objects[new].pose is not None


def test_a_lost_create_is_repaired_over_the_real_link() -> None:
    """Station link and headset endpoint over a pipe that drops the first station update whole."""
    station_wire, headset_wire = memory_pipe()
    link = StationLink(wire=station_wire, protocol="v1")
    headset_end = HeadsetEndpoint(station_wire.address, wire=headset_wire)
    kin = scene(40)
    sync, headset = sync_for(kin), HeadsetScene()
    dropped = 0
    for i in range(6):
        headset_end.send(HeadsetFrame(known_keys=headset.known_keys, unknown_keys=headset.unknown_keys, goal_valid=False))
        link.poll()
        t = i / 90
        link.send(sync.step(kin.update(t), headset.known_keys if i else [], [], now=t, hand=HAND).apply_to(StationUpdate()))
        if i == 0:
            while headset_wire.recv() is not None:  # the first update's datagrams are lost
                dropped += 1
        for u in headset_end.poll():
            headset.apply(u)
    assert dropped >= 1 and set(headset.known_keys) == set(kin.keys)


def test_text_updates_carry_the_rows() -> None:
    kin = scene(30)
    sync = sync_for(kin)
    table = kin.update(0.0)
    m = sync.step(table, [], [], now=0.0, hand=HAND).apply_to(StationUpdate())
    index, got = decode_station_update_text(encode_station_update_text(m, 3))
    assert index == 3 and got.objects.keys == table.keys and len(got.creates) == 30
    assert np.allclose(got.objects.rows[:, 0:3], table.rows[:, 0:3], atol=1e-5)


def test_the_bandwidth_cap_holds_what_the_station_sends() -> None:
    clock = [0.0]
    station_wire, headset_wire = memory_pipe()
    cap = 2_000_000  # bits/s
    link = StationLink(wire=station_wire, protocol="v1", bandwidth_bits=cap, clock=lambda: clock[0])
    headset_end = HeadsetEndpoint(station_wire.address, wire=headset_wire)
    headset_end.send(HeadsetFrame(goal_valid=False))
    link.poll()
    kin = scene(2000)
    sync, headset = sync_for(kin), HeadsetScene()
    for i in range(450):  # 5 s at 90 Hz
        clock[0] = (i + 1) / 90
        link.send(sync.step(kin.update(clock[0]), headset.known_keys, [], now=clock[0], hand=HAND,
                            budget=link.scene_budget()).apply_to(StationUpdate()))
        for u in headset_end.poll():
            headset.apply(u)
        headset_end.send(HeadsetFrame(known_keys=headset.known_keys, goal_valid=False))
        link.poll()
    sent = link.stats.bytes_out
    allowed = cap / 8 * clock[0] + link.cap.capacity + 200  # the rate, one burst, one fixed part
    assert 0.8 * cap / 8 * clock[0] < sent <= allowed  # it uses the bandwidth, and no more
    assert len(headset.objects) == 2000


def test_bandwidth_cap_counts_what_was_spent() -> None:
    t = [0.0]
    cap = BandwidthCap(800_000, burst_s=0.01, clock=lambda: t[0])  # 100 kB/s, 1 kB burst
    assert cap.available() == 0
    t[0] = 0.005
    assert cap.available() == 500
    cap.spend(700)
    assert cap.available() == 0
    t[0] = 0.01
    assert cap.available() == 300
    with pytest.raises(ValueError):
        BandwidthCap(1000)


def test_v1_budget_fits_the_fragment_limit() -> None:
    kin = scene(4000)
    sync = sync_for(kin)
    m = sync.step(kin.update(0.0), [], [], now=0.0, hand=HAND).apply_to(StationUpdate())
    assert len(codec.encode_station_update(m)) <= V1_BUDGET.bytes + 128


def test_station_staleness_counts_never_sent_objects() -> None:
    kin = scene(3000)
    sync = sync_for(kin)
    sync.step(kin.update(0.0), [], [], now=0.0, hand=HAND, budget=SceneBudget(10_000))
    age = sync.staleness(0.5)
    assert age.objects == 3000 and age.max_s == float("inf")  # most were not even created yet
