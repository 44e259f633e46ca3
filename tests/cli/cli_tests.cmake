# dpc_sim as a user runs it: exit codes, one-line errors, and the files it writes.
set(DPC_CLI_CHECK ${CMAKE_CURRENT_LIST_DIR}/run_and_check.cmake)
set(DPC_CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/cli_out)

function(dpc_cli_test name expected_rc)
  add_test(NAME cli_${name}
    COMMAND ${CMAKE_COMMAND} -DEXPECTED_RC=${expected_rc} -DOUT_DIR=${DPC_CLI_OUT}/${name}
            "-DARGS=${ARGN}" -DEXE=$<TARGET_FILE:dpc_sim> -P ${DPC_CLI_CHECK})
endfunction()

dpc_cli_test(unknown_flag 2 --frobnicate --out @OUT@)
set_tests_properties(cli_unknown_flag PROPERTIES ENVIRONMENT "EXPECT_STDERR=unknown argument '--frobnicate'")
dpc_cli_test(bad_controller 2 --controller pid --out @OUT@)
set_tests_properties(cli_bad_controller PROPERTIES
  ENVIRONMENT "EXPECT_STDERR=--controller needs one of proposed, dob-hold, corrected, classic, none, got 'pid'")
# The modes, one per line (each . a newline), for the scripts (robustness_study.py, fingerprint.sh).
dpc_cli_test(list_modes 0 --list-modes)
set_tests_properties(cli_list_modes PROPERTIES ENVIRONMENT "EXPECT_STDOUT=^proposed.dob-hold.corrected.classic.none.$")
dpc_cli_test(bad_steps 2 --steps -5 --out @OUT@)
set_tests_properties(cli_bad_steps PROPERTIES ENVIRONMENT "EXPECT_STDERR=--steps needs an integer in 1\\.\\.1000000, got '-5'")
dpc_cli_test(missing_out 2 --steps 10)
set_tests_properties(cli_missing_out PROPERTIES ENVIRONMENT "EXPECT_STDERR=--out DIR is required")
dpc_cli_test(order_rejected_by_controller 2 --order 9 --out @OUT@)
set_tests_properties(cli_order_rejected_by_controller PROPERTIES ENVIRONMENT
  "EXPECT_STDERR=controller configuration is rejected: predictor order r .*\\(controller\\.predictor_order = 9, h = 30\\)")
dpc_cli_test(help 0 --help)
dpc_cli_test(single_run 0 --steps 200 --out @OUT@)
dpc_cli_test(double_continuous_feedforward 0 --steps 200 --precision double --plant continuous --feedforward --out @OUT@)
dpc_cli_test(compare_without_plots 0 --compare --steps 300 --no-plots --out @OUT@)
# |-separated: ctest would split a ;-list into separate environment entries.
set_tests_properties(cli_single_run PROPERTIES ENVIRONMENT "EXPECT_FILES=trajectory.csv|summary.json|prediction.csv")
set_tests_properties(cli_compare_without_plots PROPERTIES
  ENVIRONMENT "EXPECT_FILES=comparison.md|comparison.csv|proposed/trajectory.csv|none/summary.json|classic/prediction.csv")
# Study files: a shipped scenario runs; a broken file is exit 2 with one line naming the key.
set(DPC_SCENARIOS ${PROJECT_SOURCE_DIR}/sim_host/scenarios)
dpc_cli_test(config_step_sequence 0 --config ${DPC_SCENARIOS}/step_sequence.json --steps 300 --out @OUT@)
set_tests_properties(cli_config_step_sequence PROPERTIES ENVIRONMENT "EXPECT_FILES=trajectory.csv|study.json")
dpc_cli_test(config_missing 2 --config ${CMAKE_CURRENT_LIST_DIR}/no_such_study.json --out @OUT@)
set_tests_properties(cli_config_missing PROPERTIES ENVIRONMENT "EXPECT_STDERR=no_such_study.json: cannot read the study file")
dpc_cli_test(config_given_twice 2 --config a.json --config b.json --out @OUT@)
set_tests_properties(cli_config_given_twice PROPERTIES ENVIRONMENT "EXPECT_STDERR=--config given twice: 'a\\.json' and 'b\\.json'")
dpc_cli_test(delay_flag 0 --delay 0.2 --steps 100 --out @OUT@)
dpc_cli_test(plant_delay_beyond_capacity 2 --plant-delay 5 --steps 100 --out @OUT@)
set_tests_properties(cli_plant_delay_beyond_capacity PROPERTIES ENVIRONMENT
  "EXPECT_STDERR=plant configuration is rejected: .*\\(plant\\.delay_s = 5, sample_period_s = 0\\.01\\)")
# A design schedule: the shipped example runs; --compare (every mode) is refused with it.
dpc_cli_test(config_design_switch 0 --config ${DPC_SCENARIOS}/design_switch.json --steps 4100 --out @OUT@)
set_tests_properties(cli_config_design_switch PROPERTIES ENVIRONMENT "EXPECT_FILES=trajectory.csv|study.json")
dpc_cli_test(schedule_with_compare 2 --config ${DPC_SCENARIOS}/design_switch.json --compare --out @OUT@)
set_tests_properties(cli_schedule_with_compare PROPERTIES ENVIRONMENT
  "EXPECT_STDERR=--compare changes the mode, which .*design_switch\\.json's controller\\.schedule keeps: drop it")
