#include "mapping/slam/rbpf_slam.h"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "tests/support/room_scan.h"

namespace richmap {
namespace {

using testing::RoomScan;

TEST_CASE("MotionModel samples have the increment as mean and the configured spread", "[mapping][slam]") {
  const MotionModel model(MotionModelOptions{});
  const Rigid2 increment{0.5, 0.0, 0.2};
  const Eigen::Vector3d sigma = model.Sigmas(increment);
  CHECK(sigma.x() == Approx(0.1 * 0.5 + 0.1 * 0.2 + 1e-4));
  CHECK(sigma.z() == Approx(0.2 * 0.2 + 0.2 * 0.5 + 1e-4));
  std::mt19937_64 rng(3);
  const int n = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Rigid2 d = model.Sample(Rigid2{}, increment, rng);
    const Eigen::Vector3d v(d.x_meters, d.y_meters, d.theta_radians);
    sum += v;
    sum2 += v.cwiseProduct(v);
  }
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Vector3d sd = (sum2 / n - mean.cwiseProduct(mean)).cwiseSqrt();
  CHECK(mean.z() == Approx(0.2).margin(0.003));
  CHECK(sd.z() == Approx(sigma.z()).epsilon(0.03));
  CHECK(std::hypot(mean.x(), mean.y()) == Approx(0.5).margin(0.01));
  CHECK(model.LogLikelihood(Rigid2{}, increment, Rigid2{} * increment) == Approx(0.0));
  CHECK(model.LogLikelihood(Rigid2{}, increment, Rigid2{0.6, 0.0, 0.2}) < -0.5);
}

TEST_CASE("ScanMatcher converges to the true pose from a perturbed one", "[mapping][slam]") {
  OccupancyGrid grid(0.05);
  for (int k = 0; k < 3; ++k) InsertScan(RoomScan(Rigid2{}), Rigid2{}, {}, &grid);
  const ScanMatcher matcher{ScanMatcherOptions{}};
  const Rigid2 truth{0.3, -0.2, 0.1};
  const PreparedScan scan = matcher.Prepare(RoomScan(truth), 0.05);
  for (const Rigid2 start : {Rigid2{0.4, -0.1, 0.15}, Rigid2{0.2, -0.3, 0.05}, Rigid2{0.35, -0.15, 0.06}}) {
    const MatchResult m = matcher.Optimize(grid, scan, start);
    CHECK(m.pose.x_meters == Approx(truth.x_meters).margin(0.02));
    CHECK(m.pose.y_meters == Approx(truth.y_meters).margin(0.02));
    CHECK(m.pose.theta_radians == Approx(truth.theta_radians).margin(DegreesToRadians(0.5)));
    CHECK(m.matched_beams > 300);
  }
}

TEST_CASE("CorrelativeMatcher finds a motion of 1 m and 35 degrees with no prior", "[mapping][slam]") {
  OccupancyGrid grid(0.05);
  InsertScan(RoomScan(Rigid2{}), Rigid2{}, {}, &grid);
  const ScanMatcher matcher{ScanMatcherOptions{}};
  const CorrelativeMatcher correlative{CorrelativeMatcherOptions{}};
  const Rigid2 truth{0.8, -0.6, DegreesToRadians(35.0)};
  const CorrelativeResult r = correlative.Match(grid, matcher.Prepare(RoomScan(truth), 0.05), Rigid2{});
  CHECK(r.pose.x_meters == Approx(truth.x_meters).margin(0.06));
  CHECK(r.pose.y_meters == Approx(truth.y_meters).margin(0.06));
  CHECK(r.pose.theta_radians == Approx(truth.theta_radians).margin(DegreesToRadians(0.6)));
}

// A 2.5 m wide corridor along x, closed at x = 6, with door niches every 4 m on its north
// wall: seen from inside, matches a whole niche spacing apart fit nearly alike.
LaserScan CorridorScan(const Rigid2& pose) {
  LaserScan scan;
  scan.angle_min_radians = -M_PI / 2;
  scan.angle_increment_radians = M_PI / 180;
  scan.max_range_meters = 30.0;
  scan.range_meters.resize(181);
  auto hit = [](const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d e = b - a;
    const double den = d.x() * e.y() - d.y() * e.x();
    if (std::abs(den) < 1e-12) return 1e9;
    const Eigen::Vector2d w = a - o;
    const double t = (w.x() * e.y() - w.y() * e.x()) / den, u = (w.x() * d.y() - w.y() * d.x()) / den;
    return (t > 0 && u >= 0 && u <= 1) ? t : 1e9;
  };
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> walls = {{{-30, -1.25}, {6, -1.25}}, {{6, -1.25}, {6, 1.25}}};
  for (double x = -30; x < 6; x += 4) {
    walls.push_back({{x, 1.25}, {x + 3, 1.25}});      // wall
    walls.push_back({{x + 3, 1.25}, {x + 3, 1.75}});  // niche
    walls.push_back({{x + 3, 1.75}, {x + 4, 1.75}});
    walls.push_back({{x + 4, 1.75}, {x + 4, 1.25}});
  }
  for (int i = 0; i < 181; ++i) {
    const double a = pose.theta_radians + scan.BeamAngleRadians(i);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = 1e9;
    for (const auto& [p, q] : walls) best = std::min(best, hit(pose.translation(), d, p, q));
    scan.range_meters[i] = static_cast<float>(std::min(best, 29.0));
  }
  return scan;
}

TEST_CASE("MatchHessian: a corridor's walls hold the pose across it but not along it, and a room's hold both", "[mapping][slam][graph]") {
  const ScanMatcher matcher{ScanMatcherOptions{}};
  // A straight corridor 2.5 m wide and 60 m long, nothing at its ends within range.
  LaserScan corridor;
  corridor.angle_min_radians = -M_PI / 2;
  corridor.angle_increment_radians = M_PI / 360;
  corridor.max_range_meters = 30.0;
  corridor.range_meters.resize(361);
  for (int i = 0; i < 361; ++i) {
    const double s = std::sin(corridor.BeamAngleRadians(i));
    const double r = std::abs(s) > 1e-9 ? 1.25 / std::abs(s) : 1e9;
    corridor.range_meters[i] = r < 25.0 ? static_cast<float>(r) : corridor.no_return_meters;
  }
  // The map from readings along it, the scan from between them: the map's hit points are not
  // where this scan's beams land.
  OccupancyGrid corridor_map(0.05);
  for (const double x : {-1.2, -0.8, -0.35, 0.1, 0.55, 1.0}) InsertScan(corridor, Rigid2{x, 0.0, 0.0}, {}, &corridor_map);
  const Rigid2 between{0.33, 0.0, 0.0};
  const Eigen::Matrix3d along = MatchHessian(matcher, corridor_map, matcher.Prepare(corridor, 0.05), between);
  INFO("corridor Hessian\n" << along);
  CHECK(along(1, 1) > 0.0);
  CHECK(along(0, 0) < 0.02 * along(1, 1));

  OccupancyGrid room_map(0.05);
  for (int k = 0; k < 3; ++k) InsertScan(RoomScan(Rigid2{}), Rigid2{}, {}, &room_map);
  const Eigen::Matrix3d room = MatchHessian(matcher, room_map, matcher.Prepare(RoomScan(Rigid2{}), 0.05), Rigid2{});
  INFO("room Hessian\n" << room);
  const Eigen::Vector2d eigen = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(room.topLeftCorner<2, 2>()).eigenvalues();
  CHECK(eigen(0) > 0.2 * eigen(1));
  CHECK(room(2, 2) > 0.0);
}

TEST_CASE("Each level of the correlative pyramid bounds the 2^d block below it", "[mapping][slam]") {
  OccupancyGrid grid(0.05);
  for (double x : {-4.0, -3.0, -2.0}) InsertScan(CorridorScan(Rigid2{x, 0, 0}), Rigid2{x, 0, 0}, {}, &grid);
  const CorrelativeField field = CorrelativeMatcher{CorrelativeMatcherOptions{}}.BuildField(grid, Eigen::Vector2d(-2, 0));
  REQUIRE(field.levels.size() == 5);
  const cv::Mat& base = field.levels[0];
  int checked = 0;
  for (int d = 1; d < 5; ++d) {
    const int block = 1 << d;
    for (int y = 0; y < base.rows; y += 37) {
      for (int x = 0; x < base.cols; x += 41) {
        float expected = -1e30f;
        for (int dy = 0; dy < block && y + dy < base.rows; ++dy) {
          for (int dx = 0; dx < block && x + dx < base.cols; ++dx) expected = std::max(expected, base.at<float>(y + dy, x + dx));
        }
        CHECK(field.levels[d].at<float>(y, x) == expected);
        ++checked;
      }
    }
  }
  CHECK(checked > 100);
}

TEST_CASE("CorrelativeMatcher lists distinct hypotheses best first, and a split search finds the same best", "[mapping][slam]") {
  OccupancyGrid grid(0.05);
  for (double x : {-4.0, -3.0, -2.0}) InsertScan(CorridorScan(Rigid2{x, 0, 0}), Rigid2{x, 0, 0}, {}, &grid);
  const ScanMatcher matcher{ScanMatcherOptions{}};
  const CorrelativeMatcher correlative{CorrelativeMatcherOptions{}};
  const PreparedScan scan = matcher.Prepare(CorridorScan(Rigid2{-1, 0, 0}), 0.05);
  const Rigid2 prior{-2, 0, 0};
  const CorrelativeField field = correlative.BuildField(grid, prior.translation());
  const double separation_meters = 0.25, separation_radians = DegreesToRadians(8.0);
  const auto candidates = correlative.MatchCandidates(field, scan, prior, 1.3, DegreesToRadians(40.0), 4,
                                                      separation_meters, separation_radians);
  REQUIRE(candidates.size() == 4);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (i > 0) CHECK(candidates[i].score <= candidates[i - 1].score);
    for (std::size_t j = 0; j < i; ++j) {
      const bool apart = (candidates[i].pose.translation() - candidates[j].pose.translation()).norm() >= separation_meters ||
                         std::abs(candidates[i].pose.theta_radians - candidates[j].pose.theta_radians) >= separation_radians;
      CHECK(apart);
    }
  }
  // The best is the single-hypothesis search's, and the true pose.
  const CorrelativeResult single = correlative.Match(field, scan, prior, 1.3, DegreesToRadians(40.0));
  CHECK(single.score == Approx(candidates[0].score));
  CHECK(candidates[0].pose.x_meters == Approx(-1.0).margin(0.06));
  CHECK(candidates[0].pose.y_meters == Approx(0.0).margin(0.06));
  // Splitting the angles among three searches changes nothing about the best.
  const auto split = correlative.MatchCandidates(field, scan, prior, 1.3, DegreesToRadians(40.0), 4, separation_meters,
                                                 separation_radians, SequentialFor, 3);
  REQUIRE_FALSE(split.empty());
  CHECK(split[0].score == Approx(candidates[0].score));
  CHECK(split[0].pose.x_meters == Approx(candidates[0].pose.x_meters));
  CHECK(split[0].pose.theta_radians == Approx(candidates[0].pose.theta_radians));
}

