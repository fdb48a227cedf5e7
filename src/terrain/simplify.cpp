// Outward-only simplification of hazard polygons (docs/terrain.md "Vectorisation", step 2):
// GEOS's topology-preserving polygon hull (GEOSPolygonHullSimplifyMode, GEOS >= 3.11, a port of
// JTS's PolygonHullSimplifier). An outer hull removes only concave corners of the outer rings
// and convex corners of the holes, so each result contains its input, holes shrink but stay
// open, and every vertex is an input vertex. Plain Douglas-Peucker
// would cut corners on both sides and lose hazard area, which is never acceptable here.

#include <geos_c.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "landsite/terrain.hpp"

namespace landsite {
namespace {

// GEOS's reentrant API: one context per call, its last message kept for the error.
class GeosContext {
 public:
  GeosContext() : handle_(GEOS_init_r()) {
    GEOSContext_setErrorMessageHandler_r(handle_, &GeosContext::on_error, &message_);
  }
  ~GeosContext() { GEOS_finish_r(handle_); }
  GeosContext(const GeosContext&) = delete;
  GeosContext& operator=(const GeosContext&) = delete;
  [[nodiscard]] GEOSContextHandle_t get() const { return handle_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  static void on_error(const char* message, void* userdata) {
    *static_cast<std::string*>(userdata) = message;
  }
  GEOSContextHandle_t handle_;
  std::string message_;
};

struct GeometryDeleter {
  GEOSContextHandle_t ctx;
  void operator()(GEOSGeometry* g) const {
    if (g) GEOSGeom_destroy_r(ctx, g);
  }
};
using Geometry = std::unique_ptr<GEOSGeometry, GeometryDeleter>;

GEOSGeometry* make_ring(GEOSContextHandle_t ctx, const std::vector<Vec2>& pts) {
  const unsigned n = static_cast<unsigned>(pts.size());
  GEOSCoordSequence* seq = GEOSCoordSeq_create_r(ctx, n + 1, 2);
  for (unsigned k = 0; k <= n; ++k) {
    const Vec2 p = pts[k % n];
    GEOSCoordSeq_setXY_r(ctx, seq, k, p.x, p.y);
  }
  return GEOSGeom_createLinearRing_r(ctx, seq);
}

GEOSGeometry* make_polygon(GEOSContextHandle_t ctx, const HazardPolygon& p) {
  std::vector<GEOSGeometry*> holes;
  holes.reserve(p.holes.size());
  for (const auto& h : p.holes) holes.push_back(make_ring(ctx, h));
  return GEOSGeom_createPolygon_r(ctx, make_ring(ctx, p.outer), holes.data(),
                                  static_cast<unsigned>(holes.size()));
}

// A ring read back, without its closing vertex, oriented counter-clockwise when `ccw`.
std::vector<Vec2> read_ring(GEOSContextHandle_t ctx, const GEOSGeometry* ring, bool ccw) {
  const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(ctx, ring);
  unsigned n = 0;
  GEOSCoordSeq_getSize_r(ctx, seq, &n);
  std::vector<Vec2> pts;
  pts.reserve(n);
  for (unsigned k = 0; k + 1 < n; ++k) {
    Vec2 p;
    GEOSCoordSeq_getXY_r(ctx, seq, k, &p.x, &p.y);
    if (pts.empty() || !(pts.back() == p)) pts.push_back(p);
  }
  while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
  if ((signed_area2(pts) > 0.0) != ccw) std::reverse(pts.begin(), pts.end());
  return pts;
}

HazardPolygon read_polygon(GEOSContextHandle_t ctx, const GEOSGeometry* poly) {
  HazardPolygon p;
  p.outer = read_ring(ctx, GEOSGetExteriorRing_r(ctx, poly), true);
  const int holes = GEOSGetNumInteriorRings_r(ctx, poly);
  for (int k = 0; k < holes; ++k) {
    p.holes.push_back(read_ring(ctx, GEOSGetInteriorRingN_r(ctx, poly, k), false));
  }
  return p;
}

}  // namespace

Expected<std::vector<HazardPolygon>> simplify_outward(const std::vector<HazardPolygon>& polygons,
                                                      double area_ratio) {
  if (!(area_ratio >= 0.0) || !std::isfinite(area_ratio)) {
    return make_error(ErrorCode::kUsage, "area_ratio", "must be a finite number >= 0");
  }
  if (polygons.empty() || area_ratio == 0.0) return polygons;
  GeosContext geos;
  GEOSContextHandle_t ctx = geos.get();
  // One polygon at a time: the hull of a whole multipolygon keeps the results apart but costs
  // far more on maps of tens of thousands of polygons (docs/terrain.md "Measurements"); results
  // that overlap are harmless, hazards may overlap.
  std::vector<HazardPolygon> out;
  out.reserve(polygons.size());
  for (const HazardPolygon& p : polygons) {
    Geometry poly(make_polygon(ctx, p), GeometryDeleter{ctx});
    Geometry hull(poly ? GEOSPolygonHullSimplifyMode_r(ctx, poly.get(), 1,
                                                       GEOSHULL_PARAM_AREA_RATIO, area_ratio)
                       : nullptr,
                  GeometryDeleter{ctx});
    if (!hull) {
      return make_error(ErrorCode::kInvalid, "hazards", "polygon hull failed: " + geos.message());
    }
    const int n = GEOSGetNumGeometries_r(ctx, hull.get());
    for (int k = 0; k < n; ++k) {
      out.push_back(read_polygon(ctx, GEOSGetGeometryN_r(ctx, hull.get(), k)));
    }
  }
  return out;
}

}  // namespace landsite
