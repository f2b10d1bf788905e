#include "biped/passive/passive_walk.hpp"

#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "biped/io/range_option.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped::passive {
namespace {

using Vec = stance_view::Vector<double>;
using FVec = impact_view::Vector<double>;
using FContacts = Eigen::Matrix<double, 2 * impact_view::kContacts, 1>;

int index_of(const char* const* names, int count, const char* name) {
  for (int i = 0; i < count; ++i)
    if (std::strcmp(names[i], name) == 0) return i;
  return -1;
}

// The stance and swing contacts of single_support: the floating view's kStanceContact and
// kSwingContact, found by name in single_support's contacts.
int stance_contact() {
  return index_of(stance_view::kContactNames.data(), stance_view::kContacts, impact_view::kContactNames[impact_view::kStanceContact]);
}
int swing_contact() {
  return index_of(stance_view::kContactNames.data(), stance_view::kContacts, impact_view::kContactNames[impact_view::kSwingContact]);
}

// What the CVODE callbacks read.
struct Phase {
  const stance_view::Constants<double>* k;
  double c, s;            // cos and sin of the slope
  int swing;              // single_support's index of the swing contact
  std::vector<int> body;  // the named points that are not contacts: the robot's body, which must stay above the slope
};

// Height above the slope line through the stance foot (the origin), which descends towards +x.
double height(const Phase& ph, double x, double y) { return ph.c * y + ph.s * x; }
// Distance along the slope, downhill.
double along(const Phase& ph, double x, double y) { return ph.c * x - ph.s * y; }

int rhs(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* data) {
  const Phase& ph = *static_cast<const Phase*>(data);
  const sunrealtype* v = N_VGetArrayPointer(y);
  sunrealtype* out = N_VGetArrayPointer(ydot);
  const Vec q = Eigen::Map<const Vec>(v), qd = Eigen::Map<const Vec>(v + kDof);
  const Vec qdd = stance_view::forward_dynamics(*ph.k, q, qd, Vec::Zero().eval());  // passive: no torque
  for (int i = 0; i < kDof; ++i) {
    out[i] = qd(i);
    out[kDof + i] = qdd(i);
  }
  return 0;
}

// g[0]: the swing foot's height above the slope (heel strike when it reaches 0 going down and the
// foot is in front); g[1]: the lowest body point's height (a fall).
int roots(sunrealtype /*t*/, N_Vector y, sunrealtype* g, void* data) {
  const Phase& ph = *static_cast<const Phase*>(data);
  const Vec q = Eigen::Map<const Vec>(N_VGetArrayPointer(y));
  const auto contacts = stance_view::contact_positions(*ph.k, q);
  g[0] = height(ph, contacts(0, ph.swing), contacts(1, ph.swing));
  const auto points = stance_view::point_positions(*ph.k, q);
  g[1] = 1e300;
  for (const int i : ph.body) g[1] = std::min(g[1], height(ph, points(0, i), points(1, i)));
  return 0;
}

// CVODE's objects, freed in every case.
struct Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  Cvode() {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  }
  Cvode(const Cvode&) = delete;
  Cvode& operator=(const Cvode&) = delete;
  ~Cvode() {
    if (mem != nullptr) CVodeFree(&mem);
    if (LS != nullptr) SUNLinSolFree(LS);
    if (A != nullptr) SUNMatDestroy(A);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }
};

// CVODE's messages would go to stderr; its failures come back as flags, which step() reports.
void silent(int /*code*/, const char* /*module*/, const char* /*function*/, char* /*message*/, void* /*data*/) {}

void check(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(fmt::format("CVODE: {} failed ({})", call, flag));
}

}  // namespace

std::vector<std::string> state_names() {
  std::vector<std::string> out;
  out.reserve(kState);
  for (int i = 0; i < kDof; ++i) out.emplace_back(stance_view::Traits::coordinate_names[i]);
  for (int i = 0; i < kDof; ++i) out.push_back(std::string(stance_view::Traits::coordinate_names[i]) + "_dot");
  return out;
}

Walker::Walker(const Params& p, double slope_rad, Options options)
    : p_(p), ks_(stance_view::Traits::constants(p)), kf_(impact_view::Traits::constants(p)), slope_(slope_rad), options_(options) {
  static_assert(impact_view::Traits::has_impact && impact_view::Traits::has_swap, "the floating view must have impact_and_swap");
  if (stance_contact() < 0 || swing_contact() < 0)
    throw bipedgen::InternalError("single_support lacks the floating view's stance or swing contact");
  const auto points = stance_view::point_positions(ks_, Vec::Zero().eval());
  length_scale_ = 0;
  for (int i = 0; i < stance_view::kPoints; ++i) length_scale_ = std::max(length_scale_, points.col(i).norm());
  time_scale_ = std::sqrt(length_scale_ / p.g);
}

