#include "experiments/plots.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "experiments/summary.hpp"
#include "io/cairo_handles.hpp"
#include "landsite/io.hpp"

namespace landsite::experiments {
namespace {

// 1, 2 or 5 times a power of ten, the smallest such value >= x (x > 0).
double nice_step(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  const double m = x / p;
  return (m <= 1.0 ? 1.0 : m <= 2.0 ? 2.0 : m <= 5.0 ? 5.0 : 10.0) * p;
}

// Digits after the point that show multiples of `step` exactly (tick labels).
int decimals_for(double step) {
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

void set_rgb(cairo_t* cr, unsigned rgb) {
  cairo_set_source_rgb(cr, ((rgb >> 16) & 0xffU) / 255.0, ((rgb >> 8) & 0xffU) / 255.0,
                       (rgb & 0xffU) / 255.0);
}

enum class Align { kLeft, kCentre, kRight };

void text_at(cairo_t* cr, double x, double y, const std::string& text, Align align) {
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  const double dx = align == Align::kLeft     ? 0.0
                    : align == Align::kCentre ? -0.5 * ext.x_advance
                                              : -ext.x_advance;
  cairo_move_to(cr, x + dx, y);
  cairo_show_text(cr, text.c_str());
}

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Encodes the surface as PNG in memory, then writes the file atomically.
Expected<void> save_png(cairo_surface_t* surface, const std::filesystem::path& path) {
  cairo_surface_flush(surface);
  std::string png;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface, &append_to_string, &png);
  if (status != CAIRO_STATUS_SUCCESS) {
    return make_error(ErrorCode::kIo, path.string(),
                      std::string("cannot encode the picture: ") + cairo_status_to_string(status));
  }
  if (auto err = write_file_atomically(path, png); !err) {
    Error e = err.error();
    e.item = path.string();
    return Unexpected{std::move(e)};
  }
  return {};
}

// The drawing's error state, else the PNG written: every figure ends so.
Expected<void> finish_png(cairo_t* cr, cairo_surface_t* surface,
                          const std::filesystem::path& path) {
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS) {
    return make_error(ErrorCode::kIo, path.string(),
                      std::string("cannot draw: ") + cairo_status_to_string(cairo_status(cr)));
  }
  return save_png(surface, path);
}

// A white RGB picture with the sans-serif face selected, as every figure starts; `finish`
// writes it (finish_png).
class PngCanvas {
 public:
  PngCanvas(int width_px, int height_px)
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px)),
        owner_(cairo_create(surface_.get())) {
    cairo_set_source_rgb(cr(), 1.0, 1.0, 1.0);
    cairo_paint(cr());
    cairo_select_font_face(cr(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  }
  [[nodiscard]] cairo_t* cr() const noexcept { return owner_.get(); }
  [[nodiscard]] Expected<void> finish(const std::filesystem::path& path) const {
    return finish_png(owner_.get(), surface_.get(), path);
  }

 private:
  SurfacePtr surface_;
  ContextPtr owner_;
};

struct Rect {
  double x, y, w, h;
};

void draw_histogram(cairo_t* cr, const Rect& area, const HistogramPanel& panel) {
  std::vector<std::string> notes = panel.notes;
  BinSpec bins;
  if (panel.bins) {
    bins = *panel.bins;
  } else if (panel.clip_tails && panel.values.size() >= 2) {
    std::vector<double> sorted;
    for (double v : panel.values) {
      if (std::isfinite(v)) sorted.push_back(v);
    }
    std::sort(sorted.begin(), sorted.end());
    const double range[] = {quantile_sorted(sorted, 0.01), quantile_sorted(sorted, 0.99)};
    bins = choose_bins(range, 30, !panel.zero_line);
    const double hi = bins.lo + bins.width * static_cast<double>(bins.count);
    const auto below =
        std::count_if(sorted.begin(), sorted.end(), [&](double v) { return v < bins.lo; });
    const auto above =
        std::count_if(sorted.begin(), sorted.end(), [&](double v) { return v > hi; });
    if (below + above > 0) {
      notes.push_back(fmt::format("{} below, {} above the axis: in the end bins", below, above));
    }
  } else {
    bins = choose_bins(panel.values, 30, !panel.zero_line);
  }
  const std::vector<std::size_t> counts = bin_counts(panel.values, bins, panel.clip_tails);
  const std::size_t peak = counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
  const double y_step = nice_step(std::max(1.0, static_cast<double>(peak)) / 5.0);
  const double y_top = std::max(1.0, std::ceil(static_cast<double>(peak) / y_step) * y_step);
  const double x_lo = bins.lo;
  const double x_hi = bins.lo + bins.width * static_cast<double>(bins.count);

  const double font = 13.0;
  const Rect plot{area.x + 70.0, area.y + 28.0, area.w - 90.0, area.h - 28.0 - 52.0};
  const auto px = [&](double x) { return plot.x + (x - x_lo) / (x_hi - x_lo) * plot.w; };
  const auto py = [&](double c) { return plot.y + plot.h - c / y_top * plot.h; };

  cairo_set_font_size(cr, font + 1.0);
  set_rgb(cr, 0x000000);
  text_at(cr, plot.x + 0.5 * plot.w, area.y + 18.0, panel.title, Align::kCentre);

  // Bars.
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] == 0) continue;
    const double x0 = px(bins.lo + bins.width * static_cast<double>(i));
    const double x1 = px(bins.lo + bins.width * static_cast<double>(i + 1));
    const double y0 = py(static_cast<double>(counts[i]));
    cairo_rectangle(cr, x0, y0, x1 - x0, plot.y + plot.h - y0);
    set_rgb(cr, panel.rgb);
    cairo_fill_preserve(cr);
    set_rgb(cr, 0x333333);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
  }
  if (panel.zero_line && x_lo < 0.0 && x_hi > 0.0) {
    set_rgb(cr, 0x000000);
    cairo_set_line_width(cr, 1.2);
    const double dashes[] = {5.0, 4.0};
    cairo_set_dash(cr, dashes, 2, 0.0);
    cairo_move_to(cr, px(0.0), plot.y);
    cairo_line_to(cr, px(0.0), plot.y + plot.h);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }

  // Axes, ticks and labels.
  set_rgb(cr, 0x000000);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, plot.x, plot.y, plot.w, plot.h);
  cairo_stroke(cr);
  cairo_set_font_size(cr, font);
  const double x_step = nice_step((x_hi - x_lo) / 8.0);
  const int x_dec = decimals_for(x_step);
  for (double t = std::ceil(x_lo / x_step - 1e-9) * x_step; t <= x_hi + 1e-9 * x_step;
       t += x_step) {
    const double x = px(t);
    cairo_move_to(cr, x, plot.y + plot.h);
    cairo_line_to(cr, x, plot.y + plot.h + 5.0);
    cairo_stroke(cr);
    const double shown = std::abs(t) < 0.5 * x_step ? 0.0 : t;  // no "-0"
    text_at(cr, x, plot.y + plot.h + 19.0, fmt::format("{:.{}f}", shown, x_dec), Align::kCentre);
  }
  for (double c = 0.0; c <= y_top + 1e-9; c += y_step) {
    const double y = py(c);
    cairo_move_to(cr, plot.x - 5.0, y);
    cairo_line_to(cr, plot.x, y);
    cairo_stroke(cr);
    text_at(cr, plot.x - 8.0, y + 4.5, fmt::format("{:g}", c), Align::kRight);
  }
  text_at(cr, plot.x + 0.5 * plot.w, plot.y + plot.h + 40.0, panel.x_label, Align::kCentre);
  cairo_save(cr);
  cairo_move_to(cr, area.x + 18.0, plot.y + 0.5 * plot.h);
  cairo_rotate(cr, -kPi / 2.0);
  text_at(cr, 0.0, 0.0, "trials", Align::kCentre);
  cairo_restore(cr);

  double y = plot.y + 18.0;
  for (const std::string& note : notes) {
    text_at(cr, plot.x + plot.w - 8.0, y, note, Align::kRight);
    y += font + 4.0;
  }
}

}  // namespace

