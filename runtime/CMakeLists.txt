# The runtime: gait and ZMP computation on the generated model headers.
add_library(biped_runtime
  src/parameter_file.cpp
  src/eval_command.cpp
)
target_include_directories(biped_runtime PUBLIC include)
target_link_libraries(biped_runtime PUBLIC bipedgen_models Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(biped_runtime PRIVATE -Wall -Wextra)

add_executable(biped src/biped_main.cpp)
target_link_libraries(biped PRIVATE biped_runtime CLI11::CLI11)
