#include "core/hazard_index.hpp"

#include <algorithm>
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <iterator>

namespace landsite {
namespace {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BgPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BgBox = bg::model::box<BgPoint>;
using Entry = std::pair<BgBox, std::uint32_t>;

BgBox to_bg(const Box2& b) { return BgBox(BgPoint(b.min.x, b.min.y), BgPoint(b.max.x, b.max.y)); }
}  // namespace

struct HazardIndex::Tree {
  // The R*-tree with 16 entries a node: bulk-loaded (packing) once, queried many times.
  bgi::rtree<Entry, bgi::rstar<16>> rtree;
};

HazardIndex::HazardIndex(std::span<const ConvexPolygon> hazards, Mode mode)
    : hazards_(hazards), mode_(mode), tree_(std::make_unique<Tree>()) {
  std::vector<Entry> entries;
  entries.reserve(hazards.size());
  for (std::size_t k = 0; k < hazards.size(); ++k) {
    entries.emplace_back(to_bg(hazards[k].bbox()), static_cast<std::uint32_t>(k));
  }
  tree_->rtree = decltype(tree_->rtree)(entries.begin(), entries.end());
}

HazardIndex::~HazardIndex() = default;
HazardIndex::HazardIndex(HazardIndex&&) noexcept = default;
HazardIndex& HazardIndex::operator=(HazardIndex&&) noexcept = default;

void HazardIndex::query(const Box2& box, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (mode_ == Mode::kScan) {
    for (std::size_t k = 0; k < hazards_.size(); ++k) {
      if (hazards_[k].bbox().intersects(box)) out.push_back(static_cast<std::uint32_t>(k));
    }
    return;
  }
  struct Sink {
    std::vector<std::uint32_t>* out;
    Sink& operator=(const Entry& e) {
      out->push_back(e.second);
      return *this;
    }
    Sink& operator*() { return *this; }
    Sink& operator++() { return *this; }
    Sink& operator++(int) { return *this; }
  };
  tree_->rtree.query(bgi::intersects(to_bg(box)), Sink{&out});
  // Ascending order makes results independent of the tree's layout (identical with and
  // without the index).
  std::sort(out.begin(), out.end());
}

}  // namespace landsite
