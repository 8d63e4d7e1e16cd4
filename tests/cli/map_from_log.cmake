# `richmap map` end to end: a simulated warehouse log with camera lines becomes every layer's
# files and an instances JSON; a broken calibration is refused naming the key.
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${RICHMAP}" sim --world warehouse --duration 20 --seed 2 --no-camera-images
                        --out-log "${OUT}/w.log" --out-calibration "${OUT}/w.calibration.yaml"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "richmap sim failed (${rc}): ${err}")
endif()
execute_process(COMMAND "${RICHMAP}" map --log "${OUT}/w.log" --calibration "${OUT}/w.calibration.yaml" --detections ground-truth --particles 8
                        --out-map "${OUT}/w"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "richmap map failed (${rc}): ${err}")
endif()
message(STATUS "${err}")
if(NOT err MATCHES "refused 0 scans, 0 thermal and 0 camera frames")
  message(FATAL_ERROR "richmap map refused input of its own simulator: ${err}")
endif()
foreach(suffix .pgm .yaml .png .temperature.png .temperature.pfm .objects.png .objects.pfm .object_class.png .instances.json)
  if(NOT EXISTS "${OUT}/w${suffix}")
    message(FATAL_ERROR "richmap map did not write w${suffix}")
  endif()
endforeach()
file(READ "${OUT}/w.instances.json" json)
string(JSON frame GET "${json}" frame)
string(JSON n LENGTH "${json}" instances)
if(NOT frame STREQUAL "map" OR n LESS 1)
  message(FATAL_ERROR "instances JSON: frame '${frame}', ${n} instances (the tour passes an extinguisher in 20 s)")
endif()
string(JSON first GET "${json}" instances 0)
foreach(key id class x_meters y_meters extent_meters confidence first_seen_seconds last_seen_seconds)
  string(JSON value ERROR_VARIABLE missing GET "${first}" ${key})
  if(missing)
    message(FATAL_ERROR "instance lacks '${key}': ${first}")
  endif()
endforeach()

# A calibration with an absurd value: refused, naming the key.
file(READ "${OUT}/w.calibration.yaml" calibration)
string(REPLACE "image_width: 320" "image_width: -320" broken "${calibration}")
file(WRITE "${OUT}/broken.yaml" "${broken}")
execute_process(COMMAND "${RICHMAP}" map --log "${OUT}/w.log" --calibration "${OUT}/broken.yaml" --out-map "${OUT}/b"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "broken.yaml: thermal: camera intrinsics: width and height")
  message(FATAL_ERROR "a broken calibration was not refused clearly (rc ${rc}): ${err}")
endif()
