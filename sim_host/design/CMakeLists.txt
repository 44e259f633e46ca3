# The design engine (host only): LQR and observer gains, the exact closed-loop margins of a
# design against a mismatched plant, and the robust design search. Dynamic Eigen allowed.
add_library(dpc_designlib STATIC
  riccati.cpp
  observer_design.cpp
  spectral_radius.cpp
  closed_loop.cpp)
target_include_directories(dpc_designlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dpc_designlib PUBLIC dpc::core dpc::plant)
dpc_set_warnings(dpc_designlib)