TEST_CASE("ChooseHypothesis weighs fit against slipping sideways and changing speed", "[mapping][slam]") {
  const OccupancyGrid empty(0.05);
  const PreparedScan scan;
  const Rigid2 latest{2, 1, 0};
  const CorrelativeResult sideways{latest * Rigid2{0, 1.0, 0}, 0.90}, ahead{latest * Rigid2{1.0, 0, 0}, 0.85};
  HypothesisPenalties penalties{1.0, 0.1, 0.0};
  // A metre sideways costs 0.1: the straight metre ahead wins though it fits 5 % worse.
  ChosenHypothesis chosen = ChooseHypothesis({sideways, ahead}, empty, scan, latest, latest, penalties);
  CHECK(chosen.match.pose.x_meters == Approx(3.0));
  CHECK(chosen.value == Approx(0.85));
  // Without the slip term the better fit wins.
  penalties.lateral_per_square_meter = 0.0;
  CHECK(ChooseHypothesis({sideways, ahead}, empty, scan, latest, latest, penalties).match.pose.y_meters == Approx(2.0));
  // Two that fit alike, one where the robot's last speed would have taken it.
  const CorrelativeResult back{latest * Rigid2{-0.7, 0, 0}, 0.86};
  penalties.speed_per_square_meter = 0.02;
  chosen = ChooseHypothesis({back, ahead}, empty, scan, latest, latest * Rigid2{1.0, 0, 0}, penalties);
  CHECK(chosen.match.pose.x_meters == Approx(3.0));
  CHECK(ChooseHypothesis({}, empty, scan, latest, latest, penalties).value < -1e299);  // nothing to choose
}

