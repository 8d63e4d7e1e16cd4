#include "server/plan/plan_render.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>
#include <sstream>

namespace richmap::server {
namespace {

struct Colour {
  double r, g, b;
};
struct Stroke {
  Colour colour;
  double width_mm;
  bool dashed = false;
};
struct Point {
  double x, y;  // page millimetres, y down
};
enum class Anchor { kStart, kMiddle, kEnd };

constexpr Colour kBlack{0, 0, 0}, kWhite{1, 1, 1}, kGrey{0.55, 0.55, 0.55}, kLightGrey{0.85, 0.85, 0.85};
constexpr Colour kSafetyRed{0.80, 0.05, 0.10}, kSafetyYellow{0.98, 0.73, 0.0}, kPathBlue{0.10, 0.35, 0.85};
constexpr Colour kHotRed{0.85, 0.0, 0.0};

// What the drawing needs of an output; millimetres, y down.
class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual void EndPage() = 0;
  virtual void BeginLayer(const std::string& id) = 0;
  virtual void EndLayer() = 0;
  virtual void Clip(double x, double y, double w, double h) = 0;
  virtual void Unclip() = 0;
  virtual void Path(const std::vector<std::vector<Point>>& parts, bool closed, const std::optional<Colour>& fill,
                    const std::optional<Stroke>& stroke) = 0;
  virtual void Text(Point at, const std::string& text, double size_mm, Colour colour, bool bold, Anchor anchor) = 0;
};

class CairoPdfCanvas final : public Canvas {
 public:
  CairoPdfCanvas(double width_mm, double height_mm) {
    surface_ = cairo_pdf_surface_create_for_stream(&CairoPdfCanvas::Write, this, width_mm / 25.4 * 72.0, height_mm / 25.4 * 72.0);
    cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATOR, "richmap");
    cr_ = cairo_create(surface_);
    cairo_scale(cr_, 72.0 / 25.4, 72.0 / 25.4);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  }
  ~CairoPdfCanvas() override {
    if (cr_) cairo_destroy(cr_);
    if (surface_) cairo_surface_destroy(surface_);
  }
  StatusOr<std::vector<std::uint8_t>> Finish() {
    cairo_destroy(cr_);
    cr_ = nullptr;
    cairo_surface_finish(surface_);
    const cairo_status_t status = cairo_surface_status(surface_);
    cairo_surface_destroy(surface_);
    surface_ = nullptr;
    if (status != CAIRO_STATUS_SUCCESS) return Status::Error(std::string("cairo: ") + cairo_status_to_string(status));
    return std::move(bytes_);
  }
  void EndPage() override { cairo_show_page(cr_); }
  void BeginLayer(const std::string&) override {}
  void EndLayer() override {}
  void Clip(double x, double y, double w, double h) override {
    cairo_save(cr_);
    cairo_rectangle(cr_, x, y, w, h);
    cairo_clip(cr_);
  }
  void Unclip() override { cairo_restore(cr_); }
  void Path(const std::vector<std::vector<Point>>& parts, bool closed, const std::optional<Colour>& fill,
            const std::optional<Stroke>& stroke) override {
    cairo_new_path(cr_);
    for (const std::vector<Point>& part : parts) {
      if (part.empty()) continue;
      cairo_move_to(cr_, part[0].x, part[0].y);
      for (std::size_t i = 1; i < part.size(); ++i) cairo_line_to(cr_, part[i].x, part[i].y);
      if (closed) cairo_close_path(cr_);
    }
    cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_EVEN_ODD);
    if (fill) {
      cairo_set_source_rgb(cr_, fill->r, fill->g, fill->b);
      if (stroke) cairo_fill_preserve(cr_);
      else cairo_fill(cr_);
    }
    if (stroke) {
      cairo_set_source_rgb(cr_, stroke->colour.r, stroke->colour.g, stroke->colour.b);
      cairo_set_line_width(cr_, stroke->width_mm);
      const double dash[] = {1.5, 1.0};
      cairo_set_dash(cr_, dash, stroke->dashed ? 2 : 0, 0.0);
      cairo_stroke(cr_);
    }
  }
  void Text(Point at, const std::string& text, double size_mm, Colour colour, bool bold, Anchor anchor) override {
    cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size_mm);
    cairo_text_extents_t extents;
    cairo_text_extents(cr_, text.c_str(), &extents);
    const double shift = anchor == Anchor::kStart ? 0.0 : anchor == Anchor::kMiddle ? extents.x_advance / 2 : extents.x_advance;
    cairo_set_source_rgb(cr_, colour.r, colour.g, colour.b);
    cairo_move_to(cr_, at.x - shift, at.y);
    cairo_show_text(cr_, text.c_str());
  }

 private:
  static cairo_status_t Write(void* closure, const unsigned char* data, unsigned int length) {
    auto* self = static_cast<CairoPdfCanvas*>(closure);
    self->bytes_.insert(self->bytes_.end(), data, data + length);
    return CAIRO_STATUS_SUCCESS;
  }
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  std::vector<std::uint8_t> bytes_;
};

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') out += c;
    }
  }
  return out;
}

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", v);
  return buffer;
}

