# Writes builtin_worlds.h: each worlds/*.json as a raw string, so the executable carries
# its worlds and `--world warehouse` works from any directory.
file(GLOB world_files "${WORLDS_DIR}/*.json")
list(SORT world_files)
set(body "#pragma once\n// Generated from drivers/simulator/worlds/*.json by embed_worlds.cmake.\n#include <string_view>\nnamespace richmap::sim {\nstruct BuiltinWorld { std::string_view name; std::string_view json; };\ninline constexpr BuiltinWorld kBuiltinWorlds[] = {\n")
foreach(f ${world_files})
  get_filename_component(name "${f}" NAME_WE)
  file(READ "${f}" text)
  string(APPEND body "  {\"${name}\", R\"richmapworld(${text})richmapworld\"},\n")
endforeach()
string(APPEND body "};\n}  // namespace richmap::sim\n")
file(WRITE "${OUTPUT}.tmp" "${body}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUTPUT}.tmp" "${OUTPUT}")
