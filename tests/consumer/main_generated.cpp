// The swing model, generated at this project's build time.
#include <cstdio>
#include <string>

#include <bipedgen/paper_biped/swing.hpp>

int main() {
  namespace sw = bipedgen::paper_biped::swing;
  const auto p = sw::make_params<double>([](const char* n) { return std::string(n) == "beta" ? 0.0 : 0.5; });
  const auto G = sw::G(sw::constants(p), sw::Vector<double>(0.0, 0.3));
  std::printf("G = %.6f %.6f\n", G(0), G(1));
  return G(1) > 0 ? 0 : 1;  // a thigh swung forward is pulled back by gravity
}
