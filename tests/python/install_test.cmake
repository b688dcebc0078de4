# The Python package installed: `cmake --install` under a prefix puts coopt in
# PREFIX/lib/python3.X/dist-packages (where Debian's python3 looks for PREFIX /usr/local),
# and that copy imports and solves with nothing of the build tree on its path.
# Run by ctest: cmake -DBUILD_DIR=... -DPYTHON=... -DWORK=... -P
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
include(${CMAKE_CURRENT_LIST_DIR}/../apps/cli_helpers.cmake)

run(0 ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
execute_process(COMMAND ${PYTHON} -c "import sys; print(f'python{sys.version_info[0]}.{sys.version_info[1]}')"
                OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE)
set(site ${prefix}/lib/${version}/dist-packages)
if(NOT EXISTS ${site}/coopt/__init__.py)
  file(GLOB_RECURSE found RELATIVE ${prefix} ${prefix}/*__init__.py)
  message(FATAL_ERROR "coopt is not installed in ${site} (found: ${found})")
endif()
set(script [=[
import os, sys, coopt
assert os.path.realpath(coopt.__file__).startswith(os.path.realpath(sys.argv[1])), coopt.__file__
from coopt._locations import PLOT_DIR
assert os.path.exists(os.path.join(PLOT_DIR, "coopt_plot.py")), PLOT_DIR
r = coopt.solve("mass_rail")
print(r.status, r.final_time, r.params)
]=])
file(WRITE ${WORK}/installed.py "${script}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONPATH=${site}
                ${PYTHON} ${WORK}/installed.py ${prefix}
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "Solve_Succeeded")
  message(FATAL_ERROR "the installed package failed (${code}):\n${out}\n${err}")
endif()
message(STATUS "${out}")
