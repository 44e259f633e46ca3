# dpc_design DESIGN --header --study --report, then: the report JSON has exactly the keys
# margins.<mode>.{delay_samples, delay_fraction, plant_mass_kg, input_gain, spectral_radius};
# the header compiles as C99 (-pedantic -Werror) into a program linked with libdpc whose
# dpc_init accepts it (for the paper design: dpc_config_paper's fields bit for bit); the
# study file runs in dpc_sim --config.
# With REQUIRED = "dlo|dhi|mlo|mhi|glo|ghi", the proposed mode's reported margins must cover
# those delay offsets (fractional), masses and input gains.
# Variables: DESIGN_EXE, SIM_EXE, DESIGN, WORK, CC, CXX, LIBDPC, INCLUDES (|-separated), CHECK_C,
# PAPER (ON: compare with dpc_config_paper), EXTRA_ARGS (|-separated, e.g. --robust), REQUIRED,
# CFLAGS and LDFLAGS (the build's own, e.g. a sanitizer's, which libdpc was compiled with).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
string(REPLACE "|" ";" extra_args "${EXTRA_ARGS}")
execute_process(COMMAND "${DESIGN_EXE}" "${DESIGN}" ${extra_args} --header "${WORK}/design.h" --study "${WORK}/study.json"
                        --report "${WORK}/report.json"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dpc_design exit ${rc}: ${err}")
endif()

# The report's keys, exactly.
file(READ "${WORK}/report.json" report)
string(JSON top LENGTH "${report}")
string(JSON top_key MEMBER "${report}" 0)
if(NOT top EQUAL 1 OR NOT top_key STREQUAL "margins")
  message(FATAL_ERROR "report: expected exactly one top-level key 'margins'")
endif()
set(expected_modes proposed dob-hold corrected classic none)
set(expected_keys delay_samples delay_fraction plant_mass_kg input_gain spectral_radius)
string(JSON n_modes LENGTH "${report}" margins)
list(LENGTH expected_modes n_expected)
if(NOT n_modes EQUAL n_expected)
  message(FATAL_ERROR "report: expected ${n_expected} modes, got ${n_modes}")
endif()
foreach(mode IN LISTS expected_modes)
  string(JSON n_keys ERROR_VARIABLE missing LENGTH "${report}" margins ${mode})
  if(missing)
    message(FATAL_ERROR "report: no margins.${mode}")
  endif()
  if(NOT n_keys EQUAL 5)
    message(FATAL_ERROR "report: margins.${mode} has ${n_keys} keys, expected 5")
  endif()
  foreach(key IN LISTS expected_keys)
    string(JSON type ERROR_VARIABLE missing TYPE "${report}" margins ${mode} ${key})
    if(missing)
      message(FATAL_ERROR "report: no margins.${mode}.${key}")
    endif()
    if(key STREQUAL "spectral_radius")
      set(want NUMBER)
    else()
      set(want ARRAY)
      string(JSON len LENGTH "${report}" margins ${mode} ${key})
      if(NOT len EQUAL 2)
        message(FATAL_ERROR "report: margins.${mode}.${key} is not [lo, hi]")
      endif()
    endif()
    if(NOT type STREQUAL want)
      message(FATAL_ERROR "report: margins.${mode}.${key} is ${type}, expected ${want}")
    endif()
  endforeach()
endforeach()

# The required margins, from the report.
if(REQUIRED)
  string(REPLACE "|" ";" required "${REQUIRED}")
  list(GET required 0 dlo)
  list(GET required 1 dhi)
  list(GET required 2 mlo)
  list(GET required 3 mhi)
  list(GET required 4 glo)
  list(GET required 5 ghi)
  foreach(check "delay_fraction|${dlo}|${dhi}" "plant_mass_kg|${mlo}|${mhi}" "input_gain|${glo}|${ghi}")
    string(REPLACE "|" ";" check "${check}")
    list(GET check 0 key)
    list(GET check 1 want_lo)
    list(GET check 2 want_hi)
    string(JSON lo GET "${report}" margins proposed ${key} 0)
    string(JSON hi GET "${report}" margins proposed ${key} 1)
    if(lo STREQUAL "null" OR NOT lo LESS_EQUAL want_lo OR NOT hi GREATER_EQUAL want_hi)
      message(FATAL_ERROR "margins.proposed.${key} = [${lo}, ${hi}] does not cover [${want_lo}, ${want_hi}]")
    endif()
  endforeach()
endif()

# The header: C99, pedantic, warnings as errors, linked with libdpc, accepted by dpc_init.
string(REPLACE "|" ";" includes "${INCLUDES}")
separate_arguments(build_cflags UNIX_COMMAND "${CFLAGS}")
separate_arguments(build_ldflags UNIX_COMMAND "${LDFLAGS}")
set(flags ${build_cflags} -std=c99 -pedantic -Wall -Wextra -Werror "-I${WORK}")
foreach(dir IN LISTS includes)
  list(APPEND flags "-I${dir}")
endforeach()
execute_process(COMMAND "${CC}" ${flags} -c "${CHECK_C}" -o "${WORK}/header_accepted.o"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the header does not compile as C99: ${out}${err}")
endif()
execute_process(COMMAND "${CXX}" ${build_ldflags} "${WORK}/header_accepted.o" "${LIBDPC}" -o "${WORK}/header_accepted"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "link with libdpc failed: ${out}${err}")
endif()
if(PAPER)
  set(paper_arg paper)
endif()
execute_process(COMMAND "${WORK}/header_accepted" ${paper_arg} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the header's configuration: ${out}${err}")
endif()

# The study file runs in dpc_sim.
execute_process(COMMAND "${SIM_EXE}" --config "${WORK}/study.json" --steps 500 --no-plots --out "${WORK}/sim"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/sim/summary.json")
  message(FATAL_ERROR "dpc_sim --config on the written study: exit ${rc}: ${err}")
endif()
