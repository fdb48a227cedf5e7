// Kind 3 of the interval bound (docs/certificate.md section 3): the lander turning about a point
// F + c other than F, and the nearest free point to a target segment that it needs. Each is
// checked against independent code: a separating-axis overlap test of the placed pieces, dense
// sampling of the headings of an interval and of the target segment.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/hazard_index.hpp"
#include "exact/free_point.hpp"
#include "exact/heading_solver.hpp"
#include "landsite/robust.hpp"
#include "support/maps.hpp"

namespace landsite {
namespace {

using testing::lopsided_lander;
using testing::paper_lander;
using testing::random_map;

// Largest separation of the polygons a and b along the edge normals of both (negative: they
// overlap by that much on every axis), computed from the vertices alone.
double separation(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double best = -kInf;
  for (const auto* p : {&a, &b}) {
    const auto& q = p == &a ? b : a;
    for (std::size_t i = 0; i < p->size(); ++i) {
      const Vec2 e = (*p)[(i + 1) % p->size()] - (*p)[i];
      const Vec2 n = Vec2{e.y, -e.x} / std::hypot(e.x, e.y);  // outward for CCW
      double lo = kInf;
      for (const Vec2 v : q) lo = std::min(lo, dot(n, v - (*p)[i]));
      best = std::max(best, lo);
    }
  }
  return best;
}

// How far p lies outside the CCW polygon a: the largest of its distances beyond the edge lines
// (negative inside), from the vertices alone.
double outside_by(const std::vector<Vec2>& a, Vec2 p) {
  double worst = -kInf;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Vec2 e = a[(i + 1) % a.size()] - a[i];
    worst = std::max(worst, dot(Vec2{e.y, -e.x} / std::hypot(e.x, e.y), p - a[i]));
  }
  return worst;
}

std::vector<Vec2> placed(const ConvexPolygon& piece, Vec2 f, double theta) {
  std::vector<Vec2> out;
  for (const Vec2 v : piece.vertices()) out.push_back(f + rotate(v, theta));
  return out;
}

// Every vertex G of the relaxed obstacles `r` about c (c = 0: the plain interval bound), moved
// back to F = G - (R(delta) c - c), puts its piece against its hazard (closed overlap) at the
// heading theta_m + delta.
void expect_every_vertex_blocked(const Scenario& s, const ObstacleSet& r, double theta_m,
                                 double delta, Vec2 c, const std::string& where) {
  const std::uint32_t hazards = static_cast<std::uint32_t>(s.hazards.size());
  const Vec2 u = rotate(c, delta) - c;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.tag(i) >= ObstacleCache::kKeepOutTag) continue;  // expect_keep_outs_hold checks those
    const ConvexPolygon& piece = s.lander[r.tag(i) / hazards];
    const ConvexPolygon& hazard = s.hazards[r.tag(i) % hazards];
    const std::vector<Vec2> hv(hazard.vertices().begin(), hazard.vertices().end());
    for (const Vec2 g : r.vertices(i)) {
      EXPECT_LE(separation(placed(piece, g - u, theta_m + delta), hv), 1e-12)
          << where << " delta " << delta;
    }
  }
}

// The relaxed obstacles about random centres and about F hold at every sampled heading.
TEST(TurningCentre, RelaxedObstaclesHoldAtEveryHeadingAboutAnyCentre) {
  for (unsigned seed = 31; seed < 35; ++seed) {
    const Scenario s =
        random_map(seed, 12, 10.0, 0.2, 1.5, seed % 2 ? lopsided_lander() : paper_lander());
    const HazardIndex index(s.hazards);
    HeadingSolver solver(s, index);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const double w : {0.3, 0.05, 1e-3, 1e-5}) {
      const double theta_m = -kPi + 2.0 * kPi * unit(rng);
      // A random centre, and F itself (kinds 1, 2 and 2b alone).
      const Vec2 random_centre{6.0 * unit(rng) - 3.0, 6.0 * unit(rng) - 3.0};
      for (const Vec2 c : {random_centre, Vec2{0.0, 0.0}}) {
        PreparedHeading prepared = solver.prepare(theta_m, *s.target, 3.0);
        prepared.bound_about(c, w, 3.0);
        prepared.relax_all(w, c);  // all of them, not only those the bound needed
        const ObstacleSet& r = prepared.bound_obstacles();
        ASSERT_GT(r.size(), 0u);
        for (int j = 0; j < 12; ++j) {
          expect_every_vertex_blocked(s, r, theta_m, w * (2.0 * unit(rng) - 1.0), c,
                                      "seed " + std::to_string(seed) + " w " + std::to_string(w));
        }
      }
    }
  }
}

