#pragma once
// The simulated world's truth about a point: the nearest standing wall and its temperature.

#include <algorithm>
#include <optional>

#include "drivers/simulator/scene.h"
#include "drivers/simulator/world.h"

namespace richmap::testing {

struct WallAtPoint {
  int wall_index = -1;
  double distance_meters = 0.0;
  double celsius = 0.0;
};

// The nearest standing wall within max_distance_meters of a point (map frame of the world).
inline std::optional<WallAtPoint> NearestWall(const sim::World& world, const sim::SceneState& state,
                                              const Eigen::Vector2d& point, double max_distance_meters) {
  WallAtPoint best;
  best.distance_meters = max_distance_meters;
  for (std::size_t w = 0; w < world.walls.size(); ++w) {
    if (!state.wall_standing[w]) continue;
    const auto& pts = world.walls[w].points;
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const Eigen::Vector2d e = pts[k] - pts[k - 1];
      const double u = std::clamp((point - pts[k - 1]).dot(e) / e.squaredNorm(), 0.0, 1.0);
      const double d = (pts[k - 1] + u * e - point).norm();
      if (d < best.distance_meters) {
        best = {static_cast<int>(w), d, state.wall_temperature_celsius[w]};
      }
    }
  }
  if (best.wall_index < 0) return std::nullopt;
  return best;
}

}  // namespace richmap::testing
