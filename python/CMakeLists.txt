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
    set(_twin_links "")
    foreach(_link IN LISTS _links)
      if(TARGET "${_link}")
        get_target_property(_aliased "${_link}" ALIASED_TARGET)
        if(_aliased)
          set(_link "${_aliased}")
        endif()
        if(TARGET "${_link}_pic")
          set(_link "${_link}_pic")
        endif()
      endif()
      list(APPEND _twin_links "${_link}")
    endforeach()
    target_link_libraries(${twin} PUBLIC ${_twin_links})
  endif()
  get_target_property(_public_includes ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(_public_includes)
    target_include_directories(${twin} INTERFACE ${_public_includes})
  endif()
endfunction()

# Imported targets are seen only where they were found: the study library and the design
# engine link these.
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)

# Each after what it links: <target>_pic links the twins of its libraries.
foreach(_library dpc dpc_designlib dpc_study dpc_sim_cli dpc_design_tool dpc_campaign_lib)
  dpc_pic_twin(${_library} ${_library}_pic)
endforeach()

# NO_EXTRAS: no link-time optimization, so the module links the twins' code as compiled.
pybind11_add_module(_dpc MODULE NO_EXTRAS src/module.cpp src/float_input.cpp src/errors.cpp src/config.cpp src/controller.cpp
                                src/study.cpp src/design.cpp
                                src/campaign.cpp)
target_link_libraries(_dpc PRIVATE dpc_pic dpc_sim_cli_pic dpc_study_pic dpc_design_tool_pic dpc_designlib_pic
                                   dpc_campaign_lib_pic Python::NumPy)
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
