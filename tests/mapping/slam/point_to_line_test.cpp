// Point-to-line refinement: down a corridor the wall ahead alone says how far the robot went,
// to a fraction of a cell; with no wall ahead the prior does, and the information says so.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "mapping/slam/point_to_line_matcher.h"

namespace richmap {
namespace {

// A 2.5 m wide corridor along x from x = -40; closed at x = `end_x` when `closed`.
LaserScan PlainCorridorScan(const Rigid2& pose, bool closed, double end_x = 20.0) {
  LaserScan scan;
  scan.angle_min_radians = -DegreesToRadians(135.0);
  scan.angle_increment_radians = DegreesToRadians(0.25);
  scan.max_range_meters = 30.0;
  scan.range_meters.resize(1081);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> walls = {{{-40, -1.25}, {60, -1.25}}, {{-40, 1.25}, {60, 1.25}}};
  if (closed) walls.push_back({{end_x, -1.25}, {end_x, 1.25}});
  for (std::size_t i = 0; i < scan.range_meters.size(); ++i) {
    const double a = pose.theta_radians + scan.BeamAngleRadians(i);
    const Eigen::Vector2d d(std::cos(a), std::sin(a)), o = pose.translation();
    double best = 1e9;
    for (const auto& [p, q] : walls) {
      const Eigen::Vector2d e = q - p, w = p - o;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den, u = (w.x() * d.y() - w.y() * d.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    scan.range_meters[i] = static_cast<float>(best <= 30.0 ? best : 31.0);  // past the maximum: no return
  }
  return scan;
}

Eigen::Matrix3d Prior(double sigma_meters, double sigma_radians) {
  return Eigen::Vector3d(1 / (sigma_meters * sigma_meters), 1 / (sigma_meters * sigma_meters), 1 / (sigma_radians * sigma_radians))
      .asDiagonal();
}

TEST_CASE("Point to line: a wall 20 m ahead fixes a 1.5 cm step down a corridor that a grid cell cannot", "[mapping][slam]") {
  ReferencePoints reference;
  reference.Add(SurfaceOf(PlainCorridorScan(Rigid2{}, true), 30.0), Rigid2{});
  const Rigid2 truth{0.015, 0.0, 0.0};
  // Started and pulled where the robot was before (as a stalled estimate would be).
  const PointToLineResult r = MatchPointToLine(reference, PlainCorridorScan(truth, true), Rigid2{}, Rigid2{},
                                               Prior(0.03, DegreesToRadians(1.0)), PointToLineOptions{});
  CHECK(r.pose.x_meters == Approx(truth.x_meters).margin(0.003));
  CHECK(std::abs(r.pose.y_meters) < 0.002);
  CHECK(std::abs(r.pose.theta_radians) < DegreesToRadians(0.05));
  CHECK(r.paired > 0.5 * r.used);
}

TEST_CASE("Point to line: with no wall ahead the prior says how far, and the information says the corridor holds only across",
          "[mapping][slam]") {
  ReferencePoints reference;
  reference.Add(SurfaceOf(PlainCorridorScan(Rigid2{}, false), 30.0), Rigid2{});
  const Rigid2 truth{0.015, 0.0, 0.0};
  const Rigid2 kept_speed{0.012, 0.0, 0.0};  // where the robot's speed would have taken it
  const PointToLineResult r = MatchPointToLine(reference, PlainCorridorScan(truth, false), Rigid2{0.0, 0.01, 0.0}, kept_speed,
                                               Prior(0.03, DegreesToRadians(1.0)), PointToLineOptions{});
  CHECK(r.pose.x_meters == Approx(kept_speed.x_meters).margin(0.001));
  CHECK(std::abs(r.pose.y_meters) < 0.002);  // across, the walls hold it
  CHECK(r.information(0, 0) < 1e-3 * r.information(1, 1));
}

TEST_CASE("Point to line: returns that lie on no surface get no normal", "[mapping][slam]") {
  LaserScan scattered = PlainCorridorScan(Rigid2{}, true);
  // Foliage: each return at a range unrelated to its neighbours'.
  std::uint32_t state = 12345;
  for (float& r : scattered.range_meters) {
    state = state * 1664525u + 1013904223u;
    r = 1.0f + 9.0f * static_cast<float>(state >> 8) / static_cast<float>(1u << 24);
  }
  CHECK(SurfaceOf(scattered, 30.0).points.size() < scattered.range_meters.size() / 20);
  CHECK(SurfaceOf(PlainCorridorScan(Rigid2{}, true), 30.0).points.size() > 900);
}

TEST_CASE("Point to line: a wall half a metre away gets its true normal through centimetre range noise", "[mapping][slam]") {
  // Close to the laser three beams either side span a few millimetres, and 1 cm of range
  // noise tilts a line fitted to them at random.
  LaserScan scan = PlainCorridorScan(Rigid2{0.0, 0.75, 0.0}, false);
  std::uint32_t state = 777;
  for (float& r : scan.range_meters) {
    state = state * 1664525u + 1013904223u;
    r += 0.01f * (static_cast<float>(state >> 8) / static_cast<float>(1u << 24) - 0.5f) * 2.0f;
  }
  const SurfacePoints surface = SurfaceOf(scan, 30.0);
  int near = 0;
  double worst_degrees = 0.0;
  for (std::size_t i = 0; i < surface.points.size(); ++i) {
    if (surface.points[i].norm() > 1.0) continue;  // the near wall, 0.5 m to the left
    ++near;
    worst_degrees = std::max(worst_degrees, RadiansToDegrees(std::acos(std::min(1.0, std::abs(surface.normals[i].y())))));
  }
  INFO(near << " near points, worst normal off by " << worst_degrees << " degrees");
  CHECK(near > 100);
  CHECK(worst_degrees < 5.0);
}

TEST_CASE("Point to line: a direction held by a return or two is left to the speed", "[mapping][slam]") {
  // A plain corridor, and one face across it 8 m ahead, 0.1 m wide, whose two returns sit
  // 1 cm from where the reference has them (a niche's edge, seen from a little further on).
  ReferencePoints reference;
  reference.Add(SurfaceOf(PlainCorridorScan(Rigid2{}, false), 30.0), Rigid2{});
  SurfacePoints edge;
  const Rigid2 truth{0.015, 0.0, 0.0};
  const LaserScan scan = PlainCorridorScan(truth, false);
  // The edge's reference points: at the scan's two returns nearest 8 m ahead on the left
  // wall, 1 cm further on.
  std::vector<std::pair<double, Eigen::Vector2d>> ahead;
  for (std::size_t i = 0; i < scan.beam_count(); ++i) {
    const double a = scan.BeamAngleRadians(i), r = scan.range_meters[i];
    const Eigen::Vector2d p = truth * Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    if (r < 30.0 && p.y() > 0.0) ahead.emplace_back(std::abs(p.x() - 8.0), p);
  }
  std::sort(ahead.begin(), ahead.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  int added = 0;
  for (std::size_t i = 0; i < ahead.size() && added < 2; ++i, ++added) {
    edge.points.push_back(ahead[i].second + Eigen::Vector2d(0.01, 0.0));
    edge.normals.emplace_back(1.0, 0.0);
  }
  REQUIRE(added == 2);
  reference.Add(edge, Rigid2{});
  const Rigid2 kept_speed{0.015, 0.0, 0.0};
  PointToLineOptions options;
  const PointToLineResult left = MatchPointToLine(reference, scan, kept_speed, kept_speed, Prior(0.03, DegreesToRadians(1.0)), options);
  options.degenerate_below_points = 0.0;
  const PointToLineResult pulled = MatchPointToLine(reference, scan, kept_speed, kept_speed, Prior(0.03, DegreesToRadians(1.0)), options);
  INFO("left to the speed: x " << left.pose.x_meters << ", pulled by the edge: x " << pulled.pose.x_meters);
  CHECK(left.pose.x_meters == Approx(kept_speed.x_meters).margin(0.001));
  CHECK(pulled.pose.x_meters > kept_speed.x_meters + 0.003);  // the two returns outweigh the speed
  CHECK(left.information(0, 0) < 1e-6 * left.information(1, 1));
  CHECK(std::abs(left.pose.y_meters) < 0.002);
}

}  // namespace
}  // namespace richmap
