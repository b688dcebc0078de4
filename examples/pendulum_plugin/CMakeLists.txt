# An out-of-tree coopt plugin, built against the installed package:
#   cmake -S examples/pendulum_plugin -B build-plugin -DCMAKE_PREFIX_PATH=<coopt prefix>
#   cmake --build build-plugin
#   coopt solve --plugin build-plugin/libcoopt_pendulum.so pendulum_swing_up
cmake_minimum_required(VERSION 3.20)
project(coopt_pendulum_plugin LANGUAGES CXX)

# A solve is mostly Eigen and Jet arithmetic: unoptimised it runs several times slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(coopt 0.1.0 EXACT REQUIRED)

add_library(coopt_pendulum MODULE pendulum.cpp)
target_link_libraries(coopt_pendulum PRIVATE coopt::core)
