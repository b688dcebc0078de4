# The command line's solve of bat_perch_robust (20 s, twice): a task's own start and knots
# reach its solution files, the whole solve's solution.json has them too, and a second run
# writes the same bits (with MUMPS's METIS ordering the worst case took 110 iterations in one
# run and 69 in the next; a program of several tasks is ordered by AMD). Labelled resolves:
# the sanitizer suite solves the same tasks in BatPerchRobust.BothCombinations*.
# Run by ctest as: cmake -DCOOPT=<binary> -DWORK=<dir> -P tasks_solve_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)

# The one solve here (25 s): a task's own start and its own knots reach its solution.
run(0 ${COOPT} solve bat_perch_robust --set task.steep.initial.q_y=-1.2 --set task.steep.knots=91 --out ${WORK}/good)
foreach(combination weighted worst-case)
  file(READ ${WORK}/good/${combination}/steep/solution.json steep)
  string(JSON q_y0 GET "${steep}" x 0 0)
  string(JSON steep_knots LENGTH "${steep}" t)
  file(READ ${WORK}/good/${combination}/backspin/solution.json backspin)
  string(JSON backspin_q_y0 GET "${backspin}" x 0 0)
  string(JSON backspin_knots LENGTH "${backspin}" t)
  if(NOT q_y0 EQUAL -1.2 OR NOT steep_knots EQUAL 91 OR backspin_q_y0 EQUAL -1.2 OR NOT backspin_knots EQUAL 81)
    message(FATAL_ERROR "${combination}: steep from q_y = ${q_y0} on ${steep_knots} knots, backspin from "
                        "${backspin_q_y0} on ${backspin_knots}; expected -1.2 on 91, the thesis' -1.0472 on 81")
  endif()
endforeach()
# And the whole solve in one solution.json: a section per combination and task, the prices.
if(EXISTS ${WORK}/good/solution.json)
  file(READ ${WORK}/good/solution.json whole)
  string(JSON whole_steep GET "${whole}" combinations worst-case tasks 1 name)
  string(JSON whole_q_y0 GET "${whole}" combinations worst-case tasks 1 x 0 0)
  string(JSON whole_price GET "${whole}" price_of_sharing backspin own)
  if(NOT whole_steep MATCHES "^steep$" OR NOT whole_q_y0 MATCHES "^-1.2$")
    message(FATAL_ERROR "solution.json's worst-case task 1: '${whole_steep}' from q_y = ${whole_q_y0}")
  endif()
else()
  message(FATAL_ERROR "no solution.json of the whole solve (failed.json: a solve was not good)")
endif()

# The same command again: the same solution.json but for the wall times.
run(0 ${COOPT} solve bat_perch_robust --set task.steep.initial.q_y=-1.2 --set task.steep.knots=91 --out ${WORK}/again)
file(READ ${WORK}/again/solution.json again)
string(REGEX REPLACE "\"wall_time\": [-+.e0-9]+" "" whole_untimed "${whole}")
string(REGEX REPLACE "\"wall_time\": [-+.e0-9]+" "" again_untimed "${again}")
if(NOT whole_untimed STREQUAL again_untimed OR whole_untimed STREQUAL whole)
  message(FATAL_ERROR "two runs of the same solve of bat_perch_robust wrote different solution.json (or no wall_time)")
endif()

