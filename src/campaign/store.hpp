#pragma once
// A campaign's output folder while it runs (docs/campaigns.md "The output folder"):
// campaign.json (the plan's hash and size), plan.json (a copy of the plan), chunks/ (one file
// per committed chunk, written atomically: a chunk is in the folder whole or not at all) and
// progress.json. The results (trials.csv, summary.json, figures, report.md) are added once every
// chunk is in.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "campaign/plan.hpp"
#include "landsite/expected.hpp"

namespace landsite::campaign {

class CampaignStore {
 public:
  /// Creates the folder (`resume` false: it must not exist or be empty; its parent must exist)
  /// or reopens it (`resume` true: it must hold a campaign of the same plan hash; temporary
  /// files that a killed run left in it and in chunks/ are removed). Fails
  /// (kUsage, item = the folder) on a folder of another plan or one that is not a campaign.
  static Expected<CampaignStore> open(const std::filesystem::path& dir, const Plan& plan,
                                      const std::string& plan_text, std::size_t chunk_count,
                                      bool resume);

  [[nodiscard]] const std::filesystem::path& dir() const noexcept { return dir_; }
  /// Whether chunk `id` has a file (whether its rows are the chunk's is check_chunk_rows').
  [[nodiscard]] bool has_chunk(std::size_t id) const;
  /// The file of chunk `id`.
  [[nodiscard]] std::filesystem::path chunk_path(std::size_t id) const;
  /// Commits a chunk atomically.
  [[nodiscard]] Expected<void> commit(std::size_t id, const std::string& text) const;
  /// The text of a committed chunk.
  [[nodiscard]] Expected<std::string> read_chunk(std::size_t id) const;
  /// Writes progress.json (atomically).
  [[nodiscard]] Expected<void> write_progress(const std::string& json) const;

 private:
  explicit CampaignStore(std::filesystem::path dir) : dir_(std::move(dir)) {}
  std::filesystem::path dir_;
};

}  // namespace landsite::campaign
