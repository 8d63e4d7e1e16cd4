#include "server/plan/plan_input.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

namespace richmap::server {
namespace {

constexpr std::uint8_t kUnknownGrey = 205;
constexpr std::int64_t kMaxCells = 64ll * 1024 * 1024;  // 400 x 400 m at 5 cm; more is not a building

StatusOr<std::string> ReadWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(path + ": cannot open");
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// The header's whitespace-separated fields, skipping '#' comments; `at` ends after the one
// whitespace byte that separates the header from the data.
StatusOr<std::vector<std::string>> HeaderFields(const std::string& bytes, int count, std::size_t* at, const std::string& path) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (static_cast<int>(fields.size()) < count) {
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    if (i < bytes.size() && bytes[i] == '#') {
      while (i < bytes.size() && bytes[i] != '\n') ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    if (start == i) return Status::Error(path + ": the header ends early");
    fields.push_back(bytes.substr(start, i - start));
  }
  if (i >= bytes.size()) return Status::Error(path + ": no data after the header");
  *at = i + 1;
  return fields;
}

StatusOr<int> PositiveInt(const std::string& text, const std::string& path, const char* what) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v <= 0 || v > 1 << 20) return Status::Error(path + ": the " + std::string(what) + " '" + text + "' is not a valid size");
  return static_cast<int>(v);
}

Status ReadYaml(const std::string& path, GridGeometry* g, std::string* image) {
  StatusOr<std::string> text = ReadWhole(path);
  if (!text.ok()) return text.status();
  std::istringstream lines(*text);
  std::string line;
  bool resolution = false, origin = false;
  while (std::getline(lines, line)) {
    if (line.rfind("image:", 0) == 0) {
      *image = line.substr(6);
      image->erase(0, image->find_first_not_of(" \t"));
      image->erase(image->find_last_not_of(" \t\r") + 1);
    } else if (line.rfind("resolution:", 0) == 0) {
      char* end = nullptr;
      g->resolution_meters = std::strtod(line.c_str() + 11, &end);
      resolution = std::isfinite(g->resolution_meters) && g->resolution_meters >= 0.005 && g->resolution_meters <= 1.0;
    } else if (line.rfind("origin:", 0) == 0) {
      const std::size_t open = line.find('['), comma = line.find(',');
      if (open == std::string::npos || comma == std::string::npos) continue;
      char* end = nullptr;
      g->origin_x_meters = std::strtod(line.c_str() + open + 1, &end);
      g->origin_y_meters = std::strtod(line.c_str() + comma + 1, &end);
      origin = std::isfinite(g->origin_x_meters) && std::isfinite(g->origin_y_meters) && std::abs(g->origin_x_meters) < 1e6 &&
               std::abs(g->origin_y_meters) < 1e6;
    }
  }
  if (!resolution) return Status::Error(path + ": no plausible 'resolution:' (metres per cell, 0.005..1)");
  if (!origin) return Status::Error(path + ": no plausible 'origin: [x, y, yaw]'");
  if (image->empty()) return Status::Error(path + ": no 'image:'");
  return Status::Ok();
}

// A JSON file that may be absent: when present it is parsed and handed to `use`; a parse
// error, or anything `use` throws on (a missing key, a bad value), names the file.
Status ReadOptionalJson(const std::string& path, const std::function<void(const nlohmann::json&)>& use) {
  if (!std::ifstream(path).good()) return Status::Ok();
  StatusOr<std::string> text = ReadWhole(path);
  if (!text.ok()) return text.status();
  try {
    use(nlohmann::json::parse(*text));
  } catch (const std::exception& e) {
    return Status::Error(path + ": " + e.what());
  }
  return Status::Ok();
}

}  // namespace

