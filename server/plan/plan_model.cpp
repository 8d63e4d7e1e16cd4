#include "server/plan/plan_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace richmap::server {
namespace {

// Contours run through the centres of a region's edge pixels, so at the grid's own resolution
// a wall one cell thick would trace to a polygon with no area. At twice the resolution the
// traced edge is a quarter cell inside the true one (1.25 cm on a 5 cm grid: 0.125 mm on paper
// at 1:100).
constexpr int kUpsample = 2;

std::vector<Region> RegionsOf(const cv::Mat& mask, const GridGeometry& g, double simplify_cells) {
  cv::Mat big;
  cv::resize(mask, big, cv::Size(), kUpsample, kUpsample, cv::INTER_NEAREST);
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(big, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  auto to_ring = [&](const std::vector<cv::Point>& contour) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(contour, simple, simplify_cells * kUpsample, true);
    Ring ring;
    for (const cv::Point& p : simple) {
      const double column = (p.x + 0.5) / kUpsample, row_from_top = (p.y + 0.5) / kUpsample;
      ring.emplace_back(g.origin_x_meters + column * g.resolution_meters,
                        g.origin_y_meters + (g.height_cells - row_from_top) * g.resolution_meters);
    }
    return ring;
  };
  std::vector<Region> regions;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    if (hierarchy[i][3] >= 0) continue;  // a hole: added with its outer ring
    Region region;
    region.rings.push_back(to_ring(contours[i]));
    for (int child = hierarchy[i][2]; child >= 0; child = hierarchy[static_cast<std::size_t>(child)][0]) {
      region.rings.push_back(to_ring(contours[static_cast<std::size_t>(child)]));
    }
    regions.push_back(std::move(region));
  }
  return regions;
}

}  // namespace

const std::vector<TemperatureBand>& TemperatureBands() {
  // Ambient walls stay black; the bands start where a commander starts to care (the console's
  // hot-zone alert is at 60 C).
  static const std::vector<TemperatureBand> bands = {
      {40.0f, 60.0f, 240, 200, 40, "40-60 °C"},
      {60.0f, 100.0f, 245, 130, 30, "60-100 °C"},
      {100.0f, 200.0f, 220, 40, 30, "100-200 °C"},
      {200.0f, std::numeric_limits<float>::infinity(), 140, 0, 120, "200 °C and above"},
  };
  return bands;
}

