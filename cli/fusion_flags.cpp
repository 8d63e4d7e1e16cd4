#include "cli/fusion_flags.h"

#include "cli/file_text.h"

namespace richmap::cli {

void AddFusionFlags(Flags* flags) {
  flags->String("calibration", "",
                "camera calibration YAML/JSON (docs/calibration-format.md); the simulator's own rig by default");
  flags->String("temperature-mode", "forgetting", "temperature update: forgetting, average (the thesis) or last-n");
  flags->String("cascade", "", "OpenCV cascade XML run on camera frames that bring no boxes of their own");
  flags->String("cascade-class", "gas_cylinder", "what --cascade detects: gas_cylinder or fire_extinguisher");
}

StatusOr<FusionSetup> FusionFromFlags(const Flags& flags, std::optional<RigCalibration> default_calibration) {
  FusionSetup setup;
  setup.calibration = std::move(default_calibration);
  if (!flags.GetString("calibration").empty()) {
    StatusOr<RigCalibration> loaded = LoadCalibrationFile(flags.GetString("calibration"));
    if (!loaded.ok()) return loaded.status();
    setup.calibration = *loaded;
  }
  const std::string mode = flags.GetString("temperature-mode");
  if (mode == "forgetting") {
    setup.temperature_mode = TemperatureUpdate::kExponentialForgetting;
  } else if (mode == "average") {
    setup.temperature_mode = TemperatureUpdate::kRunningAverage;
  } else if (mode == "last-n") {
    setup.temperature_mode = TemperatureUpdate::kLastN;
  } else {
    return Status::Error("--temperature-mode must be forgetting, average or last-n, got '" + mode + "'");
  }
  if (!flags.GetString("cascade").empty()) {
    const std::string name = flags.GetString("cascade-class");
    ObjectClass object_class = ObjectClass::kNone;
    if (name == ToString(ObjectClass::kGasCylinder)) object_class = ObjectClass::kGasCylinder;
    if (name == ToString(ObjectClass::kFireExtinguisher)) object_class = ObjectClass::kFireExtinguisher;
    if (object_class == ObjectClass::kNone) {
      return Status::Error("--cascade-class must be gas_cylinder or fire_extinguisher, got '" + name + "'");
    }
    StatusOr<std::string> xml = ReadTextFile(flags.GetString("cascade"));
    if (!xml.ok()) return xml.status();
    StatusOr<std::unique_ptr<CascadeDetector>> detector = CascadeDetector::FromXml(*xml, object_class, {});
    if (!detector.ok()) return Status::Error(flags.GetString("cascade") + ": " + detector.status().message());
    setup.detector = std::move(detector).value();
  }
  return setup;
}

void ApplyFusion(const FusionSetup& setup, RichMapperOptions* options) {
  options->temperature.mode = setup.temperature_mode;
  if (setup.calibration) {
    options->thermal = setup.calibration->thermal;
    options->visible = setup.calibration->visible;
  }
}

}  // namespace richmap::cli
