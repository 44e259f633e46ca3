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

# dpc::dpc: libdpc.a, the firmware contract (C99 header dpc/dpc.h).
add_library(dpc STATIC src/dpc.cpp)
add_library(dpc::dpc ALIAS dpc)
target_include_directories(dpc PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(dpc PRIVATE $<BUILD_INTERFACE:dpc_core>)
dpc_set_warnings(dpc)
