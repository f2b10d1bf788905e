include(Catch)
# Each discovered test runs its case by name: --warn NoTests fails it when the name matches no case
# (a name CMake splits, e.g. at a ';', would otherwise run nothing and pass).
set(catch_discovery EXTRA_ARGS --warn NoTests)

# What some tests check only when it is there (they pass without checking otherwise): the figures
# (gnuplot, on PATH as the commands look for it) and the SymPy cross-check (under /usr/bin/python3,
# bench/sympy_check.hpp's interpreter).
find_program(GNUPLOT_EXECUTABLE gnuplot)
bipedgen_require(GNUPLOT_EXECUTABLE PACKAGE gnuplot-nox WHAT "gnuplot not found: biped draws no figures and the tests skip their figure checks")
execute_process(COMMAND /usr/bin/python3 -c "import sympy" RESULT_VARIABLE sympy_import OUTPUT_QUIET ERROR_QUIET)
if(sympy_import EQUAL 0)
  set(SYMPY_FOUND TRUE)
endif()
bipedgen_require(SYMPY_FOUND PACKAGE python3-sympy WHAT "SymPy not found for /usr/bin/python3: the SymPy cross-check of full_ss checks nothing")

add_library(bipedgen_test_main OBJECT test_main.cpp)
target_link_libraries(bipedgen_test_main PUBLIC Catch2::Catch2)

