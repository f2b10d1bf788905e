// The emitted impact map (impact(), impact_<contact>(), impact_and_swap() of a floating view) on
// the compass gait (generator/models/compass_gait.yaml, Goswami, Thuilot and Espiau 1998), judged
// by routes that share no code with it: the robot's three point masses placed and moved here by
// hand from the model's definition (foot, leg mass at a, hip at a + b, absolute angles from the
// vertical), not from the emitted H, J or positions.
//   - the angular momentum of the whole robot about the impact point is conserved through the
//     impact (the impulse acts there), and so is the old stance leg's about the hip (the hip's
//     impulse is internal, the lifted foot takes none);
//   - the linear momentum jumps by the impulse;
//   - the struck foot ends at rest; at a heel-strike state the impulse pushes (up) and lies in a
//     friction cone;
//   - the leg swap relabels the robot without moving it (and the paper's floating view's too: its
//     chain (2)-(7) on the turned base, by hand).
// Negative controls feed the same checks broken maps (the jump's sign flipped, the impulse at the
// wrong foot): they must fail.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "bipedgen/compass_gait/floating.hpp"
#include "bipedgen/paper_biped/floating.hpp"

namespace {
namespace cg = bipedgen::compass_gait;
namespace fl = cg::floating;
using Vec4 = fl::Vector<double>;

cg::Params<double> compass_params() {
  const YAML::Node file = YAML::LoadFile(std::string(BIPEDGEN_TEST_DATA) + "/compass_gait_params.yaml");
  return cg::make_params<double>([&](const std::string& name) { return file[name].as<double>(); });
}

// The compass gait by hand: q = (x, y, th_st, th_sw), the stance foot at (x, y); columns
// leg_st, hip, leg_sw, foot_sw (foot_sw has no mass).
struct Robot {
  Eigen::Matrix<double, 2, 4> r, v;
  Eigen::Vector3d m;
};

Robot by_hand(const cg::Params<double>& p, const Vec4& q, const Vec4& qd) {
  const double L = p.a + p.b, s1 = std::sin(q(2)), c1 = std::cos(q(2)), s2 = std::sin(q(3)), c2 = std::cos(q(3));
  const double w1 = qd(2), w2 = qd(3);
  Robot out;
  out.m << p.m, p.mh, p.m;
  const Eigen::Vector2d foot(q(0), q(1)), foot_v(qd(0), qd(1));
  const Eigen::Vector2d hip = foot + L * Eigen::Vector2d(s1, c1), hip_v = foot_v + L * w1 * Eigen::Vector2d(c1, -s1);
  out.r.col(0) = foot + p.a * Eigen::Vector2d(s1, c1);
  out.v.col(0) = foot_v + p.a * w1 * Eigen::Vector2d(c1, -s1);
  out.r.col(1) = hip;
  out.v.col(1) = hip_v;
  out.r.col(2) = hip - p.b * Eigen::Vector2d(s2, c2);
  out.v.col(2) = hip_v - p.b * w2 * Eigen::Vector2d(c2, -s2);
  out.r.col(3) = hip - L * Eigen::Vector2d(s2, c2);
  out.v.col(3) = hip_v - L * w2 * Eigen::Vector2d(c2, -s2);
  return out;
}

// Counter-clockwise angular momentum about `at` of the masses in `columns`.
double angular_momentum(const Robot& s, const Eigen::Vector2d& at, std::initializer_list<int> columns) {
  double h = 0;
  for (const int i : columns) {
    const Eigen::Vector2d d = s.r.col(i) - at;
    h += s.m(i) * (d.x() * s.v(1, i) - d.y() * s.v(0, i));
  }
  return h;
}

Eigen::Vector2d momentum(const Robot& s) { return s.v.leftCols<3>() * s.m; }

// What the independent checks measure for one impact of the swing foot: relative residuals.
struct Residuals {
  double whole = 0;       // angular momentum of the whole robot about the impact point
  double stance_leg = 0;  // of the old stance leg about the hip
  double linear = 0;      // linear momentum jump against the impulse
  double foot_speed = 0;  // the struck foot's speed after the impact
};

Residuals residuals(const cg::Params<double>& p, const Vec4& q, const Vec4& qd_minus, const Vec4& qd_plus, const Eigen::Vector2d& impulse) {
  const Robot before = by_hand(p, q, qd_minus), after = by_hand(p, q, qd_plus);
  const Eigen::Vector2d strike = before.r.col(3), hip = before.r.col(1);
  const double scale = std::max(1.0, (before.v.leftCols<3>() * before.m.asDiagonal()).cwiseAbs().maxCoeff() * (p.a + p.b));
  Residuals out;
  out.whole = std::abs(angular_momentum(after, strike, {0, 1, 2}) - angular_momentum(before, strike, {0, 1, 2})) / scale;
  out.stance_leg = std::abs(angular_momentum(after, hip, {0}) - angular_momentum(before, hip, {0})) / scale;
  out.linear = (momentum(after) - momentum(before) - impulse).cwiseAbs().maxCoeff() / scale;
  out.foot_speed = after.v.col(3).norm() / std::max(1.0, before.v.col(3).norm());
  return out;
}

// A heel-strike state on level ground: the legs at +-0.2 rad (both feet down), the stance foot at
// rest, the stance leg rotating forward and the swing foot coming down ahead of it.
Vec4 heel_strike_q() { return {0.3, 0.0, 0.2, -0.2}; }
Vec4 heel_strike_qd() { return {0.0, 0.0, 1.1, 0.4}; }

}  // namespace

