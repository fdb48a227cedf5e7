// Methods "fine" and "coarse" (miqp_solver.hpp): the MIQP over the reference angles, then
// verify, repair and report.

#include "miqp/miqp_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/result.hpp"
#include "landsite/verify.hpp"

namespace landsite {
namespace {

using Clock = std::chrono::steady_clock;

Box2 intersect(const Box2& a, const Box2& b) noexcept {
  return {{std::max(a.min.x, b.min.x), std::max(a.min.y, b.min.y)},
          {std::min(a.max.x, b.max.x), std::min(a.max.y, b.max.y)}};
}

bool is_empty(const Box2& b) noexcept { return b.min.x > b.max.x || b.min.y > b.max.y; }

// Past the deadline the candidates found are still verified (the cheapest one always), but
// only for half the allowance of a limit, max(5 %, 0.1 ms): a verify on a map of thousands of
// hazards costs tens of microseconds, and ten candidates whose linearisation left an overlap
// overran a 1 ms limit by 0.65 ms (docs/miqp.md "Time limit").
Clock::time_point verification_deadline(Clock::time_point start, Clock::time_point deadline) {
  if (deadline == Clock::time_point::max() || deadline <= start) return deadline;
  const auto grace =
      std::max<Clock::duration>((deadline - start) / 20, std::chrono::microseconds(100));
  return deadline + grace;
}

}  // namespace

MiqpSolver::MiqpSolver(const SolverInputs& in)
    : scenario_(in.scenario),
      index_(in.index),
      geometry_(preprocess(in.scenario)),
      heading_(in.scenario, in.index) {
  all_hazards_.resize(scenario_.hazards.size());
  for (std::uint32_t k = 0; k < all_hazards_.size(); ++k) all_hazards_[k] = k;
  near_.reserve(scenario_.hazards.size());
}

int MiqpSolver::reference_count(const MiqpSettings& settings) noexcept {
  if (settings.reference_angle_deg) return 1;
  return std::max(settings.reference_angles, 1);
}

double MiqpSolver::reference_angle(const MiqpSettings& settings, int j) noexcept {
  if (settings.reference_angle_deg) return *settings.reference_angle_deg * kPi / 180.0;
  const int n = reference_count(settings);
  return 2.0 * kPi * j / n;
}

FormulationOptions MiqpSolver::formulation_options(Vec2 target, const SolveSettings& settings,
                                                   double theta_ref_rad,
                                                   const Box2& position_box) const {
  const MiqpSettings m = settings.miqp_or_default();
  FormulationOptions o;
  o.search_set = settings.method == Method::kCoarse ? SearchSet::kCoarse : SearchSet::kFine;
  o.complete_axes = m.complete_axes;
  o.vertex_form = m.vertex_form;
  // Sec. IV: D_i = D_sr = the region's longest side, unless overridden.
  o.big_m = m.big_m.value_or(scenario_.d_sr());
  o.upper_bound = m.upper_bound.value_or(scenario_.d_sr());
  o.tau = m.tau;
  o.theta_ref_rad = theta_ref_rad;
  // Eq. 10b, which the paper leaves open: half the reference step, so that the attitude
  // ranges of the N reference angles cover every heading once (docs/miqp.md).
  o.theta_half_range_rad = m.attitude_half_range_rad.value_or(kPi / reference_count(m));
  o.position_box = position_box;
  o.target = target;
  o.weights = scenario_.weights;
  return o;
}

void MiqpSolver::build(Vec2 target, const SolveSettings& settings, double theta_ref_rad,
                       std::span<const std::uint32_t> hazards, MiqpInstance& out) const {
  build_instance(geometry_, formulation_options(target, settings, theta_ref_rad, scenario_.region),
                 hazards, out);
}

std::vector<std::uint32_t> MiqpSolver::hazards_within_reach() const {
  std::vector<std::uint32_t> out;
  index_.query(scenario_.region.inflated(scenario_.lander_radius()), out);
  return out;
}

BnbSettings MiqpSolver::bnb_settings(const MiqpSettings& settings) const {
  BnbSettings b;
  b.iteration_factor = settings.iteration_factor;
  b.zeta = settings.zeta;
  // Node QP tolerances: 1e-11 D_sr is ~10^5 ulps of the map's size yet 100 times below
  // verify's tolerance (1e-9 D_sr), so no node QP decision hides a real overlap; the second
  // term keeps it above rounding when the map lies far from the origin.
  const Box2& r = scenario_.region;
  const double reach =
      std::max({std::abs(r.min.x), std::abs(r.min.y), std::abs(r.max.x), std::abs(r.max.y)});
  b.tol = 1e-11 * scenario_.d_sr() + 1e-14 * reach;
  b.tol_theta = 1e-11;  // radians: a lander of size D_sr turns by 1e-11 D_sr
  return b;
}

void MiqpSolver::solve_angles(Vec2 target, const SolveSettings& settings, const Box2& box,
                              std::span<const std::uint32_t> hazards, const BnbSettings& bnb,
                              Totals& totals) {
  candidates_.clear();
  const MiqpSettings m = settings.miqp_or_default();
  const int n = reference_count(m);
  const KeepOutPairs keep_outs{keep_out_index_.empty() ? nullptr : &keep_out_geometry_,
                               keep_out_index_};
  for (int j = 0; j < n; ++j) {
    if (j > 0 && Clock::now() > bnb.deadline) break;
    const double theta_ref = reference_angle(m, j);
    FormulationOptions options = formulation_options(target, settings, theta_ref, box);
    options.deadline = bnb.deadline;
    // The time limit: the instance (O(pairs)) can outlast a short limit on a large map, and so
    // can the branch and bound's set-up, which an expired deadline skips.
    if (!build_instance(geometry_, options, hazards, instance_, keep_outs) ||
        Clock::now() > bnb.deadline) {
      break;
    }
    const BnbResult r = bnb_.run(instance_, bnb);
    totals.nodes += r.nodes;
    totals.qp_solves += r.qp_solves;
    totals.qp_limits += r.qp_limits;
    totals.depth = r.depth;
    if (r.found) candidates_.push_back({r.cost, r.z, theta_ref, j});
  }
}

bool MiqpSolver::repair_reference_headings(Vec2 target, const MiqpSettings& settings,
                                           Clock::time_point deadline, SolveResult& result) {
  double best_offset = kInf;
  for (int j = 0; j < reference_count(settings); ++j) {
    if (Clock::now() > deadline) break;
    const double heading = wrap_angle(reference_angle(settings, j));
    const auto fixed = heading_.solve(heading, target, best_offset);
    if (fixed && accept_if_verified(result, scenario_, Pose2{fixed->p, heading})) {
      best_offset = result.offset;
    }
  }
  return result.pose.has_value();
}

SolveResult MiqpSolver::solve_target(Vec2 target, const SolveSettings& settings,
                                     const SolveContext& ctx) {
  const auto start = Clock::now();
  SolveResult result;
  result.method = settings.method;
  result.target = target;
  if (settings.method != Method::kFine && settings.method != Method::kCoarse) {
    result.status = Status::kNoSolution;
    return result;
  }
  const MiqpSettings m = settings.miqp_or_default();
  candidates_.reserve(static_cast<std::size_t>(reference_count(m)));
  BnbSettings bnb = bnb_settings(m);
  bnb.deadline = ctx.deadline.at();
  keep_out_polygons_.clear();
  keep_out_index_.clear();
  for (const KeepOut& ko : ctx.keep_outs) {
    // An octagon circumscribing the keep-out disc, not the 64-gon: each side is one more
    // branch of the keep-out's level, and with 64 of them the depth-first search spends its
    // budget before it leaves the first keep-out (docs/FORMATS.md "Alternatives").
    keep_out_index_.push_back(static_cast<std::uint32_t>(keep_out_polygons_.size()));
    keep_out_polygons_.push_back(circumscribed_polygon(ko.centre, ko.radius, kKeepOutSides));
  }
  if (!keep_out_polygons_.empty()) keep_out_geometry_ = keep_out_geometry(keep_out_polygons_);
  heading_.set_keep_outs(keep_out_polygons_);

  Totals totals;
  if (!m.prune) {
    // The faithful mode: every (piece, hazard) pair, F anywhere in the region.
    solve_angles(target, settings, scenario_.region, all_hazards_, bnb, totals);
    // Keep-outs (ranked alternatives) exclude the neighbourhood of the target, where Alg. 3's
    // depth-first order looks first: when its budget ends there without a leaf, the same
    // search is repeated with ten and a hundred times the budget, while time remains.
    for (int retry = 0;
         retry < 2 && candidates_.empty() && !ctx.keep_outs.empty() && !ctx.deadline.passed();
         ++retry) {
      bnb.iteration_factor *= 10.0;
      solve_angles(target, settings, scenario_.region, all_hazards_, bnb, totals);
    }
  } else {
    // Beyond the paper (--prune): solve over the box of weighted half-width R about L with only
    // the hazards that can touch the lander for F in that box. A pose outside the box is
    // farther than R, so once the best offset found is <= R no pose outside could win. R starts
    // at twice the lander's radius and doubles until that holds or the box covers the region.
    const double lander_r = scenario_.lander_radius();
    const Vec2 q = scenario_.weights;
    double reach = 2.0 * lander_r * std::sqrt(std::max(q.x, q.y));
    for (;;) {
      const Box2 around{{target.x - reach / std::sqrt(q.x), target.y - reach / std::sqrt(q.y)},
                        {target.x + reach / std::sqrt(q.x), target.y + reach / std::sqrt(q.y)}};
      const Box2 box = intersect(scenario_.region, around);
      const bool covers =
          box.min.x <= scenario_.region.min.x && box.min.y <= scenario_.region.min.y &&
          box.max.x >= scenario_.region.max.x && box.max.y >= scenario_.region.max.y;
      if (!is_empty(box)) {
        index_.query(box.inflated(lander_r), near_);
        solve_angles(target, settings, box, near_, bnb, totals);
        double best = kInf;
        for (const Candidate& c : candidates_) best = std::min(best, std::sqrt(2.0 * c.cost));
        if (best <= reach) break;
      }
      if (covers || Clock::now() > bnb.deadline) break;
      reach *= 2.0;
    }
  }

  // The lowest cost wins (Sec. II.C); verify it, repair it if needed, and try the next
  // cheapest while it could still be closer than what we hold.
  std::sort(candidates_.begin(), candidates_.end(), [](const Candidate& a, const Candidate& b) {
    return a.cost != b.cost ? a.cost < b.cost : a.order < b.order;
  });
  double best_offset = kInf;
  const Candidate* chosen = nullptr;
  bool repaired = false;
  double linearised_clearance = 0.0;
  const Clock::time_point verify_until = verification_deadline(start, bnb.deadline);
  for (const Candidate& c : candidates_) {
    if (!(std::sqrt(2.0 * c.cost) < best_offset)) break;
    if (&c != &candidates_.front() && Clock::now() > verify_until) break;
    const double heading = wrap_angle(c.theta_ref - c.z.t);  // Eq. 6 / Eq. 15 sign
    const Pose2 pose{{c.z.x, c.z.y}, heading};
    // One exact check (accept_if_verified runs verify): a pose that passes it is the answer.
    if (accept_if_verified(result, scenario_, pose)) {
      best_offset = result.offset;
      chosen = &c;
      repaired = false;
      linearised_clearance = result.clearance;
      break;  // every later candidate costs at least as much
    }
    // Repair: the exact nearest safe F at this heading, if closer than what we hold; not once
    // the time limit has passed (a repair is an exact solve at one heading, which can take
    // longer than the whole limit: verifying the remaining candidates is cheap, repairing not).
    if (Clock::now() > bnb.deadline) continue;
    const auto fixed = heading_.solve(heading, target, best_offset);
    if (fixed && accept_if_verified(result, scenario_, Pose2{fixed->p, heading})) {
      best_offset = result.offset;
      chosen = &c;
      repaired = true;
      linearised_clearance = verify(scenario_, pose).clearance;  // what the repair fixed
    }
  }

  // A ranked alternative that the branch and bound could not reach: each reference heading is
  // repaired as a failed candidate is, by the exact nearest safe F at that heading outside the
  // keep-outs (docs/FORMATS.md "Alternatives"). Only for keep-out rounds: the method's own
  // answer (and the paper's failure rate) stays the branch and bound's.
  bool reached_by_repair = false;
  if (!result.pose && !ctx.keep_outs.empty()) {
    reached_by_repair = repair_reference_headings(target, m, bnb.deadline, result);
    repaired = reached_by_repair;
  }
  heading_.set_keep_outs({});
  result.status = result.pose ? Status::kFeasible : Status::kNoSolution;
  result.time_limit_reached = Clock::now() > bnb.deadline;
  if (chosen) {
    double deg = chosen->theta_ref * 180.0 / kPi;
    deg = std::fmod(deg, 360.0);
    if (deg < 0.0) deg += 360.0;
    result.set_counter("reference_angle", deg);
  }
  result.set_counter("nodes", static_cast<double>(totals.nodes));
  result.set_counter("qp_solves", static_cast<double>(totals.qp_solves));
  result.set_counter("depth", totals.depth);
  result.set_counter("repaired", repaired ? 1.0 : 0.0);
  if (reached_by_repair) result.set_counter("reference_repair", 1.0);
  if (chosen) result.set_counter("linearised_clearance", linearised_clearance);
  if (totals.qp_limits > 0) result.set_counter("qp_limits", static_cast<double>(totals.qp_limits));
  result.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return result;
}

MiqpExport export_instance(const Scenario& scenario, Vec2 target, const SolveSettings& settings,
                           double theta_ref_rad, bool all_hazards) {
  const HazardIndex index(scenario.hazards);
  const MiqpSolver solver(SolverInputs{scenario, index});
  // Hazards farther than the lander's radius from the region cannot touch it.
  const std::vector<std::uint32_t> near = solver.hazards_within_reach();
  const std::span<const std::uint32_t> hazards =
      all_hazards ? solver.all_hazards() : std::span<const std::uint32_t>(near);
  MiqpExport out;
  solver.build(target, settings, theta_ref_rad, hazards, out.instance);
  out.hazards = hazards.size();
  return out;
}

}  // namespace landsite