std::string Hex(Colour c) {
  char buffer[8];
  std::snprintf(buffer, sizeof(buffer), "#%02x%02x%02x", static_cast<int>(c.r * 255 + 0.5), static_cast<int>(c.g * 255 + 0.5),
                static_cast<int>(c.b * 255 + 0.5));
  return buffer;
}

class SvgCanvas final : public Canvas {
 public:
  SvgCanvas(double width_mm, double height_mm) {
    out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Number(width_mm) << "mm\" height=\"" << Number(height_mm)
         << "mm\" viewBox=\"0 0 " << Number(width_mm) << " " << Number(height_mm) << "\">\n"
         << "<rect x=\"0\" y=\"0\" width=\"" << Number(width_mm) << "\" height=\"" << Number(height_mm) << "\" fill=\"#ffffff\"/>\n";
  }
  std::string Finish() {
    while (open_groups_ > 0) EndLayer();
    out_ << "</svg>\n";
    return out_.str();
  }
  void EndPage() override {}
  void BeginLayer(const std::string& id) override {
    out_ << "<g id=\"" << Escape(id) << "\">\n";
    ++open_groups_;
  }
  void EndLayer() override {
    out_ << "</g>\n";
    --open_groups_;
  }
  void Clip(double x, double y, double w, double h) override {
    const std::string id = "clip" + std::to_string(++clips_);
    out_ << "<clipPath id=\"" << id << "\"><rect x=\"" << Number(x) << "\" y=\"" << Number(y) << "\" width=\"" << Number(w)
         << "\" height=\"" << Number(h) << "\"/></clipPath>\n<g clip-path=\"url(#" << id << ")\">\n";
  }
  void Unclip() override { out_ << "</g>\n"; }
  void Path(const std::vector<std::vector<Point>>& parts, bool closed, const std::optional<Colour>& fill,
            const std::optional<Stroke>& stroke) override {
    std::ostringstream d;
    for (const std::vector<Point>& part : parts) {
      for (std::size_t i = 0; i < part.size(); ++i) d << (i == 0 ? "M" : "L") << Number(part[i].x) << " " << Number(part[i].y);
      if (closed && !part.empty()) d << "Z";
    }
    if (d.str().empty()) return;
    out_ << "<path d=\"" << d.str() << "\" fill=\"" << (fill ? Hex(*fill) : "none") << "\" fill-rule=\"evenodd\"";
    if (stroke) {
      out_ << " stroke=\"" << Hex(stroke->colour) << "\" stroke-width=\"" << Number(stroke->width_mm) << "\" stroke-linejoin=\"round\"";
      if (stroke->dashed) out_ << " stroke-dasharray=\"1.5 1\"";
    }
    out_ << "/>\n";
  }
  void Text(Point at, const std::string& text, double size_mm, Colour colour, bool bold, Anchor anchor) override {
    out_ << "<text x=\"" << Number(at.x) << "\" y=\"" << Number(at.y) << "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\""
         << Number(size_mm) << "\" fill=\"" << Hex(colour) << "\""
         << (bold ? " font-weight=\"bold\"" : "")
         << (anchor == Anchor::kMiddle ? " text-anchor=\"middle\"" : anchor == Anchor::kEnd ? " text-anchor=\"end\"" : "") << ">"
         << Escape(text) << "</text>\n";
  }