Section Walker::reduce(const State& x) {
  Section z;
  z.head(kDof - 1) = x.head(kDof - 1);
  z.tail(kDof) = x.tail(kDof);
  return z;
}

State Walker::section_state(const Section& z) const {
  State x;
  x.head(kDof - 1) = z.head(kDof - 1);
  x.tail(kDof) = z.tail(kDof);
  // the swing foot on the slope: Newton on its height in the last coordinate, from the mirror
  // image of the stance leg about the slope's normal (exact for the compass gait's equal legs)
  const double c = std::cos(slope_), s = std::sin(slope_);
  const int sw = swing_contact();
  double& last = x(kDof - 1);
  last = 2 * slope_ - x(0);
  for (int it = 0; it < 20; ++it) {
    const Vec q = x.head(kDof);
    const auto pos = stance_view::contact_positions(ks_, q);
    const double h = c * pos(1, sw) + s * pos(0, sw);
    if (std::abs(h) < 1e-15 * length_scale_) break;
    const auto J = stance_view::contact_jacobians(ks_, q);
    const Eigen::Index row = 2 * static_cast<Eigen::Index>(sw);
    const double dh = c * J(row + 1, kDof - 1) + s * J(row, kDof - 1);
    if (dh == 0) break;
    last -= h / dh;
  }
  return x;
}

std::optional<Step> Walker::step(const State& x0, std::string* why, std::vector<Sample>* samples, double sample_period) const {
  Phase ph{&ks_, std::cos(slope_), std::sin(slope_), swing_contact(), {}};
  for (int i = 0; i < stance_view::kPoints; ++i)
    if (index_of(stance_view::kContactNames.data(), stance_view::kContacts, stance_view::kPointNames[i]) < 0) ph.body.push_back(i);
  Cvode cv;
  cv.y = N_VNew_Serial(kState, cv.ctx);
  std::copy(x0.data(), x0.data() + kState, N_VGetArrayPointer(cv.y));
  cv.mem = CVodeCreate(CV_ADAMS, cv.ctx);
  if (cv.mem == nullptr) throw std::runtime_error("CVodeCreate failed");
  check(CVodeSetErrHandlerFn(cv.mem, silent, nullptr), "CVodeSetErrHandlerFn");
  check(CVodeInit(cv.mem, rhs, 0.0, cv.y), "CVodeInit");
  check(CVodeSStolerances(cv.mem, options_.rtol, options_.atol), "CVodeSStolerances");
  check(CVodeSetUserData(cv.mem, &ph), "CVodeSetUserData");
  cv.A = SUNDenseMatrix(kState, kState, cv.ctx);
  cv.LS = SUNLinSol_Dense(cv.y, cv.A, cv.ctx);
  check(CVodeSetLinearSolver(cv.mem, cv.LS, cv.A), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(cv.mem, 200000), "CVodeSetMaxNumSteps");
  check(CVodeRootInit(cv.mem, 2, roots), "CVodeRootInit");
  std::array<int, 2> directions = {-1, -1};  // the foot coming down; the body going down
  check(CVodeSetRootDirection(cv.mem, directions.data()), "CVodeSetRootDirection");
  const double t_max = 20 * time_scale_;
  check(CVodeSetStopTime(cv.mem, t_max), "CVodeSetStopTime");
  // the foot must be in front by more than this: where the legs pass each other at mid-stance the
  // swing foot crosses the slope at the stance foot itself (the scuffing the model ignores)
  const double ahead_min = 1e-6 * length_scale_;
  const auto fail = [&](const std::string& problem) -> std::optional<Step> {
    if (why != nullptr) *why = problem;
    return std::nullopt;
  };
  const auto state_now = [&] {
    State x;
    std::copy(N_VGetArrayPointer(cv.y), N_VGetArrayPointer(cv.y) + kState, x.data());
    return x;
  };
  // sampled output every sample_period, and at the heel strike
  const double dt = samples != nullptr ? sample_period : 0;
  if (samples != nullptr) {
    samples->clear();
    samples->push_back({0.0, x0});
  }
  double t = 0;
  int next_sample = 1;
  for (;;) {
    const double tout = dt > 0 ? std::min(next_sample * dt, t_max) : t_max;
    const int flag = CVode(cv.mem, tout, cv.y, &t, CV_NORMAL);
    if (flag < 0) return fail(fmt::format("CVODE failed at t = {:.4g} s ({})", t, flag));
    if (flag == CV_ROOT_RETURN) {
      std::array<int, 2> found = {0, 0};
      check(CVodeGetRootInfo(cv.mem, found.data()), "CVodeGetRootInfo");
      if (found[1] != 0) return fail(fmt::format("the robot falls (its body reaches the slope at t = {:.4g} s)", t));
      const State x = state_now();
      const Vec q = x.head(kDof);
      const auto pos = stance_view::contact_positions(ks_, q);
      if (along(ph, pos(0, ph.swing), pos(1, ph.swing)) <= ahead_min) continue;  // mid-stance scuffing: ignored
      Step out;
      out.before = x;
      out.period = t;
      // heel strike: impact_and_swap on the floating view, its base at the stance foot (at rest)
      FVec qf = FVec::Zero(), qdf = FVec::Zero(), q_next, qd_next;
      for (int i = impact_view::Traits::base_coordinates; i < impact_view::kDof; ++i) {
        const int j = index_of(stance_view::kCoordinateNames, kDof, impact_view::kCoordinateNames[i]);
        qf(i) = x(j);
        qdf(i) = x(kDof + j);
      }
      Eigen::Matrix<double, 2, 1> impulse;
      impact_view::impact_and_swap(p_, kf_, qf, qdf, q_next, qd_next, impulse);
      for (int j = 0; j < kDof; ++j) {
        const int i = index_of(impact_view::kCoordinateNames, impact_view::kDof, stance_view::kCoordinateNames[j]);
        out.after(j) = q_next(i);
        out.after(kDof + j) = qd_next(i);
      }
      out.foot_step = q_next.head<2>();
      out.impulse = impulse;
      // the new swing foot (the old stance foot) must leave the slope: its speed away from it
      const FContacts v = impact_view::contact_jacobians(kf_, q_next) * qd_next;
      const Eigen::Index row = 2 * static_cast<Eigen::Index>(impact_view::kSwingContact);
      out.liftoff_speed = ph.c * v(row + 1) + ph.s * v(row);
      out.impulse_normal = ph.c * impulse(1) + ph.s * impulse(0);
      if (samples != nullptr && dt > 0) samples->push_back({t, x});
      return out;
    }
    if (samples != nullptr && dt > 0 && flag == CV_SUCCESS && t < t_max) {
      samples->push_back({t, state_now()});
      ++next_sample;
      continue;
    }
    if (t >= t_max) return fail(fmt::format("no heel strike within {:.3g} s", t_max));
  }
}

