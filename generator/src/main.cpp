#include <iostream>
#include "bipedgen/model_file.hpp"
#include "bipedgen/lagrange.hpp"
int main(int argc, char** argv) {
  auto robot = bipedgen::load_robot(argv[1]);
  auto ring = robot.ring();
  for (auto name : {"stance_torso", "swing", "full_ss"}) {
    auto k = bipedgen::build_kinematics(robot, name, ring);
    auto m = bipedgen::derive_mechanics(k);
    std::cout << name << "\n";
    if (std::string(name) != "full_ss") {
    for (size_t i = 0; i < m.dof(); ++i) {
      for (size_t j = 0; j < m.dof(); ++j) std::cout << "H" << i << j << " = " << ring.to_harmonic(m.H(i,j)) << "\n";
      std::cout << "c" << i << " = " << ring.to_harmonic(m.c(i,0)) << "\n";
      std::cout << "G" << i << " = " << ring.to_harmonic(m.G(i,0)) << "\n";
    }
    std::cout << "P = " << ring.to_harmonic(m.P) << "\n";
    }
  }
}
