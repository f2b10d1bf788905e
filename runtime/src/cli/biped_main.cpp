// biped: the runtime's command line.
//   biped eval --model NAME --params FILE --q v,.. --qd v,.. [--qdd v,..]
//   biped gait [--params FILE] [--gait FILE] --out DIR        (the bundled robot and gait when omitted)
//   biped optimize [--robot NAME] [--params FILE] [--problem FILE] [--sweep FROM:TO:STEP] [--from-scripted [--gait FILE]] --out DIR
//                  (bundled robot and problem when omitted)
//   biped simulate [--params FILE] [--gait FILE] [--plan DIR] --out DIR [--steps N] [--bandwidth W] [--timestep H]
//                  [--contact-timeconst T] [--controller mujoco|generated] [--split motion|plan] [--true-params FILE] [--push T,F[,D]]
//   biped simulate --plan DIR --passive [--params FILE] --out DIR [--steps N] [--timestep H] [--contact-timeconst T]
//   biped passive [--robot compass_gait] [--params FILE] --slope DEG [--guess FILE] | --slope-sweep FROM:TO:STEP [--guess FILE] --out DIR
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "biped/cli/eval_command.hpp"
#include "biped/io/gait_file.hpp"
#include "biped/io/gait_output.hpp"
#include "biped/io/optimised_gait_output.hpp"
#include "biped/io/optimised_gait_plots.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/io/passive_output.hpp"
#include "biped/io/plan_file.hpp"
#include "biped/io/problem_file.hpp"
#include "biped/io/sweep_output.hpp"
#include "biped/optimize/optimize_step.hpp"
#include "biped/passive/gait_search.hpp"
#include "biped/planning/walk.hpp"
#include "biped/walker/bundled_walkers.hpp"
#ifdef BIPED_HAVE_MUJOCO
#include "biped/walker/bundled_replays.hpp"
#include "biped/walker/walker_replay_output.hpp"
#endif
#include "biped/walker/walk_output.hpp"
#include "biped/walker/walk_plots.hpp"
#include "bipedgen/common/exit_policy.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/common/yaml_reader.hpp"
#ifdef BIPED_HAVE_MUJOCO
#include <mujoco/mujoco.h>

#include "biped/io/passive_plan_file.hpp"
#include "biped/io/passive_simulation_output.hpp"
#include "biped/io/simulation_output.hpp"
#include "biped/mujoco/passive_replay.hpp"
#include "biped/mujoco/walk_replay.hpp"
#ifdef BIPED_HAVE_VIDEO
#include "biped/mujoco/walk_video.hpp"
#endif

namespace {
// MuJoCo prints its warnings on stdout (and into MUJOCO_LOG.TXT): stdout carries the JSON.
void mujoco_warning_to_stderr(const char* message) { std::cerr << "biped: MuJoCo: " << message << "\n"; }
// MuJoCo's errors end the process (its handler must not return): say so on stderr, exit 1 (the
// exit policy's "anything else"); no output file has been written yet (they are written last, atomically).
[[noreturn]] void mujoco_error_to_stderr(const char* message) {
  std::cerr << "biped: MuJoCo error: " << message << "\n";
  std::exit(bipedgen::kExitFailure);
}

// biped simulate --passive (docs/passive.md#the-mujoco-replay): biped passive's gait in MuJoCo, no torque.
// The timestep and contact time constant when given (the replay's own defaults otherwise).
int simulate_passive(const std::string& plan_dir, const std::string& params, int steps, std::optional<double> timestep,
                     std::optional<double> timeconst, const std::string& out) {
  namespace pw = biped::passive;
  const pw::PassivePlan plan = pw::load_passive_plan(plan_dir);
  const pw::Params p = pw::load_compass_parameters(params);
  pw::check_plan_matches_robot(plan, p, params);
  pw::ReplayOptions options;
  options.steps = steps;
  options.timestep = timestep.value_or(options.timestep);
  options.contact_timeconst = timeconst.value_or(options.contact_timeconst);
  const pw::PassiveReplay replay = pw::replay_passive(p, plan.slope_deg * std::numbers::pi / 180, plan.fixed_point, options);
  const auto files = pw::write_passive_simulation(plan, options, replay, out);
  std::cout << pw::passive_simulation_summary(plan, options, replay).dump(2) << "\n";
  if (replay.fell)
    std::cerr << fmt::format("biped: the passive walker fell after {} of {} steps, at {:.3f} s: {}\n", replay.steps.size(), steps,
                             replay.fell_at, replay.fell_why);
  for (const std::string& f : files) std::cerr << "wrote " << f << "\n";
  return 0;
}
}  // namespace
#endif

