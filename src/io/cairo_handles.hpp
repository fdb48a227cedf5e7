#pragma once
// Owners of Cairo objects, so that every path out of a drawing function releases them. Internal
// to the targets that link Cairo (landsite_render and the experiments' figures).

#include <cairo.h>

#include <memory>

namespace landsite {

struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* s) const noexcept { cairo_surface_destroy(s); }
};
struct CairoContextDeleter {
  void operator()(cairo_t* cr) const noexcept { cairo_destroy(cr); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, CairoContextDeleter>;

}  // namespace landsite