 private:
  std::ostringstream out_;
  int open_groups_ = 0;
  int clips_ = 0;
};

constexpr double kMarginMm = 10.0;
constexpr double kPanelMm = 62.0;  // legend, title block, scale bar and north arrow on the right
constexpr double kGapMm = 4.0;
constexpr double kOverlapMm = 15.0;
constexpr double kPadMeters = 0.5;  // white round the building

std::pair<double, double> PaperMm(Paper paper) {
  switch (paper) {
    case Paper::kA4: return {210.0, 297.0};
    case Paper::kA3: return {297.0, 420.0};
    case Paper::kA2: return {420.0, 594.0};
  }
  return {297.0, 420.0};
}

std::string PaperName(Paper paper) { return paper == Paper::kA4 ? "A4" : paper == Paper::kA2 ? "A2" : "A3"; }

// How a page maps the plan: millimetres from map metres.
struct PageView {
  const PlanLayout* layout;
  double window_x_meters, window_top_meters;
  Point ToPage(const Eigen::Vector2d& m) const {
    const double k = layout->mm_per_meter();
    return {layout->map_x_mm + (m.x() - window_x_meters) * k, layout->map_y_mm + (window_top_meters - m.y()) * k};
  }
};

std::vector<std::vector<Point>> PartsOf(const Region& region, const PageView& view) {
  std::vector<std::vector<Point>> parts;
  for (const Ring& ring : region.rings) {
    std::vector<Point> part;
    for (const Eigen::Vector2d& p : ring) part.push_back(view.ToPage(p));
    parts.push_back(std::move(part));
  }
  return parts;
}

// ISO 7010 F001: a red square, the extinguisher in white.
void FireExtinguisherSign(Canvas& c, Point at, double size, bool removed) {
  const double h = size / 2;
  const Colour ground = removed ? kGrey : kSafetyRed;
  c.Path({{{at.x - h, at.y - h}, {at.x + h, at.y - h}, {at.x + h, at.y + h}, {at.x - h, at.y + h}}}, true, ground, Stroke{kWhite, size * 0.04});
  const double w = size * 0.16;
  c.Path({{{at.x - w, at.y - h * 0.45}, {at.x + w, at.y - h * 0.45}, {at.x + w, at.y + h * 0.75}, {at.x - w, at.y + h * 0.75}}}, true, kWhite, std::nullopt);
  c.Path({{{at.x - w * 0.5, at.y - h * 0.45}, {at.x - w * 0.5, at.y - h * 0.7}, {at.x + w * 1.6, at.y - h * 0.7}, {at.x + w * 2.4, at.y - h * 0.2}}}, false,
         std::nullopt, Stroke{kWhite, size * 0.07});
}

// ISO 7010 W029: a yellow triangle edged black, the cylinder in black.
void GasCylinderSign(Canvas& c, Point at, double size, bool removed) {
  const double h = size / 2;
  const Colour ground = removed ? kLightGrey : kSafetyYellow;
  c.Path({{{at.x, at.y - h}, {at.x + h * 1.1, at.y + h * 0.8}, {at.x - h * 1.1, at.y + h * 0.8}}}, true, ground, Stroke{kBlack, size * 0.08});
  const double w = size * 0.12;
  c.Path({{{at.x - w, at.y - h * 0.2}, {at.x + w, at.y - h * 0.2}, {at.x + w, at.y + h * 0.6}, {at.x - w, at.y + h * 0.6}}}, true, kBlack, std::nullopt);
  c.Path({{{at.x - w * 0.4, at.y - h * 0.2}, {at.x - w * 0.4, at.y - h * 0.38}, {at.x + w * 0.4, at.y - h * 0.38}, {at.x + w * 0.4, at.y - h * 0.2}}}, true,
         kBlack, std::nullopt);
}

