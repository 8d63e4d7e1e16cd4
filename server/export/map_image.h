#pragma once
// Writes rendered grids as files: PGM + YAML (the ROS map_server format) and PNG.

#include <string>
#include <vector>

#include "mapping/common/status.h"
#include "mapping/grid/occupancy_grid.h"

namespace richmap::server {

// PREFIX.pgm, PREFIX.yaml and PREFIX.png from an occupancy rendering whose unknown value is 205.
Status WriteOccupancyMap(const GridImage& image, const std::string& prefix);

// An 8-bit grey or RGB (channels = 3) PNG, rows top first.
StatusOr<std::vector<std::uint8_t>> EncodePng(int width, int height, int channels, const std::uint8_t* pixels);
Status WritePng(const std::string& path, int width, int height, int channels, const std::uint8_t* pixels);

}  // namespace richmap::server
