#pragma once
/// \file render.hpp
/// Pictures of a scenario and a landing (Cairo): region, hazards, target (red X), the lander
/// footprint at a pose (blue) and its enclosing circle (black), as in the paper's Figs. 7-8.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "landsite/expected.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

/// A footprint to draw.
struct DrawnPose {
  Pose2 pose;
  std::string label;        ///< legend text, may be empty
  bool show_circle = true;  ///< the enclosing circle about F
  unsigned rgb = 0x1f5fd6;  ///< fill colour of the footprint
};

struct RenderOptions {
  std::optional<Vec2> target;    ///< red X
  std::vector<DrawnPose> poses;  ///< drawn in order
  double circle_radius = 0.0;    ///< 0: the lander's enclosing radius
  std::string title;             ///< default: the scenario's name
  int width_px = 800;            ///< picture width; height follows the region's aspect
  /// Also draw the convex pieces that hazards and lander were decomposed into (docs/shapes.md);
  /// by default only the outlines as given.
  bool show_pieces = false;
};

/// Writes an SVG, PNG or PDF picture, chosen by the file's extension (.svg, .png, .pdf);
/// atomically (nothing is left behind on failure). Errors: kUsage for another extension or a bad
/// option (the item names the option), kIo when the file cannot be written; as for the other
/// files, the caller names the path.
Expected<void> render_to_file(const Scenario& scenario, const RenderOptions& options,
                              const std::filesystem::path& path);

}  // namespace landsite
