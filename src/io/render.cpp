// Pictures of a scenario and its landings (Cairo), as in the paper's Figs. 7 and 8: the region,
// the hazards (grey), the desired landing location L (red X), each footprint placed with its
// true rotation (blue by default) and the enclosing circle about F (black), a title and a scale
// bar. The surface frame S has its y axis up; the picture's rows go down, so every point goes
// through PictureLayout::to_pixel rather than a Cairo transform (which would mirror the text).
//
// Files are written atomically: the picture is streamed into a new temporary file in the
// destination folder, which is renamed over the destination only once everything succeeded
// (FORMATS.md: "Nothing is written to an output file unless the command succeeds in full").

#include "landsite/render.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "io/cairo_handles.hpp"
#include "io/render_layout.hpp"
#include "io/temp_file.hpp"

namespace landsite {
namespace {

enum class Format { kSvg, kPng, kPdf };

Expected<Format> format_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".svg") return Format::kSvg;
  if (ext == ".png") return Format::kPng;
  if (ext == ".pdf") return Format::kPdf;
  const std::string what =
      ext.empty() ? std::string("has no extension") : "has the unsupported extension '" + ext + "'";
  return make_error(ErrorCode::kUsage, "",
                    "the picture file " + what + " (use .svg, .png or .pdf)");
}

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

double circle_radius_of(const Scenario& scenario, const RenderOptions& options) {
  return options.circle_radius > 0.0 ? options.circle_radius : scenario.lander_radius();
}

// ---- drawing -------------------------------------------------------------------------------

struct Rgb {
  double r, g, b;
};

constexpr Rgb kHazardFill{0.55, 0.55, 0.55};
constexpr Rgb kHazardEdge{0.30, 0.30, 0.30};
constexpr Rgb kRegionEdge{0.10, 0.10, 0.10};
constexpr Rgb kTargetRed{0.90, 0.00, 0.00};
constexpr Rgb kInk{0.0, 0.0, 0.0};

Rgb from_hex(unsigned rgb) {
  return {((rgb >> 16) & 0xffU) / 255.0, ((rgb >> 8) & 0xffU) / 255.0, (rgb & 0xffU) / 255.0};
}

void set_colour(cairo_t* cr, Rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

void polygon_path(cairo_t* cr, const PictureLayout& layout, std::span<const Vec2> verts) {
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const Vec2 p = layout.to_pixel(verts[i]);
    if (i == 0) {
      cairo_move_to(cr, p.x, p.y);
    } else {
      cairo_line_to(cr, p.x, p.y);
    }
  }
  cairo_close_path(cr);
}

void fill_and_outline(cairo_t* cr, Rgb fill, Rgb edge, double line_px) {
  set_colour(cr, fill);
  cairo_fill_preserve(cr);
  set_colour(cr, edge);
  cairo_set_line_width(cr, line_px);
  cairo_stroke(cr);
}

// A length of 1, 2 or 5 times a power of ten, about a fifth of the view's width.
double nice_length(double span) {
  const double want = span / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(want)));
  const double m = want / p;
  return (m >= 5.0 ? 5.0 : m >= 2.0 ? 2.0 : 1.0) * p;
}

