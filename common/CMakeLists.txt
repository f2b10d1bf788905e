# bipedgen_common: what the generator and the runtime both need, and nothing
# of either: atomic file output, the input error type and its message format,
# YAML reading helpers, the parameter file's values, number formatting and the command
# lines' exit codes.
add_library(bipedgen_common
  src/atomic_file.cpp
  src/input_error.cpp
  src/yaml_reader.cpp
  src/number_format.cpp
  src/parameter_values.cpp
  src/exit_policy.cpp
)
target_include_directories(bipedgen_common PUBLIC include)
target_link_libraries(bipedgen_common PUBLIC yaml-cpp fmt::fmt CLI11::CLI11)
target_compile_options(bipedgen_common PRIVATE -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)  # -Wrestrict: GCC 12 false positive
