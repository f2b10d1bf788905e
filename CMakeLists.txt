cmake_minimum_required(VERSION 3.25)
project(bipedgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(BipedgenRequire)  # BIPEDGEN_REQUIRE_ALL and bipedgen_require()
include(BipedgenDependencies)
include(BipedgenGenerate)

option(BIPEDGEN_FUZZ "Also build the libFuzzer targets (clang, make fuzz)" OFF)
option(BIPEDGEN_REGENERATE "Regenerate the model headers at build time (needs GiNaC)" ${GINAC_FOUND})
# Portable by default (baseline x86-64: 2-lane packs for the batch dynamics); ON builds
# everything for this machine's vector width (-march=native), and its results may then differ
# from a portable build's in the last bits.
option(BIPEDGEN_NATIVE "Build for this machine's instruction set and vector width (-march=native)" OFF)
if(BIPEDGEN_NATIVE)
  add_compile_options(-march=native)
endif()
set(BIPEDGEN_MODEL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/generator/models/paper_biped.yaml)
set(BIPEDGEN_MODELS stance_torso swing full_ss floating)
# The bundled passive walker (Goswami, Thuilot and Espiau 1998): its headers beside the paper's.
set(BIPEDGEN_COMPASS_GAIT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/generator/models/compass_gait.yaml)
set(BIPEDGEN_COMPASS_GAIT_MODELS single_support floating)
# RABBIT, the five-link point-foot biped (Chevallereau et al. 2003): the second walking robot.
set(BIPEDGEN_RABBIT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/generator/models/rabbit.yaml)
set(BIPEDGEN_RABBIT_MODELS single_support floating)
# Every bundled model file: generated/ holds what the generator writes from each (the freshness test).
set(BIPEDGEN_BUNDLED_MODEL_FILES ${BIPEDGEN_MODEL_FILE} ${BIPEDGEN_COMPASS_GAIT_FILE} ${BIPEDGEN_RABBIT_FILE})

add_subdirectory(common)
if(GINAC_FOUND)
  add_subdirectory(generator)
endif()

# The model headers, <bipedgen/paper_biped/*.hpp>: generated now from the model
# file (with the unoptimised _plain twins the benchmark and the tests compare
# against, which live only in the build tree), or the committed ones.
if(TARGET bipedgen::bipedgen)
  bipedgen_generate(TARGET bipedgen_built_models MODEL ${BIPEDGEN_MODEL_FILE} MODELS ${BIPEDGEN_MODELS}
                    OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated PLAIN)
  add_library(bipedgen_plain_models ALIAS bipedgen_built_models)
  bipedgen_generate(TARGET compass_gait_built_models MODEL ${BIPEDGEN_COMPASS_GAIT_FILE} MODELS ${BIPEDGEN_COMPASS_GAIT_MODELS}
                    OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
  bipedgen_generate(TARGET rabbit_built_models MODEL ${BIPEDGEN_RABBIT_FILE} MODELS ${BIPEDGEN_RABBIT_MODELS}
                    OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
endif()
if(BIPEDGEN_REGENERATE AND TARGET bipedgen::bipedgen)
  add_library(bipedgen_models ALIAS bipedgen_built_models)
  add_library(compass_gait_models ALIAS compass_gait_built_models)
  add_library(rabbit_models ALIAS rabbit_built_models)
else()
  message(STATUS "bipedgen: using the committed headers in generated/")
  add_library(bipedgen_models INTERFACE)
  target_include_directories(bipedgen_models INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/generated)
  target_link_libraries(bipedgen_models INTERFACE Eigen3::Eigen)
  add_library(compass_gait_models ALIAS bipedgen_models)
  add_library(rabbit_models ALIAS bipedgen_models)
endif()

# Debian's interpreter (its python3-* packages), never the python3 first on PATH: the Python module
# (python/) and the GIF encoder of biped simulate --video.
set(BIPEDGEN_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for and the scripts run with")
add_subdirectory(runtime)

# What `make lint` builds before clang-tidy parses the sources: the generated headers.
add_custom_target(bipedgen_lint_prerequisites)
if(TARGET bipedgen_built_models_headers)
  add_dependencies(bipedgen_lint_prerequisites bipedgen_built_models_headers compass_gait_built_models_headers rabbit_built_models_headers)
endif()

enable_testing()
if(Catch2_FOUND)
  add_subdirectory(tests)
endif()
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
add_subdirectory(python)  # import bipedgen (pybind11), its tests and the examples' tests

include(BipedgenInstall)
