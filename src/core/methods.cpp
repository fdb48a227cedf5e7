// Lookups in the method table (landsite/methods.hpp).

#include "landsite/methods.hpp"

namespace landsite {

std::optional<Method> parse_method(std::string_view name) noexcept {
  for (const MethodInfo& m : kMethods) {
    if (m.name == name) return m.id;
  }
  return std::nullopt;
}

std::string method_names(std::string_view separator) {
  std::string out;
  for (const MethodInfo& m : kMethods) {
    if (!out.empty()) out += separator;
    out += m.name;
  }
  return out;
}

}  // namespace landsite