TEST_CASE("SeeThroughFraction is zero where a scan was taken and counts the beams that would pass a wall", "[mapping][slam]") {
  OccupancyGrid grid(0.05);
  for (int k = 0; k < 3; ++k) InsertScan(CorridorScan(Rigid2{2, 0, 0}), Rigid2{2, 0, 0}, {}, &grid);
  const ScanMatcher matcher{ScanMatcherOptions{}};
  // Taken 3 m from the end wall; placed 1 m nearer it, the beams down the corridor end 1 m
  // past the wall. Placed 1 m farther, they stop short of it: nothing seen through.
  const PreparedScan scan = matcher.Prepare(CorridorScan(Rigid2{3, 0, 0}), 0.05);
  CHECK(SeeThroughFraction(grid, scan, Rigid2{3, 0, 0}) == Approx(0.0).margin(0.02));
  CHECK(SeeThroughFraction(grid, scan, Rigid2{4, 0, 0}) > 0.1);
  CHECK(SeeThroughFraction(grid, scan, Rigid2{2, 0, 0}) < 0.05);
  CHECK(SeeThroughFraction(OccupancyGrid(0.05), scan, Rigid2{4, 0, 0}) == 0.0);  // nothing mapped, nothing crossed
}

TEST_CASE("Resampling keeps weights normalised and draws in proportion to them", "[mapping][slam]") {
  CHECK(EffectiveSampleSize({0.25, 0.25, 0.25, 0.25}) == Approx(4.0));
  CHECK(EffectiveSampleSize({1.0, 0.0, 0.0, 0.0}) == Approx(1.0));
  const std::vector<int> chosen = LowVarianceResample({0.5, 0.0, 0.25, 0.25}, 0.5);
  CHECK(chosen == std::vector<int>{0, 0, 2, 3});
  const std::vector<int> uniform = LowVarianceResample({0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1}, 0.3);
  CHECK(uniform == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
}

TEST_CASE("RbpfSlam resamples only when Neff falls under N/2, and weights stay normalised", "[mapping][slam]") {
  SlamOptions options;
  options.particles = 12;
  options.use_odometry = true;
  REQUIRE(options.Validate().ok());
  RbpfSlam slam(options);
  for (int k = 0; k < 12; ++k) {
    const Rigid2 truth{0.25 * k, 0.1 * k, 0.02 * k};  // 0.27 m a step: every reading is processed
    REQUIRE(slam.AddScan(RoomScan(truth), truth).ok());
    double sum = 0.0;
    for (int i = 0; i < slam.particle_count(); ++i) sum += std::exp(slam.particle(i).log_weight);
    CHECK(sum == Approx(1.0).epsilon(1e-9));
    if (k > 0) {
      // Either Neff stayed high, or it fell low and a resampling followed.
      CHECK((slam.statistics().last_neff >= 0.5 * options.particles || slam.statistics().resamples > 0));
    }
  }
  const Rigid2 final_pose = slam.particle(slam.best_particle()).pose;
  CHECK(slam.statistics().processed == 12);
  CHECK(final_pose.x_meters == Approx(2.75).margin(0.05));
  CHECK(final_pose.y_meters == Approx(1.1).margin(0.05));
}

TEST_CASE("RbpfSlam rejects malformed scans without touching the map", "[mapping][slam]") {
  SlamOptions options;
  options.particles = 4;
  RbpfSlam slam(options);
  REQUIRE(slam.AddScan(RoomScan(Rigid2{}), Rigid2{}).ok());
  const void* tile = slam.particle(0).grid.TileIdentity(0, 0);
  const std::size_t tiles = slam.particle(0).grid.allocated_tiles();
  LaserScan bad = RoomScan(Rigid2{0.5, 0, 0});
  for (float value : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), -1.0f}) {
    bad.range_meters[7] = value;
    CHECK_FALSE(slam.AddScan(bad, Rigid2{0.5, 0, 0}).ok());
  }
  bad.range_meters.clear();
  CHECK_FALSE(slam.AddScan(bad, Rigid2{0.5, 0, 0}).ok());
  CHECK_FALSE(slam.AddScan(RoomScan(Rigid2{}), std::nullopt).ok());  // odometry mode needs odometry
  CHECK(slam.statistics().rejected == 5);
  CHECK(slam.statistics().processed == 1);
  CHECK(slam.particle(0).grid.TileIdentity(0, 0) == tile);
  CHECK(slam.particle(0).grid.allocated_tiles() == tiles);
}

