#include "biped/walking_simulation.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "biped/models.hpp"

namespace biped {
namespace fs = bipedgen::full_ss;

namespace {

std::string num(double v) { return fmt::format("{:.17g}", v); }

std::string leg(const ParameterSet& p, const GaitSpec& g, const SimulationOptions& o, const char* side) {
  const double h = 0.02;  // sole plate thickness
  return fmt::format(
      R"(<body name="thigh{0}"><joint name="hip{0}" type="hinge" axis="0 1 0" damping="{14}"/>)"
      R"(<inertial pos="0 0 {1}" mass="{2}" diaginertia="{3} {3} {3}"/>)"
      R"(<body name="shank{0}" pos="0 0 {4}"><joint name="knee{0}" type="hinge" axis="0 1 0" damping="{14}"/>)"
      R"(<inertial pos="0 0 {5}" mass="{6}" diaginertia="{7} {7} {7}"/>)"
      R"(<body name="foot{0}" pos="0 0 {8}"><joint name="level{0}" type="hinge" axis="0 1 0"/>)"
      R"(<joint name="rack{0}" type="slide" axis="1 0 0" damping="{15}"/>)"
      R"(<inertial pos="0 0 {9}" mass="{10}" diaginertia="0.01 0.01 0.01"/>)"
      R"(<geom name="sole{0}" type="box" pos="0 0 {11}" size="{12} 0.05 {13}" contype="1" conaffinity="1"/>)"
      R"(</body></body></body>)",
      side, num(-(p("l2") - p("b2"))), num(p("m2")), num(p("I2")), num(-p("l2")), num(-(p("l1") - p("b1"))), num(p("m1")),
      num(p("I1")), num(-p("l1")), num(-p("R")), num(p("m0")), num(-p("R") + h / 2), num(g.sole_length / 2), num(h / 2),
      num(o.kd), num(o.kd_rack));
}

// joint indices (qpos and qvel coincide: only slides and hinges)
enum Joint { root_x, root_z, root_pitch, hipL, kneeL, levelL, rackL, hipR, kneeR, levelR, rackR, kJoints };

struct Targets {
  double q[kJoints], qd[kJoints], qdd[kJoints];
};

// The plan in MuJoCo's joints: torso pitch th3, hip th2 - th3, knee beta + th1 - th2,
// foot level -(beta + th1) (flat), rack -d1; the root at the hip.
Targets targets(const ParameterSet& p, const FullConstants& k, const WalkSample& prev, const WalkSample& s, const WalkSample& next, double dt,
                double torso) {
  const double R = p("R"), beta = p("beta");
  Targets t{};
  const auto fill = [&](const WalkSample& w, double* q, double th3) {
    const Q local = w.step % 2 == 1 ? swap_legs(w.q) : w.q;
    const fs::Points<double> pts = fs::point_positions(k, local);
    q[root_x] = pts(0, 2) + w.stance_x;
    q[root_z] = pts(1, 2);
    q[root_pitch] = th3;
    const double legs[2][2] = {{w.q(d1L), w.q(th2L)}, {w.q(d1R), w.q(th2R)}};
    for (int side = 0; side < 2; ++side) {
      const int base = side == 0 ? hipL : hipR;
      const double d1 = legs[side][0], th2 = legs[side][1], phi = beta + d1 / R;
      q[base] = th2 - th3;
      q[base + 1] = phi - th2;
      q[base + 2] = -phi;
      q[base + 3] = -d1;
    }
  };
  fill(s, t.q, torso < 1e9 ? torso : s.q(th3));
  double ahead[kJoints], behind[kJoints];
  fill(next, ahead, torso < 1e9 ? torso : next.q(th3));
  fill(prev, behind, torso < 1e9 ? torso : prev.q(th3));
  for (int j = 0; j < kJoints; ++j) {
    t.qd[j] = (ahead[j] - behind[j]) / (2 * dt);
    t.qdd[j] = (ahead[j] - 2 * t.q[j] + behind[j]) / (dt * dt);
  }
  return t;
}

// Feed-forward by floating-base inverse dynamics in MuJoCo's own model, at the
// planned state and acceleration:
//   M qacc + bias = S^T tau + J_eq^T lambda + sum_feet J_foot^T f_foot,
// unknowns: the six actuator forces tau, the two rolling-equality forces, and
// per foot on the ground a wrench f = (Fx, Fz, My) at its sole centre. In
// single support this is square. In double support three more conditions make
// it so: each sole's centre of pressure at its centre (My = 0; this fixes the
// vertical split, as kappa (19) intends) and the rear foot's share 1 - kappa
// of the horizontal force.
class FeedForward {
 public:
  FeedForward(const mjModel* m, const ParameterSet& p) : m_(m), d_(mj_makeData(m)), R_(p("R")) {
    footL_ = mj_name2id(m, mjOBJ_BODY, "footL");
    footR_ = mj_name2id(m, mjOBJ_BODY, "footR");
  }
  ~FeedForward() { mj_deleteData(d_); }
  FeedForward(const FeedForward&) = delete;
  FeedForward& operator=(const FeedForward&) = delete;

