# drivers/: sensors -> plain messages. Each driver sits behind mapping's SensorSource.
set(BUILTIN_WORLDS_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/drivers/simulator/builtin_worlds.h)
file(GLOB WORLD_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/simulator/worlds/*.json)
add_custom_command(
  OUTPUT ${BUILTIN_WORLDS_HEADER}
  COMMAND ${CMAKE_COMMAND} -DWORLDS_DIR=${CMAKE_CURRENT_SOURCE_DIR}/simulator/worlds
          -DOUTPUT=${BUILTIN_WORLDS_HEADER} -P ${CMAKE_CURRENT_SOURCE_DIR}/simulator/embed_worlds.cmake
  DEPENDS ${WORLD_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/simulator/embed_worlds.cmake
  COMMENT "Embedding built-in simulator worlds")

add_library(richmap_simulator STATIC
  ${BUILTIN_WORLDS_HEADER}
  simulator/world.cpp
  simulator/scene.cpp
  simulator/robot.cpp
  simulator/odometry_model.cpp
  simulator/sensor_options.cpp
  simulator/laser_simulator.cpp
  simulator/camera_renderer.cpp
  simulator/simulator.cpp
  simulator/simulator_source.cpp
  simulator/calibration_scene.cpp
)
target_include_directories(richmap_simulator PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(richmap_simulator PUBLIC richmap_mapping nlohmann_json::nlohmann_json Threads::Threads)

add_library(richmap_replay STATIC
  replay/carmen_format.cpp
  replay/frame_codec.cpp
  replay/carmen_reader.cpp
  replay/replay_source.cpp
  replay/log_recorder.cpp
  replay/landing_file.cpp
)
target_link_libraries(richmap_replay PUBLIC richmap_mapping ZLIB::ZLIB Threads::Threads
  PRIVATE richmap_codec OpenSSL::Crypto)

# hokuyo/: the SCIP 2.0 protocol (pure bytes both ways) the laser driver and the emulator share.
# device/: what every device driver shares — byte streams (TCP, serial, pty), the reconnecting
# source every driver runs in, the device clock filter.
add_library(richmap_device STATIC device/byte_stream.cpp device/device_source.cpp device/device_clock.cpp)
target_link_libraries(richmap_device PUBLIC richmap_mapping Threads::Threads)

add_library(richmap_hokuyo STATIC hokuyo/scip2_protocol.cpp hokuyo/scip2_device.cpp hokuyo/hokuyo_session.cpp
  hokuyo/hokuyo_emulator.cpp)
target_link_libraries(richmap_hokuyo PUBLIC richmap_mapping richmap_device)

# camera/: visible cameras — HTTP MJPEG streams (multipart/x-mixed-replace) and V4L2 devices, run by a DeviceSource.
add_library(richmap_camera STATIC camera/multipart_jpeg.cpp camera/mjpeg_session.cpp camera/v4l2_session.cpp)
target_link_libraries(richmap_camera PUBLIC richmap_mapping richmap_device PRIVATE richmap_replay)

# thermal/: the radiometric thermal camera over GigE Vision, through Aravis (Debian libaravis-dev).
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)
add_library(richmap_thermal STATIC thermal/gige_thermal_session.cpp)
target_link_libraries(richmap_thermal PUBLIC richmap_mapping richmap_device PRIVATE PkgConfig::ARAVIS)
