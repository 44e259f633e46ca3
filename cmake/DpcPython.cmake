# The Python package's prerequisites (python/): an interpreter with numpy and its headers,
# and pybind11. DPC_PYTHON is on when they are found, except in an instrumented build
# (coverage, sanitizers): their flags reach the module's objects but not its link, and the
# module would not import.
#
# Which Python: -DPython_EXECUTABLE=/path/to/python3 when given, otherwise the interpreter
# the host tools already use (DPC_PYTHON_EXECUTABLE: Debian's /usr/bin/python3 first, then
# python3 on PATH), never merely the first python3 on PATH: a pyenv or venv one earlier on
# PATH is another version, without python3-numpy, and a module built for it would not import
# into /usr/bin/python3. -DPython3_EXECUTABLE is taken as -DPython_EXECUTABLE.
if(NOT Python_EXECUTABLE AND Python3_EXECUTABLE)
  set(Python_EXECUTABLE "${Python3_EXECUTABLE}" CACHE FILEPATH "The Python the dpc package is built for")
elseif(NOT Python_EXECUTABLE)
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
set(_dpc_python_default ${_dpc_python_found})
if(DPC_COVERAGE OR CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(_dpc_python_default OFF)
endif()
option(DPC_PYTHON "Build the dpc Python package (python/; needs pybind11-dev, python3-dev, python3-numpy)"
       ${_dpc_python_default})
if(DPC_PYTHON AND NOT _dpc_python_found)
  message(FATAL_ERROR "DPC_PYTHON is ON but ${Python_EXECUTABLE} lacks what it needs: "
                      "Python found '${Python_FOUND}', numpy '${Python_NumPy_FOUND}', pybind11 '${pybind11_FOUND}' "
                      "(toolchains/install-deps.sh installs them)")
endif()
