# The command line on problems of several tasks or phases: bat_perch_robust's list, describe
# and --set task.NAME.KEY's refusals, and hopper_jump end to end; the edits themselves are
# checked through the library (tests/io/task_settings_test.cpp), and bat_perch_robust's one
# solve is cli.tasks_solve (tasks_solve_test.cmake).
# Run by ctest as: cmake -DCOOPT=<binary> -DWORK=<dir> -P tasks_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)

run(0 ${COOPT} list)
expect_in("${out}" "bat_perch_robust  (3 tasks, 3 design parameters)")

# describe: the shared design once, every task, the first in full, the others by what differs.
run(0 ${COOPT} describe bat_perch_robust)
expect_in("${out}" "combination: weighted")
expect_in("${out}" "shared design parameters:\n  alpha_fl [kg]  in [0.01, 0.04]")
expect_in("${out}" "task thesis (bat_perch_robust.thesis), in full:\n  12 states")
expect_in("${out}" "task steep (bat_perch_robust.steep), as thesis but:\n  initial conditions:\n    q_y = -1.3\n")
expect_in("${out}" "task backspin (bat_perch_robust.backspin), as thesis but:\n  initial conditions:\n    q_y = -1.0472\n    qd_y = 3\n")
expect_in("${out}" "--set task.NAME.KEY=VALUE")
string(REGEX MATCHALL "design parameters:" design_lists "${out}")
list(LENGTH design_lists n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "describe printed the design parameters ${n} times, expected once:\n${out}")
endif()

# --set task.NAME.KEY: bad input exits 2 before any solve, naming the key and what is wrong.
run(2 ${COOPT} solve bat_perch_robust --set task.nosuch.knots=5 --out ${WORK}/bad)
expect_in("${err}" "--set task.nosuch.knots: bat_perch_robust has no task 'nosuch' (closest: ")
expect_in("${err}" "steep")
run(2 ${COOPT} solve bat_perch_robust --set task.steep.bounds.alpha_m=0.01:0.02 --out ${WORK}/bad)
expect_in("${err}" "alpha_m is a design parameter, which the tasks share: set bounds.alpha_m without the task prefix")
run(2 ${COOPT} solve bat_perch_robust --set task.steep.param.alpha_m=0.02 --out ${WORK}/bad)
expect_in("${err}" "set param.alpha_m without the task prefix")
run(2 ${COOPT} solve bat_perch_robust --set task.thesis.ipopt.max_iter=3 --out ${WORK}/bad)
expect_in("${err}" "one Ipopt solve solves the tasks together")
run(2 ${COOPT} solve bat_perch_robust --set task.steep.initial.q_z=1 --out ${WORK}/bad)
expect_in("${err}" "--set task.steep.initial.q_z: unknown key (closest: initial.q_y")
run(2 ${COOPT} solve bat_perch_robust --set initial.q_y=1 --out ${WORK}/bad)  # above q_y's upper bound
expect_in("${err}" "initial.q_y = 1 lies outside the bounds of q_y")
run(2 ${COOPT} solve bat_perch_robust --config ${WORK}/none.json --out ${WORK}/bad)
expect_in("${err}" "not supported for it yet: --config")
if(EXISTS ${WORK}/bad)
  message(FATAL_ERROR "bad input created ${WORK}/bad")
endif()

# Phases: hopper_jump's two phases and their link, listed, described and solved (0.1 s).
run(0 ${COOPT} list)
expect_in("${out}" "hopper_jump  (2 phases, 1 design parameters)")
run(0 ${COOPT} describe hopper_jump)
expect_in("${out}" "phases of one trajectory, their objectives summed; joined by:\n  link lift_off (push to flight)")
expect_in("${out}" "phase push (hopper_jump.push), in full:\n")
expect_in("${out}" "phase flight (hopper_jump.flight), as push but:\n")
run(0 ${COOPT} solve hopper_jump --out ${WORK}/hopper)
expect_in("${out}" "design        motor_mass = 0.59905 kg")
expect_in("${out}" "link lift_off residual through the re-simulation")
expect_in("${out}" "PASSED")
foreach(phase push flight)
  if(NOT EXISTS ${WORK}/hopper/${phase}/solution.json)
    message(FATAL_ERROR "no solution.json for phase ${phase}")
  endif()
endforeach()

# One solution.json with a section per phase, in time order.
file(READ ${WORK}/hopper/solution.json doc)
string(JSON kind GET "${doc}" kind)
string(JSON first GET "${doc}" phases 0 name)
string(JSON second GET "${doc}" phases 1 name)
if(NOT kind STREQUAL "phases" OR NOT first STREQUAL "push" OR NOT second STREQUAL "flight")
  message(FATAL_ERROR "hopper_jump's solution.json: kind '${kind}', phases '${first}', '${second}'")
endif()

