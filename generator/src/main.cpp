// bipedgen: the generator's command line. `verify` checks the paper's printed
// formulas against the derivation, and the physics of any model; `emit` writes the C++
// headers; `mjcf` a view's MJCF; `import-urdf` a planar URDF as a model file.
#include <CLI/CLI.hpp>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "bipedgen/codegen/model_header.hpp"
#include "bipedgen/common/atomic_file.hpp"
#include "bipedgen/common/exit_policy.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/lagrange.hpp"
#include "bipedgen/mjcf_file.hpp"
#include "bipedgen/model_file.hpp"
#include "bipedgen/paper_check.hpp"
#include "bipedgen/physics_check.hpp"
#include "bipedgen/printed_formulas.hpp"
#include "bipedgen/urdf_export.hpp"
#include "bipedgen/urdf_import.hpp"
#include "bipedgen/verify_report.hpp"

#ifndef BIPEDGEN_DATA_DIR
#define BIPEDGEN_DATA_DIR "."
#endif

namespace {

const std::string kBundledModel = std::string(BIPEDGEN_DATA_DIR) + "/models/paper_biped.yaml";

// What `verify` runs: the paper check for the bundled model (or with --printed), the physics
// checks for any other model (or with --physics).
struct VerifyRequest {
  std::string model, printed;
  bool printed_given = false, physics = false, json = false;
};

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec);
}

int run_verify(const VerifyRequest& request) {
  const bipedgen::RobotDescription robot = bipedgen::load_robot(request.model);
  const bool paper = request.printed_given || same_file(request.model, kBundledModel);
  std::vector<bipedgen::CheckResult> checks;
  if (paper) {
    checks = bipedgen::check_paper(robot, bipedgen::load_printed_formulas(request.printed, robot));
    for (const bipedgen::CheckResult& c : checks) {
      if (!c.numeric_agrees) {
        throw bipedgen::InternalError("verify: the exact and the numeric verdicts disagree on " + c.id);
      }
    }
  }
  const std::vector<bipedgen::PhysicsVerdict> physics =
      paper && !request.physics ? std::vector<bipedgen::PhysicsVerdict>{} : bipedgen::check_physics(robot);
  if (request.json) {
    std::cout << bipedgen::verify_json(checks, physics).dump(2) << "\n";
  } else {
    if (paper) std::cout << bipedgen::verify_table(checks);
    if (paper && !physics.empty()) std::cout << "\n";
    if (!physics.empty()) std::cout << bipedgen::physics_table(physics);
  }
  std::string failed;
  for (const bipedgen::PhysicsVerdict& v : physics) failed += v.pass ? "" : " " + v.id;
  if (!failed.empty()) {  // the derivation contradicts mechanics: exit 3, after the verdicts are printed
    std::cerr << "bipedgen: verify: physics checks failed:" << failed << "\n";
    return bipedgen::kExitInternal;
  }
  return 0;
}

// Writes <out>/bipedgen/<model file stem>/: parameters.hpp, models.hpp and one header per model
// (and its _plain twin with --plain), all or none.
int run_emit(const std::string& model_path, const std::string& out_dir, bool plain, std::vector<std::string> models) {
  const bipedgen::RobotDescription robot = bipedgen::load_robot(model_path);
  if (models.empty()) {
    for (const bipedgen::ModelView& v : robot.models) models.push_back(v.name);
  }
  if (!std::filesystem::is_directory(out_dir)) {
    throw bipedgen::InputError(out_dir, "--out", 0, "not a directory");
  }
  const std::string file_name = std::filesystem::path(model_path).filename().string();
  const std::filesystem::path folder = std::filesystem::path(out_dir) / "bipedgen" / bipedgen::codegen::robot_namespace(model_path);
  const bipedgen::TrigRing ring = robot.ring();
  std::vector<bipedgen::FileContent> files;
  files.push_back({folder / "parameters.hpp", bipedgen::codegen::parameters_header(robot, file_name)});
  for (const std::string& name : models) {
    try {
      (void)robot.model(name);  // only its existence is checked here
    } catch (const std::out_of_range&) {
      throw bipedgen::InputError(model_path, "models", 0, "no model named '" + name + "'");
    }
    const bipedgen::ModelKinematics k = bipedgen::build_kinematics(robot, name, ring);
    const bipedgen::Mechanics m = bipedgen::derive_mechanics(k);
    for (bool variant : plain ? std::vector<bool>{false, true} : std::vector<bool>{false}) {
      files.push_back(
          {folder / bipedgen::codegen::header_file_name(name, variant), bipedgen::codegen::model_header(robot, m, {variant, file_name})});
    }
  }
  files.push_back({folder / "models.hpp", bipedgen::codegen::models_header(models, file_name)});
  std::filesystem::create_directories(folder);
  bipedgen::write_files_atomically(files);
  return 0;
}