void ObjectSign(Canvas& c, ObjectClass object_class, Point at, double size, bool removed) {
  if (object_class == ObjectClass::kFireExtinguisher) FireExtinguisherSign(c, at, size, removed);
  else GasCylinderSign(c, at, size, removed);
}

std::string ObjectLabel(const ObjectInstance& o) {
  return std::string(o.object_class == ObjectClass::kFireExtinguisher ? "F" : "G") + std::to_string(o.id);
}

std::string FormatCelsius(float c) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.0f °C", c);
  return buffer;
}

// A scale bar of a round length no longer than 52 mm (the panel's width), in five parts.
void ScaleBar(Canvas& c, Point at, const PlanLayout& layout) {
  const double k = layout.mm_per_meter();
  double length = 1.0;
  for (double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0}) {
    if (candidate * k <= 52.0) length = candidate;
  }
  const double part = length / 5 * k;
  for (int i = 0; i < 5; ++i) {
    const double x = at.x + i * part;
    c.Path({{{x, at.y}, {x + part, at.y}, {x + part, at.y + 2.0}, {x, at.y + 2.0}}}, true, i % 2 ? kWhite : kBlack, Stroke{kBlack, 0.2});
  }
  auto metres = [](double m) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), m == std::floor(m) ? "%.0f" : "%.1f", m);
    return std::string(buffer);
  };
  c.Text({at.x, at.y + 5.5}, "0", 2.5, kBlack, false, Anchor::kMiddle);
  c.Text({at.x + 5 * part, at.y + 5.5}, metres(length) + " m", 2.5, kBlack, false, Anchor::kMiddle);
  c.Text({at.x + 2.5 * part, at.y - 1.5}, "Scale 1:" + std::to_string(layout.scale), 3.0, kBlack, true, Anchor::kMiddle);
}

void NorthArrow(Canvas& c, Point at, double north_degrees) {
  const double a = north_degrees * M_PI / 180.0;
  auto turn = [&](double x, double y) { return Point{at.x + x * std::cos(a) - y * std::sin(a), at.y + x * std::sin(a) + y * std::cos(a)}; };
  c.Path({{turn(0, -9), turn(3.5, 5), turn(0, 2.5)}}, true, kBlack, Stroke{kBlack, 0.2});
  c.Path({{turn(0, -9), turn(-3.5, 5), turn(0, 2.5)}}, true, kWhite, Stroke{kBlack, 0.2});
  const Point n = turn(0, -11.5);
  c.Text({n.x, n.y + 1.2}, "N", 3.5, kBlack, true, Anchor::kMiddle);
}

