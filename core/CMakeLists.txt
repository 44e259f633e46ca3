# The product: the C++ core (header-only templates) and libdpc, its C API over float.
configure_file(include/dpc/dpc_build_config.h.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/dpc/dpc_build_config.h" @ONLY)

# dpc::core: the templates, for C++ users and the host tools (double-precision runs).
add_library(dpc_core INTERFACE)
add_library(dpc::core ALIAS dpc_core)
target_include_directories(dpc_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(dpc_core INTERFACE Eigen3::Eigen)
target_compile_features(dpc_core INTERFACE cxx_std_17)

# libdpc's sources: the real-time calls (dpc_step.cpp), compiled for speed, and the
# configuration calls (dpc.cpp), not real-time and most of the code, which a target build
# compiles for size (dpc_compile_configuration_for_size: call it in every directory that
# compiles these sources).
set(DPC_C_API_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/src/dpc_step.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/src/dpc.cpp")
set(DPC_C_API_SOURCES "${DPC_C_API_SOURCES}" PARENT_SCOPE)
function(dpc_compile_configuration_for_size)
  if(CMAKE_CROSSCOMPILING)
    set_source_files_properties("${PROJECT_SOURCE_DIR}/core/src/dpc.cpp" PROPERTIES COMPILE_OPTIONS "-Os")
  endif()
endfunction()
dpc_compile_configuration_for_size()

# dpc::dpc: libdpc.a, the firmware contract (C99 header dpc/dpc.h).
add_library(dpc STATIC ${DPC_C_API_SOURCES})
add_library(dpc::dpc ALIAS dpc)
target_include_directories(dpc PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(dpc PRIVATE $<BUILD_INTERFACE:dpc_core>)
dpc_set_warnings(dpc)
# The campaign test calls the C API from several threads: in the coverage build its
# counters must be atomic, or they tear and gcov reads negative counts. Only here: atomic
# counters in the tests' own long loops would cost minutes.
if(DPC_COVERAGE)
  target_compile_options(dpc PRIVATE -fprofile-update=atomic)
endif()

# Installation: cmake --install gives include/dpc/, lib/libdpc.a and a CMake package, so
# that a firmware project does find_package(dpc) and links dpc::dpc.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS dpc dpc_core EXPORT dpcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/dpc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/generated/dpc/dpc_build_config.h" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dpc)
install(EXPORT dpcTargets NAMESPACE dpc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dpc)
set_target_properties(dpc_core PROPERTIES EXPORT_NAME core)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/dpcConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/dpcConfig.cmake" INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dpc)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/dpcConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/dpcConfig.cmake" "${CMAKE_CURRENT_BINARY_DIR}/dpcConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dpc)

# The API reference of dpc.h (Doxygen): cmake --build build --target docs writes
# build/docs/html/index.html. Undocumented public items fail the target.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DPC_DOCS_OUTPUT "${PROJECT_BINARY_DIR}/docs")
  set(DPC_DOCS_GENERATED "${CMAKE_CURRENT_BINARY_DIR}/generated")
  set(DPC_DOCS_BUILD_CONFIG "${DPC_DOCS_GENERATED}/dpc/dpc_build_config.h")
  configure_file(docs/Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)
  add_custom_target(docs
    COMMAND "${DOXYGEN_EXECUTABLE}" "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
    COMMAND "${CMAKE_COMMAND}" -E echo "API reference: ${DPC_DOCS_OUTPUT}/html/index.html"
    DEPENDS include/dpc/dpc.h include/dpc/dpc_status.h docs/Doxyfile.in
    COMMENT "Doxygen: the C API reference of dpc.h"
    VERBATIM)
endif()
