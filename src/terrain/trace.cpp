// The exact union of the hazard cells' squares as polygons with holes (docs/terrain.md
// "Vectorisation", step 1). Boundary edges between a hazard cell and a safe cell (or the map's
// edge) are directed with the hazard on their left, so outer rings run counter-clockwise and
// holes clockwise; each ring is followed edge by edge, and where two rings meet at a corner
// (two hazard cells touching diagonally) the walk turns left, which keeps the two cells in
// separate rings so that every ring is simple.

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "landsite/terrain.hpp"

namespace landsite {
namespace {

// The mask seen on a lattice with y upward: cell (i, j) is column i, and j counts rows in the
// direction of increasing map y, whichever way the raster's rows run.
class Lattice {
 public:
  explicit Lattice(const HazardMask& m) : m_(m), g_(m.geometry) {}
  [[nodiscard]] int width() const { return g_.width; }
  [[nodiscard]] int height() const { return g_.height; }
  [[nodiscard]] int row_of(int j) const { return g_.dy < 0 ? g_.height - 1 - j : j; }
  [[nodiscard]] bool hazard(int i, int j) const {
    return i >= 0 && j >= 0 && i < g_.width && j < g_.height &&
           m_.hazard[g_.index(i, row_of(j))] != 0;
  }
  [[nodiscard]] std::size_t cell(int i, int j) const { return g_.index(i, row_of(j)); }
  /// Map coordinates of lattice corner (i, j).
  [[nodiscard]] Vec2 corner(int i, int j) const {
    const double bottom = g_.dy < 0 ? g_.y0 + g_.height * g_.dy : g_.y0;
    return {g_.x0 + i * g_.dx, bottom + j * std::abs(g_.dy)};
  }

 private:
  const HazardMask& m_;
  const GridGeometry& g_;
};

// Directions in counter-clockwise order: +x, +y, -x, -y.
constexpr std::array<int, 4> kStepI{1, 0, -1, 0};
constexpr std::array<int, 4> kStepJ{0, 1, 0, -1};

// Whether the boundary edge leaving corner (i, j) in direction d exists: the cell on its left
// is a hazard and the cell on its right is not.
bool edge_leaves(const Lattice& l, int i, int j, int d) {
  switch (d) {
    case 0:
      return l.hazard(i, j) && !l.hazard(i, j - 1);
    case 1:
      return l.hazard(i - 1, j) && !l.hazard(i, j);
    case 2:
      return l.hazard(i - 1, j - 1) && !l.hazard(i - 1, j);
    default:
      return l.hazard(i, j - 1) && !l.hazard(i - 1, j - 1);
  }
}

// 4-connected groups of hazard cells, labelled 0, 1, ... in order of their lowest-leftmost
// cell; -1 for safe cells.
std::vector<std::int32_t> label_groups(const Lattice& l, std::int32_t& count) {
  const std::size_t cells = static_cast<std::size_t>(l.width()) * l.height();
  std::vector<std::int32_t> label(cells, -1);
  std::vector<std::pair<int, int>> stack;
  count = 0;
  for (int j = 0; j < l.height(); ++j) {
    for (int i = 0; i < l.width(); ++i) {
      if (!l.hazard(i, j) || label[l.cell(i, j)] >= 0) continue;
      label[l.cell(i, j)] = count;
      stack.push_back({i, j});
      while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        for (int d = 0; d < 4; ++d) {
          const int na = a + kStepI[d], nb = b + kStepJ[d];
          if (l.hazard(na, nb) && label[l.cell(na, nb)] < 0) {
            label[l.cell(na, nb)] = count;
            stack.push_back({na, nb});
          }
        }
      }
      ++count;
    }
  }
  return label;
}

double ring_area(const std::vector<Vec2>& ring) { return 0.5 * signed_area2(ring); }

// A closed walk that passes a corner twice (a safe region or a hazard bay pinched at a corner
// where two hazard cells touch diagonally) cut into simple loops at its repeated corners, so
// that every ring is simple as the OGC polygon model (and GEOS) requires: a pinched outer walk
// becomes the outer ring and holes touching it at a point, a pinched hole walk becomes holes
// touching each other at a point.
template <class Emit>
void split_at_repeated_corners(const std::vector<std::pair<int, int>>& walk, Emit&& emit) {
  std::unordered_map<std::uint64_t, std::size_t> position;
  std::vector<std::pair<int, int>> stack;
  const auto key = [](std::pair<int, int> v) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(v.first)) << 32) |
           static_cast<std::uint32_t>(v.second);
  };
  for (const auto& v : walk) {
    const auto it = position.find(key(v));
    if (it == position.end()) {
      position.emplace(key(v), stack.size());
      stack.push_back(v);
      continue;
    }
    // The loop from the earlier visit of v to here; v stays as the walk's current corner.
    std::vector<std::pair<int, int>> loop(stack.begin() + static_cast<std::ptrdiff_t>(it->second),
                                          stack.end());
    for (std::size_t k = it->second + 1; k < stack.size(); ++k) position.erase(key(stack[k]));
    stack.resize(it->second + 1);
    emit(loop);
  }
  emit(stack);
}

}  // namespace

