#include "mapping/evaluation/trajectory_metrics.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

namespace richmap {
namespace {

TEST_CASE("EvaluateRelations is zero for a perfect trajectory and sees a known error", "[mapping][evaluation]") {
  std::vector<StampedPose> truth;
  for (int i = 0; i <= 10; ++i) truth.push_back({i * 1.0, Rigid2{i * 0.5, 0.1 * i * i, 0.1 * i}});
  std::vector<Relation> relations;
  for (int i = 0; i < 10; ++i) relations.push_back({i * 1.0, i + 1.0, truth[i].pose.inverse() * truth[i + 1].pose});
  relations.push_back({100.0, 101.0, Rigid2{}});  // no pose near: skipped
  RelationResult perfect = EvaluateRelations(truth, relations, 0.1);
  CHECK(perfect.used == 10);
  CHECK(perfect.skipped == 1);
  CHECK(perfect.translation_meters.mean == Approx(0.0).margin(1e-12));

  // Shift the second half by 0.3 m: only the relation across the jump sees it.
  std::vector<StampedPose> shifted = truth;
  for (int i = 6; i <= 10; ++i) shifted[i].pose = Rigid2{0.3, 0.0, 0.0} * shifted[i].pose;
  RelationResult r = EvaluateRelations(shifted, relations, 0.1);
  CHECK(r.translation_meters.max == Approx(0.3));
  CHECK(r.translation_meters.mean == Approx(0.03));
  CHECK(r.rotation_degrees.mean == Approx(0.0).margin(1e-9));
}

TEST_CASE("EvaluateAbsolute removes a rigid offset before measuring", "[mapping][evaluation]") {
  std::vector<StampedPose> truth, estimate;
  const Rigid2 offset{5.0, -2.0, 0.7};
  for (int i = 0; i < 50; ++i) {
    const Rigid2 p{std::cos(i * 0.1) * 3, std::sin(i * 0.13) * 2, i * 0.05};
    truth.push_back({i * 0.1, p});
    estimate.push_back({i * 0.1 + 0.001, offset * p});
  }
  const AbsoluteResult a = EvaluateAbsolute(estimate, truth, 0.01);
  CHECK(a.matched == 50);
  CHECK(a.rmse_meters == Approx(0.0).margin(1e-9));
  CHECK(a.rotation_degrees.max == Approx(0.0).margin(1e-6));
}

TEST_CASE("Trajectory and relation files with bad lines are rejected naming the line", "[mapping][evaluation]") {
  CHECK(ParseTrajectory("# c\n1 2 3 4\n\n5 6 7 8\n", "t").ok());
  CHECK_THAT(ParseTrajectory("1 2 3\n", "t.txt").status().message(), Catch::Contains("t.txt:1") && Catch::Contains("4 numbers"));
  CHECK_THAT(ParseTrajectory("1 2 3 4\n1 x 3 4\n", "t.txt").status().message(), Catch::Contains("t.txt:2"));
  CHECK_THAT(ParseTrajectory("1 2 nan 4\n", "t.txt").status().message(), Catch::Contains("finite"));
  CHECK_FALSE(ParseTrajectory("", "t.txt").ok());
  CHECK(ParseRelations("1 2 0.1 0.2 0 0 0 0.3\n", "r").ok());
  CHECK_THAT(ParseRelations("1 2 0.1\n", "r.txt").status().message(), Catch::Contains("8 numbers"));
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// GMapping's poses at the Intel scans, from the FLASER lines of intel.gmapping.log.
std::vector<StampedPose> FlaserPoses(const std::string& path) {
  std::vector<StampedPose> poses;
  std::istringstream in(Slurp(path));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string type;
    int n = 0;
    if (!(fields >> type >> n) || type != "FLASER") continue;
    double v = 0, x, y, theta, ox, oy, ot, stamp;
    for (int i = 0; i < n; ++i) fields >> v;
    fields >> x >> y >> theta >> ox >> oy >> ot >> stamp;
    poses.push_back({stamp, Rigid2{x, y, theta}});
  }
  return poses;
}

TEST_CASE("FindStampDefects counts repeated and backward stamps in file order", "[mapping][evaluation]") {
  const std::vector<StampedPose> poses = {
      {1.0, Rigid2{0, 0, 0}}, {2.0, Rigid2{1, 0, 0}}, {2.0, Rigid2{1, 0, 0}},  // same pose repeated
      {1.5, Rigid2{5, 0, 0}},                                                    // back in time
      {3.0, Rigid2{2, 0, 0}}, {3.0, Rigid2{2, 1, 0}},                            // repeated, other pose
  };
  const StampDefects d = FindStampDefects(poses);
  CHECK(d.repeated_stamps == 2);
  CHECK(d.repeated_with_other_pose == 1);
  CHECK(d.earlier_than_previous == 1);
  CHECK(d.first_earlier_index == 3);
  const StampDefects clean = FindStampDefects({{1.0, Rigid2{}}, {2.0, Rigid2{}}});
  CHECK(clean.repeated_stamps == 0);
  CHECK(clean.earlier_than_previous == 0);
  CHECK(clean.first_earlier_index == -1);
}

TEST_CASE("The evaluator reproduces the published figures on the Intel data (skipped without ../shared/data)",
          "[mapping][evaluation][data]") {
  const std::string dir = std::string(RICHMAP_SHARED_DATA_DIR) + "/slam/intel/";
  if (!std::filesystem::exists(dir + "intel.relations")) {
    WARN("../shared/data is absent: skipping the data check");
    return;
  }
  const auto relations = ParseRelations(Slurp(dir + "intel.relations"), "intel.relations");
  REQUIRE(relations.ok());
  REQUIRE(relations->size() == 2984);

  // GMapping's poses at the 910 scans, relations within 0.015 s of a scan: 0.110 +- 0.133 m.
  const RelationResult at_scans = EvaluateRelations(FlaserPoses(dir + "intel.gmapping.log"), *relations, 0.015);
  CHECK(at_scans.used == 150);
  CHECK(at_scans.translation_meters.mean == Approx(0.110).margin(0.0005));
  CHECK(at_scans.translation_meters.stddev == Approx(0.133).margin(0.0005));

  // GMapping's full-rate trajectory, all relations. The data's README gives 0.070 +- 0.083 m;
  // this file repeats 2430 stamps and has 696 out of order, and the figure depends on which
  // duplicate is taken: the first in file order gives 0.0675 +- 0.0701, the last 0.0663 +- 0.0717,
  // a stable sort 0.0608 +- 0.0566. The mean is checked to be the published one within 5 mm.
  const auto full = ParseTrajectory(Slurp(dir + "intel.gmapping-full-rate.txt"), "full-rate");
  REQUIRE(full.ok());
  const StampDefects defects = FindStampDefects(*full);
  CHECK(defects.repeated_stamps == 2505);
  CHECK(defects.repeated_with_other_pose > 1000);
  CHECK(defects.earlier_than_previous == 696);
  const RelationResult all = EvaluateRelations(*full, *relations, 0.1);
  CHECK(all.used == 2984);
  CHECK(all.translation_meters.mean == Approx(0.070).margin(0.005));
}

}  // namespace
}  // namespace richmap