StatusOr<PlanModel> BuildPlanModel(const PlanInput& input, const PlanModelOptions& options) {
  const GridGeometry& g = input.rasters.geometry;
  const std::size_t cells = static_cast<std::size_t>(std::max(0, g.width_cells)) * static_cast<std::size_t>(std::max(0, g.height_cells));
  if (g.width_cells <= 0 || g.height_cells <= 0) return Status::Error("the map is empty: nothing to draw a plan of");
  if (!(g.resolution_meters > 0.0) || !std::isfinite(g.origin_x_meters) || !std::isfinite(g.origin_y_meters)) {
    return Status::Error("the map's geometry is not valid (resolution or origin)");
  }
  if (input.rasters.occupancy.size() != cells) return Status::Error("the occupancy raster does not match the map's size");
  if (!input.rasters.celsius.empty() && input.rasters.celsius.size() != cells) {
    return Status::Error("the temperature raster does not match the map's size");
  }
  PlanModel model;
  model.version = input.version;
  model.stamp_seconds = input.stamp_seconds;
  model.objects = input.objects;
  model.removed = input.removed;

  const cv::Mat occupancy(g.height_cells, g.width_cells, CV_8UC1, const_cast<std::uint8_t*>(input.rasters.occupancy.data()));
  cv::Mat wall = occupancy < options.occupied_below;
  cv::Mat known = occupancy != 205;
  cv::Rect seen = cv::boundingRect(known);
  if (seen.area() == 0) seen = cv::Rect(0, 0, g.width_cells, g.height_cells);
  model.min_meters = {g.origin_x_meters + seen.x * g.resolution_meters,
                      g.origin_y_meters + (g.height_cells - seen.y - seen.height) * g.resolution_meters};
  model.max_meters = {g.origin_x_meters + (seen.x + seen.width) * g.resolution_meters,
                      g.origin_y_meters + (g.height_cells - seen.y) * g.resolution_meters};
  model.walls = RegionsOf(wall, g, options.simplify_cells);

  model.bands.resize(TemperatureBands().size());
  if (!input.rasters.celsius.empty()) {
    const cv::Mat celsius(g.height_cells, g.width_cells, CV_32FC1, const_cast<float*>(input.rasters.celsius.data()));
    for (std::size_t b = 0; b < TemperatureBands().size(); ++b) {
      const TemperatureBand& band = TemperatureBands()[b];
      cv::Mat in_band = (celsius >= band.from_celsius) & (celsius < band.to_celsius) & wall;  // NaN compares false
      model.bands[b] = RegionsOf(in_band, g, options.simplify_cells);
    }
    // A hot wall seen in pieces (a door, cells never hit) is one zone to a commander: hot
    // cells within merge_meters of each other join, and the zone is outlined by the convex
    // hull of its cells, a cell wider all round.
    cv::Mat hot = celsius >= options.hot_zone_celsius;
    const int reach = std::max(1, static_cast<int>(std::lround(options.hot_zone_merge_meters / g.resolution_meters)));
    cv::Mat joined;
    cv::dilate(hot, joined, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * reach + 1, 2 * reach + 1)));
    cv::Mat labels;
    const int count = cv::connectedComponents(joined, labels, 8, CV_32S);
    std::vector<PlanHotZone> zones(static_cast<std::size_t>(std::max(0, count)));
    std::vector<double> sums(zones.size(), 0.0);
    std::vector<int> counts(zones.size(), 0);
    std::vector<std::vector<cv::Point2f>> corners(zones.size());
    for (PlanHotZone& zone : zones) zone.peak_celsius = -std::numeric_limits<float>::infinity();
    for (int row = 0; row < g.height_cells; ++row) {
      const int* l = labels.ptr<int>(row);
      const float* c = celsius.ptr<float>(row);
      const std::uint8_t* h = hot.ptr<std::uint8_t>(row);
      for (int column = 0; column < g.width_cells; ++column) {
        if (!h[column] || l[column] <= 0) continue;
        const std::size_t z = static_cast<std::size_t>(l[column]);
        sums[z] += c[column];
        ++counts[z];
        if (c[column] > zones[z].peak_celsius) {
          zones[z].peak_celsius = c[column];
          zones[z].peak_meters = {g.origin_x_meters + (column + 0.5) * g.resolution_meters,
                                  g.origin_y_meters + (g.height_cells - row - 0.5) * g.resolution_meters};
        }
        for (int dy : {-1, 2}) {
          for (int dx : {-1, 2}) corners[z].emplace_back(static_cast<float>(column + dx), static_cast<float>(row + dy));
        }
      }
    }
    for (std::size_t z = 1; z < zones.size(); ++z) {
      if (counts[z] < 3) continue;
      zones[z].mean_celsius = static_cast<float>(sums[z] / counts[z]);
      std::vector<cv::Point2f> hull;
      cv::convexHull(corners[z], hull);
      Ring ring;
      for (const cv::Point2f& p : hull) {
        ring.emplace_back(g.origin_x_meters + p.x * g.resolution_meters, g.origin_y_meters + (g.height_cells - p.y) * g.resolution_meters);
      }
      zones[z].outline.rings.push_back(std::move(ring));
      model.hot_zones.push_back(std::move(zones[z]));
    }
    std::sort(model.hot_zones.begin(), model.hot_zones.end(),
              [](const PlanHotZone& a, const PlanHotZone& b) { return a.peak_celsius > b.peak_celsius; });
  }

  // The path, thinned to what shows on paper (5 cm off the driven line at most).
  if (input.path_meters.size() >= 2) {
    std::vector<cv::Point2f> path;
    for (const Eigen::Vector2d& p : input.path_meters) {
      if (std::isfinite(p.x()) && std::isfinite(p.y())) path.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
    std::vector<cv::Point2f> simple;
    if (path.size() >= 2) cv::approxPolyDP(path, simple, 0.05, false);
    // approxPolyDP drops the end of a path that ends where it began; the plan keeps it.
    if (!simple.empty() && simple.back() != path.back()) simple.push_back(path.back());
    for (const cv::Point2f& p : simple) model.path_meters.emplace_back(p.x, p.y);
  }
  return model;
}

}  // namespace richmap::server
