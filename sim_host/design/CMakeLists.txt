# The design engine (host only): LQR and observer gains, the exact closed-loop margins of a
# design against a mismatched plant, and the robust design search. Dynamic Eigen allowed.
add_library(dpc_designlib STATIC
  riccati.cpp
  observer_design.cpp
  spectral_radius.cpp
  closed_loop.cpp
  frequency_response.cpp
  structured_singular_value.cpp
  input_margins.cpp
  damping.cpp
  step_response.cpp
  flying_qualities.cpp
  margins.cpp
  requirements.cpp
  tracking.cpp
  robust_search.cpp)
target_include_directories(dpc_designlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dpc_designlib PUBLIC dpc::core dpc::sim dpc_parallel)
dpc_set_warnings(dpc_designlib)

# Figures of the engine (benchmarks print, tests do not time): margins of the paper design,
# the cost of one spectral radius and of a margin report, and the robust search.
add_executable(dpc_design_bench design_bench.cpp)
target_link_libraries(dpc_design_bench PRIVATE dpc_designlib)
dpc_set_warnings(dpc_design_bench)

# dpc_design, the command (tool/): design files (a study file plus a "design" section),
# the gains they ask for, the text and JSON reports, the C header.
add_library(dpc_design_tool STATIC tool/design_file.cpp tool/design_build.cpp tool/design_report.cpp
                                   tool/qualities_report.cpp tool/config_header.cpp)
target_compile_definitions(dpc_design_tool PRIVATE
  DPC_QUALITIES_PLOT="${CMAKE_CURRENT_SOURCE_DIR}/plot_flying_qualities.py")
target_include_directories(dpc_design_tool PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tool)
target_link_libraries(dpc_design_tool PUBLIC dpc_designlib dpc_study dpc::dpc PRIVATE nlohmann_json::nlohmann_json)
dpc_set_warnings(dpc_design_tool)
add_executable(dpc_design tool/dpc_design.cpp)
target_link_libraries(dpc_design PRIVATE dpc_design_tool)
dpc_set_warnings(dpc_design)
