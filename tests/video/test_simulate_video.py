"""biped simulate --video: a GIF rendered offscreen (OSMesa) from MuJoCo's scene, headless; read back with Pillow.
Run by ctest simulate_video under /usr/bin/python3 (BIPEDGEN_BIPED: the biped executable)."""
import os
import subprocess

import numpy as np
import pytest
from PIL import Image, ImageSequence

BIPED = os.environ.get("BIPEDGEN_BIPED")
pytestmark = pytest.mark.skipif(not BIPED, reason="BIPEDGEN_BIPED is not set (ctest sets it)")


@pytest.fixture(scope="module")
def gif(tmp_path_factory):
    out = tmp_path_factory.mktemp("video")
    subprocess.run([BIPED, "simulate", "--steps", "1", "--out", str(out / "sim"), "--video", str(out / "walk.gif")],
                   check=True, capture_output=True, timeout=120)
    with Image.open(out / "walk.gif") as image:
        return image.size, [np.asarray(frame.convert("RGB")).astype(int) for frame in ImageSequence.Iterator(image)]


def test_one_frame_every_twentieth_of_a_second_of_the_step(gif):
    size, frames = gif
    assert size == (400, 260)
    assert len(frames) in (28, 29)  # one step of 1.4 s at 20 frames per second


def test_the_robot_moves_across_the_frames(gif):
    _, frames = gif
    changed = np.abs(frames[0] - frames[-1]).sum(axis=2) > 60
    assert changed.mean() > 0.005  # the links moved (the camera follows the hip)


def colour_pixels(frame, colour):
    r, g, b = frame[..., 0], frame[..., 1], frame[..., 2]
    if colour == "red":
        return np.count_nonzero((r > 150) & (g < 80) & (b < 80))
    return np.count_nonzero((b > 150) & (r < 80) & (g < 120))


def test_the_planned_zmp_and_the_centre_of_pressure_are_marked(gif):
    _, frames = gif
    assert all(colour_pixels(f, "red") > 3 for f in frames)  # the planned ZMP, always
    assert sum(colour_pixels(f, "blue") > 3 for f in frames) > len(frames) // 2  # the COP, when the soles carry


def test_a_video_into_a_missing_directory_is_bad_input_and_writes_nothing(tmp_path):
    run = subprocess.run([BIPED, "simulate", "--steps", "1", "--out", str(tmp_path / "sim"), "--video", str(tmp_path / "no" / "w.gif")],
                         capture_output=True, text=True)
    assert run.returncode == 2 and "--video" in run.stderr and "directory does not exist" in run.stderr
    assert not (tmp_path / "sim").exists()
