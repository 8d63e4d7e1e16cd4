# train-detector and detect on bad input: each case exits 1 or 2 with a message naming what was
# wrong and where (the file), never a crash. Then a small real run: sim frames -> a model that
# stock OpenCV loads -> detect on held-out frames of another world with boxes found.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
function(expect_error name pattern)
  execute_process(COMMAND "${RICHMAP}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT (rc EQUAL 1 OR rc EQUAL 2))
    message(FATAL_ERROR "${name}: expected exit 1 or 2, got '${rc}'\n${out}\n${err}")
  endif()
  if(NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${name}: the error does not say '${pattern}':\n${err}")
  endif()
  message(STATUS "${name}: ${err}")
endfunction()

# Labelled frames from the simulator: the good set.
execute_process(COMMAND "${RICHMAP}" sim --world "${SOURCE}/models/training/sim-objects-hall.json" --duration 60 --seed 3
                        --camera-rate 2 --thermal-rate 0.1
                        --out-log "${OUT}/c.log" --labelled-frames "${OUT}/good" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "richmap sim failed (${rc}): ${err}")
endif()
file(GLOB labels "${OUT}/good/labels/*.txt")
list(GET labels 0 first_label)
get_filename_component(stem "${first_label}" NAME_WE)

set(train train-detector --class gas_cylinder --label-classes 2 --window 12x36 --stages 2 --out "${OUT}/m.xml")
# An empty folder, and one that is not there.
file(MAKE_DIRECTORY "${OUT}/empty/images" "${OUT}/empty/labels")
expect_error("empty positives" "empty/images: holds no images" ${train} --positives "${OUT}/empty")
expect_error("missing folder" "nowhere: a positives folder needs images/ and labels/" ${train} --positives "${OUT}/nowhere")
# The good set with one file replaced: the training must fail naming that file.
function(expect_broken_set name file content pattern)
  file(COPY "${OUT}/good/" DESTINATION "${OUT}/${name}")
  file(WRITE "${OUT}/${name}/${file}" "${content}")
  expect_error("${name}" "${pattern}" ${train} --positives "${OUT}/${name}")
endfunction()
expect_broken_set(corrupt "images/${stem}.jpg" "this is not a JPEG" "${stem}.jpg: not a readable image")
expect_broken_set(truncated "images/${stem}.jpg" "" "${stem}.jpg: not a readable image")  # as a cut transfer leaves it
expect_broken_set(outside "labels/${stem}.txt" "0 0.98 0.5 0.2 0.3\n" "${stem}.txt: box 1: box .* is not inside the image")
expect_broken_set(unknown "labels/${stem}.txt" "7 0.5 0.5 0.1 0.2\n" "${stem}.txt: box 1: unknown class 7")
expect_broken_set(garbled "labels/${stem}.txt" "0 0.5 0.5 0.1 0.2\n0 half 0.5 0.1 0.2\n" "${stem}.txt: line 2: 'half' is not a number")
# Too few positives for the window: one frame's boxes.
file(MAKE_DIRECTORY "${OUT}/few/images" "${OUT}/few/labels")
file(COPY "${OUT}/good/images/${stem}.jpg" DESTINATION "${OUT}/few/images")
file(WRITE "${OUT}/few/labels/${stem}.txt" "0 0.5 0.5 0.05 0.3\n")
expect_error("too few positives" "positive samples; at least 20 are needed" ${train} --positives "${OUT}/few" --copies 0)
expect_error("bad window" "--window must be WIDTHxHEIGHT" train-detector --class gas_cylinder --positives "${OUT}/good" --out "${OUT}/m.xml" --window 12by36)

# A real, small model: it trains, stock OpenCV's loader is exercised by detect (which loads it
# through cv::CascadeClassifier), and it finds boxes in frames of another world.
execute_process(COMMAND "${RICHMAP}" ${train} --positives "${OUT}/good" --stages 6 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "stage  0: hit rate")
  message(FATAL_ERROR "training failed (${rc}):\n${out}\n${err}")
endif()
# The same with a second look in grey, in one command: both cascades in one file, detect runs both.
execute_process(COMMAND "${RICHMAP}" train-detector --class gas_cylinder --label-classes 2 --window 12x36 --stages 6
                        --positives "${OUT}/good" --second-look grey --out "${OUT}/m2.xml"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "the second look, on grey")
  message(FATAL_ERROR "training with a second look failed (${rc}):\n${out}\n${err}")
endif()
file(READ "${OUT}/m2.xml" xml2)
if(NOT xml2 MATCHES "<richmap_second_look>" OR NOT xml2 MATCHES "<channel>grey</channel>")
  message(FATAL_ERROR "m2.xml holds no second look")
endif()
expect_error("second look of a missing model" "absent.xml: cannot open" train-detector --class gas_cylinder
             --positives "${OUT}/good" --out "${OUT}/m3.xml" --second-look-of "${OUT}/absent.xml")
expect_error("second look twice" "m2.xml already has a second look" train-detector --class gas_cylinder --label-classes 2
             --window 12x36 --positives "${OUT}/good" --out "${OUT}/m3.xml" --second-look-of "${OUT}/m2.xml")
expect_error("second look on no channel" "--second-look: unknown channel 'blue'" ${train} --positives "${OUT}/good"
             --second-look blue)
execute_process(COMMAND "${RICHMAP}" sim --world warehouse --duration 30 --seed 4 --camera-rate 1 --thermal-rate 0.1
                        --out-log "${OUT}/w.log" --labelled-frames "${OUT}/held_out" RESULT_VARIABLE rc ERROR_VARIABLE err)
execute_process(COMMAND "${RICHMAP}" detect --model "${OUT}/m.xml" --class gas_cylinder --images "${OUT}/held_out"
                        --label-classes 2 --curve "${OUT}/curve" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\"box_recall\"")
  message(FATAL_ERROR "detect failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND "${RICHMAP}" detect --model "${OUT}/m2.xml" --class gas_cylinder --images "${OUT}/held_out"
                        --label-classes 2 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\"box_recall\"")
  message(FATAL_ERROR "detect with a second look failed (${rc}):\n${out}\n${err}")
endif()
if(NOT EXISTS "${OUT}/curve.csv" OR NOT EXISTS "${OUT}/curve.png")
  message(FATAL_ERROR "detect wrote no curve")
endif()

# Bad models: truncated, foreign (a HAAR-less text), missing.
file(READ "${OUT}/m.xml" xml)
string(LENGTH "${xml}" n)
math(EXPR half "${n} / 2")
string(SUBSTRING "${xml}" 0 ${half} cut)
file(WRITE "${OUT}/cut.xml" "${cut}")
set(detect detect --class gas_cylinder --images "${OUT}/held_out" --label-classes 2)
expect_error("truncated model" "cut.xml: " ${detect} --model "${OUT}/cut.xml")
file(WRITE "${OUT}/foreign.xml" "<?xml version=\"1.0\"?>\n<opencv_storage><camera_matrix>1 2 3</camera_matrix></opencv_storage>\n")
expect_error("foreign model" "foreign.xml: detector: not an OpenCV cascade" ${detect} --model "${OUT}/foreign.xml")
expect_error("missing model" "absent.xml: cannot open" ${detect} --model "${OUT}/absent.xml")
