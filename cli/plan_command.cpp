// `richmap plan`: a printable plan (PDF, SVG) or GeoJSON of what `richmap map` wrote — the
// same drawing the server's /api/v1/plan.* endpoints make of the live map.

#include <iostream>

#include "cli/commands.h"
#include "cli/file_text.h"
#include "cli/flags.h"
#include "server/state/state_store.h"
#include "server/state/state_writer.h"
#include "server/plan/plan_geojson.h"
#include "server/plan/plan_input.h"
#include "server/plan/plan_render.h"

namespace richmap::cli {

int RunPlan(const std::vector<std::string>& args) {
  Flags flags("plan",
              "Draws the plan of a map that `richmap map` (or `serve --out-map`) wrote: walls traced as\n"
              "vectors and coloured by temperature band, hot zones with their peak, objects as ISO 7010\n"
              "symbols, the robot's path, a scale bar, north arrow, legend and title block, at true scale\n"
              "on standard paper (several sheets with overlap marks when it does not fit). The output's\n"
              "extension picks the format: .pdf, .svg (millimetres, one group per layer) or .geojson\n"
              "(RFC 7946; map metres, or WGS84 with --anchor).");
  flags.String("map", "", "the map's prefix (PREFIX.yaml, .pgm, .temperature.pfm, .instances.json, .path.json)");
  flags.String("state", "", "instead of --map: the folder of `serve --state` (its newest saved map; the server need not run)");
  flags.String("out", "", "plan.pdf, plan.svg or plan.geojson", true);
  flags.String("scale", "100", "1:N with N one of 50, 100, 200, 250, 500, 1000, or fit (the largest that fits one sheet)");
  flags.String("paper", "A3", "A4, A3 or A2 (the orientation is chosen to fit)");
  flags.String("title", "richmap plan", "the site's name, printed in the title block");
  flags.String("layers", "walls,temperature,objects,path,annotations", "any of walls, temperature, objects, removed, path, annotations, grid");
  flags.Double("north", 0.0, "true north, degrees clockwise from the map's +y axis (the north arrow)");
  flags.String("anchor", "", "GeoJSON: LAT,LON,HEADING of the map origin (degrees; heading: bearing of the map's +y)");
  if (std::optional<int> exit = flags.ParseForCommand(args)) return *exit;
  auto fail = [](const std::string& message) {
    std::cerr << "plan: " << message << "\n";
    return 1;
  };
  const std::string out = flags.GetString("out");
  auto ends_with = [&](const std::string& suffix) { return out.size() >= suffix.size() && out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0; };
  if (!ends_with(".pdf") && !ends_with(".svg") && !ends_with(".geojson") && !ends_with(".json")) {
    return fail("--out must end in .pdf, .svg or .geojson, got '" + out + "'");
  }
  char north[32];
  std::snprintf(north, sizeof(north), "%.6g", flags.GetDouble("north"));
  StatusOr<server::PlanOptions> options = server::ParsePlanOptions({{"scale", flags.GetString("scale")},
                                                                    {"paper", flags.GetString("paper")},
                                                                    {"title", flags.GetString("title")},
                                                                    {"layers", flags.GetString("layers")},
                                                                    {"north", north}});
  if (!options.ok()) return fail(options.status().message());
  options->date_text = server::UtcNowText();
  if (flags.GetString("map").empty() == flags.GetString("state").empty()) return fail("give one of --map PREFIX or --state DIR");
  StatusOr<server::PlanInput> input = Status::Error("no input");
  std::string source = flags.GetString("map");
  if (!flags.GetString("state").empty()) {
    // Read only: a plan never renames or removes the files of a server that may be running.
    StatusOr<std::optional<server::LoadedState>> loaded = server::LoadNewestState(flags.GetString("state"));
    if (!loaded.ok()) return fail(loaded.status().message());
    if (!*loaded) return fail(flags.GetString("state") + ": holds no saved map");
    for (const std::string& why : (*loaded)->refused) std::cerr << "plan: skipped " << why << "\n";
    source = (*loaded)->path;
    input = server::PlanInputFromSnapshot(server::SnapshotOfSavedMap((*loaded)->state.map));
  } else {
    input = server::LoadPlanInput(flags.GetString("map"));
  }
  if (!input.ok()) return fail(input.status().message());
  StatusOr<server::PlanModel> model = server::BuildPlanModel(*input);
  if (!model.ok()) return fail(source + ": " + model.status().message());
  std::string bytes;
  if (ends_with(".pdf")) {
    StatusOr<std::vector<std::uint8_t>> pdf = server::RenderPlanPdf(*model, *options);
    if (!pdf.ok()) return fail(pdf.status().message());
    bytes.assign(pdf->begin(), pdf->end());
  } else if (ends_with(".svg")) {
    StatusOr<std::string> svg = server::RenderPlanSvg(*model, *options);
    if (!svg.ok()) return fail(svg.status().message());
    bytes = std::move(*svg);
  } else {
    std::optional<server::GeoAnchor> anchor;
    if (!flags.GetString("anchor").empty()) {
      StatusOr<server::GeoAnchor> parsed = server::ParseGeoAnchor(flags.GetString("anchor"));
      if (!parsed.ok()) return fail("--anchor: " + parsed.status().message());
      anchor = *parsed;
    }
    bytes = server::PlanGeoJson(*model, anchor);
  }
  if (Status s = WriteFileAtomically(out, bytes); !s.ok()) return fail(s.message());
  StatusOr<server::PlanLayout> layout = server::LayoutPlan(*model, *options, ends_with(".svg"));
  std::cout << "plan: " << out << ": " << model->walls.size() << " wall outlines, " << model->hot_zones.size() << " hot zones, "
            << model->objects.size() << " objects, a path of " << model->path_meters.size() << " points (" << input->path_meters.size() << " nodes)";
  if (layout.ok() && !ends_with(".geojson") && !ends_with(".json")) {
    std::cout << "; 1:" << layout->scale << " on " << layout->pages_x * layout->pages_y << " sheet(s) of " << layout->page_width_mm << " x "
              << layout->page_height_mm << " mm";
  }
  std::cout << "\n";
  return 0;
}

}  // namespace richmap::cli
