// The chain of `landsite terrain` (docs/terrain.md): read, detect (or take the mask), grow by
// the margin, trace, simplify outward, assemble the scenario; and its preview picture.

#include <cpl_conv.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <fmt/format.h>
#include <gdal.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "landsite/raster.hpp"
#include "landsite/shape.hpp"

namespace landsite {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double lander_radius(const std::vector<ConvexPolygon>& lander) {
  double r = 0.0;
  for (const ConvexPolygon& p : lander) r = std::max(r, p.radius_about({0.0, 0.0}));
  return r;
}

Unexpected usage(const char* item, std::string detail) {
  return make_error(ErrorCode::kUsage, item, std::move(detail));
}

std::optional<Unexpected> check_job(const TerrainJob& job) {
  if (job.lander.empty()) return usage("lander", "has no pieces");
  if (!(job.margin >= 0.0) || !std::isfinite(job.margin)) {
    return usage("margin", fmt::format("{} is not a length >= 0", job.margin));
  }
  if (!(job.simplify >= 0.0) || !std::isfinite(job.simplify)) {
    return usage("simplify", fmt::format("{} is not a ratio >= 0", job.simplify));
  }
  if (job.threshold && !std::isfinite(*job.threshold)) {
    return usage("threshold", "is not a finite number");
  }
  if (job.threshold && !job.mask) return usage("threshold", "applies to --mask input only");
  if (job.target && (!std::isfinite(job.target->x) || !std::isfinite(job.target->y))) {
    return usage("target", "is not finite");
  }
  return std::nullopt;
}

// The lander's origin stays at least its radius inside the map, so that no part of it ever
// stands on terrain the raster does not cover; the region is empty when the map is smaller
// than the lander. Judged from the raster's header: a map of 2 x 60,000,000 cells is refused
// before its 1 GB of heights is read (docs/terrain.md "Input").
Box2 lander_region(const GridGeometry& g, double radius) { return g.extent().inflated(-radius); }

Expected<void> check_fits_lander(const GridGeometry& g, double radius) {
  const Box2 region = lander_region(g, radius);
  if (region.min.x < region.max.x && region.min.y < region.max.y) return {};
  const Vec2 size = g.extent().size();
  return make_error(ErrorCode::kInvalid, "",
                    fmt::format("the map ({:.7g} x {:.7g}) is smaller than the lander (diameter "
                                "{:.7g})",
                                size.x, size.y, 2.0 * radius));
}

bool all_unknown(const ElevationGrid& g) {
  return std::all_of(g.heights.begin(), g.heights.end(), [](double z) { return std::isnan(z); });
}

}  // namespace