double HazardPolygon::area() const noexcept {
  double a = std::abs(ring_area(outer));
  for (const auto& h : holes) a -= std::abs(ring_area(h));
  return a;
}

double total_area(const std::vector<HazardPolygon>& polygons) noexcept {
  double a = 0.0;
  for (const HazardPolygon& p : polygons) a += p.area();
  return a;
}

std::vector<HazardPolygon> trace_hazard_cells(const HazardMask& mask, const Progress& progress) {
  const Lattice l(mask);
  const int w = l.width();
  const int h = l.height();
  std::int32_t groups = 0;
  const std::vector<std::int32_t> label = label_groups(l, groups);
  std::vector<HazardPolygon> out(static_cast<std::size_t>(groups));

  // One bit per lattice edge: horizontal edge (i, j) runs from corner (i, j) to (i + 1, j),
  // vertical edge (i, j) from (i, j) to (i, j + 1). Every ring has a horizontal edge, so
  // scanning those finds every ring.
  std::vector<std::uint8_t> seen_h(static_cast<std::size_t>(w) * (h + 1), 0);
  std::vector<std::uint8_t> seen_v(static_cast<std::size_t>(w + 1) * h, 0);
  const auto mark = [&](int i, int j, int d) {
    if (d == 0) seen_h[static_cast<std::size_t>(j) * w + i] = 1;
    if (d == 2) seen_h[static_cast<std::size_t>(j) * w + (i - 1)] = 1;
    if (d == 1) seen_v[static_cast<std::size_t>(j) * (w + 1) + i] = 1;
    if (d == 3) seen_v[static_cast<std::size_t>(j - 1) * (w + 1) + i] = 1;
  };

  std::vector<std::pair<int, int>> walk;
  std::vector<Vec2> ring;
  for (int j = 0; j <= h; ++j) {
    for (int i = 0; i < w; ++i) {
      const bool above = l.hazard(i, j);
      if (above == l.hazard(i, j - 1) || seen_h[static_cast<std::size_t>(j) * w + i]) continue;
      // The ring through this edge, started with the hazard on its left.
      const int d0 = above ? 0 : 2;
      const int si = above ? i : i + 1;
      const std::int32_t group = above ? label[l.cell(i, j)] : label[l.cell(i, j - 1)];
      walk.clear();
      int ci = si, cj = j, d = d0;
      do {
        mark(ci, cj, d);
        ci += kStepI[d];
        cj += kStepJ[d];
        // Left turn first (keeps diagonal neighbours apart), then straight, then right.
        int next = -1;
        for (const int turn : {1, 0, 3}) {
          const int cand = (d + turn) % 4;
          if (edge_leaves(l, ci, cj, cand)) {
            next = cand;
            break;
          }
        }
        if (next != d) walk.push_back({ci, cj});
        d = next;
      } while (!(ci == si && cj == j && d == d0));
      HazardPolygon& p = out[static_cast<std::size_t>(group)];
      split_at_repeated_corners(walk, [&](const std::vector<std::pair<int, int>>& loop) {
        ring.clear();
        for (const auto& [a, b] : loop) ring.push_back(l.corner(a, b));
        if (ring_area(ring) > 0.0) {
          p.outer = ring;
        } else {
          p.holes.push_back(ring);
        }
      });
    }
    if (progress && (j % 64 == 63 || j == h)) progress(static_cast<double>(j + 1) / (h + 1));
  }
  return out;
}

}  // namespace landsite
