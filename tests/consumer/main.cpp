// Mass matrix of the installed stance_torso model: must be positive definite.
#include <Eigen/Cholesky>
#include <cstdio>

#include <bipedgen/paper_biped/stance_torso.hpp>

int main() {
  namespace st = bipedgen::paper_biped::stance_torso;
  const auto p = st::make_params<double>([](const char* n) {
    const std::string s = n;
    return s == "beta" ? 0.0 : s == "g" ? 9.81 : 0.3;
  });
  const auto H = st::H(st::constants(p), st::Vector<double>(0.01, 0.2, -0.1));
  const bool ok = Eigen::LLT<st::Matrix<double>>(H).info() == Eigen::Success;
  std::printf("H(0,0) = %.6f, positive definite: %s\n", H(0, 0), ok ? "yes" : "no");
  return ok ? 0 : 1;
}
