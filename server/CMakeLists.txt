# server/: HTTP, WebSocket and REST, and map export. Depends on mapping/, never the reverse.
# Beast/Asio are confined to http_server.cpp so only one translation unit pays their compile time.
add_library(richmap_server STATIC
  http/http_server.cpp
  http/static_files.cpp
  http/api.cpp
)
target_link_libraries(richmap_server PUBLIC richmap_mapping nlohmann_json::nlohmann_json Boost::headers Threads::Threads)

add_library(richmap_export STATIC export/map_image.cpp)
target_link_libraries(richmap_export PUBLIC richmap_mapping PNG::PNG)
