#include "cli/slam_config.h"

#include <iostream>

#include "cli/file_text.h"
#include "runtime/json_binder.h"

namespace richmap::cli {
namespace {

// One list of fields for reading and for printing: `B` is JsonBinder or JsonPrinter.
template <typename B>
void Fields(B& b, SlamOptions* o) {
  b.Bind("particles", &o->particles);
  b.Bind("resolution_meters", &o->resolution_meters);
  b.Bind("linear_update_meters", &o->linear_update_meters);
  b.Bind("angular_update_radians", &o->angular_update_radians);
  b.Bind("resample_threshold", &o->resample_threshold);
  b.Bind("max_usable_range_meters", &o->max_usable_range_meters);
  b.Bind("likelihood_gain", &o->likelihood_gain);
  b.Bind("proposal_linear_offset_meters", &o->proposal_linear_offset_meters);
  b.Bind("proposal_angular_offset_radians", &o->proposal_angular_offset_radians);
  b.Bind("min_matched_fraction", &o->min_matched_fraction);
  b.Bind("use_odometry", &o->use_odometry);
  b.Bind("scan_prior_sigma_meters", &o->scan_prior_sigma_meters);
  b.Bind("scan_prior_sigma_radians", &o->scan_prior_sigma_radians);
  b.Bind("max_speed_meters_per_second", &o->max_speed_meters_per_second);
  b.Bind("max_turn_radians_per_second", &o->max_turn_radians_per_second);
  b.Bind("extended_linear_window_meters", &o->extended_linear_window_meters);
  b.Bind("extended_angular_window_radians", &o->extended_angular_window_radians);
  b.Bind("local_map_nodes", &o->local_map_nodes);
  b.Bind("prior_candidates", &o->prior_candidates);
  b.Bind("prior_separation_meters", &o->prior_separation_meters);
  b.Bind("prior_separation_radians", &o->prior_separation_radians);
  b.Bind("see_through_penalty", &o->see_through_penalty);
  b.Bind("lateral_penalty_per_square_meter", &o->lateral_penalty_per_square_meter);
  b.Bind("constant_velocity_penalty_per_square_meter", &o->constant_velocity_penalty_per_square_meter);
  b.Bind("narrow_window_velocity_penalty_per_square_meter", &o->narrow_window_velocity_penalty_per_square_meter);
  b.Bind("max_map_radius_meters", &o->max_map_radius_meters);
  b.Bind("max_map_megabytes", &o->max_map_megabytes);
  b.Bind("seed", &o->seed);
  {
    auto m = b.Child("motion");
    m.Bind("srr", &o->motion.srr);
    m.Bind("srt", &o->motion.srt);
    m.Bind("str", &o->motion.str);
    m.Bind("stt", &o->motion.stt);
  }
  {
    auto m = b.Child("matcher");
    m.Bind("score_sigma_meters", &o->matcher.score_sigma_meters);
    m.Bind("likelihood_sigma_meters", &o->matcher.likelihood_sigma_meters);
    m.Bind("max_match_distance_meters", &o->matcher.max_match_distance_meters);
    m.Bind("kernel_cells", &o->matcher.kernel_cells);
    m.Bind("linear_step_meters", &o->matcher.linear_step_meters);
    m.Bind("angular_step_radians", &o->matcher.angular_step_radians);
    m.Bind("refinements", &o->matcher.refinements);
    m.Bind("max_beams", &o->matcher.max_beams);
  }
  {
    auto c = b.Child("correlative");
    c.Bind("linear_window_meters", &o->correlative.linear_window_meters);
    c.Bind("angular_window_radians", &o->correlative.angular_window_radians);
    c.Bind("sigma_meters", &o->correlative.sigma_meters);
    c.Bind("free_space_penalty", &o->correlative.free_space_penalty);
    c.Bind("field_radius_meters", &o->correlative.field_radius_meters);
    c.Bind("pyramid_depth", &o->correlative.pyramid_depth);
  }
  {
    auto g = b.Child("graph");
    g.Bind("local_map_nodes", &o->graph.local_map_nodes);
    g.Bind("sequential_sigma_meters", &o->graph.sequential_sigma_meters);
    g.Bind("sequential_sigma_radians", &o->graph.sequential_sigma_radians);
    g.Bind("weakest_sigma_meters", &o->graph.weakest_sigma_meters);
    g.Bind("front_min_linear_window_meters", &o->graph.front_min_linear_window_meters);
    g.Bind("front_window_per_meter", &o->graph.front_window_per_meter);
    g.Bind("front_max_linear_window_meters", &o->graph.front_max_linear_window_meters);
    g.Bind("front_min_angular_window_radians", &o->graph.front_min_angular_window_radians);
    g.Bind("front_window_per_radian", &o->graph.front_window_per_radian);
    g.Bind("front_angular_window_per_meter", &o->graph.front_angular_window_per_meter);
    g.Bind("front_max_angular_window_radians", &o->graph.front_max_angular_window_radians);
    g.Bind("front_candidates", &o->graph.front_candidates);
    g.Bind("front_candidate_separation_meters", &o->graph.front_candidate_separation_meters);
    g.Bind("front_candidate_separation_radians", &o->graph.front_candidate_separation_radians);
    g.Bind("front_field_radius_meters", &o->graph.front_field_radius_meters);
    g.Bind("fuse_odometry_above_match_sigma_meters", &o->graph.fuse_odometry_above_match_sigma_meters);
    g.Bind("live_redraw_above_meters", &o->graph.live_redraw_above_meters);
    g.Bind("loop_every_nodes", &o->graph.loop_every_nodes);
    g.Bind("loop_min_node_gap", &o->graph.loop_min_node_gap);
    g.Bind("loop_search_radius_meters", &o->graph.loop_search_radius_meters);
    g.Bind("loop_neighbourhood_nodes", &o->graph.loop_neighbourhood_nodes);
    g.Bind("loop_min_window_meters", &o->graph.loop_min_window_meters);
    g.Bind("loop_drift_fraction", &o->graph.loop_drift_fraction);
    g.Bind("loop_max_window_meters", &o->graph.loop_max_window_meters);
    g.Bind("loop_angular_window_radians", &o->graph.loop_angular_window_radians);
    g.Bind("loop_field_radius_meters", &o->graph.loop_field_radius_meters);
    g.Bind("loop_min_score", &o->graph.loop_min_score);
    g.Bind("loop_min_matched_fraction", &o->graph.loop_min_matched_fraction);
    g.Bind("loop_confirm_within_nodes", &o->graph.loop_confirm_within_nodes);
    g.Bind("loop_confirm_meters", &o->graph.loop_confirm_meters);
    g.Bind("loop_confirm_radians", &o->graph.loop_confirm_radians);
    g.Bind("loop_max_squared_mahalanobis", &o->graph.loop_max_squared_mahalanobis);
    g.Bind("loop_refuse_degenerate_with_odometry", &o->graph.loop_refuse_degenerate_with_odometry);
    g.Bind("loop_sigma_meters", &o->graph.loop_sigma_meters);
    g.Bind("loop_sigma_radians", &o->graph.loop_sigma_radians);
    g.Bind("loop_robust_scale", &o->graph.loop_robust_scale);
    g.Bind("optimize_every_nodes", &o->graph.optimize_every_nodes);
    g.Bind("optimization_lands_after_seconds", &o->graph.optimization_lands_after_seconds);
    g.Bind("point_to_line_without_odometry", &o->graph.point_to_line_without_odometry);
    g.Bind("keyframe_seconds", &o->graph.keyframe_seconds);
    g.Bind("track_speed_seconds", &o->graph.track_speed_seconds);
    g.Bind("track_prior_sigma_meters", &o->graph.track_prior_sigma_meters);
    g.Bind("track_prior_sigma_radians", &o->graph.track_prior_sigma_radians);
    g.Bind("track_degenerate_below_points", &o->graph.track_degenerate_below_points);
    g.Bind("tracked_weakest_sigma_meters", &o->graph.tracked_weakest_sigma_meters);
  }
}

class JsonPrinter {
 public:
  explicit JsonPrinter(nlohmann::json* out) : out_(out) {}
  template <typename T>
  void Bind(const char* key, T* value) {
    (*out_)[key] = *value;
  }
  JsonPrinter Child(const char* key) {
    (*out_)[key] = nlohmann::json::object();
    return JsonPrinter(&(*out_)[key]);
  }

