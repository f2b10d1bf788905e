#pragma once
// An animation of the replay (`biped simulate --video FILE`): MuJoCo's own
// scene of the walker (floor, soles, links), rendered offscreen through OSMesa
// (headless, no display), with the planned ZMP (red) and the simulated centre
// of pressure (blue) marked on the floor; encoded as a GIF by Pillow
// (runtime/scripts/frames_to_gif.py, Debian's python3-pil), written atomically.
#include <string>

#include "biped/mujoco/walking_simulation.hpp"

namespace biped {

struct VideoOptions {
  int width = 400, height = 260;  // pixels (within MuJoCo's default offscreen buffer, 640 x 480)
  double fps = 20;                // frames per second of simulated time (the replay's frame_period = 1 / fps)
};

// An InputError unless FILE can be written (its directory exists): checked before the replay, so that
// bad input leaves no output.
void check_video_file(const std::string& file);

// tracked: a replay run with options.frame_period = 1 / video.fps. Throws InputError when the file's
// directory cannot be written, std::runtime_error when OSMesa or the encoder fails.
void write_walk_video(const ParameterSet& robot, const Walk& walk, const SimulationResult& tracked, const WalkerContact& contact,
                      const std::string& file, const VideoOptions& video);

}  // namespace biped
