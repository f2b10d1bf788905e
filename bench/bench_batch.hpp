#pragma once
// States per call of the batch benchmarks (bench_batch.cpp), by which bench_main.cpp divides.
#include <cstddef>

namespace bipedgen::bench {
inline constexpr std::size_t kBatchStates = 1024;
}
