#pragma once
// The subcommands of the one `richmap` executable. Each returns the process exit status.

#include <string>
#include <vector>

#include "drivers/simulator/sensor_options.h"
#include "mapping/common/status.h"

namespace richmap::cli {

int RunServe(const std::vector<std::string>& args);
int RunSim(const std::vector<std::string>& args);
int RunEval(const std::vector<std::string>& args);
int RunSlam(const std::vector<std::string>& args);
int RunMap(const std::vector<std::string>& args);
int RunTrainDetector(const std::vector<std::string>& args);
int RunDetect(const std::vector<std::string>& args);
int RunFakeHokuyo(const std::vector<std::string>& args);
int RunCalibrate(const std::vector<std::string>& args);
int RunPlan(const std::vector<std::string>& args);

// The simulator options: the built-in defaults, overridden by a config file if given.
StatusOr<sim::SimulatorOptions> LoadSimulatorOptions(const std::string& config_path);

}  // namespace richmap::cli