// Every vertex G of the relaxed keep-outs about c, moved back to F = G - (R(delta) c - c), lies
// in its keep-out (closed, by the keep-out's own edge lines): the keep-outs do not turn, so a
// turn about F + c moves them by up to |c| 2 sin(w / 2). Returns the vertices checked.
std::size_t expect_keep_outs_hold(const std::vector<ConvexPolygon>& keep_outs, const ObstacleSet& r,
                                  double delta, Vec2 c, const std::string& where) {
  const Vec2 u = rotate(c, delta) - c;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.tag(i) < ObstacleCache::kKeepOutTag) continue;
    const ConvexPolygon& ko = keep_outs[r.tag(i) - ObstacleCache::kKeepOutTag];
    const std::vector<Vec2> kv(ko.vertices().begin(), ko.vertices().end());
    for (const Vec2 g : r.vertices(i)) {
      EXPECT_LE(outside_by(kv, g - u), 1e-12) << where << " delta " << delta;
      ++checked;
    }
  }
  return checked;
}

// Keep-outs about a turning point other than F (kind 3): eroded by the turn's largest move,
// checked at both ends of the interval and at random headings inside it.
TEST(TurningCentre, KeepOutsAboutAnotherCentreHoldAtEveryHeading) {
  std::size_t checked = 0;
  for (unsigned seed = 71; seed < 75; ++seed) {
    const Scenario s = random_map(seed, 12, 10.0, 0.2, 1.5, paper_lander());
    const HazardIndex index(s.hazards);
    HeadingSolver solver(s, index);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<ConvexPolygon> keep_outs;
    for (int k = 0; k < 3; ++k) {
      const Vec2 at = *s.target + Vec2{4.0 * unit(rng) - 2.0, 4.0 * unit(rng) - 2.0};
      keep_outs.push_back(testing::random_hazard(rng, at, 0.6 + unit(rng)));
    }
    solver.set_keep_outs(keep_outs);
    for (const double w : {0.3, 0.05, 1e-3}) {
      const double theta_m = -kPi + 2.0 * kPi * unit(rng);
      const Vec2 c{6.0 * unit(rng) - 3.0, 6.0 * unit(rng) - 3.0};
      PreparedHeading prepared = solver.prepare(theta_m, *s.target, 3.0);
      prepared.bound_about(c, w, 3.0);
      prepared.relax_all(w, c);
      const ObstacleSet& r = prepared.bound_obstacles();
      for (int j = 0; j < 10; ++j) {
        const double delta = j == 0 ? w : (j == 1 ? -w : w * (2.0 * unit(rng) - 1.0));
        const std::string where = "seed " + std::to_string(seed) + " w " + std::to_string(w);
        checked += expect_keep_outs_hold(keep_outs, r, delta, c, where);
        expect_every_vertex_blocked(s, r, theta_m, delta, c, where);
      }
    }
  }
  EXPECT_GT(checked, 200u);
}

// Kind 2b's reach test on a piece whose neighbouring edges turn by less than the interval's
// half-width (a 24-gon about a point off its centre): a foot point whose arc swings within w of
// a neighbour's normal reaches |z| along it, and a neighbour nearer the turning point must
// reject it. Checked about F and about random centres, at the interval's ends and inside it.
TEST(TurningCentre, FootPointsOfNearlyParallelEdgesHoldAtEveryHeading) {
  std::vector<Vec2> arc;
  for (int i = 0; i < 24; ++i) {
    const double a = 2.0 * kPi * i / 24;
    arc.push_back({0.5 + 0.9 * std::cos(a), 0.2 + 0.9 * std::sin(a)});
  }
  std::size_t vertices = 0;
  for (unsigned seed = 81; seed < 85; ++seed) {
    const Scenario s = random_map(seed, 12, 10.0, 0.2, 1.5, {*ConvexPolygon::from_points(arc)});
    const HazardIndex index(s.hazards);
    HeadingSolver solver(s, index);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const double w : {0.5, 0.3}) {
      const double theta_m = -kPi + 2.0 * kPi * unit(rng);
      const Vec2 random_centre{2.0 * unit(rng) - 1.0, 2.0 * unit(rng) - 1.0};
      for (const Vec2 c : {Vec2{0.0, 0.0}, random_centre}) {
        PreparedHeading prepared = solver.prepare(theta_m, *s.target, 3.0);
        prepared.bound_about(c, w, 3.0);
        prepared.relax_all(w, c);
        const ObstacleSet& r = prepared.bound_obstacles();
        for (std::size_t i = 0; i < r.size(); ++i) vertices += r.vertices(i).size();
        for (int j = 0; j < 16; ++j) {
          const double delta = j == 0 ? w : (j == 1 ? -w : w * (2.0 * unit(rng) - 1.0));
          expect_every_vertex_blocked(s, r, theta_m, delta, c,
                                      "seed " + std::to_string(seed) + " w " + std::to_string(w));
        }
      }
    }
  }
  EXPECT_GT(vertices, 100u);
}

