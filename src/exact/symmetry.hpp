#pragma once
// Rotational symmetry of the lander about F. When rotating every piece by 2 pi / m maps the
// footprint (the union of its pieces) onto itself, the pose (F, theta + 2 pi / m) places the
// same polygons as (F, theta): same safety, same offset. The exact solver then searches one
// period of headings, [-pi / m, pi / m), instead of the whole circle (beyond the paper: its
// four-legged lander has m = 4).

#include <span>

#include "landsite/geometry.hpp"

namespace landsite {

struct LanderSymmetry {
  int order = 1;          ///< m: the footprint is invariant under rotation by 2 pi / m
  double mismatch = 0.0;  ///< largest distance between a rotated vertex and its match
};

/// The largest m, among 2..12 and the divisors above 12 of the pieces' vertex counts (a regular
/// n-gon has order n), such that every piece rotated by 2 pi / m about the origin coincides with
/// some piece (same vertex count, vertices matched in cyclic order within tol * min(1, 12 / m),
/// so that m * mismatch <= 12 tol), or order 1. Matching every rotated piece into the set
/// suffices: R U subset of U implies U = R^m U subset of R U.
LanderSymmetry rotational_symmetry(std::span<const ConvexPolygon> lander, double tol);

}  // namespace landsite
