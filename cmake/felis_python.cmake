# The Python module (python/, docs/python.md): optional. Built against the system interpreter
# (/usr/bin/python3, whose python3-dev, pybind11-dev and python3-numpy Debian provides), not a
# python3 that comes first on PATH (pyenv, conda). Pass -DPython3_EXECUTABLE=... to choose another.
option(FELIS_REQUIRE_PYTHON "Fail the configuration when the Python module cannot be built" OFF)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  message(STATUS "felis: Python module with ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
  add_subdirectory(python)
elseif(FELIS_REQUIRE_PYTHON)
  message(FATAL_ERROR "felis: FELIS_REQUIRE_PYTHON is on but pybind11 or the Python 3 headers "
                      "were not found (scripts/setup.sh installs pybind11-dev python3-dev)")
else()
  message(STATUS "felis: pybind11 or the Python 3 headers not found: the Python module is not "
                 "built (scripts/setup.sh installs pybind11-dev python3-dev python3-numpy)")
endif()
