# bench/: programs that print figures (speed, memory); docs/benchmarks.md records them.
add_executable(simulator_bench simulator_bench.cpp)
target_link_libraries(simulator_bench PRIVATE richmap_simulator)
add_executable(carmen_bench carmen_bench.cpp)
target_link_libraries(carmen_bench PRIVATE richmap_replay richmap_simulator)
add_executable(tile_bench tile_bench.cpp)
target_link_libraries(tile_bench PRIVATE richmap_simulator richmap_server)
add_executable(viewers_bench viewers_bench.cpp)
target_link_libraries(viewers_bench PRIVATE Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