TEST_CASE("RbpfSlam refuses a pose beyond the map's radius and a map at its memory limit, growing nothing",
          "[mapping][slam]") {
  SlamOptions options;
  options.particles = 3;
  options.max_map_radius_meters = 100.0;
  RbpfSlam slam(options);
  REQUIRE(slam.AddScan(RoomScan(Rigid2{}), Rigid2{50.0, 50.0, 0.0}).ok());
  const std::size_t tiles = slam.particle(0).grid.allocated_tiles();
  const Eigen::Vector2i table = slam.particle(0).grid.tile_count();
  StatusOr<bool> far = slam.AddScan(RoomScan(Rigid2{}), Rigid2{50.0 + 150.0, 50.0, 0.0});
  REQUIRE_FALSE(far.ok());
  CHECK_THAT(far.status().message(), Catch::Contains("max_map_radius_meters"));
  CHECK(slam.particle(0).grid.allocated_tiles() == tiles);
  CHECK(slam.particle(0).grid.tile_count() == table);
  CHECK(slam.statistics().beyond_limits == 1);
  // Within the radius the same filter goes on.
  CHECK(*slam.AddScan(RoomScan(Rigid2{0.3, 0, 0}), Rigid2{50.3, 50.0, 0.0}));

  // Every particle's map counted once per distinct tile: 3 particles sharing their first map
  // hold the tiles of one map, not three.
  options.max_map_megabytes = 1.0;
  RbpfSlam small(options);
  REQUIRE(small.AddScan(RoomScan(Rigid2{}), Rigid2{}).ok());
  const double one_map = small.particle(0).grid.allocated_tiles() * sizeof(OccupancyGrid::Tile) / (1024.0 * 1024.0);
  CHECK(small.MapMegabytes() == Approx(one_map).margin(0.05));
  int refused = 0;
  for (int i = 1; i <= 40 && refused == 0; ++i) {
    const Rigid2 pose{0.3 * i, 0.0, 0.0};
    StatusOr<bool> r = small.AddScan(RoomScan(Rigid2{std::fmod(0.3 * i, 2.0), 0, 0}), pose);
    if (!r.ok()) {
      CHECK_THAT(r.status().message(), Catch::Contains("max_map_megabytes"));
      ++refused;
    }
  }
  CHECK(refused == 1);
  CHECK(small.statistics().beyond_limits == 1);
  CHECK(small.statistics().map_megabytes >= 1.0);
}

