# Host side: plants, the paper scenario, and the dpc_sim study tool.

# The simulation library behind dpc_sim (also used by the tests).
add_library(dpc_simlib STATIC src/simulation.cpp src/report.cpp src/cli.cpp)
target_include_directories(dpc_simlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dpc_simlib PUBLIC dpc::plant dpc::dpc)
dpc_set_warnings(dpc_simlib)

# Debian's interpreter carries python3-matplotlib; another python3 earlier on PATH may not.
find_program(DPC_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DPC_PYTHON_EXECUTABLE)
  find_program(DPC_PYTHON_EXECUTABLE NAMES python3 REQUIRED)
endif()

add_executable(dpc_sim src/dpc_sim.cpp)
target_link_libraries(dpc_sim PRIVATE dpc_simlib)
target_compile_definitions(dpc_sim PRIVATE
  DPC_PYTHON="${DPC_PYTHON_EXECUTABLE}"
  DPC_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot/plot_paper.py")
dpc_set_warnings(dpc_sim)

# The quick start's main job: the paper study with figures into out/paper/.
add_custom_target(paper
  COMMAND dpc_sim --compare --out "${CMAKE_SOURCE_DIR}/out/paper"
  DEPENDS dpc_sim
  COMMENT "Paper Sec. IV study: five controllers, comparison table and figures in out/paper/"
  USES_TERMINAL)

# Host benchmarks (figures, not tests): sim_host/bench/run_bench.sh drives them.
add_executable(dpc_bench bench/dpc_bench.cpp)
target_link_libraries(dpc_bench PRIVATE dpc_simlib)
target_include_directories(dpc_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench)
dpc_set_warnings(dpc_bench)

# The design engine: gains, exact margins, robust search (sim_host/design/).
add_subdirectory(design)
