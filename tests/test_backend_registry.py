"""Backends and camera kinds from registries: typed settings per backend, checked at load, and
an arm of another joint count (registered here, as a new backend would be) recorded,
exported and planned with its own joints.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, ClassVar, Literal

import numpy as np
import pytest
import yaml

from democollect.geometry import Pose
from democollect.recipes import RECIPES_DIR, RecipeError, camera_kinds, load_recipe, parse_recipe, recipe_from_yaml
from democollect.rig import make_rig
from democollect.robots.base import RobotBackend
from democollect.robots.registry import (
    UnknownBackend,
    backend_entry,
    backend_names,
    backend_settings_models,
    make_backend,
    register_backend,
    unregister_backend,
)
from democollect.robots.settings import BackendOptions, Joint, RobotSettings
from democollect.robots.settings_frankapy import FrankaPySettings
from democollect.robots.settings_sim_panda import SimPandaOptions, SimPandaSettings

# --- a six-joint arm, registered the way a new backend registers ----------------------


class SixAxisOptions(BackendOptions):
    """`robot.settings` of the test arm."""

    port: str = "/dev/null"


class SixAxisSettings(RobotSettings):
    """`robot:` of a six-joint arm."""

    JOINTS: ClassVar[tuple[Joint, ...]] = tuple(Joint(f"j{i}", -3.0, 3.0) for i in range(1, 7))

    backend: Literal["six_axis"]
    robot_type: str = "six_axis"
    home_joints: list[float] = [0.0] * 6
    settings: SixAxisOptions = SixAxisOptions()


class _Arm:
    joint_names = tuple(j.name for j in SixAxisSettings.JOINTS)
    joint_limits = np.array([[j.lower, j.upper] for j in SixAxisSettings.JOINTS])

    def __init__(self) -> None:
        self.pose = Pose([0.5, 0.0, 0.3])

    def go_to_pose(self, pose: Pose) -> None:
        self.pose = pose

    def get_pose(self) -> Pose:
        return self.pose

    def get_joint_positions(self) -> np.ndarray:
        return np.zeros(6)

    def get_joint_velocities(self) -> np.ndarray:
        return np.zeros(6)

    def hold(self) -> None:
        pass


class _Gripper:
    max_width = 0.08

    def goto_gripper(self, width: float) -> None:
        self.width = width

    def get_gripper_width(self) -> float:
        return 0.08


class SixAxisBackend:
    name = "six_axis"

    def __init__(self, settings: SixAxisSettings, **context: Any) -> None:
        self.settings = settings
        self.context = context
        self.arm = _Arm()
        self.gripper = _Gripper()
        self.closed = False

    def advance(self, dt: float) -> None:
        pass

    def close(self) -> None:
        self.closed = True


@pytest.fixture
def six_axis():
    register_backend("six_axis", SixAxisSettings, SixAxisBackend)
    yield
    unregister_backend("six_axis")


def _stack_blocks(**robot: Any) -> dict:
    data = yaml.safe_load((RECIPES_DIR / "stack_blocks.yaml").read_text())
    data["robot"] = robot
    return data


def _error(data: dict) -> str:
    with pytest.raises(RecipeError) as err:
        parse_recipe(data, "r.yaml")
    return str(err.value)


# --- the registry ---------------------------------------------------------------------


def test_builtin_backends_are_registered() -> None:
    assert {"sim_panda", "frankapy"} <= set(backend_names())
    assert {SimPandaSettings, FrankaPySettings} <= set(backend_settings_models())
    assert backend_entry("sim_panda").simulated and not backend_entry("frankapy").simulated
    with pytest.raises(UnknownBackend, match="unknown robot backend 'ur5'.*frankapy, sim_panda"):
        backend_entry("ur5")


def test_registration_is_checked() -> None:
    with pytest.raises(ValueError, match=r"backend must be Literal\['other'\]"):
        register_backend("other", SixAxisSettings, SixAxisBackend)
    with pytest.raises(TypeError, match="must subclass RobotSettings"):
        register_backend("six_axis", dict, SixAxisBackend)  # type: ignore[arg-type]
    class OtherSimPanda(SimPandaSettings):
        pass

    with pytest.raises(ValueError, match="'sim_panda' is already registered"):
        register_backend("sim_panda", OtherSimPanda, SixAxisBackend)
    assert backend_entry("sim_panda").settings_model is SimPandaSettings


def test_each_backend_has_its_own_settings() -> None:
    sim = parse_recipe(_stack_blocks(backend="sim_panda", settings={"ik_hz": 90, "finger_force": 25}))
    assert isinstance(sim.robot, SimPandaSettings) and isinstance(sim.robot.settings, SimPandaOptions)
    assert sim.robot.settings.ik_hz == 90.0 and sim.robot.settings.finger_force == 25.0
    assert sim.robot.settings.get("solver_iterations", 20) == 20  # unset: the caller's default
    assert sim.robot.joint_names == tuple(f"panda_joint{i}" for i in range(1, 8)) and sim.robot.n_joints == 7
    assert sim.robot.joint_limits.shape == (7, 2)
    assert "robot.settings.ros_topic: unknown field" in _error(_stack_blocks(backend="sim_panda", settings={"ros_topic": "x"}))
    assert "robot.settings.ik_hz: Input should be a valid number" in _error(
        _stack_blocks(backend="sim_panda", settings={"ik_hz": "fast"}))
    assert "robot.hand: Input should be 'parallel'" in _error(_stack_blocks(backend="sim_panda", hand="five_finger"))
    msg = _error(_stack_blocks(backend="sim_panda", home_joints=[0.0] * 6))
    assert "robot.home_joints" in msg and "6 values; this backend's arm has 7 joints" in msg


def test_unknown_or_missing_backend_lists_the_registered_ones() -> None:
    msg = _error(_stack_blocks(backend="ur5_magic"))
    assert "robot.backend: no robot backend 'ur5_magic' is implemented (registered: frankapy, sim_panda" in msg
    msg = _error(_stack_blocks(robot_type="panda"))
    assert "robot.backend: field required (missing); one of: frankapy, sim_panda" in msg


def test_stored_recipe_keeps_only_the_settings_written() -> None:
    """A recording's recipe swapped to another backend still loads (replay of a sim episode as hardware)."""
    r = parse_recipe(_stack_blocks(backend="sim_panda", settings={"ik_hz": 90}))
    stored = yaml.safe_load(r.to_yaml())
    assert stored["robot"]["settings"] == {"ik_hz": 90.0}
    plain = load_recipe("stack_blocks").to_yaml()
    hardware = recipe_from_yaml(plain.replace("backend: sim_panda", "backend: frankapy"))
    assert isinstance(hardware.robot, FrankaPySettings) and hardware.robot.settings.pose_duration_s == 1000.0