void Panel(Canvas& c, const PlanModel& model, const PlanLayout& layout, const PlanOptions& options, int page, int pages) {
  const double x = layout.page_width_mm - kMarginMm - kPanelMm;
  double y = kMarginMm;
  c.BeginLayer("annotations-panel");
  // Title block.
  const double block = 42.0;
  c.Path({{{x, y}, {x + kPanelMm, y}, {x + kPanelMm, y + block}, {x, y + block}}}, true, std::nullopt, Stroke{kBlack, 0.35});
  c.Text({x + 3, y + 7}, options.title, 4.2, kBlack, true, Anchor::kStart);
  c.Text({x + 3, y + 14}, "Fire plan from the richmap robot", 2.6, kBlack, false, Anchor::kStart);
  if (!options.date_text.empty()) c.Text({x + 3, y + 20}, "Date: " + options.date_text, 2.6, kBlack, false, Anchor::kStart);
  char line[128];
  if (model.version > 0) {
    std::snprintf(line, sizeof(line), "Map version %llu, at %.0f s of mapping", static_cast<unsigned long long>(model.version), model.stamp_seconds);
  } else {
    std::snprintf(line, sizeof(line), "Mapped from a log, %.0f s of data", model.stamp_seconds);
  }
  c.Text({x + 3, y + 25}, line, 2.6, kBlack, false, Anchor::kStart);
  c.Text({x + 3, y + 32}, "1:" + std::to_string(layout.scale) + " on " + PaperName(options.paper), 4.0, kBlack, true, Anchor::kStart);
  std::snprintf(line, sizeof(line), "Sheet %d of %d", page, pages);
  c.Text({x + 3, y + 38}, line, 2.6, kBlack, false, Anchor::kStart);
  y += block + 14;
  NorthArrow(c, {x + kPanelMm / 2, y}, options.north_degrees);
  y += 16;
  ScaleBar(c, {x + 3, y}, layout);
  y += 14;
  // Legend.
  c.Text({x, y}, "Legend", 3.5, kBlack, true, Anchor::kStart);
  y += 6;
  auto row = [&](const std::string& text) {
    c.Text({x + 12, y + 1.2}, text, 2.8, kBlack, false, Anchor::kStart);
    y += 6.5;
  };
  c.Path({{{x + 1, y - 1}, {x + 9, y - 1}, {x + 9, y + 1}, {x + 1, y + 1}}}, true, kBlack, std::nullopt);
  row("Wall (laser)");
  if (options.layers.count("temperature")) {
    for (const TemperatureBand& band : TemperatureBands()) {
      c.Path({{{x + 1, y - 1.5}, {x + 9, y - 1.5}, {x + 9, y + 1.5}, {x + 1, y + 1.5}}}, true, Colour{band.r / 255.0, band.g / 255.0, band.b / 255.0},
             Stroke{kBlack, 0.15});
      row("Wall at " + band.label);
    }
  }
  if (options.layers.count("annotations")) {
    c.Path({{{x + 1, y - 2}, {x + 9, y - 2}, {x + 9, y + 2}, {x + 1, y + 2}}}, true, std::nullopt, Stroke{kHotRed, 0.4, true});
    row("Hot zone, with its peak");
  }
  if (options.layers.count("objects")) {
    FireExtinguisherSign(c, {x + 5, y}, 5.0, false);
    row("Fire extinguisher (ISO 7010 F001)");
    GasCylinderSign(c, {x + 5, y}, 5.0, false);
    row("Gas cylinder (ISO 7010 W029)");
  }
  if (options.layers.count("removed")) {
    GasCylinderSign(c, {x + 5, y}, 5.0, true);
    c.Path({{{x + 2, y - 2.5}, {x + 8, y + 2.5}}, {{x + 8, y - 2.5}, {x + 2, y + 2.5}}}, false, std::nullopt, Stroke{kHotRed, 0.4});
    row("Object no longer there");
  }
  if (options.layers.count("path")) {
    c.Path({{{x + 1, y}, {x + 9, y}}}, false, std::nullopt, Stroke{kPathBlue, 0.35});
    row("Robot's path");
  }
  c.EndLayer();
}

