cmake_minimum_required(VERSION 3.20)
project(dpc VERSION 0.1.0 DESCRIPTION "Delay-compensating predictive attitude control" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

set(DPC_MAX_DELAY 64 CACHE STRING "Delay capacity of libdpc in samples (1..65535)")
set(DPC_MAX_ORDER 4 CACHE STRING "Highest disturbance-predictor order of libdpc")
set(DPC_HORIZON constant-time CACHE STRING "Delay-horizon sum of libdpc: constant-time (O(1) in h, no table) or direct (A^i B table)")
set_property(CACHE DPC_HORIZON PROPERTY STRINGS constant-time direct)
option(DPC_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(DPC_BUILD_TESTS "Build the host tests (needs doctest)" ON)
option(DPC_COVERAGE "Coverage build of core/ (the coverage preset sets it with its flags)" OFF)

if(NOT DPC_MAX_DELAY MATCHES "^[0-9]+$" OR DPC_MAX_DELAY LESS 1 OR DPC_MAX_DELAY GREATER 65535)
  message(FATAL_ERROR "DPC_MAX_DELAY must be an integer in 1..65535, got '${DPC_MAX_DELAY}'")
endif()
if(NOT DPC_MAX_ORDER MATCHES "^[0-9]+$" OR DPC_MAX_ORDER GREATER 16)
  message(FATAL_ERROR "DPC_MAX_ORDER must be an integer in 0..16, got '${DPC_MAX_ORDER}'")
endif()

if(DPC_HORIZON STREQUAL "direct")
  set(DPC_HORIZON_DIRECT 1)
elseif(DPC_HORIZON STREQUAL "constant-time")
  set(DPC_HORIZON_DIRECT 0)
else()
  message(FATAL_ERROR "DPC_HORIZON must be constant-time or direct, got '${DPC_HORIZON}'")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(DpcWarnings)
include(DpcHostTool)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(core)

# The simulation module (sim_host/sim: studies, signals, plants): header-only,
# scalar-templated and heap-free, so that the host tools and the target images build the
# same sources. Included as "sim/...".
add_library(dpc_sim_module INTERFACE)
add_library(dpc::sim ALIAS dpc_sim_module)
target_include_directories(dpc_sim_module INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/sim_host)
target_link_libraries(dpc_sim_module INTERFACE dpc::core)

enable_testing()
add_subdirectory(hal)       # the loop's boundary: host stub or mps2 board, plus the simulated airframe
add_subdirectory(firmware)  # the flight-control loop; on the target also the images and their tests
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(sim_host)
  include(DpcPython)
  if(DPC_PYTHON)
    add_subdirectory(python)  # the dpc Python package over libdpc and the study library
  endif()
  if(DPC_BUILD_TESTS)
    add_subdirectory(tests)
  endif()
endif()

# A downstream project finds the installed package (host, and the cross toolchain).
include(tests/consumer/consumer_test.cmake)
