#!/usr/bin/python3
"""Encodes raw RGB frames (bottom row first, as OpenGL reads them) into an animated GIF with Pillow.

    frames_to_gif.py WIDTH HEIGHT FPS FRAMES.rgb OUT.gif

Called by `biped simulate --video` (runtime/src/mujoco/walk_video.cpp); exit 1 with a message on failure.
"""
import sys

from PIL import Image


def main(width, height, fps, frames_path, out_path):
    size = width * height * 3
    with open(frames_path, "rb") as f:
        data = f.read()
    if len(data) == 0 or len(data) % size:
        raise ValueError(f"{frames_path}: {len(data)} bytes is not a whole number of {width} x {height} RGB frames")
    frames = [Image.frombytes("RGB", (width, height), data[i:i + size]).transpose(Image.Transpose.FLIP_TOP_BOTTOM)
              for i in range(0, len(data), size)]
    frames[0].save(out_path, format="GIF", save_all=True, append_images=frames[1:], duration=round(1000 / fps), loop=0)


if __name__ == "__main__":
    try:
        main(int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5])
    except (IndexError, ValueError, OSError) as error:
        print(f"frames_to_gif.py: {error}", file=sys.stderr)
        sys.exit(1)
