#include <unistd.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <iostream>
#include <type_traits>

#include "cli/commands.h"
#include "cli/file_text.h"
#include "cli/flags.h"
#include "cli/odometry_motion.h"
#include "cli/slam_config.h"
#include "cli/peak_memory.h"
#include "mapping/evaluation/trajectory_metrics.h"
#include "drivers/replay/carmen_reader.h"
#include "mapping/sensor/input_gate.h"
#include "mapping/slam/graph_slam.h"
#include "mapping/slam/odometry_interpolation.h"
#include "mapping/slam/rbpf_slam.h"
#include "runtime/thread_pool.h"
#include "server/export/map_image.h"

namespace richmap::cli {
namespace {

// A pose estimate expressed against a trajectory node, resolved once the final best
// trajectory is known.
struct PendingPose {
  double stamp_seconds;
  int node_index;
  Rigid2 node_from_robot;
};

// The map in grey, the estimate in blue and the reference (aligned to the estimate by the
// SE(2) transform that fits them best) in red.
Status WriteTrajectoryPlot(const GridImage& image, const std::vector<StampedPose>& estimate,
                           const std::vector<StampedPose>& reference, const std::string& path) {
  const GridGeometry& g = image.geometry;
  if (g.width_cells == 0) return Status::Error("plot: the map is empty");
  cv::Mat grey(g.height_cells, g.width_cells, CV_8U, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat plot;
  cv::cvtColor(grey, plot, cv::COLOR_GRAY2RGB);
  auto pixel = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>((p.x() - g.origin_x_meters) / g.resolution_meters),
                     g.height_cells - 1 - static_cast<int>((p.y() - g.origin_y_meters) / g.resolution_meters));
  };
  auto draw = [&](const std::vector<StampedPose>& poses, const Rigid2& transform, const cv::Scalar& rgb) {
    for (std::size_t i = 1; i < poses.size(); ++i) {
      cv::line(plot, pixel(transform * poses[i - 1].pose.translation()), pixel(transform * poses[i].pose.translation()), rgb, 2,
               cv::LINE_AA);
    }
  };
  if (!reference.empty()) {
    const AbsoluteResult fit = EvaluateAbsolute(reference, estimate, 0.1);
    draw(reference, fit.truth_from_estimate, cv::Scalar(220, 30, 30));
  }
  draw(estimate, Rigid2{}, cv::Scalar(30, 90, 230));
  return server::WritePng(path, plot.cols, plot.rows, 3, plot.data);
}

// The particle set's diversity after each processed scan (issue: loop closure): a filter that
// resamples at most steps and keeps few distinct ancestors closes whichever loop luck picks.
struct DiversitySample {
  double stamp_seconds;
  double neff;  // before this step's resampling
  bool resampled;
  int distinct_10, distinct_50, distinct_200;  // distinct ancestors that many readings back
};

std::string DiversitySummary(const std::vector<DiversitySample>& d, int particles) {
  if (d.empty()) return "no processed scans";
  int resampled = 0;
  double neff_sum = 0, neff_min = 1e9;
  std::vector<int> at10, at50;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const DiversitySample& s = d[i];
    resampled += s.resampled;
    neff_sum += s.neff;
    neff_min = std::min(neff_min, s.neff);
    if (i >= 10) at10.push_back(s.distinct_10);  // once there is a reading that far back
    if (i >= 50) at50.push_back(s.distinct_50);
  }
  if (at10.empty()) at10.push_back(particles);
  if (at50.empty()) at50.push_back(particles);
  std::sort(at10.begin(), at10.end());
  std::sort(at50.begin(), at50.end());
  char line[300];
  std::snprintf(line, sizeof(line),
                "resampled at %d of %zu processed scans (%.0f %%); Neff mean %.1f, min %.1f of %d; distinct ancestors "
                "10 readings back: median %d, max %d; 50 back: median %d, max %d",
                resampled, d.size(), 100.0 * resampled / d.size(), neff_sum / d.size(), neff_min, particles,
                at10[at10.size() / 2], at10.back(), at50[at50.size() / 2], at50.back());
  return line;
}