def test_camera_kinds() -> None:
    assert camera_kinds() == ["opencv", "realsense", "sim"]
    data = _stack_blocks(backend="sim_panda")
    data["cameras"][0]["kind"] = "kinect"
    assert "cameras.0.kind: no camera kind 'kinect' is implemented (registered: opencv, realsense, sim)" in _error(data)
    data["cameras"][0].pop("kind")  # the default kind: sim
    data["cameras"][0]["width"] = -5
    assert "cameras.0.width: Input should be greater than 0" in _error(data)
    data["cameras"][0]["width"] = 320
    data["cameras"][0]["device"] = None  # what recipes stored in older recordings have
    assert parse_recipe(data).cameras[0].kind == "sim"


def test_shipped_recipes_name_only_implemented_cameras() -> None:
    for path in RECIPES_DIR.glob("*.yaml"):
        assert all(c.kind in camera_kinds() for c in load_recipe(path).cameras)


# --- a new backend: one module's worth of code and its registration -------------------


def test_a_registered_backend_loads_and_builds(six_axis) -> None:
    data = _stack_blocks(backend="six_axis", settings={"port": "/dev/ttyACM0"})
    data["cameras"] = []
    recipe = parse_recipe(data)
    assert isinstance(recipe.robot, SixAxisSettings) and recipe.robot.n_joints == 6
    assert "robot.settings.speed: unknown field" in _error({**data, "robot": {"backend": "six_axis", "settings": {"speed": 1}}})
    assert "robot.home_joints" in _error({**data, "robot": {"backend": "six_axis", "home_joints": [0.0] * 7}})
    backend = make_backend(recipe, clock=123)
    assert isinstance(backend, RobotBackend) and backend.context == {"clock": 123}
    rig = make_rig(recipe)
    assert isinstance(rig.backend, SixAxisBackend) and rig.backend.settings.settings.port == "/dev/ttyACM0"
    assert rig.tracker.update(0.0) == [] and rig.success is None
    rig.close()
    assert rig.backend.closed


