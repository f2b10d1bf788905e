// Double support's physics re-checked by an independent engine. `biped optimize` on a problem
// with double support writes each node's state and closed-chain torques (gait.csv) and the floor's
// force on the rear sole (double_support.csv); at every double-support node MuJoCo's own dynamics
// of the same robot (the generated MJCF) and its own Jacobian of the rear sole's contact point (a
// site added at the rear foot, mj_jacSite) must balance them:
//   A^T (M A q'' + bias) = tau + (Jp A)^T (Fx, 0, Fy) + (Jr A)^T (0, -M, 0),
// with qpos = A q + b, qvel = A q' (the header's qpos_map). A^T takes MuJoCo's joint forces to the
// model's coordinates and drops the forces of the MJCF's equalities (they do no work along A).
// Nothing of the optimiser's model is on this side: no emitted dynamics, no emitted sole Jacobian.
#include <mujoco/mujoco.h>

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "biped/io/parameter_file.hpp"
#include "biped/mujoco/mujoco_calls.hpp"
#include "biped/mujoco/mujoco_model.hpp"
#include "optimized_step.hpp"

using namespace biped;

namespace {

constexpr double kTolerance = 1e-9;  // of the largest joint force, as for single support (docs/optimize.md)

// double_support.csv's rows: (Fx, Fy, M) on the rear sole, N and N m, the stance frame's axes.
std::vector<Eigen::Vector3d> read_rear_forces(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "time,rear_fx,rear_fy,rear_moment");
  std::vector<Eigen::Vector3d> rows;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(fields, cell, ',')) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 4);
    rows.emplace_back(v[1], v[2], v[3]);
  }
  return rows;
}

// The generated MJCF with a site at the rear foot's origin: the model file puts the foot's body at
// the rear sole's contact point (checked below against the sole's own geometry).
std::string with_rear_sole_site(std::string xml) {
  const size_t body = xml.find("<body name=\"footR\"");
  REQUIRE(body != std::string::npos);
  const size_t end = xml.find('>', body);
  xml.insert(end + 1, "<site name=\"rear_sole\"/>");
  return xml;
}

// The worst scaled imbalance over the nodes with the rear sole's force multiplied by `sign`.
struct Balance {
  double imbalance = 0, scale = 0, rotation = 0, off_floor = 0, off_sole = 0;
};

Balance balance(const PlannedStep& step, const std::vector<Eigen::Vector3d>& rear, double step_length, double sign) {
  const MujocoModel model = mujoco_model(load_parameters(BIPED_ROBOT_FILE), "full_ss");
  const ModelHandle m = load_mjcf("full_ss_with_site.xml", with_rear_sole_site(model.xml));
  const DataHandle d = make_data(m.get());
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "rear_sole"), sole = mj_name2id(m.get(), mjOBJ_GEOM, "soleR");
  REQUIRE(site >= 0);
  REQUIRE(sole >= 0);
  const int nv = m->nv;
  REQUIRE(model.J.rows() == nv);
  REQUIRE(rear.size() <= step.nodes.size());
  Balance b;
  for (size_t k = 0; k < rear.size(); ++k) {
    const WalkSample& s = step.nodes[k];
    const Eigen::VectorXd qpos = model.J * s.q + model.q0, qvel = model.J * s.qd, qacc = model.J * s.qdd;
    for (int i = 0; i < nv; ++i) d->qpos[i] = qpos(i), d->qvel[i] = qvel(i);
    Eigen::MatrixXd M(nv, nv);  // symmetric: the row-major layout does not matter
    Eigen::VectorXd bias(nv);
    mass_and_bias(m.get(), d.get(), {M.data(), static_cast<size_t>(M.size())}, {bias.data(), static_cast<size_t>(bias.size())});
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, nv), jacr(3, nv);
    mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), site);  // after mass_and_bias's kinematics and comPos
    // the model's x and y are MuJoCo's x and z; its counter-clockwise moment is about MuJoCo's -y
    const Eigen::Vector3d f = sign * rear[k];
    const Eigen::VectorXd needed = model.J.transpose() * (M * qacc + bias);
    const Eigen::VectorXd given = s.tau_coupled + model.J.transpose() * (jacp.row(0).transpose() * f(0) + jacp.row(2).transpose() * f(1) -
                                                                         jacr.row(1).transpose() * f(2));
    b.imbalance = std::max(b.imbalance, (needed - given).cwiseAbs().maxCoeff());
    b.scale = std::max(b.scale, needed.cwiseAbs().maxCoeff());
    b.rotation = std::max(b.rotation, (jacr.row(1) * model.J).cwiseAbs().maxCoeff());  // the sole does not turn
    const double* p = d->site_xpos + 3 * site;
    b.off_floor = std::max(b.off_floor, std::hypot(p[0] + step_length, p[2]));  // a step behind, on the floor
    const double* g = d->geom_xpos + 3 * sole;
    const double* z = d->geom_xmat + 9 * sole;  // row-major: its third column is the box's own z
    const double half_height = m->geom_size[3 * sole + 2];
    for (int a = 0; a < 3; ++a) b.off_sole = std::max(b.off_sole, std::abs(p[a] - (g[a] - half_height * z[3 * a + 2])));
  }
  b.imbalance /= b.scale;
  return b;
}

}  // namespace

TEST_CASE("biped optimize's double support balances in MuJoCo: tau + J^T f = M q'' + bias at the rear sole's site",
          "[mujoco][optimize][double_support]") {
  const auto dir = test::fresh_dir("biped_ds_mujoco_");
  const auto [problem, step] = test::optimize_bundled("optimize_scripted_point.yaml", dir);
  const std::vector<Eigen::Vector3d> rear = read_rear_forces(dir / "double_support.csv");
  REQUIRE(rear.size() == static_cast<size_t>(problem.double_support_intervals() + 1));  // to lift-off, where it is 0
  for (size_t k = 0; k + 1 < rear.size(); ++k) CHECK(step.nodes[k].phase == Phase::double_support);
  double largest_force = 0;
  for (const Eigen::Vector3d& f : rear) largest_force = std::max(largest_force, f.head<2>().norm());
  CHECK(largest_force > 10);  // the rear sole carries: tens of N and more

  const Balance b = balance(step, rear, problem.step_length, 1.0), flipped = balance(step, rear, problem.step_length, -1.0);
  // printed always (ctest -V): the figures docs/optimize.md quotes come from here
  WARN("double support in MuJoCo: worst imbalance " << b.imbalance << " of " << b.scale << " (N m, N) (" << flipped.imbalance
                                                    << " with the force flipped); the sole's turn " << b.rotation << "; site off the floor "
                                                    << b.off_floor << " m, off the sole's face " << b.off_sole << " m");
  CHECK(b.scale > 10);
  CHECK(b.imbalance < kTolerance);
  CHECK(b.rotation < 1e-12);                    // the moment does no work on the model's coordinates
  CHECK(b.off_floor < 1e-4);                    // docs/optimize.md: the rear sole within 0.03 mm of its place
  CHECK(b.off_sole < 1e-12);                    // the site is the sole's contact point
  CHECK(flipped.imbalance > 1e3 * kTolerance);  // the check sees the force: flipped, it does not balance
  std::filesystem::remove_all(dir);
}
