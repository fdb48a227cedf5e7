// Monte Carlo probability of a safe touchdown (docs/certificate.md "Probability of a safe
// touchdown"): each sampled touchdown is checked exactly, with the same separating-axis depth
// test and tolerance as verify, against the hazards that can reach it.

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/hazard_index.hpp"
#include "core/parallel.hpp"
#include "landsite/robust.hpp"
#include "robust/probability.hpp"

namespace landsite {
namespace {

// Samples whose position error stays within this many sigmas of the aim point are checked
// against one candidate list gathered once; the rare others query the index themselves.
constexpr double kCandidateSigmas = 8.0;

// One thread's checker: buffers sized once, so that a sample allocates nothing.
class TouchdownChecker {
 public:
  TouchdownChecker(const Scenario& scenario, const HazardIndex& index, const Pose2& aim,
                   double reach)
      : scenario_(scenario), index_(index), tol_(scenario.tolerance()) {
    std::size_t largest = 0;
    for (const ConvexPolygon& p : scenario.lander) largest = std::max(largest, p.size());
    verts_.resize(largest);
    normals_.resize(largest);
    far_.reserve(scenario.hazards.size());
    const double r = scenario.lander_radius();
    near_box_ = Box2{aim.t, aim.t}.inflated(reach);
    index_.query(near_box_.inflated(r), near_);
    radius_ = r;
  }

  bool safe(const Pose2& touchdown) {
    const Box2 reach = Box2{touchdown.t, touchdown.t}.inflated(radius_);
    const std::vector<std::uint32_t>* candidates = &near_;
    if (!near_box_.contains(touchdown.t)) {
      index_.query(reach, far_);
      candidates = &far_;
    }
    if (candidates->empty()) return true;
    const double c = std::cos(touchdown.theta);
    const double s = std::sin(touchdown.theta);
    for (const ConvexPolygon& piece : scenario_.lander) {
      const std::size_t n = piece.size();
      Box2 box;
      for (std::size_t i = 0; i < n; ++i) {
        verts_[i] = rotate(piece.vertices()[i], c, s) + touchdown.t;
        normals_[i] = rotate(piece.normals()[i], c, s);
        box.expand(verts_[i]);
      }
      const std::span<const Vec2> v(verts_.data(), n);
      const std::span<const Vec2> nv(normals_.data(), n);
      const Box2 shrunk = box.inflated(-tol_);
      for (const std::uint32_t k : *candidates) {
        const ConvexPolygon& h = scenario_.hazards[k];
        if (!shrunk.intersects(h.bbox())) continue;
        // verify's test: an overlap deeper than the tolerance along every axis of both.
        const double sep = std::max(max_separation_along(v, nv, h.vertices()),
                                    max_separation_along(h.vertices(), h.normals(), v));
        if (sep < -tol_) return false;
      }
    }
    return true;
  }

 private:
  const Scenario& scenario_;
  const HazardIndex& index_;
  double tol_;
  double radius_ = 0.0;
  Box2 near_box_;
  std::vector<std::uint32_t> near_;
  std::vector<std::uint32_t> far_;
  std::vector<Vec2> verts_;
  std::vector<Vec2> normals_;
};

std::uint64_t count_safe(const Scenario& scenario, const HazardIndex& index, const Pose2& pose,
                         const ErrorModel& model, std::uint64_t begin, std::uint64_t end,
                         std::uint64_t seed) {
  const double reach = kCandidateSigmas * std::max(model.sx, model.sy);
  TouchdownChecker checker(scenario, index, pose, reach);
  std::uint64_t safe = 0;
  for (std::uint64_t i = begin; i < end; ++i) {
    const Pose2 e = sample_error(model, seed, i);
    if (checker.safe({pose.t + e.t, pose.theta + e.theta})) ++safe;
  }
  return safe;
}

}  // namespace

Assessment assess(const Scenario& scenario, const Pose2& pose, const ErrorModel& model,
                  std::uint64_t samples, std::uint64_t seed, int threads) {
  const HazardIndex index(scenario.hazards);
  const std::uint64_t workers =
      std::clamp<std::uint64_t>(static_cast<std::uint64_t>(std::max(threads, 1)), 1,
                                std::max<std::uint64_t>(samples / 4096, 1));
  std::vector<std::uint64_t> safe(workers, 0);
  // Sample i is a pure function of (seed, i): the chunks only decide who draws it, so the
  // count is the same for every number of threads.
  parallel_for(workers, workers, [&](std::size_t /*worker*/, std::size_t chunk) {
    const std::uint64_t begin = samples * chunk / workers;
    const std::uint64_t end = samples * (chunk + 1) / workers;
    safe[chunk] = count_safe(scenario, index, pose, model, begin, end, seed);
  });
  std::uint64_t total = 0;
  for (const std::uint64_t s : safe) total += s;
  return wilson_interval(total, samples);
}

}  // namespace landsite
