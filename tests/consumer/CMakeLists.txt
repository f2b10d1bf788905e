# A tiny project that uses an installed bipedgen: the committed model headers
# and, through bipedgen_generate(), headers generated at its own build time.
cmake_minimum_required(VERSION 3.25)
project(bipedgen_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(bipedgen 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE bipedgen::models)
if(TARGET bipedgen::bipedgen)
  bipedgen_generate(TARGET my_swing MODEL ${bipedgen_MODEL_FILE} MODELS swing)
  add_executable(consumer_generated main_generated.cpp)
  target_link_libraries(consumer_generated PRIVATE my_swing)
endif()
