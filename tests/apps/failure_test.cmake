# Bad input and failures through the command line (cmake -P), one block per row of the
# README's table "What coopt says when something is wrong": the exit status, the message,
# and that an earlier good result is never lost.
include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)
file(REMOVE_RECURSE ${WORK})

# A good result first; every failing run below writes into the same directory.
run(0 ${COOPT} solve mass_rail --out ${WORK}/out)
file(READ ${WORK}/out/solution.json good)
function(expect_good_result_kept)
  file(READ ${WORK}/out/solution.json now)
  if(NOT now STREQUAL good)
    message(FATAL_ERROR "a failed run changed ${WORK}/out/solution.json")
  endif()
endfunction()

# --set: unknown key, with the closest keys suggested.
run(2 ${COOPT} solve bat_perch --set bounds.alpha_mm=0.01:0.05 --out ${WORK}/out)
expect_in("${err}" "unknown key (closest: bounds.alpha_m")
# --set: malformed values.
run(2 ${COOPT} solve bat_perch --set knots=abc --out ${WORK}/out)
expect_in("${err}" "'abc' is not a knot count")
run(2 ${COOPT} solve bat_perch --set bounds.alpha_m=0.01..0.05 --out ${WORK}/out)
expect_in("${err}" "is not a range LO:HI")
run(2 ${COOPT} solve bat_perch --set transcription=simpson --out ${WORK}/out)
expect_in("${err}" "unknown transcription 'simpson'")
run(2 ${COOPT} solve bat_perch --set knots --out ${WORK}/out)
expect_in("${err}" "expected KEY=VALUE")
# --set: a lower bound above its upper bound.
run(2 ${COOPT} solve bat_perch --set bounds.alpha_m=0.05:0.01 --out ${WORK}/out)
expect_in("${err}" "lower bound 0.05 is above upper bound 0.01")
# --set: a boundary value outside its state's bounds.
run(2 ${COOPT} solve bat_perch --set final.q_fl=3 --out ${WORK}/out)
expect_in("${err}" "final.q_fl = 3 lies outside the bounds of q_fl")
# --config: not JSON, with line and column; a value of the wrong kind.
file(WRITE ${WORK}/bad.json "{\"knots\": 41,\n \"bounds\": {\"alpha_m\": [0.01, 0.05]] }\n")
run(2 ${COOPT} solve bat_perch --config ${WORK}/bad.json --out ${WORK}/out)
expect_in("${err}" "not JSON at line 2, column")
file(WRITE ${WORK}/wrong.json "{\"knots\": true}")
run(2 ${COOPT} solve bat_perch --config ${WORK}/wrong.json --out ${WORK}/out)
expect_in("${err}" "knots must be a number, a string, [LO, HI] or an object")
# --config and --set that are good: a settings file changes the problem without recompiling.
file(WRITE ${WORK}/good.json "{\"knots\": 11, \"bounds\": {\"mass\": [0.8, 2.0]}, \"ipopt\": {\"max_iter\": 200}}")
run(0 ${COOPT} solve mass_rail --config ${WORK}/good.json --set final.q=0.5 --out ${WORK}/set)
expect_in("${out}" "11 knots")
expect_in("${out}" "mass = 0.8000")
# --init: another problem's solution, or a damaged one.
run(2 ${COOPT} solve cart_pole --init ${WORK}/out/solution.json --out ${WORK}/out)
expect_in("${err}" "is a solution of 'mass_rail', not of 'cart_pole'")
file(WRITE ${WORK}/damaged.json "{\"problem\": \"mass_rail\", \"t\": [0,")
run(2 ${COOPT} solve mass_rail --init ${WORK}/damaged.json --out ${WORK}/out)
expect_in("${err}" "is not JSON")
# --mesh: a file that does not start at 0, end at 1 or increase, a word that is not a
# number, a file that is not there, a mesh at odds with --knots; each leaves the result kept.
file(WRITE ${WORK}/mesh_start.txt "0.1 0.5 1\n")
file(WRITE ${WORK}/mesh_end.txt "0, 0.5, 0.9\n")
file(WRITE ${WORK}/mesh_order.txt "# knots\n0\n0.6\n0.4\n1\n")
file(WRITE ${WORK}/mesh_word.txt "0 half 1\n")
foreach(case "mesh_start.txt;a mesh starts at 0 (its first knot is 0.1)" "mesh_end.txt;a mesh ends at 1 (its last knot is 0.9)"
        "mesh_order.txt;a mesh increases: knot 2 (0.4) is not above knot 1 (0.6)" "mesh_word.txt;mesh_word.txt:1: 'half' is not a number")
  list(GET case 0 file)
  list(GET case 1 message)
  run(2 ${COOPT} solve mass_rail --mesh ${WORK}/${file} --out ${WORK}/out)
  expect_in("${err}" "${message}")
