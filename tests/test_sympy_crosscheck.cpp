// full_ss derived a second way: the SymPy pipeline of the benchmark
// (bench/sympy_pipeline.py: T, P, H = Hessian of T, Christoffel c, G, from the
// model file's kinematics written out in Python) must give the generated
// full_ss's H, c, G. Without SymPy (Debian python3-sympy) it says so and checks nothing.
#include <catch2/catch.hpp>

#include "sympy_check.hpp"

TEST_CASE("SymPy's derivation of full_ss gives the generated H, c and G", "[sympy]") {
  const bench::SympyComparison check = bench::compare_sympy_with_generated(BIPEDGEN_SYMPY_SCRIPT, BIPED_ROBOT_FILE);
  if (check.problem && check.problem->rfind("SymPy not found", 0) == 0) {
    WARN(*check.problem << ": not checked");
    return;
  }
  REQUIRE_FALSE(check.problem.has_value());
  INFO("largest relative difference " << check.largest_relative_difference);
  CHECK(check.largest_relative_difference <= 1e-12);
}
