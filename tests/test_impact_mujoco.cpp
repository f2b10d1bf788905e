// The emitted impact map against MuJoCo's matrices for the same pre-impact state on the MJCF the
// header writes (mjcf(), as `bipedgen mjcf`): MuJoCo's joint-space mass matrix (mj_fullM), the
// struck contact's translational Jacobian at the bottom of its geom (mj_jac, x and z rows) and
// the Jacobians of the model's equality constraints (efc_J's equality rows: the rolling feet's
// ties), and the same plastic impact solved as one KKT system in MuJoCo's joint space:
//   [ M  -G^T ] [ v+ ]   [ M v- ]
//   [ G   0   ] [ mu ] = [  0   ],  G = [J_contact; J_equality],  v- = A q'-
// whose first two multipliers are the contact impulse. v+ must equal A q'+ and the impulse the
// header's, to 1e-9 (relative to the larger of 1 and the largest entry), for the compass gait's
// floating view and the paper's. A negative control (the header's impulse with its sign flipped)
// must fail it.
#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Dense>
#include <array>
#include <catch2/catch.hpp>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include "biped/io/parameter_file.hpp"
#include "biped/mujoco/mujoco_calls.hpp"
#include "biped/planning/generated_models.hpp"
#include "bipedgen/compass_gait/floating.hpp"
#include "bipedgen/paper_biped/floating.hpp"

namespace {
namespace cg = bipedgen::compass_gait;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

constexpr double kTolerance = 1e-9;

cg::Params<double> compass_params() {
  const YAML::Node file = YAML::LoadFile(std::string(BIPEDGEN_TEST_DATA) + "/compass_gait_params.yaml");
  return cg::make_params<double>([&](const std::string& name) { return file[name].as<double>(); });
}

double scaled_error(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

struct MujocoImpact {
  Eigen::VectorXd qvel_plus;
  Eigen::Vector2d impulse;
};

// The plastic impact of geom `contact` in MuJoCo's joint space at (qpos, qvel).
MujocoImpact mujoco_impact(const mjModel* m, mjData* d, const std::string& contact, const Eigen::VectorXd& qpos,
                           const Eigen::VectorXd& qvel) {
  const int nv = m->nv;
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = qpos(i);
  for (int i = 0; i < nv; ++i) d->qvel[i] = qvel(i);
  mj_fwdPosition(m, d);  // kinematics, the mass matrix and the constraint rows
  RowMajor M(nv, nv);
  mj_fullM(m, M.data(), d->qM);
  const int id = mj_name2id(m, mjOBJ_GEOM, contact.c_str());
  REQUIRE(id >= 0);
  const std::ptrdiff_t geom = id;
  // the geom's lowest point in its own frame: a point foot's sphere or a sole's box rests on it
  const double depth = m->geom_type[geom] == mjGEOM_SPHERE ? m->geom_size[3 * geom] : m->geom_size[3 * geom + 2];
  std::array<mjtNum, 3> point{};
  for (std::ptrdiff_t a = 0; a < 3; ++a) point.at(a) = d->geom_xpos[3 * geom + a] - depth * d->geom_xmat[9 * geom + 3 * a + 2];
  RowMajor jacp(3, nv);
  mj_jac(m, d, jacp.data(), nullptr, point.data(), m->geom_bodyid[geom]);
  std::vector<std::ptrdiff_t> equality_rows;
  for (int r = 0; r < d->nefc; ++r) {
    if (d->efc_type[r] == mjCNSTR_EQUALITY) equality_rows.push_back(r);
  }
  const int rows = 2 + static_cast<int>(equality_rows.size());
  Eigen::MatrixXd G(rows, nv);
  G.row(0) = jacp.row(0);  // MuJoCo's x is the model's x
  G.row(1) = jacp.row(2);  // and its z the model's y
  for (size_t e = 0; e < equality_rows.size(); ++e) {
    for (int j = 0; j < nv; ++j) G(2 + static_cast<int>(e), j) = d->efc_J[equality_rows[e] * nv + j];
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv + rows, nv + rows);
  K.topLeftCorner(nv, nv) = M;
  K.topRightCorner(nv, rows) = -G.transpose();
  K.bottomLeftCorner(rows, nv) = G;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nv + rows);
  rhs.head(nv) = M * qvel;
  const Eigen::VectorXd x = K.fullPivLu().solve(rhs);
  return {x.head(nv), x.segment<2>(nv)};
}

struct Worst {
  double rates = 0, impulse = 0;
  double flipped = 1e300;  // the negative control's smallest error, where the impulse is not ~0
};

// The header's impact of every contact against MuJoCo's at `states` random states (and `first`).
template <class Traits, class Params, class Sample>
Worst compare(const Params& p, int states, Sample&& sample) {
  const biped::ModelHandle model = biped::load_mjcf(Traits::name, Traits::mjcf(p));
  model->opt.jacobian = mjJAC_DENSE;  // efc_J as a dense nefc x nv matrix
  const biped::DataHandle data = biped::make_data(model.get());
  Eigen::Matrix<double, Traits::qpos, Traits::dof> A;
  Eigen::Matrix<double, Traits::qpos, 1> b;
  Traits::qpos_map(p, A, b);
  REQUIRE(model->nq == Traits::qpos);
  REQUIRE(model->nv == Traits::qpos);
  const auto k = Traits::constants(p);
  std::mt19937 rng(2026);
  Worst worst;
  for (int t = 0; t < states; ++t) {
    typename Traits::template Vector<double> q, qd, qd_plus;
    sample(rng, t, q, qd);
    for (int c = 0; c < Traits::contacts; ++c) {
      Eigen::Matrix<double, 2, 1> impulse;
      impact(k, q, qd, c, qd_plus, impulse);
      const MujocoImpact mj = mujoco_impact(model.get(), data.get(), Traits::contact_names[c], A * q + b, A * qd);
      worst.rates = std::max(worst.rates, scaled_error(mj.qvel_plus, A * qd_plus));
      worst.impulse = std::max(worst.impulse, scaled_error(mj.impulse, impulse));
      if (impulse.norm() > 1e-6) worst.flipped = std::min(worst.flipped, scaled_error(mj.impulse, -impulse));
    }
  }
  return worst;
}

}  // namespace