BinSpec choose_bins(std::span<const double> values, std::size_t target_bins, bool from_zero) {
  double lo = kInf;
  double hi = -kInf;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) return BinSpec{0.0, 1.0, 1};
  if (from_zero && lo >= 0.0) lo = 0.0;
  if (!(hi > lo)) return BinSpec{std::floor(lo), 1.0, 1};
  const double width =
      nice_step((hi - lo) / static_cast<double>(std::max<std::size_t>(1, target_bins)));
  const double start = std::floor(lo / width) * width;
  const auto count = static_cast<std::size_t>(std::floor((hi - start) / width)) + 1;
  return BinSpec{start, width, count};
}

std::vector<std::size_t> bin_counts(std::span<const double> values, const BinSpec& bins,
                                    bool clamp) {
  std::vector<std::size_t> counts(bins.count, 0);
  const double hi = bins.lo + bins.width * static_cast<double>(bins.count);
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    if (clamp) v = std::clamp(v, bins.lo, hi);
    if (v < bins.lo || v > hi) continue;
    auto i = static_cast<std::size_t>(std::floor((v - bins.lo) / bins.width));
    counts[std::min(i, bins.count - 1)] += 1;  // the last bin is closed on the right
  }
  return counts;
}

Expected<void> write_histograms_png(const std::filesystem::path& path, const std::string& title,
                                    std::span<const HistogramPanel> panels, int width_px) {
  if (panels.empty()) return make_error(ErrorCode::kUsage, path.string(), "a figure needs a panel");
  const double panel_h = 300.0;
  const double title_h = title.empty() ? 8.0 : 40.0;
  const int height_px =
      static_cast<int>(title_h + panel_h * static_cast<double>(panels.size()) + 8.0);
  const PngCanvas canvas(width_px, height_px);
  cairo_t* cr = canvas.cr();
  if (!title.empty()) {
    cairo_set_font_size(cr, 17.0);
    set_rgb(cr, 0x000000);
    text_at(cr, 0.5 * width_px, 27.0, title, Align::kCentre);
  }
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Rect area{0.0, title_h + panel_h * static_cast<double>(i), static_cast<double>(width_px),
                    panel_h};
    draw_histogram(cr, area, panels[i]);
  }
  return canvas.finish(path);
}