 private:
  nlohmann::json* out_;
};

}  // namespace

StatusOr<SlamOptions> ParseSlamConfig(const std::string& json_text, const std::string& source_name, SlamOptions base) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    return Status::Error(source_name + ": not valid JSON: " + e.what());
  }
  Status status;
  {
    JsonBinder top(root, "slam", &status);
    Fields(top, &base);
  }
  if (!status.ok()) return status.WithContext(source_name + ": ");
  if (Status s = base.Validate(); !s.ok()) return s.WithContext(source_name + ": ");
  return base;
}

StatusOr<SlamOptions> LoadSlamConfig(const std::string& path, SlamOptions base) {
  StatusOr<std::string> text = ReadTextFile(path);
  if (!text.ok()) return text.status();
  return ParseSlamConfig(*text, path, base);
}

nlohmann::json SlamConfigJson(const SlamOptions& options) {
  nlohmann::json out = nlohmann::json::object();
  SlamOptions copy = options;
  JsonPrinter printer(&out);
  Fields(printer, &copy);
  return out;
}

void AddSlamConfigFlag(Flags* flags) {
  flags->String("slam-config", "", "SLAM options from this JSON file (names as in SlamOptions; `richmap slam "
                "--print-slam-config` prints every default); flags given as well win over it");
}

