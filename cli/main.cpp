// richmap: one executable, one subcommand per job. This is the only place that wires
// drivers, mapping and server together (through the subcommands in this folder).

#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace {

constexpr const char* kUsage = R"(usage: richmap COMMAND [flags]

Builds a rich 2-D map of a building at fire risk — walls and free space from a laser,
surface temperature from a thermal camera, gas bottles and fire extinguishers from a
visible camera — and serves it live to browsers.

commands:
  serve    run the live server on the simulator, a replayed log or live devices, printing the URL
  sim      simulate a world and write a CARMEN log and its ground-truth trajectory
  slam     map a CARMEN log offline (RBPF, with or without odometry)
  map      build the rich map (occupancy, temperature, objects) of a log with camera lines offline
  train-detector  train an MB-LBP cascade (OpenCV XML) from labelled photos
  detect   run a cascade on a folder of photos and score it against their labels
  fake-hokuyo  serve a log's (or the simulator's) scans as a SCIP 2.0 laser, with injected faults
  calibrate  camera intrinsics from checkerboard images, laser->camera extrinsics (Zhang & Pless)
  plan     a printable plan (PDF, SVG) or GeoJSON of a map `map` wrote, at true scale
  eval     score a trajectory against relations (Kuemmerle et al. 2009) or a true trajectory

Run `richmap COMMAND --help` for a command's flags.
)";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "serve") return richmap::cli::RunServe(args);
    if (command == "sim") return richmap::cli::RunSim(args);
    if (command == "eval") return richmap::cli::RunEval(args);
    if (command == "slam") return richmap::cli::RunSlam(args);
    if (command == "map") return richmap::cli::RunMap(args);
    if (command == "train-detector") return richmap::cli::RunTrainDetector(args);
    if (command == "detect") return richmap::cli::RunDetect(args);
    if (command == "fake-hokuyo") return richmap::cli::RunFakeHokuyo(args);
    if (command == "calibrate") return richmap::cli::RunCalibrate(args);
    if (command == "plan") return richmap::cli::RunPlan(args);
  } catch (const std::exception& e) {
    std::cerr << "richmap " << command << ": " << e.what() << "\n";
    return 1;
  }
  std::cerr << "richmap: unknown command '" << command << "'\n\n" << kUsage;
  return 2;
}
