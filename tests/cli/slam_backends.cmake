# `richmap slam` on each back end (rbpf, graph, rbpf+graph) and `richmap map --backend graph`, end
# to end on a simulated warehouse log: each trajectory scored against the truth, the default
# (graph) checked, an unknown back end refused naming it.
file(MAKE_DIRECTORY "${OUT}")
# Runs the command after the three arguments; fails naming `what` unless it exits with `code`
# and its stderr matches `pattern`.
function(run_expecting code pattern what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL code OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: exit ${rc}, '${err}'")
  endif()
endfunction()

execute_process(COMMAND "${RICHMAP}" sim --world warehouse --duration 40 --laser-only --seed 3
                        --out-log "${OUT}/w.log" --out-truth "${OUT}/w.truth"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "richmap sim failed (${rc}): ${err}")
endif()
foreach(backend rbpf graph rbpf+graph)
  execute_process(COMMAND "${RICHMAP}" slam --backend ${backend} --particles 8 --log "${OUT}/w.log"
                          --out-trajectory "${OUT}/${backend}.traj"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "richmap slam --backend ${backend} failed (${rc}): ${err}")
  endif()
  execute_process(COMMAND "${RICHMAP}" eval --trajectory "${OUT}/${backend}.traj" --truth "${OUT}/w.truth" --max-dt 0.001
                  RESULT_VARIABLE rc OUTPUT_VARIABLE json ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "richmap eval of ${backend} failed (${rc}): ${err}")
  endif()
  string(JSON rmse GET "${json}" absolute rmse_meters)
  string(JSON matched GET "${json}" absolute matched)
  message(STATUS "${backend}: ATE RMSE ${rmse} m over ${matched} poses")
  # 40 s of the warehouse: a few centimetres for each (0.01-0.02 m measured).
  if(matched LESS 1500 OR rmse GREATER 0.06)
    message(FATAL_ERROR "slam --backend ${backend}: ATE RMSE ${rmse} m over ${matched} poses")
  endif()
endforeach()

# slam's default is the graph (the same trajectory, to the byte); the diversity outputs, which
# describe the particle set, are refused without the filter.
execute_process(COMMAND "${RICHMAP}" slam --log "${OUT}/w.log" --out-trajectory "${OUT}/default.traj"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "richmap slam with the default back end failed (${rc}): ${err}")
endif()
file(READ "${OUT}/default.traj" default_trajectory)
file(READ "${OUT}/graph.traj" graph_trajectory)
if(NOT default_trajectory STREQUAL graph_trajectory)
  message(FATAL_ERROR "richmap slam without --backend did not map with the graph")
endif()
run_expecting(2 "need --backend rbpf" "slam --out-diversity with the graph"
              "${RICHMAP}" slam --log "${OUT}/w.log" --out-diversity "${OUT}/d.csv")

# A log with no odometry (no ODOM lines, every laser pose zeroed) is mapped with the laser alone
# by slam and map without --no-odometry; before, the robot stood at its first scan.
execute_process(COMMAND "${RICHMAP}" sim --world warehouse --duration 20 --laser-only --no-odometry --seed 4
                        --out-log "${OUT}/n.log" --out-truth "${OUT}/n.truth"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "richmap sim --no-odometry failed (${rc}): ${err}")
endif()
run_expecting(0 "has no odometry .*mapping with the laser alone" "slam on a log without odometry"
              "${RICHMAP}" slam --log "${OUT}/n.log" --out-trajectory "${OUT}/n.traj")
execute_process(COMMAND "${RICHMAP}" eval --trajectory "${OUT}/n.traj" --truth "${OUT}/n.truth" --max-dt 0.001
                RESULT_VARIABLE rc OUTPUT_VARIABLE json)
string(JSON rmse GET "${json}" absolute rmse_meters)
message(STATUS "a log without odometry, slam: ATE RMSE ${rmse} m")
if(rmse GREATER 0.06)
  message(FATAL_ERROR "slam on a log without odometry: ATE RMSE ${rmse} m")
endif()
run_expecting(0 "has no odometry .*mapping with the laser alone" "map on a log without odometry"
              "${RICHMAP}" map --log "${OUT}/n.log" --out-map "${OUT}/n")

execute_process(COMMAND "${RICHMAP}" map --backend graph --log "${OUT}/w.log" --out-map "${OUT}/m"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}/m.pgm")
  message(FATAL_ERROR "richmap map --backend graph failed (${rc}): ${err}")
endif()

run_expecting(2 "--backend must be rbpf or graph, not 'particles'" "an unknown back end"
              "${RICHMAP}" slam --backend particles --log "${OUT}/w.log")