namespace {
// biped optimize --robot NAME for a robot of the generic core (docs/walker.md).
int optimize_walker(const std::string& robot, std::string params, std::string problem, bool paper_options, int replay_steps,
                    const std::string& out) {
  const biped::BundledWalker* walker = biped::find_bundled_walker(robot);
  if (walker == nullptr) {
    std::string known = "paper_biped";
    for (const biped::BundledWalker& w : biped::bundled_walkers()) known += ", " + w.name;
    throw bipedgen::InputError(fmt::format("--robot {}: no such robot (known: {})", robot, known));
  }
  if (paper_options)
    throw bipedgen::InputError(fmt::format("--robot {}: --sweep and --from-scripted are the paper robot's options", robot));
  const auto bundled = [](std::string& file, const std::string& name, const char* what) {
    if (!file.empty()) return;
    file = std::string(BIPED_CONFIG_DIR) + "/" + name;
    std::cerr << "biped: using the bundled " << what << " " << file << "\n";
  };
  bundled(params, walker->parameter_file, "robot");
  bundled(problem, walker->problem_file, "problem");
  const biped::InputText parameters{bipedgen::read_text_file(params, "parameter file"), params},
      problem_text{bipedgen::read_text_file(problem, "problem file"), problem};
  const biped::WalkSolution step = walker->optimize(parameters, problem_text, [&] {
    std::filesystem::create_directories(out);
    const std::string log = (std::filesystem::path(out) / "ipopt.log").string();
    std::cerr << "biped: IPOPT's output goes to " << log << "\n";
    return log;
  });
  nlohmann::ordered_json summary = biped::walk_summary_json(step);
  std::vector<std::string> files;
  if (replay_steps > 0) {
#ifdef BIPED_HAVE_MUJOCO
    biped::WalkerReplayOptions options;
    options.steps = replay_steps;
    options.friction = step.friction;
    const biped::WalkerReplay replay = biped::replay_bundled_walker(robot, params, step, options);
    summary["replay"] = biped::walker_replay_summary_json(replay, options);
    files = biped::write_walker_replay(replay, options, out);
#else
    throw bipedgen::InputError("--replay: this biped was built without MuJoCo");
#endif
  }
  for (const std::string& f : biped::write_walk_solution(step, summary, out)) files.push_back(f);
  for (std::string& f : biped::render_walk_plots(step, out)) files.push_back(std::move(f));
  std::cout << summary.dump(2) << "\n";
  for (const std::string& f : files) std::cerr << "wrote " << f << "\n";
  return 0;
}

// biped passive (docs/passive.md): everything solved before anything is written.
int passive_command(const std::string& robot, std::string params, bool params_given, bool slope_given, double slope_deg,
                    const std::string& guess_file, const std::string& sweep, const std::string& out) {
  namespace pw = biped::passive;
  if (robot != pw::stance_view::Traits::robot)
    throw bipedgen::InputError(
        fmt::format("--robot {}: biped passive walks a robot with no motor whose floating view declares the heel-strike contact "
                    "(impact_and_swap) and whose single_support view carries it: {}",
                    robot, pw::stance_view::Traits::robot));
  if (slope_given == !sweep.empty())
    throw bipedgen::InputError("biped passive: give --slope DEG or --slope-sweep FROM:TO:STEP (one of them)");
  if (!params_given) {
    params = std::string(BIPED_CONFIG_DIR) + "/compass_gait.yaml";
    std::cerr << "biped: using the bundled robot " << params << "\n";
  }
  const pw::Params p = pw::load_compass_parameters(params);
  std::optional<pw::Section> guess;
  if (!guess_file.empty()) guess = pw::load_guess(guess_file);
  const std::vector<double> slopes = sweep.empty() ? std::vector<double>{} : pw::sweep_slopes(sweep, "--slope-sweep");
  const auto clock = std::chrono::steady_clock::now;
  if (sweep.empty()) {
    const auto t0 = clock();
    const pw::Gait gait = pw::passive_gait(p, slope_deg, guess, guess_file);
    const double seconds = std::chrono::duration<double>(clock() - t0).count();
    std::cerr << fmt::format("biped: period-one gait at {} deg in {} Newton iterations, {:.2f} s\n", slope_deg, gait.iterations, seconds);
    if (gait.step.liftoff_speed < 0 || gait.step.impulse_normal <= 0)
      std::cerr << fmt::format(
          "biped: warning: at heel strike the slope pulls (impulse {:.3g} N s along its normal) or the old stance "
          "foot moves into it ({:.3g} m/s): not a physical gait of this model\n",
          gait.step.impulse_normal, gait.step.liftoff_speed);
    const auto files = pw::write_gait(gait, out);
    std::cout << pw::summary_json(gait).dump(2) << "\n";
    for (const std::string& f : files) std::cerr << "wrote " << f << "\n";
    return 0;
  }
  std::vector<pw::SweepPoint> points;
  std::string stopped;
  std::optional<pw::Section> start = guess;
  for (size_t i = 0; i < slopes.size(); ++i) {
    std::string why;
    const auto t0 = clock();
    auto gait = pw::find_gait(p, slopes[i], start, why);
    const double seconds = std::chrono::duration<double>(clock() - t0).count();
    if (!gait) {
      stopped = fmt::format("no period-one gait at {:g} deg (continued from {}): {}", slopes[i],
                            points.empty() ? "the guess" : fmt::format("{:g} deg", points.back().slope_deg), why);
      break;
    }
    double largest = 0;
    for (const auto& e : gait->eigenvalues) largest = std::max(largest, std::abs(e));
    std::cerr << fmt::format("biped: [{}/{}] {:g} deg: max |eigenvalue| {:.4f} ({}), {} iterations, {:.2f} s\n", i + 1, slopes.size(),
                             slopes[i], largest, gait->stable ? "stable" : "unstable", gait->iterations, seconds);
    start = pw::Walker::reduce(gait->fixed_point);
    points.push_back({slopes[i], std::move(*gait)});
  }
  if (points.empty()) throw bipedgen::InputError("biped passive --slope-sweep " + sweep + ": " + stopped);
  if (!stopped.empty()) std::cerr << "biped: the sweep stops: " << stopped << "\n";
  for (size_t i = 1; i < points.size(); ++i)
    if (points[i].gait.stable != points[i - 1].gait.stable)
      std::cerr << fmt::format("biped: stability {} between {:g} and {:g} deg\n", points[i].gait.stable ? "gained" : "lost",
                               points[i - 1].slope_deg, points[i].slope_deg);
  const auto files = pw::write_sweep(points, stopped, out);
  std::cout << pw::sweep_summary_json(points, stopped).dump(2) << "\n";
  for (const std::string& f : files) std::cerr << "wrote " << f << "\n";
  return 0;
}

int biped_main(int argc, char** argv) {
  CLI::App app{"biped: dynamics, gait and ZMP of the rolling-foot biped, on the generated models", "biped"};
  app.require_subcommand(1);
  biped::EvalRequest request;
  std::string params;
  std::vector<double> qdd;
  CLI::App* eval = app.add_subcommand("eval", "H, c, G, T, P (and x_zmp with --qdd) at one state, as JSON");
  eval->add_option("--model", request.model, "stance_torso, swing or full_ss")->required();
  eval->add_option("--params", params, "parameter file (YAML, the paper's symbols)")->required();
  eval->add_option("--q", request.q, "coordinates, comma-separated")->required()->delimiter(',');
  eval->add_option("--qd", request.qd, "velocities, comma-separated")->required()->delimiter(',');
  CLI::Option* qdd_option = eval->add_option("--qdd", qdd, "accelerations, comma-separated")->delimiter(',');
  std::string gait_file, out_dir;
  CLI::App* gait = app.add_subcommand("gait", "plan a walk: lower body, periodic torso balance, ZMP, torques; CSV, JSON, plots");
  CLI::Option* gait_params = gait->add_option("--params", params, "parameter file (YAML, the paper's symbols; default: the bundled robot)");
  CLI::Option* gait_gait = gait->add_option("--gait", gait_file, "gait file (YAML; default: the bundled gait)");
  gait->footer("Example: biped gait --out walk/   (the bundled robot and gait; or --params my_robot.yaml --gait my_gait.yaml)");
  gait->add_option("--out", out_dir, "output directory")->required();
  std::string problem_file, opt_out;
  CLI::App* optimize =
      app.add_subcommand("optimize", "the least-effort periodic step at a speed (IPOPT on the generated model); CSV, JSON");
  CLI::Option* opt_params =
      optimize->add_option("--params", params, "parameter file (YAML, the paper's symbols; default: the bundled robot)");
  CLI::Option* opt_problem = optimize->add_option("--problem", problem_file, "problem file (YAML; default: the bundled optimize.yaml)");
  optimize->add_option("--out", opt_out, "output directory (gait.csv, summary.json, ipopt.log)")->required();
  std::string opt_robot = "paper_biped";
  optimize
      ->add_option("--robot", opt_robot,
                   "the robot: paper_biped (the paper's, with every option below) or a robot of the generic core (rabbit), with "
                   "its bundled <robot>.yaml parameters and <robot>_walk.yaml problem unless --params, --problem")
      ->capture_default_str();
  int replay_steps = 0;
  optimize
      ->add_option("--replay", replay_steps,
                   "a robot of the generic core: replay the step N times in MuJoCo, legs swapped, on virtual constraints "
                   "(simulation.csv, simulation_summary.json; summary.json's replay)")
      ->check(CLI::Range(1, 1000));
  std::string sweep_range;
  optimize->add_option("--sweep", sweep_range,
                       "FROM:TO:STEP (m/s): solve at each speed, warm-started from the last feasible one; DIR gets sweep.csv, "
                       "sweep_summary.json, the figure sweep_cost and each feasible step in speed_<v>/");
  bool from_scripted = false;
  optimize->add_flag("--from-scripted", from_scripted,
                     "start from the scripted gait (biped gait's walk of --gait) instead of the cold guess; the problem must ask "
                     "for its speed, step length and double-support fraction; summary.json gets its cost and the ratio");
  CLI::Option* opt_gait = optimize->add_option("--gait", gait_file, "gait file of --from-scripted (YAML; default: the bundled gait)");
  optimize->footer(
      "Example: biped optimize --out brisk/   (the bundled robot and problem: 0.7 m/s)\n"
      "         biped optimize --sweep 0.1:1.0:0.1 --out sweep/\n"
      "         biped optimize --problem runtime/config/optimize_scripted_point.yaml --from-scripted --out paper_point/");
#ifdef BIPED_HAVE_MUJOCO
  std::string sim_out;
  int sim_steps = 10;
  biped::SimulationOptions sim_options;
  CLI::App* simulate = app.add_subcommand("simulate", "replay the planned walk in MuJoCo with contacts (and with the torso fixed)");
  CLI::Option* sim_params =
      simulate->add_option("--params", params, "parameter file (YAML, the paper's symbols; default: the bundled robot)");
  CLI::Option* sim_gait = simulate->add_option("--gait", gait_file, "gait file (YAML; default: the bundled gait)");
  simulate->footer("Example: biped simulate --out replay/ --steps 10 --controller generated");
  simulate->add_option("--out", sim_out, "output directory")->required();
  std::string plan_dir;
  simulate->add_option("--plan", plan_dir,
                       "replay the step in DIR/gait.csv (of biped gait or biped optimize), legs swapped every step, instead of "
                       "planning one; the gait file then gives only the sole length and the sample period");
  bool sim_passive = false;
  simulate->add_flag("--passive", sim_passive,
                     "with --plan DIR of biped passive: replay its passive gait (the compass gait) from its fixed point with no "
                     "torque, on the slope; --params is then the compass gait's (default: the bundled compass_gait.yaml)");
  simulate->add_option("--steps", sim_steps, "steps to walk")->capture_default_str()->check(CLI::Range(1, 1000));
  simulate->add_option("--bandwidth", sim_options.gains.omega, "tracking bandwidth (rad/s): the error dynamics' natural frequency")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 200.0));
  const std::map<std::string, biped::ControllerKind> controllers = {{"mujoco", biped::ControllerKind::mujoco_inverse_dynamics},
                                                                    {"generated", biped::ControllerKind::generated}};
  simulate
      ->add_option("--controller", sim_options.controller,
                   "motor forces by inverse dynamics in MuJoCo's model, or from the generated model")
      ->transform(CLI::CheckedTransformer(controllers, CLI::ignore_case))
      ->capture_default_str();
  const std::map<std::string, biped::DoubleSupportSplit> splits = {{"motion", biped::DoubleSupportSplit::commanded_motion},
                                                                   {"plan", biped::DoubleSupportSplit::plan}};
  CLI::Option* sim_split =
      simulate
          ->add_option("--split", sim_options.split,
                       "double support's split of the ground reaction between the soles: by the ZMP of the commanded motion "
                       "(default with --gait and with the generated controller), or as the plan's kappa column says: which soles carry and "
                       "their shares of the horizontal force (default with --plan; the mujoco controller only)")
          ->transform(CLI::CheckedTransformer(splits, CLI::ignore_case));
  CLI::Option* sim_timeconst =
      simulate
          ->add_option("--contact-timeconst", sim_options.contact.contact_timeconst,
                       "the soles' contact stiffness as MuJoCo's solref time constant (s; at least 2 timesteps; --passive: 5e-4)")
          ->capture_default_str()
          ->check(CLI::Range(1e-4, 0.1));
  std::vector<double> push;
  simulate->add_option("--push", push, "a push: time (s), horizontal force on the torso (N, + forward), duration (s; 0.1 if left out)")
      ->delimiter(',')
      ->expected(2, 3);
  std::string true_params;
  simulate->add_option("--true-params", true_params,
                       "the robot MuJoCo simulates, if not --params (a model error: masses, inertias, centres of mass)");
