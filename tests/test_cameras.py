"""The OpenCV camera on a real video file (cv2.VideoCapture), the RealSense camera against its fake."""

from __future__ import annotations

import sys

import cv2
import numpy as np
import pytest

from democollect.vision.cameras.base import CameraError
from democollect.vision.cameras.opencv_camera import OpenCVCamera, OpenCVCameraConfig
from democollect.vision.cameras.realsense_camera import INSTALL_HINT, RealSenseCamera, RealSenseCameraConfig
from democollect.vision.tags import TagDetector, tag_image
from tests import fake_pyrealsense2 as fake_rs

W, H, N = 320, 240, 12


@pytest.fixture
def tag_video(tmp_path):
    """An MJPG video whose frame i shows tag i on white, drawn at a known place."""
    path = tmp_path / "tags.avi"
    out = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 30.0, (W, H))
    assert out.isOpened()
    for i in range(N):
        img = np.full((H, W), 255, np.uint8)
        img[60:140, 100:180] = tag_image(i, 10)
        out.write(cv2.cvtColor(img, cv2.COLOR_GRAY2BGR))
    out.release()
    return path


def test_opencv_camera_reads_a_video_file_in_order(tag_video):
    cam = OpenCVCamera(OpenCVCameraConfig("webcam", str(tag_video), fov_deg=60.0))
    cam.connect()
    det = TagDetector()
    seen, stamps = [], []
    for _ in range(N):
        frame = cam.read()
        assert frame.image.shape == (H, W, 3) and frame.image.dtype == np.uint8
        tags = det.detect(frame.image)
        seen.append(tags[0].tag_id)
        stamps.append(frame.t_ns)
        # corners where the tag was drawn (MJPG blurs edges a little)
        assert np.allclose(tags[0].corners.min(axis=0), [99.5, 59.5], atol=1.0)
    assert seen == list(range(N))
    assert stamps == sorted(stamps)
    assert np.isclose(frame.camera_matrix[0, 2], (W - 1) / 2)
    with pytest.raises(CameraError, match="end of the video"):
        cam.read()
    cam.disconnect()
    cam.disconnect()


def test_opencv_camera_async_read_gives_new_frames(tag_video):
    cam = OpenCVCamera(OpenCVCameraConfig("webcam", str(tag_video)))
    cam.connect()
    first = cam.async_read(timeout_ms=30_000)
    second = cam.async_read(timeout_ms=30_000)
    assert second.t_ns > first.t_ns
    # the file ends: async_read reports it instead of hanging
    with pytest.raises(CameraError):
        for _ in range(N + 1):
            cam.async_read(timeout_ms=30_000)
    cam.disconnect()


def test_opencv_camera_errors(tmp_path):
    with pytest.raises(CameraError, match="no such video file"):
        OpenCVCamera(OpenCVCameraConfig("w", str(tmp_path / "missing.avi"))).connect()
    junk = tmp_path / "junk.avi"
    junk.write_bytes(b"not a video")
    with pytest.raises(CameraError, match="cannot open"):
        OpenCVCamera(OpenCVCameraConfig("w", str(junk))).connect()
    with pytest.raises(CameraError, match="not connected"):
        OpenCVCamera(OpenCVCameraConfig("w", 0)).read()


def test_opencv_camera_refuses_a_size_it_does_not_get(tag_video):
    with pytest.raises(CameraError, match="asked for 640x480"):
        OpenCVCamera(OpenCVCameraConfig("w", str(tag_video), width=640, height=480)).connect()


@pytest.fixture
def rs_devices(monkeypatch):
    monkeypatch.setitem(sys.modules, "pyrealsense2", fake_rs)
    monkeypatch.setattr(fake_rs, "DEVICES", [fake_rs.FakeDevice("123456", frames=5)])
    return fake_rs.DEVICES


def test_realsense_missing_sdk_is_a_clear_error(monkeypatch):
    monkeypatch.setitem(sys.modules, "pyrealsense2", None)  # import fails as when not installed
    with pytest.raises(CameraError) as err:
        RealSenseCamera(RealSenseCameraConfig("static")).connect()
    assert str(err.value) == INSTALL_HINT


def test_realsense_reads_frames_and_the_device_intrinsics(rs_devices):
    cam = RealSenseCamera(RealSenseCameraConfig("static", serial_number="123456"))
    cam.connect()
    assert rs_devices[0].started
    k = cam.read().camera_matrix
    assert np.allclose(k, [[576.0, 0, 316.8], [0, 576.576, 241.7], [0, 0, 1]])
    frames = [cam.read() for _ in range(3)]
    assert [int(f.image[0, 0, 0]) for f in frames] == [2, 3, 4]
    assert frames[0].image.shape == (480, 640, 3)
    assert np.allclose(frames[0].dist_coeffs, [0.1, -0.2, 0.001, 0.0005, 0.05])
    assert cam.device_timestamp_ms > 1.0e6
    cam.read()
    with pytest.raises(CameraError, match="didn't arrive"):
        cam.read(timeout_ms=50)  # the device stops delivering
    cam.disconnect()
    assert not rs_devices[0].started
    cam.disconnect()


def test_realsense_async_read(rs_devices):
    cam = RealSenseCamera(RealSenseCameraConfig("static"))
    cam.connect()
    a = cam.async_read(timeout_ms=30_000)
    b = cam.async_read(timeout_ms=30_000)
    assert int(b.image[0, 0, 0]) > int(a.image[0, 0, 0])
    cam.disconnect()
    assert not rs_devices[0].started


def test_realsense_device_choice_and_modes(rs_devices):
    with pytest.raises(CameraError, match="no RealSense '999'"):
        RealSenseCamera(RealSenseCameraConfig("c", serial_number="999")).connect()
    with pytest.raises(CameraError, match="would not start"):
        RealSenseCamera(RealSenseCameraConfig("c", width=320, height=200)).connect()
    rs_devices.append(fake_rs.FakeDevice("777"))
    with pytest.raises(CameraError, match="several RealSense"):
        RealSenseCamera(RealSenseCameraConfig("c")).connect()
    rs_devices.clear()
    with pytest.raises(CameraError, match="no RealSense device"):
        RealSenseCamera(RealSenseCameraConfig("c")).connect()
