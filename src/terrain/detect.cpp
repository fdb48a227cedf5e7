// The slope and roughness hazard detector (docs/terrain.md "Hazard detection"): at every cell a
// least-squares plane z = a + b x + c y over the known heights of the square window centred on
// the cell; the cell is a hazard when the plane is steeper than the slope limit or the cell's
// height departs from the plane by more than the roughness limit.
//
// The plane fit needs nine window sums (the moments below). Summed-area tables (Crow 1984)
// give each window sum from four table entries, so a cell costs O(1) whatever the window. The
// table is built row by row and only the rows a window can reach are kept (a ring of
// 2 * half_rows + 2 table rows), so memory is O(width * window) instead of O(width * height).

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "landsite/terrain.hpp"

namespace landsite {
namespace {

constexpr double kDegToRad = kPi / 180.0;

// Window half-sizes in cells: a cell at column offset k is in the window when k dx <= W / 2.
struct WindowCells {
  int half_cols = 0;
  int half_rows = 0;
};

WindowCells window_cells(const GridGeometry& g, double window) {
  // The small slack keeps a window of exactly 2k cells from losing its outer cells to rounding.
  const auto half = [&](double step) {
    return static_cast<int>(std::floor(window / (2.0 * step) * (1.0 + 1e-12)));
  };
  return {half(g.dx), half(std::abs(g.dy))};
}

// Integer moments of the known cells (exact in 64-bit integers: |x|, |y| < 2^31 and a window of
// up to 2^31 cells keeps every sum far below 2^63 for any raster GDAL can hold in memory), and
// height moments in doubles. x, y are cell indices counted from the raster's middle and heights
// are taken relative to a reference height, so that the table entries stay small.
struct Moments {
  std::int64_t n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  double sz = 0.0, sxz = 0.0, syz = 0.0;

  void add(const Moments& o) {
    n += o.n, sx += o.sx, sy += o.sy, sxx += o.sxx, syy += o.syy, sxy += o.sxy;
    sz += o.sz, sxz += o.sxz, syz += o.syz;
  }
  void subtract(const Moments& o) {
    n -= o.n, sx -= o.sx, sy -= o.sy, sxx -= o.sxx, syy -= o.syy, sxy -= o.sxy;
    sz -= o.sz, sxz -= o.sxz, syz -= o.syz;
  }
};

// The summed-area table of the moments, one table row per raster row, kept in a ring.
class MomentTable {
 public:
  MomentTable(const ElevationGrid& dem, int keep_rows, double z_ref)
      : dem_(dem),
        width_(dem.geometry.width),
        keep_(keep_rows),
        z_ref_(z_ref),
        rows_(static_cast<std::size_t>(keep_rows) * static_cast<std::size_t>(width_ + 1)) {}

  /// Table row `row` (-1: the zero row): entry c sums the moments of rows 0..row, columns
  /// 0..c-1. Rows must be asked for in non-decreasing order of their newest row.
  const Moments* row(int row) {
    while (built_ < row) build(built_ + 1);
    return slot(row);
  }

 private:
  Moments* slot(int row) {
    const auto k = static_cast<std::size_t>((row + 1) % keep_);
    return &rows_[k * static_cast<std::size_t>(width_ + 1)];
  }
  void build(int r) {
    const Moments* above = r == 0 ? nullptr : slot(r - 1);
    Moments* out = slot(r);
    const GridGeometry& g = dem_.geometry;
    const std::int64_t y = r - g.height / 2;
    Moments line;  // the row's own prefix sum
    out[0] = above ? above[0] : Moments{};
    for (int c = 0; c < width_; ++c) {
      const double z = dem_.heights[g.index(c, r)];
      if (!std::isnan(z)) {
        const std::int64_t x = c - width_ / 2;
        const double h = z - z_ref_;
        line.n += 1, line.sx += x, line.sy += y, line.sxx += x * x, line.syy += y * y;
        line.sxy += x * y, line.sz += h, line.sxz += static_cast<double>(x) * h;
        line.syz += static_cast<double>(y) * h;
      }
      Moments& e = out[c + 1];
      e = above ? above[c + 1] : Moments{};
      e.add(line);
    }
    built_ = r;
  }

