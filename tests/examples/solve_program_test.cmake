# The C++ API from outside the tree: install this build, build examples/solve_program
# against the installed package (find_package(coopt 0.1.0 EXACT), coopt::study and
# coopt::io), and run it: it solves a problem defined in code and checks it against its
# closed form (exit 0), writing its solution.json through coopt::io.
# Run by ctest: cmake -DBUILD_DIR=... -DEXAMPLE=... -DWORK=... -P
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)

include(${CMAKE_CURRENT_LIST_DIR}/../apps/cli_helpers.cmake)

run(0 ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# No build type given, as a new user would: the example's CMakeLists.txt makes it Release.
run(0 ${CMAKE_COMMAND} -S ${EXAMPLE} -B ${WORK}/program -DCMAKE_PREFIX_PATH=${prefix})
file(STRINGS ${WORK}/program/CMakeCache.txt build_type REGEX "^CMAKE_BUILD_TYPE:")
if(NOT build_type MATCHES "Release")
  message(FATAL_ERROR "the example builds as '${build_type}', not Release")
endif()
run(0 ${CMAKE_COMMAND} --build ${WORK}/program)
run(0 ${WORK}/program/coopt_solve_program ${WORK}/solved)
message(STATUS "${out}")
foreach(needle "Solve_Succeeded" "relative error" "PASSED" "lower bound")
  expect_in("${out}" "${needle}")
endforeach()
if(NOT EXISTS ${WORK}/solved/solution.json)
  message(FATAL_ERROR "the program wrote no solution.json")
endif()
