# The design engine (host only): LQR and observer gains, the exact closed-loop margins of a
# design against a mismatched plant, and the robust design search. Dynamic Eigen allowed.
add_library(dpc_designlib STATIC
  riccati.cpp
  observer_design.cpp
  spectral_radius.cpp
  closed_loop.cpp
  margins.cpp
  tracking.cpp
  robust_search.cpp)
target_include_directories(dpc_designlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dpc_designlib PUBLIC dpc::core dpc::sim)
dpc_set_warnings(dpc_designlib)
find_package(Threads REQUIRED)
target_link_libraries(dpc_designlib PUBLIC Threads::Threads)

# Figures of the engine (benchmarks print, tests do not time): margins of the paper design,
# the cost of one spectral radius and of a margin report, and the robust search.
add_executable(dpc_design_bench design_bench.cpp)
target_link_libraries(dpc_design_bench PRIVATE dpc_designlib)
dpc_set_warnings(dpc_design_bench)
