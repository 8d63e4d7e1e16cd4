# codec/: file formats in memory shared by drivers/ and server/ (PNG through libpng).
add_library(richmap_codec STATIC png_codec.cpp)
target_link_libraries(richmap_codec PUBLIC richmap_mapping PRIVATE PNG::PNG)
