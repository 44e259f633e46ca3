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
  test_study.cpp
  test_study_file.cpp
  test_nonlinear_plant.cpp
  test_rk4_plant.cpp
  test_servo_lag.cpp
  test_measurement_noise.cpp
  test_dropout.cpp
  test_correction_filter.cpp
  test_horizon_constant_time.cpp
  test_split_api.cpp
  test_mode_names.cpp
  test_design_switch.cpp
  test_bumpless.cpp
  test_design_schedule.cpp
  c_api_from_c.c)
target_include_directories(dpc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dpc_tests PRIVATE DPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dpc_tests PRIVATE dpc::dpc dpc::core dpc_sim_cli dpc_campaign_lib doctest::doctest)
dpc_set_warnings(dpc_tests)
add_test(NAME unit COMMAND dpc_tests)

# The campaign, whose runs go on several threads, as its own executable: in the coverage
# build its counters must be atomic, or two threads tear a counter and gcov reads negative
# counts (gcovr then refuses the report). A thread runs whichever copy of an inline function
# the linker kept, in one executable with the other tests often a test file's, so only an
# executable of its own keeps atomic counters, and their cost, to the code threads run.
add_executable(dpc_campaign_tests test_main.cpp test_campaign.cpp test_campaign_merge.cpp)
target_include_directories(dpc_campaign_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dpc_campaign_tests PRIVATE dpc::dpc dpc::core dpc_campaign_lib doctest::doctest)
dpc_set_warnings(dpc_campaign_tests)
if(DPC_COVERAGE)
  target_compile_options(dpc_campaign_tests PRIVATE -fprofile-update=atomic)
endif()
add_test(NAME unit_campaign COMMAND dpc_campaign_tests)

# The heap ban, as its own executable: the Eigen check macros must match in every unit,
# so the C API source is compiled in here with them.
add_executable(dpc_no_malloc_tests test_no_malloc.cpp ${DPC_C_API_SOURCES})
target_include_directories(dpc_no_malloc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(dpc_no_malloc_tests PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/no_malloc_guard.hpp)
target_link_libraries(dpc_no_malloc_tests PRIVATE dpc::core dpc::sim doctest::doctest)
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
set_tests_properties(storage_formula_extremes PROPERTIES TIMEOUT 600 LABELS build-only)

# The Monte Carlo campaign: the short CI campaign, whole and as two merged shards, equal bit for bit.
add_test(NAME campaign_shards_merge
         COMMAND "${CMAKE_COMMAND}" -DEXE=$<TARGET_FILE:dpc_campaign> -DRUNS=50
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/campaign -P ${CMAKE_CURRENT_SOURCE_DIR}/campaign/check_shards.cmake)
set_tests_properties(campaign_shards_merge PROPERTIES TIMEOUT 600)

# Long runs and determinism (10^7 steps): its own executable, a few seconds in Release.
# Labelled long: it repeats the unit tests' code paths 10^7 times. (The sanitizer preset
# runs the unit, heap-ban and command-line tests only: CMakePresets.json.)
# The timer-driven loop's deadline monitor (firmware/loop/fc_deadline.h), on synthetic times.
add_executable(fc_deadline_tests test_main.cpp test_deadline_monitor.cpp)
target_link_libraries(fc_deadline_tests PRIVATE fc_deadline hal::host doctest::doctest)
dpc_set_warnings(fc_deadline_tests)
add_test(NAME deadline_monitor COMMAND fc_deadline_tests)

add_executable(dpc_long_tests test_main.cpp test_long_run.cpp)
target_link_libraries(dpc_long_tests PRIVATE dpc_study doctest::doctest)
dpc_set_warnings(dpc_long_tests)
add_test(NAME long_run COMMAND dpc_long_tests)
set_tests_properties(long_run PROPERTIES TIMEOUT 900 LABELS long)

# The design engine: gains, the closed-loop analysis against simulation, margins, search.
add_executable(dpc_design_tests
  test_main.cpp
  test_design_closed_loop.cpp
  test_design_frequency_response.cpp
  test_design_input_margins.cpp
  test_design_flying_qualities.cpp
  test_design_gains.cpp
  test_design_margins.cpp
  test_design_search.cpp
  test_design_robust.cpp
  test_design_recommended.cpp
  test_design_file.cpp
  test_evaluation.cpp)
target_include_directories(dpc_design_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dpc_design_tests PRIVATE DPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    DPC_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(dpc_design_tests PRIVATE dpc_designlib dpc_design_tool dpc_campaign_lib doctest::doctest)
dpc_set_warnings(dpc_design_tests)
add_test(NAME design COMMAND dpc_design_tests)

# The dpc_design command: its outputs and its exit statuses.
include(${CMAKE_CURRENT_SOURCE_DIR}/design_cli/design_cli_tests.cmake)

# The benchmark gate's comparison rules on fabricated figures (no QEMU, a second).
add_test(NAME bench_gate
         COMMAND "${DPC_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/bench_gate/test_bench_gate.py" "${PROJECT_SOURCE_DIR}")

# The dpc Python package (python/): pytest in tests/python with the interpreter the module is
# built for, importing it from the build folder; then from an installed prefix.
if(DPC_PYTHON)
  add_test(NAME python
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/python")
  set_tests_properties(python PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DPC_SIM=$<TARGET_FILE:dpc_sim>;DPC_DESIGN=$<TARGET_FILE:dpc_design>;DPC_CAMPAIGN=$<TARGET_FILE:dpc_campaign>;MPLBACKEND=Agg")
  add_test(NAME python_install
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/python/install_and_import.sh" "${CMAKE_BINARY_DIR}"
                   "${CMAKE_BINARY_DIR}/python_prefix" "${Python_EXECUTABLE}")
  set_tests_properties(python_install PROPERTIES TIMEOUT 300)
endif()
