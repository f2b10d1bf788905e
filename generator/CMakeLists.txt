# The generator: a library first (bipedgen_core), a CLI second (bipedgen).
add_library(bipedgen_core
  src/trig_ring.cpp
  src/expression_text.cpp
  src/monomial_split.cpp
  src/expression_parser.cpp
  src/robot_description.cpp
  src/model_file.cpp
  src/kinematics.cpp
  src/lagrange.cpp
  src/zmp_symbolic.cpp
  src/numeric_probe.cpp
  src/printed_formulas.cpp
  src/correction_search.cpp
  src/paper_check.cpp
  src/verify_report.cpp
  src/codegen/expression_dag.cpp
  src/codegen/constant_pool.cpp
  src/codegen/polynomial_emitter.cpp
  src/codegen/cpp_expression.cpp
  src/codegen/model_header.cpp
)
target_include_directories(bipedgen_core PUBLIC include)
target_link_libraries(bipedgen_core PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
# -Wno-restrict: a known false positive of GCC 12 in std::string concatenation
target_compile_options(bipedgen_core PRIVATE -Wall -Wextra -Wno-restrict)

add_executable(bipedgen src/main.cpp)
target_link_libraries(bipedgen PRIVATE bipedgen_core biped_files CLI11::CLI11)
target_compile_definitions(bipedgen PRIVATE BIPEDGEN_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(bipedgen::bipedgen ALIAS bipedgen)
