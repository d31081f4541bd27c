"""Scene sync, station side (SceneSync) and headset side (HeadsetScene): every rule of the reference system."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from democollect.geometry import Pose
from democollect.link.messages import ObjectCreate, ObjectDescriptor, ObjectUpdate, StationUpdate
from democollect.link.scene_sync import HeadsetScene, SceneSync
from democollect.vision.base import ObjectState

RED = ObjectDescriptor("block", (0.04, 0.04, 0.04), (0.85, 0.1, 0.1, 1.0), "red block")
BLUE = ObjectDescriptor("block", (0.04, 0.04, 0.04), (0.1, 0.2, 0.85, 1.0), "blue block")
TARGET = ObjectDescriptor("block", (0.04, 0.04, 0.04), (0.85, 0.1, 0.1, 0.3), "target")


def obj(key: str, x: float = 0.5, visible: bool = True) -> ObjectState:
    return ObjectState(key, Pose([x, 0.0, 0.02]), np.array([0.1, 0.0, 0.0]), np.array([0.0, 0.0, 0.5]), visible)


def sync() -> SceneSync:
    return SceneSync({"red": RED, "blue": BLUE, "target": TARGET})


def keys_of(delta):  # type: ignore[no-untyped-def]
    return [u.key for u in delta.updates], [c.key for c in delta.creates], delta.deletes


def test_update_for_keys_both_sides_know() -> None:
    d = sync().step([obj("red", 0.4), obj("blue", 0.6)], known_keys=["red", "blue"])
    assert keys_of(d) == (["red", "blue"], [], [])
    assert np.allclose(d.updates[0].pose.position, [0.4, 0.0, 0.02])
    assert np.allclose(d.updates[0].velocity, [0.1, 0, 0]) and np.allclose(d.updates[0].angular_velocity, [0, 0, 0.5])


def test_create_for_a_detected_object_the_headset_lacks() -> None:
    d = sync().step([obj("red"), obj("blue")], known_keys=["red"])
    assert keys_of(d) == (["red", "blue"], ["blue"], [])  # created, and placed in the same message
    assert d.creates[0] == ObjectCreate("blue", BLUE)


def test_before_the_first_frame_everything_is_created() -> None:
    d = sync().step({"red": obj("red"), "target": obj("target")}, known_keys=[])
    assert keys_of(d) == (["red", "target"], ["red", "target"], [])


def test_delete_when_an_object_leaves() -> None:
    s = sync()
    assert keys_of(s.step([obj("red")], known_keys=["red", "blue"])) == (["red"], [], ["blue"])
    # not seen any more (visible False) is gone too
    assert keys_of(s.step([obj("red"), obj("blue", visible=False)], known_keys=["red", "blue"])) == (["red"], [], ["blue"])
    # each key once, in the headset's order
    assert s.step([], known_keys=["blue", "red", "blue"]).deletes == ["blue", "red"]


def test_unknown_key_is_answered_with_a_create() -> None:
    # the headset says it knows "red" but also that it got an update for "red" it could not apply
    d = sync().step([obj("red")], known_keys=["red"], unknown_keys=["red"])
    assert keys_of(d) == (["red"], ["red"], [])
    # an unknown key whose object is gone gets a delete, which clears it on the headset
    assert keys_of(sync().step([], known_keys=[], unknown_keys=["red"])) == ([], [], ["red"])


def test_creates_and_deletes_repeat_until_acknowledged() -> None:
    s = sync()
    for _ in range(3):  # the headset's frames still show the old state (messages lost or in flight)
        assert keys_of(s.step([obj("red")], known_keys=["blue"])) == (["red"], ["red"], ["blue"])
    assert keys_of(s.step([obj("red")], known_keys=["red"])) == (["red"], [], [])


def test_descriptors_default_and_undescribed_objects() -> None:
    s = sync()
    d = s.step([obj("red"), obj("mystery")], known_keys=[])
    assert keys_of(d) == (["red"], ["red"], []) and s.undescribed == {"mystery"}
    s.describe("mystery", BLUE)
    assert keys_of(s.step([obj("mystery")], known_keys=[])) == (["mystery"], ["mystery"], [])
    s2 = SceneSync(default=TARGET)
    assert s2.step([obj("any")], known_keys=[]).creates == [ObjectCreate("any", TARGET)]


def test_delta_goes_into_a_station_update() -> None:
    d = sync().step([obj("red")], known_keys=["blue"])
    m = d.apply_to(StationUpdate())
    assert [o.key for o in m.objects] == ["red"] and [c.key for c in m.creates] == ["red"] and m.deletes == ["blue"]


# ---------------------------------------------------------------- the headset side


def update(seq: int, objects=(), creates=(), deletes=()) -> StationUpdate:  # type: ignore[no-untyped-def]
    m = StationUpdate(objects=list(objects), creates=list(creates), deletes=list(deletes))
    m.seq = seq
    return m


def test_headset_applies_deletes_then_creates_then_updates() -> None:
    h = HeadsetScene()
    h.apply(update(1, objects=[ObjectUpdate("red", Pose([0.1, 0, 0]))], creates=[ObjectCreate("red", RED)]))
    assert h.known_keys == ["red"] and np.allclose(h.objects["red"].pose.position, [0.1, 0, 0])
    # delete and re-create in one message: the object exists afterwards, with the new looks
    h.apply(update(2, objects=[ObjectUpdate("red", Pose([0.2, 0, 0]))], creates=[ObjectCreate("red", BLUE)], deletes=["red"]))
    assert h.objects["red"].descriptor == BLUE and h.objects["red"].created_seq == 2
    h.apply(update(3, deletes=["red", "never-had-it"]))
    assert h.known_keys == []


def test_headset_create_for_an_existing_key_replaces_it() -> None:
    h = HeadsetScene()
    h.apply(update(1, objects=[ObjectUpdate("red", Pose([0.1, 0, 0]))], creates=[ObjectCreate("red", RED)]))
    h.apply(update(2, creates=[ObjectCreate("red", TARGET)]))
    assert h.known_keys == ["red"] and h.objects["red"].descriptor == TARGET
    assert h.objects["red"].pose is None  # a fresh object, placed by its next update


def test_headset_reports_updates_for_unknown_keys_until_created() -> None:
    h = HeadsetScene()
    h.apply(update(1, objects=[ObjectUpdate("red", Pose()), ObjectUpdate("blue", Pose())]))
    h.apply(update(2, objects=[ObjectUpdate("red", Pose())]))
    assert h.known_keys == [] and h.unknown_keys == ["red", "blue"]
    s = sync()
    d = s.step([obj("red"), obj("blue")], h.known_keys, h.unknown_keys)
    assert [c.key for c in d.creates] == ["red", "blue"]
    h.apply(d.apply_to(update(3)))
    assert h.known_keys == ["red", "blue"] and h.unknown_keys == []
    h.apply(update(4, objects=[ObjectUpdate("gone", Pose())]))
    h.apply(update(5, deletes=["gone"]))  # a delete clears it as well
    assert h.unknown_keys == []


def test_a_headset_that_lost_its_scene_gets_it_back() -> None:
    # The station still believes (from an old frame) that the headset has "red": it sends an
    # update; the restarted headset reports it unknown; the station creates it.
    s, h = sync(), HeadsetScene()
    d = s.step([obj("red")], known_keys=["red"])
    assert keys_of(d) == (["red"], [], [])
    h.apply(d.apply_to(update(1)))
    assert h.unknown_keys == ["red"]
    h.apply(s.step([obj("red")], h.known_keys, h.unknown_keys).apply_to(update(2)))
    assert h.known_keys == ["red"] and h.objects["red"].pose is not None


def test_an_unknown_key_of_a_gone_object_is_cleared() -> None:
    # Found by test_lossy_link_converges: the headset's frame showing a delete is lost, the
    # object comes back for one update (sent as an update: the station's view is stale), the
    # headset reports it unknown, and the object leaves again. Without a delete for the
    # unknown key, the headset would report it forever.
    s, h = sync(), HeadsetScene()
    h.apply(s.step([obj("red")], []).apply_to(update(1)))
    stale_known = h.known_keys
    h.apply(s.step([], stale_known).apply_to(update(2)))  # delete; the next frame is lost
    h.apply(s.step([obj("red")], stale_known).apply_to(update(3)))  # update for a key it dropped
    assert h.unknown_keys == ["red"]
    h.apply(s.step([], h.known_keys, h.unknown_keys).apply_to(update(4)))
    assert h.unknown_keys == [] and h.known_keys == []


# ---------------------------------------------------------------- both sides, lossy link

KEYS = ["red", "blue", "target"]


@settings(max_examples=100, deadline=None)
@given(
    st.lists(
        st.tuples(st.sets(st.sampled_from(KEYS)), st.booleans(), st.booleans()),  # present keys, down lost, up lost
        min_size=1,
        max_size=25,
    )
)
def test_lossy_link_converges(steps: list[tuple[set[str], bool, bool]]) -> None:
    s, h = sync(), HeadsetScene()
    seen_known: list[str] = []
    seen_unknown: list[str] = []
    seq = 0
    for present, down_lost, up_lost in steps:
        seq += 1
        objs = [obj(k, 0.3 + 0.1 * i) for i, k in enumerate(KEYS) if k in present]
        m = s.step(objs, seen_known, seen_unknown).apply_to(update(seq))
        if not down_lost:
            h.apply(m)
        if not up_lost:
            seen_known, seen_unknown = h.known_keys, h.unknown_keys
        # the headset never holds an object the station never detected
        assert set(h.known_keys) <= set(KEYS)
    # two lossless exchanges later the headset shows exactly what the tracker sees
    final = steps[-1][0]
    objs = [obj(k, 0.3 + 0.1 * i) for i, k in enumerate(KEYS) if k in final]
    for _ in range(2):
        seq += 1
        h.apply(s.step(objs, seen_known, seen_unknown).apply_to(update(seq)))
        seen_known, seen_unknown = h.known_keys, h.unknown_keys
    assert set(h.known_keys) == final and h.unknown_keys == []
    for o in objs:
        assert h.objects[o.key].descriptor == {"red": RED, "blue": BLUE, "target": TARGET}[o.key]
        assert np.allclose(h.objects[o.key].pose.position, o.pose.position)
    # and once in sync, the station sends only updates
    d = s.step(objs, seen_known, seen_unknown)
    assert d.creates == [] and d.deletes == [] and len(d.updates) == len(objs)