// The contacts' names by index, for compare(): the Traits carry the count, the header the names.
namespace bipedgen::compass_gait::floating {
struct ImpactTraits : Traits {
  static constexpr const auto& contact_names = kContactNames;
};
}  // namespace bipedgen::compass_gait::floating
namespace bipedgen::paper_biped::floating {
struct ImpactTraits : Traits {
  static constexpr const auto& contact_names = kContactNames;
};
}  // namespace bipedgen::paper_biped::floating

TEST_CASE("MuJoCo's impact KKT agrees with the compass gait's impact map to 1e-9", "[impact][mujoco]") {
  namespace fl = cg::floating;
  std::uniform_real_distribution<double> angle(-0.6, 0.6), place(-1, 1), rate(-3, 3);
  const Worst w =
      compare<fl::ImpactTraits>(compass_params(), 200, [&](std::mt19937& rng, int t, fl::Vector<double>& q, fl::Vector<double>& qd) {
        q << place(rng), place(rng), angle(rng), angle(rng);
        qd << rate(rng), rate(rng), rate(rng), rate(rng);
        if (t == 0) q << 0.3, 0, 0.2, -0.2, qd << 0, 0, 1.1, 0.4;  // a heel strike
      });
  WARN("compass gait, 200 states x 2 contacts: worst scaled error against MuJoCo's KKT: post-impact qvel "
       << w.rates << ", impulse " << w.impulse << " (the sign-flipped impulse: " << w.flipped << ")");
  CHECK(w.rates < kTolerance);
  CHECK(w.impulse < kTolerance);
  CHECK(w.flipped > 1e-3);  // negative control
}

TEST_CASE("MuJoCo's impact KKT agrees with the paper's floating view's impact map to 1e-9", "[impact][mujoco]") {
  namespace fl = bipedgen::paper_biped::floating;
  const auto p = biped::params_of(biped::load_parameters(BIPED_ROBOT_FILE));
  std::uniform_real_distribution<double> angle(-0.8, 0.8), rack(-0.05, 0.05), base(-0.5, 0.5), rate(-3, 3);
  const Worst w = compare<fl::ImpactTraits>(p, 200, [&](std::mt19937& rng, int, fl::Vector<double>& q, fl::Vector<double>& qd) {
    for (int i = 0; i < fl::kDof; ++i) {
      q(i) = fl::kCoordinateIsAngle[i] ? angle(rng) : i < fl::kBaseCoordinates ? base(rng) : rack(rng);
      qd(i) = rate(rng);
    }
  });
  WARN("paper floating view, 200 states x 2 contacts: worst scaled error against MuJoCo's KKT: post-impact qvel "
       << w.rates << ", impulse " << w.impulse << " (the sign-flipped impulse: " << w.flipped << ")");
  CHECK(w.rates < kTolerance);
  CHECK(w.impulse < kTolerance);
  CHECK(w.flipped > 1e-3);  // negative control
}
