#pragma once
/// \file landsite.hpp
/// The whole public API of the landsite library in one include: geometry and shapes, scenarios,
/// the method and option tables, the Planner, verify, landing errors, the front-end layer,
/// files, GIS layers, rasters and terrain, boulder-field generation, and pictures. Nothing here
/// includes a third-party header (docs/design.md "Layers").

#include "landsite/expected.hpp"
#include "landsite/frontend.hpp"
#include "landsite/generate.hpp"
#include "landsite/geometry.hpp"
#include "landsite/gis.hpp"
#include "landsite/io.hpp"
#include "landsite/methods.hpp"
#include "landsite/options.hpp"
#include "landsite/raster.hpp"
#include "landsite/render.hpp"
#include "landsite/result.hpp"
#include "landsite/robust.hpp"
#include "landsite/scenario.hpp"
#include "landsite/settings.hpp"
#include "landsite/shape.hpp"
#include "landsite/solve.hpp"
#include "landsite/terrain.hpp"
#include "landsite/touchdown_errors.hpp"
#include "landsite/verify.hpp"
