# bipedgen_require(<found-var> [<found-var> ...] PACKAGE <debian-package> [...] WHAT "<what is lost>")
#
# One optional dependency, found when every <found-var> is true (a *_FOUND
# variable, or the result of find_library / find_path / find_program). Without
# it a part of bipedgen is left out, which WHAT says ("MuJoCo not found: ...
# is not built"). With BIPEDGEN_REQUIRE_ALL (`make test`, `make sanitize`,
# .ci/run) a missing one is a configure error naming the Debian packages to
# install; without it, a status line and the build goes on without that part.
option(BIPEDGEN_REQUIRE_ALL "Fail configuring when an optional dependency (and the tests it brings) is missing" OFF)

function(bipedgen_require)
  cmake_parse_arguments(ARG "" "WHAT" "PACKAGE" ${ARGN})
  if(NOT ARG_UNPARSED_ARGUMENTS OR NOT ARG_PACKAGE OR NOT ARG_WHAT)
    message(FATAL_ERROR "bipedgen_require: one or more found variables, PACKAGE and WHAT are required")
  endif()
  foreach(found IN LISTS ARG_UNPARSED_ARGUMENTS)
    if(NOT ${found})
      list(JOIN ARG_PACKAGE " " packages)
      if(BIPEDGEN_REQUIRE_ALL)
        message(FATAL_ERROR "bipedgen: ${ARG_WHAT}.\n"
                            "BIPEDGEN_REQUIRE_ALL is ON: install Debian's ${packages} (cmake/install_deps.sh installs "
                            "everything bipedgen uses), or configure with -DBIPEDGEN_REQUIRE_ALL=OFF to build without it.")
      endif()
      message(STATUS "bipedgen: ${ARG_WHAT} (Debian: ${packages})")
      return()
    endif()
  endforeach()
endfunction()
