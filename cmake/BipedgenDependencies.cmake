# Locates the libraries bipedgen is built from. GiNaC and CLN ship pkg-config
# files on Debian, the others CMake package configs. Without GiNaC the
# generator is not built and the committed headers in generated/ are used.
# The optional ones go through bipedgen_require (BipedgenRequire.cmake):
# errors with BIPEDGEN_REQUIRE_ALL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC IMPORTED_TARGET ginac>=1.8 cln>=1.3)
bipedgen_require(GINAC_FOUND PACKAGE libginac-dev libcln-dev
                 WHAT "GiNaC 1.8 / CLN 1.3 not found: the generator (bipedgen) and the headers' build-time generation (the committed \
ones in generated/ are used), generator_tests, generated_headers_are_fresh, the model_file and printed_formulas fuzz replays \
and the Python module's verify() are left out")
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # biped optimize: Debian coinor-libipopt-dev (3.11)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# biped passive integrates the compass gait's stance phase by CVODE (its root finding for heel strike):
# Debian libsundials-dev (6.4). Required: without it the configure step fails.
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(urdfdom REQUIRED)  # bipedgen import-urdf: Debian liburdfdom-dev (check_urdf: liburdfdom-tools)
# biped simulate --plan reads a gait.csv back: Debian libfccp-dev (fast-cpp-csv-parser, one header)
find_path(FCCP_INCLUDE_DIR libfccp/csv.h)
if(NOT FCCP_INCLUDE_DIR)
  message(FATAL_ERROR "libfccp/csv.h not found: install Debian's libfccp-dev (cmake/install_deps.sh does)")
endif()
find_package(Catch2 2 QUIET)
bipedgen_require(Catch2_FOUND PACKAGE catch2
                 WHAT "Catch2 2 not found: tests/ is left out (runtime_tests, mujoco_tests, generator_tests, the freshness and \
consumer-project checks, the fuzz regression replays)")
find_package(benchmark QUIET)
bipedgen_require(benchmark_FOUND PACKAGE libbenchmark-dev WHAT "Google Benchmark not found: make bench's bipedgen_bench is left out")
