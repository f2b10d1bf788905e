# Benchmarks (Google Benchmark): `make bench`. Not part of ctest.
add_executable(bipedgen_bench EXCLUDE_FROM_ALL bench_main.cpp bench_dynamics.cpp bench_batch.cpp bench_gait.cpp bench_derivatives.cpp)
target_include_directories(bipedgen_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bipedgen_bench PRIVATE biped_runtime bipedgen_common benchmark::benchmark fmt::fmt)
if(TARGET bipedgen_plain_models)
  target_link_libraries(bipedgen_bench PRIVATE bipedgen_plain_models)
  target_compile_definitions(bipedgen_bench PRIVATE BIPEDGEN_HAVE_PLAIN)
endif()
target_compile_definitions(bipedgen_bench PRIVATE BIPEDGEN_BENCH_TABLE="${CMAKE_CURRENT_BINARY_DIR}/performance.md"
                                                  BIPEDGEN_ROBOT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/robot.yaml"
                                                  BIPEDGEN_GAIT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/gait.yaml")
if(TARGET bipedgen_generator)
  # in process (bench_generator.cpp) and as whole processes against SymPy (bench_processes.cpp, and the
  # N-link chains of bench_chain.cpp)
  target_sources(bipedgen_bench PRIVATE bench_generator.cpp bench_processes.cpp bench_chain.cpp)
  target_link_libraries(bipedgen_bench PRIVATE bipedgen_generator)
  add_dependencies(bipedgen_bench bipedgen)
  target_compile_definitions(bipedgen_bench PRIVATE
    BIPEDGEN_MODEL_FILE="${PROJECT_SOURCE_DIR}/generator/models/paper_biped.yaml"
    BIPEDGEN_PRINTED_FILE="${PROJECT_SOURCE_DIR}/generator/paper/printed_formulas.yaml"
    BIPEDGEN_EXE="$<TARGET_FILE:bipedgen>"
    BIPEDGEN_SYMPY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/sympy_pipeline.py")
endif()
if(TARGET biped_optimize)
  target_sources(bipedgen_bench PRIVATE bench_optimize.cpp)
  target_link_libraries(bipedgen_bench PRIVATE biped_optimize)
  target_compile_definitions(bipedgen_bench PRIVATE BIPEDGEN_PROBLEM_FILE="${PROJECT_SOURCE_DIR}/runtime/config/optimize.yaml")
endif()
if(TARGET biped_mujoco)
  target_sources(bipedgen_bench PRIVATE bench_mujoco.cpp bench_walker.cpp)
  target_link_libraries(bipedgen_bench PRIVATE biped_mujoco)
endif()
