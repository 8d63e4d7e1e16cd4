#include "server/export/map_image.h"

#include <fstream>

#include "codec/png_codec.h"

namespace richmap::server {

StatusOr<std::vector<std::uint8_t>> EncodePng(int width, int height, int channels, const std::uint8_t* pixels) {
  return codec::EncodePng(width, height, channels, 8, pixels);
}

Status WritePng(const std::string& path, int width, int height, int channels, const std::uint8_t* pixels) {
  StatusOr<std::vector<std::uint8_t>> png = EncodePng(width, height, channels, pixels);
  if (!png.ok()) return png.status().WithContext(path + ": ");
  std::ofstream out(path, std::ios::binary);
  if (!out) return Status::Error(path + ": cannot write");
  out.write(reinterpret_cast<const char*>(png->data()), static_cast<std::streamsize>(png->size()));
  if (!out) return Status::Error(path + ": write failed");
  return Status::Ok();
}

Status WriteOccupancyMap(const GridImage& image, const std::string& prefix) {
  const auto& g = image.geometry;
  if (g.width_cells == 0 || g.height_cells == 0) return Status::Error("map is empty: nothing to write");
  {
    std::ofstream pgm(prefix + ".pgm", std::ios::binary);
    if (!pgm) return Status::Error(prefix + ".pgm: cannot write");
    pgm << "P5\n# richmap occupancy\n" << g.width_cells << " " << g.height_cells << "\n255\n";
    pgm.write(reinterpret_cast<const char*>(image.pixels.data()), static_cast<std::streamsize>(image.pixels.size()));
    if (!pgm) return Status::Error(prefix + ".pgm: write failed");
  }
  {
    std::ofstream yaml(prefix + ".yaml");
    if (!yaml) return Status::Error(prefix + ".yaml: cannot write");
    const std::string name = prefix.substr(prefix.find_last_of('/') + 1);
    yaml << "image: " << name << ".pgm\nresolution: " << g.resolution_meters << "\norigin: [" << g.origin_x_meters
         << ", " << g.origin_y_meters << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  return WritePng(prefix + ".png", g.width_cells, g.height_cells, 1, image.pixels.data());
}

}  // namespace richmap::server