// The simulator's description of one view for one parameter file: <out>/<view>.xml (MJCF) or
// <out>/<view>.urdf, and <out>/<view>.qpos.json (qpos = A q + b), both or neither.
enum class SimulatorFormat { mjcf, urdf };
int run_view_files(SimulatorFormat format, const std::string& model_path, const std::string& view, const std::string& params_path,
                   const std::string& out_dir) {
  const bipedgen::RobotDescription robot = bipedgen::load_robot(model_path);
  if (std::none_of(robot.models.begin(), robot.models.end(), [&](const bipedgen::ModelView& v) { return v.name == view; })) {
    throw bipedgen::InputError(model_path, "models", 0, "no model named '" + view + "'");
  }
  const std::map<std::string, double> values = bipedgen::load_parameter_values(params_path, robot);
  if (!std::filesystem::is_directory(out_dir)) throw bipedgen::InputError(out_dir, "--out", 0, "not a directory");
  const bipedgen::TrigRing ring = robot.ring();
  const bipedgen::MjcfTree tree = bipedgen::mjcf_tree(robot, bipedgen::build_kinematics(robot, view, ring));
  const std::filesystem::path folder(out_dir);
  const bool mjcf = format == SimulatorFormat::mjcf;
  bipedgen::write_files_atomically({{folder / (view + (mjcf ? ".xml" : ".urdf")),
                                     mjcf ? bipedgen::mjcf_text(tree, robot, values) : bipedgen::urdf_text(tree, robot, values)},
                                    {folder / (view + ".qpos.json"), bipedgen::qpos_json(tree, robot, values)}});
  return 0;
}

// Writes MODEL.yaml and MODEL_params.yaml (both or neither), after the model file is read back.
int run_import_urdf(const std::string& urdf_path, const std::vector<std::string>& contact_options, const std::string& root,
                    const std::string& out) {
  const std::filesystem::path model_path(out);
  if (model_path.extension() != ".yaml") throw bipedgen::InputError(out, "--out", 0, "the model file's name must end in .yaml");
  const std::filesystem::path folder = model_path.has_parent_path() ? model_path.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(folder)) throw bipedgen::InputError(folder.string(), "--out", 0, "not a directory");
  bipedgen::UrdfImportOptions options;
  options.root = root;
  options.name = model_path.stem().string();
  for (const std::string& c : contact_options) options.contacts.push_back(bipedgen::parse_urdf_contact(c));
  const std::filesystem::path params_path = folder / (options.name + "_params.yaml");
  const bipedgen::UrdfImport imported = bipedgen::import_urdf(urdf_path, options, params_path.filename().string());
  // read back as any model file is (a name that is no C++ identifier is refused there), before anything is written
  const std::filesystem::path check = std::filesystem::temp_directory_path() / ("bipedgen_import_" + std::to_string(::getpid()));
  std::filesystem::create_directories(check);
  const std::filesystem::path check_model = check / model_path.filename(), check_params = check / params_path.filename();
  bipedgen::write_files_atomically({{check_model, imported.model_file}, {check_params, imported.parameter_file}});
  try {
    const bipedgen::RobotDescription robot = bipedgen::load_robot(check_model.string());
    (void)bipedgen::load_parameter_values(check_params.string(), robot);
  } catch (const bipedgen::InputError& e) {
    std::filesystem::remove_all(check);
    throw bipedgen::InternalError(std::string("import-urdf wrote a model file it cannot read back: ") + e.what());
  }
  std::filesystem::remove_all(check);
  bipedgen::write_files_atomically({{model_path, imported.model_file}, {params_path, imported.parameter_file}});
  std::cout << "wrote " << model_path.string() << "\nwrote " << params_path.string() << "\n";
  return 0;
}

}  // namespace

