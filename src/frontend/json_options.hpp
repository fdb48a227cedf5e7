#pragma once
// Solve options given as JSON values (a server request's fields, a plan's option sets), parsed
// as the command line parses the option's text, so that every front end accepts the same values
// (docs/design.md "Front ends"; FORMATS.md "Server API", docs/campaigns.md). Defined in
// frontend.cpp, beside the text form: the one place an option key is looked up.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "landsite/expected.hpp"
#include "landsite/settings.hpp"

namespace landsite::frontend {

/// Applies option `key` with its JSON value (a number, a string, a boolean, or for a list
/// option such as `dispersion` an array of numbers) and returns the text it applied. Errors
/// name `item` (the caller's name for the value: `margin` in a request,
/// `option_sets[0].margin` in a plan): an unknown key (kUsage, "unknown option" and the list of
/// options), a value of the wrong JSON type (kInvalid), a bad value (kUsage, what was expected).
Expected<std::string> apply_json_option(SolveSettings& settings, std::string_view key,
                                        const nlohmann::json& value, const std::string& item);

}  // namespace landsite::frontend
