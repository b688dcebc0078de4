# coopt sweep and coopt pareto end to end on the mass rail (21 knots, milliseconds a solve):
# the tables' rows, what the physics guarantees of them, the figures, and bad input.
# Run by ctest as: cmake -DCOOPT=<binary> -DWORK=<dir> -P study_test.cmake
cmake_policy(SET CMP0007 NEW)  # keep the empty fields of a CSV row as list elements
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)

# read_csv(<file> <prefix>): <prefix>_rows (the count), <prefix>_<column>_<row> for every field.
function(read_csv file prefix)
  file(STRINGS ${file} lines)
  list(POP_FRONT lines header)
  string(REPLACE "," ";" columns "${header}")
  list(LENGTH lines n)
  set(${prefix}_rows ${n} PARENT_SCOPE)
  set(r 0)
  foreach(line IN LISTS lines)
    string(REPLACE "," ";" fields "${line},end")  # a sentinel: CMake drops a trailing empty element
    set(c 0)
    foreach(column IN LISTS columns)
      list(GET fields ${c} field)
      set(${prefix}_${column}_${r} "${field}" PARENT_SCOPE)
      math(EXPR c "${c} + 1")
    endforeach()
    math(EXPR r "${r} + 1")
  endforeach()
endfunction()

function(expect_file path)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "expected ${path}")
  endif()
endfunction()

# --- Sweeps ---------------------------------------------------------------------------
# A tighter lower bound on the mass can never give a faster move: t_f never falls, and it
# follows t* = 2 sqrt(d m / F_max) = 2 sqrt(m) s, from above (the 21-knot error is under 0.3 %).
run(0 ${COOPT} sweep mass_rail --param mass --from 0.5 --to 2.0 --steps 4 --mode lower --out ${WORK}/lower)
expect_in("${out}" "mass = 2 kg")
read_csv(${WORK}/lower/sweep.csv lower)
if(NOT lower_rows EQUAL 4)
  message(FATAL_ERROR "sweep.csv has ${lower_rows} rows, expected 4")
endif()
set(previous 0)
# The solver's own dJ*/d(lower bound) follows dt*/dm = 1 / sqrt(m) the same way.
foreach(case "0;0.5;1.41421;1.4185;1.41421;1.4213" "1;1;2.00000;2.0060;1.00000;1.0050"
             "2;1.5;2.44949;2.4569;0.81649;0.8206" "3;2;2.82842;2.8370;0.70710;0.7107")
  list(GET case 0 i)
  list(GET case 1 mass)
  list(GET case 2 exact)
  list(GET case 3 within)
  list(GET case 4 slope)
  list(GET case 5 slope_within)
  if(lower_sensitivity_${i} LESS slope OR lower_sensitivity_${i} GREATER slope_within)
    message(FATAL_ERROR "sweep point ${i}: reported dJ*/dm ${lower_sensitivity_${i}}, expected 1/sqrt(m) = ${slope}")
  endif()
  set(t ${lower_objective_${i}})
  math(EXPR warm "${i} - 1")
  if(NOT lower_verified_${i} EQUAL 1 OR NOT lower_warm_from_${i} EQUAL warm OR NOT lower_value_${i} EQUAL mass OR
     NOT lower_mode_${i} STREQUAL "lower" OR NOT lower_objective_name_${i} STREQUAL "t_f" OR
     t LESS previous OR t LESS exact OR t GREATER within OR NOT lower_fd_slope_${i} GREATER 0)
    message(FATAL_ERROR "sweep point ${i} (mass ${lower_value_${i}}): verified ${lower_verified_${i}}, from "
                        "${lower_warm_from_${i}}, t_f ${t} (after ${previous}; t* ${exact}), slope ${lower_fd_slope_${i}}")
  endif()
  set(previous ${t})
  expect_file(${WORK}/lower/points/00${i}/solution.json)
  expect_file(${WORK}/lower/points/00${i}/trajectory.csv)
endforeach()
expect_file(${WORK}/lower/sweep.png)

# The same sweep as independent jobs, run by GNU parallel and gathered by coopt merge: the
# same points and optima (each started from the guess, not its neighbour: the mass rail has
# one optimum, so they agree to the solver's tolerance).
run(0 ${COOPT} sweep mass_rail --param mass --from 0.5 --to 2.0 --steps 4 --mode lower
    --emit-jobs ${WORK}/sweep_jobs.txt --out ${WORK}/emitted)
