#include <fstream>
#include <iostream>

#include "cli/commands.h"
#include "cli/file_text.h"
#include "cli/flags.h"
#include "drivers/replay/carmen_format.h"
#include "drivers/simulator/simulator.h"

namespace richmap::cli {

StatusOr<sim::SimulatorOptions> LoadSimulatorOptions(const std::string& config_path) {
  if (config_path.empty()) return sim::SimulatorOptions();
  StatusOr<std::string> text = ReadTextFile(config_path);
  if (!text.ok()) return text.status();
  return sim::ParseSimulatorOptionsJson(*text, config_path);
}

int RunSim(const std::vector<std::string>& args) {
  Flags flags("sim",
              "Simulates the robot touring a world and writes what its laser and wheel odometry saw as a\n"
              "CARMEN log (ODOM and ROBOTLASER1 lines), plus the true pose at every message stamp as\n"
              "`t x y theta` lines. Deterministic for a seed; runs as fast as the CPU allows.");
  flags.String("world", "warehouse", "built-in world (warehouse, corridor) or a world JSON file");
  flags.Double("duration", 120.0, "simulated seconds");
  flags.Int("seed", 1, "random seed (noise of every sensor)");
  flags.String("out-log", "", "CARMEN log to write", /*required=*/true);
  flags.String("out-truth", "", "ground-truth trajectory to write (t x y theta per line)");
  flags.String("config", "", "simulator options JSON (see config/simulator.json)");
  flags.Bool("no-odometry", "the robot has no wheel odometry: no ODOM lines, poses in laser lines zeroed");
  if (std::optional<int> exit_code = flags.ParseForCommand(args)) return *exit_code;
  const double duration = flags.GetDouble("duration");
  if (!(duration > 0.0 && duration <= 1e6)) {
    std::cerr << "sim: --duration must be in (0, 1e6] seconds\n";
    return 2;
  }
  StatusOr<sim::World> world = sim::LoadWorld(flags.GetString("world"));
  if (!world.ok()) {
    std::cerr << "sim: " << world.status().message() << "\n";
    return 1;
  }
  StatusOr<sim::SimulatorOptions> options = LoadSimulatorOptions(flags.GetString("config"));
  if (!options.ok()) {
    std::cerr << "sim: " << options.status().message() << "\n";
    return 1;
  }
  // A CARMEN log holds laser and odometry only; the cameras would be rendered for nothing.
  options->thermal.enabled = false;
  options->camera.enabled = false;
  if (flags.GetBool("no-odometry")) options->odometry.enabled = false;
  if (Status s = options->Validate(); !s.ok()) {
    std::cerr << "sim: " << s.message() << "\n";
    return 1;
  }

  std::ofstream log(flags.GetString("out-log"));
  if (!log) {
    std::cerr << "sim: cannot write " << flags.GetString("out-log") << "\n";
    return 1;
  }
  std::ofstream truth;
  if (!flags.GetString("out-truth").empty()) {
    truth.open(flags.GetString("out-truth"));
    if (!truth) {
      std::cerr << "sim: cannot write " << flags.GetString("out-truth") << "\n";
      return 1;
    }
    truth << "# richmap sim ground truth: t x y theta (map frame, metres, radians)\n";
    truth.precision(6);
    truth << std::fixed;
  }
  const auto seed = static_cast<std::uint64_t>(flags.GetInt("seed"));
  log << "# richmap sim: world " << world->name << ", seed " << seed << ", " << duration << " s"
      << (options->odometry.enabled ? "" : ", no odometry (poses zeroed)") << "\n";
  sim::Simulator simulator(std::move(world).value(), *options, seed);
  const std::string host = "richmap-sim";
  std::uint64_t scans = 0, odometry = 0;
  double last_truth_stamp = -1.0;
  while (simulator.now_seconds() < duration) {
    for (const SensorMessage& m : simulator.Step()) {
      if (const auto* scan = std::get_if<LaserScan>(&m)) {
        log << carmen::FormatRobotLaser(*scan, scan->odom_from_robot.value_or(Rigid2{}), host) << "\n";
        ++scans;
      } else if (const auto* odom = std::get_if<Odometry>(&m)) {
        log << carmen::FormatOdometry(*odom, host) << "\n";
        ++odometry;
      } else {
        continue;
      }
      const double stamp = StampSeconds(m);
      if (truth.is_open() && stamp != last_truth_stamp) {
        const Rigid2& p = simulator.true_pose();
        truth << stamp << " " << p.x_meters << " " << p.y_meters << " " << p.theta_radians << "\n";
        last_truth_stamp = stamp;
      }
    }
  }
  log.flush();
  if (!log) {
    std::cerr << "sim: writing " << flags.GetString("out-log") << " failed\n";
    return 1;
  }
  std::cerr << "sim: " << scans << " scans, " << odometry << " odometry messages, " << simulator.now_seconds()
            << " simulated seconds -> " << flags.GetString("out-log") << "\n";
  return 0;
}

}  // namespace richmap::cli
