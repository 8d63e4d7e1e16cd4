#include "drivers/simulator/scene.h"

#include <algorithm>
#include <cmath>

namespace richmap::sim {
namespace {

// Ray–segment intersection; returns the ray parameter or a negative value.
double IntersectSegment(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                        const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        Eigen::Vector2d* normal) {
  const Eigen::Vector2d e = b - a;
  const double denom = d.x() * e.y() - d.y() * e.x();
  if (std::abs(denom) < 1e-12) return -1.0;
  const Eigen::Vector2d ao = a - o;
  const double t = (ao.x() * e.y() - ao.y() * e.x()) / denom;
  const double s = (ao.x() * d.y() - ao.y() * d.x()) / denom;
  if (t <= 1e-9 || s < 0.0 || s > 1.0) return -1.0;
  if (normal != nullptr) {
    Eigen::Vector2d n(-e.y(), e.x());
    n.normalize();
    if (n.dot(d) > 0.0) n = -n;
    *normal = n;
  }
  return t;
}

double IntersectDisc(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& c,
                     double radius, Eigen::Vector2d* normal) {
  const Eigen::Vector2d oc = o - c;
  const double b = oc.dot(d);
  const double cc = oc.squaredNorm() - radius * radius;
  const double disc = b * b - cc;
  if (disc < 0.0) return -1.0;
  const double root = std::sqrt(disc);
  double t = -b - root;
  if (t <= 1e-9) t = -b + root;  // origin inside the disc: the far side
  if (t <= 1e-9) return -1.0;
  if (normal != nullptr) *normal = (o + t * d - c) / radius;
  return t;
}

}  // namespace

SceneState EvaluateScene(const World& world, double time_seconds) {
  SceneState s;
  s.time_seconds = time_seconds;
  s.wall_standing.assign(world.walls.size(), true);
  s.wall_temperature_celsius.resize(world.walls.size());
  for (std::size_t i = 0; i < world.walls.size(); ++i) {
    s.wall_temperature_celsius[i] = world.walls[i].temperature_celsius;
  }
  s.object_present.resize(world.objects.size());
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    s.object_present[i] = world.objects[i].present_at_start;
  }
  for (const Event& e : world.events) {  // sorted by time
    if (e.time_seconds > time_seconds) break;
    switch (e.type) {
      case Event::Type::kHeat:
        for (int w : e.wall_indices) {
          const double from = s.wall_temperature_celsius[w];
          const double progress =
              e.ramp_seconds <= 0.0 ? 1.0
                                    : std::min(1.0, (time_seconds - e.time_seconds) / e.ramp_seconds);
          s.wall_temperature_celsius[w] = from + (e.temperature_celsius - from) * progress;
        }
        break;
      case Event::Type::kCollapseWall:
        for (int w : e.wall_indices) s.wall_standing[w] = false;
        break;
      case Event::Type::kRemoveObject:
        s.object_present[e.object_index] = false;
        break;
      case Event::Type::kAddObject:
        s.object_present[e.object_index] = true;
        break;
    }
  }
  return s;
}

SceneGeometry::SceneGeometry(const World& world, const SceneState& state) {
  for (std::size_t w = 0; w < world.walls.size(); ++w) {
    if (!state.wall_standing[w]) continue;
    const auto& p = world.walls[w].points;
    for (std::size_t i = 1; i < p.size(); ++i) {
      segments_.push_back({p[i - 1], p[i], static_cast<int>(w)});
    }
  }
  for (std::size_t o = 0; o < world.objects.size(); ++o) {
    if (!state.object_present[o]) continue;
    discs_.push_back({world.objects[o].position_meters, world.objects[o].radius_meters,
                      static_cast<int>(o)});
  }
}

void SceneGeometry::CastAll(const Eigen::Vector2d& origin, const Eigen::Vector2d& d,
                            double max_distance_meters, std::vector<RayHit>* hits) const {
  hits->clear();
  Eigen::Vector2d normal;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    const double t = IntersectSegment(origin, d, s.a, s.b, &normal);
    if (t > 0.0 && t <= max_distance_meters) {
      hits->push_back({t, s.wall, -1, normal});
    }
  }
  for (const Disc& c : discs_) {
    const double t = IntersectDisc(origin, d, c.center, c.radius, &normal);
    if (t > 0.0 && t <= max_distance_meters) hits->push_back({t, -1, c.object, normal});
  }
  std::sort(hits->begin(), hits->end(),
            [](const RayHit& a, const RayHit& b) { return a.distance_meters < b.distance_meters; });
}

}  // namespace richmap::sim
