# hal_mps2: the board half of hal.h on QEMU's mps2 boards (console, exit, cycle counter)
# plus raw semihosting and TIMER0, the control-loop tick. The simulated airframe (hal_init, hal_read_state, ...) is in
# hal/sim, the formatting helpers in hal/common.
option(HAL_MPS2_USE_DWT "hal_cycle_counter from DWT CYCCNT (silicon) instead of SysTick (QEMU -icount)" OFF)

add_library(hal_mps2 STATIC
  src/semihosting.c
  src/console.c
  src/cmsdk_timer.c
  src/cycle_counter_systick.c
  src/cycle_counter_dwt.c)
add_library(hal::mps2 ALIAS hal_mps2)
target_include_directories(hal_mps2 PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(hal_mps2 PUBLIC hal_api hal_fmt)
if(HAL_MPS2_USE_DWT)
  # PUBLIC: cycle_counter.h declares the SysTick-only functions only without it.
  target_compile_definitions(hal_mps2 PUBLIC HAL_MPS2_USE_DWT)
endif()
dpc_set_warnings(hal_mps2)

# The variant not selected still compiles in every build, so it cannot rot.
add_library(hal_mps2_counter_variant OBJECT
  $<IF:$<BOOL:${HAL_MPS2_USE_DWT}>,src/cycle_counter_systick.c,src/cycle_counter_dwt.c>)
target_include_directories(hal_mps2_counter_variant PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(hal_mps2_counter_variant PRIVATE hal_api)
if(NOT HAL_MPS2_USE_DWT)
  target_compile_definitions(hal_mps2_counter_variant PRIVATE HAL_MPS2_USE_DWT)
endif()
dpc_set_warnings(hal_mps2_counter_variant)