StatusOr<SlamOptions> SlamOptionsFromFlags(const Flags& flags, SlamOptions base, const std::vector<std::string>& flag_names,
                                           const std::function<void(const std::string&, SlamOptions*)>& apply) {
  for (const std::string& name : flag_names) apply(name, &base);
  if (!flags.GetString("slam-config").empty()) {
    StatusOr<SlamOptions> loaded = LoadSlamConfig(flags.GetString("slam-config"), base);
    if (!loaded.ok()) return loaded.status();
    base = *loaded;
    for (const std::string& name : flag_names) {
      if (flags.WasGiven(name)) apply(name, &base);
    }
  }
  if (Status s = base.Validate(); !s.ok()) return s;
  return base;
}

void AddBackendFlag(Flags* flags, const std::string& default_backend, bool offer_filter_then_graph) {
  std::string help =
      "rbpf: the particle filter (GMapping's algorithm); graph: one trajectory, scan-to-map matching and loop "
      "closures optimised as a pose graph (docs/slam-graph.md)";
  if (offer_filter_then_graph) help += "; rbpf+graph: the filter, then the graph with the filter's trajectory as odometry";
  flags->String("backend", default_backend, help);
}

StatusOr<SlamBackend> BackendFromFlags(const Flags& flags) {
  const std::string name = flags.GetString("backend");
  if (name == "rbpf") return SlamBackend::kRbpf;
  if (name == "graph") return SlamBackend::kGraph;
  return Status::Error("--backend must be rbpf or graph, not '" + name + "'");
}

void NoteFilterFlagsUnused(const Flags& flags, SlamBackend backend, const std::string& command) {
  if (backend != SlamBackend::kGraph) return;
  std::string given;
  for (const char* name : {"particles", "seed"}) {
    if (flags.Has(name) && flags.WasGiven(name)) given += std::string(given.empty() ? "" : " and ") + "--" + name;
  }
  if (!given.empty()) {
    std::cerr << command << ": " << given << " belong to the filter (--backend rbpf); the graph has no particles and no random numbers\n";
  }
}

}  // namespace richmap::cli
