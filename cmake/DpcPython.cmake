# The Python package's prerequisites (python/): an interpreter with numpy and its headers,
# and pybind11. DPC_PYTHON is on when they are found.
#
# Which Python: -DPython_EXECUTABLE=/path/to/python3 when given, otherwise the interpreter
# the host tools already use (DPC_PYTHON_EXECUTABLE: Debian's /usr/bin/python3 first, then
# python3 on PATH), never merely the first python3 on PATH: a pyenv or venv one earlier on
# PATH is another version, without python3-numpy, and a module built for it would not import
# into /usr/bin/python3.
if(NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE "${DPC_PYTHON_EXECUTABLE}" CACHE FILEPATH "The Python the dpc package is built for")
endif()
find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module NumPy)
set(_dpc_python_found OFF)
if(Python_FOUND AND Python_NumPy_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(pybind11_FOUND)
    set(_dpc_python_found ON)
  endif()
endif()
option(DPC_PYTHON "Build the dpc Python package (python/; needs pybind11-dev, python3-dev, python3-numpy)"
       ${_dpc_python_found})
if(DPC_PYTHON AND NOT _dpc_python_found)
  message(FATAL_ERROR "DPC_PYTHON is ON but ${Python_EXECUTABLE} lacks what it needs: "
                      "Python found '${Python_FOUND}', numpy '${Python_NumPy_FOUND}', pybind11 '${pybind11_FOUND}' "
                      "(toolchains/install-deps.sh installs them)")
endif()
