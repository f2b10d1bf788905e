#include "biped/mujoco/walk_video.hpp"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "biped/mujoco/replay_metrics.hpp"
#include "bipedgen/common/input_error.hpp"

extern char** environ;  // NOLINT: POSIX, for posix_spawn

namespace biped {
namespace {

using Colour = std::array<float, 4>;  // RGBA, 0..1

// An OSMesa context rendering into memory, current for its lifetime: MuJoCo's renderer needs a GL
// context, and OSMesa gives one without a display.
class OffscreenContext {
 public:
  OffscreenContext(int width, int height)
      : buffer_(static_cast<size_t>(width) * height * 4), context_(OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr)) {
    if (context_ == nullptr) throw std::runtime_error("--video: OSMesa could not create an offscreen GL context");
    if (OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height) == 0) {
      OSMesaDestroyContext(context_);
      throw std::runtime_error("--video: OSMesa could not make its context current");
    }
  }
  ~OffscreenContext() { OSMesaDestroyContext(context_); }
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

 private:
  std::vector<unsigned char> buffer_;
  OSMesaContext context_;
};

// MuJoCo's visualiser and renderer for one model, owned (mjv_freeScene, mjr_freeContext).
class SceneRenderer {
 public:
  SceneRenderer(const mjModel* m, int width, int height) : m_(m), viewport_{0, 0, width, height} {
    mjv_defaultScene(&scene_);
    mjv_makeScene(m, &scene_, 1000);
    mjv_defaultOption(&option_);
    mjr_defaultContext(&context_);
    mjr_makeContext(m, &context_, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    if (context_.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("--video: MuJoCo has no offscreen buffer");
    mjv_defaultCamera(&camera_);
    camera_.type = mjCAMERA_FREE;
    camera_.azimuth = 90;  // from the robot's side (-y), looking along +y at the sagittal plane
    camera_.elevation = -12;
  }
  ~SceneRenderer() {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // A fixed camera over the stretch of floor [x0, x1] the walk covers, from the side.
  void frame_walk(double x0, double x1) {
    camera_.lookat[0] = (x0 + x1) / 2;
    camera_.lookat[1] = 0;
    camera_.lookat[2] = 0.7;
    camera_.distance = std::max(3.0, 1.1 * (x1 - x0 + 1.0));  // MuJoCo's 45 deg field of view: the walk and a body length
  }

  // One frame: MuJoCo's scene (floor, soles), the links drawn between MuJoCo's body
  // positions (the walker's bodies carry inertia, not shapes), and a ball on the floor at each
  // marked x; RGB rows, bottom first.
  void render(mjData* d, const StickFrame& links, const std::vector<std::pair<double, const Colour*>>& floor_marks, unsigned char* rgb) {
    mjv_updateScene(m_, d, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
    static constexpr Colour kTorso = {0.55F, 0.55F, 0.6F, 1}, kLeft = {0.95F, 0.65F, 0.2F, 1}, kRight = {0.6F, 0.35F, 0.1F, 1};
    // StickFrame: torso tip, hip, then per leg (left, right) knee, circle centre a, sole centre
    const std::array<std::array<int, 2>, 7> segments = {{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {1, 5}, {5, 6}, {6, 7}}};
    const std::array<const Colour*, 7> colours = {&kTorso, &kLeft, &kLeft, &kLeft, &kRight, &kRight, &kRight};
    for (size_t i = 0; i < segments.size() && scene_.ngeom < scene_.maxgeom; ++i) {
      const auto& a = links.points[static_cast<size_t>(segments[i][0])];
      const auto& b = links.points[static_cast<size_t>(segments[i][1])];
      const double y = colours[i] == &kLeft ? -0.06 : (colours[i] == &kRight ? 0.06 : 0);  // the left leg nearer the camera
      mjvGeom* g = &scene_.geoms[scene_.ngeom++];
      mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, colours[i]->data());
      mjv_makeConnector(g, mjGEOM_CAPSULE, i == 0 ? 0.05 : 0.025, a[0], y, a[1], b[0], y, b[1]);
    }
    for (size_t i = 0; i < floor_marks.size() && scene_.ngeom < scene_.maxgeom; ++i) {
      const auto& [x, colour] = floor_marks[i];
      const std::array<mjtNum, 3> size = {0.03, 0.03, 0.03};
      // on the floor in front of the soles, one row a mark (they are millimetres apart in x)
      const std::array<mjtNum, 3> pos = {x, -0.12 - 0.08 * static_cast<double>(i), 0.03};
      mjv_initGeom(&scene_.geoms[scene_.ngeom++], mjGEOM_SPHERE, size.data(), pos.data(), nullptr, colour->data());
    }
    mjr_render(viewport_, &scene_, &context_);
    mjr_readPixels(rgb, nullptr, viewport_, &context_);
  }

 private:
  const mjModel* m_;
  mjrRect viewport_;
  mjvScene scene_{};
  mjvOption option_{};
  mjvCamera camera_{};
  mjrContext context_{};
};

// The replay's sample at or just before time t.
const SimulationSample& sample_at(const SimulationResult& r, double t) {
  const auto after = std::upper_bound(r.samples.begin(), r.samples.end(), t, [](double v, const SimulationSample& s) { return v < s.t; });
  return after == r.samples.begin() ? *after : *(after - 1);
}

// Runs the encoder (no shell: the paths are arguments); throws with its exit status.
void run_encoder(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));  // NOLINT: posix_spawn's signature
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("--video: cannot run " + args[0] + " (the GIF encoder, Pillow)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("--video: the GIF encoder " + args[1] + " failed");
}

}  // namespace

void check_video_file(const std::string& file) {
  const std::filesystem::path target = std::filesystem::absolute(file);
  if (!std::filesystem::is_directory(target.parent_path())) throw bipedgen::InputError(file, "--video", 0, "its directory does not exist");
  if (std::filesystem::is_directory(target)) throw bipedgen::InputError(file, "--video", 0, "is a directory");
}

void write_walk_video(const ParameterSet& robot, const Walk& walk, const SimulationResult& tracked, const WalkerContact& contact,
                      const std::string& file, const VideoOptions& video) {
  namespace fsys = std::filesystem;
  const fsys::path target = fsys::absolute(file);
  check_video_file(file);
  if (tracked.pose_frames.empty()) throw std::logic_error("write_walk_video: the replay recorded no frames (frame_period 0)");
  const FloatingWalker walker(robot, contact);
  const FloatingConstants k = Floating::constants(params_of(robot));
  mjModel* m = walker.model();
  m->vis.headlight.ambient[0] = m->vis.headlight.ambient[1] = m->vis.headlight.ambient[2] = 0.45F;  // a lit scene, no lights in the MJCF
  m->vis.headlight.diffuse[0] = m->vis.headlight.diffuse[1] = m->vis.headlight.diffuse[2] = 0.6F;
  const DataHandle data = make_data(m);
  mjData* d = data.get();

  const OffscreenContext gl(video.width, video.height);
  SceneRenderer renderer(m, video.width, video.height);
  renderer.frame_walk(walk.samples.front().stance_x, walk.samples.back().stance_x + walk.gait.step_length);
  static constexpr Colour kZmpColour = {0.85F, 0.1F, 0.1F, 1};  // planned ZMP
  static constexpr Colour kCopColour = {0.1F, 0.3F, 0.9F, 1};   // simulated centre of pressure
  const size_t frame_bytes = static_cast<size_t>(video.width) * video.height * 3;
  std::vector<unsigned char> frames(frame_bytes * tracked.pose_frames.size());
  const double b3 = params_of(robot).b3;
  for (size_t f = 0; f < tracked.pose_frames.size(); ++f) {
    const PoseFrame& pose = tracked.pose_frames[f];
    std::copy(pose.qpos.begin(), pose.qpos.end(), d->qpos);
    mj_forward(m, d);
    const SimulationSample& s = sample_at(tracked, pose.t);
    std::vector<std::pair<double, const Colour*>> marks = {{s.zmp_planned, &kZmpColour}};
    if (std::isfinite(s.cop_x)) marks.emplace_back(s.cop_x, &kCopColour);
    renderer.render(d, stick_frame(walker, k, b3, d), marks, frames.data() + f * frame_bytes);
  }

  const fsys::path work = fsys::temp_directory_path() / ("biped_video_" + std::to_string(getpid()));
  fsys::create_directories(work);
  const fsys::path raw = work / "frames.rgb", staged = target.parent_path() / ("." + target.filename().string() + ".tmp.gif");
  try {
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): ostream::write takes char, the pixels are unsigned char
    std::ofstream(raw, std::ios::binary).write(reinterpret_cast<const char*>(frames.data()), static_cast<std::streamsize>(frames.size()));
    run_encoder({BIPED_PYTHON, std::string(BIPED_SCRIPTS_DIR) + "/frames_to_gif.py", std::to_string(video.width),
                 std::to_string(video.height), std::to_string(video.fps), raw.string(), staged.string()});
    fsys::rename(staged, target);
  } catch (...) {
    fsys::remove_all(work);
    fsys::remove(staged);
    throw;
  }
  fsys::remove_all(work);
}

}  // namespace biped