// Round pieces (a many-sided regular polygon, an ellipse): kind 1 erodes by the support
// function's Lipschitz constant times w instead of r_h 2 sin(w / 2), and joins kind 2 in every
// relaxed obstacle. Every vertex G of a relaxed obstacle still puts its piece against its hazard
// at every sampled heading of the interval.
TEST(TurningCentre, RoundPiecesRelaxedObstaclesHoldAtEveryHeading) {
  std::vector<Vec2> regular, ellipse;
  for (int i = 0; i < 240; ++i) {
    const double a = 2.0 * kPi * i / 240;
    regular.push_back({0.8 * std::cos(a), 0.8 * std::sin(a)});
    ellipse.push_back({0.3 + 0.9 * std::cos(a), -0.2 + 0.5 * std::sin(a)});  // off F
  }
  for (unsigned seed = 51; seed < 55; ++seed) {
    const std::vector<Vec2>& shape = seed % 2 ? ellipse : regular;
    const Scenario s = random_map(seed, 12, 10.0, 0.2, 1.5, {*ConvexPolygon::from_points(shape)});
    const HazardIndex index(s.hazards);
    HeadingSolver solver(s, index);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const double w : {0.3, 0.05, 1e-3, 1e-5}) {
      const double theta_m = -kPi + 2.0 * kPi * unit(rng);
      PreparedHeading prepared = solver.prepare(theta_m, *s.target, 3.0);
      prepared.bound_about({0.0, 0.0}, w, 3.0);
      prepared.relax_all(w, {0.0, 0.0});
      const ObstacleSet& r = prepared.bound_obstacles();
      ASSERT_GT(r.size(), 0u);
      for (int j = 0; j < 12; ++j) {
        const double delta = j == 0 ? w : (j == 1 ? -w : w * (2.0 * unit(rng) - 1.0));
        expect_every_vertex_blocked(s, r, theta_m, delta, {0.0, 0.0},
                                    "seed " + std::to_string(seed) + " w " + std::to_string(w));
      }
    }
  }
}

// Hazards grown by a dispersion ellipse's polygon E (robust poses, docs/certificate.md 8.1): the
// bound relaxes the original hazard against the lander and adds E. Every vertex of a relaxed
// obstacle, about F and about random centres, still puts the robust lander's piece against the
// grown hazard at every sampled heading; and the bound is never above the exact answer.
TEST(TurningCentre, GrownHazardsRelaxedAsBasePlusGrowthHoldAtEveryHeading) {
  std::size_t checked_vertices = 0;
  int tight_checks = 0;
  for (unsigned seed = 61; seed < 65; ++seed) {
    const Scenario original =
        random_map(seed, 12, 10.0, 0.2, 1.5, seed % 2 ? lopsided_lander() : paper_lander());
    ErrorBounds bounds;
    bounds.dispersion = {0.3, 0.12, 0.4 + seed};
    bounds.heading_error_rad = seed % 2 ? 0.03 : 0.0;
    const Scenario s = robust_scenario(original, bounds);
    const HazardIndex index(s.hazards);
    HeadingSolver solver(s, index);
    solver.set_hazard_growth(original.hazards, ellipse_polygon(bounds.dispersion));
    HeadingSolver exact(s, index);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const double w : {0.3, 0.05, 1e-3, 1e-5}) {
      const double theta_m = -kPi + 2.0 * kPi * unit(rng);
      const Vec2 random_centre{6.0 * unit(rng) - 3.0, 6.0 * unit(rng) - 3.0};
      for (const Vec2 c : {random_centre, Vec2{0.0, 0.0}}) {
        PreparedHeading prepared = solver.prepare(theta_m, *s.target, 3.0);
        const auto b = prepared.bound_about(c, w, 3.0);
        prepared.relax_all(w, c);
        const ObstacleSet& r = prepared.bound_obstacles();
        // About a far centre a wide interval can erode every obstacle away; about F, never.
        if (c.x == 0.0 && c.y == 0.0) {
          ASSERT_GT(r.size(), 0u) << "seed " << seed << " w " << w;
        }
        checked_vertices += r.size();
        for (int j = 0; j < 12; ++j) {
          const double delta = j == 0 ? w : (j == 1 ? -w : w * (2.0 * unit(rng) - 1.0));
          expect_every_vertex_blocked(s, r, theta_m, delta, c,
                                      "seed " + std::to_string(seed) + " w " + std::to_string(w));
          if (c.x == 0.0 && c.y == 0.0) {
            const auto f = exact.solve(theta_m + delta, *s.target);
            if (f && f->distance < 3.0) {
              ASSERT_TRUE(b) << "a safe pose exists in the interval: the bound finds a point";
              EXPECT_LE(b->distance, f->distance + 1e-12) << "seed " << seed << " w " << w;
              // And tight for a narrow interval: the growth is in the relaxed obstacles (the
              // base hazards alone would leave the bound short by about the ellipse).
              if (w == 1e-5) {
                EXPECT_GE(b->distance, f->distance - 1e-3) << "seed " << seed;
                ++tight_checks;
              }
            }
          }
        }
      }
    }
  }
  EXPECT_GT(checked_vertices, 40u);
  EXPECT_GT(tight_checks, 10);
}

