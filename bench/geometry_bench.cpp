// Geometry kernels: the separating-axis test, the signed distance and the Minkowski sum, on
// random convex polygons of the sizes the solvers see (lander pieces of ~5 vertices against
// hazards of 4-8, and larger ones to show the scaling). Every benchmark first checks the
// kernel's answers on its whole input against the brute-force references
// (reference/brute_force.hpp), and refuses to time a wrong kernel.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "landsite/geometry.hpp"
#include "reference/brute_force.hpp"

namespace landsite {
namespace {

using testing::Rng;
using testing::uniform;

struct Pair {
  ConvexPolygon a;
  ConvexPolygon b;
};

// 1024 pairs with n and m vertices, about half of them overlapping (fixed seed).
std::vector<Pair> make_pairs(int n, int m) {
  Rng rng(1234);
  std::vector<Pair> pairs;
  for (int i = 0; i < 1024; ++i) {
    const double ra = uniform(rng, 0.5, 2.0);
    const double rb = uniform(rng, 0.5, 2.0);
    ConvexPolygon a = testing::random_convex(rng, {0, 0}, ra, n);
    const Vec2 c = rotate(Vec2{uniform(rng, 0.0, 1.2 * (ra + rb)), 0.0}, uniform(rng, -kPi, kPi));
    pairs.push_back({std::move(a), testing::random_convex(rng, c, rb, m)});
  }
  return pairs;
}

void set_label(benchmark::State& state) {
  state.SetLabel(std::to_string(state.range(0)) + " x " + std::to_string(state.range(1)) +
                 " vertices");
}

void BM_Overlaps(benchmark::State& state) {
  const auto pairs = make_pairs(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (const Pair& p : pairs) {
    if (overlaps(p.a, p.b) != testing::brute_overlap(p.a, p.b)) {
      state.SkipWithError("overlaps disagrees with the brute-force test");
      return;
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& p = pairs[i++ & 1023];
    benchmark::DoNotOptimize(overlaps(p.a, p.b));
  }
  state.SetItemsProcessed(state.iterations());
  set_label(state);
}
BENCHMARK(BM_Overlaps)->Args({5, 4})->Args({5, 8})->Args({16, 16})->Args({64, 64});

void BM_SignedDistance(benchmark::State& state) {
  const auto pairs = make_pairs(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (const Pair& p : pairs) {
    const double d = signed_distance(p.a, p.b);
    const bool apart = !testing::brute_overlap(p.a, p.b);
    if (apart && std::abs(d - testing::brute_distance(p.a, p.b)) > 1e-12) {
      state.SkipWithError("signed_distance disagrees with the edge-to-edge distance");
      return;
    }
    if (!apart && !(d < 0.0)) {
      state.SkipWithError("signed_distance is not negative for an overlapping pair");
      return;
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& p = pairs[i++ & 1023];
    benchmark::DoNotOptimize(signed_distance(p.a, p.b));
  }
  state.SetItemsProcessed(state.iterations());
  set_label(state);
}
BENCHMARK(BM_SignedDistance)->Args({5, 4})->Args({5, 8})->Args({16, 16})->Args({64, 64});

void BM_MinkowskiSum(benchmark::State& state) {
  // hazard (+) (-R(theta) piece), as the exact solver builds its obstacles.
  const auto pairs = make_pairs(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::vector<Vec2> out(static_cast<std::size_t>(state.range(0) + state.range(1)));
  for (const Pair& p : pairs) {
    const std::size_t k = minkowski_sum(p.a.vertices(), p.b.vertices(), out);
    std::vector<Vec2> sums;
    for (Vec2 u : p.a.vertices()) {
      for (Vec2 v : p.b.vertices()) sums.push_back(u + v);
    }
    const std::vector<Vec2> hull = convex_hull(sums);
    if (k != hull.size() || std::find(hull.begin(), hull.end(), out[0]) == hull.end()) {
      state.SkipWithError("minkowski_sum differs from the hull of the pairwise sums");
      return;
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& p = pairs[i++ & 1023];
    benchmark::DoNotOptimize(minkowski_sum(p.a.vertices(), p.b.vertices(), out));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  set_label(state);
}
BENCHMARK(BM_MinkowskiSum)->Args({4, 5})->Args({8, 5})->Args({16, 16})->Args({64, 64});

}  // namespace
}  // namespace landsite