Expected<TerrainOutput> run_terrain(const TerrainJob& job, const StageProgress& progress) {
  if (auto err = check_job(job)) return *err;
  const auto stage = [&](std::string_view name) -> Progress {
    if (!progress) return {};
    return [&progress, name](double f) { progress(name, f); };
  };
  TerrainOutput out;
  TerrainReport& rep = out.report;

  auto t0 = std::chrono::steady_clock::now();
  const double radius = lander_radius(job.lander);
  auto raster = read_raster(
      job.input, [radius](const GridGeometry& grid) { return check_fits_lander(grid, radius); });
  if (!raster) return Unexpected{raster.error()};
  out.input = std::move(*raster);
  const GridGeometry& g = out.input.geometry;
  rep.grid = g;
  if (all_unknown(out.input)) {
    return make_error(ErrorCode::kInvalid, "", "every cell is nodata: nothing is known of it");
  }
  rep.times.read = seconds_since(t0);

  const Box2 region = lander_region(g, radius);  // not empty: read_raster checked the header

  t0 = std::chrono::steady_clock::now();
  if (job.mask) {
    out.decision = mask_from_values(out.input, job.threshold);
  } else {
    DetectionSettings s = job.detection;
    if (!(s.window > 0.0)) s.window = 2.0 * radius;
    rep.window = s.window;
    if (auto checked = check_detection(g, s); !checked) return Unexpected{checked.error()};
    auto d = detect_hazards(out.input, s, stage("detect"));
    if (!d) return Unexpected{d.error()};
    out.decision = std::move(d->mask);
    rep.counts = d->counts;
  }
  const HazardMask grown = grow_hazards(out.decision, job.margin);
  rep.times.detect = seconds_since(t0);
  rep.hazard_cells = grown.count();
  rep.hazard_cell_area = static_cast<double>(rep.hazard_cells) * g.cell_area();

  t0 = std::chrono::steady_clock::now();
  const std::vector<HazardPolygon> exact = trace_hazard_cells(grown, stage("vectorise"));
  rep.times.vectorise = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  if (progress) progress("simplify", 0.0);
  auto simple = simplify_outward(exact, job.simplify);
  if (!simple) return Unexpected{simple.error()};
  if (progress) progress("simplify", 1.0);
  rep.times.simplify = seconds_since(t0);

  rep.polygon_area = total_area(*simple);
  ScenarioShapes& sc = out.scenario;
  sc.name = job.name.empty() ? "terrain from " + job.input.filename().string() : job.name;
  sc.region = region;
  for (const ConvexPolygon& piece : job.lander)
    sc.lander.push_back(Shape{{piece.vertices().begin(), piece.vertices().end()}, {}});
  for (HazardPolygon& p : *simple)
    sc.hazards.push_back(Shape{std::move(p.outer), std::move(p.holes)});
  sc.target = job.target ? *job.target : (region.min + region.max) * 0.5;
  rep.added_pct =
      rep.hazard_cell_area > 0.0 ? 100.0 * (rep.polygon_area / rep.hazard_cell_area - 1.0) : 0.0;
  rep.polygons = sc.hazards.size();
  for (const Shape& p : sc.hazards) {
    rep.holes += p.holes.size();
    rep.vertices += p.outer.size();
    for (const auto& hole : p.holes) rep.vertices += hole.size();
  }
  // The convex pieces the solvers will see, as the scenario reader makes them: their count is
  // what a solve costs (docs/terrain.md "Report"), and a polygon the reader would refuse is
  // caught here, before anything is written.
  t0 = std::chrono::steady_clock::now();
  if (progress) progress("decompose", 0.0);
  for (std::size_t k = 0; k < sc.hazards.size(); ++k) {
    auto pieces = decompose(sc.hazards[k]);
    if (!pieces) {
      return make_error(
          ErrorCode::kInvalid, fmt::format("hazards[{}]", k),
          fmt::format("the traced polygon cannot be decomposed: {}", pieces.error().message()));
    }
    rep.pieces += pieces->size();
  }
  if (progress) progress("decompose", 1.0);
  rep.times.decompose = seconds_since(t0);
  return out;
}