Status WriteDiversityCsv(const std::vector<DiversitySample>& d, const std::string& path) {
  std::ofstream out(path);
  out << "processed,stamp_seconds,neff,resampled,distinct_ancestors_10,distinct_ancestors_50,distinct_ancestors_200\n";
  char line[200];
  for (std::size_t i = 0; i < d.size(); ++i) {
    std::snprintf(line, sizeof(line), "%zu,%.6f,%.3f,%d,%d,%d,%d\n", i + 1, d[i].stamp_seconds, d[i].neff,
                  d[i].resampled ? 1 : 0, d[i].distinct_10, d[i].distinct_50, d[i].distinct_200);
    out << line;
  }
  if (!out) return Status::Error("cannot write " + path);
  return Status::Ok();
}

// Neff / N (blue) and distinct ancestors 50 readings back / N (orange) against the processed
// scan's number; resamplings as ticks along the bottom.
Status WriteDiversitySvg(const std::vector<DiversitySample>& d, int particles, const std::string& path) {
  const double w = 900, h = 300, left = 50, right = 20, top = 20, bottom = 40;
  const double n = std::max<double>(1.0, static_cast<double>(d.size()));
  auto x = [&](std::size_t i) { return left + (w - left - right) * static_cast<double>(i) / n; };
  auto y = [&](double fraction) { return top + (h - top - bottom) * (1.0 - std::clamp(fraction, 0.0, 1.0)); };
  std::ofstream out(path);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (double f : {0.0, 0.5, 1.0}) {
    out << "<line x1=\"" << left << "\" x2=\"" << w - right << "\" y1=\"" << y(f) << "\" y2=\"" << y(f)
        << "\" stroke=\"#ccc\"/><text x=\"" << left - 6 << "\" y=\"" << y(f) + 4 << "\" text-anchor=\"end\">" << f << "</text>\n";
  }
  auto polyline = [&](const char* colour, auto value) {
    out << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1\" points=\"";
    for (std::size_t i = 0; i < d.size(); ++i) out << x(i) << "," << y(value(d[i]) / particles) << " ";
    out << "\"/>\n";
  };
  polyline("#1f77b4", [](const DiversitySample& s) { return s.neff; });
  polyline("#ff7f0e", [](const DiversitySample& s) { return static_cast<double>(s.distinct_50); });
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i].resampled) out << "<line x1=\"" << x(i) << "\" x2=\"" << x(i) << "\" y1=\"" << h - bottom + 4 << "\" y2=\"" << h - bottom + 10 << "\" stroke=\"#d62728\"/>";
  }
  out << "\n<text x=\"" << left << "\" y=\"" << h - 8 << "\">processed scans 1-" << d.size()
      << ": Neff / N (blue), distinct ancestors 50 readings back / N (orange), resamplings (red ticks); N = " << particles
      << "</text>\n</svg>\n";
  if (!out) return Status::Error("cannot write " + path);
  return Status::Ok();
}

OccupancyGrid FinalMap(const RbpfSlam& slam) { return slam.particle(slam.best_particle()).grid; }
OccupancyGrid FinalMap(const GraphSlam& slam) { return slam.Map(); }

