// The MJCF the generator writes, for a robot nobody wrote a MuJoCo model of: wheel_pogo.yaml
// (tests/data/models/, written from docs/model_file.md alone: a rolling wheel, a telescoping
// leg, a tail at a fixed tilt, a ground-level toe). `bipedgen mjcf` writes NAME.xml and
// NAME.qpos.json; MuJoCo's mass matrix and bias forces on that XML, mapped through the JSON's
// A (H = A^T M A, c + G = A^T bias), must equal the H, c, G of the header generated from the
// same file at build time (Lagrange in GiNaC against MuJoCo's recursive algorithms). The
// header's own mjcf() and qpos_map() must give MuJoCo the same model. Bad input: exit 2, nothing
// written.
#include <mujoco/mujoco.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "biped/mujoco/mujoco_dynamics.hpp"
#include "bipedgen/wheel_pogo/models.hpp"
#include "run_command.hpp"

namespace {
namespace pogo = bipedgen::wheel_pogo;
namespace fs = std::filesystem;

const std::string kModel = std::string(BIPEDGEN_TEST_DATA) + "/models/wheel_pogo.yaml";
const std::string kParams = std::string(BIPEDGEN_TEST_DATA) + "/models/wheel_pogo_params.yaml";

pogo::Params<double> params() {
  // the parameter file's values (the same numbers: a YAML reader here would be a third copy)
  pogo::Params<double> p;
  p.mw = 1.5, p.ml = 2.0, p.mb = 8.0, p.mt = 0.6, p.mo = 0.3, p.Iw = 0.02, p.Il = 0.05, p.Ib = 0.3;
  p.r = 0.12, p.L0 = 0.7, p.cl = 0.35, p.cb = 0.25, p.lt = 0.4, p.ox = 0.15, p.tilt = 0.3, p.g = 9.81;
  return p;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path empty_dir(const std::string& name) {
  const fs::path dir = test::fresh_dir("bipedgen_mjcf_" + name + "_");
  fs::create_directories(dir);
  return dir;
}

// The view's MJCF and map as `bipedgen mjcf` writes them.
biped::MujocoModel from_cli(const std::string& view) {
  const fs::path dir = empty_dir(view);
  const test::CommandResult r = test::run_command(std::string(BIPEDGEN_EXE) + " mjcf --model " + kModel + " --view " + view + " --params " +
                                                  kParams + " --out " + dir.string());
  REQUIRE(r.status == 0);
  const nlohmann::json map = nlohmann::json::parse(read(dir / (view + ".qpos.json")));
  const auto rows = static_cast<Eigen::Index>(map["A"].size()), cols = static_cast<Eigen::Index>(map["A"][0].size());
  biped::MujocoModel m{view, read(dir / (view + ".xml")), Eigen::MatrixXd(rows, cols), Eigen::VectorXd(rows)};
  for (Eigen::Index i = 0; i < rows; ++i) {
    m.q0(i) = map["b"][static_cast<size_t>(i)].get<double>();
    for (Eigen::Index j = 0; j < cols; ++j) m.J(i, j) = map["A"][static_cast<size_t>(i)][static_cast<size_t>(j)].get<double>();
  }
  CHECK(map["qpos_names"].size() == static_cast<size_t>(rows));
  fs::remove_all(dir);
  return m;
}

double scaled_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

template <class Traits>
double worst_error(biped::MujocoModel model, int states) {
  biped::MujocoDynamics mj(model);
  const auto k = Traits::constants(params());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-0.6, 0.6), rate(-3, 3);
  double worst = 0;
  for (int t = 0; t < states; ++t) {
    typename Traits::template Vector<double> q, qd;
    for (int i = 0; i < Traits::dof; ++i) q(i) = value(rng), qd(i) = rate(rng);
    typename Traits::template Matrix<double> H;
    typename Traits::template Vector<double> c, G;
    dynamics(k, q, qd, H, c, G);
    const biped::MujocoDynamics::Result r = mj.evaluate(q, qd);
    worst = std::max({worst, scaled_error(r.H, H), scaled_error(r.c, c), scaled_error(r.G, G)});
  }
  return worst;
}

}  // namespace

