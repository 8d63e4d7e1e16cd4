#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.h"
#include "cli/file_text.h"
#include "cli/flags.h"
#include "drivers/replay/carmen_format.h"
#include "drivers/simulator/calibration_scene.h"
#include "drivers/simulator/simulator.h"

namespace richmap::cli {

StatusOr<sim::SimulatorOptions> LoadSimulatorOptions(const std::string& config_path) {
  if (config_path.empty()) return sim::SimulatorOptions();
  StatusOr<std::string> text = ReadTextFile(config_path);
  if (!text.ok()) return text.status();
  return sim::ParseSimulatorOptionsJson(*text, config_path);
}

namespace {

// One frame for detector training: the JPEG as the camera gave it and its true boxes as YOLO
// lines. The file names carry world, seed and frame number so sets from several runs merge.
Status WriteLabelledFrame(const std::string& dir, const std::string& world, std::uint64_t seed, std::uint64_t index,
                          const CameraFrame& frame, const std::vector<Detection>& boxes, double min_box_pixels) {
  if (!frame.jpeg) return Status::Ok();
  char stem[160];
  std::snprintf(stem, sizeof stem, "%s_s%llu_%06llu", world.c_str(), static_cast<unsigned long long>(seed),
                static_cast<unsigned long long>(index));
  const std::filesystem::path base(dir);
  std::ofstream image(base / "images" / (std::string(stem) + ".jpg"), std::ios::binary);
  image.write(reinterpret_cast<const char*>(frame.jpeg->data()), static_cast<std::streamsize>(frame.jpeg->size()));
  std::ofstream labels(base / "labels" / (std::string(stem) + ".txt"));
  labels.precision(6);
  labels << std::fixed;
  for (const Detection& d : boxes) {
    const cv::Rect2d b = d.box_pixels & cv::Rect2d(0, 0, frame.width, frame.height);
    if (b.width < min_box_pixels || b.height < min_box_pixels) continue;
    // An object cut by the frame's edge is not what a whole window of it looks like.
    if (b.x < 1 || b.y < 1 || b.x + b.width > frame.width - 1 || b.y + b.height > frame.height - 1) continue;
    const int class_id = d.object_class == ObjectClass::kGasCylinder ? 0 : 1;
    labels << class_id << ' ' << (b.x + b.width / 2) / frame.width << ' ' << (b.y + b.height / 2) / frame.height << ' '
           << b.width / frame.width << ' ' << b.height / frame.height << "\n";
  }
  image.flush();
  labels.flush();
  if (!image || !labels) return Status::Error(dir + ": cannot write frame " + stem);
  return Status::Ok();
}

// `--world calibration`: every pose's readings, stamped alike, and the robot's (fixed) pose.
int WriteCalibrationScene(const sim::SimulatorOptions& sensors, int poses, std::uint64_t seed, std::ofstream& log,
                          std::ofstream& truth, const std::string& log_path) {
  sim::CalibrationSceneOptions options;
  options.poses = poses;
  if (Status s = options.Validate(); !s.ok()) {
    std::cerr << "sim: " << s.message() << "\n";
    return 2;
  }
  sim::CalibrationScene scene(sensors, options, seed);
  const std::string host = "richmap-sim";
  log << "# richmap sim: calibration scene, " << poses << " board poses, 9x6 inner corners, 0.10 m squares, seed " << seed << "\n";
  for (int i = 0; i < scene.pose_count(); ++i) {
    double stamp = 0.0;
    for (const SensorMessage& m : scene.Readings(i)) {
      stamp = StampSeconds(m);
      if (const auto* scan = std::get_if<LaserScan>(&m)) {
        log << carmen::FormatRobotLaser(*scan, Rigid2{}, host) << "\n";
      } else if (const auto* thermal = std::get_if<ThermalFrame>(&m)) {
        StatusOr<std::string> line = carmen::FormatThermal(*thermal, host);
        if (!line.ok()) {
          std::cerr << "sim: " << line.status().message() << "\n";
          return 1;
        }
        log << *line << "\n";
      } else if (const auto* frame = std::get_if<CameraFrame>(&m)) {
        log << carmen::FormatCamera(*frame, true, host) << "\n";
      }
    }
    if (truth.is_open()) truth << stamp << " 0 0 0\n";
  }
  log.flush();
  if (!log) {
    std::cerr << "sim: writing " << log_path << " failed\n";
    return 1;
  }
  std::cerr << "sim: calibration scene, " << scene.pose_count() << " board poses -> " << log_path << "\n";
  return 0;
}

}  // namespace

int RunSim(const std::vector<std::string>& args) {
  Flags flags("sim",
              "Simulates the robot touring a world and writes what its sensors saw as a CARMEN log:\n"
              "ODOM and ROBOTLASER1 lines, and our RICHMAP_THERMAL and RICHMAP_CAMERA lines for the\n"
              "thermal and visible cameras (docs/log-format.md). Also the true pose at every message stamp\n"
              "as `t x y theta` lines, and the cameras' calibration. Deterministic for a seed; runs as fast\n"
              "as the CPU allows.");
  flags.String("world", "warehouse",
               "built-in world (warehouse, corridor, courtyard), a world JSON file, or calibration: the robot standing while a heated\n"
               "                            9x6 checkerboard of 0.10 m squares is carried through --calibration-poses poses");
  flags.Int("calibration-poses", 40, "--world calibration: how many board poses (one laser scan, thermal and visible frame each)");
  flags.Double("duration", 120.0, "simulated seconds");
  flags.Int("seed", 1, "random seed (noise of every sensor)");
  flags.String("out-log", "", "CARMEN log to write", /*required=*/true);
  flags.String("out-truth", "", "ground-truth trajectory to write (t x y theta per line)");
  flags.String("config", "", "simulator options JSON (see config/simulator.json)");
  flags.Bool("no-odometry", "the robot has no wheel odometry: no ODOM lines, poses in laser lines zeroed");
  flags.Bool("laser-only", "write laser and odometry only (a plain CARMEN log; 50x faster to simulate)");
  flags.Double("thermal-rate", 10.0, "thermal frames per second in the log (the camera runs at 25; a frame is ~80 KB)");
  flags.Double("camera-rate", 10.0, "visible camera frames per second in the log (the camera runs at 30)");
  flags.Bool("no-camera-images", "visible camera: write the detection boxes without the JPEG");
  flags.String("out-calibration", "", "write the simulated cameras' calibration (YAML) here");
  flags.String("labelled-frames", "",
               "also write each visible frame as DIR/images/*.jpg with its true boxes as DIR/labels/*.txt\n"
               "                            (YOLO: class 0 gas_cylinder, 1 fire_extinguisher), to train detectors on");
  flags.Int("min-box-pixels", 12, "labelled frames: boxes narrower or lower than this are left out of the labels");
  if (std::optional<int> exit_code = flags.ParseForCommand(args)) return *exit_code;
  const double duration = flags.GetDouble("duration");
  if (!(duration > 0.0 && duration <= 1e6)) {
    std::cerr << "sim: --duration must be in (0, 1e6] seconds\n";
    return 2;
  }
  const bool calibration_scene = flags.GetString("world") == "calibration";
  StatusOr<sim::World> world = sim::LoadWorld(calibration_scene ? std::string("warehouse") : flags.GetString("world"));
  if (!world.ok()) {
    std::cerr << "sim: " << world.status().message() << "\n";
    return 1;
  }
  StatusOr<sim::SimulatorOptions> options = LoadSimulatorOptions(flags.GetString("config"));
  if (!options.ok()) {
    std::cerr << "sim: " << options.status().message() << "\n";
    return 1;
  }
  // --laser-only changes what is logged, not the rig: its calibration still has both cameras.
  const sim::SimulatorOptions rig_options = *options;
  if (flags.GetBool("laser-only")) {
    options->thermal.enabled = false;
    options->camera.enabled = false;
  }
  for (const char* flag : {"thermal-rate", "camera-rate"}) {
    if (!(flags.GetDouble(flag) > 0.0 && flags.GetDouble(flag) <= 120.0)) {
      std::cerr << "sim: --" << flag << " must be in (0, 120] frames per second\n";
      return 2;
    }
  }
  options->thermal.rate_hz = flags.GetDouble("thermal-rate");
  options->camera.rate_hz = flags.GetDouble("camera-rate");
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
  if (!flags.GetString("out-calibration").empty()) {
    const RigCalibration rig = sim::TrueCalibration(rig_options);
    if (!rig.thermal && !rig.visible) {
      std::cerr << "sim: --out-calibration: the simulated rig has no camera to calibrate\n";
      return 1;
    }
    std::ofstream calibration(flags.GetString("out-calibration"));
    calibration << FormatCalibrationYaml(rig);
    calibration.flush();
    if (!calibration) {
      std::cerr << "sim: cannot write " << flags.GetString("out-calibration") << "\n";
      return 1;
    }
  }
  const bool camera_images = !flags.GetBool("no-camera-images");
  const std::string labelled_dir = flags.GetString("labelled-frames");
  if (!labelled_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(std::filesystem::path(labelled_dir) / "images", error);
    std::filesystem::create_directories(std::filesystem::path(labelled_dir) / "labels", error);
    if (error) {
      std::cerr << "sim: " << labelled_dir << ": cannot create: " << error.message() << "\n";
      return 1;
    }
  }
  const double min_box_pixels = static_cast<double>(flags.GetInt("min-box-pixels"));
  const auto seed = static_cast<std::uint64_t>(flags.GetInt("seed"));
  if (calibration_scene) return WriteCalibrationScene(*options, static_cast<int>(flags.GetInt("calibration-poses")), seed, log, truth,
                                                      flags.GetString("out-log"));
  log << "# richmap sim: world " << world->name << ", seed " << seed << ", " << duration << " s"
      << (options->odometry.enabled ? "" : ", no odometry (poses zeroed)") << "\n";
  const std::string world_name = world->name;
  sim::Simulator simulator(std::move(world).value(), *options, seed);
  const std::string host = "richmap-sim";
  std::uint64_t scans = 0, odometry = 0, thermal_frames = 0, camera_frames = 0;
  double last_truth_stamp = -1.0;
  while (simulator.now_seconds() < duration) {
    for (const SensorMessage& m : simulator.Step()) {
      if (const auto* scan = std::get_if<LaserScan>(&m)) {
        log << carmen::FormatRobotLaser(*scan, scan->odom_from_robot.value_or(Rigid2{}), host) << "\n";
        ++scans;
      } else if (const auto* odom = std::get_if<Odometry>(&m)) {
        log << carmen::FormatOdometry(*odom, host) << "\n";
        ++odometry;
      } else if (const auto* thermal = std::get_if<ThermalFrame>(&m)) {
        StatusOr<std::string> line = carmen::FormatThermal(*thermal, host);
        if (!line.ok()) {
          std::cerr << "sim: " << line.status().message() << "\n";
          return 1;
        }
        log << *line << "\n";
        ++thermal_frames;
      } else if (const auto* frame = std::get_if<CameraFrame>(&m)) {
        log << carmen::FormatCamera(*frame, camera_images, host) << "\n";
        if (!labelled_dir.empty()) {
          if (Status s = WriteLabelledFrame(labelled_dir, world_name, seed, camera_frames, *frame,
                                            simulator.last_camera_detections(), min_box_pixels);
              !s.ok()) {
            std::cerr << "sim: " << s.message() << "\n";
            return 1;
          }
        }
        ++camera_frames;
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
  std::cerr << "sim: " << scans << " scans, " << odometry << " odometry messages, " << thermal_frames
            << " thermal frames, " << camera_frames << " camera frames, " << simulator.now_seconds()
            << " simulated seconds -> " << flags.GetString("out-log") << "\n";
  return 0;
}

}  // namespace richmap::cli
