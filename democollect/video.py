"""Write RGB frames to an MP4 file that common players open, and read back what a file holds.

PyAV (FFmpeg) encodes H.264 (libx264) in yuv420p — the combination every browser, phone
and desktop player plays — falling back to MPEG-4 Part 2 when this FFmpeg has no
libx264. The moov atom goes first (`+faststart`) so a player can start before the end
of the file arrives. yuv420p needs even sizes: an odd width or height is padded by one
edge pixel.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np

from democollect.errors import DemocollectError

PREFERRED_CODECS = ("libx264", "mpeg4")
PIX_FMT = "yuv420p"


class VideoError(DemocollectError, RuntimeError):
    """The video cannot be written or read."""


@dataclass(frozen=True)
class VideoInfo:
    """What an MP4 file holds (frames counted by decoding)."""

    path: str
    frames: int
    width: int
    height: int
    fps: float
    codec: str
    bytes: int


def available_codec() -> str:
    """The first of PREFERRED_CODECS this PyAV/FFmpeg can encode with."""
    import av

    for name in PREFERRED_CODECS:
        try:
            av.codec.Codec(name, "w")
            return name
        except Exception:  # noqa: BLE001 - av raises UnknownCodecError or ValueError by version
            continue
    raise VideoError(f"this FFmpeg can encode none of {', '.join(PREFERRED_CODECS)}")


def _even(n: int) -> int:
    return n + (n % 2)


class Mp4Writer:
    """Frames (H x W x 3 uint8 RGB, all the same size) in, an MP4 file out.

    The file is written to `path + ".partial"` and renamed at `close`, so a failed or
    aborted video never leaves a broken file at `path`.
    """

    def __init__(self, path: str | Path, fps: float, width: int, height: int, codec: str | None = None,
                 crf: int = 23) -> None:
        import av

        if not (fps > 0 and width > 0 and height > 0):
            raise VideoError(f"need fps, width and height > 0, got {fps}, {width}, {height}")
        self.path = Path(path)
        self.width, self.height = int(width), int(height)
        self.fps = float(fps)
        self.codec = codec or available_codec()
        self.frames = 0
        self._partial = self.path.with_name(self.path.name + ".partial")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            self._container = av.open(str(self._partial), mode="w", format="mp4", options={"movflags": "+faststart"})
        except Exception as e:  # noqa: BLE001 - av.error.* (permissions, bad path)
            raise VideoError(f"cannot write {self.path}: {e}") from None
        self._rate = Fraction(self.fps).limit_denominator(1001)
        self._stream = self._container.add_stream(self.codec, rate=self._rate)
        self._stream.width = _even(self.width)
        self._stream.height = _even(self.height)
        self._stream.pix_fmt = PIX_FMT
        if self.codec == "libx264":
            self._stream.options = {"crf": str(crf), "preset": "veryfast"}
        else:
            self._stream.bit_rate = 2_000_000
        self._closed = False

    def write(self, rgb: np.ndarray) -> None:
        """Append one frame."""
        import av

        if self._closed:
            raise VideoError(f"{self.path}: write after close")
        rgb = np.asarray(rgb)
        if rgb.shape != (self.height, self.width, 3) or rgb.dtype != np.uint8:
            raise VideoError(
                f"{self.path}: frames must be {self.height}x{self.width}x3 uint8, got {rgb.shape} {rgb.dtype}"
            )
        if rgb.shape[0] % 2 or rgb.shape[1] % 2:
            rgb = np.pad(rgb, ((0, rgb.shape[0] % 2), (0, rgb.shape[1] % 2), (0, 0)), mode="edge")
        frame = av.VideoFrame.from_ndarray(np.ascontiguousarray(rgb), format="rgb24").reformat(format=PIX_FMT)
        frame.pts = self.frames
        frame.time_base = 1 / self._rate
        for packet in self._stream.encode(frame):
            self._container.mux(packet)
        self.frames += 1

    def close(self) -> VideoInfo:
        """Flush the encoder, finish the file and move it into place; returns what it holds."""
        if self._closed:
            raise VideoError(f"{self.path}: closed twice")
        self._closed = True
        if self.frames == 0:
            self._container.close()
            self._partial.unlink(missing_ok=True)
            raise VideoError(f"{self.path}: no frames were written")
        for packet in self._stream.encode(None):
            self._container.mux(packet)
        self._container.close()
        os.replace(self._partial, self.path)
        return probe(self.path)

    def abort(self) -> None:
        """Give up: close and delete the partial file (safe after close)."""
        if not self._closed:
            self._closed = True
            try:
                self._container.close()
            except Exception:  # noqa: BLE001 - the file is deleted anyway
                pass
        self._partial.unlink(missing_ok=True)


def probe(path: str | Path) -> VideoInfo:
    """Open an MP4 with PyAV and count its frames by decoding them; VideoError if it does not open."""
    import av

    path = Path(path)
    try:
        with av.open(str(path)) as container:
            if not container.streams.video:
                raise VideoError(f"{path}: no video stream")
            stream = container.streams.video[0]
            frames = sum(1 for _ in container.decode(stream))
            rate = stream.average_rate or stream.guessed_rate
            return VideoInfo(
                path=str(path),
                frames=frames,
                width=stream.codec_context.width,
                height=stream.codec_context.height,
                fps=float(rate) if rate else 0.0,
                codec=stream.codec_context.name,
                bytes=path.stat().st_size,
            )
    except VideoError:
        raise
    except Exception as e:  # noqa: BLE001 - av.error.InvalidDataError and friends
        raise VideoError(f"{path}: not a readable video: {e}") from None


def read_frame(path: str | Path, index: int) -> np.ndarray:
    """Frame `index` of a video as H x W x 3 uint8 RGB (decoded from the start)."""
    import av

    with av.open(str(path)) as container:
        for i, frame in enumerate(container.decode(video=0)):
            if i == index:
                return frame.to_ndarray(format="rgb24")
    raise VideoError(f"{path}: has no frame {index}")
