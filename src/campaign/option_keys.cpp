// A plan's option keys are the solve options of the option table (landsite/options.hpp): the
// command-line names without their dashes, with values parsed as the command line does.

#include "campaign/option_keys.hpp"

#include <string>

#include "landsite/options.hpp"

namespace landsite::campaign {

std::optional<Error> set_solve_option(SolveSettings& settings, std::string_view key,
                                      std::string_view text) {
  const OptionInfo* option = find_solve_option(key);
  if (option == nullptr) {
    std::string known;
    for (const OptionInfo& o : solve_options()) {
      known += (known.empty() ? "" : ", ") + std::string(o.name);
    }
    return Error{ErrorCode::kUsage, "", "unknown option (the options are: " + known + ")"};
  }
  if (auto err = option->set(settings, text)) {
    // The caller names the item; the detail says what was wrong with the value.
    return Error{ErrorCode::kUsage, "", err->detail};
  }
  return std::nullopt;
}

}  // namespace landsite::campaign
