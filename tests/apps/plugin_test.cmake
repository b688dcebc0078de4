# Out-of-tree plugins end to end: install this build, build the example plugin against the
# installed package, then load it (and two libraries that must be refused) through coopt.
# Run by ctest: cmake -DCOOPT=... -DBUILD_DIR=... -DEXAMPLE=... -DWRONG_VERSION=... -DMALFORMED=... -DWORK=... -P
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)

function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${ARGN} failed (${code}):\n${out}\n${err}")
  endif()
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/cli_helpers.cmake)

step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
step(${CMAKE_COMMAND} -S ${EXAMPLE} -B ${WORK}/example -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
step(${CMAKE_COMMAND} --build ${WORK}/example)
set(plugin ${WORK}/example/libcoopt_pendulum.so)

# Loaded, the plugin's problem behaves like a built-in one, in the installed program too.
run(0 ${COOPT} list --plugin ${plugin})
expect_in("${out}" "pendulum_swing_up  (2 states, 1 inputs, 1 parameters)")
expect_in("${out}" "bat_perch")
run(0 ${prefix}/bin/coopt list --plugin ${plugin})
expect_in("${out}" "pendulum_swing_up")
run(0 ${COOPT} describe pendulum_swing_up --plugin ${plugin})
expect_in("${out}" "length [m]  in [0.3, 1]")
run(0 ${COOPT} solve --plugin ${plugin} pendulum_swing_up --out ${WORK}/solved)
expect_in("${out}" "Solve_Succeeded")
# A fixed-time effort problem: its objective by name, t_f on a line of its own in seconds.
expect_in("${out}" "objective     J = ")
expect_in("${out}" "t_f           1.5 s")
expect_in("${out}" "PASSED")
if(NOT EXISTS ${WORK}/solved/solution.json)
  message(FATAL_ERROR "the plugin's solve wrote no solution.json")
endif()

# Refused with exit 2 and a message naming the file: not a library, not a coopt plugin,
# another coopt version.
file(WRITE ${WORK}/not_a_library.so "plain text")
run(2 ${COOPT} list --plugin ${WORK}/not_a_library.so)
expect_in("${err}" "not_a_library.so")
run(2 ${COOPT} solve --plugin ${WORK}/missing.so pendulum_swing_up)
expect_in("${err}" "missing.so")
run(2 ${COOPT} list --plugin ${prefix}/lib/libcoopt_core.so)  # a library, but no plugin
expect_in("${err}" "is not a coopt plugin")
run(2 ${COOPT} list --plugin ${WRONG_VERSION})
expect_in("${err}" "0.0.0-elsewhere")
# A plugin whose problem is malformed: a message naming what is wrong, never a crash.
run(2 ${COOPT} list --plugin ${MALFORMED})
expect_in("${err}" "problem 'broken': no plant")
expect_in("${err}" "problem 'also_broken': no plant")  # the second file's, through the same COOPT_PLUGIN
expect_in("${out}" "bat_perch")
run(2 ${COOPT} describe broken --plugin ${MALFORMED})
expect_in("${err}" "no plant")
run(2 ${COOPT} solve broken --plugin ${MALFORMED})
expect_in("${err}" "no plant")
# Without the plugin its problem is unknown.
run(2 ${COOPT} solve pendulum_swing_up)
