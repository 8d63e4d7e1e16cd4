# server/: HTTP, WebSocket and REST, map tiles for the wire, and map export. Depends on
# mapping/, never the reverse. Beast/Asio are confined to http/http_server.cpp so only one
# translation unit pays their compile time; routing and the viewers' commands are their own
# libraries, pure functions of their input, so they are fuzzed without a socket.
add_library(richmap_export STATIC export/map_image.cpp export/rich_layers_export.cpp)
target_link_libraries(richmap_export PUBLIC richmap_mapping PRIVATE richmap_codec)

# Plans: the vector model from the layers, drawn through Cairo (PDF) and as SVG, and GeoJSON.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(richmap_plan STATIC plan/plan_model.cpp plan/plan_render.cpp plan/plan_geojson.cpp plan/plan_input.cpp)
target_link_libraries(richmap_plan PUBLIC richmap_mapping richmap_export nlohmann_json::nlohmann_json opencv_imgproc PRIVATE PkgConfig::CAIRO)

add_library(richmap_server_routing STATIC http/api.cpp http/static_files.cpp http/http_types.cpp)
target_link_libraries(richmap_server_routing PUBLIC richmap_mapping richmap_export richmap_plan nlohmann_json::nlohmann_json)

# Saved state (crash recovery): the format is pure and fuzzed; the store and the writer do files.
add_library(richmap_state_codec STATIC state/state_codec.cpp)
target_link_libraries(richmap_state_codec PUBLIC richmap_mapping nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB)

add_library(richmap_server_protocol STATIC protocol/client_command_protocol.cpp)
target_link_libraries(richmap_server_protocol PUBLIC nlohmann_json::nlohmann_json)

if(RICHMAP_FUZZ)
  return()
endif()

add_library(richmap_state STATIC state/state_store.cpp state/state_writer.cpp)
target_link_libraries(richmap_state PUBLIC richmap_state_codec richmap_mapping Threads::Threads)

add_library(richmap_server STATIC
  http/http_server.cpp
  tiles/tile_protocol.cpp
  tiles/tile_table.cpp
  live/viewer_queue.cpp
  video/video_frame.cpp
)
target_link_libraries(richmap_server PUBLIC richmap_mapping richmap_export richmap_server_routing richmap_server_protocol
  nlohmann_json::nlohmann_json Boost::headers ZLIB::ZLIB opencv_imgproc Threads::Threads
  PRIVATE OpenSSL::SSL OpenSSL::Crypto)
