# cmake -DNM=<arm-none-eabi-nm> -DELF=<image> -P check_no_heap.cmake
# Fails if the image contains (defines or references) any heap entry point: the C
# allocator, newlib's reentrant _r variants and _sbrk, or C++ operator new/delete.
# --wrap=malloc at link time misses _malloc_r (librdimon, newlib internals) and a
# replaced operator new; this catches them from the symbol table itself.
execute_process(COMMAND "${NM}" "${ELF}" RESULT_VARIABLE rc OUTPUT_VARIABLE symbols ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${ELF}: ${err}")
endif()

# Itanium mangling: _Znwj/_Znaj = new/new[] (size_t = unsigned int), _ZdlPv/_ZdaPv =
# delete/delete[], with any suffix (sized, aligned, nothrow variants). The placement
# forms only construct in given storage; at -O0 they are emitted as weak functions.
set(allowed "^(_ZnwjPv|_ZnajPv|_ZdlPvS_|_ZdaPvS_)$")
set(forbidden "^(__wrap_)?(malloc|free|calloc|realloc|memalign|aligned_alloc|posix_memalign|valloc|pvalloc)$"
              "^_(malloc|free|calloc|realloc|memalign)_r$"
              "^_?_sbrk(_r)?$"
              "^__malloc_.*"
              "^_Zn[wa].*"
              "^_Zd[la].*")
string(REPLACE "\n" ";" lines "${symbols}")
set(found "")
foreach(line IN LISTS lines)
  # "<addr> <type> <name>" or, for undefined symbols, "<spaces> U <name>"
  if(line MATCHES "^[0-9a-fA-F ]* ([A-Za-z]) ([^ ]+)$")
    set(name "${CMAKE_MATCH_2}")
    if(name MATCHES "${allowed}")
      continue()
    endif()
    foreach(re IN LISTS forbidden)
      if(name MATCHES "${re}")
        list(APPEND found "${line}")
      endif()
    endforeach()
  endif()
endforeach()

if(found)
  list(JOIN found "\n  " found)
  message(FATAL_ERROR "heap symbols in ${ELF}:\n  ${found}")
endif()
message("no heap symbols in ${ELF}")
