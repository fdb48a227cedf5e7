#pragma once
// Where a picture puts things: the part of the surface frame S that is shown, the pixel scale
// and the bands for the title and the scale bar. Shared by the renderer and its tests, so that
// a test can find the pixel of a point of S.

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"
#include "landsite/render.hpp"
#include "landsite/scenario.hpp"

namespace landsite {

/// The geometry of one picture. Pixels: x to the right, y down (Cairo); S: y up.
struct PictureLayout {
  int width_px = 0;      ///< whole picture
  int height_px = 0;     ///< whole picture
  Box2 view;             ///< the rectangle of S shown in the plot
  double scale = 1.0;    ///< pixels per scenario unit, equal in x and y
  Vec2 plot_origin_px;   ///< pixel of the plot's top-left corner (view.min.x, view.max.y)
  Vec2 plot_size_px;     ///< plot width and height in pixels
  double font_px = 12;   ///< text size
  double margin_px = 8;  ///< blank border

  /// The pixel of a point of S (y axis up in S, down in the picture).
  [[nodiscard]] Vec2 to_pixel(Vec2 p_surface) const noexcept {
    return {plot_origin_px.x + (p_surface.x - view.min.x) * scale,
            plot_origin_px.y + (view.max.y - p_surface.y) * scale};
  }
};

/// The largest plot height, as a multiple of the picture width: a very tall region is drawn
/// narrower rather than as a picture of unbounded size.
inline constexpr double kMaxPlotAspect = 4.0;

/// Checks the options (kUsage: width outside [16, 16384] px, a negative or non-finite circle
/// radius, a non-finite pose or target) and lays the picture out: the view is the region grown
/// to hold every drawn footprint, circle and the target, plus a 2% border.
Expected<PictureLayout> picture_layout(const Scenario& scenario, const RenderOptions& options);

}  // namespace landsite
