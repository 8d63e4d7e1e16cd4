#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/file_text.h"
#include "cli/flags.h"
#include "mapping/evaluation/trajectory_metrics.h"

namespace richmap::cli {
namespace {

nlohmann::json ToJson(const ErrorStatistics& s) { return {{"mean", s.mean}, {"std", s.stddev}, {"max", s.max}}; }

}  // namespace

int RunEval(const std::vector<std::string>& args) {
  Flags flags("eval",
              "Scores a trajectory (`t x y theta` lines) with the relation metric of Kuemmerle et al. 2009:\n"
              "per relation, the error of the estimated motion between the poses nearest to t1 and t2\n"
              "(each within --max-dt), as translation (m) and rotation (deg). Prints JSON. With --truth,\n"
              "also the absolute trajectory error after SE(2) alignment.");
  flags.String("trajectory", "", "estimated trajectory, t x y theta per line", /*required=*/true);
  flags.String("relations", "", "ground-truth relations, t1 t2 x y z roll pitch yaw per line");
  flags.Double("max-dt", 0.1, "largest stamp difference between a relation's end and a pose (s)");
  flags.String("truth", "", "true trajectory (t x y theta) for the absolute trajectory error");
  if (std::optional<int> exit_code = flags.ParseForCommand(args)) return *exit_code;
  if (flags.GetString("relations").empty() && flags.GetString("truth").empty()) {
    std::cerr << "eval: give --relations, --truth or both\n";
    return 2;
  }
  const double max_dt = flags.GetDouble("max-dt");
  if (!(max_dt > 0.0)) {
    std::cerr << "eval: --max-dt must be > 0\n";
    return 2;
  }
  auto fail = [](const Status& s) {
    std::cerr << "eval: " << s.message() << "\n";
    return 1;
  };
  StatusOr<std::vector<StampedPose>> trajectory = LoadTrajectoryFile(flags.GetString("trajectory"));
  if (!trajectory.ok()) return fail(trajectory.status());

  nlohmann::json out = {{"trajectory", flags.GetString("trajectory")}, {"poses", trajectory->size()}, {"max_dt_seconds", max_dt}};
  // A figure matched by stamp is only as good as the stamps: say when they repeat or go back.
  if (const StampDefects d = FindStampDefects(*trajectory); d.repeated_stamps > 0 || d.earlier_than_previous > 0) {
    out["stamp_defects"] = {{"repeated_stamps", d.repeated_stamps},
                            {"repeated_with_other_pose", d.repeated_with_other_pose},
                            {"earlier_than_previous_line", d.earlier_than_previous},
                            {"first_earlier_pose_index", d.first_earlier_index},
                            {"rule", "the first pose in file order of each repeated stamp is used"}};
  }
  if (!flags.GetString("relations").empty()) {
    StatusOr<std::string> rtext = ReadTextFile(flags.GetString("relations"));
    if (!rtext.ok()) return fail(rtext.status());
    StatusOr<std::vector<Relation>> relations = ParseRelations(*rtext, flags.GetString("relations"));
    if (!relations.ok()) return fail(relations.status());
    const RelationResult r = EvaluateRelations(*trajectory, *relations, max_dt);
    out["relations"] = {{"file", flags.GetString("relations")},
                        {"used", r.used},
                        {"skipped", r.skipped},
                        {"translation_meters", ToJson(r.translation_meters)},
                        {"rotation_degrees", ToJson(r.rotation_degrees)}};
  }
  if (!flags.GetString("truth").empty()) {
    StatusOr<std::vector<StampedPose>> truth = LoadTrajectoryFile(flags.GetString("truth"));
    if (!truth.ok()) return fail(truth.status());
    const AbsoluteResult a = EvaluateAbsolute(*trajectory, *truth, max_dt);
    out["absolute"] = {{"file", flags.GetString("truth")},
                       {"matched", a.matched},
                       {"rmse_meters", a.rmse_meters},
                       {"translation_meters", ToJson(a.translation_meters)},
                       {"rotation_degrees", ToJson(a.rotation_degrees)}};
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace richmap::cli