// The log through one back end, then its outputs.
// `first_pass`: only the pose at every stamp is wanted (the filter's, for rbpf+graph): it is
// written there and no file is.
template <typename Slam>
int MapLog(Slam& slam, const Flags& flags, const SlamOptions& options, const carmen::LogContents* log, ThreadPool& pool,
           std::map<double, Rigid2>* first_pass = nullptr) {
  constexpr bool kFilter = std::is_same_v<Slam, RbpfSlam>;
  std::vector<PendingPose> pending;
  std::vector<Rigid2> odometry_at_node;  // by node index (odometry mode)
  std::optional<Rigid2> odometry;
  std::size_t scans_total = 0;
  for (const auto& m : log->messages) scans_total += std::holds_alternative<LaserScan>(m);
  const bool progress = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  std::size_t scans_seen = 0;
  double first_stamp = -1, last_stamp = 0;
  // The same plausibility gate the live mapper runs: a pose of 1e308 or a stamp of 1e12 s is
  // refused here with its line, and the map is the one it would be without it.
  InputGate gate;
  std::uint64_t refused_printed = 0;
  bool odometry_restarted = false;  // until the next processed scan, ODOM poses have no node to hang on
  std::vector<DiversitySample> diversity;  // one per processed scan
  int resamples_seen = 0;
  for (std::size_t index = 0; index < log->messages.size(); ++index) {
    const SensorMessage& m = log->messages[index];
    if (!options.use_odometry && std::holds_alternative<Odometry>(m)) continue;
    const InputGate::Verdict verdict = gate.Check(m);
    if (!verdict.status.ok()) {
      if (++refused_printed <= 20) {
        std::cerr << "slam: " << flags.GetString("log") << ":" << log->line_numbers[index] << ": "
                  << verdict.status.message() << "\n";
      }
      continue;
    }
    if (verdict.odometry_rebased) {
      std::cerr << "slam: " << flags.GetString("log") << ":" << log->line_numbers[index]
                << ": the odometry restarted; it continues from the latest estimate\n";
      slam.RestartOdometry();
      odometry_restarted = true;
    }
    const double stamp = StampSeconds(m);
    if (first_stamp < 0) first_stamp = stamp;
    last_stamp = std::max(last_stamp, stamp);
    if (const auto* odom = std::get_if<Odometry>(&m)) {
      odometry = odom->odom_from_robot;
      // One pose per stamp: an ODOM line at a scan's stamp adds nothing to the scan's pose.
      if (slam.statistics().processed > 0 && !odometry_restarted &&
          (pending.empty() || pending.back().stamp_seconds != stamp)) {
        pending.push_back({stamp, slam.last_processed_node_index(),
                           slam.odometry_at_last_processed_node().inverse() * odom->odom_from_robot});
      }
      continue;
    }
    const auto& scan = std::get<LaserScan>(m);
    ++scans_seen;
    // A laser line carries the odometry of its own moment; prefer it to the last ODOM line.
    std::optional<Rigid2> scan_odometry = scan.odom_from_robot ? scan.odom_from_robot : odometry;
    StatusOr<bool> processed = slam.AddScan(scan, options.use_odometry ? scan_odometry : std::optional<Rigid2>{});
    if (!processed.ok()) {
      if (++refused_printed <= 20) {
        std::cerr << "slam: " << flags.GetString("log") << ":" << log->line_numbers[index] << ": "
                  << processed.status().message() << "\n";
      }
      continue;
    }
    if (*processed) {
      odometry_restarted = false;
      if constexpr (kFilter) {
        const SlamStatistics& st = slam.statistics();
        diversity.push_back({stamp, st.last_neff, st.resamples > resamples_seen, slam.DistinctAncestors(10),
                             slam.DistinctAncestors(50), slam.DistinctAncestors(200)});
        resamples_seen = st.resamples;
      }
    }
    if (*processed && options.use_odometry) {
      odometry_at_node.resize(static_cast<std::size_t>(slam.last_processed_node_index()) + 1);
      odometry_at_node.back() = slam.odometry_at_last_processed_node();
    }
    // The scan's own estimate supersedes an odometry-propagated pose at the same stamp.
    if (!pending.empty() && pending.back().stamp_seconds == stamp) pending.pop_back();
    pending.push_back({stamp, slam.latest_node_index(), slam.latest_node_from_robot()});
    if (progress && (scans_seen % 10 == 0 || scans_seen == scans_total)) {
      const int width = 40, done = static_cast<int>(width * scans_seen / std::max<std::size_t>(1, scans_total));
      std::fprintf(stderr, "\r[%s%s] %zu/%zu scans", std::string(done, '#').c_str(), std::string(width - done, ' ').c_str(),
                   scans_seen, scans_total);
    }
  }
  if (progress) std::fprintf(stderr, "\n");
  if constexpr (!kFilter) slam.Finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::vector<Rigid2> nodes = slam.BestTrajectory();
  const OccupancyGrid final_map = FinalMap(slam);
  // A pose between two processed scans: offline the next node is known, so the odometry since
  // the first is bent to end on it, each increment trusted as the motion model says
  // (PosesBetweenReadings). Without it the 3-5 % scale error of odometry shows in every pose
  // between scans.
  std::vector<Rigid2> resolved(pending.size());
  for (std::size_t begin = 0; begin < pending.size();) {
    std::size_t end = begin;
    while (end < pending.size() && pending[end].node_index == pending[begin].node_index) ++end;
    const int node = pending[begin].node_index;
    const std::size_t k = static_cast<std::size_t>(node);
    if (node >= 0 && k < nodes.size()) {
      if (k + 1 < nodes.size() && k + 1 < odometry_at_node.size()) {
        std::vector<Rigid2> between;
        for (std::size_t i = begin; i < end; ++i) between.push_back(pending[i].node_from_robot);
        const std::vector<Rigid2> poses = PosesBetweenReadings(
            nodes[k], nodes[k + 1], between, odometry_at_node[k].inverse() * odometry_at_node[k + 1], options.motion);
        std::copy(poses.begin(), poses.end(), resolved.begin() + static_cast<std::ptrdiff_t>(begin));
      } else {
        for (std::size_t i = begin; i < end; ++i) resolved[i] = nodes[k] * pending[i].node_from_robot;
      }
    }
    begin = end;
  }
  auto resolve = [&](const PendingPose& p) { return resolved[static_cast<std::size_t>(&p - pending.data())]; };
  if (first_pass != nullptr) {
    for (const PendingPose& p : pending) {
      if (p.node_index >= 0 && p.node_index < static_cast<int>(nodes.size())) (*first_pass)[p.stamp_seconds] = resolve(p);
    }
  }
  if (first_pass == nullptr && !flags.GetString("out-trajectory").empty()) {
    std::ofstream out(flags.GetString("out-trajectory"));
    if (!out) {
      std::cerr << "slam: cannot write " << flags.GetString("out-trajectory") << "\n";
      return 1;
    }
    out << "# richmap slam: best particle's trajectory, t x y theta\n";
    char line[160];
    for (const PendingPose& p : pending) {
      if (p.node_index < 0 || p.node_index >= static_cast<int>(nodes.size())) continue;
      const Rigid2 pose = resolve(p);
      std::snprintf(line, sizeof(line), "%.6f %.6f %.6f %.6f\n", p.stamp_seconds, pose.x_meters, pose.y_meters, pose.theta_radians);
      out << line;
    }
  }
  if (first_pass == nullptr && !flags.GetString("out-map").empty()) {
    const GridImage image = RenderOccupancy(final_map, 205);
    if (Status s = server::WriteOccupancyMap(image, flags.GetString("out-map")); !s.ok()) {
      std::cerr << "slam: " << s.message() << "\n";
      return 1;
    }
  }
  if (first_pass == nullptr && !flags.GetString("plot").empty()) {
    std::vector<StampedPose> estimate;
    for (const PendingPose& p : pending) {
      if (p.node_index >= 0 && p.node_index < static_cast<int>(nodes.size())) {
        estimate.push_back({p.stamp_seconds, resolve(p)});
      }
    }
    std::vector<StampedPose> reference;
    if (!flags.GetString("reference").empty()) {
      StatusOr<std::vector<StampedPose>> parsed = LoadTrajectoryFile(flags.GetString("reference"));
      if (!parsed.ok()) {
        std::cerr << "slam: " << parsed.status().message() << "\n";
        return 1;
      }
      reference = std::move(parsed).value();
    }
    const GridImage image = RenderOccupancy(final_map, 205);
    if (Status s = WriteTrajectoryPlot(image, estimate, reference, flags.GetString("plot")); !s.ok()) {
      std::cerr << "slam: " << s.message() << "\n";
      return 1;
    }
  }
  const double data_seconds = std::max(0.0, last_stamp - first_stamp);
  if (gate.counts().refused_total() > 0) std::cerr << "slam: refused as implausible: " << GateSummary(gate.counts()) << "\n";
  const auto& st = slam.statistics();
  if constexpr (kFilter) {
    std::fprintf(stderr,
                 "slam: %d scans, %d processed, %d rejected, %d resamplings; %.1f s of data in %.1f s wall "
                 "(%.1fx real time); %d particles on %d threads; peak memory %.0f MB\n",
                 st.scans, st.processed, st.rejected, st.resamples, data_seconds, wall, data_seconds / std::max(wall, 1e-9),
                 options.particles, pool.size(), PeakMemoryMegabytes());
    std::fprintf(stderr, "slam: diversity: %s\n", DiversitySummary(diversity, options.particles).c_str());
    if (!flags.GetString("out-diversity").empty()) {
      if (Status s = WriteDiversityCsv(diversity, flags.GetString("out-diversity")); !s.ok()) {
        std::cerr << "slam: " << s.message() << "\n";
        return 1;
      }
    }
    if (!flags.GetString("plot-diversity").empty()) {
      if (Status s = WriteDiversitySvg(diversity, options.particles, flags.GetString("plot-diversity")); !s.ok()) {
        std::cerr << "slam: " << s.message() << "\n";
        return 1;
      }
    }
  } else {
    std::fprintf(stderr,
                 "slam: %d scans, %d processed, %d rejected; %d loop closures of %d searches (%d matches too far from the "
                 "estimate for its uncertainty, %d blind along a corridor), %d optimisations; %.1f s of "
                 "data in %.1f s wall (%.1fx real time) on %d threads; peak memory %.0f MB\n",
                 st.scans, st.processed, st.rejected, st.loop_closures, st.loop_searches, st.loop_inconsistent, st.loop_degenerate,
                 st.optimizations, data_seconds, wall,
                 data_seconds / std::max(wall, 1e-9), pool.size(), PeakMemoryMegabytes());
  }
  return 0;
}

}  // namespace