// The bound about any centre (random ones, and the contact centre the search uses) is never
// above the exact nearest safe F at any sampled heading of the interval.
TEST(TurningCentre, BoundAboutAnyCentreIsNeverAboveTheExactAnswerInTheInterval) {
  const Scenario s = random_map(41, 20);
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  HeadingSolver exact(s, index);
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int contact_centres = 0;
  int compared = 0;  // headings with a safe pose, each checked against the bound
  for (int i = 0; i < 60; ++i) {
    const Vec2 target{10.0 * unit(rng), 10.0 * unit(rng)};
    const double theta_m = -kPi + 2.0 * kPi * unit(rng);
    const double w = std::pow(10.0, -4.0 * unit(rng));
    const double limit = 2.0 * s.d_sr();
    PreparedHeading prepared = solver.prepare(theta_m, target, limit);
    const auto plain = prepared.bound(w, limit);
    Vec2 c{4.0 * unit(rng) - 2.0, 4.0 * unit(rng) - 2.0};
    if (plain) {
      if (const auto contact = prepared.contact_centre(plain->p)) {
        c = *contact;
        ++contact_centres;
      }
    }
    const auto b = prepared.bound_about(c, w, limit);
    for (int j = 0; j < 8; ++j) {
      const double theta = theta_m + w * (2.0 * unit(rng) - 1.0);
      const auto f = exact.solve(theta, target);
      if (!f) continue;
      ASSERT_TRUE(b) << "a safe pose exists in the interval, so the bound must find a point";
      EXPECT_LE(b->distance, f->distance + 1e-12) << "target " << i << " theta " << theta;
      ++compared;
    }
  }
  EXPECT_GT(contact_centres, 10);
  EXPECT_GT(compared, 40);
}

// The nearest free point to a segment target against the nearest free points to dense samples
// of the segment: never farther than any sample's answer, never closer than the samples allow,
// and itself free at the distance it reports.
TEST(TurningCentre, NearestFreePointToASegmentAgainstSampledPoints) {
  const Scenario s = random_map(51, 16);
  const HazardIndex index(s.hazards);
  HeadingSolver solver(s, index);
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 30; ++i) {
    const Vec2 target{10.0 * unit(rng), 10.0 * unit(rng)};
    ObstacleSet obstacles;
    solver.build_obstacles(-kPi + 2.0 * kPi * unit(rng), s.region.inflated(20.0), target,
                           2.0 * s.d_sr(), obstacles);
    FreePointQuery q;
    q.target = target;
    q.weights = i % 2 ? Vec2{1.0, 2.5} : Vec2{1.0, 1.0};
    q.region = s.region;
    q.inside_tol = 1e-10;
    q.sweep = Vec2{unit(rng) - 0.5, unit(rng) - 0.5} * (i % 3 == 0 ? 4.0 : 0.4);
    FreePointWorkspace ws;
    const auto seg = nearest_free_point(obstacles, q, ws);
    ASSERT_TRUE(seg);
    EXPECT_TRUE(is_free(obstacles, q, seg->p));
    EXPECT_NEAR(seg->distance, target_distance(q, seg->p), 1e-12);
    constexpr int kSamples = 400;
    double sampled = kInf;
    for (int k = 0; k <= kSamples; ++k) {
      FreePointQuery p = q;
      p.sweep = {0.0, 0.0};
      p.target = q.target + q.sweep * (2.0 * k / kSamples - 1.0);
      const auto f = nearest_free_point(obstacles, p, ws);
      ASSERT_TRUE(f);
      sampled = std::min(sampled, f->distance);
    }
    const double spacing = 2.0 * std::hypot(q.sweep.x, q.sweep.y) / kSamples *
                           std::sqrt(std::max(q.weights.x, q.weights.y));
    EXPECT_LE(seg->distance, sampled + 1e-12) << "target " << i;
    EXPECT_GE(seg->distance, sampled - spacing - 1e-12) << "target " << i;
  }
}

}  // namespace
}  // namespace landsite