void DrawPage(Canvas& c, const PlanModel& model, const PlanLayout& layout, const PlanOptions& options, int ix, int iy) {
  const double step_x_m = (layout.map_width_mm - layout.overlap_mm) / layout.mm_per_meter();
  const double step_y_m = (layout.map_height_mm - layout.overlap_mm) / layout.mm_per_meter();
  const PageView view{&layout, layout.window_x_meters + ix * step_x_m, layout.window_top_meters - iy * step_y_m};
  const auto& layers = options.layers;
  c.Clip(layout.map_x_mm, layout.map_y_mm, layout.map_width_mm, layout.map_height_mm);
  if (layers.count("grid")) {
    c.BeginLayer("grid");
    const double spacing = layout.mm_per_meter() >= 4.0 ? 1.0 : 10.0;
    const double x0 = std::floor(view.window_x_meters / spacing) * spacing;
    const double top = view.window_top_meters;
    const double width_m = layout.map_width_mm / layout.mm_per_meter(), height_m = layout.map_height_mm / layout.mm_per_meter();
    std::vector<std::vector<Point>> lines;
    for (double gx = x0; gx <= view.window_x_meters + width_m; gx += spacing) {
      lines.push_back({view.ToPage({gx, top}), view.ToPage({gx, top - height_m})});
    }
    for (double gy = std::floor((top - height_m) / spacing) * spacing; gy <= top; gy += spacing) {
      lines.push_back({view.ToPage({view.window_x_meters, gy}), view.ToPage({view.window_x_meters + width_m, gy})});
    }
    c.Path(lines, false, std::nullopt, Stroke{kLightGrey, 0.1});
    c.EndLayer();
  }
  if (layers.count("walls")) {
    c.BeginLayer("walls");
    // The outline stroke keeps a wall one cell thick visible on paper at any scale.
    for (const Region& wall : model.walls) c.Path(PartsOf(wall, view), true, kBlack, Stroke{kBlack, 0.25});
    c.EndLayer();
  }
  if (layers.count("temperature")) {
    c.BeginLayer("temperature");
    for (std::size_t b = 0; b < model.bands.size(); ++b) {
      const TemperatureBand& band = TemperatureBands()[b];
      const Colour colour{band.r / 255.0, band.g / 255.0, band.b / 255.0};
      for (const Region& region : model.bands[b]) c.Path(PartsOf(region, view), true, colour, Stroke{colour, 0.35});
    }
    c.EndLayer();
  }
  if (layers.count("path") && model.path_meters.size() >= 2) {
    c.BeginLayer("path");
    std::vector<Point> line;
    for (const Eigen::Vector2d& p : model.path_meters) line.push_back(view.ToPage(p));
    c.Path({line}, false, std::nullopt, Stroke{kPathBlue, 0.35});
    c.EndLayer();
  }
  if (layers.count("annotations")) {
    c.BeginLayer("annotations");
    for (const PlanHotZone& zone : model.hot_zones) {
      c.Path(PartsOf(zone.outline, view), true, std::nullopt, Stroke{kHotRed, 0.4, true});
      const Point at = view.ToPage(zone.peak_meters);
      c.Text({at.x + 3, at.y - 3}, FormatCelsius(zone.peak_celsius) + " peak", 3.0, kHotRed, true, Anchor::kStart);
    }
    c.EndLayer();
  }
  if (layers.count("removed")) {
    c.BeginLayer("removed");
    for (const RemovedInstance& r : model.removed) {
      const Point at = view.ToPage(r.instance.position_meters);
      ObjectSign(c, r.instance.object_class, at, 5.0, true);
      c.Path({{{at.x - 3, at.y - 3}, {at.x + 3, at.y + 3}}, {{at.x + 3, at.y - 3}, {at.x - 3, at.y + 3}}}, false, std::nullopt, Stroke{kHotRed, 0.4});
    }
    c.EndLayer();
  }
  if (layers.count("objects")) {
    c.BeginLayer("objects");
    // Symbols keep their printed size at every scale: a commander reads them, not their extent.
    for (const ObjectInstance& o : model.objects) {
      const Point at = view.ToPage(o.position_meters);
      ObjectSign(c, o.object_class, at, 5.0, false);
      c.Text({at.x + 3.6, at.y - 2.0}, ObjectLabel(o), 2.6, kBlack, true, Anchor::kStart);
    }
    c.EndLayer();
  }
  c.Unclip();
  // The drawing area's frame; when tiled, marks where the next sheet's overlap begins.
  c.Path({{{layout.map_x_mm, layout.map_y_mm}, {layout.map_x_mm + layout.map_width_mm, layout.map_y_mm},
           {layout.map_x_mm + layout.map_width_mm, layout.map_y_mm + layout.map_height_mm}, {layout.map_x_mm, layout.map_y_mm + layout.map_height_mm}}},
         true, std::nullopt, Stroke{kBlack, 0.3});
  if (layout.pages_x * layout.pages_y > 1) {
    std::vector<std::vector<Point>> marks;
    const double right = layout.map_x_mm + layout.map_width_mm - layout.overlap_mm;
    const double bottom = layout.map_y_mm + layout.map_height_mm - layout.overlap_mm;
    if (ix + 1 < layout.pages_x) marks.push_back({{right, layout.map_y_mm - 3}, {right, layout.map_y_mm + layout.map_height_mm + 3}});
    if (iy + 1 < layout.pages_y) marks.push_back({{layout.map_x_mm - 3, bottom}, {layout.map_x_mm + layout.map_width_mm + 3, bottom}});
    if (!marks.empty()) c.Path(marks, false, std::nullopt, Stroke{kGrey, 0.25, true});
    char line[96];
    std::snprintf(line, sizeof(line), "row %d, column %d of %d x %d (overlap %.0f mm, dashed)", iy + 1, ix + 1, layout.pages_y, layout.pages_x, layout.overlap_mm);
    c.Text({layout.map_x_mm, layout.page_height_mm - kMarginMm / 2}, line, 2.5, kGrey, false, Anchor::kStart);
  }
}

