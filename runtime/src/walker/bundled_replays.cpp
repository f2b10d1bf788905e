#include "biped/walker/bundled_replays.hpp"

#include "biped/walker/walker_replay.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/rabbit/models.hpp"

namespace biped {

WalkerReplay replay_bundled_walker(const std::string& robot, const std::string& parameters, const WalkSolution& plan,
                                   const WalkerReplayOptions& options) {
  namespace rabbit = bipedgen::rabbit;
  if (robot == rabbit::single_support::Traits::robot)
    return replay_walk<rabbit::single_support::Traits, rabbit::floating::Traits>(load_robot<rabbit::single_support::Traits>(parameters),
                                                                                 plan, options);
  throw bipedgen::InputError("--robot " + robot + ": no MuJoCo replay for it");
}

}  // namespace biped
