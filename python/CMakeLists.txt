# The dpc Python package: the compiled module _dpc (pybind11) over libdpc (the float C API)
# and the study library, and the pure-Python package dpc around it. The build folder's
# python/ is importable as is (PYTHONPATH=build/python); cmake --install puts dpc/ into
# <prefix>/${DPC_PYTHON_INSTALL_DIR}.

# A Python module is a shared object, so what it links must be position independent. The
# libraries themselves stay as they are (their code and its benchmarks untouched): the
# module links twins compiled from the same sources with the same flags, plus -fPIC.
function(dpc_pic_twin target twin)
  get_target_property(_dir ${target} SOURCE_DIR)
  get_target_property(_sources ${target} SOURCES)
  set(_abs "")
  foreach(_s IN LISTS _sources)
    if(IS_ABSOLUTE "${_s}")
      list(APPEND _abs "${_s}")
    else()
      list(APPEND _abs "${_dir}/${_s}")
    endif()
  endforeach()
  add_library(${twin} STATIC ${_abs})
  set_target_properties(${twin} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(_property INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS COMPILE_FEATURES)
    get_target_property(_value ${target} ${_property})
    if(_value)
      set_property(TARGET ${twin} PROPERTY ${_property} "${_value}")
    endif()
  endforeach()
  get_target_property(_links ${target} LINK_LIBRARIES)
  if(_links)
    # The twins link each other, never the non-PIC originals.
    list(TRANSFORM _links REPLACE "^(dpc::dpc|dpc)$" "dpc_py_dpc")
    list(TRANSFORM _links REPLACE "^dpc_study$" "dpc_py_study")
    target_link_libraries(${twin} PUBLIC ${_links})
  endif()
  get_target_property(_public_includes ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(_public_includes)
    target_include_directories(${twin} INTERFACE ${_public_includes})
  endif()
endfunction()

# Imported targets are seen only where they were found: the study library links this one.
find_package(nlohmann_json 3.11 REQUIRED)

dpc_pic_twin(dpc dpc_py_dpc)
dpc_pic_twin(dpc_study dpc_py_study)
dpc_pic_twin(dpc_sim_cli dpc_py_sim_cli)

# NO_EXTRAS: no link-time optimization, so the module links the twins' code as compiled.
pybind11_add_module(_dpc MODULE NO_EXTRAS src/module.cpp src/float_input.cpp src/errors.cpp src/config.cpp src/controller.cpp
                                src/study.cpp)
target_link_libraries(_dpc PRIVATE dpc_py_dpc dpc_py_sim_cli dpc_py_study Python::NumPy)
dpc_set_warnings(_dpc)
set(DPC_PYTHON_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/dpc")
set_target_properties(_dpc PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${DPC_PYTHON_PACKAGE_DIR}")

# The pure-Python part next to the module, so that PYTHONPATH=build/python imports dpc.
file(GLOB _dpc_py_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/dpc/*.py")
set(_dpc_py_copies "")
foreach(_py IN LISTS _dpc_py_sources)
  get_filename_component(_name "${_py}" NAME)
  add_custom_command(OUTPUT "${DPC_PYTHON_PACKAGE_DIR}/${_name}"
                     COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${_py}" "${DPC_PYTHON_PACKAGE_DIR}/${_name}"
                     DEPENDS "${_py}")
  list(APPEND _dpc_py_copies "${DPC_PYTHON_PACKAGE_DIR}/${_name}")
endforeach()
add_custom_target(dpc_python ALL DEPENDS _dpc ${_dpc_py_copies})

# Installed as Debian installs its own packages for /usr/bin/python3: lib/python3/dist-packages
# (on PYTHONPATH for another prefix: PYTHONPATH=<prefix>/lib/python3/dist-packages).
set(DPC_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the dpc package, relative to the prefix")
install(TARGETS _dpc LIBRARY DESTINATION "${DPC_PYTHON_INSTALL_DIR}/dpc")
install(FILES ${_dpc_py_sources} DESTINATION "${DPC_PYTHON_INSTALL_DIR}/dpc")
