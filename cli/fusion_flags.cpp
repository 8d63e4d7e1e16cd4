#include "cli/fusion_flags.h"

#include <optional>

#include "cli/file_text.h"

namespace richmap::cli {

void AddFusionFlags(Flags* flags) {
  flags->String("calibration", "",
                "camera calibration YAML/JSON (docs/calibration-format.md); the simulator's own rig by default");
  flags->String("temperature-mode", "forgetting", "temperature update: forgetting, average (the thesis) or last-n");
  flags->String("detections", "cascades",
                "where object boxes come from: cascades (run on the visible camera), ground-truth (boxes\n"
                "                            that came with the frames: the simulator's truth, for tests) or none");
  flags->StringList("cascade",
                    "CLASS=FILE: a cascade XML for gas_cylinder or fire_extinguisher (repeat; default: the\n"
                    "                            shipped models/, the simulator's for --sim, the real-photo ones otherwise)");
  flags->Int("min-neighbors", 3, "cascades: a detection needs more than this many overlapping windows\n"
              "                            (default: the operating point each model names, else 3)");
  flags->String("models", "", "default cascades: simulator (trained on its renderings) or photos (real photos);\n"
                "                            simulator for --sim, photos otherwise");
}

namespace {

// min_neighbors: the caller's choice, or nullopt for each model's own operating point.
StatusOr<std::shared_ptr<ObjectDetector>> LoadCascade(ObjectClass object_class, const std::string& path,
                                                      std::optional<int> min_neighbors) {
  StatusOr<std::string> xml = ReadTextFile(path);
  if (!xml.ok()) return xml.status();
  CascadeDetectorOptions options;
  if (min_neighbors) options.min_neighbors = *min_neighbors;
  options.min_neighbors_from_model = !min_neighbors.has_value();
  options.scale_factor = kLiveDetectorScaleFactor;
  StatusOr<std::unique_ptr<CascadeDetector>> detector = CascadeDetector::FromXml(*xml, object_class, options);
  if (!detector.ok()) return Status::Error(path + ": " + detector.status().message());
  return std::shared_ptr<ObjectDetector>(std::move(detector).value());
}

}  // namespace

StatusOr<FusionSetup> FusionFromFlags(const Flags& flags, std::optional<RigCalibration> default_calibration,
                                      ModelSet default_models) {
  FusionSetup setup;
  setup.calibration = std::move(default_calibration);
  if (!flags.GetString("calibration").empty()) {
    StatusOr<RigCalibration> loaded = LoadCalibrationFile(flags.GetString("calibration"));
    if (!loaded.ok()) return loaded.status();
    setup.calibration = *loaded;
  }
  if (setup.calibration) {
    if (Status s = RequireExtrinsics(*setup.calibration); !s.ok()) return s.WithContext("calibration: ");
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
  const std::string source = flags.GetString("detections");
  if (source == "cascades") {
    setup.detections = DetectionSource::kCascades;
  } else if (source == "ground-truth") {
    setup.detections = DetectionSource::kGroundTruth;
  } else if (source == "none") {
    setup.detections = DetectionSource::kNone;
  } else {
    return Status::Error("--detections must be cascades, ground-truth or none, got '" + source + "'");
  }
  const long long min_neighbors = flags.GetInt("min-neighbors");
  if (min_neighbors < 0 || min_neighbors > 50) return Status::Error("--min-neighbors must be 0..50");
  if (setup.detections != DetectionSource::kCascades) {
    if (flags.WasGiven("cascade")) return Status::Error("--cascade needs --detections cascades");
    return setup;
  }
  std::vector<std::pair<ObjectClass, std::string>> models;
  for (const std::string& given : flags.GetStrings("cascade")) {
    const std::size_t eq = given.find('=');
    const std::string name = eq == std::string::npos ? "" : given.substr(0, eq);
    const ObjectClass object_class = ObjectClassFromString(name);
    if (object_class == ObjectClass::kNone || eq + 1 >= given.size()) {
      return Status::Error("--cascade must be gas_cylinder=FILE or fire_extinguisher=FILE, got '" + given + "'");
    }
    models.emplace_back(object_class, given.substr(eq + 1));
  }
  const std::string model_set = flags.GetString("models");
  if (model_set == "simulator") {
    default_models = ModelSet::kSimulator;
  } else if (model_set == "photos") {
    default_models = ModelSet::kRealPhotos;
  } else if (!model_set.empty()) {
    return Status::Error("--models must be simulator or photos, got '" + model_set + "'");
  }
  if (models.empty()) {
    const std::string dir = RICHMAP_MODELS_DIR;
    const std::string prefix = default_models == ModelSet::kSimulator ? "/sim_" : "/";
    models = {{ObjectClass::kGasCylinder, dir + prefix + "gas_cylinder.xml"},
              {ObjectClass::kFireExtinguisher, dir + prefix + "fire_extinguisher.xml"}};
  }
  std::vector<std::shared_ptr<ObjectDetector>> detectors;
  for (const auto& [object_class, path] : models) {
    StatusOr<std::shared_ptr<ObjectDetector>> detector =
        LoadCascade(object_class, path,
                    flags.WasGiven("min-neighbors") ? std::optional<int>(static_cast<int>(min_neighbors)) : std::nullopt);
    if (!detector.ok()) return detector.status();
    detectors.push_back(*detector);
    if (!setup.detector_description.empty()) setup.detector_description += ", ";
    setup.detector_description += std::string(ToString(object_class)) + "=" + path;
  }
  setup.detector = std::make_shared<MultiDetector>(std::move(detectors));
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
