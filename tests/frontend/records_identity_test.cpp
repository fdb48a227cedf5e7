// One record whichever way a solve comes in (docs/design.md "Front ends"): the command line's
// `solve --json`, the server's POST /api/solve and a campaign's trials.csv give the same record
// for the same scenario, target, method and options, time_ms aside; for every method, plain,
// with a margin, with ranked alternatives and with landing-error bounds. The scenario has
// decomposed shapes, so the counters that only the front ends add (hazard_shapes,
// hazard_pieces) are in every record. (The Python module's records are compared with the
// command line's in python/tests/test_landsite.py.)

#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "landsite/io.hpp"
#include "server/service.hpp"
#include "support/process.hpp"

namespace landsite::testing {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kScenario = example_path("crater_field.json");

struct OptionSetCase {
  std::string name;
  std::vector<std::string> methods;
  Json options;  // as a plan or a request gives them
};

// Every method plain and with a margin; alternatives (slow for the MIQP, so not for it) with a
// margin; error bounds for every method.
const std::vector<OptionSetCase>& option_sets() {
  static const std::vector<OptionSetCase> sets = {
      {"bare", {"exact", "sweep", "circle", "fine", "coarse"}, Json::object()},
      {"margin", {"exact", "sweep", "circle", "fine", "coarse"}, {{"margin", 0.2}}},
      {"alternatives", {"exact", "sweep", "circle"}, {{"margin", 0.1}, {"alternatives", 2}}},
      {"robust",
       {"exact", "sweep", "circle", "fine", "coarse"},
       {{"dispersion", Json::array({0.1, 0.05, 30})}, {"heading-error", 1}}},
  };
  return sets;
}

// The command-line form of an option value.
std::string option_text(const Json& v) {
  if (!v.is_array()) return v.dump();
  std::string text;
  for (const Json& x : v) text += (text.empty() ? "" : ",") + x.dump();
  return text;
}

Json without_time(Json record) {
  record.erase("time_ms");
  return record;
}

// One row of trials.csv as column name -> text.
using Row = std::map<std::string, std::string>;

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.emplace_back();
  return parts;
}

std::vector<Row> read_trials(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line, ',');
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line, ',');
    EXPECT_EQ(cells.size(), header.size()) << line;
    Row row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

double number_of(const std::string& text) {
  double v = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

// A record's number as trials.csv holds it: null is the empty cell.
void expect_cell(const Row& row, const std::string& column, const Json& value,
                 const std::string& where) {
  const std::string& cell = row.at(column);
  if (value.is_null()) {
    EXPECT_EQ(cell, "") << where << " " << column;
  } else {
    EXPECT_EQ(number_of(cell), value.get<double>()) << where << " " << column << " " << cell;
  }
}

// The record's fields that trials.csv holds, checked against the row (docs/campaigns.md
// "trials.csv"): every number the same double, counters and alternatives in record order.
void expect_row_is_record(const Row& row, const Json& rec, const std::string& where) {
  EXPECT_EQ(row.at("status"), rec["status"].get<std::string>()) << where;
  const Json& pose = rec["pose"];
  expect_cell(row, "x", pose.is_null() ? Json() : pose["x"], where);
  expect_cell(row, "y", pose.is_null() ? Json() : pose["y"], where);
  expect_cell(row, "theta", pose.is_null() ? Json() : pose["theta"], where);
  for (const char* field : {"offset", "offset_pct", "clearance", "bound"}) {
    expect_cell(row, field, rec[field], where);
  }
  if (rec.contains("dispersion")) {
    expect_cell(row, "dispersion_a", rec["dispersion"][0], where);
    expect_cell(row, "dispersion_b", rec["dispersion"][1], where);
    expect_cell(row, "heading_error_deg", rec["heading_error"], where);
  }
  const std::vector<std::string> alts = split(row.at("alternatives"), ';');
  const Json rec_alts = rec.value("alternatives", Json::array());
  ASSERT_EQ(row.at("alternatives").empty() ? 0U : alts.size(), rec_alts.size()) << where;
  for (std::size_t i = 0; i < rec_alts.size(); ++i) {
    const std::vector<std::string> f = split(alts[i], ':');
    ASSERT_EQ(f.size(), 5U) << where << " " << alts[i];
    const char* keys[] = {"x", "y", "theta", "offset", "clearance"};
    for (std::size_t k = 0; k < 5; ++k) {
      EXPECT_EQ(number_of(f[k]), rec_alts[i][keys[k]].get<double>()) << where << " alt " << i;
    }
  }
  // The counters: every record field that is not one of the contract's.
  static const std::vector<std::string> kContract = {"target",        "method",
                                                     "status",        "pose",
                                                     "offset",        "offset_pct",
                                                     "bound",         "clearance",
                                                     "time_ms",       "dispersion",
                                                     "heading_error", "safe_probability_bound",
                                                     "alternatives",  "time_limit_reached"};
  std::vector<std::string> counters;
  for (const auto& [key, value] : rec.items()) {
    if (std::find(kContract.begin(), kContract.end(), key) == kContract.end()) {
      counters.push_back(key + "=" + value.dump());
    }
  }
  std::vector<std::string> cells = split(row.at("counters"), ';');
  std::sort(counters.begin(), counters.end());
  std::sort(cells.begin(), cells.end());
  ASSERT_EQ(cells.size(), counters.size()) << where << " " << row.at("counters");
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto eq_cell = cells[i].find('=');
    const auto eq_rec = counters[i].find('=');
    EXPECT_EQ(cells[i].substr(0, eq_cell), counters[i].substr(0, eq_rec)) << where;
    EXPECT_EQ(number_of(cells[i].substr(eq_cell + 1)), number_of(counters[i].substr(eq_rec + 1)))
        << where << " " << cells[i] << " vs " << counters[i];
  }
}

