# The HAL: hal/include/hal/hal.h is the only boundary the flight loop sees; each board
# provides its half of it in a subdirectory.
add_library(hal_api INTERFACE)
add_library(hal::api ALIAS hal_api)
target_include_directories(hal_api INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")

# Heap-free text formatting for log lines (no printf on the target: it links the heap).
add_library(hal_fmt STATIC common/src/fmt.c)
add_library(hal::fmt ALIAS hal_fmt)
target_include_directories(hal_fmt PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/common/include")
dpc_set_warnings(hal_fmt)

# The simulated airframe (hal_read_state, hal_write_actuators, hal_wait_tick, ...): the
# plant of a study in float behind the HAL, the same code on host and target; set up by
# hal_sim_airframe_init() (hal/sim/include/hal_sim/airframe.hpp).
add_library(hal_airframe STATIC sim/airframe.cpp)
add_library(hal::airframe ALIAS hal_airframe)
target_include_directories(hal_airframe PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/sim/include")
target_link_libraries(hal_airframe PUBLIC hal_api dpc::sim PRIVATE dpc::dpc)
dpc_set_warnings(hal_airframe)

if(DPC_BOARD MATCHES "^mps2-")
  add_subdirectory(mps2)
elseif(NOT CMAKE_CROSSCOMPILING)
  # The host stub: stdout, the monotonic clock, exit().
  add_library(hal_host STATIC host/hal_host.cpp)
  add_library(hal::host ALIAS hal_host)
  target_link_libraries(hal_host PUBLIC hal_api)
  dpc_set_warnings(hal_host)
endif()
