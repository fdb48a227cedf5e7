#include "exact/exact_solver.hpp"

#include <algorithm>
#include <cmath>

#include "core/result.hpp"

namespace landsite {
namespace {

// Below this half-width (radians) an interval is not split further: its erosion
// r_h 2 sin(w / 2) is then ~1e-10 r_h, under the 1e-9 D_sr that the bound already gives away
// to verify's tolerance, so splitting cannot tighten the bound any more.
constexpr double kMinHalfWidth = 1e-10;

// The bound about the contact centre (kind 3) is taken only on intervals at most this wide each
// side (radians, about 1.7 degrees): it wins where the bound about F loses r_h w to first order
// at two contacts of a near-optimal interval, and on wider intervals it rarely discards one or
// changes the order of the search. With the paper lander (period pi / 2, 16 root intervals
// halved) half-widths are pi / 2^k, and this takes 0.0245 and below. Every half-width gives
// valid bounds; on 200 paper-map targets taking it everywhere cost 7% more instructions (plain
// and robust), 0.05 cost 1-2% more and 0.01 3% more (docs/certificate.md section 3).
constexpr double kNarrowHalfWidth = 0.03;

// Min-heap on the lower bound; ties open the wider interval first.
template <class N>
bool heap_after(const N& a, const N& b) {
  if (a.lower != b.lower) return a.lower > b.lower;
  return a.half_width < b.half_width;
}

}  // namespace

ExactSolver::ExactSolver(const SolverInputs& in)
    : scenario_(in.scenario),
      index_(in.index),
      heading_(in.scenario, in.index),
      // Vertices that match within 1e-12 D_sr are the same up to the rounding of their
      // coordinates; anything looser is not a symmetry worth trusting.
      symmetry_(rotational_symmetry(in.scenario.lander, 1e-3 * in.scenario.tolerance())) {
  const Scenario& scenario = scenario_;
  heading_.set_bound_slack(symmetry_.order * symmetry_.mismatch);
  // About the lander's size: most targets on a hazardous map have a safe pose that close, and
  // the obstacles that can reach it are few. (The W-norm stretches lengths by up to sqrt(q).)
  const double w_max = std::sqrt(std::max(scenario.weights.x, scenario.weights.y));
  first_reach_ = std::max(scenario.lander_radius(), 1e-3 * scenario.d_sr()) * w_max;
  heap_.reserve(256);
  near_.reserve(64);
  placed_.resize(scenario.lander.size());
  placed_normals_.resize(scenario.lander.size());
  for (std::size_t h = 0; h < scenario.lander.size(); ++h) {
    placed_[h].resize(scenario.lander[h].size());
    placed_normals_[h].resize(scenario.lander[h].size());
  }
  if (in.growth != nullptr) heading_.set_hazard_growth(in.growth->base, in.growth->shape);
}

bool ExactSolver::locally_safe(const Pose2& pose) {
  const double tol = scenario_.tolerance();
  if (!scenario_.region.contains(pose.t, tol)) return false;
  const double r = scenario_.lander_radius();
  const Box2 reach{{pose.t.x - r, pose.t.y - r}, {pose.t.x + r, pose.t.y + r}};
  index_.query(reach, near_);
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  for (std::size_t h = 0; h < scenario_.lander.size(); ++h) {
    const ConvexPolygon& piece = scenario_.lander[h];
    Box2 box;
    for (std::size_t i = 0; i < piece.size(); ++i) {
      placed_[h][i] = rotate(piece.vertices()[i], c, s) + pose.t;
      placed_normals_[h][i] = rotate(piece.normals()[i], c, s);
      box.expand(placed_[h][i]);
    }
    for (std::uint32_t k : near_) {
      const ConvexPolygon& hazard = scenario_.hazards[k];
      if (!box.intersects(hazard.bbox())) continue;
      // SAT with both polygons' normals, as verify: an overlap deeper than tol on every axis.
      const double sep =
          std::max(max_separation_along(placed_[h], placed_normals_[h], hazard.vertices()),
                   max_separation_along(hazard.vertices(), hazard.normals(), placed_[h]));
      if (sep < -tol) return false;
    }
  }
  return true;
}

void ExactSolver::improve(const std::optional<FreePoint>& found, double theta_m, Outcome& out) {
  if (!found || !(found->distance < out.best.offset)) return;
  const Pose2 pose{found->p, theta_m};
  if (full_verify_) {
    if (!accept_if_verified(out.best, scenario_, pose)) ++out.rejected;
    return;
  }
  if (!locally_safe(pose)) {
    ++out.rejected;  // the per-heading solver and the safety check disagree: never expected
    return;
  }
  out.best.pose = Pose2{pose.t, wrap_angle(pose.theta)};
  out.best.offset = found->distance;
}

bool ExactSolver::leave_open(double lower) noexcept {
  stopped_min_ = std::min(stopped_min_, lower);
  return false;
}

bool ExactSolver::evaluate(const Node& node, double parent_lower, Vec2 target, Outcome& out) {
  out.depth = std::max(out.depth, node.depth);
  // An interval whose bound reaches `cut` cannot hold a pose better than the incumbent by more
  // than the tolerance: it is discarded, and its bound kept for the certificate.
  const auto cut = [&] { return out.best.offset - tol_abs_; };
  const auto discard = [&](double lower) {
    pruned_min_ = std::min(pruned_min_, lower);
    return true;
  };
  if (parent_lower >= cut()) return discard(parent_lower);
  ++out.nodes;
  // Search within twice the bound known so far (at least the first reach); once that covers
  // the region, "nothing found" proves the interval empty.
  const double reach = std::max(2.0 * parent_lower, first_reach_);
  const bool covers = reach >= cover_;
  const double limit = covers ? cover_ : reach;
  // Both bounds from the same obstacles, built once for points closer than the limit.
  PreparedHeading prepared =
      heading_.prepare(node.theta_m, target, std::min(out.best.offset, limit));
  if (heading_.stopped()) return leave_open(parent_lower);
  const double bound_limit = std::max(0.0, std::min(cut(), limit));
  // A relaxed bound as a lower bound with its flag: none below the limit makes the limit itself
  // a bound (infinite once the limit covers the region).
  bool truncated = false;
  const auto as_lower = [&](const std::optional<FreePoint>& found, bool& cut_short) {
    cut_short = false;
    if (found) return found->distance;
    if (covers && bound_limit == limit) return kInf;
    cut_short = bound_limit < cut();
    return bound_limit;
  };
  const auto b = prepared.bound(node.half_width, bound_limit);
  if (heading_.stopped()) return leave_open(parent_lower);
  // The parent's bound holds for the child as well.
  double lower = std::max(as_lower(b, truncated), parent_lower);
  if (lower >= cut()) return discard(lower);
  const auto found = prepared.solve(std::min(out.best.offset, limit));
  if (heading_.stopped()) return leave_open(lower);
  improve(found, node.theta_m, out);
  if (lower >= cut()) return discard(lower);
  // Turning about the crossing of the contact normals at the relaxed optimum makes both
  // contacts second order in the half-width (docs/certificate.md section 3, "Kind 3"); the
  // larger of two valid bounds is valid. Only narrow intervals take it (kNarrowHalfWidth).
  if (b && b->distance > 0.0 && node.half_width <= kNarrowHalfWidth) {
    if (const auto centre = prepared.contact_centre(b->p)) {
      bool cut_short = false;
      const auto bound_about = prepared.bound_about(*centre, node.half_width, bound_limit);
      if (heading_.stopped()) return leave_open(lower);
      const double about = as_lower(bound_about, cut_short);
      if (about > lower) {
        lower = about;
        truncated = cut_short;
      }
      if (lower >= cut()) return discard(lower);
    }
  }
  heap_.push_back(Node{lower, node.theta_m, node.half_width, node.depth, truncated});
  std::push_heap(heap_.begin(), heap_.end(), heap_after<Node>);
  return true;
}

void ExactSolver::branch_and_bound(Vec2 target, const Deadline& deadline, Outcome& out) {
  out.best.target = target;
  out.best.offset = kInf;
  heap_.clear();
  pruned_min_ = kInf;
  stopped_min_ = kInf;
  // The W-distance from the target to the farthest corner of the region that the bound admits
  // (verify's tolerance around the region), with room for rounding.
  const Box2 r = scenario_.region.inflated(scenario_.tolerance());
  double far = 0.0;
  for (Vec2 corner : {r.min, r.max, Vec2{r.min.x, r.max.y}, Vec2{r.max.x, r.min.y}}) {
    far = std::max(far, weighted_offset(scenario_.weights, corner, target));
  }
  cover_ = far * (1.0 + 1e-9) + scenario_.tolerance();
  double unresolved_min = kInf;
  // Root: one period of headings in equal intervals.
  const int m = symmetry_.order;
  const int roots = std::max(2, (kRootIntervals + m - 1) / m);
  const double w0 = kPi / (m * roots);
  int evaluated = 0;
  // An expired deadline: no interval at all (the bound is the trivial 0).
  out.timed_out = deadline.passed();
  for (; evaluated < roots && !out.timed_out; ++evaluated) {
    const Node root{0.0, -kPi / m + (2 * evaluated + 1) * w0, w0, 0, false};
    out.timed_out = !evaluate(root, 0.0, target, out) || deadline.passed();
  }
  // Root intervals that the time limit left unsearched have only the trivial bound 0.
  if (evaluated < roots) unresolved_min = 0.0;
  while (!heap_.empty() && !out.timed_out) {
    std::pop_heap(heap_.begin(), heap_.end(), heap_after<Node>);
    const Node n = heap_.back();
    heap_.pop_back();
    if (n.lower >= out.best.offset - tol_abs_) {
      // The lowest open bound is within the tolerance of the incumbent: certified.
      pruned_min_ = std::min(pruned_min_, n.lower);
      for (const Node& rest : heap_) pruned_min_ = std::min(pruned_min_, rest.lower);
      heap_.clear();
      break;
    }
    if (n.truncated) {
      // The bound stopped at the search reach: the same interval again, twice as far.
      out.timed_out =
          !evaluate(Node{0.0, n.theta_m, n.half_width, n.depth, false}, n.lower, target, out);
    } else if (n.half_width <= kMinHalfWidth) {
      unresolved_min = std::min(unresolved_min, n.lower);
      out.unresolved = true;
    } else {
      const double w = 0.5 * n.half_width;
      for (const double theta : {n.theta_m - w, n.theta_m + w}) {
        // A half that the deadline left unsearched keeps its parent's bound.
        if (out.timed_out) {
          leave_open(n.lower);
          continue;
        }
        out.timed_out = !evaluate(Node{0.0, theta, w, n.depth + 1, false}, n.lower, target, out);
      }
    }
    out.timed_out = out.timed_out || deadline.passed();
  }
  double bound = std::min({out.best.offset, pruned_min_, unresolved_min, stopped_min_});
  for (const Node& open : heap_) bound = std::min(bound, open.lower);
  out.bound = bound;
}

void ExactSolver::search(Vec2 target, const Deadline& deadline, Outcome& out) {
  full_verify_ = false;
  branch_and_bound(target, deadline, out);
  if (!out.best.pose) return;
  SolveResult checked;
  checked.target = target;
  const auto verify_start = Clock::now();
  const bool verified = accept_if_verified(checked, scenario_, *out.best.pose);
  verify_cost_ = updated_reserve(verify_cost_, Clock::now() - verify_start);
  if (verified) {
    out.best = std::move(checked);
    return;
  }
  const std::int64_t rejected = out.rejected + 1;
  const std::int64_t nodes = out.nodes;
  out = Outcome{};
  full_verify_ = true;
  branch_and_bound(target, deadline, out);
  full_verify_ = false;
  out.rejected += rejected;
  out.nodes += nodes;
}

SolveResult ExactSolver::solve_target(Vec2 target, const SolveSettings& settings,
                                      const SolveContext& ctx) {
  const auto start = Clock::now();
  tol_abs_ = settings.tolerance_or_default() * scenario_.d_sr();
  keep_outs_.clear();
  for (const KeepOut& ko : ctx.keep_outs) keep_outs_.push_back(ko.polygon);
  heading_.set_keep_outs(keep_outs_);
  // The search ends early by the final verify's time, which then still ends by the deadline.
  const Deadline deadline = ctx.deadline.earlier_by(verify_cost_);
  heading_.set_deadline(deadline);

  Outcome primary;
  search(target, deadline, primary);
  heading_.set_keep_outs({});
  SolveResult result = std::move(primary.best);
  result.method = Method::kExact;
  result.target = target;
  result.bound = primary.bound;
  result.time_limit_reached = primary.timed_out;
  // A complete search discarded every interval with a bound within the tolerance of the
  // incumbent (or infinite): that is the certificate.
  const bool complete = !primary.timed_out && !primary.unresolved;
  if (result.pose) {
    result.status = complete ? Status::kOptimal : Status::kFeasible;
  } else {
    // Every interval closed with an infinite bound: no safe pose at any heading.
    result.status = complete && primary.bound == kInf ? Status::kInfeasible : Status::kNoSolution;
  }
  result.set_counter("nodes", static_cast<double>(primary.nodes));
  result.set_counter("depth", primary.depth);
  if (primary.rejected > 0) result.set_counter("rejected", static_cast<double>(primary.rejected));
  result.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return result;
}

}  // namespace landsite