Expected<void> write_target_map_png(const std::filesystem::path& path, const Scenario& scenario,
                                    const std::string& title, std::span<const MarkedTargets> groups,
                                    int width_px) {
  const Box2 view = scenario.region.inflated(0.02 * scenario.d_sr());
  const double margin = 20.0;
  const double title_h = title.empty() ? margin : 44.0;
  const double legend_h = 36.0;
  const double scale = (width_px - 2.0 * margin) / view.size().x;
  const double plot_h = view.size().y * scale;
  const int height_px = static_cast<int>(std::ceil(title_h + plot_h + legend_h));
  const auto to_px = [&](Vec2 p) {
    return Vec2{margin + (p.x - view.min.x) * scale, title_h + (view.max.y - p.y) * scale};
  };
  const PngCanvas canvas(width_px, height_px);
  cairo_t* cr = canvas.cr();

  cairo_save(cr);
  cairo_rectangle(cr, margin, title_h, width_px - 2.0 * margin, plot_h);
  cairo_clip(cr);
  for (const ConvexPolygon& hazard : scenario.hazards) {
    const auto verts = hazard.vertices();
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const Vec2 p = to_px(verts[i]);
      if (i == 0) {
        cairo_move_to(cr, p.x, p.y);
      } else {
        cairo_line_to(cr, p.x, p.y);
      }
    }
    cairo_close_path(cr);
    set_rgb(cr, 0xc8c8c8);
    cairo_fill_preserve(cr);
    set_rgb(cr, 0x666666);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
  const Vec2 a = to_px(scenario.region.min);
  const Vec2 b = to_px(scenario.region.max);
  cairo_rectangle(cr, a.x, b.y, b.x - a.x, a.y - b.y);
  set_rgb(cr, 0x000000);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  const double arm = 4.0;
  for (const MarkedTargets& g : groups) {
    set_rgb(cr, g.rgb);
    cairo_set_line_width(cr, 2.0);
    for (Vec2 t : g.targets) {
      const Vec2 p = to_px(t);
      cairo_move_to(cr, p.x - arm, p.y - arm);
      cairo_line_to(cr, p.x + arm, p.y + arm);
      cairo_move_to(cr, p.x - arm, p.y + arm);
      cairo_line_to(cr, p.x + arm, p.y - arm);
    }
    cairo_stroke(cr);
  }
  cairo_restore(cr);

  set_rgb(cr, 0x000000);
  if (!title.empty()) {
    cairo_set_font_size(cr, 17.0);
    text_at(cr, 0.5 * width_px, 28.0, title, Align::kCentre);
  }
  cairo_set_font_size(cr, 13.0);
  double x = margin;
  const double y = title_h + plot_h + 24.0;
  for (const MarkedTargets& g : groups) {
    set_rgb(cr, g.rgb);
    cairo_rectangle(cr, x, y - 10.0, 10.0, 10.0);
    cairo_fill(cr);
    set_rgb(cr, 0x000000);
    const std::string label = fmt::format("{} ({})", g.label, g.targets.size());
    text_at(cr, x + 15.0, y, label, Align::kLeft);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, label.c_str(), &ext);
    x += 15.0 + ext.x_advance + 25.0;
  }
  return canvas.finish(path);
}