namespace {

// Hillshade (Horn's gradient, light from the north-west at 45 degrees) tinted red on hazard
// cells, at most `max_side` pixels on the long side.
std::vector<unsigned char> preview_pixels(const TerrainOutput& o, int pw, int ph) {
  const GridGeometry& g = o.input.geometry;
  std::vector<unsigned char> rgb(static_cast<std::size_t>(pw) * ph * 3);
  const auto z = [&](int c, int r) {
    c = std::clamp(c, 0, g.width - 1);
    r = std::clamp(r, 0, g.height - 1);
    const double v = o.input.heights[g.index(c, r)];
    return std::isnan(v) ? 0.0 : v;
  };
  const double az = 315.0 * kPi / 180.0, alt = 45.0 * kPi / 180.0;
  for (int y = 0; y < ph; ++y) {
    for (int x = 0; x < pw; ++x) {
      const int c = static_cast<int>(static_cast<long>(x) * g.width / pw);
      const int r = static_cast<int>(static_cast<long>(y) * g.height / ph);
      const double gx = (z(c + 1, r) - z(c - 1, r)) / (2.0 * g.dx);
      const double gy = (z(c, r - 1) - z(c, r + 1)) / (2.0 * std::abs(g.dy));
      const double slope = std::atan(std::hypot(gx, gy));
      const double aspect = std::atan2(-gx, gy);
      double shade = std::sin(alt) * std::cos(slope) +
                     std::cos(alt) * std::sin(slope) * std::cos(az - aspect - kPi / 2.0);
      if (o.report.window == 0.0) shade = 0.8;  // a mask has no relief to shade
      const auto grey = static_cast<unsigned char>(std::clamp(40.0 + 200.0 * shade, 0.0, 255.0));
      const bool hz = o.decision.hazard[g.index(c, r)] != 0;
      unsigned char* p = &rgb[(static_cast<std::size_t>(y) * pw + x) * 3];
      p[0] = hz ? static_cast<unsigned char>(std::min(255, grey / 2 + 128)) : grey;
      p[1] = hz ? static_cast<unsigned char>(grey / 2) : grey;
      p[2] = hz ? static_cast<unsigned char>(grey / 2) : grey;
    }
  }
  return rgb;
}

Expected<std::string> png_base64(std::vector<unsigned char>& rgb, int w, int h) {
  GDALAllRegister();
  GDALDriverH mem = GDALGetDriverByName("MEM");
  GDALDriverH png = GDALGetDriverByName("PNG");
  if (!mem || !png) return make_error(ErrorCode::kIo, "svg", "GDAL has no PNG driver");
  GDALDatasetH ds = GDALCreate(mem, "", w, h, 3, GDT_Byte, nullptr);
  CPLErr err = CE_None;
  for (int b = 0; b < 3 && err == CE_None; ++b) {
    err = GDALRasterIO(GDALGetRasterBand(ds, b + 1), GF_Write, 0, 0, w, h, rgb.data() + b, w, h,
                       GDT_Byte, 3, 3 * w);
  }
  if (err != CE_None) {
    GDALClose(ds);
    return make_error(ErrorCode::kIo, "svg", "the picture could not be drawn");
  }
  const std::string name =
      fmt::format("/vsimem/landsite-preview-{}.png", static_cast<const void*>(rgb.data()));
  GDALDatasetH out = GDALCreateCopy(png, name.c_str(), ds, FALSE, nullptr, nullptr, nullptr);
  GDALClose(ds);
  if (!out) return make_error(ErrorCode::kIo, "svg", "the PNG could not be made");
  GDALClose(out);
  vsi_l_offset size = 0;
  GByte* data = VSIGetMemFileBuffer(name.c_str(), &size, FALSE);
  char* text = CPLBase64Encode(static_cast<int>(size), data);
  std::string s(text);
  CPLFree(text);
  VSIUnlink(name.c_str());
  return s;
}

}  // namespace

Expected<std::string> terrain_preview_svg(const TerrainOutput& o) {
  const GridGeometry& g = o.input.geometry;
  const int max_side = 1200;
  const double scale = std::min(1.0, static_cast<double>(max_side) / std::max(g.width, g.height));
  const int pw = std::max(1, static_cast<int>(g.width * scale));
  const int ph = std::max(1, static_cast<int>(g.height * scale));
  auto rgb = preview_pixels(o, pw, ph);
  auto png = png_base64(rgb, pw, ph);
  if (!png) return png;
  const Box2 e = g.extent();
  const double wv = e.size().x, hv = e.size().y;
  // Map y runs up, SVG y runs down: the polygons are drawn in a flipped group.
  std::string s = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
      "viewBox=\"{} {} {} {}\">\n",
      pw, ph, e.min.x, -e.max.y, wv, hv);
  s += fmt::format(
      "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" "
      "href=\"data:image/png;base64,{}\"/>\n",
      e.min.x, -e.max.y, wv, hv, *png);
  s += fmt::format(
      "<g transform=\"scale(1,-1)\" fill=\"#ffcc00\" fill-opacity=\"0.25\" stroke=\"#ffcc00\" "
      "stroke-width=\"{}\" fill-rule=\"evenodd\">\n",
      0.002 * std::max(wv, hv));
  for (const Shape& p : o.scenario.hazards) {
    s += "<path d=\"";
    const auto ring = [&s](const std::vector<Vec2>& r) {
      for (std::size_t k = 0; k < r.size(); ++k) {
        s += fmt::format("{}{:.6g} {:.6g}", k == 0 ? "M" : "L", r[k].x, r[k].y);
      }
      s += "Z";
    };
    ring(p.outer);
    for (const auto& hole : p.holes) ring(hole);
    s += "\"/>\n";
  }
  const Box2& rg = o.scenario.region;
  s += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#3399ff\" "
      "stroke-dasharray=\"{}\"/>\n</g>\n</svg>\n",
      rg.min.x, rg.min.y, rg.size().x, rg.size().y, 0.01 * std::max(wv, hv));
  return s;
}

}  // namespace landsite
