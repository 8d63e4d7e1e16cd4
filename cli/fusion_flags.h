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

// Where the object layer's boxes come from.
enum class DetectionSource {
  kCascades,     // our cascades on the visible camera's pixels (the default)
  kGroundTruth,  // boxes that came with the frames (the simulator's truth; kept for tests)
  kNone,         // no object layer
};

struct FusionSetup {
  std::optional<RigCalibration> calibration;  // none given and no default
  TemperatureUpdate temperature_mode = TemperatureUpdate::kExponentialForgetting;
  DetectionSource detections = DetectionSource::kCascades;
  std::shared_ptr<ObjectDetector> detector;   // the cascades; null unless kCascades
  std::string detector_description;           // "gas_cylinder=FILE, fire_extinguisher=FILE"
};

// Which shipped models a source uses by default: the simulator's renderings or real photos.
enum class ModelSet { kSimulator, kRealPhotos };

// `default_calibration`: used when --calibration is not given (the simulator's own rig).
// Errors name the flag or the file.
StatusOr<FusionSetup> FusionFromFlags(const Flags& flags, std::optional<RigCalibration> default_calibration,
                                      ModelSet default_models);

// Puts a setup into mapper options.
void ApplyFusion(const FusionSetup& setup, RichMapperOptions* options);

}  // namespace richmap::cli