TEST_CASE("compass gait impact: angular momentum about the impact point and the hip conserved", "[impact]") {
  const cg::Params<double> p = compass_params();
  const auto k = fl::constants(p);
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> angle(-0.6, 0.6), place(-1, 1), rate(-3, 3);
  Residuals worst;
  for (int t = 0; t < 1000; ++t) {
    Vec4 q, qd;
    q << place(rng), place(rng), angle(rng), angle(rng);
    qd << rate(rng), rate(rng), rate(rng), rate(rng);
    if (t == 0) q = heel_strike_q(), qd = heel_strike_qd();
    Vec4 qd_plus;
    Eigen::Vector2d impulse;
    fl::impact_foot_sw(k, q, qd, qd_plus, impulse);
    const Residuals r = residuals(p, q, qd, qd_plus, impulse);
    worst.whole = std::max(worst.whole, r.whole);
    worst.stance_leg = std::max(worst.stance_leg, r.stance_leg);
    worst.linear = std::max(worst.linear, r.linear);
    worst.foot_speed = std::max(worst.foot_speed, r.foot_speed);
  }
  WARN("compass gait impact over 1000 states, worst relative residuals: angular momentum about the impact point "
       << worst.whole << ", old stance leg's about the hip " << worst.stance_leg << ", linear momentum - impulse " << worst.linear
       << ", struck foot's speed after " << worst.foot_speed);
  CHECK(worst.whole < 1e-12);
  CHECK(worst.stance_leg < 1e-12);
  CHECK(worst.linear < 1e-12);
  CHECK(worst.foot_speed < 1e-12);
}

TEST_CASE("compass gait heel strike: the struck foot stops, the impulse pushes and lies in its friction cone", "[impact]") {
  const cg::Params<double> p = compass_params();
  const auto k = fl::constants(p);
  const Vec4 q = heel_strike_q(), qd = heel_strike_qd();
  const Robot before = by_hand(p, q, qd);
  REQUIRE(std::abs(before.r(1, 3)) < 1e-15);  // both feet on the ground
  REQUIRE(before.v(1, 3) < 0);                // the swing foot comes down
  Vec4 qd_plus;
  Eigen::Vector2d impulse;
  fl::impact_foot_sw(k, q, qd, qd_plus, impulse);
  const Robot after = by_hand(p, q, qd_plus);
  const double mu = 0.6;  // a friction coefficient of rubber on concrete, and more than this state needs
  WARN("heel strike at th = +-0.2 rad: impulse ("
       << impulse.x() << ", " << impulse.y() << ") N s, |F_x| / F_y " << std::abs(impulse.x()) / impulse.y() << "; struck foot after: ("
       << after.v(0, 3) << ", " << after.v(1, 3) << ") m/s; the old stance foot lifts at " << qd_plus(1) << " m/s");
  CHECK(after.v.col(3).norm() < 1e-12);
  CHECK(impulse.y() > 0);
  CHECK(std::abs(impulse.x()) <= mu * impulse.y());
  CHECK(qd_plus(1) >= 0);  // the old stance foot leaves the ground: no second impact
  // the by-index and by-name functions agree
  Vec4 by_index;
  Eigen::Vector2d impulse_by_index;
  fl::impact(k, q, qd, fl::kSwingContact, by_index, impulse_by_index);
  CHECK(by_index == qd_plus);
  CHECK(impulse_by_index == impulse);
}