TEST_CASE("After the odometry restarts, the next pose continues from the estimate instead of jumping",
          "[mapping][slam]") {
  SlamOptions options;
  options.particles = 2;
  RbpfSlam slam(options);
  REQUIRE(*slam.AddScan(RoomScan(Rigid2{}), Rigid2{100.0, 20.0, 1.0}));
  REQUIRE(*slam.AddScan(RoomScan(Rigid2{0.3, 0, 0}), Rigid2{100.0, 20.0, 1.0} * Rigid2{0.3, 0.0, 0.0}));
  slam.RestartOdometry();
  // The new frame starts at zero; the robot has not moved since the last scan.
  CHECK_FALSE(*slam.AddScan(RoomScan(Rigid2{0.3, 0, 0}), Rigid2{}));
  REQUIRE(*slam.AddScan(RoomScan(Rigid2{0.6, 0, 0}), Rigid2{0.3, 0.0, 0.0}));
  const Rigid2 last = slam.particle(slam.best_particle()).pose;
  const Rigid2 first = slam.BestTrajectory().front();
  const Rigid2 moved = first.inverse() * last;
  CHECK(moved.x_meters == Approx(0.6).margin(0.05));
  CHECK(std::abs(moved.y_meters) < 0.05);
}

TEST_CASE("A reading is processed only after 0.25 m or 10 degrees of motion", "[mapping][slam]") {
  SlamOptions options;
  options.particles = 2;
  RbpfSlam slam(options);
  REQUIRE(*slam.AddScan(RoomScan(Rigid2{}), Rigid2{}));
  CHECK_FALSE(*slam.AddScan(RoomScan(Rigid2{0.1, 0, 0}), Rigid2{0.1, 0, 0}));
  CHECK_FALSE(*slam.AddScan(RoomScan(Rigid2{0, 0, 0.1}), Rigid2{0, 0, 0.1}));
  CHECK(*slam.AddScan(RoomScan(Rigid2{0.3, 0, 0}), Rigid2{0.3, 0, 0}));
  CHECK(*slam.AddScan(RoomScan(Rigid2{0.3, 0, 0.5}), Rigid2{0.3, 0, 0.5}));
}

