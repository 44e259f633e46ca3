# The HAL: hal/include/hal/hal.h is the only boundary the flight loop sees; each board
# provides its half of it in a subdirectory.
add_library(hal_api INTERFACE)
add_library(hal::api ALIAS hal_api)
target_include_directories(hal_api INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")

if(DPC_BOARD MATCHES "^mps2-")
  add_subdirectory(mps2)
endif()