Expected<void> write_interval_plot_png(const std::filesystem::path& path, const std::string& title,
                                       const std::string& y_label,
                                       std::span<const std::string> categories,
                                       std::span<const IntervalSeries> series, int width_px) {
  const std::size_t n = categories.size();
  if (n == 0 || series.empty()) {
    return make_error(ErrorCode::kUsage, path.string(), "a plot needs a category and a series");
  }
  double top = 0.0;
  for (const IntervalSeries& s : series) {
    if (s.value.size() != n || s.lo.size() != n || s.hi.size() != n) {
      return make_error(ErrorCode::kUsage, path.string(), "a series needs one value per category");
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (double v : {s.value[i], s.hi[i]}) {
        if (std::isfinite(v)) top = std::max(top, v);
      }
    }
  }
  const double step = nice_step(top > 0.0 ? top / 5.0 : 0.2);
  top = step * std::ceil(top / step + 1e-9);
  if (top <= 0.0) top = step;
  const double left = 80.0, right = 20.0, title_h = 44.0, legend_h = 30.0, label_h = 110.0;
  const double plot_h = 320.0;
  const int height_px = static_cast<int>(title_h + legend_h + plot_h + label_h);
  const double plot_w = width_px - left - right;
  const double y0 = title_h + legend_h + plot_h;  // pixel row of y = 0
  const auto py = [&](double v) { return y0 - v / top * plot_h; };
  const double slot = plot_w / static_cast<double>(n);
  const auto px = [&](std::size_t category, std::size_t s) {
    const double spread = 0.5 * slot / static_cast<double>(series.size());
    return left + slot * (static_cast<double>(category) + 0.5) +
           spread * (static_cast<double>(s) - 0.5 * static_cast<double>(series.size() - 1));
  };

  const PngCanvas canvas(width_px, height_px);
  cairo_t* cr = canvas.cr();
  set_rgb(cr, 0x000000);
  cairo_set_font_size(cr, 17.0);
  text_at(cr, 0.5 * width_px, 28.0, title, Align::kCentre);

  // Grid lines and y ticks.
  cairo_set_font_size(cr, 12.0);
  cairo_set_line_width(cr, 1.0);
  for (double v = 0.0; v <= top + 0.5 * step; v += step) {
    set_rgb(cr, 0xe0e0e0);
    cairo_move_to(cr, left, py(v));
    cairo_line_to(cr, left + plot_w, py(v));
    cairo_stroke(cr);
    set_rgb(cr, 0x000000);
    text_at(cr, left - 6.0, py(v) + 4.0, fmt::format("{:.{}f}", v, decimals_for(step)),
            Align::kRight);
  }
  cairo_save(cr);
  cairo_move_to(cr, 18.0, y0 - 0.5 * plot_h);
  cairo_rotate(cr, -M_PI / 2.0);
  text_at(cr, 0.0, 0.0, y_label, Align::kCentre);
  cairo_restore(cr);
  set_rgb(cr, 0x000000);
  cairo_rectangle(cr, left, y0 - plot_h, plot_w, plot_h);
  cairo_stroke(cr);

  // Category labels, turned so that long names fit.
  for (std::size_t i = 0; i < n; ++i) {
    cairo_save(cr);
    cairo_move_to(cr, left + slot * (static_cast<double>(i) + 0.5) + 4.0, y0 + 10.0);
    cairo_rotate(cr, M_PI / 6.0);
    std::string label = categories[i];
    if (label.size() > 40) label = label.substr(0, 37) + "...";
    cairo_show_text(cr, label.c_str());
    cairo_restore(cr);
  }

  // Series: intervals, points, joining lines.
  for (std::size_t s = 0; s < series.size(); ++s) {
    const IntervalSeries& ser = series[s];
    set_rgb(cr, ser.rgb);
    cairo_set_line_width(cr, 1.5);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(ser.lo[i]) || !std::isfinite(ser.hi[i])) continue;
      const double x = px(i, s);
      cairo_move_to(cr, x, py(ser.lo[i]));
      cairo_line_to(cr, x, py(ser.hi[i]));
      cairo_move_to(cr, x - 4.0, py(ser.lo[i]));
      cairo_line_to(cr, x + 4.0, py(ser.lo[i]));
      cairo_move_to(cr, x - 4.0, py(ser.hi[i]));
      cairo_line_to(cr, x + 4.0, py(ser.hi[i]));
    }
    cairo_stroke(cr);
    bool pen_down = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(ser.value[i])) {
        pen_down = false;
        continue;
      }
      if (pen_down) {
        cairo_line_to(cr, px(i, s), py(ser.value[i]));
      } else {
        cairo_move_to(cr, px(i, s), py(ser.value[i]));
      }
      pen_down = true;
    }
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(ser.value[i])) continue;
      cairo_arc(cr, px(i, s), py(ser.value[i]), 4.0, 0.0, 2.0 * M_PI);
      cairo_fill(cr);
    }
  }

  // Legend.
  cairo_set_font_size(cr, 13.0);
  double x = left;
  const double y = title_h + 18.0;
  for (const IntervalSeries& ser : series) {
    set_rgb(cr, ser.rgb);
    cairo_arc(cr, x + 5.0, y - 5.0, 5.0, 0.0, 2.0 * M_PI);
    cairo_fill(cr);
    set_rgb(cr, 0x000000);
    text_at(cr, x + 15.0, y, ser.label, Align::kLeft);
    cairo_text_extents_t ext;
    cairo_text_extents(cr, ser.label.c_str(), &ext);
    x += 15.0 + ext.x_advance + 25.0;
  }
  return canvas.finish(path);
}

