#pragma once
// Plans a commander can print: the PlanModel drawn to true scale on standard paper, with a
// scale bar, a north arrow, a legend and a title block (DIN 14095 style), objects as ISO
// 7010-style symbols (F001 fire extinguisher, W029 gas cylinder warning). One drawing routine
// draws through a small canvas interface; a Cairo canvas makes the PDF (several pages with
// overlap marks when the building does not fit the sheet), and an SVG canvas writes
// millimetres (viewBox in mm) with one group per layer (`walls`, `temperature`, `objects`,
// `path`, `annotations`), which Cairo's own SVG surface cannot name.

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mapping/common/status.h"
#include "server/plan/plan_model.h"

namespace richmap::server {

enum class Paper { kA4, kA3, kA2 };

struct PlanOptions {
  int scale = 100;  // 1:scale; 0 = the largest standard scale that fits one sheet
  Paper paper = Paper::kA3;
  std::string title = "richmap plan";
  std::string date_text;       // printed in the title block ("2026-12-17 08:15 UTC")
  double north_degrees = 0.0;  // true north, clockwise from the map's +y (north up)
  // Any of walls, temperature, objects, removed, path, annotations, grid.
  std::set<std::string> layers = {"walls", "temperature", "objects", "path", "annotations"};
};

// "2026-12-17 08:15 UTC", for the title block.
std::string UtcNowText();

// From a query or command line: scale=50|100|200|500|1000|fit, paper=A4|A3|A2,
// layers=walls,objects,..., title=..., north=DEG. Unknown keys are refused by name.
StatusOr<PlanOptions> ParsePlanOptions(const std::map<std::string, std::string>& values);

// The page arrangement a plan gets: sheet size, orientation, scale, and how many sheets.
struct PlanLayout {
  double page_width_mm = 0.0, page_height_mm = 0.0;
  bool landscape = true;
  int scale = 100;
  int pages_x = 1, pages_y = 1;
  double map_x_mm = 0.0, map_y_mm = 0.0, map_width_mm = 0.0, map_height_mm = 0.0;  // the drawing area
  double window_x_meters = 0.0, window_top_meters = 0.0;  // map point at the first page's area's top-left
  double overlap_mm = 0.0;
  double mm_per_meter() const { return 1000.0 / scale; }
};
// `one_sheet`: grow the sheet instead of tiling (the SVG, which has no pages).
StatusOr<PlanLayout> LayoutPlan(const PlanModel& model, const PlanOptions& options, bool one_sheet);

StatusOr<std::vector<std::uint8_t>> RenderPlanPdf(const PlanModel& model, const PlanOptions& options);
StatusOr<std::string> RenderPlanSvg(const PlanModel& model, const PlanOptions& options);

}  // namespace richmap::server
