# bipedgen_generate(TARGET <name> MODEL <file.yaml> MODELS <m1> [<m2> ...]
#                   [OUTPUT_DIR <dir>] [PLAIN])
#
# Generates the headers of a model file at build time into
# <dir>/bipedgen/<file stem>/ (parameters.hpp, models.hpp, one header per
# model, and with PLAIN each model's unoptimised _plain twin for benchmarks)
# and makes them available as the INTERFACE library <name> (Eigen included):
#   #include <bipedgen/<file stem>/<model>.hpp>
# The headers are regenerated whenever the model file or the generator
# changes. Call after find_package(bipedgen) or inside the bipedgen build.
function(bipedgen_generate)
  cmake_parse_arguments(ARG "PLAIN" "TARGET;MODEL;OUTPUT_DIR" "MODELS" ${ARGN})
  if(NOT ARG_TARGET OR NOT ARG_MODEL OR NOT ARG_MODELS)
    message(FATAL_ERROR "bipedgen_generate: TARGET, MODEL and MODELS are required")
  endif()
  if(NOT TARGET bipedgen::bipedgen)
    message(FATAL_ERROR "bipedgen_generate: the generator (target bipedgen::bipedgen) is not available")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/${ARG_TARGET}")
  endif()
  get_filename_component(model "${ARG_MODEL}" ABSOLUTE)
  get_filename_component(robot "${ARG_MODEL}" NAME_WE)
  set(folder "${ARG_OUTPUT_DIR}/bipedgen/${robot}")
  set(outputs "${folder}/parameters.hpp" "${folder}/models.hpp")
  foreach(m IN LISTS ARG_MODELS)
    list(APPEND outputs "${folder}/${m}.hpp")
    if(ARG_PLAIN)
      list(APPEND outputs "${folder}/${m}_plain.hpp")
    endif()
  endforeach()
  list(JOIN ARG_MODELS "," model_list)
  set(plain_flag)
  if(ARG_PLAIN)
    set(plain_flag --plain)
  endif()
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory "${ARG_OUTPUT_DIR}"
    COMMAND bipedgen::bipedgen emit --model "${model}" --out "${ARG_OUTPUT_DIR}" --models ${model_list} ${plain_flag}
    DEPENDS "${model}" bipedgen::bipedgen
    COMMENT "bipedgen: generating ${model_list} from ${ARG_MODEL}"
    VERBATIM)
  add_custom_target(${ARG_TARGET}_headers DEPENDS ${outputs})
  add_library(${ARG_TARGET} INTERFACE)
  target_include_directories(${ARG_TARGET} INTERFACE "${ARG_OUTPUT_DIR}")
  target_link_libraries(${ARG_TARGET} INTERFACE Eigen3::Eigen)
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_headers)
endfunction()
