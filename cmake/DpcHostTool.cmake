# Host tools (the study library, dpc_sim's command line, the campaign) report broken files
# and bad arguments by exception. The coverage build turns exceptions off for the code it
# measures (see tests/coverage.sh), so there these libraries keep them, and the coverage
# report reads only the unit tests' and the C API's objects.
function(dpc_host_tool target)
  if(DPC_COVERAGE)
    target_compile_options(${target} PRIVATE -fexceptions)
  endif()
endfunction()
