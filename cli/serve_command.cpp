#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <cstdlib>
#include <iostream>
#include <mutex>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/live_mapper.h"
#include "cli/recorded_landings.h"
#include "mapping/sensor/jpeg_codec.h"
#include "server/video/video_frame.h"
#include "cli/file_text.h"
#include "cli/detection_worker.h"
#include "cli/fusion_flags.h"
#include "cli/flags.h"
#include "cli/odometry_motion.h"
#include "cli/robot_config.h"
#include "cli/slam_config.h"
#include "cli/stop_signals.h"
#include "drivers/camera/v4l2_session.h"
#include "drivers/device/device_source.h"
#include "drivers/thermal/gige_thermal_session.h"
#include "drivers/hokuyo/hokuyo_session.h"
#include "drivers/replay/log_recorder.h"
#include "runtime/free_memory.h"
#include "drivers/replay/replay_source.h"
#include "drivers/simulator/simulator_source.h"
#include "mapping/sensor/sensor_health.h"
#include "server/http/api.h"
#include "server/http/http_server.h"
#include "server/state/state_writer.h"

#ifndef RICHMAP_WEBUI_DIR
#define RICHMAP_WEBUI_DIR "webui"
#endif

namespace richmap::cli {
namespace {

nlohmann::json ToJson(const Rigid2& p) {
  return {{"x_meters", p.x_meters}, {"y_meters", p.y_meters}, {"theta_degrees", RadiansToDegrees(p.theta_radians)}};
}

nlohmann::json TruthJson(const sim::SimulatorSource& source) {
  const sim::SimulatorTruth truth = source.Truth();
  const sim::World& world = source.world();
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : truth.objects) {
    objects.push_back({{"id", o.id}, {"kind", sim::ToString(o.kind)},
                       {"x_meters", o.position_meters.x()}, {"y_meters", o.position_meters.y()}});
  }
  nlohmann::json walls = nlohmann::json::array();
  for (std::size_t i = 0; i < truth.wall_temperature_celsius.size(); ++i) {
    walls.push_back({{"id", world.walls[i].id},
                     {"temperature_celsius", truth.wall_temperature_celsius[i]},
                     {"standing", static_cast<bool>(truth.wall_standing[i])}});
  }
  return {{"world", world.name},
          {"time_seconds", truth.time_seconds},
          {"robot", ToJson(truth.map_from_robot)},
          {"odometry", truth.odom_from_robot ? ToJson(*truth.odom_from_robot) : nlohmann::json()},
          {"objects", objects},
          {"walls", walls}};
}

// "X,Y,Z,YAW_DEG": four finite numbers, within 10 m and a turn.
StatusOr<Mounting> ParseMounting(const std::string& text) {
  std::vector<double> v;
  std::size_t at = 0;
  while (at <= text.size() && v.size() < 5) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string field = text.substr(at, comma - at);
    char* end = nullptr;
    const double d = std::strtod(field.c_str(), &end);
    if (field.empty() || end != field.c_str() + field.size() || !std::isfinite(d)) {
      return Status::Error("'" + text + "': '" + field + "' is not a number (want X,Y,Z,YAW_DEG)");
    }
    v.push_back(d);
    at = comma + 1;
  }
  if (v.size() != 4) return Status::Error("'" + text + "': want four numbers, X,Y,Z,YAW_DEG");
  if (std::abs(v[0]) > 10 || std::abs(v[1]) > 10 || std::abs(v[2]) > 10 || std::abs(v[3]) > 360) {
    return Status::Error("'" + text + "': a mounting within 10 m and 360 deg of the robot's centre");
  }
  Mounting m;
  m.x_meters = v[0];
  m.y_meters = v[1];
  m.z_meters = v[2];
  m.yaw_radians = DegreesToRadians(v[3]);
  return m;
}

// One shape for every source's health, device or not.
nlohmann::json SourceJson(const std::string& description, const SourceStatus& st) {
  nlohmann::json j = {{"description", description},  {"state", ToString(st.state)},
                      {"messages", st.messages_delivered}, {"errors", st.errors},
                      {"last_stamp_seconds", st.last_stamp_seconds}, {"last_error", st.last_error},
                      {"connected", st.connected}, {"connections", st.connections},
                      {"frames_dropped", st.frames_dropped}, {"rate_hz", st.rate_hz},
                      {"device", st.device}};
  j["clock_offset_seconds"] = st.clock_offset_seconds ? nlohmann::json(*st.clock_offset_seconds) : nlohmann::json();
  return j;
}

// What the simulator keeps in the saved state: where it stood, in which world.
nlohmann::json SimulatorStateJson(const sim::SimulatorSource& source) {
  const sim::SimulatorResumePoint p = source.CurrentResumePoint();
  return {{"world", source.world().name}, {"time_seconds", p.time_seconds},
          {"x_meters", p.map_from_robot.x_meters}, {"y_meters", p.map_from_robot.y_meters},
          {"theta_radians", p.map_from_robot.theta_radians}, {"next_waypoint", p.next_waypoint},
          {"tour_finished", p.tour_finished}};
}

