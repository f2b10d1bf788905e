# The generator: a library first (bipedgen_core), a CLI second (bipedgen).
add_library(bipedgen_core
  src/trig_ring.cpp
  src/expression_parser.cpp
  src/robot_description.cpp
  src/model_file.cpp
  src/kinematics.cpp
  src/lagrange.cpp
)
target_include_directories(bipedgen_core PUBLIC include)
target_link_libraries(bipedgen_core PUBLIC PkgConfig::GINAC yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(bipedgen_core PRIVATE -Wall -Wextra)

add_executable(bipedgen src/main.cpp)
target_link_libraries(bipedgen PRIVATE bipedgen_core CLI11::CLI11)