std::optional<Section> Walker::stride(const Section& z, std::string* why) const {
  const auto s = step(section_state(z), why);
  if (!s) return std::nullopt;
  return reduce(s->after);
}

std::optional<Eigen::Matrix<double, kSection, kSection>> Walker::stride_jacobian(const Section& z, std::string* why) const {
  // central differences at h and h/2, combined by Richardson's extrapolation: (4 D(h/2) - D(h)) / 3
  // cancels the h^2 term of the truncation error (left: O(h^4), and CVODE's error over h)
  Eigen::Matrix<double, kSection, kSection> J;
  const double h = options_.difference_step;
  for (int j = 0; j < kSection; ++j) {
    std::array<Section, 2> central;
    for (int k = 0; k < 2; ++k) {
      Section e = Section::Zero();
      e(j) = h / (1 + k);
      const auto plus = stride(z + e, why), minus = stride(z - e, why);
      if (!plus || !minus) return std::nullopt;
      central[k] = (*plus - *minus) / (2 * e(j));
    }
    J.col(j) = (4 * central[1] - central[0]) / 3;
  }
  return J;
}

std::optional<Gait> Walker::solve(const Section& guess, std::string* why) const {
  const auto fail = [&](const std::string& problem) -> std::optional<Gait> {
    if (why != nullptr) *why = problem;
    return std::nullopt;
  };
  Section z = guess;
  std::string problem;
  auto Pz = stride(z, &problem);
  if (!Pz) return fail("from the guess: " + problem);
  Section F = *Pz - z;
  int it = 0;
  for (; F.cwiseAbs().maxCoeff() > options_.newton_tolerance; ++it) {
    if (it == options_.newton_iterations)
      return fail(fmt::format("Newton did not converge in {} iterations (|P(x) - x| = {:.2e})", it, F.cwiseAbs().maxCoeff()));
    const auto J = stride_jacobian(z, &problem);
    if (!J) return fail(fmt::format("Newton iteration {}: {}", it + 1, problem));
    const Eigen::Matrix<double, kSection, kSection> A = *J - Eigen::Matrix<double, kSection, kSection>::Identity();
    const Section dz = A.fullPivLu().solve(-F);
    if (!dz.allFinite()) return fail(fmt::format("Newton iteration {}: a singular Jacobian", it + 1));
    // backtracking: halve the step until the residual falls (and a step exists)
    double lambda = 1;
    bool accepted = false;
    for (int half = 0; half < 12 && !accepted; ++half, lambda /= 2) {
      const Section trial = z + lambda * dz;
      const auto Pt = stride(trial, &problem);
      if (!Pt) continue;
      const Section Ft = *Pt - trial;
      if (Ft.cwiseAbs().maxCoeff() < F.cwiseAbs().maxCoeff() || half == 11) {
        z = trial;
        F = Ft;
        accepted = true;
      }
    }
    if (!accepted)
      return fail(fmt::format("Newton iteration {}: no step along the Newton direction has a heel strike ({})", it + 1, problem));
  }
  // the gait: its step, the Jacobian's eigenvalues at the solution
  Gait g;
  g.slope = slope_;
  g.slope_deg = slope_ * 180 / std::numbers::pi;
  g.fixed_point = section_state(z);
  g.iterations = it;
  g.residual = F.cwiseAbs().maxCoeff();
  const auto s = step(g.fixed_point, &problem);
  const auto J = stride_jacobian(z, &problem);
  if (!s || !J) return fail("at the solution: " + problem);
  g.step = *s;
  g.step_period = s->period;
  g.step_length = s->foot_step.norm();
  g.speed = g.step_length / g.step_period;
  if (g.step_length <= 1e-6 * length_scale_) return fail("Newton converged on the standing robot (no step: legs together)");
  Eigen::EigenSolver<Eigen::Matrix<double, kSection, kSection>> eig(*J, false);
  for (int i = 0; i < kSection; ++i) g.eigenvalues.push_back(eig.eigenvalues()(i));
  std::sort(g.eigenvalues.begin(), g.eigenvalues.end(), [](const std::complex<double>& a, const std::complex<double>& b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    if (a.real() != b.real()) return a.real() < b.real();
    return a.imag() < b.imag();
  });
  g.stable = std::all_of(g.eigenvalues.begin(), g.eigenvalues.end(), [](const std::complex<double>& e) { return std::abs(e) < 1; });
  // one step sampled: 100 intervals of the period
  constexpr int kIntervals = 100;
  std::vector<Sample> samples;
  if (!step(g.fixed_point, &problem, &samples, g.step_period / kIntervals)) return fail("sampling the step: " + problem);
  // the last interval may round to a sample a hair before the strike: keep one point per period/100
  if (samples.size() >= 2 && samples.back().t - samples[samples.size() - 2].t < 1e-3 * g.step_period) samples.erase(samples.end() - 2);
  g.samples = std::move(samples);
  return g;
}