# Runtime and generated-code tests: need no GiNaC.
add_executable(runtime_tests
  test_parameter_file.cpp
  test_eval_cli.cpp
  test_paper_closed_form.cpp
  test_gait.cpp
  test_torso_forward.cpp
  test_gait_cli.cpp
  test_cyclic_tridiagonal.cpp
  test_generated_trig.cpp
  test_exit_policy.cpp
  test_sympy_crosscheck.cpp
  test_emitted_derivatives.cpp
  test_optimize_cli.cpp
  test_problem_file.cpp
  test_planned_walk.cpp
  test_step_objective.cpp
  test_double_support_constraints.cpp
  test_paper_constraints.cpp
  test_nlp_jacobian.cpp
  test_free_double_support.cpp
  test_batch_dynamics.cpp
)
target_include_directories(runtime_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(runtime_tests PRIVATE bipedgen_test_main biped_runtime biped_optimize)
target_compile_definitions(runtime_tests PRIVATE
  BIPED_ROBOT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/robot.yaml"
  BIPED_GAIT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/gait.yaml"
  BIPED_CONFIG_DIR="${PROJECT_SOURCE_DIR}/runtime/config"
  BIPED_EXE="$<TARGET_FILE:biped>"
  BIPEDGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BIPEDGEN_SYMPY_SCRIPT="${PROJECT_SOURCE_DIR}/bench/sympy_pipeline.py")
add_dependencies(runtime_tests biped)
catch_discover_tests(runtime_tests ${catch_discovery})

# The generic core's walker on RABBIT (tests/test_rabbit_walk.cpp): the NLP's derivatives, and
# biped optimize --robot rabbit checked by hand-written mechanics.
add_executable(walker_tests test_rabbit_walk.cpp)
target_link_libraries(walker_tests PRIVATE bipedgen_test_main biped_walker)
target_compile_definitions(walker_tests PRIVATE BIPED_CONFIG_DIR="${PROJECT_SOURCE_DIR}/runtime/config" BIPED_EXE="$<TARGET_FILE:biped>")
add_dependencies(walker_tests biped)
catch_discover_tests(walker_tests ${catch_discovery})

# The impact map of the floating views (tests/test_impact_map.cpp): the compass gait by hand, the paper's swap.
add_executable(impact_tests test_impact_map.cpp)
target_link_libraries(impact_tests PRIVATE bipedgen_test_main compass_gait_models bipedgen_models yaml-cpp)
target_compile_definitions(impact_tests PRIVATE BIPEDGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                BIPED_ROBOT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/robot.yaml")
catch_discover_tests(impact_tests ${catch_discovery})

# biped passive (tests/test_passive.cpp): the simplest walking model's gait, bad input, determinism.
add_executable(passive_tests test_passive.cpp)
target_link_libraries(passive_tests PRIVATE bipedgen_test_main nlohmann_json::nlohmann_json)
target_compile_definitions(passive_tests PRIVATE BIPED_EXE="$<TARGET_FILE:biped>" BIPEDGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(passive_tests biped)
catch_discover_tests(passive_tests ${catch_discovery})

# The same walk by an independent route (tests/passive_goswami.py): Goswami et al.'s closed-form
# equations and impact, scipy's solve_ivp and fsolve; under Debian's interpreter, which must have scipy.
execute_process(COMMAND /usr/bin/python3 -c "import scipy, numpy, yaml" RESULT_VARIABLE scipy_import OUTPUT_QUIET ERROR_QUIET)
if(scipy_import EQUAL 0)
  set(SCIPY_FOUND TRUE)
endif()
bipedgen_require(SCIPY_FOUND PACKAGE python3-scipy python3-numpy python3-yaml
                 WHAT "SciPy not found for /usr/bin/python3: the passive walk's independent check (passive_goswami_crosscheck) is left out")
if(SCIPY_FOUND)
  add_test(NAME passive_goswami_crosscheck
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/passive_goswami.py $<TARGET_FILE:biped> ${CMAKE_CURRENT_BINARY_DIR}/passive_goswami
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/compass_gait_params.yaml:3
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/compass_gait_params_light_hip.yaml:4
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/compass_gait_params.yaml:5)
endif()

if(TARGET biped_mujoco)
  # The same impacts against MuJoCo's matrices on the generated MJCF (the compass gait's and the paper's).
  add_executable(impact_mujoco_tests test_impact_mujoco.cpp)
  target_link_libraries(impact_mujoco_tests PRIVATE bipedgen_test_main biped_mujoco compass_gait_models yaml-cpp)
  target_compile_definitions(impact_mujoco_tests PRIVATE BIPEDGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                         BIPED_ROBOT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/robot.yaml")
  catch_discover_tests(impact_mujoco_tests ${catch_discovery})

  if(TARGET bipedgen_generator)
    # bipedgen import-urdf: the imported model's dynamics against MuJoCo's on the same URDF
    # and bipedgen urdf: the written URDF through urdfdom's check_urdf and MuJoCo's parser
    find_program(CHECK_URDF check_urdf)
    bipedgen_require(CHECK_URDF PACKAGE liburdfdom-tools WHAT "check_urdf not found: the URDF tests are left out")
    if(CHECK_URDF)
      add_executable(urdf_tests test_urdf_import.cpp test_urdf_export.cpp)
      target_link_libraries(urdf_tests PRIVATE bipedgen_test_main bipedgen_generator biped_mujoco nlohmann_json::nlohmann_json)
      target_compile_definitions(urdf_tests PRIVATE BIPEDGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" BIPEDGEN_EXE="$<TARGET_FILE:bipedgen>"
                                 BIPEDGEN_MODELS="${PROJECT_SOURCE_DIR}/generator/models" CHECK_URDF="${CHECK_URDF}"
                                 BIPED_ROBOT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/robot.yaml")
      add_dependencies(urdf_tests bipedgen)
      catch_discover_tests(urdf_tests ${catch_discovery})
    endif()
  endif()

  add_executable(mujoco_tests test_mujoco_crosscheck.cpp test_walker.cpp test_simulate.cpp test_optimised_gait_mujoco.cpp
                             test_double_support_mujoco.cpp test_passive_mujoco.cpp test_rabbit_replay.cpp)
  target_link_libraries(mujoco_tests PRIVATE bipedgen_test_main biped_mujoco biped_optimize biped_passive)
  target_compile_definitions(mujoco_tests PRIVATE
    BIPEDGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    BIPED_ROBOT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/robot.yaml"
    BIPED_GAIT_FILE="${PROJECT_SOURCE_DIR}/runtime/config/gait.yaml"
    BIPED_CONFIG_DIR="${PROJECT_SOURCE_DIR}/runtime/config"
    BIPED_EXE="$<TARGET_FILE:biped>")
  add_dependencies(mujoco_tests biped)
  catch_discover_tests(mujoco_tests ${catch_discovery})

  # The MJCF of a robot nobody wrote a MuJoCo model of (tests/data/models/wheel_pogo.yaml): its
  # headers generated at build time, its MJCF by `bipedgen mjcf`.
  if(TARGET bipedgen::bipedgen)
    bipedgen_generate(TARGET wheel_pogo_models MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/models/wheel_pogo.yaml MODELS whole upper
                      OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/wheel_pogo)
    add_executable(mjcf_tests test_generated_mjcf.cpp test_rabbit_mujoco.cpp)
    target_link_libraries(mjcf_tests PRIVATE bipedgen_test_main biped_mujoco wheel_pogo_models rabbit_models nlohmann_json::nlohmann_json)
    target_compile_definitions(mjcf_tests PRIVATE BIPEDGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" BIPEDGEN_EXE="$<TARGET_FILE:bipedgen>"
                                              BIPED_CONFIG_DIR="${PROJECT_SOURCE_DIR}/runtime/config")
    add_dependencies(mjcf_tests bipedgen)
    catch_discover_tests(mjcf_tests ${catch_discovery})
  endif()
endif()

if(TARGET bipedgen_generator)
  add_executable(generator_tests
    test_trig_ring.cpp
    test_mechanics.cpp
    test_paper_check.cpp
    test_model_file.cpp
    test_verify_cli.cpp
    test_physics_check.cpp
    test_generated_models.cpp
    test_header_templates.cpp
    test_paper_golden.cpp
    state_evaluation.cpp
  )
  target_link_libraries(generator_tests PRIVATE bipedgen_test_main bipedgen_generator bipedgen_plain_models Eigen3::Eigen)
  target_compile_definitions(generator_tests PRIVATE
    BIPEDGEN_MODEL="${PROJECT_SOURCE_DIR}/generator/models/paper_biped.yaml"
    BIPEDGEN_PRINTED="${PROJECT_SOURCE_DIR}/generator/paper/printed_formulas.yaml"
    BIPEDGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    BIPEDGEN_EXE="$<TARGET_FILE:bipedgen>")
  add_dependencies(generator_tests bipedgen)
  catch_discover_tests(generator_tests ${catch_discovery})

  # every bundled model file, '|'-separated (a ';' would split the argument)
  list(JOIN BIPEDGEN_BUNDLED_MODEL_FILES "|" bundled_models)
  add_test(NAME generated_headers_are_fresh
           COMMAND ${CMAKE_COMMAND} -DBIPEDGEN=$<TARGET_FILE:bipedgen> -DMODELS=${bundled_models}
                   -DCOMMITTED=${PROJECT_SOURCE_DIR}/generated -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fresh
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_fresh.cmake)
endif()

add_test(NAME consumer_project_builds_against_installed_package
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_work -P ${CMAKE_CURRENT_SOURCE_DIR}/check_consumer.cmake)
set_tests_properties(consumer_project_builds_against_installed_package PROPERTIES TIMEOUT 600)

# Fuzz targets: their regression replays run in every build (make fuzz runs libFuzzer).
add_subdirectory(fuzz)
