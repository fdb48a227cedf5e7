#pragma once
/// \file verify.hpp
/// The independent exact safety check with the true rotation. It shares no code with any
/// solver beyond the geometry kernels; every pose a solver returns has passed it.

#include <cstddef>
#include <vector>

#include "landsite/geometry.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

/// One lander piece overlapping one hazard.
struct Overlap {
  std::size_t lander_piece = 0;
  std::size_t hazard = 0;
  double depth = 0.0;  ///< penetration depth, > 0
};

/// What verify found.
struct VerifyReport {
  bool safe = false;       ///< no piece overlaps any hazard by more than the tolerance
  bool in_region = false;  ///< F lies in the region (within the tolerance)
  /// Smallest signed distance between a placed piece and a hazard (true rotation); +inf when
  /// there are no hazards. Negative only when overlapping; clamped to 0 for touching contacts
  /// within the tolerance.
  double clearance = kInf;
  std::size_t nearest_piece = 0;  ///< the pair that attains the clearance
  std::size_t nearest_hazard = 0;
  std::vector<Overlap> overlaps;  ///< every overlapping pair, in (piece, hazard) order
};

/// Places every lander piece at `pose` (R(theta) p + t) and tests it against every hazard with
/// the separating-axis theorem and exact signed distances. `tol` defaults to
/// scenario.tolerance().
VerifyReport verify(const Scenario& scenario, const Pose2& pose, double tol = -1.0);

}  // namespace landsite