namespace {

// Text for SVG: the five characters XML reserves, escaped.
std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string colour(unsigned rgb) { return fmt::format("#{:06x}", rgb & 0xffffffU); }

}  // namespace

Expected<std::string> line_plot_svg(const std::string& title, const std::string& x_label,
                                    const std::string& y_label, std::span<const AxisTick> x_ticks,
                                    std::span<const LineSeries> series) {
  if (x_ticks.empty() || series.empty()) {
    return make_error(ErrorCode::kUsage, "plot", "a line plot needs ticks and a series");
  }
  double x_lo = x_ticks.front().at;
  double x_hi = x_ticks.front().at;
  for (const AxisTick& t : x_ticks) {
    x_lo = std::min(x_lo, t.at);
    x_hi = std::max(x_hi, t.at);
  }
  double top = 0.0;
  for (const LineSeries& s : series) {
    if (s.x.size() != s.y.size()) {
      return make_error(ErrorCode::kUsage, "plot", "a series needs as many x as y");
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      top = std::max(top, s.y[i]);
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
    }
  }
  if (x_hi <= x_lo) x_hi = x_lo + 1.0;
  const double step = nice_step(top > 0.0 ? top / 5.0 : 0.2);
  top = step * std::ceil(top / step + 1e-9);
  if (top <= 0.0) top = step;
  constexpr double kWidth = 760.0, kHeight = 480.0;
  constexpr double kLeft = 80.0, kRight = 30.0, kTop = 70.0, kBottom = 70.0;
  const double plot_w = kWidth - kLeft - kRight;
  const double plot_h = kHeight - kTop - kBottom;
  const auto px = [&](double x) { return kLeft + (x - x_lo) / (x_hi - x_lo) * plot_w; };
  const auto py = [&](double y) { return kTop + plot_h - y / top * plot_h; };

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\" font-size=\"13\">\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"28\" text-anchor=\"middle\" font-size=\"16\">{3}</text>\n",
      kWidth, kHeight, kWidth / 2.0, xml_escape(title));
  // Grid lines and tick labels.
  const int decimals = decimals_for(step);
  for (double v = 0.0; v <= top + 0.5 * step; v += step) {
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#dddddd\"/>\n"
        "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:.{6}f}</text>\n",
        kLeft, py(v), kLeft + plot_w, kLeft - 6.0, py(v) + 4.0, v, decimals);
  }
  for (const AxisTick& t : x_ticks) {
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#dddddd\"/>\n"
        "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4}</text>\n",
        px(t.at), kTop, kTop + plot_h, kTop + plot_h + 18.0, xml_escape(t.label));
  }
  svg += fmt::format(
      "<rect x=\"{0:.1f}\" y=\"{1:.1f}\" width=\"{2:.1f}\" height=\"{3:.1f}\" fill=\"none\" "
      "stroke=\"black\"/>\n"
      "<text x=\"{4:.1f}\" y=\"{5:.1f}\" text-anchor=\"middle\">{6}</text>\n"
      "<text transform=\"translate(22 {7:.1f}) rotate(-90)\" text-anchor=\"middle\">{8}</text>\n",
      kLeft, kTop, plot_w, plot_h, kLeft + plot_w / 2.0, kHeight - 22.0, xml_escape(x_label),
      kTop + plot_h / 2.0, xml_escape(y_label));
  // The curves: one polyline per run of finite points, a marker at each point.
  for (std::size_t k = 0; k < series.size(); ++k) {
    const LineSeries& s = series[k];
    std::string points;
    const auto flush = [&] {
      if (!points.empty()) {
        svg += fmt::format(
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n", points,
            colour(s.rgb));
      }
      points.clear();
    };
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      points += fmt::format("{}{:.1f},{:.1f}", points.empty() ? "" : " ", px(s.x[i]), py(s.y[i]));
      svg += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\"/>\n", px(s.x[i]),
                         py(s.y[i]), colour(s.rgb));
    }
    flush();
    const double ly = kTop - 18.0;
    const double lx = kLeft + 10.0 + 260.0 * static_cast<double>(k);
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"{3}\" "
        "stroke-width=\"2\"/>\n<text x=\"{4:.1f}\" y=\"{5:.1f}\">{6}</text>\n",
        lx, ly, lx + 24.0, colour(s.rgb), lx + 30.0, ly + 4.0, xml_escape(s.label));
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace landsite::experiments