# --init from its own solution.json: the program starts at its optimum, with every phase's
# and the link's multipliers, and stays there (at most 5 iterations; 0 here), on the same
# design and jump. Another problem's file, or a missing one, is refused before any solve.
run(0 ${COOPT} solve hopper_jump --init ${WORK}/hopper/solution.json --out ${WORK}/hopper_init)
expect_in("${out}" "(from the saved solution and its multipliers)")
expect_in("${out}" "design        motor_mass = 0.59905 kg")
expect_in("${out}" "objective     -0.743569874 (the phases' objectives summed)")
string(REGEX MATCH "tolerance, ([0-9]+) iterations" _ "${out}")
if(CMAKE_MATCH_1 STREQUAL "" OR CMAKE_MATCH_1 GREATER 5)
  message(FATAL_ERROR "hopper_jump --init took '${CMAKE_MATCH_1}' iterations, expected at most 5:\n${out}")
endif()
run(2 ${COOPT} solve hopper_jump --init ${WORK}/hopper/push/solution.json --out ${WORK}/hopper_bad)
expect_in("${err}" "is not a solution of 'hopper_jump'")
run(2 ${COOPT} solve hopper_jump --init ${WORK}/nosuch.json --out ${WORK}/hopper_bad)
expect_in("${err}" "nosuch.json: cannot be read")

# --refine refines each phase's own mesh (hopper_jump's constant forces are exact on its
# first mesh: one solve, every estimate far below 1e-6); with --init, or a mesh, it is refused.
run(0 ${COOPT} solve hopper_jump --refine 1e-6 --out ${WORK}/hopper_refine)
expect_in("${out}" "  push       refined: 1 solves, intervals 10 to 10")
expect_in("${out}" "objective     -0.743569874 (the phases' objectives summed)")
# A refinement that stops at its limit short of the tolerance fails (exit 1), naming the phase
# and what is unmet, and writes failed.json, not solution.json.
run(1 ${COOPT} solve hopper_jump --refine 1e-20 --refine-max-iter 1 --out ${WORK}/hopper_short)
expect_in("${err}" "task push: the refinement stopped at its limit (1 solves, 10 intervals)")
if(EXISTS ${WORK}/hopper_short/solution.json OR NOT EXISTS ${WORK}/hopper_short/failed.json)
  message(FATAL_ERROR "a refinement stopped short wrote solution.json, or no failed.json")
endif()
run(2 ${COOPT} solve hopper_jump --refine 1e-6 --init ${WORK}/hopper/solution.json --out ${WORK}/hopper_bad)
expect_in("${err}" "not supported for it yet: --init with --refine")
run(2 ${COOPT} solve hopper_jump --mesh 0,0.5,1 --out ${WORK}/hopper_bad)
expect_in("${err}" "not supported for it yet: meshes")

# The front of one task against the others (cart_sprint_cruise, 0.5 s): a table and pareto.csv,
# from the cruise's largest effort (the sprint's best motor) to its least (its own best).
run(0 ${COOPT} pareto cart_sprint_cruise --objectives sprint,cruise --points 3 --out ${WORK}/front)
expect_in("${out}" "front of cruise against the other tasks (sprint first), epsilon-constraint, 3 points")
file(STRINGS ${WORK}/front/pareto.csv rows)
list(LENGTH rows n)
if(NOT n EQUAL 4)
  message(FATAL_ERROR "pareto.csv has ${n} lines, expected a header and 3 points")
endif()
list(GET rows 0 header)
expect_in("${header}" "epsilon,cruise,others,J_sprint,J_cruise,motor_mass,converged,verified")
run(2 ${COOPT} pareto cart_sprint_cruise --objectives sprint,nosuch --points 3 --out ${WORK}/front_bad)
expect_in("${err}" "has no task 'nosuch'")

# The front takes what a solve of tasks takes, and refuses the rest by name rather than
# ignoring it: --set (here 41 knots for both tasks: the sprint's first-order hold ramp
# shrinks, sqrt(1 - 4/(3 N^2)) on N intervals: the sprint at its best motor takes 0.774920 s, not
# 21 knots' 0.775891 s), a raw --ipopt option Ipopt does not know, the collocation options,
# and phases.
run(0 ${COOPT} pareto cart_sprint_cruise --objectives sprint,cruise --points 2 --set knots=41 --out ${WORK}/front41)
file(STRINGS ${WORK}/front41/pareto.csv rows41)
list(GET rows41 1 first_point)
expect_in("${first_point}" ",0.7749")
run(2 ${COOPT} pareto cart_sprint_cruise --objectives sprint,cruise --points 2 --ipopt nosuch_option=1 --out ${WORK}/front_raw)
expect_in("${err}" "unknown Ipopt option 'nosuch_option'")
run(2 ${COOPT} pareto cart_sprint_cruise --objectives sprint,cruise --points 2 --knots 11 --out ${WORK}/front_knots)
expect_in("${err}" "not supported for it yet: the collocation options")
run(2 ${COOPT} pareto cart_sprint_cruise --objectives sprint,cruise --points 2 --set task.nosuch.knots=11 --out ${WORK}/front_set)
expect_in("${err}" "has no task 'nosuch'")
run(2 ${COOPT} pareto hopper_jump --objectives push,flight --points 3 --out ${WORK}/front_phases)
expect_in("${err}" "needs tasks, not phases")
