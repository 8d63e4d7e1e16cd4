# tests/ mirrors the source tree. Each area builds one Catch2 executable; every TEST_CASE
# is its own ctest test (catch_discover_tests), so `ctest -j` spreads them over the cores.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(richmap_catch_main STATIC support/catch_main.cpp)
target_link_libraries(richmap_catch_main PUBLIC Catch2::Catch2)
target_compile_definitions(richmap_catch_main PUBLIC RICHMAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RICHMAP_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")

function(richmap_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE richmap_catch_main ${T_LIBS})
  # --warn NoTests: a name that stops matching its test (CMake splits names at ";") fails
  # instead of passing with nothing run.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 300 ${T_PROPERTIES})
endfunction()

richmap_test(mapping_tests
  SOURCES
    mapping/common/rigid2_test.cpp
    mapping/sensor/laser_scan_test.cpp
    mapping/sensor/input_gate_test.cpp
    mapping/sensor/jpeg_codec_test.cpp
    mapping/sensor/sensor_health_test.cpp
    mapping/calibration/camera_model_test.cpp
    mapping/calibration/calibration_file_test.cpp
    mapping/calibration/calibration_solver_test.cpp
    mapping/fusion/rich_mapper_test.cpp
    mapping/evaluation/trajectory_metrics_test.cpp
    mapping/grid/occupancy_grid_test.cpp
    mapping/grid/rich_layers_test.cpp
    mapping/slam/slam_test.cpp
    mapping/slam/pose_graph_test.cpp
    mapping/slam/odometry_interpolation_test.cpp
    mapping/slam/point_to_line_test.cpp
    mapping/detection/lbp_cascade_test.cpp
  LIBS richmap_mapping opencv_calib3d)

richmap_test(slam_simulation_tests
  SOURCES mapping/slam/slam_simulation_test.cpp mapping/slam/graph_slam_simulation_test.cpp
          mapping/slam/loop_wall_simulation_test.cpp
          mapping/fusion/beam_projector_test.cpp
          mapping/fusion/rich_map_simulation_test.cpp
          mapping/detection/object_detector_test.cpp
          mapping/fusion/object_map_simulation_test.cpp
          mapping/fusion/experiments_simulation_test.cpp
          mapping/fusion/calibration_error_simulation_test.cpp
          mapping/fusion/hot_object_simulation_test.cpp
          mapping/fusion/layer_checkpoint_simulation_test.cpp
          mapping/fusion/object_removal_simulation_test.cpp
  LIBS richmap_mapping richmap_simulator)

richmap_test(drivers_tests
  SOURCES
    drivers/simulator/world_test.cpp
    drivers/simulator/sensor_options_test.cpp
    drivers/simulator/laser_simulator_test.cpp
    drivers/simulator/projection_test.cpp
    drivers/simulator/odometry_model_test.cpp
    drivers/simulator/simulator_test.cpp
    drivers/replay/carmen_format_test.cpp
    drivers/replay/carmen_reader_test.cpp
    drivers/replay/camera_lines_test.cpp
    drivers/replay/landing_file_test.cpp
    drivers/hokuyo/scip2_protocol_test.cpp
    drivers/hokuyo/scip2_device_test.cpp
    drivers/hokuyo/hokuyo_session_test.cpp
    drivers/device/device_clock_test.cpp
    drivers/camera/mjpeg_test.cpp
    drivers/camera/v4l2_test.cpp
  LIBS richmap_simulator richmap_replay richmap_codec richmap_hokuyo richmap_camera)

# The thermal camera against Aravis's fake GigE camera: one fake at a time (it owns UDP 3956).
richmap_test(thermal_driver_tests
  SOURCES drivers/thermal/gige_thermal_test.cpp
  LIBS richmap_thermal
  PROPERTIES RESOURCE_LOCK gige_fake_camera)

richmap_test(server_tests
  SOURCES
    server/api_test.cpp
    server/http_server_test.cpp
    server/tile_protocol_test.cpp
    server/client_command_protocol_test.cpp
    server/protocol_doc_test.cpp
    server/tls_test.cpp
    server/video_frame_test.cpp
    server/plan_test.cpp
    server/state_test.cpp
  LIBS richmap_server richmap_plan richmap_state richmap_simulator ZLIB::ZLIB OpenSSL::SSL OpenSSL::Crypto)

richmap_test(cli_tests
  SOURCES cli/flags_test.cpp cli/robot_config_test.cpp cli/slam_config_test.cpp
  LIBS richmap_cli_flags)

# The executable's own contract: help exits 0, a bad flag exits non-zero naming it.
add_test(NAME "richmap --help exits 0" COMMAND richmap --help)
add_test(NAME "richmap sim --help lists every flag" COMMAND richmap sim --help)
set_tests_properties("richmap sim --help lists every flag" PROPERTIES
  PASS_REGULAR_EXPRESSION "--world.*--duration.*--seed.*--out-log.*--out-truth")
add_test(NAME "richmap serve --help lists every flag" COMMAND richmap serve --help)
set_tests_properties("richmap serve --help lists every flag" PROPERTIES
  PASS_REGULAR_EXPRESSION "--sim.*--replay.*--port")
add_test(NAME "richmap sim with an unknown flag names it and fails" COMMAND richmap sim --out-log x --bogus 1)
set_tests_properties("richmap sim with an unknown flag names it and fails" PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown flag '--bogus'")
add_test(NAME "richmap sim without --out-log fails" COMMAND richmap sim)
set_tests_properties("richmap sim without --out-log fails" PROPERTIES WILL_FAIL TRUE)
add_test(NAME "richmap sim with an unknown world fails naming it" COMMAND richmap sim --world atlantis --out-log x)
set_tests_properties("richmap sim with an unknown world fails naming it" PROPERTIES
  PASS_REGULAR_EXPRESSION "no built-in world 'atlantis'")
add_test(NAME "richmap with an unknown command fails" COMMAND richmap frobnicate)
set_tests_properties("richmap with an unknown command fails" PROPERTIES WILL_FAIL TRUE)
add_test(NAME "richmap sim writes a log and truth"
  COMMAND ${CMAKE_COMMAND} -DRICHMAP=$<TARGET_FILE:richmap> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sim_cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_writes_log.cmake)
add_test(NAME "richmap map builds every layer and the instances from a simulated log"
  COMMAND ${CMAKE_COMMAND} -DRICHMAP=$<TARGET_FILE:richmap> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/map_cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/map_from_log.cmake)
add_test(NAME "richmap slam on each back end (rbpf, graph, rbpf+graph) and map --backend graph score against the truth"
  COMMAND ${CMAKE_COMMAND} -DRICHMAP=$<TARGET_FILE:richmap> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/slam_backends_cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/slam_backends.cmake)

# The live laser: fake-hokuyo serving a short simulated log, serve --laser mapping it (issue: drivers).
add_test(NAME "serve --laser scip2:// against fake-hokuyo maps a simulated log live with no odometry"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/live_laser.sh $<TARGET_FILE:richmap> ${CMAKE_CURRENT_BINARY_DIR}/live_laser)
add_test(NAME "serve --robot (laser and mounting in robot.json) survives 1 % corrupt frames, garbage and a disconnect from fake-hokuyo, and maps"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/live_laser.sh $<TARGET_FILE:richmap> ${CMAKE_CURRENT_BINARY_DIR}/live_laser_faults
          --via-robot-json --corrupt-fraction 0.01 --garbage-fraction 0.01 --disconnect-after 8)
add_test(NAME "serve --camera reads our own MJPEG feed and passes its JPEGs through to its viewers"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/camera_passthrough.sh $<TARGET_FILE:richmap> ${CMAKE_CURRENT_BINARY_DIR}/camera_passthrough)
set_tests_properties("serve --camera reads our own MJPEG feed and passes its JPEGs through to its viewers" PROPERTIES TIMEOUT 300)
add_test(NAME "serve --thermal gige:// streams Aravis's fake camera into the map's temperature layer"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/live_thermal.sh $<TARGET_FILE:richmap> ${CMAKE_CURRENT_BINARY_DIR}/live_thermal)
set_tests_properties("serve --thermal gige:// streams Aravis's fake camera into the map's temperature layer"
  PROPERTIES RESOURCE_LOCK gige_fake_camera TIMEOUT 300)
add_test(NAME "calibrate recovers both cameras' intrinsics and laser extrinsics on the simulator's calibration scene, and refuses bad input"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate_scene.sh $<TARGET_FILE:richmap> ${CMAKE_CURRENT_BINARY_DIR}/calibrate_scene)
# 3.5 minutes alone; a CI machine shared with other jobs has taken over 10.
set_tests_properties("calibrate recovers both cameras' intrinsics and laser extrinsics on the simulator's calibration scene, and refuses bad input"
  PROPERTIES TIMEOUT 1200)
add_test(NAME "richmap plan prints the warehouse at 1:100 on A3 to within 1 % on the page, and writes SVG layers and RFC 7946 GeoJSON"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_warehouse.sh $<TARGET_FILE:richmap> ${CMAKE_CURRENT_BINARY_DIR}/plan_warehouse)
set_tests_properties("richmap plan prints the warehouse at 1:100 on A3 to within 1 % on the page, and writes SVG layers and RFC 7946 GeoJSON"
  PROPERTIES TIMEOUT 600)
# A real UVC camera where the machine has one; skipped (exit 77) where it has none.
add_test(NAME "serve --camera v4l2:///dev/videoN passes a local camera's frames to the console"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/v4l2_camera.sh $<TARGET_FILE:richmap> ${CMAKE_CURRENT_BINARY_DIR}/v4l2_camera)
set_tests_properties("serve --camera v4l2:///dev/videoN passes a local camera's frames to the console" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME "a session serve --record wrote replays to the same occupancy map and instances"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/record_replay.sh $<TARGET_FILE:richmap> ${CMAKE_CURRENT_BINARY_DIR}/record_replay)

# mapping/ stays pure: no server, drivers, Beast/Asio, libpng or OpenCV I/O.
add_test(NAME "mapping includes nothing forbidden"
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/forbidden_includes.cmake)

# The console in headless Chromium (playwright-core from tests/browser/node_modules).
find_program(NODE_EXECUTABLE node)
# Registered whenever node exists: `make test` installs Chromium and node_modules first, and the
# test fails with a clear message if someone runs ctest without them.
if(NODE_EXECUTABLE)
  add_test(NAME "console in headless chromium (tablet viewport, touch)"
    COMMAND ${NODE_EXECUTABLE} --test console.test.mjs
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/browser)
  set_tests_properties("console in headless chromium (tablet viewport, touch)" PROPERTIES
    ENVIRONMENT "RICHMAP_BIN=$<TARGET_FILE:richmap>;RICHMAP_ARTIFACTS=${CMAKE_CURRENT_BINARY_DIR}/browser-artifacts"
    TIMEOUT 300 RUN_SERIAL TRUE)
else()
  message(WARNING "browser tests disabled: node is not installed (make test installs it)")
endif()

# A malformed log line is skipped with file:line, or stops the run under --strict.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad.log "ODOM 0 0 0 0 0 0 1 h 1\nODOM 1 2\nFLASER 3 1 1 1 0 0 0 0 0 0 2 h 2\n")
add_test(NAME "richmap slam skips a malformed line naming file and line"
  COMMAND richmap slam --log ${CMAKE_CURRENT_BINARY_DIR}/bad.log)
set_tests_properties("richmap slam skips a malformed line naming file and line" PROPERTIES
  PASS_REGULAR_EXPRESSION "bad.log:2: ODOM: line ends before field 'theta'")
add_test(NAME "richmap slam --strict stops at a malformed line"
  COMMAND richmap slam --strict --log ${CMAKE_CURRENT_BINARY_DIR}/bad.log)
set_tests_properties("richmap slam --strict stops at a malformed line" PROPERTIES WILL_FAIL TRUE)

# Fuzzing (tests/fuzz/, built by clang with ASan + UBSan in build/fuzz): each target runs
# briefly from its seed corpus (new inputs go to the build folder, never the source tree), and
# every input that once made one fail is replayed.
if(RICHMAP_FUZZ_BIN)
  foreach(target carmen_line_fuzzer log_pipeline_fuzzer calibration_fuzzer world_fuzzer config_fuzzer
                 client_command_fuzzer http_router_fuzzer camera_frame_fuzzer scip2_fuzzer mjpeg_fuzzer state_file_fuzzer)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/${target})
    file(MAKE_DIRECTORY ${work})
    add_test(NAME "fuzz smoke: ${target} for 15 s finds nothing"
      COMMAND ${RICHMAP_FUZZ_BIN}/${target} -max_total_time=15 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
              -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus/${target}- ${work}
              ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
    set_tests_properties("fuzz smoke: ${target} for 15 s finds nothing" PROPERTIES TIMEOUT 120
      ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/lsan.supp")
    file(GLOB regressions ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target}/*)
    if(regressions)
      add_test(NAME "fuzz regressions: ${target} survives every input that once failed it"
        COMMAND ${RICHMAP_FUZZ_BIN}/${target} -runs=1 ${regressions})
      set_tests_properties("fuzz regressions: ${target} survives every input that once failed it" PROPERTIES
        ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/lsan.supp")
    endif()
  endforeach()
endif()

add_test(NAME "mutated logs through richmap slam and map: none aborts, hangs or passes 1 GiB"
  COMMAND ${CMAKE_COMMAND} -DRICHMAP=$<TARGET_FILE:richmap> -DTORTURE=$<TARGET_FILE:log_torture>
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/torture -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/torture_logs.cmake)
set_tests_properties("mutated logs through richmap slam and map: none aborts, hangs or passes 1 GiB" PROPERTIES TIMEOUT 900)
# Crash recovery end to end: three SIGKILLs at random moments of one run, each restart back
# within 10 s on a map at most 5 s older than the kill (bench/crash_restart; 20 kills there).
add_test(NAME "serve --state: killed with SIGKILL at 3 random moments, each restart resumes the map within 10 s, at most 5 s old"
  COMMAND crash_restart $<TARGET_FILE:richmap> --kills 3 --min-seconds 2 --max-seconds 8 --seed 3)
set_tests_properties("serve --state: killed with SIGKILL at 3 random moments, each restart resumes the map within 10 s, at most 5 s old"
  PROPERTIES TIMEOUT 300)
add_test(NAME "train-detector and detect: bad images, labels, folders and models are named errors; a small model trains and detects"
  COMMAND ${CMAKE_COMMAND} -DRICHMAP=$<TARGET_FILE:richmap> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/detector_bad_input -DSOURCE=${CMAKE_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/detector_bad_input.cmake)
set_tests_properties("train-detector and detect: bad images, labels, folders and models are named errors; a small model trains and detects" PROPERTIES TIMEOUT 600)
add_test(NAME "a pose of 1e308 and a stamp of 1e12 s are refused with their line, and the map is as without them"
  COMMAND ${CMAKE_COMMAND} -DRICHMAP=$<TARGET_FILE:richmap> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/implausible
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/implausible_lines.cmake)