def test_a_sim_camera_on_hardware_is_an_error(six_axis) -> None:
    recipe = parse_recipe(_stack_blocks(backend="six_axis"))  # stack_blocks has a sim camera
    with pytest.raises(RecipeError, match="camera 'front' is of kind 'sim'.*cannot provide frames"):
        make_rig(recipe)
    rig = make_rig(recipe, cameras=False)  # nothing recorded: nothing to provide
    rig.close()


def test_six_joint_recording_exports_and_plans(six_axis, tmp_path: Path) -> None:
    pytest.importorskip("lerobot")
    from democollect.episodes.channels import ROBOT_STATE
    from democollect.export import export_lerobot
    from democollect.export.features import STATE
    from democollect.export.synthetic import SyntheticSpec, write_synthetic_episode
    from democollect.replay.dataset import plan_from_dataset
    from democollect.replay.mcap_plan import plan_from_mcap

    data = _stack_blocks(backend="six_axis")
    data["cameras"] = []
    recipe = parse_recipe(data)
    rec = tmp_path / "rec"
    truth = write_synthetic_episode(rec / "six.mcap", SyntheticSpec(duration_s=1.0, camera_hz=0, bad_state_every=5), recipe)
    assert truth.state.shape[1] == 8 + 6

    plan = plan_from_mcap(rec / "six.mcap")
    assert plan.start_joints is not None and plan.start_joints.shape == (6,)
    np.testing.assert_allclose(plan.start_joints, truth.state[0, 8:])

    out = tmp_path / "ds"
    summary = export_lerobot([rec], out, repo_id="test/six", fps=30)
    assert summary.episodes == 1 and summary.exported[0].dropped[ROBOT_STATE] > 0  # a joint short: malformed
    info = json.loads((out / "meta" / "info.json").read_text())
    assert info["features"][STATE]["shape"] == [14]
    assert info["features"][STATE]["names"][-6:] == [f"joint_{i}.pos" for i in range(1, 7)]
    side = json.loads((out / "meta" / "democollect.json").read_text())
    assert len(side["episodes"]["0"]["joints"]) == 6
    replay = plan_from_dataset(out, 0)
    assert replay.start_joints is not None and replay.start_joints.shape == (6,)


def test_joint_count_mismatch_is_explained(six_axis, tmp_path: Path) -> None:
    """A recording whose joint vectors do not fit the recipe's backend is skipped, saying so."""
    pytest.importorskip("lerobot")
    from democollect.episodes.reader import iter_messages, read_episode
    from democollect.episodes.recorder import Recorder
    from democollect.export import ExportError, export_lerobot
    from democollect.export.synthetic import SyntheticSpec, write_synthetic_episode

    data = _stack_blocks(backend="six_axis")
    data["cameras"] = []
    rec = tmp_path / "rec"
    write_synthetic_episode(rec / "seven.mcap", SyntheticSpec(duration_s=0.5, camera_hz=0), load_recipe("stack_blocks"))
    path = rec / "seven.mcap"
    # the same streams, but the stored recipe says six joints
    meta = read_episode(path).metadata
    six = rec / "six.mcap"
    out_rec = Recorder(six, {**meta, "recipe": parse_recipe(data).to_yaml()}, fsync_interval_s=None)
    for m in iter_messages(path):
        out_rec.log(m.topic, m.message, m.log_time_ns, m.publish_time_ns)
    assert out_rec.close().complete
    path.unlink()
    with pytest.raises(ExportError, match="joint_positions have 7 values; the recipe's six_axis backend has 6 joints"):
        export_lerobot([rec], tmp_path / "ds", repo_id="test/mismatch")