PlanInput PlanInputFromSnapshot(const MapSnapshot& snapshot) {
  PlanInput input;
  const GridImage occupancy = RenderOccupancy(snapshot.occupancy, kUnknownGrey);
  input.rasters.geometry = occupancy.geometry;
  input.rasters.occupancy = occupancy.pixels;
  const GridGeometry& g = occupancy.geometry;
  input.rasters.celsius.assign(static_cast<std::size_t>(std::max(0, g.width_cells)) * static_cast<std::size_t>(std::max(0, g.height_cells)),
                               std::numeric_limits<float>::quiet_NaN());
  if (g.width_cells > 0 && g.height_cells > 0) {
    const Eigen::Vector2i cell0 = snapshot.temperature.CellOf(g.CellCenter(0, 0));
    for (int row = 0; row < g.height_cells; ++row) {
      const int cy = cell0.y() + (g.height_cells - 1 - row);  // top row north
      for (int column = 0; column < g.width_cells; ++column) {
        const TemperatureCell& t = snapshot.temperature.Get(Eigen::Vector2i(cell0.x() + column, cy));
        if (t.known()) input.rasters.celsius[static_cast<std::size_t>(row) * g.width_cells + column] = t.celsius;
      }
    }
  }
  input.objects = snapshot.objects;
  input.removed = snapshot.removed_objects;
  input.path_meters = snapshot.path_meters;
  input.version = snapshot.version;
  input.stamp_seconds = snapshot.stamp_seconds;
  return input;
}

