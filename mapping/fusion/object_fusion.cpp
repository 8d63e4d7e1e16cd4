#include "mapping/fusion/object_fusion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace richmap {

ObjectObservations FuseObjects(const LaserScan& scan, const std::vector<Detection>& detections,
                               const BeamProjector& projector, double object_depth_meters) {
  ObjectObservations observations;
  const Rigid2 robot_from_laser = RobotFromLaser(scan);
  const std::vector<ProjectedBeam> beams = projector.Project(scan);
  // A box is a rectangle around the object: beside a bottle it also covers the wall behind.
  // The object is the nearest thing in its box, so only beams within object_depth_meters of
  // the box's nearest beam are the object; the rest see background.
  std::vector<double> nearest(detections.size(), std::numeric_limits<double>::infinity());
  for (const ProjectedBeam& b : beams) {
    if (!b.visible) continue;
    for (std::size_t d = 0; d < detections.size(); ++d) {
      if (detections[d].box_pixels.contains(cv::Point2d(b.pixel.x(), b.pixel.y()))) {
        nearest[d] = std::min(nearest[d], static_cast<double>(scan.range_meters[b.beam]));
      }
    }
  }
  for (const ProjectedBeam& b : beams) {
    if (!b.visible) continue;
    const double r = scan.range_meters[b.beam];
    ObjectClass object_class = ObjectClass::kNone;
    float best = -1.0f;
    for (std::size_t d = 0; d < detections.size(); ++d) {
      const Detection& detection = detections[d];
      if (detection.score > best && r <= nearest[d] + object_depth_meters &&
          detection.box_pixels.contains(cv::Point2d(b.pixel.x(), b.pixel.y()))) {
        best = detection.score;
        object_class = detection.object_class;
      }
    }
    const Eigen::Vector2d point = robot_from_laser * scan.PointInLaser(static_cast<std::size_t>(b.beam));
    observations.push_back({point.cast<float>(), object_class});
  }
  return observations;
}

Status InstanceOptions::Validate() const {
  if (!(min_probability > 0.0f && min_probability <= 1.0f)) return Status::Error("instances.min_probability: must be in (0, 1]");
  if (!(min_observations >= 1.0f)) return Status::Error("instances.min_observations: must be >= 1");
  if (min_cells < 1) return Status::Error("instances.min_cells: must be >= 1");
  if (!(max_extent_meters > 0.0)) return Status::Error("instances.max_extent_meters: must be > 0");
  if (!(merge_distance_meters >= 0.0)) return Status::Error("instances.merge_distance_meters: must be >= 0");
  return Status::Ok();
}

std::vector<ObjectInstance> ExtractInstances(const ObjectGrid& grid, const InstanceOptions& options) {
  auto is_object = [&](const ObjectCell& c) {
    return c.observations >= options.min_observations && c.probability() > options.min_probability &&
           c.object_class != 0;
  };
  std::set<std::pair<int, int>> visited;
  std::vector<ObjectInstance> instances;
  const Eigen::Vector2i t0 = grid.min_tile(), n = grid.tile_count();
  constexpr int kTile = ObjectGrid::kTileSize;
  for (int ty = t0.y(); ty < t0.y() + n.y(); ++ty) {
    for (int tx = t0.x(); tx < t0.x() + n.x(); ++tx) {
      if (grid.FindTile(tx, ty) == nullptr) continue;
      for (int i = 0; i < kTile * kTile; ++i) {
        const Eigen::Vector2i seed(tx * kTile + i % kTile, ty * kTile + i / kTile);
        const ObjectCell& s = grid.Get(seed);
        if (!is_object(s) || visited.count({seed.x(), seed.y()})) continue;
        // Flood fill one instance of the seed's class.
        std::vector<Eigen::Vector2i> stack{seed}, members;
        visited.insert({seed.x(), seed.y()});
        double probability = 0.0;
        while (!stack.empty()) {
          const Eigen::Vector2i c = stack.back();
          stack.pop_back();
          members.push_back(c);
          probability += grid.Get(c).probability();
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const Eigen::Vector2i q = c + Eigen::Vector2i(dx, dy);
              const ObjectCell& qc = grid.Get(q);
              if (visited.count({q.x(), q.y()}) || !is_object(qc) || qc.object_class != s.object_class) continue;
              visited.insert({q.x(), q.y()});
              stack.push_back(q);
            }
          }
        }
        ObjectInstance instance;
        instance.object_class = static_cast<ObjectClass>(s.object_class);
        for (const auto& m : members) instance.position_meters += grid.CellCenter(m);
        instance.position_meters /= members.size();
        for (const auto& m : members) {
          instance.extent_meters = std::max(instance.extent_meters, (grid.CellCenter(m) - instance.position_meters).norm());
        }
        instance.confidence = probability / members.size();
        instance.cells = static_cast<int>(members.size());
        instances.push_back(instance);
      }
    }
  }
  // Merge same-class fragments, weighting by cells, until none are close.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t a = 0; a < instances.size() && !merged; ++a) {
      for (std::size_t b = a + 1; b < instances.size() && !merged; ++b) {
        ObjectInstance& x = instances[a];
        const ObjectInstance& y = instances[b];
        if (x.object_class != y.object_class ||
            (x.position_meters - y.position_meters).norm() > options.merge_distance_meters) {
          continue;
        }
        const double wx = x.cells, wy = y.cells;
        const Eigen::Vector2d center = (wx * x.position_meters + wy * y.position_meters) / (wx + wy);
        x.extent_meters = std::max((x.position_meters - center).norm() + x.extent_meters,
                                   (y.position_meters - center).norm() + y.extent_meters);
        x.confidence = (wx * x.confidence + wy * y.confidence) / (wx + wy);
        x.position_meters = center;
        x.cells += y.cells;
        instances.erase(instances.begin() + static_cast<long>(b));
        merged = true;
      }
    }
  }
  std::vector<ObjectInstance> kept;
  for (const ObjectInstance& i : instances) {
    if (i.cells >= options.min_cells && i.extent_meters <= options.max_extent_meters) kept.push_back(i);
  }
  return kept;
}

}  // namespace richmap
