#include "campaign/store.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <system_error>

#include "landsite/io.hpp"

namespace landsite::campaign {
namespace {

namespace fs = std::filesystem;
constexpr const char* kCampaignFile = "campaign.json";

Unexpected usage(const fs::path& dir, const std::string& detail) {
  return make_error(ErrorCode::kUsage, dir.string(), detail);
}

// The temporary files of the atomic writes (io's TempFile: ".NAME.tmp-PID-..."), which a run
// killed between writing and renaming leaves behind; only this campaign's writes make them.
void remove_temporary_files(const fs::path& folder) {
  std::error_code ec;
  std::vector<fs::path> leftovers;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos &&
        e.is_regular_file(ec)) {
      leftovers.push_back(e.path());
    }
  }
  for (const fs::path& p : leftovers) fs::remove(p, ec);
}

}  // namespace

Expected<CampaignStore> CampaignStore::open(const fs::path& dir, const Plan& plan,
                                            const std::string& plan_text, std::size_t chunk_count,
                                            bool resume) {
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  if (resume) {
    if (!exists || !fs::is_regular_file(dir / kCampaignFile, ec)) {
      return usage(dir, "--resume: not a campaign folder (no campaign.json)");
    }
    auto text = read_file(dir / kCampaignFile);
    if (!text) return usage(dir, "--resume: " + text.error().message());
    const auto j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("plan_hash") ||
        !j["plan_hash"].is_string()) {
      return usage(dir, "--resume: campaign.json is damaged");
    }
    if (j["plan_hash"].get<std::string>() != plan.hash) {
      return usage(dir, fmt::format("--resume: the folder holds a campaign of another plan (hash "
                                    "{}, this plan {})",
                                    j["plan_hash"].get<std::string>(), plan.hash));
    }
    remove_temporary_files(dir);
    remove_temporary_files(dir / "chunks");
  } else {
    if (exists) {
      if (fs::is_regular_file(dir / kCampaignFile, ec)) {
        return usage(dir, "holds a campaign already: --resume continues it");
      }
      if (!fs::is_directory(dir, ec) || !fs::is_empty(dir, ec)) {
        return usage(dir, "exists and is not an empty folder");
      }
    } else {
      const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
      if (!fs::is_directory(parent, ec)) return usage(dir, "its parent folder does not exist");
      if (!fs::create_directory(dir, ec)) return usage(dir, "cannot be created: " + ec.message());
    }
    if (auto err = write_file_atomically(dir / "plan.json", plan_text); !err)
      return Unexpected{err.error()};
    const nlohmann::ordered_json j{{"format", 1},
                                   {"plan_hash", plan.hash},
                                   {"plan_name", plan.name},
                                   {"targets_per_map", plan.targets_per_map},
                                   {"chunk_targets", plan.chunk_targets},
                                   {"chunks", chunk_count}};
    // campaign.json last: a folder without it is not a campaign yet, and may be started again.
    fs::create_directory(dir / "chunks", ec);
    if (ec) return usage(dir, "cannot create chunks/: " + ec.message());
    if (auto err = write_file_atomically(dir / kCampaignFile, j.dump(2) + "\n"); !err) {
      return Unexpected{err.error()};
    }
  }
  fs::create_directory(dir / "chunks", ec);
  return CampaignStore(dir);
}

fs::path CampaignStore::chunk_path(std::size_t id) const {
  return dir_ / "chunks" / fmt::format("{:07d}.csv", id);
}

bool CampaignStore::has_chunk(std::size_t id) const {
  std::error_code ec;
  return fs::exists(chunk_path(id), ec);
}

Expected<void> CampaignStore::commit(std::size_t id, const std::string& text) const {
  return write_file_atomically(chunk_path(id), text);
}

Expected<std::string> CampaignStore::read_chunk(std::size_t id) const {
  return read_file(chunk_path(id));
}

Expected<void> CampaignStore::write_progress(const std::string& json) const {
  return write_file_atomically(dir_ / "progress.json", json);
}

}  // namespace landsite::campaign