TEST_CASE("Without odometry the motion is found even when stamps understate it, or it turns past the window", "[mapping][slam]") {
  SlamOptions options;
  options.particles = 4;
  options.use_odometry = false;
  auto scan_at = [](double stamp, const Rigid2& pose) {
    LaserScan scan = RoomScan(pose);
    scan.stamp_seconds = stamp;
    return scan;
  };
  auto error = [](const RbpfSlam& slam, const Rigid2& truth) {
    const Rigid2 estimate = slam.particle(slam.best_particle()).pose * slam.latest_node_from_robot();
    return std::make_pair((estimate.translation() - truth.translation()).norm(),
                          std::abs(NormalizeAngleRadians(estimate.theta_radians - truth.theta_radians)));
  };
  RbpfSlam slam(options);
  REQUIRE(slam.AddScan(scan_at(10.0, Rigid2{}), std::nullopt).ok());
  // 25 ms later by its stamp, but 0.5 m and 20 degrees on (real logs: a scan kept after a gap,
  // stamped wrong): the narrow window's best lies at its edge, so the full window is searched.
  const Rigid2 moved{0.5, 0.1, DegreesToRadians(20.0)};
  REQUIRE(slam.AddScan(scan_at(10.025, moved), std::nullopt).ok());
  auto [metres, radians] = error(slam, moved);
  CHECK(metres < 0.05);
  CHECK(radians < DegreesToRadians(1.0));
  // Stamped before the last scan: nothing is known of the time between, so the full window.
  const Rigid2 turned{0.6, 0.2, DegreesToRadians(45.0)};
  REQUIRE(slam.AddScan(scan_at(9.9, turned), std::nullopt).ok());
  std::tie(metres, radians) = error(slam, turned);
  CHECK(metres < 0.05);
  CHECK(radians < DegreesToRadians(1.0));
  // A second later and turned 70 degrees, past the 40 degree window (CSAIL keeps such scans):
  // the match at that window's edge is searched again over the extended one.
  const Rigid2 far_turn{0.8, 0.1, DegreesToRadians(115.0)};
  REQUIRE(slam.AddScan(scan_at(10.9, far_turn), std::nullopt).ok());
  std::tie(metres, radians) = error(slam, far_turn);
  CHECK(metres < 0.05);
  CHECK(radians < DegreesToRadians(1.0));
}

// A mission's trajectory is one chain of nodes, each holding its parent. Freed by nested
// destructors, a million of them overflowed the stack; released one by one they do not.
TEST_CASE("A trajectory of a million nodes is released without recursion", "[mapping][slam]") {
  std::shared_ptr<const TrajectoryNode> newest;
  for (int i = 0; i < 1000000; ++i) {
    auto n = std::make_shared<TrajectoryNode>();
    n->index = i;
    n->parent = std::move(newest);
    newest = std::move(n);
  }
  // A second holder of a middle node keeps that part of the chain alive.
  std::shared_ptr<const TrajectoryNode> middle = newest;
  for (int i = 0; i < 500000; ++i) middle = middle->parent;
  newest.reset();
  REQUIRE(middle);
  CHECK(middle->index == 499999);
  int kept = 0;
  for (const TrajectoryNode* n = middle.get(); n != nullptr; n = n->parent.get()) ++kept;
  CHECK(kept == 500000);
  middle.reset();
}

}  // namespace
}  // namespace richmap
