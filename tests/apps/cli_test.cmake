# The coopt command line end to end: exit codes, messages and files.
# Run by ctest as: cmake -DCOOPT=<binary> -DWORK=<dir> -P cli_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)

run(0 ${COOPT} list)
expect_in("${out}" "bat_perch")

# Bad input: exit 2 and a message naming what is wrong.
run(2 ${COOPT} solve no_such_problem)
expect_in("${err}" "no_such_problem")
run(2 ${COOPT} solve bat_perch --formulation sideways)
run(2 ${COOPT} solve bat_perch --knots 1)
run(2 ${COOPT} solve bat_perch --ipopt no_such_option=1 --out ${WORK}/bad)
expect_in("${err}" "no_such_option")
run(2 ${COOPT} solve bat_perch --ipopt max_iter=lots --out ${WORK}/bad)
expect_in("${err}" "max_iter")
run(2 ${COOPT} solve bat_perch --ipopt max_iter --out ${WORK}/bad)
run(2 ${COOPT} solve bat_perch --tol -1 --out ${WORK}/bad)
expect_in("${err}" "tolerance")
if(EXISTS ${WORK}/bad)
  message(FATAL_ERROR "bad input created ${WORK}/bad")
endif()

# A good solve writes both files.
run(0 ${COOPT} solve bat_perch --out ${WORK}/good)
expect_in("${out}" "Solve_Succeeded")
expect_in("${out}" "PASSED")
file(READ ${WORK}/good/solution.json first)
string(JSON status GET "${first}" status)
string(JSON tf GET "${first}" final_time)
string(JSON nknots LENGTH "${first}" t)
string(JSON nstates LENGTH "${first}" x 0)
string(JSON ninputs LENGTH "${first}" u 0)
string(JSON alpha_m GET "${first}" params 2)
string(JSON state0 GET "${first}" state_names 0)
if(NOT status STREQUAL "Solve_Succeeded" OR NOT nknots EQUAL 81 OR NOT nstates EQUAL 12 OR
   NOT ninputs EQUAL 3 OR NOT state0 STREQUAL "q_y" OR tf LESS 0.265 OR tf GREATER 0.267 OR
   alpha_m LESS 0.02999 OR alpha_m GREATER 0.03001)
  message(FATAL_ERROR "unexpected solution.json: ${status} ${tf} ${nknots} ${nstates} ${ninputs} ${alpha_m}")
endif()
file(STRINGS ${WORK}/good/trajectory.csv rows)
list(LENGTH rows nrows)
if(NOT nrows EQUAL 82)
  message(FATAL_ERROR "trajectory.csv has ${nrows} lines, expected a header and 81 knots")
endif()
# The error estimate: one residual per interval, its maximum and sum in the file and the summary.
expect_in("${out}" "residual      max ")
string(JSON nresidual LENGTH "${first}" residual_error per_interval)
string(JSON rmax GET "${first}" residual_error max)
string(JSON defect GET "${first}" max_defect)
if(NOT nresidual EQUAL 80 OR rmax LESS_EQUAL 0 OR rmax GREATER 1e-3 OR defect GREATER 1e-6)
  message(FATAL_ERROR "unexpected error estimate: ${nresidual} intervals, max ${rmax}, defect ${defect}")
endif()

# Another transcription: lgl4 writes its interior nodes too (20 intervals x 3 + 1 rows).
run(0 ${COOPT} solve brachistochrone --transcription lgl4 --out ${WORK}/lgl4)
expect_in("${out}" "lgl4")
file(READ ${WORK}/lgl4/solution.json lgl4_json)
string(JSON transcription GET "${lgl4_json}" collocation transcription)
string(JSON nnodes LENGTH "${lgl4_json}" t)
string(JSON nknots GET "${lgl4_json}" collocation knots)
if(NOT transcription STREQUAL "lgl4" OR NOT nnodes EQUAL 61 OR NOT nknots EQUAL 21)
  message(FATAL_ERROR "unexpected lgl4 solution.json: ${transcription}, ${nnodes} nodes, ${nknots} knots")
endif()
run(2 ${COOPT} solve brachistochrone --transcription lgl9)
expect_in("${err}" "lgl9")
# The trapezoid's error at the default 21 knots is caught by the re-simulation.
run(3 ${COOPT} solve brachistochrone --transcription trapezoid --out ${WORK}/trapezoid)

# Determinism: the same command again writes the same bytes, but for the wall time, kept
# apart in "timing".
run(0 ${COOPT} solve bat_perch --out ${WORK}/again)
file(READ ${WORK}/again/solution.json again)
string(REGEX REPLACE "\"wall_time\": [-+.e0-9]+" "" first_untimed "${first}")
string(REGEX REPLACE "\"wall_time\": [-+.e0-9]+" "" again_untimed "${again}")
string(LENGTH "${first_untimed}" n_untimed)
string(LENGTH "${first}" n_first)
if(NOT first_untimed STREQUAL again_untimed OR n_untimed EQUAL n_first)
  message(FATAL_ERROR "two runs of the same command wrote different solution.json (or no wall_time)")
endif()
file(READ ${WORK}/good/trajectory.csv csv_first)
file(READ ${WORK}/again/trajectory.csv csv_again)
if(NOT csv_first STREQUAL csv_again)
  message(FATAL_ERROR "two runs of the same command wrote different trajectory.csv")
endif()

# A failed solve (iteration limit) exits 1 and leaves the earlier result untouched.
run(1 ${COOPT} solve bat_perch --max-iter 5 --out ${WORK}/good)
expect_in("${err}" "left unchanged")
file(READ ${WORK}/good/solution.json second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "a failed run changed solution.json")
endif()

# --ipopt takes one NAME=VALUE each time, and never the problem name after it.
run(1 ${COOPT} solve --ipopt max_iter=3 --ipopt tol=1e-3 bat_perch --out ${WORK}/good)
expect_in("${out}" "iterations    3 ")

# Too few knots: it converges, but the re-simulation disagrees: exit 3, files untouched.
run(3 ${COOPT} solve bat_perch --knots 11 --out ${WORK}/good)
expect_in("${out}" "FAILED")
file(READ ${WORK}/good/solution.json third)
if(NOT first STREQUAL third)
  message(FATAL_ERROR "a run that failed verification changed solution.json")
endif()

# Every built-in problem solves from its default guess through the command line.
run(0 ${COOPT} list)
string(REGEX MATCHALL "(^|\n)[a-z_]+  \\(" listed "${out}")
list(LENGTH listed count)
if(count LESS 5)
  message(FATAL_ERROR "coopt list shows ${count} problems, expected the bat perch and four more:\n${out}")
endif()
foreach(entry IN LISTS listed)
  string(REGEX REPLACE "[\n (]" "" name "${entry}")
  run(0 ${COOPT} solve ${name} --out ${WORK}/every/${name})
  expect_in("${out}" "PASSED")
  run(0 ${COOPT} describe ${name})
  expect_in("${out}" "design parameters:")
endforeach()
