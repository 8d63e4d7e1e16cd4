#include "server/export/rich_layers_export.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fstream>
#include <vector>

#include "server/export/map_image.h"

namespace richmap::server {
namespace {

// The console's heatColour (webui/js/tiles.js): the same stops, so a printed plan and the
// screen agree.
std::array<std::uint8_t, 3> HeatColour(float celsius) {
  static constexpr std::array<std::array<float, 3>, 6> kStops = {
      {{0, 0, 127}, {0, 0, 255}, {0, 255, 255}, {255, 255, 0}, {255, 0, 0}, {127, 0, 0}}};
  const float t = std::clamp(celsius / 150.0f, 0.0f, 1.0f);
  const float f = t * (kStops.size() - 1);
  const int i = std::min(static_cast<int>(kStops.size()) - 2, static_cast<int>(std::floor(f)));
  const float u = f - i;
  std::array<std::uint8_t, 3> rgb{};
  for (int k = 0; k < 3; ++k) rgb[k] = static_cast<std::uint8_t>(std::lround(kStops[i][k] + (kStops[i + 1][k] - kStops[i][k]) * u));
  return rgb;
}

// PFM (portable float map): a short text header, then float32 rows bottom first, little-endian
// (the negative scale says so). Lossless, NaN kept, read by OpenCV, ImageMagick, GIMP and a
// few lines of numpy.
Status WritePfm(const std::string& path, int width, int height, const std::vector<float>& rows_top_first) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return Status::Error(path + ": cannot write");
  out << "Pf\n" << width << " " << height << "\n-1.0\n";
  for (int row = height - 1; row >= 0; --row) {
    out.write(reinterpret_cast<const char*>(rows_top_first.data() + static_cast<std::size_t>(row) * width),
              static_cast<std::streamsize>(sizeof(float) * width));
  }
  out.flush();
  return out ? Status::Ok() : Status::Error(path + ": write failed");
}

}  // namespace

Status WriteRichLayers(const GridGeometry& geometry, const TemperatureGrid& temperature, const ObjectGrid& objects,
                       const std::string& prefix) {
  const int width = geometry.width_cells, height = geometry.height_cells;
  if (width <= 0 || height <= 0) return Status::Error(prefix + ": the map is empty, no layer to write");
  const Eigen::Vector2i cell0 = temperature.CellOf(geometry.CellCenter(0, 0));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<std::uint8_t> heat_rgb(static_cast<std::size_t>(width) * height * 3, 0);
  std::vector<std::uint8_t> object_rgb(static_cast<std::size_t>(width) * height * 3, 0);
  std::vector<float> celsius(static_cast<std::size_t>(width) * height, nan);
  std::vector<float> probability(celsius.size(), nan);
  std::vector<std::uint8_t> object_class(celsius.size(), 0);
  for (int row = 0; row < height; ++row) {
    const int cy = cell0.y() + (height - 1 - row);  // top row north
    for (int col = 0; col < width; ++col) {
      const Eigen::Vector2i cell(cell0.x() + col, cy);
      const std::size_t pixel = static_cast<std::size_t>(row) * width + col, i = 3 * pixel;
      const TemperatureCell& t = temperature.Get(cell);
      if (t.known()) {
        celsius[pixel] = t.celsius;
        const auto rgb = HeatColour(t.celsius);
        std::copy(rgb.begin(), rgb.end(), heat_rgb.begin() + static_cast<std::ptrdiff_t>(i));
      }
      const ObjectCell& o = objects.Get(cell);
      if (o.known()) {
        probability[pixel] = o.probability();
        object_class[pixel] = o.object_class;
        const float p = o.probability();
        const std::uint8_t grey = 40;
        if (o.object_class == 1) {
          object_rgb[i] = static_cast<std::uint8_t>(grey + p * (255 - grey));
          object_rgb[i + 1] = object_rgb[i + 2] = grey;
        } else if (o.object_class == 2) {
          object_rgb[i] = static_cast<std::uint8_t>(grey + p * (255 - grey));
          object_rgb[i + 1] = static_cast<std::uint8_t>(grey + p * (140 - grey));
          object_rgb[i + 2] = grey;
        } else {
          object_rgb[i] = object_rgb[i + 1] = object_rgb[i + 2] = grey;
        }
      }
    }
  }
  if (Status s = WritePng(prefix + ".temperature.png", width, height, 3, heat_rgb.data()); !s.ok()) return s;
  if (Status s = WritePfm(prefix + ".temperature.pfm", width, height, celsius); !s.ok()) return s;
  if (Status s = WritePng(prefix + ".objects.png", width, height, 3, object_rgb.data()); !s.ok()) return s;
  if (Status s = WritePfm(prefix + ".objects.pfm", width, height, probability); !s.ok()) return s;
  return WritePng(prefix + ".object_class.png", width, height, 1, object_class.data());
}

}  // namespace richmap::server