endforeach()
run(2 ${COOPT} solve mass_rail --mesh ${WORK}/no_such_mesh.txt --out ${WORK}/out)
expect_in("${err}" "cannot read the mesh file")
file(WRITE ${WORK}/mesh.txt "0 0.2 0.45 0.5 0.55 0.8 1\n")
run(2 ${COOPT} solve mass_rail --mesh ${WORK}/mesh.txt --knots 9 --out ${WORK}/out)
expect_in("${err}" "the mesh has 7 knots but knots = 9")
expect_good_result_kept()
# --mesh that is good: the knots where the file puts them, recorded in solution.json.
run(0 ${COOPT} solve mass_rail --mesh ${WORK}/mesh.txt --out ${WORK}/meshed)
file(READ ${WORK}/meshed/solution.json meshed)
string(JSON mesh_knots GET "${meshed}" collocation knots)
string(JSON mesh_third GET "${meshed}" collocation mesh 2)
if(NOT mesh_knots EQUAL 7 OR NOT mesh_third EQUAL 0.45)
  message(FATAL_ERROR "--mesh: solution.json has ${mesh_knots} knots and mesh[2] = ${mesh_third}")
endif()
expect_in("${out}" "non-uniform mesh")

# --refine: a tolerance that is not positive (2); a limit reached before it is met (1, the
# last mesh's estimate said, failed.json written, solution.json kept); one that is met.
run(2 ${COOPT} solve brachistochrone --refine 0 --out ${WORK}/out)
expect_in("${err}" "--refine: the tolerance TOL must be a positive number, not 0")
run(1 ${COOPT} solve brachistochrone --refine 1e-15 --refine-max-iter 2 --out ${WORK}/out)
expect_in("${err}" "the refinement stopped at its limit (2 solves")
if(NOT EXISTS ${WORK}/out/failed.json)
  message(FATAL_ERROR "--refine at its limit wrote no failed.json")
endif()
expect_good_result_kept()
run(0 ${COOPT} solve brachistochrone --knots 6 --refine 1e-9 --out ${WORK}/refined)
expect_in("${out}" "refinement    4 solves, intervals 5 20 80 160")
file(READ ${WORK}/refined/solution.json refined)
string(JSON passes LENGTH "${refined}" refinement)
string(JSON last_worst GET "${refined}" refinement 3 worst_estimate)
if(NOT passes EQUAL 4 OR last_worst GREATER 1e-9)
  message(FATAL_ERROR "--refine: solution.json has ${passes} passes, the last with ${last_worst}")
endif()

# --init that is good: a warm start on another mesh.
run(0 ${COOPT} solve mass_rail --knots 41 --init ${WORK}/out/solution.json --out ${WORK}/warm)
# Dynamics not finite where the solve would start (a mass fixed at 0: f = F / m).
run(2 ${COOPT} solve mass_rail --set param.mass=0 --out ${WORK}/out)
expect_in("${err}" "not finite at the initial guess, first at f(v) at node 0")
expect_good_result_kept()

# The solver fails: infeasible (torques too weak to turn the bat over in 0.3 s), and the
# iteration limit. Exit 1, the largest violations named, the last point in failed.json.
run(1 ${COOPT} solve bat_perch --set bounds.u_fl=-0.001:0.001 --set bounds.u_t=-0.001:0.001
    --set bounds.u_m=-0.002:0.002 --set duration=0.01:0.3 --out ${WORK}/out)
expect_in("${out}" "Infeasible_Problem_Detected")
expect_in("${err}" "largest violations")
expect_in("${err}" "final condition q_y = -3.14159")
file(READ ${WORK}/out/failed.json failed)
string(JSON failed_status GET "${failed}" status)
string(JSON first_violation GET "${failed}" failure largest_violations 0 what)
if(NOT failed_status STREQUAL "Infeasible_Problem_Detected" OR NOT first_violation MATCHES "condition q_y")
  message(FATAL_ERROR "failed.json: ${failed_status}, ${first_violation}")
endif()
expect_good_result_kept()
run(1 ${COOPT} solve mass_rail --ipopt max_iter=3 --out ${WORK}/out)
expect_in("${out}" "Maximum_Iterations_Exceeded")
expect_in("${err}" "defect of")
expect_good_result_kept()

# Solved, but the re-simulation disagrees (too coarse a mesh): exit 3, failed.json.
run(3 ${COOPT} solve brachistochrone --transcription trapezoid --out ${WORK}/out)
expect_in("${err}" "deviates from the collocation")
expect_good_result_kept()

# Solved and written, but no figures (the plotting module is missing): exit 4.
set(ENV{COOPT_PLOT_SCRIPT} ${WORK}/no_such_module.py)
run(4 ${COOPT} solve mass_rail --out ${WORK}/noplot --plot)
expect_in("${err}" "could not be made")
unset(ENV{COOPT_PLOT_SCRIPT})

# An output directory that cannot be made.
file(WRITE ${WORK}/a_file "x")
run(2 ${COOPT} solve mass_rail --out ${WORK}/a_file)
expect_in("${err}" "cannot create output directory")
