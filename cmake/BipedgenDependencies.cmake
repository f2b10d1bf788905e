# Locates the libraries bipedgen is built from. GiNaC and CLN ship pkg-config
# files on Debian, the others CMake package configs. Without GiNaC the
# generator is not built and the committed headers in generated/ are used.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC IMPORTED_TARGET ginac>=1.8 cln>=1.3)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # biped optimize: Debian coinor-libipopt-dev (3.11)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# biped simulate --plan reads a gait.csv back: Debian libfccp-dev (fast-cpp-csv-parser, one header)
find_path(FCCP_INCLUDE_DIR libfccp/csv.h)
if(NOT FCCP_INCLUDE_DIR)
  message(FATAL_ERROR "libfccp/csv.h not found: install Debian's libfccp-dev (cmake/install_deps.sh does)")
endif()
find_package(Catch2 2 QUIET)
find_package(benchmark QUIET)
