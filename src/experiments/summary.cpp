#include "experiments/summary.hpp"

#include <algorithm>
#include <cmath>

namespace landsite::experiments {

double quantile_sorted(std::span<const double> sorted, double p) noexcept {
  if (sorted.empty()) return kNaN;
  const double h = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

Stats describe(std::span<const double> values) {
  Stats s;
  s.count = values.size();
  if (values.empty()) return s;
  double sum = 0.0;
  for (double v : values) sum += v;  // in the given (trial) order: the same bits every run
  s.mean = sum / static_cast<double>(values.size());
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  s.median = quantile_sorted(sorted, 0.5);
  s.p95 = quantile_sorted(sorted, 0.95);
  s.min = sorted.front();
  s.max = sorted.back();
  return s;
}

Interval proportion_interval(std::size_t k, std::size_t n, double z) {
  if (n == 0) return {};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = z / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  // At k = 0 (k = n) the low (high) end is exactly 0 (1), which rounding would miss; elsewhere
  // it must not take an end past 0 or 1.
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

Interval mean_interval(std::span<const double> values, double z) {
  if (values.size() < 2) return {};
  const double n = static_cast<double>(values.size());
  double sum = 0.0;
  for (double v : values) sum += v;
  const double mean = sum / n;
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  const double half = z * std::sqrt(squares / (n - 1.0)) / std::sqrt(n);
  return {mean - half, mean + half};
}

namespace {

MethodSummary summarize_method(const TrialGrid& grid, std::size_t k) {
  MethodSummary s;
  s.method = grid.methods[k];
  std::vector<double> offsets;
  std::vector<double> times;
  for (std::size_t i = 0; i < grid.targets.size(); ++i) {
    const SolveResult& r = grid.at(i, k);
    ++s.trials;
    times.push_back(r.time_ms);
    switch (r.status) {
      case Status::kOptimal:
        ++s.optimal;
        [[fallthrough]];
      case Status::kFeasible:
        ++s.with_pose;
        offsets.push_back(r.offset_pct);
        break;
      case Status::kInfeasible:
        ++s.infeasible;
        break;
      case Status::kNoSolution:
        ++s.no_solution;
        break;
    }
  }
  s.offset_pct = describe(offsets);
  s.time_ms = describe(times);
  return s;
}

PairedSummary summarize_pair(const TrialGrid& grid, std::size_t ka, std::size_t kb, double tie) {
  PairedSummary s;
  s.a = grid.methods[ka];
  s.b = grid.methods[kb];
  std::vector<double> diffs;
  std::vector<double> increases;
  for (std::size_t i = 0; i < grid.targets.size(); ++i) {
    const SolveResult& a = grid.at(i, ka);
    const SolveResult& b = grid.at(i, kb);
    const bool pa = has_pose(a.status);
    const bool pb = has_pose(b.status);
    if (pa && !pb) ++s.only_a;
    if (pb && !pa) ++s.only_b;
    if (!pa || !pb) continue;
    ++s.both;
    const double d = a.offset_pct - b.offset_pct;
    diffs.push_back(d);
    if (d < -tie) {
      ++s.a_closer;
    } else if (d > tie) {
      ++s.b_closer;
    } else {
      ++s.ties;
    }
    if (b.time_ms > 0.0) increases.push_back(100.0 * (a.time_ms / b.time_ms - 1.0));
  }
  s.offset_diff_pct = describe(diffs);
  s.time_increase_pct = describe(increases);
  return s;
}

GapSummary summarize_gap(const TrialGrid& grid, std::size_t k, std::size_t kx, double tie,
                         double d_sr_pct_per_unit) {
  GapSummary s;
  s.method = grid.methods[k];
  std::vector<double> gaps;
  for (std::size_t i = 0; i < grid.targets.size(); ++i) {
    const SolveResult& r = grid.at(i, k);
    const SolveResult& x = grid.at(i, kx);
    if (x.status == Status::kInfeasible) ++s.proven_none;
    if (has_pose(x.status) && !has_pose(r.status)) ++s.missed;
    if (x.status != Status::kOptimal) continue;
    ++s.certified;
    if (!has_pose(r.status)) continue;
    ++s.compared;
    const double gap = r.offset_pct - x.offset_pct;
    gaps.push_back(gap);
    if (std::abs(gap) <= tie) ++s.at_optimum;
    // The bound is proven: no safe pose is closer. A pose below it (beyond rounding at the
    // tie tolerance) means one of the two methods is wrong.
    if (std::isfinite(x.bound) && r.offset_pct < x.bound * d_sr_pct_per_unit - tie) {
      ++s.below_bound;
    }
  }
  s.gap_pct = describe(gaps);
  return s;
}

}  // namespace

Summary summarize(const TrialGrid& grid, double d_sr, double tie_tolerance_pct) {
  Summary s;
  s.tie_tolerance_pct = tie_tolerance_pct;
  const std::size_t m = grid.methods.size();
  for (std::size_t k = 0; k < m; ++k) s.methods.push_back(summarize_method(grid, k));
  const std::size_t kx = grid.index_of(Method::kExact);
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = a + 1; b < m; ++b) {
      if (a == kx || b == kx) continue;
      s.paired.push_back(summarize_pair(grid, a, b, tie_tolerance_pct));
    }
  }
  if (kx < m) {
    const double pct_per_unit = 100.0 / d_sr;  // exact's bound is in scenario units
    for (std::size_t k = 0; k < m; ++k) {
      if (k != kx) s.gaps.push_back(summarize_gap(grid, k, kx, tie_tolerance_pct, pct_per_unit));
    }
  }
  return s;
}

}  // namespace landsite::experiments