expect_in("${out}" "4 jobs")
if(EXISTS ${WORK}/emitted)
  message(FATAL_ERROR "sweep --emit-jobs ran its points")
endif()
execute_process(COMMAND ${PARALLEL} -j 2 INPUT_FILE ${WORK}/sweep_jobs.txt RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "GNU parallel ran the sweep's jobs with exit ${code}")
endif()
run(0 ${COOPT} merge ${WORK}/emitted --out ${WORK}/emitted)
expect_in("${out}" "4 of 4 points gathered")
read_csv(${WORK}/emitted/sweep.csv emitted)
foreach(i RANGE 3)
  math(EXPR same "${emitted_index_${i}} - ${i}")
  if(NOT same EQUAL 0 OR NOT emitted_verified_${i} EQUAL 1 OR NOT emitted_value_${i} EQUAL lower_value_${i})
    message(FATAL_ERROR "merged sweep row ${i}: index ${emitted_index_${i}}, value ${emitted_value_${i}}")
  endif()
  foreach(column objective sensitivity)
    set(a ${emitted_${column}_${i}})
    set(b ${lower_${column}_${i}})
    # cmake has no floating-point math: compare the first 6 significant digits as text.
    string(SUBSTRING "${a}" 0 7 a6)
    string(SUBSTRING "${b}" 0 7 b6)
    if(NOT a6 STREQUAL b6)
      message(FATAL_ERROR "merged sweep row ${i}: ${column} ${a}, the local sweep's ${b}")
    endif()
  endforeach()
endforeach()
expect_file(${WORK}/emitted/sweep.png)

# A Pareto front the same way: point 0 solved here, the others emitted, each from point 0.
run(0 ${COOPT} pareto mass_rail --objectives t_f,peak:force --points 4 --out ${WORK}/front_local)
read_csv(${WORK}/front_local/pareto.csv front_local)
run(0 ${COOPT} pareto mass_rail --objectives t_f,peak:force --points 4 --emit-jobs ${WORK}/pareto_jobs.txt
    --out ${WORK}/front_emitted)
expect_in("${out}" "3 jobs")
expect_file(${WORK}/front_emitted/points/000/outcome.json)
execute_process(COMMAND ${PARALLEL} -j 2 INPUT_FILE ${WORK}/pareto_jobs.txt RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "GNU parallel ran the front's jobs with exit ${code}")
endif()
run(0 ${COOPT} merge ${WORK}/front_emitted --out ${WORK}/front_emitted)
expect_in("${out}" "front         4 of 4 points gathered")
read_csv(${WORK}/front_emitted/pareto.csv front_emitted)
foreach(i RANGE 3)
  foreach(column epsilon f1 f2 on_front)
    string(SUBSTRING "${front_emitted_${column}_${i}}" 0 7 a6)
    string(SUBSTRING "${front_local_${column}_${i}}" 0 7 b6)
    if(NOT a6 STREQUAL b6)
      message(FATAL_ERROR "merged front row ${i}: ${column} ${front_emitted_${column}_${i}}, the local front's "
                          "${front_local_${column}_${i}}")
    endif()
  endforeach()
endforeach()
expect_file(${WORK}/front_emitted/pareto.png)

# Loosening the upper bound can never make it slower: the lightest cart stays best.
run(0 ${COOPT} sweep mass_rail --param mass --from 0.6 --to 2.0 --steps 3 --mode upper --out ${WORK}/upper)
read_csv(${WORK}/upper/sweep.csv upper)
foreach(i 1 2)
  math(EXPR before "${i} - 1")
  if(upper_objective_${i} GREATER upper_objective_${before} OR upper_mass_${i} GREATER 0.5001)
    message(FATAL_ERROR "a looser upper bound gave t_f ${upper_objective_${i}} after ${upper_objective_${before}}, "
                        "mass ${upper_mass_${i}}")
  endif()
endforeach()

# --- A Pareto front: t_f against the peak force ------------------------------------------
# Point 0 is unconstrained (the peak is F_max = 1 N); each tighter epsilon can only be slower.
run(0 ${COOPT} pareto mass_rail --objectives t_f,peak:force --points 4 --out ${WORK}/front)
expect_in("${out}" "front         4 of 4 points")
read_csv(${WORK}/front/pareto.csv front)
if(NOT front_rows EQUAL 4 OR front_f1_0 GREATER 1.4185 OR front_f2_0 LESS 0.9999)
  message(FATAL_ERROR "pareto.csv: ${front_rows} rows, point 0 at t_f ${front_f1_0}, peak ${front_f2_0}")
