# A firmware project that uses an installed dpc: find_package(dpc), link dpc::dpc.
# Host: an executable that runs the paper configuration. Cortex-M (CMAKE_CROSSCOMPILING):
# a bare-metal ELF linked against libdpc.a with the toolchain's default script, to prove
# the package and the library link for the target.
cmake_minimum_required(VERSION 3.20)
project(dpc_consumer LANGUAGES C CXX)

find_package(dpc REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE dpc::dpc)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
if(CMAKE_CROSSCOMPILING)
  # No startup code of ours here: the entry is consumer_entry; nosys stubs the syscalls.
  target_compile_definitions(consumer PRIVATE CONSUMER_BARE_METAL)
  target_link_options(consumer PRIVATE -nostartfiles -Wl,-e,consumer_entry -Wl,--gc-sections)
endif()
