#pragma once
/// \file request.hpp
/// The JSON bodies of the server's requests (FORMATS.md "Server API"), read strictly: an
/// unknown field, a wrong type or a number that is not finite is an error naming the field.

#include <string_view>

#include "landsite/expected.hpp"
#include "landsite/geometry.hpp"
#include "landsite/solve.hpp"

namespace landsite::server {

/// POST /api/solve: where to land and how.
struct SolveRequest {
  std::optional<Vec2> target;  ///< unset: the scenario's own target
  SolveSettings settings;
};

/// Reads `{"target": [x, y], "method": "...", <solve option>: value, ...}`: every solve option
/// by its command-line name without the dashes, its value parsed as the command line parses
/// it. `defaults` gives what a request leaves unset.
Expected<SolveRequest> parse_solve_request(std::string_view body, const SolveSettings& defaults);

/// POST /api/verify: `{"pose": [x, y, theta]}`.
Expected<Pose2> parse_verify_request(std::string_view body);

}  // namespace landsite::server