void draw_text(cairo_t* cr, double x, double y, const std::string& text) {
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

void draw_scale_bar_and_legend(cairo_t* cr, const PictureLayout& layout,
                               const RenderOptions& options) {
  const double f = layout.font_px;
  const double len = nice_length(layout.view.size().x);
  const double len_px = len * layout.scale;
  const double x0 = layout.plot_origin_px.x;
  const double y = layout.plot_origin_px.y + layout.plot_size_px.y + 1.2 * f;
  set_colour(cr, kInk);
  cairo_set_line_width(cr, std::max(1.0, f / 8.0));
  cairo_move_to(cr, x0, y);
  cairo_line_to(cr, x0 + len_px, y);
  for (double x : {x0, x0 + len_px}) {
    cairo_move_to(cr, x, y - 0.35 * f);
    cairo_line_to(cr, x, y + 0.35 * f);
  }
  cairo_stroke(cr);
  cairo_set_font_size(cr, 0.9 * f);
  const std::string label = fmt::format("{:g} {}", len, len == 1.0 ? "unit" : "units");
  draw_text(cr, x0 + len_px + 0.5 * f, y + 0.3 * f, label);

  // Legend: a swatch and the label of every labelled footprint, right-aligned.
  double x = layout.plot_origin_px.x + layout.plot_size_px.x;
  for (auto it = options.poses.rbegin(); it != options.poses.rend(); ++it) {
    if (it->label.empty()) continue;
    cairo_text_extents_t ext;
    cairo_text_extents(cr, it->label.c_str(), &ext);
    x -= ext.x_advance;
    set_colour(cr, kInk);
    draw_text(cr, x, y + 0.3 * f, it->label);
    x -= 1.2 * f;
    cairo_rectangle(cr, x, y - 0.4 * f, 0.8 * f, 0.8 * f);
    set_colour(cr, from_hex(it->rgb));
    cairo_fill(cr);
    x -= 1.0 * f;
  }
}

Shape placed_shape(const Shape& shape, const Pose2& pose) {
  Shape out = shape;
  for (Vec2& p : out.outer) p = pose.apply(p);
  for (std::vector<Vec2>& hole : out.holes) {
    for (Vec2& p : hole) p = pose.apply(p);
  }
  return out;
}

// A shape as the user gave it: the outer ring and its holes as one even-odd path, so that a
// hole stays open (docs/shapes.md).
void shape_path(cairo_t* cr, const PictureLayout& layout, const Shape& shape) {
  polygon_path(cr, layout, shape.outer);
  for (const std::vector<Vec2>& hole : shape.holes) polygon_path(cr, layout, hole);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
}

// The hazards' original outlines (the convex pieces when none are kept), and on request the
// edges of the convex pieces the solvers see, thin.
void draw_hazards(cairo_t* cr, const Scenario& scenario, const RenderOptions& options,
                  const PictureLayout& layout, double line) {
  if (scenario.hazard_shapes.empty()) {
    for (const ConvexPolygon& hazard : scenario.hazards) {
      polygon_path(cr, layout, hazard.vertices());
      fill_and_outline(cr, kHazardFill, kHazardEdge, line);
    }
  } else {
    for (const Shape& shape : scenario.hazard_shapes) {
      shape_path(cr, layout, shape);
      fill_and_outline(cr, kHazardFill, kHazardEdge, line);
    }
  }
  if (!options.show_pieces) return;
  for (const ConvexPolygon& piece : scenario.hazards) {
    polygon_path(cr, layout, piece.vertices());
    set_colour(cr, kHazardEdge);
    cairo_set_line_width(cr, 0.4 * line);
    cairo_stroke(cr);
  }
}

void draw(cairo_t* cr, const Scenario& scenario, const RenderOptions& options,
          const PictureLayout& layout) {
  const double line = std::max(1.0, layout.width_px / 800.0);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);

  // Map content stays inside the plot: hazards may reach far outside the region.
  cairo_save(cr);
  cairo_rectangle(cr, layout.plot_origin_px.x, layout.plot_origin_px.y, layout.plot_size_px.x,
                  layout.plot_size_px.y);
  cairo_clip(cr);
  draw_hazards(cr, scenario, options, layout, line);
  const Box2& r = scenario.region;
  const Vec2 region_corners[4] = {r.min, {r.max.x, r.min.y}, r.max, {r.min.x, r.max.y}};
  polygon_path(cr, layout, region_corners);
  set_colour(cr, kRegionEdge);
  cairo_set_line_width(cr, 1.5 * line);
  cairo_stroke(cr);

  const double radius_px = circle_radius_of(scenario, options) * layout.scale;
  for (const DrawnPose& drawn : options.poses) {
    // Every piece placed with the true rotation: R(theta) p + t (FORMATS.md "Conventions").
    const Rgb fill = from_hex(drawn.rgb);
    const Rgb edge{0.6 * fill.r, 0.6 * fill.g, 0.6 * fill.b};
    if (scenario.lander_shapes.empty() || options.show_pieces) {
      for (const ConvexPolygon& piece : scenario.lander) {
        polygon_path(cr, layout, piece.transformed(drawn.pose).vertices());
        fill_and_outline(cr, fill, edge, line);
      }
    } else {
      for (const Shape& shape : scenario.lander_shapes) {
        shape_path(cr, layout, placed_shape(shape, drawn.pose));
        fill_and_outline(cr, fill, edge, line);
      }
    }
    if (drawn.show_circle) {
      const Vec2 c = layout.to_pixel(drawn.pose.t);
      cairo_new_sub_path(cr);
      cairo_arc(cr, c.x, c.y, radius_px, 0.0, 2.0 * kPi);
      set_colour(cr, kInk);
      cairo_set_line_width(cr, 1.5 * line);
      cairo_stroke(cr);
    }
  }
  // The target last, so that nothing hides it.
  if (options.target) {
    const Vec2 c = layout.to_pixel(*options.target);
    const double arm = std::max(5.0, 0.012 * layout.width_px);
    cairo_move_to(cr, c.x - arm, c.y - arm);
    cairo_line_to(cr, c.x + arm, c.y + arm);
    cairo_move_to(cr, c.x - arm, c.y + arm);
    cairo_line_to(cr, c.x + arm, c.y - arm);
    set_colour(cr, kTargetRed);
    cairo_set_line_width(cr, std::max(3.0, 2.5 * line));
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_stroke(cr);
  }
  cairo_restore(cr);

  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const std::string& title = options.title.empty() ? scenario.name : options.title;
  if (!title.empty()) {
    cairo_set_font_size(cr, layout.font_px);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, title.c_str(), &ext);
    set_colour(cr, kInk);
    draw_text(cr, 0.5 * (layout.width_px - ext.x_advance),
              layout.plot_origin_px.y - 0.5 * layout.font_px, title);
  }
  draw_scale_bar_and_legend(cr, layout, options);
}

