// `bipedgen urdf`: a model view as URDF. urdfdom's check_urdf must accept it, and MuJoCo, reading
// it with its own URDF parser, must have the view's dynamics: through NAME.qpos.json's map,
// A^T M A = H and A^T bias = c + G of the derivation (GiNaC, derived_dynamics.hpp) to 1e-9. For
// RABBIT imported from its URDF and written out again, the paper's stance_torso (its rolling foot
// a <mimic> joint) and the compass gait. A view with a closed chain is refused.
#include <mujoco/mujoco.h>
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "derived_dynamics.hpp"
#include "run_command.hpp"

namespace {
namespace fs = std::filesystem;

const std::string kData = BIPEDGEN_TEST_DATA;
const std::string kModels = BIPEDGEN_MODELS;

struct Written {
  fs::path urdf, map;
};

Written export_view(const std::string& model, const std::string& view, const std::string& params, const fs::path& dir) {
  const test::CommandResult r = test::run_command(std::string(BIPEDGEN_EXE) + " urdf --model " + model + " --view " + view + " --params " +
                                                  params + " --out " + dir.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  return {dir / (view + ".urdf"), dir / (view + ".qpos.json")};
}

// The largest differences, relative to the largest entry, of MuJoCo's dynamics on the URDF
// (mapped by A) from the derivation's, over random states: {H, c + G}.
std::pair<double, double> against_mujoco(const Written& w, const test::DerivedDynamics& derived) {
  char error[1000] = "";
  mjModel* m = mj_loadXML(w.urdf.string().c_str(), nullptr, error, sizeof(error));
  INFO(error);
  REQUIRE(m != nullptr);
  std::ifstream in(w.map);
  const nlohmann::json map = nlohmann::json::parse(in);
  const size_t n = derived.dof();
  REQUIRE(map["A"].size() == static_cast<size_t>(m->nq));  // one row per MuJoCo joint, by the same names
  Eigen::MatrixXd A(m->nq, static_cast<Eigen::Index>(n));
  Eigen::VectorXd b(m->nq);
  for (int r = 0; r < m->nq; ++r) {
    const std::string name = map["qpos_names"][static_cast<size_t>(r)].get<std::string>();
    CHECK(m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, name.c_str())] == r);
    for (size_t c = 0; c < n; ++c) A(r, static_cast<Eigen::Index>(c)) = map["A"][static_cast<size_t>(r)][c].get<double>();
    b(r) = map["b"][static_cast<size_t>(r)].get<double>();
  }
  mjData* d = mj_makeData(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-1, 1), rate(-2, 2);
  double worst_H = 0, worst_bias = 0;
  for (int sample = 0; sample < 20; ++sample) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(n)), qd(static_cast<Eigen::Index>(n));
    for (Eigen::Index i = 0; i < q.size(); ++i)
      q(i) = derived.coordinates()[static_cast<size_t>(i)].is_angle ? angle(rng) : 0.1 * angle(rng);
    for (Eigen::Index i = 0; i < q.size(); ++i) qd(i) = rate(rng);
    Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = A * q + b;
    Eigen::Map<Eigen::VectorXd>(d->qvel, m->nv) = A * qd;
    mj_forward(m, d);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(m->nv, m->nv);
    mj_fullM(m, M.data(), d->qM);
    const Eigen::MatrixXd H = A.transpose() * M * A;
    const Eigen::VectorXd bias = A.transpose() * Eigen::Map<Eigen::VectorXd>(d->qfrc_bias, m->nv);
    const std::vector<double> ours =
        derived(std::vector<double>(q.data(), q.data() + q.size()), std::vector<double>(qd.data(), qd.data() + qd.size()));
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Hd(ours.data(), H.rows(), H.cols());
    const Eigen::Map<const Eigen::VectorXd> bd(ours.data() + n * n, bias.size());
    worst_H = std::max(worst_H, (H - Hd).cwiseAbs().maxCoeff() / H.cwiseAbs().maxCoeff());
    worst_bias = std::max(worst_bias, (bias - bd).cwiseAbs().maxCoeff() / bias.cwiseAbs().maxCoeff());
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return {worst_H, worst_bias};
}

void check_urdf_accepts(const fs::path& urdf) {
  const test::CommandResult r = test::run_command(std::string(CHECK_URDF) + " " + urdf.string());
  INFO(r.out << r.err);
  CHECK(r.status == 0);
  CHECK(r.out.find("Successfully Parsed XML") != std::string::npos);
}

}  // namespace

TEST_CASE("an exported URDF passes check_urdf and has the view's dynamics in MuJoCo", "[urdf][mujoco]") {
  const fs::path dir = test::fresh_dir("bipedgen_urdf_export_");
  fs::create_directories(dir);
  // RABBIT: in from its URDF, out again
  const test::CommandResult imported =
      test::run_command(std::string(BIPEDGEN_EXE) + " import-urdf " + kData +
                        "/urdf/rabbit.urdf --contact right_shin:point@0,0,0.4 --out " + (dir / "rabbit.yaml").string());
  REQUIRE(imported.status == 0);
  struct Case {
    std::string model, view, params;
  };
  const std::vector<Case> cases = {
      {(dir / "rabbit.yaml").string(), "fixed_torso", (dir / "rabbit_params.yaml").string()},
      {kModels + "/paper_biped.yaml", "stance_torso", std::string(BIPED_ROBOT_FILE)},
      {kModels + "/compass_gait.yaml", "single_support", kData + "/compass_gait_params.yaml"},
  };
  for (const Case& c : cases) {
    const fs::path out = dir / c.view;
    fs::create_directories(out);
    const Written w = export_view(c.model, c.view, c.params, out);
    check_urdf_accepts(w.urdf);
    const auto [H, bias] = against_mujoco(w, test::DerivedDynamics(c.model, c.view, c.params));
    INFO(c.view << ": largest relative differences H " << H << ", c + G " << bias);  // docs/urdf.md
    CHECK(H < 1e-9);
    CHECK(bias < 1e-9);
  }
}

TEST_CASE("bipedgen urdf refuses a view with a closed chain and writes nothing", "[urdf]") {
  const fs::path dir = test::fresh_dir("bipedgen_urdf_closed_");
  fs::create_directories(dir);
  // the paper's floating view holds its swing sole parallel to the base by a tie of several joints
  const test::CommandResult r =
      test::run_command(std::string(BIPEDGEN_EXE) + " urdf --model " + kModels + "/paper_biped.yaml --view floating --params " +
                        BIPED_ROBOT_FILE + " --out " + dir.string());
  CHECK(r.status == 2);
  CHECK(r.err.find("models: floating") != std::string::npos);
  CHECK(r.err.find("closed chain") != std::string::npos);
  CHECK(test::files_under(dir).empty());
}