class RecordsIdentity : public ::testing::Test {
 protected:
  // Runs a campaign of the scenario with every option set (two targets each) and returns its
  // trials.csv rows.
  std::vector<Row> campaign_rows() {
    Json plan;
    plan["name"] = "records identity";
    plan["maps"] = Json::array({{{"name", "crater"}, {"scenario", kScenario.string()}}});
    plan["landers"] = Json::array({{{"name", "map"}, {"from", "map"}}});
    std::vector<Row> rows;
    for (const OptionSetCase& set : option_sets()) {
      plan["methods"] = set.methods;
      Json options = set.options;
      options["name"] = set.name;
      plan["option_sets"] = Json::array({options});
      plan["targets"] = {{"per_map", 2}, {"seed", 5}};
      const fs::path file = dir_ / (set.name + "_plan.json");
      std::ofstream(file) << plan.dump(2);
      const fs::path out = dir_ / set.name;
      const ProcessResult r = run_landsite(
          {"campaign", file.string(), "--out", out.string(), "--jobs", "2", "--quiet"});
      EXPECT_EQ(r.exit_code, 0) << r.err;
      for (Row& row : read_trials(out / "trials.csv")) rows.push_back(std::move(row));
    }
    return rows;
  }

  TempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

const OptionSetCase& option_set_named(const std::string& name) {
  for (const OptionSetCase& set : option_sets()) {
    if (set.name == name) return set;
  }
  throw std::runtime_error("no option set " + name);
}

TEST_F(RecordsIdentity, CommandLineServerAndCampaignGiveOneRecord) {
  const std::vector<Row> rows = campaign_rows();
  ASSERT_EQ(rows.size(), 2U * (5 + 5 + 3 + 5));
  auto loaded = load_scenario(kScenario);
  ASSERT_TRUE(loaded);
  server::Service service(loaded->scenario, server::ServiceOptions{60.0});
  std::size_t shapes_seen = 0;
  for (const Row& row : rows) {
    const OptionSetCase& set = option_set_named(row.at("option_set"));
    const std::string where =
        set.name + " " + row.at("method") + " at " + row.at("target_x") + "," + row.at("target_y");
    // The command line.
    std::vector<std::string> args = {
        "solve",    kScenario.string(), "--target", row.at("target_x") + "," + row.at("target_y"),
        "--method", row.at("method"),   "--json"};
    for (const auto& [key, value] : set.options.items()) {
      args.push_back("--" + key);
      args.push_back(option_text(value));
    }
    const ProcessResult cli = run_landsite(args);
    ASSERT_TRUE(cli.exit_code == 0 || cli.exit_code == 1) << where << ": " << cli.err;
    const Json cli_record = Json::parse(cli.out);
    // The server.
    Json request = set.options;
    request["target"] = Json::array({number_of(row.at("target_x")), number_of(row.at("target_y"))});
    request["method"] = row.at("method");
    const server::Reply reply = service.handle("POST", "/api/solve", request.dump());
    ASSERT_EQ(reply.status, 200) << where << ": " << reply.body;
    EXPECT_EQ(without_time(Json::parse(reply.body)), without_time(cli_record)) << where;
    // The campaign.
    expect_row_is_record(row, cli_record, where);
    shapes_seen += cli_record.contains("hazard_shapes") ? 1 : 0;
  }
  EXPECT_EQ(shapes_seen, rows.size()) << "every record counts the decomposed shapes";
}

}  // namespace
}  // namespace landsite::testing
