# Host side: the study library (runs, reports, study files), dpc_sim, the benchmarks.
# The simulation module itself (sim/) is the header-only dpc::sim of the top level.
find_package(nlohmann_json 3.11 REQUIRED)

# Runs a Study, writes its results, reads and writes study files (used by dpc_sim, the
# benchmarks and the tests).
# Debian's interpreter carries python3-matplotlib; another python3 earlier on PATH may not.
find_program(DPC_PYTHON_EXECUTABLE NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DPC_PYTHON_EXECUTABLE)
  find_program(DPC_PYTHON_EXECUTABLE NAMES python3 REQUIRED)
endif()

add_library(dpc_study STATIC study/simulation.cpp study/report.cpp study/study_file.cpp study/csv_table.cpp
                             study/plot_script.cpp study/design_schedule.cpp)
target_include_directories(dpc_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/study)
# dpc_designlib places a scheduled design's observer gain from its eigenvalues.
target_link_libraries(dpc_study PUBLIC dpc::sim dpc::dpc PRIVATE nlohmann_json::nlohmann_json dpc_designlib)
target_compile_definitions(dpc_study PRIVATE DPC_PYTHON="${DPC_PYTHON_EXECUTABLE}")
dpc_set_warnings(dpc_study)
dpc_host_tool(dpc_study)

# dpc_sim's command line, a library of its own so that the tests parse with it too.
add_library(dpc_sim_cli STATIC dpc_sim/cli.cpp dpc_sim/rejection.cpp)
target_include_directories(dpc_sim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/dpc_sim)
target_link_libraries(dpc_sim_cli PUBLIC dpc_study)
dpc_set_warnings(dpc_sim_cli)
dpc_host_tool(dpc_sim_cli)

add_executable(dpc_sim dpc_sim/dpc_sim.cpp)
target_link_libraries(dpc_sim PRIVATE dpc_sim_cli)
target_compile_definitions(dpc_sim PRIVATE DPC_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot/plot_paper.py")
dpc_set_warnings(dpc_sim)

# The quick start's main job: the paper study with figures into out/paper/.
add_custom_target(paper
  COMMAND dpc_sim --compare --out "${CMAKE_SOURCE_DIR}/out/paper"
  DEPENDS dpc_sim
  COMMENT "Paper Sec. IV study: five controllers, comparison table and figures in out/paper/"
  USES_TERMINAL)

# Host benchmarks (figures, not tests): sim_host/bench/run_bench.sh drives them.
add_executable(dpc_bench bench/dpc_bench.cpp)
target_link_libraries(dpc_bench PRIVATE dpc_study)
target_include_directories(dpc_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench)
dpc_set_warnings(dpc_bench)

# What a design switch costs against a step and an init (docs/switching.md's table).
add_executable(dpc_switch_cost switch_cost/dpc_switch_cost.cpp)
target_link_libraries(dpc_switch_cost PRIVATE dpc_study)
dpc_set_warnings(dpc_switch_cost)

# The host tools' one thread pool (parallel/parallel.hpp).
find_package(Threads REQUIRED)
add_library(dpc_parallel INTERFACE)
target_include_directories(dpc_parallel INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/parallel)
target_link_libraries(dpc_parallel INTERFACE Threads::Threads)

# The Monte Carlo campaign (dpc_campaign): perturbed plants, every controller, shards.
add_library(dpc_campaign_lib STATIC campaign/campaign.cpp campaign/shard_merge.cpp)
target_include_directories(dpc_campaign_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/campaign)
target_link_libraries(dpc_campaign_lib PUBLIC dpc_study dpc_parallel PRIVATE nlohmann_json::nlohmann_json)
dpc_set_warnings(dpc_campaign_lib)
dpc_host_tool(dpc_campaign_lib)
add_executable(dpc_campaign campaign/dpc_campaign.cpp)
target_link_libraries(dpc_campaign PRIVATE dpc_campaign_lib)
target_compile_definitions(dpc_campaign PRIVATE DPC_CAMPAIGN_PLOT="${CMAKE_CURRENT_SOURCE_DIR}/plot/plot_campaign.py")
dpc_set_warnings(dpc_campaign)

# The design engine: gains, exact margins, robust search (sim_host/design/).
add_subdirectory(design)
