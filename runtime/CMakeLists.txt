# The runtime: gait and ZMP computation on the generated model headers, in
# folders that follow the data flow: planning/ (the walk), io/ (files in and
# out), mujoco/ (the independent engine: cross-check and replay; the walker's
# pose map, tracking law and the generated controller need no MuJoCo library), cli/.

add_library(biped_runtime
  src/planning/state.cpp
  src/planning/gait_spec.cpp
  src/planning/smooth_profile.cpp
  src/planning/lower_body.cpp
  src/planning/support_polygon.cpp
  src/planning/zmp_reference.cpp
  src/planning/cyclic_tridiagonal.cpp
  src/planning/torso_balance.cpp
  src/planning/joint_torques.cpp
  src/planning/work_limits.cpp
  src/planning/walk.cpp
  src/planning/planned_walk.cpp
  src/planning/plan_limits.cpp
  src/io/parameter_file.cpp
  src/io/gait_file.cpp
  src/io/paper_gait_keys.cpp
  src/io/gait_columns.cpp
  src/io/plan_file.cpp
  src/io/double_support_file.cpp
  src/io/gait_output.cpp
  src/io/gnuplot_figures.cpp
  src/io/gait_plots.cpp
  src/io/stick_figure.cpp
  src/io/range_option.cpp
  src/mujoco/mujoco_model.cpp
  src/mujoco/walker_pose.cpp
  src/mujoco/walk_tracking.cpp
  src/mujoco/generated_controller.cpp
  src/cli/eval_command.cpp
)
target_include_directories(biped_runtime PUBLIC include)
target_include_directories(biped_runtime SYSTEM PRIVATE ${FCCP_INCLUDE_DIR})
# GCC warns inside fccp's error type (a file name cut to its fixed buffer, as intended)
set_source_files_properties(src/io/plan_file.cpp PROPERTIES COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-truncation>)
target_link_libraries(biped_runtime PUBLIC bipedgen_common bipedgen_models Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(biped_runtime PRIVATE -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)  # -Wrestrict: GCC 12 false positive

# biped optimize: one periodic step by direct transcription, solved by IPOPT on the emitted derivatives.
add_library(biped_optimize
  src/io/problem_file.cpp
  src/io/optimised_gait_output.cpp
  src/io/optimised_gait_plots.cpp
  src/optimize/node_constraints.cpp
  src/optimize/double_support_constraints.cpp
  src/optimize/paper_constraints.cpp
  src/optimize/step_objective.cpp
  src/optimize/gait_nlp.cpp
  src/optimize/initial_guess.cpp
  src/optimize/gait_optimizer.cpp
  src/optimize/speed_sweep.cpp
  src/optimize/scripted_start.cpp
  src/optimize/optimize_step.cpp
  src/optimize/paper_lower_body.cpp
  src/io/sweep_output.cpp
)
target_include_directories(biped_optimize PUBLIC include)
target_link_libraries(biped_optimize PUBLIC biped_runtime PkgConfig::IPOPT)
target_compile_options(biped_optimize PRIVATE -Wall -Wextra)

# The generic core's walker: one periodic step of any declared point-foot robot (biped optimize --robot NAME).
add_library(biped_walker
  src/walker/walk_problem.cpp
  src/walker/walk_optimizer.cpp
  src/walker/walk_output.cpp
  src/walker/walk_plots.cpp
  src/walker/bundled_walkers.cpp
)
target_include_directories(biped_walker PUBLIC include)
target_link_libraries(biped_walker PUBLIC biped_runtime rabbit_models PkgConfig::IPOPT)
target_compile_options(biped_walker PRIVATE -Wall -Wextra)

# biped passive: the compass gait's passive walk (CVODE with root finding, Newton on the stride map).
add_library(biped_passive
  src/passive/passive_walk.cpp
  src/passive/gait_search.cpp
  src/io/passive_output.cpp
  src/io/passive_plan_file.cpp
)
target_include_directories(biped_passive PUBLIC include)
target_link_libraries(biped_passive PUBLIC biped_runtime compass_gait_models
                      SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
target_compile_options(biped_passive PRIVATE -Wall -Wextra)

add_executable(biped src/cli/biped_main.cpp)
target_link_libraries(biped PRIVATE biped_runtime biped_optimize biped_walker biped_passive CLI11::CLI11)
target_compile_definitions(biped PRIVATE BIPED_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")  # the bundled robot and gait

# MuJoCo as an independent engine (cross-check, replay, benchmark). Debian's
# 2.2.2 package config lists a non-existent qhull include directory, so the
# library and header are used directly.
find_library(MUJOCO_LIBRARY mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
bipedgen_require(MUJOCO_LIBRARY MUJOCO_INCLUDE_DIR PACKAGE libmujoco-dev
                 WHAT "MuJoCo not found: biped simulate, the MuJoCo cross-check and replay tests (mujoco_tests), the mjcf_writer \
fuzz replay, simulate_video and the Python module's simulate() are left out")
if(MUJOCO_LIBRARY AND MUJOCO_INCLUDE_DIR)
  add_library(biped_mujoco
    src/mujoco/mujoco_calls.cpp
    src/mujoco/mujoco_dynamics.cpp
    src/mujoco/floating_walker.cpp
    src/mujoco/floating_inverse_dynamics.cpp
    src/mujoco/inverse_dynamics_controller.cpp
    src/mujoco/replay_metrics.cpp
    src/mujoco/walking_simulation.cpp
    src/mujoco/walk_replay.cpp
    src/io/simulation_output.cpp
    src/mujoco/passive_mujoco_model.cpp
    src/mujoco/passive_replay.cpp
    src/io/passive_simulation_output.cpp
  )
  target_include_directories(biped_mujoco PUBLIC include ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(biped_mujoco PUBLIC biped_runtime compass_gait_models ${MUJOCO_LIBRARY})
  target_compile_options(biped_mujoco PRIVATE -Wall -Wextra)
  target_link_libraries(biped PRIVATE biped_mujoco)
  target_compile_definitions(biped PRIVATE BIPED_HAVE_MUJOCO)
  # The generic walker's replay (biped optimize --robot NAME --replay N): virtual constraints on the generated MJCF.
  add_library(biped_walker_mujoco src/walker/bundled_replays.cpp src/walker/walker_replay_output.cpp)
  target_include_directories(biped_walker_mujoco PUBLIC include)
  target_link_libraries(biped_walker_mujoco PUBLIC biped_walker biped_mujoco)
  target_compile_options(biped_walker_mujoco PRIVATE -Wall -Wextra)
  target_link_libraries(biped PRIVATE biped_walker_mujoco)
  # The animation (biped simulate --video): MuJoCo's renderer offscreen through OSMesa (headless), the GIF
  # by Pillow under Debian's interpreter (runtime/scripts/frames_to_gif.py).
  find_library(OSMESA_LIBRARY OSMesa)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
  bipedgen_require(OSMESA_LIBRARY OSMESA_INCLUDE_DIR PACKAGE libosmesa6-dev
                   WHAT "OSMesa not found: biped simulate --video and its test simulate_video are left out")
  if(OSMESA_LIBRARY AND OSMESA_INCLUDE_DIR)
    target_sources(biped_mujoco PRIVATE src/mujoco/walk_video.cpp)
    target_include_directories(biped_mujoco PRIVATE ${OSMESA_INCLUDE_DIR})
    target_link_libraries(biped_mujoco PRIVATE ${OSMESA_LIBRARY})
    target_compile_definitions(biped_mujoco PRIVATE BIPED_PYTHON="${BIPEDGEN_PYTHON}" BIPED_SCRIPTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts")
    target_compile_definitions(biped PRIVATE BIPED_HAVE_VIDEO)
    set(BIPED_HAVE_VIDEO ON PARENT_SCOPE)  # for the Python module's simulate(video=...) and its test
  endif()
endif()