TEST_CASE("bipedgen mjcf of an unseen robot: MuJoCo's H, c, G equal the generated ones to 1e-9", "[mjcf]") {
  const double whole = worst_error<pogo::whole::Traits>(from_cli("whole"), 200);
  const double upper = worst_error<pogo::upper::Traits>(from_cli("upper"), 200);
  WARN("wheel_pogo against MuJoCo, worst scaled error: whole " << whole << ", upper " << upper);
  CHECK(whole < 1e-9);
  CHECK(upper < 1e-9);
}

TEST_CASE("the header's mjcf() and qpos_map() give MuJoCo the model bipedgen mjcf gives it", "[mjcf]") {
  const biped::MujocoModel header = biped::MujocoModel{"whole", pogo::whole::Traits::mjcf(params()), {}, {}};
  Eigen::Matrix<double, pogo::whole::kQpos, pogo::whole::kDof> A;
  Eigen::Matrix<double, pogo::whole::kQpos, 1> b;
  pogo::whole::qpos_map(params(), A, b);
  const biped::MujocoModel cli = from_cli("whole");
  CHECK((cli.J - A).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((cli.q0 - b).cwiseAbs().maxCoeff() < 1e-15);
  CHECK(worst_error<pogo::whole::Traits>({"whole", header.xml, A, b}, 50) < 1e-9);
}

TEST_CASE("the generated MJCF's equalities hold along the map: MuJoCo's constraint residual is zero at qpos = A q + b", "[mjcf]") {
  // the rows beyond the map's rank (the wheel's hinge to its travel, the toe held level, the
  // tail's fixed tilt) are MuJoCo equalities: at any state of the model they are satisfied
  const biped::MujocoModel m = from_cli("whole");
  biped::ModelHandle model = biped::load_mjcf("whole.xml", m.xml);
  biped::DataHandle data = biped::make_data(model.get());
  REQUIRE(model->neq == 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> value(-0.6, 0.6);
  for (int t = 0; t < 20; ++t) {
    Eigen::VectorXd q(pogo::whole::kDof);
    for (int i = 0; i < q.size(); ++i) q(i) = value(rng);
    const Eigen::VectorXd qpos = m.J * q + m.q0;
    for (int i = 0; i < model->nq; ++i) data->qpos[i] = qpos(i);
    mj_forward(model.get(), data.get());
    REQUIRE(data->nefc >= 3);
    for (int i = 0; i < data->nefc; ++i) {
      if (data->efc_type[i] == mjCNSTR_EQUALITY) CHECK(std::abs(data->efc_pos[i]) < 1e-12);
    }
  }
}

TEST_CASE("bipedgen mjcf: bad input exits 2 and writes nothing", "[mjcf][cli]") {
  const fs::path dir = empty_dir("bad");
  const std::string base = std::string(BIPEDGEN_EXE) + " mjcf --model " + kModel + " --out " + dir.string();
  const fs::path short_leg = dir / "short_leg.yaml";
  {
    std::string text = read(kParams);
    text.replace(text.find("cl: 0.35"), 8, "cl: 0.95");  // beyond the leg: the parameter constraint
    std::ofstream(short_leg) << text;
  }
  const test::CommandResult unknown_view = test::run_command(base + " --view no_such_view --params " + kParams);
  const test::CommandResult constraint = test::run_command(base + " --view whole --params " + short_leg.string());
  const test::CommandResult missing = test::run_command(base + " --view whole --params " + (dir / "none.yaml").string());
  CHECK(unknown_view.status == 2);
  CHECK(constraint.status == 2);
  CHECK_THAT(constraint.err, Catch::Contains("'cl'") && Catch::Contains("cl <= L0 does not hold"));
  CHECK(missing.status == 2);
  fs::remove(short_leg);
  CHECK(fs::is_empty(dir));
  fs::remove_all(dir);
}
