"""`export --render`: sim camera frames re-rendered at every export frame from the recorded scene.

A sim episode is recorded on the sim clock (its front camera rendered live, every frame
due, at 6 fps); the re-render at the live frames' instants must show what the live frames
show, and the exported video must hold one frame per dataset frame.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("lerobot")
os.environ["HF_HUB_OFFLINE"] = "1"

from democollect.episodes.channels import camera_image_topic  # noqa: E402
from democollect.episodes.foxglove import image_data  # noqa: E402
from democollect.episodes.reader import read_episode  # noqa: E402
from democollect.export import export_lerobot  # noqa: E402
from democollect.export.episode_frames import EpisodeSkip, decode_jpeg  # noqa: E402
from democollect.export.render import (  # noqa: E402
    RenderOptions,
    cameras_to_render,
    parse_camera,
    parse_image_size,
)
from democollect.export.render_pool import RenderPool  # noqa: E402
from democollect.export.scene_track import SceneTrack  # noqa: E402
from democollect.export.synthetic import SyntheticSpec, write_synthetic_episode  # noqa: E402
from democollect.recipes import load_recipe, recipe_from_yaml  # noqa: E402
from democollect.vision.camera_model import encode_jpeg  # noqa: E402

from tests.sim_episodes import record_sim_episode  # noqa: E402

REPO = "test/render"
FPS = 10  # every frame is rendered; fewer frames keep the test short
MAX_MEAN_ABS_DIFF = 2.0  # of 255; the live frame is a JPEG of the same render: about 1.0-1.15 measured


def _mad(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a.astype(np.int16) - b.astype(np.int16)).mean())


@pytest.fixture(scope="module")
def sim_recording(tmp_path_factory) -> Path:
    """One stack_blocks episode recorded on the sim clock, with its front camera rendered live."""
    path = tmp_path_factory.mktemp("sim") / "episode.mcap"
    record_sim_episode(path, load_recipe("stack_blocks"), seed=3, time_limit_s=6.0)
    return path


def _live_records(path: Path) -> list[tuple[int, dict]]:
    return sorted(read_episode(path).topic(camera_image_topic("front")), key=lambda r: r[0])


def _live_frames(path: Path) -> tuple[np.ndarray, list[np.ndarray]]:
    records = _live_records(path)
    return np.array([t for t, _ in records], dtype=np.int64), [decode_jpeg(image_data(m)) for _, m in records]


def test_rerendered_frames_match_the_live_frames_at_the_same_instants(sim_recording: Path) -> None:
    episode = read_episode(sim_recording)
    recipe = recipe_from_yaml(episode.metadata["recipe"])
    times, live = _live_frames(sim_recording)
    assert len(live) >= 20  # 6 s at 6 fps
    track = SceneTrack(episode, recipe.robot.n_joints, recipe.object_keys)
    (front,) = cameras_to_render(recipe, RenderOptions())
    with RenderPool(workers=1) as pool:  # a child process, as the export renders
        again = [images[0] for images in pool.frames(recipe, [front], track.at(times))]
        # The check can fail: the scene of 0.5 s later (the arm moving) is another picture.
        later = [images[0] for images in pool.frames(recipe, [front], track.at(times + 500_000_000))]
    diffs = [_mad(a, b) for a, b in zip(again, live)]
    assert max(diffs) <= MAX_MEAN_ABS_DIFF, diffs
    # ... and more: the same scene, float for float, gives the same render, whose JPEG is the live one's bytes
    assert [encode_jpeg(a) for a in again] == [image_data(m) for _, m in _live_records(sim_recording)]
    shifted = [_mad(a, b) for a, b in zip(later, live)]
    assert max(shifted) > MAX_MEAN_ABS_DIFF, shifted


def _decode_video(path: Path) -> list[tuple[float, np.ndarray]]:
    import av

    with av.open(str(path)) as container:
        stream = container.streams.video[0]
        return [(float(f.pts * stream.time_base), f.to_ndarray(format="rgb24")) for f in container.decode(stream)]


def _videos(root: Path, key: str) -> list[Path]:
    return sorted((root / "videos" / key).rglob("*.mp4"))


def test_export_renders_every_frame_and_each_video_holds_every_frame(sim_recording: Path, tmp_path: Path) -> None:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    extra = parse_camera("side={position: [0.6, -0.9, 0.5], look_at: [0.6, 0.0, 0.05], fov_deg: 50}")
    options = RenderOptions(image_size=(160, 120), cameras=(extra,), workers=2)
    out = tmp_path / "ds"
    copy = tmp_path / "rec" / "again.mcap"  # the same episode twice: two episodes in one video file
    copy.parent.mkdir()
    copy.write_bytes(sim_recording.read_bytes())
    summary = export_lerobot([sim_recording, copy], out, repo_id=REPO, fps=FPS, only="all", render=options)
    assert summary.episodes == 2, summary.skipped_reasons
    ds = LeRobotDataset(REPO, root=out, video_backend="pyav")
    features = ds.meta.features
    assert tuple(features["observation.images.front"]["shape"]) == (120, 160, 3)
    assert tuple(features["observation.images.side"]["shape"]) == (120, 160, 3)
    n = summary.exported[0].frames
    views = json.loads((out / "meta" / "democollect_cameras.json").read_text())["cameras"]
    assert (views["front"]["width"], views["front"]["height"], views["side"]["position"]) == (160, 120, [0.6, -0.9, 0.5])
    assert ds.num_frames == 2 * n and n >= FPS * 5
    for key in ("observation.images.front", "observation.images.side"):
        (video,) = _videos(out, key)
        pts = np.array([t for t, _ in _decode_video(video)])
        assert pts.size == ds.num_frames, (key, pts.size, ds.num_frames)
        assert np.allclose(np.diff(pts), 1 / FPS, atol=1e-3)  # one frame per dataset frame, none held twice
        for e in range(2):  # and each episode's stretch of the file holds its frames
            start = float(ds.meta.episodes[e][f"videos/{key}/from_timestamp"])
            end = float(ds.meta.episodes[e][f"videos/{key}/to_timestamp"])
            assert int(((pts >= start - 1e-4) & (pts < end - 1e-4)).sum()) == n
    # The frames LeRobot's loader gives are the renders of the recorded scene at their frame times
    # (through H.264 at LeRobot's crf 30: a looser bound than the direct check against the live frames).
    episode = read_episode(sim_recording)
    recipe = recipe_from_yaml(episode.metadata["recipe"])
    t0 = int(json.loads((out / "meta" / "democollect.json").read_text())["episodes"]["0"]["frame_0_time_ns"])
    ks = [0, 1, n // 3, n // 2, n - 1]
    times = np.array([t0 + round(k * 1e9 / FPS) for k in ks], dtype=np.int64)
    specs = cameras_to_render(recipe, options)
    with RenderPool(workers=0) as pool:
        direct = list(pool.frames(recipe, specs, SceneTrack(episode, 7, recipe.object_keys).at(times)))
    for k, images in zip(ks, direct):
        for spec, image in zip(specs, images):
            got = (ds[n + k][f"observation.images.{spec.name}"].numpy().transpose(1, 2, 0) * 255).round().astype(np.uint8)
            assert _mad(got, image) < 6, (spec.name, k, _mad(got, image))  # episode 1 (the copy) at frame k


def test_the_default_cli_export_renders_sim_episodes(sim_recording: Path, tmp_path: Path) -> None:
    from click.testing import CliRunner

    from democollect.cli import main

    result = CliRunner().invoke(main, ["export", "--in", str(sim_recording), "--out", str(tmp_path / "ds"),
                                       "--only", "all", "--fps", "5", "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output[result.output.index("{"):])
    info = json.loads((tmp_path / "ds" / "meta" / "info.json").read_text())
    assert info["features"]["observation.images.front"]["shape"] == [240, 320, 3]  # the recipe's size
    (video,) = _videos(tmp_path / "ds", "observation.images.front")
    assert len(_decode_video(video)) == summary["frames"] == info["total_frames"] >= 25  # every frame, 6 s at 5 fps
    # the recipe's camera that is not recorded, at its own size, as an extra viewpoint
    (front, tags) = cameras_to_render(load_recipe("stack_blocks"), RenderOptions(cameras=(parse_camera("tags"),)))
    assert (front.name, front.width, tags.name, tags.width, tags.height) == ("front", 320, "tags", 640, 480)


def test_no_images_exports_a_state_only_dataset(sim_recording: Path, tmp_path: Path) -> None:
    from click.testing import CliRunner

    from democollect.cli import main

    args = ["export", "--in", str(sim_recording), "--only", "all", "--fps", "5", "--json"]
    result = CliRunner().invoke(main, [*args, "--out", str(tmp_path / "ds"), "--no-images"])
    assert result.exit_code == 0, result.output
    info = json.loads((tmp_path / "ds" / "meta" / "info.json").read_text())
    assert not [k for k in info["features"] if k.startswith("observation.images.")]
    assert {"observation.state", "observation.environment_state", "action"} <= set(info["features"])
    assert not list((tmp_path / "ds").rglob("*.mp4"))
    assert info["total_frames"] >= 25  # the same frames as with images (6 s at 5 fps)
    result = CliRunner().invoke(main, [*args, "--out", str(tmp_path / "ds2"), "--no-images", "--image-size", "96x96"])
    assert result.exit_code == 2 and "--no-images" in result.output


def test_real_camera_episodes_keep_their_recorded_frames(tmp_path: Path) -> None:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    hardware = load_recipe("franka_template")
    assert cameras_to_render(hardware, RenderOptions()) is None
    with pytest.raises(EpisodeSkip, match="sim episodes only"):
        cameras_to_render(hardware, RenderOptions(cameras=(parse_camera("side={position: [1, 0, 1], look_at: [0, 0, 0]}"),)))
    # A camera episode of the hardware backend: its flat grey frames are exported as recorded.
    camera = hardware.cameras[0]
    spec = SyntheticSpec(duration_s=1.0, camera=camera.name, width=camera.width, height=camera.height, targets=False)
    write_synthetic_episode(tmp_path / "rec" / "ep.mcap", spec, recipe=hardware)
    summary = export_lerobot([tmp_path / "rec"], tmp_path / "ds", repo_id=REPO, fps=30, render=RenderOptions())
    assert summary.episodes == 1, summary.skipped_reasons
    ds = LeRobotDataset(REPO, root=tmp_path / "ds", video_backend="pyav")
    image = ds[0][f"observation.images.{camera.name}"].numpy()
    assert image.std() * 255 < 3  # flat grey: the recorded frame, not a render of the sim


def test_image_size_and_camera_specs_are_checked() -> None:
    assert parse_image_size("224x224") == (224, 224) and parse_image_size(" 640X480 ") == (640, 480)
    for bad in ("224", "0x10", "axb", "224x224x3", "5000x10"):
        with pytest.raises(ValueError, match="WIDTHxHEIGHT"):
            parse_image_size(bad)
    assert parse_camera("tags").fields is None
    cam = parse_camera("top={position: [0.6, 0, 1.2], look_at: [0.6, 0, 0], up: [1, 0, 0], width: 96, height: 64}")
    spec = cam.spec(load_recipe("stack_blocks"), image_size=(224, 224))
    assert (spec.width, spec.height, spec.up) == (96, 64, [1.0, 0.0, 0.0])  # its own size wins over --image-size
    for bad, why in [("top={position: [0, 0, 1]}", "look_at"), ("top=[1, 2]", "mapping"), ("bad name=x", "name"),
                     ("top={position: [0, 0, 1], look_at: [0, 0, 0], fps: 30}", "fps"),
                     ("top={position: [0, 0], look_at: [0, 0, 0]}", "position")]:
        with pytest.raises(ValueError, match=why):
            parse_camera(bad)
    with pytest.raises(EpisodeSkip, match="no such camera"):
        parse_camera("wrist").spec(load_recipe("stack_blocks"), None)
    with pytest.raises(EpisodeSkip, match="rendered already"):
        cameras_to_render(load_recipe("stack_blocks"), RenderOptions(cameras=(parse_camera("front"),)))


def test_cli_says_render_is_the_default_and_refuses_render_options_without_it(tmp_path: Path) -> None:
    from click.testing import CliRunner

    from democollect.cli import main

    runner = CliRunner()
    help_text = " ".join(runner.invoke(main, ["export", "--help"]).output.split())
    assert "--render / --no-render" in help_text and "the default for sim episodes with cameras" in help_text
    (tmp_path / "x.mcap").write_bytes(b"")
    result = runner.invoke(main, ["export", "--in", str(tmp_path / "x.mcap"), "--out", str(tmp_path / "ds"),
                                  "--no-render", "--image-size", "224x224"])
    assert result.exit_code == 2 and "--no-render" in result.output
    result = runner.invoke(main, ["export", "--in", str(tmp_path / "x.mcap"), "--out", str(tmp_path / "ds"),
                                  "--image-size", "224"])
    assert result.exit_code == 2 and "WIDTHxHEIGHT" in result.output
