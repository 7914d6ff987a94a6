# flutterlab scale full-scale end to end: a fig4 run (Theodorsen) from `flutterlab run`, taken to
# the paper's full-scale condition from its result file: JSON when piped, the pitch frequency the
# paper's omega_alpha = 62.3 rad/s (9.92 Hz) at M 0.85, Ubar 3, a = 1100 ft/s, 10-ft chord; a Mach
# number other than the run's exits 2 naming full_scale.mach; --help prints usage and exits 0.
execute_process(COMMAND ${FLUTTERLAB} run --preset fig4 --set flow.aero_model=theodorsen --quiet
                RESULT_VARIABLE rc OUTPUT_FILE ${WORK_DIR}/fig4_result.json ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "flutterlab run failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${FLUTTERLAB} scale full-scale --result ${WORK_DIR}/fig4_result.json --preset paper
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "expected exit code 0, got ${rc}; stderr: ${err}")
endif()
string(JSON hz GET "${out}" frequencies pitch_hz)
string(JSON paper GET "${out}" paper average_power_hp_per_ft)
if(NOT hz MATCHES "^9\\.920" OR NOT paper MATCHES "^0\\.164")
  message(FATAL_ERROR "paper condition wrong: pitch ${hz} Hz, paper average ${paper}")
endif()
execute_process(COMMAND ${FLUTTERLAB} scale full-scale --result ${WORK_DIR}/fig4_result.json
                        --set full_scale.chord_ft=10 --set full_scale.altitude_ft=0 --set full_scale.mach=0.7
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(JSON field GET "${err}" field)
if(NOT rc EQUAL 2 OR NOT field STREQUAL "full_scale.mach")
  message(FATAL_ERROR "expected exit 2 naming full_scale.mach, got ${rc}: ${err}")
endif()
execute_process(COMMAND ${FLUTTERLAB} scale full-scale --help RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "usage: flutterlab scale full-scale")
  message(FATAL_ERROR "--help: ${rc} ${out}")
endif()
