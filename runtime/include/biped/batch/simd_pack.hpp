#pragma once
// A pack of doubles as wide as the target's vector registers (std::experimental::simd:
// 2 lanes on baseline x86-64, 4 with AVX2, 8 with AVX-512, as -march decides), made a scalar
// type Eigen can store, so the generated model templates can be instantiated on it: each
// operation of the emitted code then works on `lanes` states at once. sin and cos of a pack
// are libstdc++'s vectorised kernels (found by argument-dependent lookup from the emitted
// code's unqualified calls); tests/test_batch_dynamics.cpp measures them against std::sin/cos.
#include <Eigen/Core>
#include <cstddef>
#include <experimental/simd>
#include <type_traits>

namespace biped {

using Pack = std::experimental::native_simd<double>;
inline constexpr std::size_t kPackLanes = Pack::size();

// What the batch evaluates on by default: packs where they measured faster than the scalar
// code (4 lanes and more: AVX2, AVX-512), the scalar double on baseline x86-64, where the
// 2-lane sin/cos measured slower than glibc's scalar ones (bench/bench_batch.cpp).
using BatchLane = std::conditional_t<(kPackLanes >= 4), Pack, double>;

template <class Lane>
inline constexpr std::size_t kLanes = 1;
template <>
inline constexpr std::size_t kLanes<Pack> = kPackLanes;

}  // namespace biped

namespace Eigen {
// Storage and element access only: the emitted code does its arithmetic on the scalars itself.
template <>
struct NumTraits<biped::Pack> : GenericNumTraits<double> {
  using Real = biped::Pack;
  using NonInteger = biped::Pack;
  using Nested = biped::Pack;
  using Literal = biped::Pack;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 1, MulCost = 1 };
};
}  // namespace Eigen