int RunSlam(const std::vector<std::string>& args) {
  Flags flags("slam",
              "Maps a CARMEN log offline, with or without odometry: by default with the graph back end (scan-to-map\n"
              "matching, loop closures, a pose graph), or with the RBPF (--backend rbpf: GMapping's algorithm with\n"
              "the improved proposal). Writes the final trajectory — one pose per scan of the log, processed or\n"
              "not, and one per ODOM stamp when the log has odometry — and its map as PGM + YAML (ROS map_server)\n"
              "and PNG.");
  flags.String("log", "", "CARMEN log (plain or .gz); required but with --print-slam-config");
  flags.Bool("no-odometry", "ignore odometry: a correlative scan-to-map search gives the motion prior");
  // The graph: ahead of the filter's worst seed on CSAIL, Intel and Intel laser only, the
  // same on every run, and 2-8 times faster (docs/slam-graph.md, "Which back end by default").
  AddBackendFlag(&flags, "graph", /*offer_filter_then_graph=*/true);
  flags.Int("particles", 30, "number of particles (rbpf)");
  flags.Int("seed", 1, "random seed");
  flags.Int("threads", 0, "worker threads (0 = one per core)");
  flags.Double("fov-degrees", 180.0, "field of view of FLASER/RLASER scans");
  flags.Bool("strict", "stop at the first malformed log line instead of skipping it");
  flags.Double("max-range", 30.0, "beams are used up to this range (m)");
  flags.String("out-trajectory", "", "write the trajectory here (t x y theta per line)");
  flags.String("out-map", "", "write PREFIX.pgm, PREFIX.yaml, PREFIX.png");
  flags.String("plot", "", "write a PNG of the trajectory (blue) over the map");
  flags.String("reference", "", "with --plot: a reference trajectory (t x y theta) drawn in red, SE(2)-aligned");
  flags.String("out-diversity", "", "with --backend rbpf: write, per processed scan, Neff, whether it resampled and the "
               "distinct ancestors 10, 50 and 200 readings back (CSV)");
  flags.String("plot-diversity", "", "with --backend rbpf: write an SVG of Neff / N and the distinct ancestors 50 readings back / N "
               "per processed scan");
  AddSlamConfigFlag(&flags);
  flags.Bool("print-slam-config", "print every SLAM option (with --slam-config and the flags applied) as JSON and exit");
  if (std::optional<int> exit_code = flags.ParseForCommand(args)) return *exit_code;
  StatusOr<SlamOptions> configured = SlamOptionsFromFlags(
      flags, SlamOptions{}, {"particles", "seed", "no-odometry", "max-range"}, [&](const std::string& name, SlamOptions* o) {
        if (name == "particles") o->particles = static_cast<int>(flags.GetInt("particles"));
        if (name == "seed") o->seed = static_cast<std::uint64_t>(flags.GetInt("seed"));
        if (name == "no-odometry") o->use_odometry = !flags.GetBool("no-odometry");
        if (name == "max-range") o->max_usable_range_meters = flags.GetDouble("max-range");
      });
  if (!configured.ok()) {
    std::cerr << "slam: " << configured.status().message() << "\n";
    return 2;
  }
  SlamOptions options = *configured;
  if (flags.GetBool("print-slam-config")) {
    std::cout << SlamConfigJson(options).dump(2) << "\n";
    return 0;
  }
  // rbpf+graph: the filter first, then the graph with the filter's trajectory as its odometry.
  const bool filter_then_graph = flags.GetString("backend") == "rbpf+graph";
  const StatusOr<SlamBackend> backend = filter_then_graph ? StatusOr<SlamBackend>(SlamBackend::kGraph) : BackendFromFlags(flags);
  if (!backend.ok()) {
    std::cerr << "slam: " << backend.status().message() << " (or rbpf+graph)\n";
    return 2;
  }
  if (flags.GetString("log").empty()) {
    std::cerr << "slam: --log is required\n";
    return 2;
  }
  if (!filter_then_graph) NoteFilterFlagsUnused(flags, *backend, "slam");
  if (flags.GetString("backend") != "rbpf" && (!flags.GetString("out-diversity").empty() || !flags.GetString("plot-diversity").empty())) {
    std::cerr << "slam: --out-diversity and --plot-diversity describe the particle set: they need --backend rbpf\n";
    return 2;
  }
  carmen::ReaderOptions reader_options;
  reader_options.parse.flaser_field_of_view_degrees = flags.GetDouble("fov-degrees");
  reader_options.strict = flags.GetBool("strict");
  reader_options.parse.decode_camera_lines = false;  // SLAM needs the laser and odometry only
  StatusOr<carmen::LogContents> log = carmen::ReadLog(flags.GetString("log"), reader_options);
  if (!log.ok()) {
    std::cerr << "slam: " << log.status().message() << "\n";
    return 1;
  }
  for (const auto& e : log->errors) std::cerr << "slam: skipped " << e << "\n";
  // A log without odometry (no ODOM lines, every laser pose the same, as a robot without wheel
  // encoders records) would leave the robot standing at its first scan: the laser-only prior
  // maps it instead, as --no-odometry would.
  OdometryMotion odometry_motion;
  for (const SensorMessage& m : log->messages) odometry_motion.See(m);
  if (options.use_odometry && !flags.WasGiven("no-odometry") && !odometry_motion.moved()) {
    std::cerr << "slam: " << flags.GetString("log") << NoOdometryNotice();
    options.use_odometry = false;
  }

  ThreadPool pool(static_cast<int>(flags.GetInt("threads")));
  const ParallelFor parallel = [&pool](int n, const std::function<void(int)>& body) { pool.For(n, body); };
  if (filter_then_graph) {
    std::map<double, Rigid2> filtered;
    {
      RbpfSlam filter(options, parallel);
      if (int code = MapLog(filter, flags, options, &*log, pool, &filtered); code != 0) return code;
    }
    // The filter's pose at each stamp stands in for the odometry; a stamp it has none for
    // (a refused line) is left out.
    carmen::LogContents second;
    for (std::size_t i = 0; i < log->messages.size(); ++i) {
      SensorMessage m = log->messages[i];
      const auto pose = filtered.find(StampSeconds(m));
      if (auto* odom = std::get_if<Odometry>(&m)) {
        if (pose == filtered.end()) continue;
        odom->odom_from_robot = pose->second;
      } else if (auto* scan = std::get_if<LaserScan>(&m)) {
        if (pose == filtered.end()) continue;
        scan->odom_from_robot = pose->second;
      }
      second.messages.push_back(std::move(m));
      second.line_numbers.push_back(log->line_numbers[i]);
    }
    SlamOptions graph_options = options;
    graph_options.use_odometry = true;
    GraphSlam slam(graph_options, parallel);
    return MapLog(slam, flags, graph_options, &second, pool);
  }
  if (*backend == SlamBackend::kGraph) {
    GraphSlam slam(options, parallel);
    return MapLog(slam, flags, options, &*log, pool);
  }
  RbpfSlam slam(options, parallel);
  return MapLog(slam, flags, options, &*log, pool);
}

}  // namespace richmap::cli