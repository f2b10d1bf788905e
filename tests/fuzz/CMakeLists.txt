# Fuzz targets for every parser of outside input (fuzz_target.hpp). Each is
# built as a replay of its regression inputs, which ctest runs in every build,
# and with BIPEDGEN_FUZZ (clang; `make fuzz`) as a libFuzzer executable.
# The shipped files of each target seed its corpus (tests/fuzz/run_fuzzers.sh) and are replayed too,
# as accepted; each regression input's outcome is in its folder's expected_outcomes.txt (README.md).
set(fuzz_targets parameter_file gait_file plan_file cli_vectors)
set(fuzz_seeds_parameter_file ${PROJECT_SOURCE_DIR}/runtime/config/robot.yaml)
set(fuzz_seeds_gait_file ${PROJECT_SOURCE_DIR}/runtime/config/gait.yaml)
set(fuzz_seeds_plan_file ${PROJECT_SOURCE_DIR}/tests/data/brisk_step_gait.csv)
set(fuzz_seeds_model_file ${PROJECT_SOURCE_DIR}/generator/models/paper_biped.yaml)
set(fuzz_seeds_printed_formulas ${PROJECT_SOURCE_DIR}/generator/paper/printed_formulas.yaml ${PROJECT_SOURCE_DIR}/tests/data/printed_corrected.yaml)
set(fuzz_libs_parameter_file biped_runtime)
set(fuzz_libs_gait_file biped_runtime)
set(fuzz_libs_plan_file biped_runtime)
set(fuzz_libs_cli_vectors biped_runtime CLI11::CLI11)
if(TARGET biped_mujoco)
  list(APPEND fuzz_targets mjcf_writer)
  set(fuzz_libs_mjcf_writer biped_mujoco)
endif()
if(TARGET bipedgen_generator)
  list(APPEND fuzz_targets model_file printed_formulas)
  set(fuzz_libs_model_file bipedgen_generator)
  set(fuzz_libs_printed_formulas bipedgen_generator)
endif()

add_custom_target(fuzz_all)
foreach(t IN LISTS fuzz_targets)
  foreach(kind replay fuzz)
    if(kind STREQUAL "fuzz" AND NOT BIPEDGEN_FUZZ)
      continue()
    endif()
    set(exe ${kind}_${t})
    if(kind STREQUAL "replay")
      add_executable(${exe} fuzz_${t}.cpp replay_main.cpp)
    else()
      add_executable(${exe} EXCLUDE_FROM_ALL fuzz_${t}.cpp)
      target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
      add_dependencies(fuzz_all ${exe})
    endif()
    target_link_libraries(${exe} PRIVATE ${fuzz_libs_${t}})
    target_compile_definitions(${exe} PRIVATE BIPEDGEN_MODEL_FILE="${PROJECT_SOURCE_DIR}/generator/models/paper_biped.yaml"
                                              BIPEDGEN_ROBOT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/robot.yaml"
                                              BIPED_GAIT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/gait.yaml")
  endforeach()
  add_test(NAME fuzz_regressions_${t} COMMAND replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t} ${fuzz_seeds_${t}})
  # replay_main.cpp limits each input to 20 s and the address space to 2 GiB; this bounds the whole replay
  set_tests_properties(fuzz_regressions_${t} PROPERTIES TIMEOUT 120)
endforeach()
