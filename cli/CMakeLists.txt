# cli/: the `richmap` executable. The only place that wires drivers, mapping and server.
add_library(richmap_cli_flags STATIC flags.cpp robot_config.cpp slam_config.cpp)
target_link_libraries(richmap_cli_flags PUBLIC richmap_mapping nlohmann_json::nlohmann_json)

add_executable(richmap main.cpp serve_command.cpp sim_command.cpp eval_command.cpp slam_command.cpp map_command.cpp fusion_flags.cpp live_mapper.cpp
  train_detector_command.cpp detect_command.cpp detection_data.cpp detection_worker.cpp fake_hokuyo_command.cpp map_output.cpp
  calibrate_command.cpp calibrate_extrinsics_command.cpp plan_command.cpp image_files.cpp recorded_landings.cpp)
target_compile_definitions(richmap PRIVATE RICHMAP_WEBUI_DIR="${CMAKE_SOURCE_DIR}/webui"
                           RICHMAP_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
target_link_libraries(richmap PRIVATE richmap_cli_flags richmap_simulator richmap_replay richmap_hokuyo richmap_camera richmap_thermal richmap_server richmap_state richmap_export richmap_plan ${CMAKE_DL_LIBS})
# The executable sits at the top of the build folder: `build/richmap`.
set_target_properties(richmap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# OpenCV's image codecs (and the GDAL they link) only in a module loaded when a photo is read
# or written (cli/image_files.h); it sits beside the executable.
add_library(richmap_image_files MODULE image_files_module.cpp)
target_link_libraries(richmap_image_files PRIVATE opencv_core opencv_imgcodecs)
set_target_properties(richmap_image_files PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
add_dependencies(richmap richmap_image_files)
