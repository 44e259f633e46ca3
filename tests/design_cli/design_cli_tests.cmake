# dpc_design as a user runs it: the shipped designs' outputs (report keys, the header in C99
# accepted by dpc_init, the study file in dpc_sim) and the exit statuses of bad input.
set(DPC_DESIGNS ${PROJECT_SOURCE_DIR}/sim_host/design/designs)
set(_dpc_includes "${PROJECT_SOURCE_DIR}/core/include|${PROJECT_BINARY_DIR}/core/generated")

# dpc_design_outputs_test(name design paper [EXTRA_ARGS a|b] [REQUIRED dlo|dhi|mlo|mhi|glo|ghi])
function(dpc_design_outputs_test name design paper)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "EXTRA_ARGS;REQUIRED" "")
  add_test(NAME design_outputs_${name}
    COMMAND ${CMAKE_COMMAND} -DDESIGN_EXE=$<TARGET_FILE:dpc_design> -DSIM_EXE=$<TARGET_FILE:dpc_sim>
            -DDESIGN=${design} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/design_outputs/${name}
            -DCC=${CMAKE_C_COMPILER} -DCXX=${CMAKE_CXX_COMPILER} -DLIBDPC=$<TARGET_FILE:dpc>
            "-DINCLUDES=${_dpc_includes}" -DCHECK_C=${CMAKE_CURRENT_LIST_DIR}/header_accepted.c -DPAPER=${paper}
            "-DEXTRA_ARGS=${arg_EXTRA_ARGS}" "-DREQUIRED=${arg_REQUIRED}"
            "-DCFLAGS=${CMAKE_C_FLAGS}" "-DLDFLAGS=${CMAKE_EXE_LINKER_FLAGS}"
            -P ${CMAKE_CURRENT_LIST_DIR}/check_design_outputs.cmake)
  set_tests_properties(design_outputs_${name} PROPERTIES TIMEOUT 600)
endfunction()
dpc_design_outputs_test(paper ${DPC_DESIGNS}/paper.json ON)
dpc_design_outputs_test(lqr ${DPC_DESIGNS}/lqr.json OFF)
# The shipped robust design is stable over delay h-2..h+2, mass 8..15 kg and input gain 0.5..2
# by the report's exact margins.
dpc_design_outputs_test(robust ${DPC_DESIGNS}/robust.json OFF REQUIRED "-2|2|8|15|0.5|2")
# So does the recommended design, by its own requirements.
dpc_design_outputs_test(recommended ${DPC_DESIGNS}/recommended.json OFF REQUIRED "-2|2|8|15|0.5|1.7")
# --robust end to end, on a small search whose requirement the search's seed design meets.
dpc_design_outputs_test(robust_search_quick ${CMAKE_CURRENT_LIST_DIR}/robust_quick.json OFF EXTRA_ARGS "--robust"
                        REQUIRED "-2|2|8|15|0.5|1.5")

function(dpc_design_cli_test name expected_rc)
  add_test(NAME design_cli_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED_RC=${expected_rc} -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/design_cli/${name}
            "-DARGS=${ARGN}" -DEXE=$<TARGET_FILE:dpc_design> -P ${DPC_CLI_CHECK})
endfunction()
dpc_design_cli_test(help 0 --help)
dpc_design_cli_test(no_design_file 2 --robust)
set_tests_properties(design_cli_no_design_file PROPERTIES ENVIRONMENT "EXPECT_STDERR=expected a design file")
dpc_design_cli_test(unknown_option 2 ${DPC_DESIGNS}/paper.json --frobnicate)
set_tests_properties(design_cli_unknown_option PROPERTIES ENVIRONMENT "EXPECT_STDERR=--frobnicate: unknown option")
dpc_design_cli_test(missing_file 3 ${CMAKE_CURRENT_LIST_DIR}/no_such_design.json)
set_tests_properties(design_cli_missing_file PROPERTIES ENVIRONMENT "EXPECT_STDERR=no_such_design.json: cannot read")
dpc_design_cli_test(unknown_key 3 ${CMAKE_CURRENT_LIST_DIR}/bad_unknown_key.json)
set_tests_properties(design_cli_unknown_key PROPERTIES
  ENVIRONMENT "EXPECT_STDERR=bad_unknown_key.json: design.required_margins.delay: unknown key")
dpc_design_cli_test(order_too_high 4 ${CMAKE_CURRENT_LIST_DIR}/bad_order.json)
set_tests_properties(design_cli_order_too_high PROPERTIES
  ENVIRONMENT "EXPECT_STDERR=bad_order.json: controller.predictor_order: ")
dpc_design_cli_test(plots_without_folder 2 ${DPC_DESIGNS}/paper.json --plots)
set_tests_properties(design_cli_plots_without_folder PROPERTIES ENVIRONMENT "EXPECT_STDERR=--plots: expected a folder after it")
dpc_design_cli_test(unwritable_plots 5 ${DPC_DESIGNS}/paper.json --plots /proc/no-such-folder)
set_tests_properties(design_cli_unwritable_plots PROPERTIES TIMEOUT 600
  ENVIRONMENT "EXPECT_STDERR=/proc/no-such-folder/loop_response.csv: cannot write")
dpc_design_cli_test(unwritable_report 5 ${DPC_DESIGNS}/paper.json --report /nonexistent-dir/report.json)
set_tests_properties(design_cli_unwritable_report PROPERTIES TIMEOUT 600
  ENVIRONMENT "EXPECT_STDERR=/nonexistent-dir/report.json: cannot write")