  // left_on_ground/right_on_ground: which soles carry; rear_share: of the vertical force, for the rear foot
  Eigen::Matrix<double, 6, 1> torques(const double* qpos, const double* qvel, const double* qacc, bool left_on_ground,
                                      bool right_on_ground, bool left_is_rear, double rear_share) {
    const int nv = m_->nv;
    for (int j = 0; j < nv; ++j) d_->qpos[j] = qpos[j], d_->qvel[j] = qvel[j];
    mj_kinematics(m_, d_);
    mj_comPos(m_, d_);
    mj_crb(m_, d_);
    mj_comVel(m_, d_);
    Eigen::MatrixXd M(nv, nv);
    Eigen::VectorXd bias(nv), a(nv);
    mj_fullM(m_, M.data(), d_->qM);
    mj_rne(m_, d_, 0, bias.data());
    for (int j = 0; j < nv; ++j) a(j) = qacc[j];
    const Eigen::VectorXd lhs = M * a + bias;
    std::vector<Eigen::VectorXd> columns;
    const int actuated[6] = {hipL, kneeL, rackL, hipR, kneeR, rackR};
    for (int j : actuated) columns.push_back(Eigen::VectorXd::Unit(nv, j));
    for (const auto& [rack, level] : {std::pair{rackL, levelL}, std::pair{rackR, levelR}}) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(nv);
      g(rack) = 1;
      g(level) = -R_;
      columns.push_back(g);
    }
    int first_foot_column[2] = {-1, -1};
    for (int side = 0; side < 2; ++side) {
      if (!(side == 0 ? left_on_ground : right_on_ground)) continue;
      const int body = side == 0 ? footL_ : footR_;
      mjtNum point[3];
      for (int i = 0; i < 3; ++i) point[i] = d_->xpos[3 * body + i] - R_ * d_->xmat[9 * body + 3 * i + 2];  // sole centre
      Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, nv), jacr(3, nv);
      mj_jac(m_, d_, jacp.data(), jacr.data(), point, body);
      first_foot_column[side] = static_cast<int>(columns.size());
      columns.push_back(jacp.row(0).transpose());  // Fx
      columns.push_back(jacp.row(2).transpose());  // Fz
      columns.push_back(jacr.row(1).transpose());  // My
    }
    const int n = static_cast<int>(columns.size());
    const bool both = left_on_ground && right_on_ground;
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nv + (both ? 3 : 0), n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(B.rows());
    for (int c = 0; c < n; ++c) B.block(0, c, nv, 1) = columns[static_cast<size_t>(c)];
    rhs.head(nv) = lhs;
    if (both) {
      const int L = first_foot_column[0], Rr = first_foot_column[1];
      B(nv, L + 2) = 1;       // My left = 0
      B(nv + 1, Rr + 2) = 1;  // My right = 0
      // With both moments zero, the vertical split already follows from the
      // motion (it is what kappa (19) measures); what is left free is the
      // horizontal one: give the rear foot the same share of it.
      const int rear = left_is_rear ? L : Rr, front = left_is_rear ? Rr : L;
      B(nv + 2, rear) = 1 - rear_share;  // Fx_rear = share (Fx_rear + Fx_front)
      B(nv + 2, front) = -rear_share;
    }
    const auto decomposition = B.completeOrthogonalDecomposition();
    const Eigen::VectorXd u = decomposition.solve(rhs);
    return u.head<6>();
  }

 private:
  const mjModel* m_;
  mjData* d_;
  double R_;
  int footL_ = -1, footR_ = -1;
};

}  // namespace

