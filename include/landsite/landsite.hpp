#pragma once
/// \file landsite.hpp
/// The whole public API of the landsite library in one include: geometry, scenarios, the
/// method and option tables, the Planner, verify, files and pictures. Nothing here includes a
/// third-party header (docs/design.md "Layers").

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"
#include "landsite/io.hpp"
#include "landsite/methods.hpp"
#include "landsite/options.hpp"
#include "landsite/render.hpp"
#include "landsite/result.hpp"
#include "landsite/scenario.hpp"
#include "landsite/settings.hpp"
#include "landsite/solve.hpp"
#include "landsite/verify.hpp"
