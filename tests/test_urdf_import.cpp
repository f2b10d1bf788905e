// `bipedgen import-urdf` on RABBIT's URDF (tests/data/urdf/rabbit.urdf, FROST's numbers and
// frames): the model file it writes, derived by Lagrange in GiNaC, against MuJoCo's recursive
// dynamics on the same URDF loaded by MuJoCo itself: H and c + G of the fixed-torso view to 1e-9.
// Two algorithms and two readers of the URDF (urdfdom in the importer, MuJoCo's own parser) that
// share nothing but the file. Bad input: exit 2, the joint or link named, nothing written.
#include <mujoco/mujoco.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "derived_dynamics.hpp"
#include "run_command.hpp"

namespace {
namespace fs = std::filesystem;

const std::string kRabbit = std::string(BIPEDGEN_TEST_DATA) + "/urdf/rabbit.urdf";
const std::string kFeet = " --contact right_shin:point@0,0,0.4 --contact left_shin:point@0,0,0.4";

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

test::CommandResult import(const std::string& urdf, const fs::path& out, const std::string& options = kFeet) {
  return test::run_command(std::string(BIPEDGEN_EXE) + " import-urdf " + urdf + options + " --out " + out.string());
}

// MuJoCo refuses a rotational inertia that breaks the triangle inequality (A + B >= C), and
// FROST's links have iyy alone: its copy gives each link ixx = izz = iyy / 2, which the planar
// dynamics about y does not see.
fs::path mujoco_copy(const fs::path& dir) {
  const std::regex inertia(R"re(ixx="0"( ixy="0" ixz="0") iyy="([0-9.]+)"( iyz="0") izz="0")re");
  std::string text = read(kRabbit), out;
  std::smatch m;
  while (std::regex_search(text, m, inertia)) {
    const std::string half = std::to_string(std::stod(m[2].str()) / 2);
    out += m.prefix().str() + "ixx=\"" + half + "\"" + m[1].str() + " iyy=\"" + m[2].str() + "\"" + m[3].str() + " izz=\"" + half + "\"";
    text = m.suffix().str();
  }
  out += text;
  const fs::path copy = dir / "rabbit_mujoco.urdf";
  std::ofstream(copy) << out;
  return copy;
}

}  // namespace

TEST_CASE("an imported URDF's H, c and G equal MuJoCo's on the same URDF", "[urdf][mujoco]") {
  const fs::path dir = test::fresh_dir("bipedgen_urdf_import_");
  fs::create_directories(dir);
  const test::CommandResult r = import(kRabbit, dir / "rabbit.yaml");
  INFO(r.err);
  REQUIRE(r.status == 0);

  const test::DerivedDynamics derived((dir / "rabbit.yaml").string(), "fixed_torso", (dir / "rabbit_params.yaml").string());
  const size_t n = derived.dof();
  REQUIRE(n == 4);

  char error[1000] = "";
  mjModel* m = mj_loadXML(mujoco_copy(dir).string().c_str(), nullptr, error, sizeof(error));
  INFO(error);
  REQUIRE(m != nullptr);
  REQUIRE(m->nv == static_cast<int>(n));  // the torso is MuJoCo's fixed root: the legs' four joints
  mjData* d = mj_makeData(m);
  std::vector<int> dof;  // MuJoCo's dof of each of the view's coordinates, by the URDF joint's name
  for (const bipedgen::Coordinate& c : derived.coordinates()) {
    const int j = mj_name2id(m, mjOBJ_JOINT, c.name.c_str());
    REQUIRE(j >= 0);
    dof.push_back(m->jnt_dofadr[j]);
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3, 3), rate(-4, 4);
  double worst_H = 0, worst_bias = 0;
  for (int sample = 0; sample < 20; ++sample) {
    std::vector<double> q(n), qd(n);
    for (size_t i = 0; i < n; ++i) q[i] = angle(rng);
    for (size_t i = 0; i < n; ++i) qd[i] = rate(rng);
    const std::vector<double> ours = derived(q, qd);
    for (size_t i = 0; i < n; ++i) d->qpos[m->jnt_qposadr[m->dof_jntid[dof[i]]]] = q[i], d->qvel[dof[i]] = qd[i];
    mj_forward(m, d);
    std::vector<mjtNum> dense(static_cast<size_t>(m->nv * m->nv));
    mj_fullM(m, dense.data(), d->qM);
    double scale_H = 0, scale_bias = 0;
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < n; ++j) scale_H = std::max(scale_H, std::abs(dense[static_cast<size_t>(dof[i] * m->nv + dof[j])]));
      scale_bias = std::max(scale_bias, std::abs(d->qfrc_bias[dof[i]]));
    }
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < n; ++j)
        worst_H = std::max(worst_H, std::abs(ours[i * n + j] - dense[static_cast<size_t>(dof[i] * m->nv + dof[j])]) / scale_H);
      worst_bias = std::max(worst_bias, std::abs(ours[n * n + i] - d->qfrc_bias[dof[i]]) / scale_bias);
    }
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  INFO("largest relative differences: H " << worst_H << ", c + G " << worst_bias);  // docs/urdf.md
  CHECK(worst_H < 1e-9);
  CHECK(worst_bias < 1e-9);
}

TEST_CASE("import-urdf refuses a robot that is not planar, naming the joint or link, and writes nothing", "[urdf]") {
  const fs::path dir = test::fresh_dir("bipedgen_urdf_bad_");
  fs::create_directories(dir);
  const std::string rabbit = read(kRabbit);
  int variants = 0;
  const auto variant = [&](const std::string& from, const std::string& to) {
    const size_t at = rabbit.find(from);
    REQUIRE(at != std::string::npos);
    std::string text = rabbit;
    text.replace(at, from.size(), to);
    const fs::path path = dir / ("variant" + std::to_string(variants++) + ".urdf");
    std::ofstream(path) << text;
    return path.string();
  };
  struct Case {
    std::string urdf, options, message;
  };
  const std::string knee = R"(<origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="right_thigh"/>)";
  const std::vector<Case> cases = {
      {variant(knee, R"(<origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <parent link="right_thigh"/>)"),
       kFeet, "joint q2_right"},  // a knee whose axis is tilted
      {variant(knee, R"(<origin xyz="0 0.05 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="right_thigh"/>)"),
       kFeet, "joint q2_right"},  // a knee off the plane
      {variant(R"(<origin xyz="0 0 0.11" rpy="0 0 0"/>)", R"(<origin xyz="0 0.02 0.11" rpy="0 0 0"/>)"), kFeet,
       "right_thigh's centre of mass"},
      {variant(R"(type="continuous">
    <origin xyz="0 0 0.4")",
               R"(type="prismatic">
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <origin xyz="0 0 0.4")"),
       kFeet, "joint q2_right"},
      {kRabbit, " --contact right_shin:wheel", "--contact right_shin:wheel"},
      {kRabbit, " --contact nowhere:point", "nowhere"},
      {kRabbit, " --root pelvis", "--root"},
      {(dir / "missing.urdf").string(), kFeet, "missing.urdf"},
  };
  for (const Case& c : cases) {
    const fs::path out = dir / "out";
    fs::remove_all(out);
    fs::create_directories(out);
    const test::CommandResult r = import(c.urdf, out / "robot.yaml", c.options);
    INFO(c.urdf << c.options << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(test::files_under(out).empty());
  }
}