#ifdef BIPED_HAVE_VIDEO
  std::string video_file;
  biped::VideoOptions video;
  simulate->add_option("--video", video_file, "also write an animation of the replay (GIF: MuJoCo's scene, offscreen)");
#endif
  CLI::Option* sim_timestep = simulate->add_option("--timestep", sim_options.contact.timestep, "MuJoCo timestep (s; --passive: 5e-5)")
                                  ->capture_default_str()
                                  ->check(CLI::Range(1e-5, 2e-3));
#endif
  std::string passive_robot = "compass_gait", passive_guess, passive_sweep, passive_out;
  double passive_slope = 0;
  CLI::App* passive =
      app.add_subcommand("passive", "the compass gait's passive walk down a slope: period-one gait, its stability; CSV, JSON");
  passive->add_option("--robot", passive_robot, "the passive walker (its generated single_support and floating views)")
      ->capture_default_str();
  CLI::Option* passive_params =
      passive->add_option("--params", params, "parameter file (YAML: m, mh, a, b, g; default: the bundled compass_gait.yaml)");
  CLI::Option* passive_slope_option = passive->add_option("--slope", passive_slope, "slope (deg, downhill towards +x)");
  passive->add_option("--guess", passive_guess,
                      "start of Newton (YAML or JSON: the state just after heel strike by coordinate name, e.g. a summary.json)");
  passive->add_option("--slope-sweep", passive_sweep,
                      "FROM:TO:STEP (deg): continuation in the slope, each gait the next one's guess; DIR gets sweep.csv, "
                      "sweep_summary.json and the figure sweep_eigenvalues");
  passive->add_option("--out", passive_out, "output directory")->required();
  passive->footer("Example: biped passive --slope 3 --out walk3/\n         biped passive --slope-sweep 1:6:0.5 --out sweep/");
  eval->footer("Example: biped eval --model full_ss --params runtime/config/robot.yaml --q 0,0.1,0,0,-0.1 --qd 0,0,0,0,0 --qdd 0,0,0,0,0");
  app.footer("Example: biped gait --out walk/   (biped <command> --help for each command's options)");
  return bipedgen::run_command_line(app, argc, argv, [&] {
    // the bundled files when --params / --gait are left out, named on stderr
    const auto bundled = [](std::string& file, const CLI::Option* given, const char* name, const char* what) {
      if (given != nullptr && given->count() > 0) return;
      file = std::string(BIPED_CONFIG_DIR) + "/" + name;
      std::cerr << "biped: using the bundled " << what << " " << file << "\n";
    };
    if (gait->parsed()) {
      bundled(params, gait_params, "robot.yaml", "robot");
      bundled(gait_file, gait_gait, "gait.yaml", "gait");
    }
    if (eval->parsed()) {
      request.parameters = biped::load_parameters(params);
      if (qdd_option->count() > 0) request.qdd = qdd;
      const std::string text = biped::evaluate(request).dump();
      std::cout << text << "\n";
    }
    if (gait->parsed()) {
      const biped::Walk walk = biped::plan_walk(biped::load_parameters(params), biped::load_gait(gait_file));
      const auto files = biped::write_walk(walk, out_dir);
      std::cout << biped::summary_json(walk).dump(2) << "\n";
      for (const std::string& f : files) std::cerr << "wrote " << f << "\n";
    }
    if (optimize->parsed() && opt_robot != "paper_biped")
      return optimize_walker(opt_robot, opt_params->count() > 0 ? params : "", opt_problem->count() > 0 ? problem_file : "",
                             !sweep_range.empty() || from_scripted, replay_steps, opt_out);
    if (optimize->parsed() && replay_steps > 0)
      throw bipedgen::InputError(
          "--replay: for a robot of the generic core (--robot); the paper's step replays with biped simulate --plan");
    if (optimize->parsed()) {
      bundled(params, opt_params, "robot.yaml", "robot");
      bundled(problem_file, opt_problem, "optimize.yaml", "problem");
      const biped::ParameterSet robot = biped::load_parameters(params);
      biped::ProblemSpec problem = biped::load_problem(problem_file);
      if (!sweep_range.empty()) {
        if (problem.paper.lower_body)
          throw bipedgen::InputError(problem_file +
                                     ": paper_lower_body holds the scripted gait's lower body, at its own speed: not with --sweep");
        const std::vector<double> speeds = biped::sweep_speeds(sweep_range, "--sweep");
        const std::filesystem::path logs = std::filesystem::path(opt_out) / "ipopt_logs";
        std::filesystem::create_directories(logs);
        std::cerr << "biped: IPOPT's output goes to " << logs.string() << "/\n";
        const auto points = biped::sweep_speed(
            robot, problem, speeds, [&](double v) { return (logs / fmt::format("speed_{:.2f}.log", v)).string(); },
            [](const biped::SweepPoint& p, size_t i, size_t n) {
              std::cerr << fmt::format("biped: [{}/{}] {:.2f} m/s: ", i + 1, n, p.speed)
                        << (p.gait ? fmt::format("cost {:.4g}, {} iterations, {:.2f} s{}", p.gait->cost, p.gait->iterations,
                                                 p.gait->solve_time_s, p.warm ? " (warm start)" : "")
                                   : "infeasible")
                        << "\n";
            });
        std::string scripted_gait;
        bundled(scripted_gait, nullptr, "gait.yaml", "gait (the scripted gait's point)");
        const biped::Walk scripted = biped::plan_walk(robot, biped::load_gait(scripted_gait));
        const biped::ScriptedPoint point{scripted.gait.step_length / scripted.gait.step_period, scripted.gait.step_length,
                                         biped::scripted_step_cost(scripted, problem, biped::stance_model_of(robot)), problem.objective};
        const auto files = biped::write_sweep(points, point, opt_out);
        std::cout << biped::sweep_summary_json(points, point).dump(2) << "\n";
        std::cerr << "wrote " << files.size() << " files in " << opt_out << "\n";
        return 0;
      }
      std::optional<biped::GaitSpec> scripted_gait;
      if (biped::needs_scripted_gait(problem, from_scripted)) {
        bundled(gait_file, opt_gait, "gait.yaml", from_scripted ? "gait (the scripted start)" : "gait (the scripted lower body)");
        scripted_gait = biped::load_gait(gait_file);
      }
      const biped::OptimizedStep step = biped::optimize_step(robot, problem, scripted_gait, from_scripted, [&] {
        std::filesystem::create_directories(opt_out);
        std::string log = (std::filesystem::path(opt_out) / "ipopt.log").string();
        std::cerr << "biped: IPOPT's output goes to " << log << "\n";
        return log;
      });
      const biped::OptimisedGait& gait = step.gait;
      const nlohmann::ordered_json& summary = step.summary;
      std::vector<std::string> files = biped::write_optimised_gait(gait, summary, opt_out);
      for (std::string& f : biped::render_optimised_plots(gait, biped::stance_model_of(robot).k, opt_out)) files.push_back(std::move(f));
      std::cout << summary.dump(2) << "\n";
      for (const std::string& f : files) std::cerr << "wrote " << f << "\n";
    }
    if (passive->parsed())
      return passive_command(passive_robot, params, passive_params->count() > 0, passive_slope_option->count() > 0, passive_slope,
                             passive_guess, passive_sweep, passive_out);
#ifdef BIPED_HAVE_MUJOCO
    if (simulate->parsed() && sim_passive) {
      if (plan_dir.empty()) throw bipedgen::InputError("--passive: give --plan DIR (the output of biped passive --slope DEG --out DIR)");
      for (const char* other : {"--gait", "--bandwidth", "--controller", "--split", "--push", "--true-params", "--video"})
        if (const CLI::Option* given = simulate->get_option_no_throw(other); given != nullptr && given->count() > 0)
          throw bipedgen::InputError(fmt::format("{}: not with --passive (no motor, no controller: the walk is passive)", other));
      bundled(params, sim_params, "compass_gait.yaml", "compass gait");
      mju_user_warning = mujoco_warning_to_stderr;
      mju_user_error = mujoco_error_to_stderr;
      const auto given = [](const CLI::Option* o, double v) { return o->count() > 0 ? std::optional<double>(v) : std::nullopt; };
      return simulate_passive(plan_dir, params, sim_steps, given(sim_timestep, sim_options.contact.timestep),
                              given(sim_timeconst, sim_options.contact.contact_timeconst), sim_out);
    }
    if (simulate->parsed()) {
      bundled(params, sim_params, "robot.yaml", "robot");
      bundled(gait_file, sim_gait, "gait.yaml", "gait");
      mju_user_warning = mujoco_warning_to_stderr;
      mju_user_error = mujoco_error_to_stderr;
      const biped::ParameterSet robot = biped::load_parameters(params);
      if (!true_params.empty()) sim_options.true_robot = biped::load_parameters(true_params);
      const biped::GaitSpec spec = biped::load_gait(gait_file);
      std::optional<biped::Walk> planned;
      if (!plan_dir.empty())
        planned = biped::walk_from_step(
            biped::read_planned_step((std::filesystem::path(plan_dir) / "gait.csv").string(), biped::PlanLimits(robot, spec.sole_length)),
            spec, sim_steps);
      if (planned) sim_options = biped::options_for_plan(sim_options, sim_split->count() > 0);
      const double step_period = planned ? planned->gait.step_period : spec.step_period;
      if (!push.empty()) sim_options.push = biped::push_from(push, sim_steps, step_period, "--push");
#ifdef BIPED_HAVE_VIDEO
      if (!video_file.empty()) {
        biped::check_video_file(video_file);
        sim_options.frame_period = 1 / video.fps;
      }
#endif
      const biped::WalkReplay replay = planned ? biped::replay_planned_walk(robot, std::move(*planned), sim_options)
                                               : biped::replay_walk(robot, spec, sim_steps, sim_options);
      const auto files = biped::write_simulation(replay.walk, replay.tracked, replay.torso_fixed, sim_out);
      std::cout << biped::simulation_summary(replay.tracked, replay.torso_fixed).dump(2) << "\n";
      for (const std::string& f : files) std::cerr << "wrote " << f << "\n";
#ifdef BIPED_HAVE_VIDEO
      if (!video_file.empty()) {
        biped::write_walk_video(sim_options.true_robot.value_or(robot), replay.walk, replay.tracked, sim_options.contact, video_file,
                                video);
        std::cerr << "wrote " << video_file << "\n";
      }
#endif
    }
#endif
    return 0;
  });
}
}  // namespace

int main(int argc, char** argv) {
  return bipedgen::guard_main("biped", [&] { return biped_main(argc, argv); });
}
