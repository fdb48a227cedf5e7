#pragma once
// Reading a campaign's output in tests: the trials table without its timing
// column (time_ms), the only one allowed to differ between runs (docs/campaigns.md).

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace landsite::testing {

/// The comma-separated fields of a row (a trailing comma gives an empty last field).
inline std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

inline std::string without_timing(const std::string& csv) {
  std::string out;
  std::size_t time_column = 0;
  bool header = true;
  for (const std::string& line : lines_of(csv)) {
    const std::vector<std::string> fields = fields_of(line);
    if (header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i] == "time_ms") time_column = i;
      }
      header = false;
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i == time_column) continue;
      out += fields[i];
      out += i + 1 < fields.size() ? "," : "";
    }
    out += "\n";
  }
  return out;
}

}  // namespace landsite::testing