// The simulator goes on from a saved state of the same world; anything else starts it afresh.
Status ResumeSimulator(const nlohmann::json& saved, sim::SimulatorSource* source) {
  if (!saved.is_object()) return Status::Error("the saved state holds no simulator");
  if (saved.value("world", std::string()) != source->world().name) {
    return Status::Error("the saved state is of world '" + saved.value("world", std::string()) + "', not '" +
                         source->world().name + "'");
  }
  try {
    sim::SimulatorResumePoint p;
    p.time_seconds = saved.at("time_seconds").get<double>();
    p.map_from_robot = {saved.at("x_meters").get<double>(), saved.at("y_meters").get<double>(),
                        saved.at("theta_radians").get<double>()};
    p.next_waypoint = saved.at("next_waypoint").get<std::size_t>();
    p.tour_finished = saved.at("tour_finished").get<bool>();
    return source->Resume(p);
  } catch (const nlohmann::json::exception& e) {
    return Status::Error(std::string("the saved simulator state is malformed: ") + e.what());
  }
}

}  // namespace

int RunServe(const std::vector<std::string>& args) {
  UseMmapForTiles();
  Flags flags("serve",
              "Runs the live server: a sensor source (the built-in simulator by default, or a replayed\n"
              "CARMEN log) feeding the pipeline, and HTTP on one port with the console and /api/v1.\n"
              "Prints the URL to open. Stops on Ctrl-C (SIGINT) or SIGTERM.");
  flags.String("sim", "warehouse", "simulate this world (built-in name or world JSON file)");
  flags.String("replay", "", "replay this CARMEN log (plain or .gz) instead of simulating");
  flags.Double("speed", 1.0, "pace: 1 = real time, N = N times faster, 0 = as fast as possible");
  flags.Int("seed", 1, "simulator random seed");
  flags.String("config", "", "simulator options JSON (see config/simulator.json)");
  flags.Bool("no-odometry", "simulate a robot without wheel odometry");
  flags.String("robot", "", "the robot's devices, mountings and calibration in one file (cli/robot_config.h); "
               "instead of --laser, --thermal, --camera");
  flags.String("laser", "",
               "a live Hokuyo laser: scip2://HOST[:PORT] (Ethernet, port 10940) or scip2:///dev/ttyACM0 (USB); "
               "with no odometry source, the laser-only prior maps it");
  flags.StringList("camera",
                   "a live visible camera, NAME=http://[USER:PASS@]HOST[:PORT]/PATH (its MJPEG stream) or "
                   "NAME=v4l2:///dev/videoN[?width=W&height=H&fps=F] (a local UVC camera, its MJPEG passed through); NAME as "
                   "in the calibration, e.g. front_camera; may be given several times");
  flags.String("thermal", "",
               "a live thermal camera over GigE Vision: gige://ADDRESS_OR_ID[?units=10mK|100mK|raw&kelvin-per-count=K"
               "&kelvin-offset=K&rate=HZ] (FLIR A325: IRFormat TemperatureLinear)");
  flags.Double("laser-stall-timeout", 1.0,
               "with --laser: seconds without a scan before the device counts as stalled and is reconnected "
               "(at least 8 scan periods)");
  flags.String("laser-mount", "0,0,0,0", "with --laser: where it sits on the robot, X,Y,Z (m, forward, left, up) and YAW (deg)");
  flags.Bool("loop", "replay: start the log over at its end");
  flags.Double("fov-degrees", 180.0, "replay: field of view of FLASER/RLASER scans");
  flags.Bool("strict", "stop at the first malformed log line instead of skipping it");
  flags.String("host", "0.0.0.0", "address to listen on");
  flags.Int("port", 8080, "TCP port (0 = any free port)");
  flags.String("webui", RICHMAP_WEBUI_DIR, "folder of the console's static files");
  flags.Int("particles", 30, "the filter's particles (--backend rbpf)");
  AddSlamConfigFlag(&flags);
  // The graph: loops closed on its own thread, the mapper never waiting; a recorded session keeps
  // where they landed and replays to the same map (docs/slam-graph.md, "Which back end by default").
  AddBackendFlag(&flags, "graph");
  flags.Double("tile-rate", 5.0, "map tile updates per second to each viewer (coalesced)");
  flags.Double("thermal-min", 0.0, "thermal feed palette: C at the cold end");
  flags.Double("thermal-max", 150.0, "thermal feed palette: C at the hot end");
  AddFusionFlags(&flags);
  flags.Double("duration", 0.0, "simulator: stop the robot after this many simulated seconds (0 = never)");
  flags.Bool("exit-when-done", "exit (writing --out-map, --out-trajectory) once the simulation or the replayed log has ended");
  flags.String("record", "", "record what the mapper receives into this folder (our log format, rotating files, "
               "synced every second): `serve --replay DIR` and `richmap map --log DIR` rebuild the map");
  flags.Double("record-image-rate", 2.0, "with --record: thermal frames and camera pictures kept per second and camera");
  flags.String("state", "", "keep the map in this folder, saved every --state-interval s (never a half file); started "
               "again with the same folder, the server resumes the map, its objects and path, and goes on mapping");
  flags.Double("state-interval", 2.0, "with --state: seconds between saves (0.2-5)");
  flags.String("out-map", "", "at exit, write the map's files here, as `richmap map --out-map` does");
  flags.String("out-trajectory", "", "at exit, write every scan's pose here (t x y theta), as `slam --out-trajectory` does");
  flags.String("tls-cert", "", "PEM certificate chain: serve https and wss on the same port as http (certs/make-dev-cert.sh)");
  flags.String("tls-key", "", "PEM private key of --tls-cert");
  flags.String("commander-token", "",
               "clients must present this token (?token=, or Authorization: Bearer) to drive or export; "
               "without one every client commands. Default: $RICHMAP_COMMANDER_TOKEN");
  if (std::optional<int> exit_code = flags.ParseForCommand(args)) return *exit_code;
  if (static_cast<int>(flags.WasGiven("sim")) + flags.WasGiven("replay") + flags.WasGiven("laser") + flags.WasGiven("robot") > 1) {
    std::cerr << "serve: give one of --sim, --replay, --laser or --robot\n";
    return 2;
  }
  // The devices, from the flags or from --robot.
  std::string laser_uri = flags.GetString("laser"), laser_mount_text = flags.GetString("laser-mount"),
              thermal_uri = flags.GetString("thermal");
  std::vector<std::string> camera_specs = flags.GetStrings("camera");
  double laser_stall_timeout = flags.GetDouble("laser-stall-timeout");
  std::optional<Mounting> robot_laser_mount;
  std::optional<RigCalibration> robot_calibration;
  if (!flags.GetString("robot").empty()) {
    if (flags.WasGiven("thermal") || flags.WasGiven("camera") || flags.WasGiven("laser-mount")) {
      std::cerr << "serve: --robot names the devices; give --thermal, --camera and --laser-mount in it, not as flags\n";
      return 2;
    }
    const std::string path = flags.GetString("robot");
    StatusOr<std::string> text = ReadTextFile(path);
    if (!text.ok()) {
      std::cerr << "serve: " << text.status().message() << "\n";
      return 1;
    }
    const std::size_t slash = path.rfind('/');
    StatusOr<RobotConfig> robot = ParseRobotConfig(*text, path, slash == std::string::npos ? "." : path.substr(0, slash));
    if (!robot.ok()) {
      std::cerr << "serve: " << robot.status().message() << "\n";
      return 2;
    }
    laser_uri = robot->laser_uri;
    robot_laser_mount = robot->laser_mount;
    laser_stall_timeout = robot->laser_stall_timeout_seconds;
    thermal_uri = robot->thermal_uri;
    camera_specs.clear();
    for (const auto& [name, uri] : robot->cameras) camera_specs.push_back(name + "=" + uri);
    if (!robot->calibration_path.empty() && flags.GetString("calibration").empty()) {
      StatusOr<RigCalibration> loaded = LoadCalibrationFile(robot->calibration_path);
      if (!loaded.ok()) {
        std::cerr << "serve: " << path << ": calibration: " << loaded.status().message() << "\n";
        return 1;
      }
      robot_calibration = *loaded;
    }
  }

  std::unique_ptr<SensorSource> source;
  std::optional<RigCalibration> simulator_calibration;  // a replayed log's comes from --calibration
  sim::SimulatorSource* simulator_source = nullptr;
  carmen::ReplaySource* replay_source = nullptr;
  std::string source_description;
  bool laser_only = flags.GetBool("no-odometry");
  if (flags.WasGiven("laser") && laser_uri.empty()) {
    std::cerr << "serve: --laser needs an address (scip2://HOST[:PORT] or scip2:///dev/ttyACM0)\n";
    return 2;
  }
  if (!laser_uri.empty()) {
    StatusOr<hokuyo::HokuyoOptions> laser = hokuyo::ParseScip2Uri(laser_uri);
    if (!laser.ok()) {
      std::cerr << "serve: --laser " << laser.status().message() << "\n";
      return 2;
    }
    StatusOr<Mounting> mount = robot_laser_mount ? StatusOr<Mounting>(*robot_laser_mount) : ParseMounting(laser_mount_text);
    if (!mount.ok()) {
      std::cerr << "serve: --laser-mount " << mount.status().message() << "\n";
      return 2;
    }
    laser->robot_from_laser = *mount;
    laser->stall_timeout_seconds = laser_stall_timeout;
    if (Status s = laser->Validate(); !s.ok()) {
      std::cerr << "serve: " << s.message() << "\n";
      return 2;
    }
    source = std::make_unique<device::DeviceSource>("laser", hokuyo::HokuyoSessionFactory(*laser));
    source_description = "Hokuyo laser at " + laser->Description();
    laser_only = true;  // no odometry source yet: scan matching gives the motion prior
  } else if (!flags.GetString("replay").empty()) {
    carmen::ReplayOptions replay;
    replay.path = flags.GetString("replay");
    replay.speed = flags.GetDouble("speed");
    replay.loop = flags.GetBool("loop");
    replay.reader.parse.flaser_field_of_view_degrees = flags.GetDouble("fov-degrees");
    replay.reader.strict = flags.GetBool("strict");
    if (Status s = replay.Validate(); !s.ok()) {
      std::cerr << "serve: " << s.message() << "\n";
      return 2;
    }
    // A log without odometry is replayed into the laser-only prior (cli/odometry_motion.h).
    if (!laser_only && !LogOdometryMoves(replay.path, replay.reader)) {
      std::cerr << "serve: " << replay.path << NoOdometryNotice();
      laser_only = true;
    }
    auto owned = std::make_unique<carmen::ReplaySource>(replay);
    replay_source = owned.get();
    source = std::move(owned);
    source_description = "replayed log '" + replay.path + "'";
  } else {
    StatusOr<sim::World> world = sim::LoadWorld(flags.GetString("sim"));
    if (!world.ok()) {
      std::cerr << "serve: " << world.status().message() << "\n";
      return 1;
    }
    StatusOr<sim::SimulatorOptions> options = LoadSimulatorOptions(flags.GetString("config"));
    if (!options.ok()) {
      std::cerr << "serve: " << options.status().message() << "\n";
      return 1;
    }
    if (flags.GetBool("no-odometry")) options->odometry.enabled = false;
    if (Status s = options->Validate(); !s.ok()) {
      std::cerr << "serve: " << s.message() << "\n";
      return 1;
    }
    source_description = "simulated world '" + world->name + "'";
    simulator_calibration = sim::TrueCalibration(*options);
    auto simulator = std::make_unique<sim::Simulator>(std::move(world).value(), *options,
                                                      static_cast<std::uint64_t>(flags.GetInt("seed")));
    sim::SimulatorSourceOptions source_options;
    source_options.speed = flags.GetDouble("speed");
    source_options.duration_seconds = flags.GetDouble("duration");
    if (Status s = source_options.Validate(); !s.ok()) {
      std::cerr << "serve: " << s.message() << "\n";
      return 2;
    }
    auto owned = std::make_unique<sim::SimulatorSource>(std::move(simulator), source_options);
    simulator_source = owned.get();
    source = std::move(owned);
  }

  // Cameras: devices of their own beside the main source, each on its own thread.
  std::vector<std::pair<std::string, std::unique_ptr<SensorSource>>> cameras;
  for (const std::string& given : camera_specs) {
    const std::size_t eq = given.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "serve: --camera must be NAME=http://HOST/PATH or NAME=v4l2:///dev/videoN, got '" << given << "'\n";
      return 2;
    }
    const std::string name = given.substr(0, eq);
    std::string description;
    StatusOr<device::SessionFactory> factory = camera::CameraSessionFactory(name, given.substr(eq + 1), &description);
    if (!factory.ok()) {
      std::cerr << "serve: --camera " << factory.status().message() << "\n";
      return 2;
    }
    cameras.emplace_back("camera " + name + " at " + description,
                         std::make_unique<device::DeviceSource>(name, std::move(factory).value()));
  }

  if (!thermal_uri.empty()) {
    StatusOr<thermal::GigeThermalOptions> options = thermal::ParseGigeUri(thermal_uri);
    if (!options.ok()) {
      std::cerr << "serve: --thermal " << options.status().message() << "\n";
      return 2;
    }
    cameras.emplace_back("thermal camera at " + options->Description(),
                         std::make_unique<device::DeviceSource>("thermal", thermal::GigeThermalSessionFactory(*options)));
  }

  std::mutex health_mutex;
  SensorHealth health;
  auto status_json = [&]() {
    nlohmann::json sensors = nlohmann::json::object();
    {
      std::lock_guard<std::mutex> lock(health_mutex);
      for (const auto& [name, s] : health.sensors()) {
        sensors[name] = {{"messages", s.messages}, {"rejected", s.rejected}, {"rate_hz", s.rate_hz},
                         {"last_stamp_seconds", s.last_stamp_seconds}, {"last_error", s.last_error}};
      }
    }
    nlohmann::json devices = nlohmann::json::array();
    for (const auto& [description, camera_source] : cameras) devices.push_back(SourceJson(description, camera_source->CurrentStatus()));
    nlohmann::json j = {{"source", SourceJson(source_description, source->CurrentStatus())}, {"devices", devices},
                        {"sensors", sensors}};
    if (simulator_source != nullptr) j["simulator"] = TruthJson(*simulator_source);
    return j;
  };

  server::HttpServerOptions http;
  http.address = flags.GetString("host");
  http.port = static_cast<int>(flags.GetInt("port"));
  http.tile_rate_hz = flags.GetDouble("tile-rate");
  if (Status s = http.Validate(); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  if (flags.GetString("tls-cert").empty() != flags.GetString("tls-key").empty()) {
    std::cerr << "serve: give --tls-cert and --tls-key together\n";
    return 2;
  }
  if (!flags.GetString("tls-cert").empty()) {
    StatusOr<std::string> certificate = ReadTextFile(flags.GetString("tls-cert"));
    StatusOr<std::string> key = ReadTextFile(flags.GetString("tls-key"));
    if (!certificate.ok() || !key.ok()) {
      std::cerr << "serve: " << (certificate.ok() ? key.status() : certificate.status()).message() << "\n";
      return 1;
    }
    http.tls_certificate_pem = *certificate;
    http.tls_private_key_pem = *key;
  }
  server::AccessPolicy access;
  access.commander_token = flags.GetString("commander-token");
  if (access.commander_token.empty()) {
    if (const char* env = std::getenv("RICHMAP_COMMANDER_TOKEN")) access.commander_token = env;
  }
  // A source without odometry (a laser alone) always maps with the laser-only prior.
  StatusOr<SlamOptions> configured = SlamOptionsFromFlags(
      flags, SlamOptions{}, {"particles"}, [&](const std::string&, SlamOptions* o) {
        o->particles = static_cast<int>(flags.GetInt("particles"));
      });
  if (!configured.ok()) {
    std::cerr << "serve: " << configured.status().message() << "\n";
    return 2;
  }
  SlamOptions slam_options = *configured;
  if (laser_only) slam_options.use_odometry = false;
  const float thermal_min = static_cast<float>(flags.GetDouble("thermal-min"));
  const float thermal_max = static_cast<float>(flags.GetDouble("thermal-max"));
  if (!(thermal_max > thermal_min)) {
    std::cerr << "serve: --thermal-max must be above --thermal-min\n";
    return 2;
  }
  StatusOr<FusionSetup> fusion = FusionFromFlags(flags, simulator_calibration ? simulator_calibration : robot_calibration,
                                                 simulator_calibration ? ModelSet::kSimulator : ModelSet::kRealPhotos);
  if (!fusion.ok()) {
    std::cerr << "serve: " << fusion.status().message() << "\n";
    return 1;
  }
  RichMapperOptions mapper_options;
  mapper_options.slam = slam_options;
  const StatusOr<SlamBackend> backend = BackendFromFlags(flags);
  if (!backend.ok()) {
    std::cerr << "serve: " << backend.status().message() << "\n";
    return 2;
  }
  mapper_options.backend = *backend;
  NoteFilterFlagsUnused(flags, *backend, "serve");
  ApplyFusion(*fusion, &mapper_options);
  if (Status s = mapper_options.Validate(); !s.ok()) {
    std::cerr << "serve: " << s.message() << "\n";
    return 2;
  }
  // Detection never runs on the mapper's thread: the worker hands the mapper boxes only.
  LiveMapper mapper(mapper_options, nullptr, !flags.GetString("out-trajectory").empty());
  std::unique_ptr<carmen::LogRecorder> recorder;
  if (!flags.GetString("record").empty()) {
    carmen::RecorderOptions record;
    record.folder = flags.GetString("record");
    record.image_rate_hz = flags.GetDouble("record-image-rate");
    record.record_landings = mapper_options.backend == SlamBackend::kGraph;
    StatusOr<std::unique_ptr<carmen::LogRecorder>> opened = carmen::LogRecorder::Open(record);
    if (!opened.ok()) {
      std::cerr << "serve: " << opened.status().message() << "\n";
      return 1;
    }
    recorder = std::move(opened).value();
    // The session carries its rig's calibration, so a replay places the cameras as live.
    if (fusion->calibration) {
      std::ofstream calibration(record.folder + "/calibration.yaml");
      calibration << FormatCalibrationYaml(*fusion->calibration);
      if (!calibration) {
        std::cerr << "serve: cannot write " << record.folder << "/calibration.yaml\n";
        return 1;
      }
    }
    mapper.SetRecorder([r = recorder.get()](const SensorMessage& m) { r->Record(m); });
    mapper.SetLandingRecorder([r = recorder.get()](const OptimizationLanding& l) { r->RecordLanding(l); });
    std::cerr << "serve: recording into " << record.folder << "\n";
  }
  std::unique_ptr<DetectionWorker> detection_worker;
  if (fusion->detector && mapper_options.visible) {
    std::optional<BeamProjector> band_projector;
    band_projector.emplace(CameraModel(mapper_options.visible->intrinsics), mapper_options.visible->camera_from_laser,
                           BeamProjectorOptions{});
    detection_worker = std::make_unique<DetectionWorker>(fusion->detector, band_projector, DetectionWorkerOptions{},
                                                         [&mapper](CameraFrame boxes) { mapper.Push(std::move(boxes)); });
    std::cerr << "serve: detecting objects with " << fusion->detector_description << "\n";
  }

  // Crash recovery: resume from the newest saved state that reads, then save as we go.
  std::unique_ptr<server::StateWriter> state_writer;
  nlohmann::json resumed_json;
  bool resumed = false;
  if (!flags.GetString("state").empty()) {
    server::StateWriterOptions state_options;
    state_options.interval_seconds = flags.GetDouble("state-interval");
    if (Status s = state_options.Validate(); !s.ok()) {
      std::cerr << "serve: --" << s.message() << "\n";
      return 2;
    }
    StatusOr<server::StateStore> store = server::StateStore::Open(flags.GetString("state"));
    if (!store.ok()) {
      std::cerr << "serve: " << store.status().message() << "\n";
      return 1;
    }
    StatusOr<std::optional<server::LoadedState>> loaded = store->LoadNewest();
    if (!loaded.ok()) {
      // Mapping must go on: a new map, said loudly, the unreadable files kept aside.
      std::cerr << "serve: " << loaded.status().message() << "\nserve: starting a new map (the files are kept as *.refused)\n";
      resumed_json = {{"path", nullptr}, {"refused", nlohmann::json::array({loaded.status().message()})}};
    } else if (*loaded) {
      const server::LoadedState& state = **loaded;
      for (const std::string& why : state.refused) std::cerr << "serve: refused " << why << "; using the one before\n";
      // A simulation goes on where it stopped; a map of another world is no map of this one.
      std::string simulator_note;
      if (simulator_source != nullptr) {
        const nlohmann::json saved = state.state.sources.contains("simulator") ? state.state.sources["simulator"] : nlohmann::json();
        if (Status s = ResumeSimulator(saved, simulator_source); !s.ok()) {
          std::cerr << "serve: " << state.path << ": " << s.message() << "; give another --state folder\n";
          return 1;
        }
        simulator_note = ", the simulation at t=" + std::to_string(saved.value("time_seconds", 0.0)) + " s";
      }
      if (Status s = mapper.Resume(state.state.map); !s.ok()) {
        std::cerr << "serve: " << state.path << ": " << s.message() << "\n";
        return 1;
      }
      resumed = true;
      if (replay_source != nullptr) {
        replay_source->SkipUntil(state.state.map.stamp_seconds);
        simulator_note = ", the log replayed from after t=" + std::to_string(state.state.map.stamp_seconds) + " s";
      }
      std::cerr << "serve: resumed " << state.path << ": map version " << state.state.map.version << ", "
                << state.state.map.trajectory.size() << " trajectory nodes, "
                << state.state.map.instances.size() << " objects, mapped to t=" << state.state.map.stamp_seconds << " s"
                << simulator_note << "\n";
      resumed_json = {{"path", state.path}, {"map_version", state.state.map.version},
                      {"stamp_seconds", state.state.map.stamp_seconds},
                      {"nodes", state.state.map.trajectory.size()}, {"refused", state.refused}};
    }
    auto sources = [simulator_source]() {
      nlohmann::json j = nlohmann::json::object();
      if (simulator_source != nullptr) j["simulator"] = SimulatorStateJson(*simulator_source);
      return j;
    };
    state_writer = std::make_unique<server::StateWriter>(std::move(store).value(), [&mapper] { return mapper.Latest(); },
                                                         sources, state_options);
  }

  // A recorded session replayed once from its start lands the graph's optimisations where the
  // live run did; from a saved state or over again, its scans are counted otherwise.
  if (replay_source != nullptr && !resumed && !flags.GetBool("loop")) {
    FollowRecordedLandings(flags.GetString("replay"), mapper_options.backend, "serve",
                           [&mapper](std::vector<OptimizationLanding> plan) { return mapper.SetLandingPlan(std::move(plan)); });
  }

  server::LiveSources live;
  live.snapshot = [&mapper] { return mapper.Latest(); };
  live.pose_json = [&mapper] {
    const auto [stamp, pose] = mapper.LatestPose();
    return nlohmann::json{{"type", "pose"}, {"t", stamp}, {"x", pose.x_meters}, {"y", pose.y_meters},
                          {"theta", pose.theta_radians}}
        .dump();
  };
  const server::HttpServer* http_server = nullptr;  // set once it exists; its counters join the status
  // The status with the mapper's state and the path: for the WebSocket and for REST alike.
  auto full_status = [&] {
    nlohmann::json j = status_json();
    j["type"] = "status";
    if (server::SnapshotPtr snap = mapper.Latest()) {
      nlohmann::json path = nlohmann::json::array();
      const std::size_t step = std::max<std::size_t>(1, snap->path_meters.size() / 400);
      for (std::size_t i = 0; i < snap->path_meters.size(); i += step) {
        path.push_back({std::round(snap->path_meters[i].x() * 100) / 100, std::round(snap->path_meters[i].y() * 100) / 100});
      }
      j["mapper"] = {{"scans", snap->scans}, {"processed", snap->processed}, {"particles", snap->particles},
                     {"neff", snap->neff}, {"dropped", mapper.dropped()}, {"queue_depth", mapper.queue_depth()},
                     {"map_version", snap->version}, {"backend", snap->graph ? "graph" : "rbpf"}};
      if (snap->graph) {
        j["mapper"]["graph"] = {{"loop_searches", snap->graph->loop_searches}, {"loop_closures", snap->graph->loop_closures},
                                {"optimizations", snap->graph->optimizations},
                                {"optimization_waits", snap->graph->optimization_waits},
                                {"landing_plan_misses", snap->graph->landing_plan_misses}};
      }
      if (detection_worker) {
        const DetectionWorkerCounters d = detection_worker->counters();
        j["detector"] = {{"models", fusion->detector_description}, {"frames", d.submitted}, {"detected", d.detected},
                         {"skipped", d.skipped}, {"dropped", d.dropped}, {"failed", d.failed},
                         {"mean_milliseconds", d.mean_milliseconds}, {"last_error", d.last_error}};
      } else {
        j["detector"] = {{"models", fusion->detections == DetectionSource::kGroundTruth ? "ground truth" : "none"}};
      }
      const InputErrors refused = mapper.errors();
      nlohmann::json by_cause = nlohmann::json::object();
      for (int c = 0; c < static_cast<int>(GateCause::kCount); ++c) {
        if (refused.gate.refused[c] > 0) by_cause[ToString(static_cast<GateCause>(c))] = refused.gate.refused[c];
      }
      j["mapper"]["refused"] = {{"scans", refused.scans}, {"odometry", refused.odometry},
                                {"thermal_frames", refused.thermal_frames}, {"camera_frames", refused.camera_frames},
                                {"implausible", by_cause}, {"re_anchored", refused.gate.rebased},
                                {"last_error", refused.last_error}};
      j["removed_objects"] = server::RemovedObjectsJson(snap->removed_objects);
      if (http_server != nullptr) {
        const server::ServerCounters c = http_server->Counters();
        j["server"] = {{"viewers", c.viewers}, {"messages_sent", c.messages_sent}, {"bytes_sent", c.bytes_sent},
                       {"resyncs", c.resyncs}, {"dropped", c.dropped}, {"max_control_backlog", c.max_control_backlog},
                       {"max_dirty_tiles", c.max_dirty_tiles}, {"max_behind_bytes", c.max_behind_bytes}};
      }
      j["path"] = path;
      j["objects"] = server::ObjectsJson(snap->objects);
      if (state_writer) {
        j["state"] = state_writer->StatusJson();
        j["state"]["resumed"] = resumed_json;
      }
    }
    return j;
  };
  live.status_json = [&] { return full_status().dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); };
  live.role_of = [&access](const server::HttpRequest& request) { return access.RoleOf(request); };
  live.teleop = [&](const server::TeleopCommand& teleop, server::Role role) -> std::string {
    if (!server::AccessPolicy::Permits(role, server::Role::kCommander)) {
      return server::CommandErrorJson("teleop needs the commander role: open the console with ?token=...");
    }
    if (simulator_source == nullptr) return server::CommandErrorJson("teleop needs the simulator");
    simulator_source->SetVelocityCommand({std::clamp(teleop.linear_meters_per_second, -0.8, 0.8),
                                          std::clamp(teleop.angular_radians_per_second, -1.5, 1.5)});
    return "";
  };

  server::ApiRouter router(server::StaticFiles(flags.GetString("webui")), full_status, [&mapper] { return mapper.Latest(); },
                           access);
  server::HttpServer server(http, [&router](const server::HttpRequest& r) { return router.Handle(r); }, live);
  http_server = &server;

  // Block the stop signals in every thread started from here on; the main thread waits
  // for them with sigwait (no polling, no handler races).
  const sigset_t stop_signals = BlockStopSignals();

  if (Status s = server.Start(); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 1;
  }
  // Overlays: the latest scan's beams as pixels of each camera, sent with its frames for the
  // browser to draw (never burnt into the picture). Touched only on the source's thread.
  std::optional<BeamProjector> thermal_overlay, visible_overlay;
  if (mapper_options.thermal) {
    thermal_overlay.emplace(CameraModel(mapper_options.thermal->intrinsics), mapper_options.thermal->camera_from_laser,
                            BeamProjectorOptions{});
  }
  if (mapper_options.visible) {
    visible_overlay.emplace(CameraModel(mapper_options.visible->intrinsics), mapper_options.visible->camera_from_laser,
                            BeamProjectorOptions{});
  }
  // Sources run on threads of their own (one per device): the latest scan is shared under a lock.
  std::mutex scan_mutex;
  std::optional<LaserScan> shared_scan;
  auto latest = [&]() {
    std::lock_guard<std::mutex> lock(scan_mutex);
    return shared_scan;
  };
  auto overlay = [&](const std::optional<BeamProjector>& projector, const std::vector<Detection>& boxes,
                     double stamp_seconds) -> std::string {
    std::vector<ProjectedBeam> beams;
    double laser_stamp = 0.0;
    const std::optional<LaserScan> latest_scan = projector ? latest() : std::nullopt;
    // A scan more than 0.1 s from the frame would draw the walls where they no longer are.
    if (projector && latest_scan && std::abs(latest_scan->stamp_seconds - stamp_seconds) <= 0.1) {
      beams = projector->Project(*latest_scan);
      laser_stamp = latest_scan->stamp_seconds;
    }
    return server::OverlayJson(boxes, beams, laser_stamp);
  };
  SensorSink sink = [&](SensorMessage message) {
    {
      std::lock_guard<std::mutex> lock(health_mutex);
      if (!health.Record(message).ok()) return;  // counted there; goes no further
    }
    if (const auto* scan = std::get_if<LaserScan>(&message)) {
      {
        std::lock_guard<std::mutex> lock(scan_mutex);
        shared_scan = *scan;
      }
      mapper.Push(std::move(message));
    } else if (std::holds_alternative<Odometry>(message)) {
      mapper.Push(std::move(message));
    } else if (const auto* thermal = std::get_if<ThermalFrame>(&message)) {
      // Colourised once for every viewer, then handed to the mapper for fusion.
      StatusOr<std::vector<std::uint8_t>> jpeg = EncodeJpeg(server::ColorizeThermal(*thermal, thermal_min, thermal_max), 85);
      if (jpeg.ok()) {
        server.PublishVideo(1, std::make_shared<const std::vector<std::uint8_t>>(server::EncodeVideoMessage(
                                   server::Feed::kThermal, thermal->stamp_seconds, thermal->width, thermal->height,
                                   thermal_min, thermal_max, *jpeg, overlay(thermal_overlay, {}, thermal->stamp_seconds))));
      }
      mapper.Push(std::move(message));
    } else if (const auto* frame = std::get_if<CameraFrame>(&message)) {
      // The camera's own JPEG, framed once for every viewer (a replayed log may hold boxes only).
      if (frame->jpeg) {
        server.PublishVideo(0, std::make_shared<const std::vector<std::uint8_t>>(server::EncodeVideoMessage(
                                   server::Feed::kVisible, frame->stamp_seconds, frame->width, frame->height, 0, 0,
                                   *frame->jpeg, overlay(visible_overlay, frame->detections, frame->stamp_seconds))));
      }
      if (detection_worker) {
        detection_worker->Submit(*frame, latest());  // the cascades look at the pixels
      } else if (frame->has_detections && fusion->detections == DetectionSource::kGroundTruth) {
        CameraFrame boxes_only = *frame;  // the mapper needs the boxes, not the pixels
        boxes_only.jpeg.reset();
        mapper.Push(std::move(boxes_only));
      }
    }
  };
  Status started = source->Start(sink);
  for (auto& [description, camera_source] : cameras) {
    if (started.ok()) started = camera_source->Start(sink);
  }
  if (!started.ok()) {
    std::cerr << "serve: " << started.message() << "\n";
    return 1;
  }
  const std::string shown_host = http.address == "0.0.0.0" ? "localhost" : http.address;
  std::cout << "richmap: serving " << source_description << " at http://" << shown_host << ":" << server.port() << "/";
  if (!http.tls_certificate_pem.empty()) std::cout << " and https://" << shown_host << ":" << server.port() << "/";
  std::cout << "  (Ctrl-C to stop)" << std::endl;

  std::function<bool()> source_done;
  if (flags.GetBool("exit-when-done")) {
    source_done = [&] {
      const SourceStatus::State state = source->CurrentStatus().state;
      return state == SourceStatus::State::kFinished || state == SourceStatus::State::kFailed;
    };
  }
  const int signal_number = WaitForStop(stop_signals, source_done, ReturnFreedMemory, 10.0);
  if (signal_number > 0) {
    std::cout << "richmap: stopping (signal " << signal_number << ")" << std::endl;
  } else {
    std::cout << "richmap: the source has ended (" << ToString(source->CurrentStatus().state) << "); stopping" << std::endl;
  }
  for (auto& [description, camera_source] : cameras) camera_source->Stop();
  source->Stop();
  mapper.Finish();
  if (state_writer) state_writer->Stop();  // the last of the map is saved
  recorder.reset();  // what is queued is written and synced
  server.Stop();
  if (!flags.GetString("out-map").empty()) {
    if (Status s = mapper.WriteMap(flags.GetString("out-map"), source_description); !s.ok()) {
      std::cerr << "serve: " << s.message() << "\n";
      return 1;
    }
  }
  if (!flags.GetString("out-trajectory").empty()) {
    std::ofstream out(flags.GetString("out-trajectory"));
    out << "# richmap serve: best particle's trajectory at exit, t x y theta\n";
    char line[160];
    for (const auto& [stamp, pose] : mapper.Trajectory()) {
      std::snprintf(line, sizeof(line), "%.6f %.6f %.6f %.6f\n", stamp, pose.x_meters, pose.y_meters, pose.theta_radians);
      out << line;
    }
    if (!out) {
      std::cerr << "serve: cannot write " << flags.GetString("out-trajectory") << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace richmap::cli
