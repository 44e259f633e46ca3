# cmake -DEXE=<dpc_campaign> -DWORK=<dir> -DRUNS=<n> -P check_shards.cmake
# The short campaign of CI, run whole and as two shards on different thread counts, merged:
# the merge must give the whole run's files bit for bit (runs, tables and figure); an
# incomplete or overlapping shard set is refused (test_campaign_merge.cpp: every other way).
file(REMOVE_RECURSE "${WORK}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}\n${err}")
  endif()
  message("${out}")
endfunction()
run("${EXE}" --runs ${RUNS} --out "${WORK}/whole")
run("${EXE}" --runs ${RUNS} --shard 1/2 --threads 1 --out "${WORK}/shard1")
run("${EXE}" --runs ${RUNS} --shard 0/2 --threads 2 --out "${WORK}/shard0")
run("${EXE}" merge --out "${WORK}/merged" "${WORK}/shard1" "${WORK}/shard0")
foreach(f runs.csv campaign.md campaign.csv campaign.json campaign.png)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK}/whole/${f}" "${WORK}/merged/${f}" RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "merged ${f} differs from the whole campaign's")
  endif()
endforeach()
# a shard set with runs missing, or a run twice, is refused, naming the runs, the files and the lines
function(refused what expected)
  execute_process(COMMAND "${EXE}" merge --no-plots --out "${WORK}/refused" ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  string(FIND "${err}" "${expected}" at)
  if(NOT rc EQUAL 2 OR at EQUAL -1)
    message(FATAL_ERROR "${what} was not refused as expected: exit ${rc}, '${err}', expected '${expected}'")
  endif()
endfunction()
math(EXPR half "${RUNS} / 2")
math(EXPR before_half "${half} - 1")
refused("an incomplete shard set"
        "runs 0..${before_half} are in no shard (${WORK}/shard1/runs.csv:3 starts with run ${half})" "${WORK}/shard1")
refused("a shard given twice"
        "${WORK}/shard0/runs.csv:3: run 0 is also in ${WORK}/shard0/runs.csv:3 (the same shard given twice)"
        "${WORK}/shard0" "${WORK}/shard1" "${WORK}/shard0")
file(READ "${WORK}/whole/campaign.md" table)
message("${table}")
