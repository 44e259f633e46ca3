# ctest: install this build, then build (and on the host run) a separate project that
# finds it with find_package(dpc).
set(_run ON)
set(_toolchain "")
# The consumer compiles and links like the library it uses (e.g. with the sanitizers).
set(_flags "${CMAKE_C_FLAGS}|${CMAKE_EXE_LINKER_FLAGS}")
if(CMAKE_CROSSCOMPILING)
  set(_run OFF)
  set(_toolchain "${CMAKE_TOOLCHAIN_FILE}")
  set(_flags "|")  # the toolchain file brings its own
endif()
add_test(NAME install_and_consume
         COMMAND "${CMAKE_COMMAND}" "-DBUILD=${CMAKE_BINARY_DIR}" "-DPREFIX=${CMAKE_BINARY_DIR}/consumer_prefix"
                 "-DSOURCE=${CMAKE_CURRENT_LIST_DIR}" "-DWORK=${CMAKE_BINARY_DIR}/consumer_build"
                 "-DTOOLCHAIN=${_toolchain}" "-DRUN=${_run}" "-DFLAGS=${_flags}" -P "${CMAKE_CURRENT_LIST_DIR}/check_consumer.cmake")
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 300)