  const ElevationGrid& dem_;
  int width_;
  int keep_;
  double z_ref_;
  std::vector<Moments> rows_;
  int built_ = -1;
};

// The middle of the known heights' range: keeps |z - z_ref| small for the table's doubles.
double reference_height(const std::vector<double>& heights) {
  double lo = kInf, hi = -kInf;
  for (const double z : heights) {
    if (std::isnan(z)) continue;
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  return lo <= hi ? 0.5 * (lo + hi) : 0.0;
}

enum class Verdict : std::uint8_t { kSafe, kNodata, kNoPlane, kSlope, kRoughness };

// The plane fit of docs/terrain.md, Eqs. (T1)-(T4): centred moments, the 2x2 normal equations
// for the gradient, the slope angle, and the residual of the cell's own height.
Verdict judge(const Moments& m, std::int64_t x, std::int64_t y, double h, double tan_limit,
              double dx, double dy, double max_roughness) {
  if (std::isnan(h)) return Verdict::kNodata;
  if (m.n < 3) return Verdict::kNoPlane;
  const double n = static_cast<double>(m.n);
  // Centred second moments, exact: n * sum(x^2) - (sum x)^2 in integers.
  const double cxx = static_cast<double>(m.n * m.sxx - m.sx * m.sx);
  const double cyy = static_cast<double>(m.n * m.syy - m.sy * m.sy);
  const double cxy = static_cast<double>(m.n * m.sxy - m.sx * m.sy);
  const double det = cxx * cyy - cxy * cxy;
  // Known cells all on one line: the plane is not determined.
  if (!(cxx > 0.0) || !(cyy > 0.0) || !(det > 1e-9 * cxx * cyy)) return Verdict::kNoPlane;
  const double cxz = n * m.sxz - static_cast<double>(m.sx) * m.sz;
  const double cyz = n * m.syz - static_cast<double>(m.sy) * m.sz;
  const double b = (cyy * cxz - cxy * cyz) / det;  // dz per column
  const double c = (cxx * cyz - cxy * cxz) / det;  // dz per row
  if (std::hypot(b / dx, c / dy) > tan_limit) return Verdict::kSlope;
  const double mean_x = static_cast<double>(m.sx) / n;
  const double mean_y = static_cast<double>(m.sy) / n;
  const double plane =
      m.sz / n + b * (static_cast<double>(x) - mean_x) + c * (static_cast<double>(y) - mean_y);
  if (std::abs(h - plane) > max_roughness) return Verdict::kRoughness;
  return Verdict::kSafe;
}

}  // namespace

Expected<void> check_detection(const GridGeometry& g, const DetectionSettings& s) {
  const auto usage = [](const char* item, std::string detail) {
    return Unexpected{Error{ErrorCode::kUsage, item, std::move(detail)}};
  };
  if (!(s.max_slope_deg > 0.0 && s.max_slope_deg < 90.0)) {
    return usage("max_slope",
                 fmt::format("{} is not an angle in (0, 90) degrees", s.max_slope_deg));
  }
  if (!(s.max_roughness > 0.0) || !std::isfinite(s.max_roughness)) {
    return usage("max_roughness", fmt::format("{} is not a positive length", s.max_roughness));
  }
  if (!(s.window > 0.0) || !std::isfinite(s.window)) {
    return usage("window", fmt::format("{} is not a positive length", s.window));
  }
  const WindowCells w = window_cells(g, s.window);
  if (w.half_cols < 1 || w.half_rows < 1) {
    return usage("window",
                 fmt::format("{} is smaller than two cells ({} x {}): a plane needs three cells "
                             "across",
                             s.window, g.dx, std::abs(g.dy)));
  }
  if (s.window > g.width * g.dx || s.window > g.height * std::abs(g.dy)) {
    return usage("window", fmt::format("{} is larger than the map ({} x {})", s.window,
                                       g.width * g.dx, g.height * std::abs(g.dy)));
  }
  return {};
}

Expected<Detection> detect_hazards(const ElevationGrid& dem, const DetectionSettings& settings,
                                   const Progress& progress) {
  const GridGeometry& g = dem.geometry;
  if (auto checked = check_detection(g, settings); !checked) return Unexpected{checked.error()};
  const WindowCells w = window_cells(g, settings.window);
  const double tan_limit = std::tan(settings.max_slope_deg * kDegToRad);
  const double z_ref = reference_height(dem.heights);
  MomentTable table(dem, 2 * w.half_rows + 2, z_ref);

  Detection out{HazardMask{g, std::vector<std::uint8_t>(g.cells(), 0)}, {}};
  for (int row = 0; row < g.height; ++row) {
    const Moments* top = table.row(std::min(g.height - 1, row + w.half_rows));
    const Moments* bottom = table.row(std::max(0, row - w.half_rows) - 1);
    const std::int64_t y = row - g.height / 2;
    for (int col = 0; col < g.width; ++col) {
      const int c0 = std::max(0, col - w.half_cols);
      const int c1 = std::min(g.width - 1, col + w.half_cols) + 1;
      Moments m = top[c1];
      m.subtract(top[c0]);
      m.subtract(bottom[c1]);
      m.add(bottom[c0]);
      const double z = dem.heights[g.index(col, row)];
      const Verdict v = judge(m, col - g.width / 2, y, z - z_ref, tan_limit, g.dx, std::abs(g.dy),
                              settings.max_roughness);
      if (v == Verdict::kSafe) continue;
      out.mask.hazard[g.index(col, row)] = 1;
      DetectionCounts& n = out.counts;
      ++(v == Verdict::kNodata    ? n.nodata
         : v == Verdict::kNoPlane ? n.no_plane
         : v == Verdict::kSlope   ? n.slope
                                  : n.roughness);
    }
    if (progress && (row % 64 == 63 || row == g.height - 1)) {
      progress(static_cast<double>(row + 1) / g.height);
    }
  }
  return out;
}

}  // namespace landsite