void DrawPlan(Canvas& c, const PlanModel& model, const PlanLayout& layout, const PlanOptions& options) {
  const int pages = layout.pages_x * layout.pages_y;
  int page = 0;
  for (int iy = 0; iy < layout.pages_y; ++iy) {
    for (int ix = 0; ix < layout.pages_x; ++ix) {
      DrawPage(c, model, layout, options, ix, iy);
      Panel(c, model, layout, options, ++page, pages);
      c.EndPage();
    }
  }
}

}  // namespace

std::string UtcNowText() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M UTC", &utc);
  return text;
}

StatusOr<PlanOptions> ParsePlanOptions(const std::map<std::string, std::string>& values) {
  PlanOptions options;
  for (const auto& [key, value] : values) {
    if (key == "scale") {
      if (value == "fit") {
        options.scale = 0;
      } else if (value == "50" || value == "100" || value == "200" || value == "250" || value == "500" || value == "1000") {
        options.scale = std::stoi(value);
      } else {
        return Status::Error("scale must be 50, 100, 200, 250, 500, 1000 or fit, got '" + value + "'");
      }
    } else if (key == "paper") {
      if (value == "A4" || value == "a4") options.paper = Paper::kA4;
      else if (value == "A3" || value == "a3") options.paper = Paper::kA3;
      else if (value == "A2" || value == "a2") options.paper = Paper::kA2;
      else return Status::Error("paper must be A4, A3 or A2, got '" + value + "'");
    } else if (key == "title") {
      if (value.size() > 120) return Status::Error("title is longer than 120 characters");
      options.title = value;
    } else if (key == "north") {
      char* end = nullptr;
      const double degrees = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(degrees) || std::abs(degrees) > 360.0) {
        return Status::Error("north must be degrees in -360..360, got '" + value + "'");
      }
      options.north_degrees = degrees;
    } else if (key == "layers") {
      static const std::set<std::string> known = {"walls", "temperature", "objects", "removed", "path", "annotations", "grid"};
      options.layers.clear();
      std::stringstream list(value);
      std::string layer;
      while (std::getline(list, layer, ',')) {
        if (!known.count(layer)) {
          return Status::Error("unknown layer '" + layer + "' (walls, temperature, objects, removed, path, annotations, grid)");
        }
        options.layers.insert(layer);
      }
    } else {
      return Status::Error("unknown plan option '" + key + "' (scale, paper, layers, title, north)");
    }
  }
  return options;
}