// ---- atomic output -------------------------------------------------------------------------

// Cairo's stream callback into the temporary file (TempFile remembers why a write failed).
cairo_status_t write_chunk(void* closure, const unsigned char* data, unsigned int length) {
  return static_cast<TempFile*>(closure)->write(data, length) ? CAIRO_STATUS_SUCCESS
                                                              : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

Expected<PictureLayout> picture_layout(const Scenario& scenario, const RenderOptions& options) {
  if (options.width_px < 16 || options.width_px > 16384) {
    return make_error(ErrorCode::kUsage, "width_px",
                      fmt::format("{} is outside [16, 16384] pixels", options.width_px));
  }
  if (!std::isfinite(options.circle_radius) || options.circle_radius < 0.0) {
    return make_error(ErrorCode::kUsage, "circle_radius", "must be a finite number >= 0");
  }
  if (options.target && !finite(*options.target)) {
    return make_error(ErrorCode::kUsage, "target", "must be two finite numbers");
  }
  const double radius = circle_radius_of(scenario, options);
  Box2 view = scenario.region;
  for (std::size_t i = 0; i < options.poses.size(); ++i) {
    const Pose2& pose = options.poses[i].pose;
    if (!finite(pose.t) || !std::isfinite(pose.theta)) {
      return make_error(ErrorCode::kUsage, fmt::format("poses[{}]", i),
                        "x, y and theta must be finite numbers");
    }
    for (const ConvexPolygon& piece : scenario.lander) {
      for (Vec2 v : piece.vertices()) view.expand(pose.apply(v));
    }
    if (options.poses[i].show_circle) {
      view.expand(pose.t - Vec2{radius, radius});
      view.expand(pose.t + Vec2{radius, radius});
    }
  }
  if (options.target) view.expand(*options.target);
  const Vec2 size = view.size();
  view = view.inflated(0.02 * std::max(size.x, size.y));

  PictureLayout layout;
  layout.width_px = options.width_px;
  const double w = options.width_px;
  layout.margin_px = std::max(6.0, 0.025 * w);
  layout.font_px = std::max(10.0, w / 45.0);
  const bool has_title = !options.title.empty() || !scenario.name.empty();
  const double top = layout.margin_px + (has_title ? 1.8 * layout.font_px : 0.0);
  const double bottom = layout.margin_px + 2.4 * layout.font_px;  // the scale bar
  const Vec2 span = view.size();
  layout.scale = (w - 2.0 * layout.margin_px) / span.x;
  if (span.y * layout.scale > kMaxPlotAspect * w) layout.scale = kMaxPlotAspect * w / span.y;
  layout.view = view;
  layout.plot_size_px = span * layout.scale;
  layout.plot_origin_px = {0.5 * (w - layout.plot_size_px.x), top};
  layout.height_px = static_cast<int>(std::ceil(top + layout.plot_size_px.y + bottom));
  return layout;
}

Expected<void> render_to_file(const Scenario& scenario, const RenderOptions& options,
                              const std::filesystem::path& path) {
  const auto format = format_of(path);
  if (!format) return Unexpected{format.error()};
  const auto layout = picture_layout(scenario, options);
  if (!layout) return Unexpected{layout.error()};
  auto tmp = TempFile::create_beside(path);
  if (!tmp) return Unexpected{tmp.error()};
  TempFile& file = *tmp;

  const double w = layout->width_px;
  const double h = layout->height_px;
  SurfacePtr surface;
  switch (*format) {
    case Format::kSvg:
      surface.reset(cairo_svg_surface_create_for_stream(&write_chunk, &file, w, h));
      break;
    case Format::kPdf:
      surface.reset(cairo_pdf_surface_create_for_stream(&write_chunk, &file, w, h));
      break;
    case Format::kPng:
      surface.reset(
          cairo_image_surface_create(CAIRO_FORMAT_ARGB32, layout->width_px, layout->height_px));
      break;
  }
  const auto cairo_failure = [&](cairo_status_t status) -> Expected<void> {
    if (file.write_errno() != 0) return file.commit();  // the write's error
    return make_error(ErrorCode::kIo, "",
                      std::string("cannot draw the picture: ") + cairo_status_to_string(status));
  };
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    return cairo_failure(cairo_surface_status(surface.get()));
  }
  {
    ContextPtr cr(cairo_create(surface.get()));
    draw(cr.get(), scenario, options, *layout);
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
      return cairo_failure(cairo_status(cr.get()));
  }
  if (*format == Format::kPng) {
    cairo_surface_flush(surface.get());
    const cairo_status_t status =
        cairo_surface_write_to_png_stream(surface.get(), &write_chunk, &file);
    if (status != CAIRO_STATUS_SUCCESS) return cairo_failure(status);
  } else {
    // Finishing a vector surface writes out the rest of the document.
    cairo_surface_finish(surface.get());
    if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
      return cairo_failure(cairo_surface_status(surface.get()));
    }
  }
  surface.reset();
  return file.commit();
}

}  // namespace landsite
