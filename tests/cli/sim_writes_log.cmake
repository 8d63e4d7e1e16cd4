# `richmap sim` end to end: a short run writes a CARMEN log with both message types and a
# truth file with one line per stamp.
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${RICHMAP}" sim --world corridor --duration 2 --seed 3
                        --out-log "${OUT}/corridor.log" --out-truth "${OUT}/corridor.truth"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "richmap sim failed (${rc}): ${err}")
endif()
file(STRINGS "${OUT}/corridor.log" lasers REGEX "^ROBOTLASER1 ")
file(STRINGS "${OUT}/corridor.log" odoms REGEX "^ODOM ")
file(STRINGS "${OUT}/corridor.truth" truth REGEX "^[0-9]")
list(LENGTH lasers n_laser)
list(LENGTH odoms n_odom)
list(LENGTH truth n_truth)
# 2 s at 40 Hz and 50 Hz, both counting t = 0; stamps shared by the two merge in truth.
if(NOT n_laser EQUAL 81 OR NOT n_odom EQUAL 101)
  message(FATAL_ERROR "expected 81 ROBOTLASER1 and 101 ODOM lines, got ${n_laser} and ${n_odom}")
endif()
if(n_truth LESS 101 OR n_truth GREATER 182)
  message(FATAL_ERROR "unexpected truth line count ${n_truth}")
endif()