StatusOr<PlanInput> LoadPlanInput(const std::string& prefix) {
  PlanInput input;
  GridGeometry& g = input.rasters.geometry;
  std::string image;
  if (Status s = ReadYaml(prefix + ".yaml", &g, &image); !s.ok()) return s;
  // map_server resolves the image beside the YAML.
  const std::size_t slash = prefix.find_last_of('/');
  const std::string pgm_path = (image[0] == '/' || slash == std::string::npos) ? image : prefix.substr(0, slash + 1) + image;
  StatusOr<std::string> pgm = ReadWhole(pgm_path);
  if (!pgm.ok()) return pgm.status();
  std::size_t at = 0;
  StatusOr<std::vector<std::string>> header = HeaderFields(*pgm, 4, &at, pgm_path);
  if (!header.ok()) return header.status();
  if ((*header)[0] != "P5") return Status::Error(pgm_path + ": not a binary PGM (P5)");
  StatusOr<int> width = PositiveInt((*header)[1], pgm_path, "width");
  StatusOr<int> height = PositiveInt((*header)[2], pgm_path, "height");
  if (!width.ok()) return width.status();
  if (!height.ok()) return height.status();
  if ((*header)[3] != "255") return Status::Error(pgm_path + ": only 8-bit PGM (maxval 255) is read");
  if (static_cast<std::int64_t>(*width) * *height > kMaxCells) return Status::Error(pgm_path + ": larger than a plan is drawn of");
  const std::size_t cells = static_cast<std::size_t>(*width) * static_cast<std::size_t>(*height);
  if (pgm->size() - at < cells) return Status::Error(pgm_path + ": truncated (" + std::to_string(pgm->size() - at) + " of " + std::to_string(cells) + " bytes)");
  g.width_cells = *width;
  g.height_cells = *height;
  input.rasters.occupancy.assign(pgm->begin() + static_cast<std::ptrdiff_t>(at), pgm->begin() + static_cast<std::ptrdiff_t>(at + cells));

  // The temperature layer is optional (a laser-only map), but when present it must fit.
  const std::string pfm_path = prefix + ".temperature.pfm";
  if (std::ifstream(pfm_path).good()) {
    StatusOr<std::string> pfm = ReadWhole(pfm_path);
    if (!pfm.ok()) return pfm.status();
    StatusOr<std::vector<std::string>> fields = HeaderFields(*pfm, 4, &at, pfm_path);
    if (!fields.ok()) return fields.status();
    if ((*fields)[0] != "Pf") return Status::Error(pfm_path + ": not a grey PFM (Pf)");
    if ((*fields)[1] != std::to_string(*width) || (*fields)[2] != std::to_string(*height)) {
      return Status::Error(pfm_path + ": " + (*fields)[1] + "x" + (*fields)[2] + " does not match the occupancy's " + std::to_string(*width) + "x" + std::to_string(*height));
    }
    char* end = nullptr;
    const double endian = std::strtod((*fields)[3].c_str(), &end);
    if (!(endian < 0.0)) return Status::Error(pfm_path + ": only little-endian PFM (negative scale) is read");
    if (pfm->size() - at < cells * sizeof(float)) return Status::Error(pfm_path + ": truncated");
    input.rasters.celsius.resize(cells);
    for (int row = 0; row < *height; ++row) {  // PFM rows run bottom to top
      std::memcpy(input.rasters.celsius.data() + static_cast<std::size_t>(*height - 1 - row) * *width,
                  pfm->data() + at + static_cast<std::size_t>(row) * *width * sizeof(float), *width * sizeof(float));
    }
    for (float& c : input.rasters.celsius) {
      if (!std::isfinite(c) || c < -100.0f || c > 2000.0f) c = std::numeric_limits<float>::quiet_NaN();
    }
  }

  Status objects = ReadOptionalJson(prefix + ".instances.json", [&](const nlohmann::json& j) {
      auto instance = [&](const nlohmann::json& o) {
        ObjectInstance i;
        i.object_class = ObjectClassFromString(o.at("class").get<std::string>());
        if (i.object_class == ObjectClass::kNone) throw std::runtime_error("unknown class '" + o.at("class").get<std::string>() + "'");
        i.position_meters = {o.at("x_meters").get<double>(), o.at("y_meters").get<double>()};
        if (!i.position_meters.allFinite()) throw std::runtime_error("a position is not finite");
        i.id = o.at("id").get<int>();
        i.confidence = o.value("confidence", 0.0);
        i.extent_meters = o.value("extent_meters", 0.0);
        i.cells = o.value("cells", 0);
        i.first_seen_seconds = o.value("first_seen_seconds", 0.0);
        i.last_seen_seconds = o.value("last_seen_seconds", 0.0);
        return i;
      };
      for (const nlohmann::json& o : j.at("instances")) input.objects.push_back(instance(o));
      for (const nlohmann::json& o : j.value("removed", nlohmann::json::array())) {
        input.removed.push_back({instance(o), o.value("removed_seconds", 0.0)});
        input.stamp_seconds = std::max(input.stamp_seconds, input.removed.back().removed_seconds);
      }
      for (const ObjectInstance& o : input.objects) input.stamp_seconds = std::max(input.stamp_seconds, o.last_seen_seconds);
  });
  if (!objects.ok()) return objects;
  Status path = ReadOptionalJson(prefix + ".path.json", [&](const nlohmann::json& parsed) {
      const double stamp = parsed.value("stamp_seconds", 0.0);
      if (std::isfinite(stamp)) input.stamp_seconds = std::max(input.stamp_seconds, stamp);
      for (const nlohmann::json& p : parsed.at("poses")) {
        const Eigen::Vector2d point(p.at(0).get<double>(), p.at(1).get<double>());
        if (!point.allFinite()) throw std::runtime_error("a pose is not finite");
        input.path_meters.push_back(point);
      }
  });
  if (!path.ok()) return path;
  return input;
}

Status WritePathJson(const std::vector<Eigen::Vector2d>& path_meters, double stamp_seconds, const std::string& prefix) {
  nlohmann::json poses = nlohmann::json::array();
  for (const Eigen::Vector2d& p : path_meters) poses.push_back({p.x(), p.y()});
  std::ofstream out(prefix + ".path.json");
  out << nlohmann::json{{"frame", "map"}, {"units", "meters"}, {"stamp_seconds", stamp_seconds}, {"poses", poses}}.dump() << "\n";
  out.flush();
  return out ? Status::Ok() : Status::Error("cannot write " + prefix + ".path.json");
}

}  // namespace richmap::server
