#include "circle/free_centre.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "geometry/weighted.hpp"

namespace landsite::circle {
namespace {

using Piece = CentreWorkspace::Piece;

// Crossings are computed with their parameters allowed past the ends by this much (then
// clamped), so that a crossing at a junction of two pieces survives rounding. A point found
// that way lies on its pieces (or within 1e-9 of a piece's length of its end) and is tested
// like any other candidate, so the slack can only add candidates, never admit a blocked one.
constexpr double kSlack = 1e-9;

Box2 segment_box(Vec2 a, Vec2 b) noexcept {
  Box2 box;
  box.expand(a);
  box.expand(b);
  return box;
}

Vec2 clamp_to(const Box2& box, Vec2 p) noexcept {
  return {std::clamp(p.x, box.min.x, box.max.x), std::clamp(p.y, box.min.y, box.max.y)};
}

void add_candidate(const CentreQuery& q, Vec2 p, CentreWorkspace& ws) {
  const double d = std::sqrt(q.weights.x * (p.x - q.target.x) * (p.x - q.target.x) +
                             q.weights.y * (p.y - q.target.y) * (p.y - q.target.y));
  if (d < q.limit) ws.candidates.push_back({d, p});
}

// An offset segment or box edge: its W-projection and both ends are candidates.
void add_segment(const CentreQuery& q, Vec2 a, Vec2 b, std::uint32_t owner, CentreWorkspace& ws) {
  const Box2 box = segment_box(a, b);
  if (weighted_distance_to_box(q.weights, q.target, box) >= q.limit) return;
  add_candidate(q, weighted_projection(q.weights, a, b, q.target), ws);
  add_candidate(q, a, ws);
  add_candidate(q, b, ws);
  ws.pieces.push_back({a, b, Arc{}, box, owner, false});
}

// An arc: its interior W-minima are candidates (its ends are the neighbouring segments' ends).
void add_arc(const CentreQuery& q, const Arc& arc, std::uint32_t owner, CentreWorkspace& ws) {
  const Box2 box = arc_box(arc, q.radius);
  if (weighted_distance_to_box(q.weights, q.target, box) >= q.limit) return;
  std::array<Vec2, kMaxArcMinima> minima;
  const std::size_t n = arc_local_minima(arc, q.radius, q.weights, q.target, minima);
  for (std::size_t i = 0; i < n; ++i) add_candidate(q, minima[i], ws);
  ws.pieces.push_back(
      {arc.centre + arc.n0 * q.radius, arc.centre + arc.n1 * q.radius, arc, box, owner, true});
}

bool past(const CentreQuery& q) noexcept {
  return q.deadline != std::chrono::steady_clock::time_point::max() &&
         std::chrono::steady_clock::now() > q.deadline;
}

// False when the deadline passed first (the candidates are then incomplete).
bool add_crossings(const CentreQuery& q, CentreWorkspace& ws) {
  const std::size_t n = ws.pieces.size();
  std::array<Vec2, 2> xs;
  for (std::size_t i = 0; i < n; ++i) {
    // One clock read per row of the pair loop: a row costs at most n box tests.
    if (past(q)) return false;
    const Piece& e = ws.pieces[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Piece& f = ws.pieces[j];
      // One rounded polygon's pieces meet only at their junctions (already candidates): its
      // boundary is a simple closed convex curve. The box's own edges meet at its corners.
      if (e.owner == f.owner || !e.box.intersects(f.box)) continue;
      std::size_t count = 0;
      if (!e.is_arc && !f.is_arc) {
        count = segment_crossing(e.a, e.b, f.a, f.b, kSlack, xs[0]) ? 1 : 0;
      } else if (e.is_arc && f.is_arc) {
        count = arc_arc_crossings(e.arc, f.arc, q.radius, kSlack, xs);
      } else if (e.is_arc) {
        count = segment_arc_crossings(f.a, f.b, e.arc, q.radius, kSlack, xs);
      } else {
        count = segment_arc_crossings(e.a, e.b, f.arc, q.radius, kSlack, xs);
      }
      for (std::size_t k = 0; k < count; ++k) add_candidate(q, xs[k], ws);
    }
  }
  return true;
}

}  // namespace

double disc_penetration(const ConvexPolygon& hazard, Vec2 p, double r) noexcept {
  return r - signed_distance_to_polygon(hazard.vertices(), hazard.normals(), p);
}

bool centre_is_free(std::span<const ConvexPolygon> hazards, std::span<const std::uint32_t> which,
                    const CentreQuery& q, Vec2 p) noexcept {
  if (!q.region.contains(p, q.inside_tol)) return false;
  const double reach = q.radius - q.inside_tol;
  for (std::uint32_t k : which) {
    const ConvexPolygon& hazard = hazards[k];
    // Blocked means closer than r - inside_tol to the hazard, hence inside its box so grown.
    if (!hazard.bbox().inflated(reach).contains(p)) continue;
    if (disc_penetration(hazard, p, q.radius) > q.inside_tol) return false;
  }
  return true;
}

std::optional<FreeCentre> nearest_free_centre(std::span<const ConvexPolygon> hazards,
                                              std::span<const std::uint32_t> near,
                                              const CentreQuery& q, CentreWorkspace& ws) {
  // Every buffer is cleared before the early return below too: the solver reports their
  // sizes, which must describe this query, not the previous one (a record must not depend on
  // the order of the solves).
  ws.live.clear();
  ws.pieces.clear();
  ws.candidates.clear();
  ws.timed_out = false;
  // Only hazards whose grown box comes within the limit can block a centre of interest.
  for (std::uint32_t k : near) {
    const Box2 grown = hazards[k].bbox().inflated(q.radius);
    if (weighted_distance_to_box(q.weights, q.target, grown) < q.limit) ws.live.push_back(k);
  }
  if (q.limit > 0.0 && centre_is_free(hazards, ws.live, q, q.target)) {
    return FreeCentre{q.target, 0.0};
  }
  for (std::uint32_t k : ws.live) {
    const auto v = hazards[k].vertices();
    const auto nrm = hazards[k].normals();
    const std::size_t m = v.size();
    for (std::size_t i = 0; i < m; ++i) {
      // Edge i pushed out by r along its normal; the arc at vertex i turns from the normal of
      // edge i-1 to that of edge i (counter-clockwise, the exterior angle).
      add_segment(q, v[i] + nrm[i] * q.radius, v[(i + 1) % m] + nrm[i] * q.radius, k, ws);
      add_arc(q, Arc{v[i], nrm[(i + m - 1) % m], nrm[i]}, k, ws);
    }
  }
  const Box2& r = q.region;
  const Vec2 corners[4] = {r.min, {r.max.x, r.min.y}, r.max, {r.min.x, r.max.y}};
  for (int j = 0; j < 4; ++j) {
    add_segment(q, corners[j], corners[(j + 1) % 4], CentreWorkspace::kRegionOwner, ws);
  }
  if (!add_crossings(q, ws)) {
    ws.timed_out = true;
    return std::nullopt;
  }

  std::sort(ws.candidates.begin(), ws.candidates.end(),
            [](const auto& a, const auto& b) { return a.distance < b.distance; });
  std::size_t tested = 0;
  for (const auto& c : ws.candidates) {
    // A test costs up to one distance per live hazard: read the clock every 16.
    if ((++tested & 15) == 0 && past(q)) {
      ws.timed_out = true;
      return std::nullopt;
    }
    if (!centre_is_free(hazards, ws.live, q, c.p)) continue;
    // Clamping moves the point by at most inside_tol (it passed the region test with it).
    const Vec2 p = clamp_to(q.region, c.p);
    const Vec2 d = p - q.target;
    return FreeCentre{p, std::sqrt(q.weights.x * d.x * d.x + q.weights.y * d.y * d.y)};
  }
  return std::nullopt;
}

}  // namespace landsite::circle
