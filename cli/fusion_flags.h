#pragma once
// The flags `richmap map` and `richmap serve` share for fusion: the cameras' calibration, the
// temperature update mode, and a cascade detector for camera frames that bring no boxes.

#include <memory>
#include <optional>

#include "cli/flags.h"
#include "mapping/calibration/calibration_file.h"
#include "mapping/detection/object_detector.h"
#include "mapping/fusion/rich_mapper.h"

namespace richmap::cli {

void AddFusionFlags(Flags* flags);

struct FusionSetup {
  std::optional<RigCalibration> calibration;  // none given and no default
  TemperatureUpdate temperature_mode = TemperatureUpdate::kExponentialForgetting;
  std::shared_ptr<ObjectDetector> detector;   // null without --cascade
};

// `default_calibration`: used when --calibration is not given (the simulator's own rig).
// Errors name the flag or the file.
StatusOr<FusionSetup> FusionFromFlags(const Flags& flags, std::optional<RigCalibration> default_calibration);

// Puts a setup into mapper options.
void ApplyFusion(const FusionSetup& setup, RichMapperOptions* options);

}  // namespace richmap::cli
