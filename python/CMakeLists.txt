# The Python module `bipedgen` (pybind11): the generated models, the walk, the
# optimizer, the passive walker, the MuJoCo replay and the paper check, as NumPy
# arrays and dicts. Built against Debian's interpreter, /usr/bin/python3, named explicitly (the python3 first
# on PATH may be another one, without Debian's numpy, pybind11 and pytest);
# BIPEDGEN_PYTHON overrides it. Not built in the sanitizer and fuzz builds (an
# instrumented module cannot be loaded into an uninstrumented interpreter).
if(CMAKE_BUILD_TYPE MATCHES "^(Sanitize|Fuzz)$")
  message(STATUS "bipedgen: the Python module is not built in a ${CMAKE_BUILD_TYPE} build")
  return()
endif()
set(Python_EXECUTABLE ${BIPEDGEN_PYTHON})
set(PYBIND11_FINDPYTHON ON)
set(lost "the Python module and its tests (python_module_pytest, the examples' tests, simulate_video) are left out")
find_package(Python 3 EXACT COMPONENTS Interpreter Development.Module)
bipedgen_require(Python_FOUND PACKAGE python3-dev WHAT "${BIPEDGEN_PYTHON} or its development files (Python.h) not found: ${lost}")
if(NOT Python_FOUND)
  return()
endif()
find_package(pybind11 CONFIG)
bipedgen_require(pybind11_FOUND PACKAGE python3-pybind11 WHAT "pybind11 not found: ${lost}")
if(NOT pybind11_FOUND)
  return()
endif()
message(STATUS "bipedgen: Python module for ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")

# The static libraries the module links must be position-independent.
set(module_libraries bipedgen_common biped_runtime biped_optimize biped_walker biped_passive)
set(module_sources src/bipedgen_module.cpp src/python_inputs.cpp src/python_outputs.cpp src/parameter_bindings.cpp src/model_bindings.cpp
                   src/walk_bindings.cpp src/optimize_bindings.cpp src/passive_bindings.cpp)
set(module_definitions BIPEDGEN_CONFIG_DIR="${PROJECT_SOURCE_DIR}/runtime/config")
if(TARGET biped_mujoco)
  list(APPEND module_libraries biped_mujoco)
  list(APPEND module_sources src/simulation_bindings.cpp)
  list(APPEND module_definitions BIPEDGEN_HAVE_MUJOCO)
  if(BIPED_HAVE_VIDEO)
    list(APPEND module_definitions BIPEDGEN_HAVE_VIDEO)
  endif()
endif()
if(TARGET bipedgen_generator)
  list(APPEND module_libraries bipedgen_generator)
  list(APPEND module_sources src/verify_bindings.cpp)
  list(APPEND module_definitions BIPEDGEN_HAVE_GENERATOR BIPEDGEN_DATA_DIR="${PROJECT_SOURCE_DIR}/generator")
endif()
set_target_properties(${module_libraries} PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The package in the build tree: build/python/bipedgen/{__init__.py, *.pyi, _bipedgen*.so}
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/bipedgen)
pybind11_add_module(bipedgen_python ${module_sources})
set_target_properties(bipedgen_python PROPERTIES OUTPUT_NAME _bipedgen LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(bipedgen_python PRIVATE ${module_libraries})
target_compile_definitions(bipedgen_python PRIVATE ${module_definitions})
target_compile_options(bipedgen_python PRIVATE -Wall -Wextra)
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bipedgen/*.py ${CMAKE_CURRENT_SOURCE_DIR}/bipedgen/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/bipedgen/py.typed)
foreach(f IN LISTS package_files)
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${package_dir}/${name} COPYONLY)
endforeach()
set(BIPEDGEN_PYTHONPATH ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)

# pytest under Debian's interpreter, the module from the build tree; the CLIs it compares against.
set(test_env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg BIPEDGEN_BIPED=$<TARGET_FILE:biped>)
if(TARGET bipedgen)
  list(APPEND test_env BIPEDGEN_GENERATOR=$<TARGET_FILE:bipedgen>)
endif()
set(BIPEDGEN_PYTHON_TEST_ENV ${test_env} PARENT_SCOPE)
# What the tests import besides the module, checked here: a missing one is a configure error with
# BIPEDGEN_REQUIRE_ALL (make test), not a test that fails or skips.
function(python_imports found modules)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import ${modules}" RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(status EQUAL 0)
    set(${found} TRUE PARENT_SCOPE)
  endif()
endfunction()
python_imports(PYTHON_TEST_MODULES_FOUND "pytest, numpy, yaml, PIL")
bipedgen_require(PYTHON_TEST_MODULES_FOUND PACKAGE python3-pytest python3-numpy python3-yaml python3-pil
                 WHAT "pytest, numpy, yaml or PIL not found for ${Python_EXECUTABLE}: the module's tests are left out")
if(NOT PYTHON_TEST_MODULES_FOUND)
  return()
endif()
add_test(NAME python_module_pytest
         COMMAND ${CMAKE_COMMAND} -E env ${test_env} ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python_module_pytest PROPERTIES TIMEOUT 120)

# The examples (examples/), headless, each its own ctest; matplotlib for the figures, dask.distributed
# for the grids (design_sweep.py, gait_library.py).
python_imports(EXAMPLE_MODULES_FOUND "matplotlib, dask.distributed")
bipedgen_require(EXAMPLE_MODULES_FOUND PACKAGE python3-matplotlib python3-distributed
                 WHAT "matplotlib or dask.distributed not found for ${Python_EXECUTABLE}: the examples' tests are left out")
if(EXAMPLE_MODULES_FOUND)
  add_test(NAME example_plot_walk
           COMMAND ${CMAKE_COMMAND} -E env ${test_env} ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/examples/tests/test_plot_walk.py)
  set_tests_properties(example_plot_walk PROPERTIES TIMEOUT 60)
  add_test(NAME example_design_sweep
           COMMAND ${CMAKE_COMMAND} -E env ${test_env} ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/examples/tests/test_design_sweep.py)
  set_tests_properties(example_design_sweep PROPERTIES TIMEOUT 120)
  add_test(NAME example_gait_library
           COMMAND ${CMAKE_COMMAND} -E env ${test_env} ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/examples/tests/test_gait_library.py)
  set_tests_properties(example_gait_library PROPERTIES TIMEOUT 240)
endif()

# biped simulate --video (runtime/src/mujoco/walk_video.cpp, with MuJoCo and OSMesa), its GIF read back with Pillow.
if(BIPED_HAVE_VIDEO)
  add_test(NAME simulate_video COMMAND ${CMAKE_COMMAND} -E env ${test_env} ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                       ${PROJECT_SOURCE_DIR}/tests/video/test_simulate_video.py)
  set_tests_properties(simulate_video PROPERTIES TIMEOUT 120)
endif()
