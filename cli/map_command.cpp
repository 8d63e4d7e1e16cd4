// `richmap map`: the rich map of a log, offline — the same RichMapper the live server runs.

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/flags.h"
#include "cli/fusion_flags.h"
#include "cli/file_text.h"
#include "cli/map_output.h"
#include "cli/odometry_motion.h"
#include "mapping/grid/hot_zones.h"
#include "cli/peak_memory.h"
#include "cli/recorded_landings.h"
#include "cli/slam_config.h"
#include "drivers/replay/carmen_reader.h"
#include "mapping/fusion/rich_mapper.h"
#include "runtime/thread_pool.h"
#include "server/export/map_image.h"
#include "server/export/rich_layers_export.h"
#include "server/http/api.h"

namespace richmap::cli {

int RunMap(const std::vector<std::string>& args) {
  Flags flags("map",
              "Builds the rich map of a log offline: SLAM on its laser (and odometry), the thermal camera's\n"
              "temperatures and the visible camera's detections fused into the best particle's map\n"
              "(RICHMAP_THERMAL / RICHMAP_CAMERA lines, docs/log-format.md; `richmap sim` writes them).\n"
              "Writes every layer as PNG for people and lossless files for tools, and the object\n"
              "instances as JSON:\n"
              "  PREFIX.pgm/.yaml/.png   occupancy (ROS map_server); the YAML's origin holds for all layers\n"
              "  PREFIX.temperature.png/.pfm, PREFIX.objects.png/.pfm, PREFIX.object_class.png\n"
              "  PREFIX.instances.json   object instances (and those removed) in the map frame");
  flags.String("log", "", "log with laser, odometry and camera lines (plain or .gz)", /*required=*/true);
  flags.String("out-map", "", "output prefix", /*required=*/true);
  flags.Bool("no-odometry", "ignore odometry: a correlative scan-to-map search gives the motion prior");
  flags.Int("particles", 30, "the filter's particles (--backend rbpf)");
  flags.Int("seed", 1, "random seed");
  flags.Int("threads", 0, "worker threads (0 = one per core)");
  AddFusionFlags(&flags);
  flags.Double("fov-degrees", 180.0, "field of view of FLASER/RLASER scans");
  flags.Bool("strict", "stop at the first malformed log line instead of skipping it");
  AddSlamConfigFlag(&flags);
  // The graph, as slam and serve: it closes loops the filter leaves to luck, and a session
  // serve --record wrote lands its optimisations here where the live ones did, so the replay is
  // the live map (docs/slam-graph.md, "Which back end by default").
  AddBackendFlag(&flags, "graph");
  if (std::optional<int> exit_code = flags.ParseForCommand(args)) return *exit_code;

  RichMapperOptions options;
  const StatusOr<SlamBackend> backend = BackendFromFlags(flags);
  if (!backend.ok()) {
    std::cerr << "map: " << backend.status().message() << "\n";
    return 2;
  }
  options.backend = *backend;
  NoteFilterFlagsUnused(flags, *backend, "map");
  StatusOr<SlamOptions> slam = SlamOptionsFromFlags(
      flags, SlamOptions{}, {"particles", "seed", "no-odometry"}, [&](const std::string& name, SlamOptions* o) {
        if (name == "particles") o->particles = static_cast<int>(flags.GetInt("particles"));
        if (name == "seed") o->seed = static_cast<std::uint64_t>(flags.GetInt("seed"));
        if (name == "no-odometry") o->use_odometry = !flags.GetBool("no-odometry");
      });
  if (!slam.ok()) {
    std::cerr << "map: " << slam.status().message() << "\n";
    return 2;
  }
  options.slam = *slam;
  // A folder `serve --record` wrote carries its rig's calibration.
  std::optional<RigCalibration> recorded_calibration;
  if (const std::string recorded = flags.GetString("log") + "/calibration.yaml";
      flags.GetString("calibration").empty() && std::filesystem::is_regular_file(recorded)) {
    StatusOr<RigCalibration> loaded = LoadCalibrationFile(recorded);
    if (!loaded.ok()) {
      std::cerr << "map: " << loaded.status().message() << "\n";
      return 1;
    }
    recorded_calibration = *loaded;
  }
  StatusOr<FusionSetup> fusion = FusionFromFlags(flags, recorded_calibration, ModelSet::kRealPhotos);
  if (!fusion.ok()) {
    std::cerr << "map: " << fusion.status().message() << "\n";
    return 1;
  }
  ApplyFusion(*fusion, &options);
  if (!fusion->calibration) {
    std::cerr << "map: no --calibration: camera lines cannot be placed, only occupancy is mapped\n";
  }
  if (Status s = options.Validate(); !s.ok()) {
    std::cerr << "map: " << s.message() << "\n";
    return 2;
  }
  carmen::ReaderOptions reader_options;
  reader_options.parse.flaser_field_of_view_degrees = flags.GetDouble("fov-degrees");
  reader_options.strict = flags.GetBool("strict");
  reader_options.parse.decode_camera_lines = options.thermal || options.visible;
  const std::string log_path = flags.GetString("log");
  StatusOr<std::unique_ptr<carmen::CarmenReader>> reader = carmen::CarmenReader::Open(log_path, reader_options);
  if (!reader.ok()) {
    std::cerr << "map: " << reader.status().message() << "\n";
    return 1;
  }

  // A log without odometry (cli/odometry_motion.h) is mapped with the laser alone.
  if (options.slam.use_odometry && !flags.WasGiven("no-odometry") && !LogOdometryMoves(log_path, reader_options)) {
    std::cerr << "map: " << log_path << NoOdometryNotice();
    options.slam.use_odometry = false;
  }

  ThreadPool pool(static_cast<int>(flags.GetInt("threads")));
  RichMapper mapper(options, [&pool](int n, const std::function<void(int)>& body) { pool.For(n, body); },
                    fusion->detector);
  if (fusion->detector) std::cerr << "map: detecting objects with " << fusion->detector_description << "\n";
  FollowRecordedLandings(log_path, options.backend, "map",
                         [&mapper](std::vector<OptimizationLanding> plan) { return mapper.SetLandingPlan(std::move(plan)); });
  const bool progress = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  double first_stamp = -1, last_stamp = 0;
  std::uint64_t messages = 0, refused = 0, frames_without_pixels = 0;
  // Streamed: a log with camera frames is hundreds of MB; only the frames of the last second stay.
  while (true) {
    StatusOr<std::optional<SensorMessage>> next = (*reader)->Next();
    if (!next.ok()) {
      std::cerr << "map: " << next.status().message() << "\n";
      return 1;
    }
    if (!next->has_value()) break;
    SensorMessage& m = **next;
    ++messages;
    if (auto* frame = std::get_if<CameraFrame>(&m); frame && fusion->detections != DetectionSource::kGroundTruth) {
      // Boxes a log carries (the simulator's truth) are used only when asked for; the cascades
      // look at the pixels instead, and a frame without pixels has nothing to show them.
      if (!frame->jpeg || fusion->detections == DetectionSource::kNone) {
        frames_without_pixels += frame->jpeg ? 0 : 1;
        continue;
      }
      frame->has_detections = false;
      frame->detections.clear();
    }
    const double stamp = StampSeconds(m);
    if (StatusOr<int> added = mapper.Add(m); !added.ok()) {
      if (++refused <= 20) {
        std::cerr << "map: " << log_path << ":" << (*reader)->stats().lines << ": " << added.status().message() << "\n";
      }
      continue;
    }
    if (first_stamp < 0) first_stamp = stamp;
    last_stamp = std::max(last_stamp, stamp);
    if (progress && messages % 200 == 0) {
      std::fprintf(stderr, "\r%.1f s of data, %d scans processed", stamp - first_stamp, mapper.processed());
    }
  }
  mapper.Flush();
  if (progress) std::fprintf(stderr, "\n");
  for (const auto& e : (*reader)->errors()) std::cerr << "map: skipped " << e << "\n";
  if (frames_without_pixels > 0) {
    std::cerr << "map: " << frames_without_pixels << " camera frames hold boxes but no image, so the cascades had "
              << "nothing to look at; --detections ground-truth maps the boxes the log carries\n";
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (mapper.processed() == 0) {
    std::cerr << "map: " << log_path << ": no scan could be mapped\n";
    return 1;
  }

  const std::string prefix = flags.GetString("out-map");
  if (Status s = WriteRichMapFiles(mapper, prefix, log_path); !s.ok()) {
    std::cerr << "map: " << s.message() << "\n";
    return 1;
  }
  const std::size_t removed_count = mapper.removed_instances().size();

  const InputErrors& errors = mapper.errors();
  const double data_seconds = std::max(0.0, last_stamp - first_stamp);
  if (errors.gate.refused_total() > 0) std::cerr << "map: refused as implausible: " << GateSummary(errors.gate) << "\n";
  std::fprintf(stderr,
               "map: %llu messages; %d scans, %d processed; refused %llu scans, %llu thermal and %llu camera frames; "
               "%zu object instances (%zu removed); %.1f s of data in %.1f s wall (%.1fx real time); peak memory %.0f MB\n",
               static_cast<unsigned long long>(messages), mapper.scans(), mapper.processed(),
               static_cast<unsigned long long>(errors.scans), static_cast<unsigned long long>(errors.thermal_frames),
               static_cast<unsigned long long>(errors.camera_frames), mapper.instances().size(), removed_count,
               data_seconds, wall, data_seconds / std::max(wall, 1e-9), PeakMemoryMegabytes());
  if (const GraphSlam* graph = mapper.graph()) {
    const GraphSlamStatistics& g = graph->statistics();
    std::fprintf(stderr, "map: the graph closed %d loops of %d searches; %d optimisations\n", g.loop_closures, g.loop_searches,
                 g.optimizations);
    if (g.landing_plan_misses > 0) {
      std::fprintf(stderr, "map: an optimisation started where the recorded session started none (other options or input?): "
                           "from there on they landed as the options say, and the map may differ from the live one\n");
    }
  }
  std::fprintf(stderr, "map: wrote %s.{pgm,yaml,png,temperature.png,temperature.pfm,objects.png,objects.pfm,object_class.png,instances.json,hot_zones.json}\n",
               prefix.c_str());
  for (const HotZone& z : FindHotZones(mapper.temperature(), kHotZoneCelsius)) {
    std::fprintf(stderr, "map: hot zone at (%.1f, %.1f) m, %.1f x %.1f m: %.0f C mean, %.0f C peak (%d cells)\n", z.centroid_meters.x(),
                 z.centroid_meters.y(), z.max_meters.x() - z.min_meters.x(), z.max_meters.y() - z.min_meters.y(), z.mean_celsius,
                 z.peak_celsius, z.cells);
  }
  return 0;
}

}  // namespace richmap::cli