TEST_CASE("compass gait heel strike then leg swap: the robot relabelled, not moved, and at rest on its new foot", "[impact]") {
  const cg::Params<double> p = compass_params();
  const auto k = fl::constants(p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-0.6, 0.6), place(-1, 1), rate(-3, 3);
  double worst = 0;
  for (int t = 0; t < 200; ++t) {
    Vec4 q, qd;
    q << place(rng), place(rng), angle(rng), angle(rng);
    qd << rate(rng), rate(rng), rate(rng), rate(rng);
    Vec4 q_next, qd_next, qd_plus;
    Eigen::Vector2d impulse, impulse_alone;
    fl::impact_and_swap(p, k, q, qd, q_next, qd_next, impulse);
    fl::impact_foot_sw(k, q, qd, qd_plus, impulse_alone);
    CHECK(impulse == impulse_alone);
    const Robot old = by_hand(p, q, qd_plus), next = by_hand(p, q_next, qd_next);
    // next's stance foot (its base) is the old swing foot; its leg_st the old leg_sw and back
    const std::array<std::pair<int, int>, 3> same = {{{0, 2}, {1, 1}, {2, 0}}};
    for (const auto& [n, o] : same) {
      worst = std::max(worst, (next.r.col(n) - old.r.col(o)).cwiseAbs().maxCoeff());
      worst = std::max(worst, (next.v.col(n) - old.v.col(o)).cwiseAbs().maxCoeff());
    }
    worst = std::max(worst, (Eigen::Vector2d(q_next(0), q_next(1)) - old.r.col(3)).cwiseAbs().maxCoeff());
    worst = std::max(worst, std::abs(qd_next(0)) + std::abs(qd_next(1)));  // the new stance foot at rest
  }
  WARN("impact_and_swap over 200 states: worst position or velocity moved by the swap " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("negative control: broken impact maps fail the independent checks", "[impact]") {
  const cg::Params<double> p = compass_params();
  const auto k = fl::constants(p);
  const Vec4 q = heel_strike_q(), qd = heel_strike_qd();
  Vec4 qd_plus, qd_stance;
  Eigen::Vector2d impulse, impulse_stance;
  fl::impact_foot_sw(k, q, qd, qd_plus, impulse);
  // the jump applied with the wrong sign (qd_minus - H^-1 J^T F), the impulse reported as it is
  const Residuals flipped = residuals(p, q, qd, qd - (qd_plus - qd), impulse);
  CHECK(flipped.linear > 1e-3);
  CHECK(flipped.foot_speed > 1e-3);
  // the impulse applied at the wrong foot (the stance foot's impact taken for the swing foot's)
  const Vec4 moving = qd + Vec4(0.5, -0.5, 0, 0);  // the stance foot moving, so that its impact does something
  fl::impact_foot_st(k, q, moving, qd_stance, impulse_stance);
  const Residuals wrong_foot = residuals(p, q, moving, qd_stance, impulse_stance);
  CHECK(wrong_foot.whole > 1e-3);
  CHECK(wrong_foot.foot_speed > 1e-3);
}

namespace {
namespace paper = bipedgen::paper_biped;
using Vec8 = paper::floating::Vector<double>;

paper::Params<double> paper_params() {
  const YAML::Node file = YAML::LoadFile(BIPED_ROBOT_FILE);
  return paper::make_params<double>([&](const std::string& name) { return file[name].as<double>(); });
}

// The paper's points (2)-(7) by hand on the free base: columns aL, kneeL, hip, kneeR, aR, soleR, soleL.
Eigen::Matrix<double, 2, 7> paper_points(const paper::Params<double>& p, const Vec8& q) {
  const double d1L = q(3), th2L = q(4), d1R = q(6), th2R = q(7);
  const auto along = [](double length, double angle) { return Eigen::Vector2d(length * std::sin(angle), length * std::cos(angle)); };
  Eigen::Matrix<double, 2, 7> model;  // in the model file's frame, the stance sole at the origin
  model.col(0) = Eigen::Vector2d(d1L, p.R);
  model.col(1) = model.col(0) + along(p.l1, p.beta + d1L / p.R);
  model.col(2) = model.col(1) + along(p.l2, th2L);
  model.col(3) = model.col(2) - along(p.l2, th2R);
  model.col(4) = model.col(3) - along(p.l1, p.beta + d1R / p.R);
  model.col(5) = model.col(4) - Eigen::Vector2d(d1R, p.R);
  model.col(6) = Eigen::Vector2d::Zero();
  const double c = std::cos(q(2)), s = std::sin(q(2));
  Eigen::Matrix2d turn;
  turn << c, s, -s, c;  // base_pitch turns the frame about the stance sole
  return (turn * model).colwise() + Eigen::Vector2d(q(0), q(1));
}
}  // namespace

TEST_CASE("the paper's heel strike then leg swap: every point relabelled, not moved", "[impact]") {
  namespace fl = paper::floating;
  const paper::Params<double> p = paper_params();
  const auto k = fl::constants(p);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), rack(-0.05, 0.05), base(-0.5, 0.5), rate(-2, 2);
  const std::array<int, 7> relabelled = {4, 3, 2, 1, 0, 6, 5};  // aL <-> aR, kneeL <-> kneeR, hip, soleR <-> soleL
  double worst_position = 0, worst_velocity = 0, worst_rest = 0;
  const double h = 1e-7;  // central differences along q' at both states: O(h^2) apart (the two lines only touch)
  for (int t = 0; t < 200; ++t) {
    Vec8 q, qd;
    for (int i = 0; i < fl::kDof; ++i) {
      q(i) = fl::kCoordinateIsAngle[i] ? angle(rng) : i < fl::kBaseCoordinates ? base(rng) : rack(rng);
      qd(i) = rate(rng);
    }
    Vec8 q_next, qd_next, qd_plus;
    Eigen::Vector2d impulse;
    fl::impact_and_swap(p, k, q, qd, q_next, qd_next, impulse);
    fl::impact_soleR(k, q, qd, qd_plus, impulse);
    const Eigen::Matrix<double, 2, 7> before = paper_points(p, q), after = paper_points(p, q_next);
    const Eigen::Matrix<double, 2, 7> v_before = (paper_points(p, q + h * qd_plus) - paper_points(p, q - h * qd_plus)) / (2 * h);
    const Eigen::Matrix<double, 2, 7> v_after = (paper_points(p, q_next + h * qd_next) - paper_points(p, q_next - h * qd_next)) / (2 * h);
    for (size_t i = 0; i < relabelled.size(); ++i) {
      const auto n = static_cast<Eigen::Index>(i), o = static_cast<Eigen::Index>(relabelled.at(i));
      worst_position = std::max(worst_position, (after.col(n) - before.col(o)).cwiseAbs().maxCoeff());
      worst_velocity = std::max(worst_velocity, (v_after.col(n) - v_before.col(o)).cwiseAbs().maxCoeff());
    }
    worst_rest = std::max(worst_rest, v_after.col(6).cwiseAbs().maxCoeff());  // the new stance sole, struck: at rest
  }
  WARN("paper floating view, impact_and_swap over 200 states: worst point moved by the swap "
       << worst_position << " m, velocity changed " << worst_velocity << " m/s (central differences), new stance sole's speed "
       << worst_rest);
  CHECK(worst_position < 1e-12);
  CHECK(worst_velocity < 1e-6);
  CHECK(worst_rest < 1e-6);
}