namespace {
int bipedgen_main(int argc, char** argv) {
  CLI::App app{"bipedgen: derives the rolling-foot biped's dynamics, checks the paper, emits C++", "bipedgen"};
  app.require_subcommand(1);
  std::string model = kBundledModel;
  VerifyRequest request{model, std::string(BIPEDGEN_DATA_DIR) + "/paper/printed_formulas.yaml"};
  CLI::App* verify = app.add_subcommand(
      "verify", "check every printed formula of the paper by derivation (the bundled model), or the physics of any model");
  verify->add_option("--model", model, "model file (YAML)")->capture_default_str();
  const CLI::Option* printed =
      verify->add_option("--printed", request.printed, "the paper's printed formulas (YAML); given, they are checked for any model")
          ->capture_default_str();
  verify->add_flag("--physics", request.physics, "also the physics checks (implied for a model other than the bundled one)");
  verify->add_flag("--json", request.json, "print JSON instead of a table");
  std::string out_dir;
  bool plain = false;
  std::vector<std::string> models;
  CLI::App* emit = app.add_subcommand(
      "emit", "write the parameters header and one optimised C++ header per model into <out>/bipedgen/<model file stem>/");
  emit->add_option("--model", model, "model file (YAML)")->capture_default_str();
  emit->add_option("--out", out_dir, "output directory")->required();
  emit->add_flag("--plain", plain, "also write <model>_plain.hpp: no CSE, no hoisting (for benchmarks; not for committing)");
  emit->add_option("--models", models, "only these models (default: all)")->delimiter(',');
  std::string view, params;
  CLI::App* mjcf =
      app.add_subcommand("mjcf", "write <out>/<view>.xml (MJCF) and <out>/<view>.qpos.json (qpos = A q + b) for a parameter file");
  mjcf->add_option("--model", model, "model file (YAML)")->capture_default_str();
  mjcf->add_option("--view", view, "the model (view) to write")->required();
  mjcf->add_option("--params", params, "parameter file (YAML)")->required();
  mjcf->add_option("--out", out_dir, "output directory")->required();
  CLI::App* urdf = app.add_subcommand(
      "urdf", "write <out>/<view>.urdf (URDF) and <out>/<view>.qpos.json (qpos = A q + b) for a parameter file (docs/urdf.md)");
  urdf->add_option("--model", model, "model file (YAML)")->capture_default_str();
  urdf->add_option("--view", view, "the model (view) to write")->required();
  urdf->add_option("--params", params, "parameter file (YAML)")->required();
  urdf->add_option("--out", out_dir, "output directory")->required();
  std::string urdf_path, root, model_out;
  std::vector<std::string> contacts;
  CLI::App* import_urdf =
      app.add_subcommand("import-urdf", "write a planar URDF as MODEL.yaml and its values as MODEL_params.yaml (docs/urdf.md)");
  import_urdf->add_option("urdf", urdf_path, "the URDF file")->required();
  import_urdf->add_option("--contact", contacts, "LINK:point or LINK:flat:LENGTH, optionally @X,Y,Z in the link's frame (repeatable)");
  import_urdf->add_option("--root", root, "the link held fixed (default: the URDF's root)");
  import_urdf->add_option("--out", model_out, "the model file to write (MODEL.yaml)")->required();
  return bipedgen::run_command_line(app, argc, argv, [&] {
    if (import_urdf->parsed()) return run_import_urdf(urdf_path, contacts, root, model_out);
    if (urdf->parsed()) return run_view_files(SimulatorFormat::urdf, model, view, params, out_dir);
    if (verify->parsed()) {
      request.model = model;
      request.printed_given = printed->count() > 0;
      return run_verify(request);
    }
    if (mjcf->parsed()) return run_view_files(SimulatorFormat::mjcf, model, view, params, out_dir);
    return run_emit(model, out_dir, plain, models);
  });
}
}  // namespace

int main(int argc, char** argv) {
  return bipedgen::guard_main("bipedgen", [&] { return bipedgen_main(argc, argv); });
}
