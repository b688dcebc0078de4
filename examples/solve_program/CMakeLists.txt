# An out-of-tree program that defines a problem in code and solves it with coopt:
#   cmake -S examples/solve_program -B build-program -DCMAKE_PREFIX_PATH=<coopt prefix>
#   cmake --build build-program
#   build-program/coopt_solve_program [DIR]     (DIR: also write DIR/solution.json)
cmake_minimum_required(VERSION 3.20)
project(coopt_solve_program LANGUAGES CXX)

# A solve is mostly Eigen and Jet arithmetic: unoptimised it runs several times slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(coopt 0.1.0 EXACT REQUIRED)

add_executable(coopt_solve_program solve_program.cpp)
target_link_libraries(coopt_solve_program PRIVATE coopt::study coopt::io)
