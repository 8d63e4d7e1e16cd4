// How often the laser-only motion prior finds the motion between consecutive scans, given a
// log whose FLASER poses are a reference (GMapping's corrected ones): each scan is matched
// against a map of the K scans before it, its best distinct hypotheses listed and one chosen
// as RbpfSlam chooses, then refined by hill climbing on that map.
//   laser_odometry_probe LOG [K=10] [reference|own] [best|slip|wall|all]
// reference: the local map is drawn at the reference poses (the matcher alone is tested);
// own: at the probe's own estimates (laser odometry without a filter; prints `pose` lines).
// best: the best hypothesis only; slip, wall: add those penalties; all: and the speed term.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "drivers/replay/carmen_reader.h"
#include "mapping/slam/correlative_matcher.h"
#include "mapping/slam/rbpf_slam.h"
#include "mapping/slam/scan_matcher.h"

using namespace richmap;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: laser_odometry_probe LOG [K] [reference|own] [best|slip|wall|all]\n");
    return 2;
  }
  auto log = carmen::ReadLog(argv[1], carmen::ReaderOptions{});
  if (!log.ok()) {
    std::fprintf(stderr, "%s\n", log.status().message().c_str());
    return 1;
  }
  const int k = argc > 2 ? std::atoi(argv[2]) : 10;
  const bool own = argc > 3 && std::string(argv[3]) == "own";
  const std::string mode = argc > 4 ? argv[4] : "all";
  std::vector<LaserScan> scans;
  for (const auto& m : log->messages) {
    if (const auto* s = std::get_if<LaserScan>(&m); s != nullptr && s->odom_from_robot) scans.push_back(*s);
  }
  if (scans.size() < 3) {
    std::fprintf(stderr, "%s: needs scans with poses\n", argv[1]);
    return 1;
  }
  const SlamOptions defaults;
  HypothesisPenalties penalties{0.0, 0.0, 0.0};
  if (mode == "slip" || mode == "wall" || mode == "all") penalties.lateral_per_square_meter = defaults.lateral_penalty_per_square_meter;
  if (mode == "wall" || mode == "all") penalties.see_through = defaults.see_through_penalty;
  if (mode == "all") penalties.speed_per_square_meter = defaults.constant_velocity_penalty_per_square_meter;
  const int candidates = mode == "best" ? 1 : defaults.prior_candidates;
  const CorrelativeMatcher correlative(defaults.correlative);
  const ScanMatcher matcher(defaults.matcher);
  auto reference = [&](std::size_t i) { return *scans[i].odom_from_robot; };
  std::vector<Rigid2> estimate(scans.size());
  estimate[0] = reference(0);
  int misses = 0;
  for (std::size_t i = 1; i < scans.size(); ++i) {
    auto pose_of = [&](std::size_t j) { return own ? estimate[j] : reference(j); };
    OccupancyGrid local_map(defaults.resolution_meters);
    for (std::size_t j = i > static_cast<std::size_t>(k) ? i - k : 0; j < i; ++j) InsertScan(scans[j], pose_of(j), {}, &local_map);
    const Rigid2 latest = pose_of(i - 1);
    Rigid2 expected = latest;
    if (i >= 2) {
      const double dt = scans[i].stamp_seconds - scans[i - 1].stamp_seconds;
      const double last_dt = scans[i - 1].stamp_seconds - scans[i - 2].stamp_seconds;
      const Rigid2 last = pose_of(i - 2).inverse() * latest;
      const double ratio = dt > 0 && last_dt > 0 ? std::min(2.0, dt / last_dt) : 0.0;
      expected = latest * Rigid2{ratio * last.x_meters, ratio * last.y_meters, ratio * last.theta_radians};
    }
    const PreparedScan prepared = matcher.Prepare(scans[i], defaults.resolution_meters);
    const CorrelativeField field = correlative.BuildField(local_map, latest.translation());
    const auto found = correlative.MatchCandidates(field, prepared, latest, defaults.correlative.linear_window_meters,
                                                   defaults.correlative.angular_window_radians, candidates,
                                                   defaults.prior_separation_meters, defaults.prior_separation_radians);
    const ChosenHypothesis chosen = ChooseHypothesis(found, local_map, prepared, latest, expected, penalties);
    estimate[i] = matcher.Optimize(local_map, prepared, found.empty() ? latest : chosen.match.pose).pose;
    const Rigid2 truth = reference(i - 1).inverse() * reference(i);
    const Rigid2 motion = latest.inverse() * estimate[i];
    const double metres = std::hypot(truth.x_meters - motion.x_meters, truth.y_meters - motion.y_meters);
    const double degrees = std::abs(RadiansToDegrees(NormalizeAngleRadians(truth.theta_radians - motion.theta_radians)));
    if (metres > 0.2 || degrees > 5.0) {
      ++misses;
      std::printf("miss %zu: reference %.2f %.2f %.1f, found %.2f %.2f %.1f\n", i, truth.x_meters, truth.y_meters,
                  RadiansToDegrees(truth.theta_radians), motion.x_meters, motion.y_meters, RadiansToDegrees(motion.theta_radians));
    }
    if (own) {
      std::printf("pose %.6f %.4f %.4f %.5f\n", scans[i].stamp_seconds, estimate[i].x_meters, estimate[i].y_meters,
                  estimate[i].theta_radians);
    }
  }
  std::printf("%s, K = %d, %s poses, %s: %d of %zu motions missed (> 0.2 m or 5 degrees)\n", argv[1], k,
              own ? "own" : "reference", mode.c_str(), misses, scans.size() - 1);
}
