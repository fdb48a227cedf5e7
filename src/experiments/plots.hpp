#pragma once
// The Monte Carlo figures (Cairo, PNG): histograms of offsets per method (paper Fig. 9), of the
// paired per-trial differences (Fig. 10), and a map of where methods failed (Sec. IV.D). The
// drawn trials of Fig. 8 go through landsite::render_to_file.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"

namespace landsite::experiments {

/// Equal-width bins [lo + i width, lo + (i + 1) width), i < count; the last bin is closed.
struct BinSpec {
  double lo = 0.0;
  double width = 1.0;
  std::size_t count = 1;
};

/// Bins of a "nice" width (1, 2 or 5 times a power of ten) that cover every finite value, about
/// `target_bins` of them, starting at a multiple of the width (at 0 when `from_zero` and every
/// value is >= 0). An empty or constant sample gets one bin of width 1 around it.
BinSpec choose_bins(std::span<const double> values, std::size_t target_bins, bool from_zero);

/// How many of `values` fall in each bin. Non-finite values are skipped; values outside the bins
/// are skipped too, or counted in the first or last bin when `clamp`.
std::vector<std::size_t> bin_counts(std::span<const double> values, const BinSpec& bins,
                                    bool clamp = false);

/// One histogram of a figure.
struct HistogramPanel {
  std::string title;               ///< above the panel
  std::string x_label;             ///< under the x axis
  std::vector<double> values;      ///< the sample
  unsigned rgb = 0x1f5fd6;         ///< bar colour
  std::vector<std::string> notes;  ///< lines of text in the panel's top-right corner
  bool zero_line = false;          ///< draw a vertical line at x = 0
  std::optional<BinSpec> bins;     ///< default: choose_bins(values, 30, !zero_line)
  /// Bins cover only the 1st to 99th percentile; values beyond go into the end bins and a note
  /// says how many (for heavy-tailed samples such as time ratios).
  bool clip_tails = false;
};

/// Writes a PNG figure (atomically) with the panels stacked vertically under `title`.
/// Fails (kUsage) with no panels, (kIo) when the file cannot be written.
Expected<void> write_histograms_png(const std::filesystem::path& path, const std::string& title,
                                    std::span<const HistogramPanel> panels, int width_px = 900);

/// A group of targets marked on the map.
struct MarkedTargets {
  std::string label;          ///< legend text
  std::vector<Vec2> targets;  ///< surface frame S
  unsigned rgb = 0xd62728;    ///< marker colour
};

/// Writes a PNG map of the scenario (region and hazards) with each group's targets as small
/// crosses and a legend: where the trials of each method failed (paper Sec. IV.D).
Expected<void> write_target_map_png(const std::filesystem::path& path, const Scenario& scenario,
                                    const std::string& title, std::span<const MarkedTargets> groups,
                                    int width_px = 800);

/// One series of an interval plot: a value and its confidence interval per category (NaN: none).
struct IntervalSeries {
  std::string label;          ///< legend text
  unsigned rgb = 0x1f5fd6;    ///< marker colour
  std::vector<double> value;  ///< one per category
  std::vector<double> lo;     ///< interval ends, one per category
  std::vector<double> hi;
};

/// Writes a PNG figure (atomically): categories along x (labels under the axis, in order), and
/// per series a point with its interval as a vertical bar, series side by side within a
/// category, joined by lines; the y axis starts at 0 and covers every interval end. Compares
/// campaign cells (docs/campaigns.md). Fails (kUsage) with no categories or series of another
/// length, (kIo) when the file cannot be written.
Expected<void> write_interval_plot_png(const std::filesystem::path& path, const std::string& title,
                                       const std::string& y_label,
                                       std::span<const std::string> categories,
                                       std::span<const IntervalSeries> series, int width_px = 900);

/// One curve of a line plot: points (x[i], y[i]) joined in order; a non-finite y leaves a gap.
struct LineSeries {
  std::string label;        ///< legend text
  unsigned rgb = 0x1f5fd6;  ///< line and marker colour
  std::vector<double> x;
  std::vector<double> y;
};

/// A tick of a line plot's x axis: where it is and what it says.
struct AxisTick {
  double at = 0.0;
  std::string label;
};

/// A line plot as an SVG document (text, so that it is the same byte for byte for the same
/// numbers): the x axis spans the ticks, the y axis starts at 0 and covers every finite y, a
/// marker at each point, a legend. Fails (kUsage) with no ticks, no series, or a series whose
/// x and y differ in length.
Expected<std::string> line_plot_svg(const std::string& title, const std::string& x_label,
                                    const std::string& y_label, std::span<const AxisTick> x_ticks,
                                    std::span<const LineSeries> series);

}  // namespace landsite::experiments
