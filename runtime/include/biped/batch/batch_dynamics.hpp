#pragma once
// H, c and G of a generated model at many states at once: the emitted dynamics() template
// instantiated on a SIMD pack (simd_pack.hpp; Lane = Pack, the default where it is 4 lanes or
// more), over states in structure-of-arrays layout, the last n % lanes states by the scalar
// function (all of them for Lane = double). No heap; the same operations as the
// scalar code, so the same results but for the vectorised sin/cos (tests: 1e-13 relative).
//
// Layout, for n states of a model of N coordinates:
//   q, qd  coordinate i of state s at [i * n + s]            (N * n values)
//   H      entry (i, j) of state s at [(i * N + j) * n + s]  (N * N * n)
//   c, G   entry i of state s at [i * n + s]                 (N * n)
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "biped/batch/simd_pack.hpp"
#include "biped/planning/generated_models.hpp"

namespace biped {

template <class Traits, class Lane = BatchLane>
class BatchDynamics {
 public:
  static constexpr int kDof = Traits::dof;
  static constexpr std::size_t kLanesPerCall = kLanes<Lane>;

  explicit BatchDynamics(const ParameterSet& robot)
      : scalar_(constants_of<Traits>(robot)), packed_(Traits::constants(params_of<Lane>(robot))) {}

  // n = q.size() / N states; throws std::invalid_argument if the spans' sizes do not agree.
  void operator()(std::span<const double> q, std::span<const double> qd, std::span<double> H, std::span<double> c,
                  std::span<double> G) const {
    const std::size_t n = q.size() / kDof;
    check_sizes(n, q, qd, H, c, G);
    std::size_t s = 0;
    if constexpr (kLanesPerCall > 1)
      for (; s + kLanesPerCall <= n; s += kLanesPerCall) evaluate<Lane>(packed_, n, s, q, qd, H, c, G);
    for (; s < n; ++s) evaluate<double>(scalar_, n, s, q, qd, H, c, G);
  }

 private:
  template <class S>
  static void load(S& v, const double* from) {
    if constexpr (std::is_same_v<S, double>)
      v = *from;
    else
      v.copy_from(from, std::experimental::element_aligned);
  }
  template <class S>
  static void store(const S& v, double* to) {
    if constexpr (std::is_same_v<S, double>)
      *to = v;
    else
      v.copy_to(to, std::experimental::element_aligned);
  }

  // States s .. s + lanes - 1 (one state for S = double).
  template <class S>
  static void evaluate(const typename Traits::template Constants<S>& k, std::size_t n, std::size_t s, std::span<const double> q,
                       std::span<const double> qd, std::span<double> H, std::span<double> c, std::span<double> G) {
    typename Traits::template Vector<S> qs, qds, cs, Gs;
    typename Traits::template Matrix<S> Hs;
    for (int i = 0; i < kDof; ++i) {
      load(qs(i), &q[i * n + s]);
      load(qds(i), &qd[i * n + s]);
    }
    dynamics(k, qs, qds, Hs, cs, Gs);
    for (int i = 0; i < kDof; ++i) {
      store(cs(i), &c[i * n + s]);
      store(Gs(i), &G[i * n + s]);
      for (int j = 0; j < kDof; ++j) store(Hs(i, j), &H[(i * kDof + j) * n + s]);
    }
  }

  static void check_sizes(std::size_t n, std::span<const double> q, std::span<const double> qd, std::span<double> H, std::span<double> c,
                          std::span<double> G) {
    const std::size_t N = kDof;
    if (q.size() != N * n || qd.size() != N * n || H.size() != N * N * n || c.size() != N * n || G.size() != N * n)
      throw std::invalid_argument(std::string("BatchDynamics<") + Traits::name + ">: for " + std::to_string(n) +
                                  " states q, qd, c, G need " + std::to_string(N * n) + " values each and H " + std::to_string(N * N * n) +
                                  "; got q " + std::to_string(q.size()) + ", qd " + std::to_string(qd.size()) + ", H " +
                                  std::to_string(H.size()) + ", c " + std::to_string(c.size()) + ", G " + std::to_string(G.size()));
  }

  typename Traits::template Constants<double> scalar_;
  typename Traits::template Constants<Lane> packed_;
};

}  // namespace biped