std::string walker_mjcf(const ParameterSet& p, const GaitSpec& g, const SimulationOptions& o) {
  const double mass = p("m3") + p("m"), z = p("m3") * p("b3") / mass;
  const double iyy = p("I3") + p("m3") * (p("b3") - z) * (p("b3") - z) + p("m") * z * z;
  return fmt::format(
      R"(<mujoco model="walker"><compiler angle="radian" inertiafromgeom="false"/>)"
      R"(<option gravity="0 0 {0}" timestep="{1}" noslip_iterations="20" integrator="implicit"/>)"
      R"(<default><geom contype="0" conaffinity="0" friction="1 0.005 0.0001" solref="0.005 1"/></default>)"
      R"(<worldbody><geom name="floor" type="plane" size="100 1 0.1" contype="1" conaffinity="1"/>)"
      R"(<body name="torso"><joint name="root_x" type="slide" axis="1 0 0"/><joint name="root_z" type="slide" axis="0 0 1"/>)"
      R"(<joint name="root_pitch" type="hinge" axis="0 1 0"/><inertial pos="0 0 {2}" mass="{3}" diaginertia="{4} {4} {4}"/>)"
      R"({5}{6}</body></worldbody>)"
      R"(<equality><joint joint1="rackL" joint2="levelL" polycoef="{7} {8} 0 0 0" solref="0.001 1" solimp="0.999 0.9999 0.001"/>)"
      R"(<joint joint1="rackR" joint2="levelR" polycoef="{7} {8} 0 0 0" solref="0.001 1" solimp="0.999 0.9999 0.001"/></equality>)"
      R"(</mujoco>)",
      num(-p("g")), num(0.0005), num(z), num(mass), num(iyy), leg(p, g, o, "L"), leg(p, g, o, "R"), num(p("R") * p("beta")), num(p("R")));
}

