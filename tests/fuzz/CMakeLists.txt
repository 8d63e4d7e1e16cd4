# tests/fuzz/: libFuzzer targets under AddressSanitizer and UBSan, built by clang in their own
# build folder (the top-level CMakeLists builds it as an external project when RICHMAP_FUZZ
# is off, or is that build when it is on). `bench/fuzz.sh N` runs each for N seconds; ctest
# runs each briefly on its seed corpus and replays every input that once crashed one.
set(RICHMAP_FUZZ_TARGETS
  carmen_line_fuzzer log_pipeline_fuzzer calibration_fuzzer world_fuzzer config_fuzzer
  client_command_fuzzer http_router_fuzzer camera_frame_fuzzer scip2_fuzzer mjpeg_fuzzer state_file_fuzzer)
set(fuzz_libs_carmen_line_fuzzer richmap_replay)
set(fuzz_libs_log_pipeline_fuzzer richmap_replay)
set(fuzz_libs_calibration_fuzzer richmap_mapping)
set(fuzz_libs_world_fuzzer richmap_simulator)
set(fuzz_libs_config_fuzzer richmap_simulator)
set(fuzz_libs_client_command_fuzzer richmap_server_protocol)
set(fuzz_libs_http_router_fuzzer richmap_server_routing)
set(fuzz_libs_camera_frame_fuzzer richmap_mapping)
set(fuzz_libs_scip2_fuzzer richmap_hokuyo)
set(fuzz_libs_mjpeg_fuzzer richmap_camera)
set(fuzz_libs_state_file_fuzzer richmap_state_codec ZLIB::ZLIB)
foreach(target ${RICHMAP_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${fuzz_libs_${target}})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_compile_definitions(http_router_fuzzer PRIVATE RICHMAP_WEBUI_DIR="${CMAKE_SOURCE_DIR}/webui")
