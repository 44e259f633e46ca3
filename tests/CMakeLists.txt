find_package(doctest REQUIRED)

# Unit and integration tests of the core, the C API and the host tools.
add_executable(dpc_tests
  test_main.cpp
  test_heli_model.cpp
  test_ring_buffer.cpp
  test_disturbance_observer.cpp
  test_disturbance_predictor.cpp
  test_controller_step.cpp
  test_golden.cpp
  test_c_api.cpp
  test_sim.cpp
  test_scenario.cpp
  test_reference_model.cpp
  test_correction_filter.cpp
  c_api_from_c.c)
target_include_directories(dpc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dpc_tests PRIVATE dpc::dpc dpc::core dpc_simlib doctest::doctest)
dpc_set_warnings(dpc_tests)
add_test(NAME unit COMMAND dpc_tests)

# The heap ban, as its own executable: the Eigen check macros must match in every unit,
# so the C API source is compiled in here with them.
add_executable(dpc_no_malloc_tests test_no_malloc.cpp ${PROJECT_SOURCE_DIR}/core/src/dpc.cpp)
target_include_directories(dpc_no_malloc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(dpc_no_malloc_tests PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/no_malloc_guard.hpp)
target_link_libraries(dpc_no_malloc_tests PRIVATE dpc::core dpc::plant doctest::doctest)
add_test(NAME no_malloc COMMAND dpc_no_malloc_tests)

# The command line contract of dpc_sim.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.cmake)

# The opaque storage size formula holds at the edges of the build options (1..65535, 0..16).
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _eigen_includes 0 _eigen_include)
add_test(NAME storage_formula_extremes
         COMMAND "${CMAKE_COMMAND}" "-DCXX=${CMAKE_CXX_COMPILER}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "-DEIGEN=${_eigen_include}" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/storage_formula"
                 "-DCASES=1:0|1:16|3:7|64:4|65535:16"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/storage/check_storage_formula.cmake")
set_tests_properties(storage_formula_extremes PROPERTIES TIMEOUT 600)

# The design engine: gains, the closed-loop analysis against simulation, margins, search.
add_executable(dpc_design_tests
  test_main.cpp
  test_design_closed_loop.cpp
  test_design_gains.cpp
  test_design_margins.cpp
  test_design_search.cpp
  test_design_robust.cpp)
target_include_directories(dpc_design_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dpc_design_tests PRIVATE dpc_designlib doctest::doctest)
dpc_set_warnings(dpc_design_tests)
add_test(NAME design COMMAND dpc_design_tests)