SimulationResult simulate_walk(const ParameterSet& p, const Walk& walk, const SimulationOptions& o) {
  const std::string xml = walker_mjcf(p, walk.gait, o);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "walker.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "walker.xml")], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML("walker.xml", vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo cannot load the walker: ") + error);
  m->opt.timestep = o.timestep;
  mjData* d = mj_makeData(m);
  const FullConstants k = FullSingleSupport::constants(p);
  const GaitSpec& g = walk.gait;
  const double plan_dt = g.sample_period, torso_hold = o.torso_fixed ? walk.samples.front().q(th3) : 1e10;
  const Targets start = targets(p, k, walk.samples[0], walk.samples[0], walk.samples[1], plan_dt, torso_hold);
  FeedForward inverse(m, p);
  const auto ff_at = [&](const Targets& t, const WalkSample& w) -> Eigen::Matrix<double, 6, 1> {
    if (!o.feed_forward) return Eigen::Matrix<double, 6, 1>::Zero();
    const bool ds = w.phase == Phase::double_support;
    const bool left_stance = w.step % 2 == 0;  // the stance (front) leg of this step
    return inverse.torques(t.q, t.qd, t.qdd, ds || left_stance, ds || !left_stance, !left_stance, 1 - w.kappa);
  };
  for (int j = 0; j < kJoints; ++j) {
    d->qpos[j] = start.q[j];
    d->qvel[j] = 0;  // settle from rest; the plan's own rates come in with the tracking
  }
  mj_forward(m, d);
  // settle on the ground in the start pose (the plan starts at rest) before the clock starts
  const double settle = 0.3;
  for (int n = 0; d->time < settle && n < static_cast<int>(settle / o.timestep) + 10; ++n) {
    const int actuated[6] = {hipL, kneeL, rackL, hipR, kneeR, rackR};
    for (int a = 0; a < 6; ++a) {
      const int j = actuated[a];
      const bool rack = j == rackL || j == rackR;
      d->qfrc_applied[j] = (rack ? o.kp_rack : o.kp) * (start.q[j] - d->qpos[j]);
    }
    mj_step(m, d);
  }
  d->time = 0;
  SimulationResult r;
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  const double end = walk.samples.back().t;
  double err2 = 0;
  int contact_samples = 0;
  r.cop_margin_min = 1e9;
  double stance_foot_start = 0;
  int last_step = -1;
  const int footL = mj_name2id(m, mjOBJ_BODY, "footL"), footR = mj_name2id(m, mjOBJ_BODY, "footR");
  const int every = static_cast<int>(std::lround(0.1 / o.timestep));
  const int max_steps = static_cast<int>(end / o.timestep) + 10;
  for (int n = 0; d->time < end - plan_dt && n < max_steps; ++n) {
    const size_t i = std::min(walk.samples.size() - 2, static_cast<size_t>(d->time / plan_dt));
    const WalkSample& s = walk.samples[i];
    const Targets t = targets(p, k, walk.samples[i == 0 ? 0 : i - 1], s, walk.samples[i + 1], plan_dt, torso_hold);
    // joint PD: the damping part -kd q' is the joints' own damping (implicit in MuJoCo's integrator,
    // so stiff gains stay stable), the rest is applied here
    const Eigen::Matrix<double, 6, 1> ff = ff_at(t, s);
    const int actuated[6] = {hipL, kneeL, rackL, hipR, kneeR, rackR};
    for (int a = 0; a < 6; ++a) {
      const int j = actuated[a];
      const bool rack = j == rackL || j == rackR;
      d->qfrc_applied[j] = ff(a) + (rack ? o.kp_rack : o.kp) * (t.q[j] - d->qpos[j]) + (rack ? o.kd_rack : o.kd) * t.qd[j];
    }
    d->qfrc_applied[levelL] = d->qfrc_applied[levelR] = 0;  // passive: tied to the racks by the equality
    mj_step(m, d);
    if (d->warning[mjWARN_BADQACC].number > 0) {  // MuJoCo reset the unstable simulation: that is a fall
      r.fell = true;
      r.fell_at = r.samples.empty() ? 0 : r.samples.back().t;
      break;
    }
    // centre of pressure from the contact forces
    double fz = 0, mx = 0;
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (con.geom1 != floor && con.geom2 != floor) continue;
      mjtNum f[6];
      mj_contactForce(m, d, c, f);
      const double normal = f[0] * con.frame[2];  // world z of the normal force
      fz += std::abs(normal);
      mx += std::abs(normal) * con.pos[0];
    }
    const double cop = fz > 1e-6 ? mx / fz : std::nan("");
    const double hip_height = d->qpos[root_z];
    r.samples.push_back({d->time, cop, s.x_zmp, d->qpos[root_pitch], s.q(th3), hip_height, fz});
    if (fz > 0.05 * p("g") * 20) {
      const double e = cop - s.x_zmp;
      err2 += e * e;
      ++contact_samples;
      r.cop_error_max = std::max(r.cop_error_max, std::abs(e));
      const bool ds = s.phase == Phase::double_support;
      r.cop_margin_min = std::min(r.cop_margin_min, std::min(cop - (s.stance_x - (ds ? g.step_length : 0) - g.sole_length / 2),
                                                             s.stance_x + g.sole_length / 2 - cop));
    }
    // stance foot slip: the stance foot of this step, from its single-support start
    const int stance_body = s.step % 2 == 0 ? footL : footR;
    if (s.step != last_step && s.phase == Phase::single_support) {
      stance_foot_start = d->xpos[3 * stance_body];
      last_step = s.step;
    }
    if (s.step == last_step) r.foot_slip_max = std::max(r.foot_slip_max, std::abs(d->xpos[3 * stance_body] - stance_foot_start));
    for (int side = 0; side < 2; ++side) {
      const int level = side == 0 ? levelL : levelR, rack = side == 0 ? rackL : rackR;
      r.rolling_violation_max = std::max(r.rolling_violation_max, std::abs(d->qpos[rack] - p("R") * (d->qpos[level] + p("beta"))));
    }
    if (hip_height < 0.6 * (p("l1") + p("l2") + p("R")) || std::abs(d->qpos[root_pitch]) > 1.0) {
      r.fell = true;
      r.fell_at = d->time;
      break;
    }
    r.steps_completed = static_cast<int>(d->time / g.step_period);
    if (n % every == 0) {
      std::vector<double> frame;
      for (const char* body : {"torso", "thighL", "shankL", "footL", "thighR", "shankR", "footR"}) {
        const int id = mj_name2id(m, mjOBJ_BODY, body);
        frame.push_back(d->xpos[3 * id]);
        frame.push_back(d->xpos[3 * id + 2]);
      }
      r.stick_frames.push_back(frame);
    }
  }
  if (!r.fell) r.steps_completed = g.steps;
  r.cop_error_rms = contact_samples > 0 ? std::sqrt(err2 / contact_samples) : 0;
  mj_deleteData(d);
  mj_deleteModel(m);
  return r;
}

}  // namespace biped
