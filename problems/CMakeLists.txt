# Every folder here with a CMakeLists.txt is a problem plugin. It calls
# coopt_add_problem(<folder> SOURCES ...) and its sources define
# void coopt::problems::register_<folder>(coopt::ProblemRegistry&).
function(coopt_add_problem name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(coopt_problem_${name} ${ARG_SOURCES})
  # Linked into the Python module, a shared object, as well as into programs.
  set_target_properties(coopt_problem_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_library(coopt::problem_${name} ALIAS coopt_problem_${name})
  target_include_directories(coopt_problem_${name} PUBLIC ${PROJECT_SOURCE_DIR}/problems)
  target_link_libraries(coopt_problem_${name} PUBLIC coopt::core PRIVATE coopt_warnings)
endfunction()

file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT children)
set(problem_names "")
foreach(child IN LISTS children)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
    add_subdirectory(${child})
    list(APPEND problem_names ${child})
  endif()
endforeach()

set(COOPT_PROBLEM_DECLARATIONS "")
set(COOPT_PROBLEM_CALLS "")
foreach(name IN LISTS problem_names)
  string(APPEND COOPT_PROBLEM_DECLARATIONS "void register_${name}(ProblemRegistry& registry);\n")
  string(APPEND COOPT_PROBLEM_CALLS "    problems::register_${name}(r);\n")
endforeach()
configure_file(builtin_problems.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_problems.cpp @ONLY)

add_library(coopt_problems ${CMAKE_CURRENT_BINARY_DIR}/builtin_problems.cpp)
add_library(coopt::problems ALIAS coopt_problems)
set_target_properties(coopt_problems PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(coopt_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coopt_problems PUBLIC coopt::core)
foreach(name IN LISTS problem_names)
  target_link_libraries(coopt_problems PUBLIC coopt::problem_${name})
endforeach()
