cmake_minimum_required(VERSION 3.20)
project(coopt VERSION 0.1.0 LANGUAGES CXX)

# Warnings are set per target (coopt_warnings), never forced on projects that consume coopt.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COOPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(COOPT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(COOPT_BUILD_FUZZERS "Build the libFuzzer targets (clang; tests/fuzz/CMakeLists.txt)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(Boost REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/CooptLibrary.cmake)

add_library(coopt_warnings INTERFACE)
target_compile_options(coopt_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Who depends on whom: core <- ipopt <- study <- io <- apps; problems <- core.
add_subdirectory(core)
add_subdirectory(solvers)
add_subdirectory(core/study)
add_subdirectory(core/io)
add_subdirectory(problems)
add_subdirectory(apps)

# The installed package: `find_package(coopt 0.1.0 EXACT)` gives coopt::core (for plugins),
# coopt::ipopt, coopt::study and coopt::io (for programs that solve).
set(COOPT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/coopt)
install(EXPORT cooptTargets NAMESPACE coopt:: DESTINATION ${COOPT_CMAKE_DIR})
configure_package_config_file(cmake/cooptConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/cooptConfig.cmake
                              INSTALL_DESTINATION ${COOPT_CMAKE_DIR})
# Plugins exchange C++ objects with the program: only the exact version is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cooptConfigVersion.cmake
                                 COMPATIBILITY ExactVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cooptConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cooptConfigVersion.cmake
        DESTINATION ${COOPT_CMAKE_DIR})

if(COOPT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(COOPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COOPT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