StatusOr<PlanLayout> LayoutPlan(const PlanModel& model, const PlanOptions& options, bool one_sheet) {
  const double width_m = model.max_meters.x() - model.min_meters.x() + 2 * kPadMeters;
  const double height_m = model.max_meters.y() - model.min_meters.y() + 2 * kPadMeters;
  if (!(width_m > 0.0 && height_m > 0.0) || width_m > 1e5 || height_m > 1e5) return Status::Error("the map's extent is not plausible for a plan");
  const std::pair<double, double> paper_mm = PaperMm(options.paper);
  const double short_mm = paper_mm.first, long_mm = paper_mm.second;
  auto area = [&](bool landscape) {
    const double w = landscape ? long_mm : short_mm, h = landscape ? short_mm : long_mm;
    return std::pair<double, double>{w - 2 * kMarginMm - kPanelMm - kGapMm, h - 2 * kMarginMm};
  };
  auto fits = [&](int scale, bool landscape) {
    const auto [aw, ah] = area(landscape);
    return width_m * 1000.0 / scale <= aw && height_m * 1000.0 / scale <= ah;
  };
  int scale = options.scale;
  if (scale == 0) {
    scale = 1000;
    for (int candidate : {50, 100, 200, 250, 500, 1000}) {
      if (fits(candidate, true) || fits(candidate, false)) {
        scale = candidate;
        break;
      }
    }
  }
  if (scale < 10 || scale > 100000) return Status::Error("the scale is not plausible");
  PlanLayout layout;
  layout.scale = scale;
  // The orientation the building fits, or else the one that needs fewer sheets.
  auto sheets = [&](bool landscape) {
    const auto [aw, ah] = area(landscape);
    const double k = 1000.0 / scale;
    const int nx = std::max(1, static_cast<int>(std::ceil((width_m * k - kOverlapMm) / (aw - kOverlapMm))));
    const int ny = std::max(1, static_cast<int>(std::ceil((height_m * k - kOverlapMm) / (ah - kOverlapMm))));
    return std::pair<int, int>{nx, ny};
  };
  const auto [lx, ly] = sheets(true);
  const auto [px, py] = sheets(false);
  layout.landscape = (lx * ly < px * py) || (lx * ly == px * py && width_m >= height_m);
  const auto [nx, ny] = layout.landscape ? std::pair<int, int>{lx, ly} : std::pair<int, int>{px, py};
  if (nx * ny > 64) return Status::Error("the plan would take " + std::to_string(nx * ny) + " sheets at 1:" + std::to_string(scale) + "; choose a smaller scale");
  layout.page_width_mm = layout.landscape ? long_mm : short_mm;
  layout.page_height_mm = layout.landscape ? short_mm : long_mm;
  const auto [aw, ah] = area(layout.landscape);
  layout.map_x_mm = kMarginMm;
  layout.map_y_mm = kMarginMm;
  layout.map_width_mm = aw;
  layout.map_height_mm = ah;
  layout.pages_x = nx;
  layout.pages_y = ny;
  layout.overlap_mm = nx * ny > 1 ? kOverlapMm : 0.0;
  const double k = layout.mm_per_meter();
  if (one_sheet && nx * ny > 1) {
    // One sheet as large as the building needs at this scale.
    layout.map_width_mm = std::max(aw, width_m * k);
    layout.map_height_mm = std::max(ah, height_m * k);
    layout.page_width_mm = layout.map_width_mm + 2 * kMarginMm + kPanelMm + kGapMm;
    layout.page_height_mm = layout.map_height_mm + 2 * kMarginMm;
    layout.pages_x = layout.pages_y = 1;
    layout.overlap_mm = 0.0;
  }
  // Centre the building on a single sheet; tiled sheets start at its corner.
  const double used_w = layout.pages_x == 1 ? layout.map_width_mm / k : width_m;
  const double used_h = layout.pages_y == 1 ? layout.map_height_mm / k : height_m;
  layout.window_x_meters = model.min_meters.x() - kPadMeters - (used_w - width_m) / 2;
  layout.window_top_meters = model.max_meters.y() + kPadMeters + (used_h - height_m) / 2;
  return layout;
}

StatusOr<std::vector<std::uint8_t>> RenderPlanPdf(const PlanModel& model, const PlanOptions& options) {
  StatusOr<PlanLayout> layout = LayoutPlan(model, options, false);
  if (!layout.ok()) return layout.status();
  CairoPdfCanvas canvas(layout->page_width_mm, layout->page_height_mm);
  DrawPlan(canvas, model, *layout, options);
  return canvas.Finish();
}

StatusOr<std::string> RenderPlanSvg(const PlanModel& model, const PlanOptions& options) {
  StatusOr<PlanLayout> layout = LayoutPlan(model, options, true);
  if (!layout.ok()) return layout.status();
  SvgCanvas canvas(layout->page_width_mm, layout->page_height_mm);
  DrawPlan(canvas, model, *layout, options);
  return canvas.Finish();
}

}  // namespace richmap::server