std::vector<Section> Walker::default_guesses() const {
  // Just after heel strike: the stance leg behind the slope's normal by alpha, turning forward at
  // omega sqrt(g / L), the swing leg at a fraction of that; the compass gaits of Goswami et al.
  // (alpha 0.27, omega 0.35 at 3 degrees) and of Garcia et al. (0.20, 0.20 at 0.5 degrees) lie
  // near these.
  std::vector<Section> out;
  const double w = 1 / time_scale_;
  for (const double alpha : {0.25, 0.2, 0.3, 0.15})
    for (const double omega : {0.3, 0.2, 0.4})
      for (const double ratio : {0.3, 0.0, 1.0}) {
        State x = State::Zero();
        x(0) = slope_ - alpha;
        x(kDof) = omega * w;
        x(kDof + 1) = ratio * omega * w;
        out.push_back(reduce(x));
      }
  return out;
}

std::vector<double> sweep_slopes(const std::string& range, const char* option) {
  const auto fail = [&](const std::string& problem) { throw bipedgen::InputError(fmt::format("{} {}: {}", option, range, problem)); };
  const std::array<double, 3> parts = biped::range_parts(range, option, "1:5:0.5 (deg)");
  const double from = parts[0], to = parts[1], step = parts[2];
  if (!(from > 0 && from < 45 && to > 0 && to < 45) || !(step != 0)) fail("the slopes must lie in (0, 45) degrees and STEP must not be 0");
  if ((to - from) * step < 0) fail("STEP goes away from TO");
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count > 1000) fail(fmt::format("{:.3g} slopes; the limit is 1000", count));
  std::vector<double> out;
  out.reserve(static_cast<size_t>(count));
  for (int i = 0; i < static_cast<int>(count); ++i) out.push_back(from + i * step);
  return out;
}

}  // namespace biped::passive
