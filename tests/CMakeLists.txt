include(Catch)

add_library(bipedgen_test_main OBJECT test_main.cpp)
target_link_libraries(bipedgen_test_main PUBLIC Catch2::Catch2)

add_executable(generator_tests
  test_trig_ring.cpp
  test_mechanics.cpp
  test_paper_check.cpp
  test_model_file.cpp
  test_verify_cli.cpp
  state_evaluation.cpp
)
target_link_libraries(generator_tests PRIVATE bipedgen_test_main bipedgen_core Eigen3::Eigen)
target_compile_definitions(generator_tests PRIVATE
  BIPEDGEN_MODEL="${PROJECT_SOURCE_DIR}/generator/models/paper_biped.yaml"
  BIPEDGEN_PRINTED="${PROJECT_SOURCE_DIR}/generator/paper/printed_formulas.yaml"
  BIPEDGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BIPEDGEN_EXE="$<TARGET_FILE:bipedgen>")
add_dependencies(generator_tests bipedgen)
catch_discover_tests(generator_tests)
