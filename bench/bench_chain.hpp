#pragma once
// The chain-scaling benchmark (bench_chain.cpp): the N it measures and the model file it writes.
#include <string>

namespace bipedgen::bench {

inline constexpr int kChainMin = 3, kChainMax = 20;

// The model file of an N-link planar chain on a fixed base, absolute angles th0..th(N-1), link i
// of mass m_i, inertia I_i, length l_i, its COM c_i along it (tests/data/models/chain20.yaml's form).
std::string chain_model_text(int links);

}  // namespace bipedgen::bench
