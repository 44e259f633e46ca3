# board_mps2: startup, vector table, fault report, stack painting and the libc exit stubs
# for QEMU's mps2 boards, and the link rules every image on them needs.
#
# An OBJECT library, not a static one: the vector table and the reset handler are
# referenced by nothing, so an archive member holding them would never be linked.
set(MPS2_STACK_SIZE 16384 CACHE STRING "Main stack size of mps2 images in bytes (multiple of 8)")
set(MPS2_LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld")

add_library(board_mps2 OBJECT vectors.c reset.c fault.c stack.c memory_map.c libc_stubs.c)
add_library(board::mps2 ALIAS board_mps2)
target_include_directories(board_mps2 PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(board_mps2 PUBLIC hal_mps2)
# Keep the .data/.bss and painting loops loops: startup must not call memcpy/memset.
target_compile_options(board_mps2 PRIVATE -fno-tree-loop-distribute-patterns)
dpc_set_warnings(board_mps2)

target_link_options(board_mps2 INTERFACE
  "LINKER:-T,${MPS2_LINKER_SCRIPT}"
  "LINKER:--defsym=__stack_size=${MPS2_STACK_SIZE}")

# The heap ban, linked into every image but the benchmark's dynamic-Eigen baseline: with
# no __wrap_* defined anywhere, any malloc/free/calloc/realloc call (Eigen dynamic sizes,
# operator new, newlib internals) fails the link. _malloc_r and friends are not caught
# here; the nm check of every image is.
add_library(mps2_heap_ban INTERFACE)
target_link_options(mps2_heap_ban INTERFACE "LINKER:--wrap=malloc,--wrap=free,--wrap=calloc,--wrap=realloc")

# A heap for benchmark baselines only: _sbrk over a static arena.
add_library(mps2_bench_heap OBJECT bench_heap.c)
target_link_libraries(mps2_bench_heap PRIVATE hal_api)
dpc_set_warnings(mps2_bench_heap)
set_property(TARGET board_mps2 APPEND PROPERTY INTERFACE_LINK_DEPENDS "${MPS2_LINKER_SCRIPT}")
