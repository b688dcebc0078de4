add_subdirectory(coopt)

# The Python package (apps/python): needs pybind11 and Python's headers (Debian's
# pybind11-dev and python3-dev; numpy at run time), for the same python3 as the figures.
option(COOPT_BUILD_PYTHON "Build the Python package coopt (pybind11)" ON)
if(COOPT_BUILD_PYTHON)
  set(Python3_EXECUTABLE ${COOPT_PYTHON})
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG)
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(WARNING "coopt: no pybind11 or no Python headers: the Python package is not built "
                    "(bash .ci/install-deps installs them)")
    set(COOPT_BUILD_PYTHON OFF)
  endif()
endif()
set(COOPT_BUILD_PYTHON ${COOPT_BUILD_PYTHON} PARENT_SCOPE)