endif()
expect_file(${WORK}/front/pareto.png)
foreach(i RANGE 3)
  if(NOT front_verified_${i} EQUAL 1 OR NOT front_on_front_${i} EQUAL 1 OR NOT front_f2_name_${i} STREQUAL "peak:force")
    message(FATAL_ERROR "pareto point ${i}: verified ${front_verified_${i}}, on the front ${front_on_front_${i}}")
  endif()
  if(i GREATER 0)
    math(EXPR before "${i} - 1")
    # A tighter epsilon is met (the peak falls below the previous epsilon) and is never faster.
    if(front_f1_${i} LESS front_f1_${before} OR NOT front_epsilon_${i} LESS front_epsilon_${before} OR
       NOT front_f2_${i} LESS front_epsilon_${before})
      message(FATAL_ERROR "epsilon ${front_epsilon_${i}} after ${front_epsilon_${before}}: peak ${front_f2_${i}}, "
                          "t_f ${front_f1_${i}} after ${front_f1_${before}}")
    endif()
  endif()
  foreach(j RANGE 3)  # no point on the front is dominated by another
    if(NOT i EQUAL j AND front_f1_${j} LESS_EQUAL front_f1_${i} AND front_f2_${j} LESS_EQUAL front_f2_${i} AND
       (front_f1_${j} LESS front_f1_${i} OR front_f2_${j} LESS front_f2_${i}))
      message(FATAL_ERROR "pareto point ${i} (${front_f1_${i}}, ${front_f2_${i}}) is dominated by point ${j}")
    endif()
  endforeach()
endforeach()
# The front's default end is 10 % of the unconstrained peak; t* = 2 sqrt(m_lo / 0.1 N) = 4.472 s.
if(NOT front_epsilon_3 LESS 0.1001 OR front_f1_3 LESS 4.4721 OR front_f1_3 GREATER 4.49)
  message(FATAL_ERROR "the front ends at epsilon ${front_epsilon_3} with t_f ${front_f1_3}, expected 0.1 N and 4.472 s")
endif()

# --- Bad input: exit 2, a message naming it, nothing written -------------------------------
foreach(case "sweep;--param;volume;--from;1;--to;2;--steps;3;has no such parameter (it has: mass)"
             "sweep;--param;mass;--from;1;--to;1;--steps;3;--from equals --to"
             "sweep;--param;mass;--from;1;--to;2;--steps;0;--steps 0"
             "sweep;--param;mass;--from;0.1;--to;2;--steps;3;0.1 lies outside its bounds [0.5, 2]"
             "sweep;--param;mass;--from;1;--to;2;--steps;3;--mode;sideways;sideways"
             "pareto;--objectives;t_f,peak:torque;--points;3;measures of mass_rail: peak:force, mass"
             "pareto;--objectives;energy,peak:force;--points;3;must be mass_rail's own, 't_f'"
             "pareto;--objectives;t_f;--points;3;expected two names"
             "pareto;--objectives;t_f,peak:force;--points;1;--points 1"
             "pareto;--objectives;t_f,mass;--points;3;--to;0.4;mass <= 0.4"
             "pareto;--objectives;t_f,peak:force;--points;3;--to;2;is not below peak:force at the unconstrained"
             "pareto;--objectives;t_f,mass;--points;3;there is no front to trace")
  list(POP_BACK case message)
  list(POP_FRONT case command)
  run(2 ${COOPT} ${command} mass_rail ${case} --out ${WORK}/bad)
  expect_in("${err}" "${message}")
  if(EXISTS ${WORK}/bad)
    message(FATAL_ERROR "${command} ${case}: bad input wrote ${WORK}/bad")
  endif()
endforeach()

# --- A figure that cannot be made: exit 4, the table written ---------------------------------
set(ENV{COOPT_STUDY_PLOT_SCRIPT} ${WORK}/no_such_script.py)
run(4 ${COOPT} sweep mass_rail --param mass --from 0.5 --to 1.0 --steps 2 --out ${WORK}/noplot)
expect_in("${err}" "sweep.csv is written, but its figure could not be made")
expect_file(${WORK}/noplot/sweep.csv)
run(4 ${COOPT} pareto mass_rail --objectives t_f,peak:force --points 2 --out ${WORK}/noplot)
expect_file(${WORK}/noplot/pareto.csv)
unset(ENV{COOPT_STUDY_PLOT_SCRIPT})
