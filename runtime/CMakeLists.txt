# The runtime: gait and ZMP computation on the generated model headers.

# Atomic file output, shared with the generator (no other dependencies).
add_library(biped_files src/atomic_file.cpp)
target_include_directories(biped_files PUBLIC include)

add_library(biped_runtime
  src/yaml_input.cpp
  src/parameter_file.cpp
  src/eval_command.cpp
  src/gait_spec.cpp
  src/smooth_profile.cpp
  src/lower_body.cpp
  src/zmp_reference.cpp
  src/cyclic_tridiagonal.cpp
  src/torso_balance.cpp
  src/joint_torques.cpp
  src/walk.cpp
  src/gait_output.cpp
  src/gnuplot_figures.cpp
  src/gait_plots.cpp
  src/mujoco_model.cpp
  src/walker_pose.cpp
  src/walk_tracking.cpp
  src/motor_map.cpp
  src/generated_control.cpp
)
target_include_directories(biped_runtime PUBLIC include)
target_link_libraries(biped_runtime PUBLIC biped_files bipedgen_models Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(biped_runtime PRIVATE -Wall -Wextra -Wno-restrict)  # -Wrestrict: GCC 12 false positive

add_executable(biped src/biped_main.cpp)
target_link_libraries(biped PRIVATE biped_runtime CLI11::CLI11)

# MuJoCo as an independent engine (cross-check, benchmark). Debian's 2.2.2
# package config lists a non-existent qhull include directory, so the
# library and header are used directly.
find_library(MUJOCO_LIBRARY mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(MUJOCO_LIBRARY AND MUJOCO_INCLUDE_DIR)
  add_library(biped_mujoco src/mujoco_calls.cpp src/mujoco_dynamics.cpp src/walker_mjcf.cpp src/floating_inverse_dynamics.cpp src/replay_metrics.cpp src/walking_simulation.cpp src/simulation_output.cpp)
  target_include_directories(biped_mujoco PUBLIC include ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(biped_mujoco PUBLIC biped_runtime ${MUJOCO_LIBRARY})
  target_compile_options(biped_mujoco PRIVATE -Wall -Wextra)
  target_link_libraries(biped PRIVATE biped_mujoco)
  target_compile_definitions(biped PRIVATE BIPED_HAVE_MUJOCO)
else()
  message(STATUS "bipedgen: MuJoCo not found: the MuJoCo cross-check is not built")
endif()
