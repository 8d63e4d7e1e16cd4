# `richmap sim` end to end: a short run writes a CARMEN log with laser, odometry and both
# cameras' lines, a truth file with one line per stamp, and the cameras' calibration.
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${RICHMAP}" sim --world corridor --duration 2 --seed 3
                        --out-log "${OUT}/corridor.log" --out-truth "${OUT}/corridor.truth"
                        --out-calibration "${OUT}/corridor.calibration.yaml"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "richmap sim failed (${rc}): ${err}")
endif()
file(STRINGS "${OUT}/corridor.log" lasers REGEX "^ROBOTLASER1 ")
file(STRINGS "${OUT}/corridor.log" odoms REGEX "^ODOM ")
file(STRINGS "${OUT}/corridor.log" thermals REGEX "^RICHMAP_THERMAL thermal 320 240 ")
file(STRINGS "${OUT}/corridor.log" cameras REGEX "^RICHMAP_CAMERA front_camera 1280 720 ")
file(STRINGS "${OUT}/corridor.truth" truth REGEX "^[0-9]")
list(LENGTH lasers n_laser)
list(LENGTH odoms n_odom)
list(LENGTH thermals n_thermal)
list(LENGTH cameras n_camera)
list(LENGTH truth n_truth)
# 2 s at 40 Hz and 50 Hz, the cameras at the log's default 10 Hz, all counting t = 0.
if(NOT n_laser EQUAL 81 OR NOT n_odom EQUAL 101 OR NOT n_thermal EQUAL 21 OR NOT n_camera EQUAL 21)
  message(FATAL_ERROR "expected 81 ROBOTLASER1, 101 ODOM, 21 RICHMAP_THERMAL and 21 RICHMAP_CAMERA lines, "
                      "got ${n_laser}, ${n_odom}, ${n_thermal} and ${n_camera}")
endif()
if(n_truth LESS 101 OR n_truth GREATER 182)
  message(FATAL_ERROR "unexpected truth line count ${n_truth}")
endif()
file(READ "${OUT}/corridor.calibration.yaml" calibration)
foreach(key thermal: visible: camera_matrix laser_to_camera_rotation laser_to_camera_translation)
  string(FIND "${calibration}" "${key}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "calibration file lacks '${key}'")
  endif()
endforeach()

# --laser-only: a plain CARMEN log.
execute_process(COMMAND "${RICHMAP}" sim --world corridor --duration 1 --laser-only --out-log "${OUT}/plain.log"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
file(STRINGS "${OUT}/plain.log" ours REGEX "^RICHMAP_")
list(LENGTH ours n_ours)
if(NOT rc EQUAL 0 OR NOT n_ours EQUAL 0)
  message(FATAL_ERROR "--laser-only wrote ${n_ours} camera lines (rc ${rc}): ${err}")
endif()
