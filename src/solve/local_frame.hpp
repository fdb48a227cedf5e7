#pragma once
// Solving far from the origin without losing precision (docs/certificate.md section 6).
//
// A map whose coordinates are large (projected planetary maps reach millions of metres) has
// an ulp that can exceed verify's tolerance 1e-9 D_sr: every Minkowski sum, edge crossing and
// dot product of the solvers would then round by more than the certificate gives away. The
// Planner therefore solves the scenario moved so that the region's centre is the origin, where
// the coordinates are no larger than the region, and moves only the answer back. The one
// rounding that remains is that of the returned pose's coordinates themselves (half an ulp of
// the map's coordinates per axis): to_map() measures it, runs verify on the map's own
// coordinates and reports any tolerance it had to widen in the record.

#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/settings.hpp"

namespace landsite {

class LocalFrame {
 public:
  /// The frame of `map`: the region's centre as origin, or the map's own frame (origin 0) when
  /// the origin is already within D_sr of the centre, where moving would gain nothing.
  explicit LocalFrame(const Scenario& map);

  [[nodiscard]] Vec2 origin() const noexcept { return origin_; }
  [[nodiscard]] bool moved() const noexcept { return origin_.x != 0.0 || origin_.y != 0.0; }

  /// The map moved by -origin (hazards, region, target; lander and weights unchanged).
  [[nodiscard]] Scenario to_local(const Scenario& map) const;
  [[nodiscard]] Vec2 to_local(Vec2 p) const noexcept { return p - origin_; }
  /// A polygon moved as to_local(Scenario) moves the hazards.
  [[nodiscard]] ConvexPolygon to_local(const ConvexPolygon& polygon) const;

  /// The answer of a solve of `local` (the moved map, or the moved map with grown hazards) in
  /// map coordinates, for the map target `target`: poses moved back, offsets measured on the
  /// moved poses, and every moved pose verified again at its exact local image. When the
  /// rounding of a moved pose needs a larger verify tolerance, or pushes the offset beyond
  /// bound + tolerance x D_sr, the record says so (counters "verify_tolerance", a length, and
  /// "gap_tolerance", a fraction of D_sr); a pose that fails even the widened check is dropped
  /// (never expected).
  [[nodiscard]] SolveResult to_map(SolveResult result, const Scenario& local, Vec2 target,
                                   const SolveSettings& settings) const;

 private:
  Vec2 origin_;
};

/// Half the spacing of doubles at p, per axis, as a length: the largest error of rounding a
/// point near p to the map's coordinates (at least the error of one addition at p).
double coordinate_rounding(Vec2 p) noexcept;

}  // namespace landsite
