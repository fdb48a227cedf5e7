// Touchdown errors measured through the real executable (docs/certificate.md section 8.5):
// montecarlo --sigma against an independent count of its own CSV and an independent verify of
// every touchdown; its invariants (tiny errors, clearance larger than the error); determinism
// across --jobs; bad values; and `landsite experiment dispersion`, whose every pose passes
// verify and whose offsets are ordered in P as the document says.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "landsite/io.hpp"
#include "landsite/verify.hpp"
#include "support/process.hpp"

namespace landsite::testing {
namespace {

namespace fs = std::filesystem;

// A CSV without quoting (landsite writes none): the header's names and each row's fields.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  [[nodiscard]] std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  [[nodiscard]] const std::string& at(std::size_t row, const std::string& name) const {
    return rows[row][column(name)];
  }
  [[nodiscard]] double number(std::size_t row, const std::string& name) const {
    return std::stod(at(row, name));
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

Csv read_csv(const fs::path& p) {
  Csv csv;
  const std::vector<std::string> lines = lines_of(slurp(p));
  if (lines.empty()) return csv;
  csv.header = split(lines[0]);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    csv.rows.push_back(split(lines[i]));
    EXPECT_EQ(csv.rows.back().size(), csv.header.size()) << "line " << i;
  }
  return csv;
}

Scenario paper_scenario() {
  auto loaded = load_scenario(example_path("paper_map.json"));
  EXPECT_TRUE(loaded.has_value());
  return loaded->scenario;
}

// The 95 % Wilson score interval, written out again from Wilson (1927).
std::pair<double, double> wilson(double k, double n) {
  const double z = 1.959963984540054;
  const double p = k / n;
  const double denom = 1.0 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

class DispersionCli : public ::testing::Test {
 protected:
  [[nodiscard]] fs::path out(const std::string& name) const { return dir_ / name; }

  // montecarlo on the paper map with exact and circle.
  ProcessResult montecarlo(const fs::path& folder, std::vector<std::string> extra,
                           const std::string& trials = "24") {
    std::vector<std::string> args = {"montecarlo", example_path("paper_map.json"),
                                     "--trials",   trials,
                                     "--methods",  "exact,circle",
                                     "--seed",     "7",
                                     "--out",      folder.string(),
                                     "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_landsite(args);
  }

  TempDir tmp_;
  const fs::path dir_ = tmp_.path();
};

TEST_F(DispersionCli, MontecarloSigmaFractionsAgreeWithTheCsvAndWithVerify) {
  const fs::path folder = out("mc");
  const ProcessResult r =
      montecarlo(folder, {"--sigma", "0.1,0.08,0.3", "--sigma-heading", "3", "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = read_csv(folder / "trials.csv");
  const std::vector<std::string> tail = {"error_x", "error_y", "error_theta", "touchdown_safe",
                                         "touchdown_clearance"};
  ASSERT_GE(csv.header.size(), tail.size());
  EXPECT_TRUE(std::equal(tail.begin(), tail.end(), csv.header.end() - tail.size()));
  ASSERT_EQ(csv.rows.size(), 48u);

  const Scenario scenario = paper_scenario();
  std::map<std::string, std::pair<int, int>> counts;  // method -> (touchdowns, safe)
  std::map<std::string, std::string> error_of_trial;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    // One error per trial, the same for every method.
    const std::string error =
        csv.at(i, "error_x") + "," + csv.at(i, "error_y") + "," + csv.at(i, "error_theta");
    const auto [it, fresh] = error_of_trial.emplace(csv.at(i, "trial"), error);
    EXPECT_EQ(it->second, error);
    auto& c = counts[csv.at(i, "method")];
    if (csv.at(i, "x").empty()) {
      EXPECT_EQ(csv.at(i, "touchdown_safe"), "");
      continue;
    }
    ++c.first;
    const bool safe = csv.at(i, "touchdown_safe") == "1";
    EXPECT_TRUE(safe || csv.at(i, "touchdown_safe") == "0");
    c.second += safe ? 1 : 0;
    // The actual touchdown, checked again by verify from the CSV's own numbers.
    const Pose2 touchdown{{csv.number(i, "x") + csv.number(i, "error_x"),
                           csv.number(i, "y") + csv.number(i, "error_y")},
                          csv.number(i, "theta") + csv.number(i, "error_theta")};
    const VerifyReport v = verify(scenario, touchdown);
    EXPECT_EQ(v.safe, safe) << "row " << i;
    EXPECT_NEAR(v.clearance, csv.number(i, "touchdown_clearance"), 1e-9) << "row " << i;
  }
  EXPECT_EQ(error_of_trial.size(), 24u);
  // The errors are not all alike: Gaussian draws, not a constant.
  std::set<std::string> distinct;
  for (const auto& [trial, e] : error_of_trial) distinct.insert(e);
  EXPECT_EQ(distinct.size(), 24u);

  const auto summary = nlohmann::json::parse(slurp(folder / "summary.json"));
  const auto& td = summary.at("touchdown_errors");
  EXPECT_EQ(td.at("sigma"), nlohmann::json({0.1, 0.08, 0.3}));
  EXPECT_DOUBLE_EQ(td.at("sigma_heading").get<double>(), 3.0);
  for (const std::string m : {"exact", "circle"}) {
    const auto& s = td.at("per_method").at(m);
    const auto [n, k] = counts[m];
    ASSERT_GT(n, 0) << m;
    EXPECT_EQ(s.at("touchdowns").get<int>(), n) << m;
    EXPECT_EQ(s.at("safe").get<int>(), k) << m;
    EXPECT_EQ(s.at("trials").get<int>(), 24);
    EXPECT_DOUBLE_EQ(s.at("p_safe").get<double>(), static_cast<double>(k) / n) << m;
    EXPECT_DOUBLE_EQ(s.at("safe_of_trials").get<double>(), k / 24.0) << m;
    const auto [lo, hi] = wilson(k, n);
    EXPECT_NEAR(s.at("ci_low").get<double>(), lo, 1e-12) << m;
    EXPECT_NEAR(s.at("ci_high").get<double>(), hi, 1e-12) << m;
  }
  // The certified optimum touches a hazard (clearance 0): errors of this size put a leg on a
  // rock in a good share of trials, so the fraction is a measurement, not a constant 1.
  EXPECT_LT(td.at("per_method").at("exact").at("p_safe").get<double>(), 1.0);
  const std::string report = slurp(folder / "report.md");
  EXPECT_NE(report.find("## Touchdown errors"), std::string::npos);
}

TEST_F(DispersionCli, TinyErrorsLeaveEveryVerifiedPoseSafe) {
  // With no heading error and a position error far below any clearance but above the verify
  // tolerance's scale, a touchdown is safe exactly when the pose is safe with clearance >= 0:
  // every pose that left the Planner.
  const fs::path folder = out("tiny");
  const ProcessResult r = montecarlo(folder, {"--sigma", "1e-12,1e-12", "--sigma-heading", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = read_csv(folder / "trials.csv");
  std::map<std::string, std::pair<int, int>> counts;  // method -> (poses, clearance >= 0)
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    if (csv.at(i, "x").empty()) continue;
    auto& c = counts[csv.at(i, "method")];
    ++c.first;
    c.second += csv.number(i, "clearance") >= 0.0 ? 1 : 0;
    EXPECT_EQ(csv.number(i, "error_theta"), 0.0);
  }
  const auto summary = nlohmann::json::parse(slurp(folder / "summary.json"));
  for (const std::string m : {"exact", "circle"}) {
    const auto& s = summary.at("touchdown_errors").at("per_method").at(m);
    EXPECT_GT(counts[m].first, 0) << m;
    EXPECT_EQ(s.at("touchdowns").get<int>(), counts[m].first);
    EXPECT_DOUBLE_EQ(s.at("p_safe").get<double>(),
                     static_cast<double>(counts[m].second) / counts[m].first)
        << m;
  }
}

TEST_F(DispersionCli, ClearanceLargerThanThePositionErrorMeansASafeTouchdown) {
  // Heading error 0: the touchdown is the pose translated by e, and a translation by |e| changes
  // every distance by at most |e|. A pose with clearance > |e| must land safely, and an unsafe
  // touchdown must come from a pose with clearance <= |e|.
  const fs::path folder = out("translate");
  const ProcessResult r =
      montecarlo(folder, {"--sigma", "0.05,0.05", "--sigma-heading", "0"}, "40");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = read_csv(folder / "trials.csv");
  int decided_by_clearance = 0, unsafe = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    if (csv.at(i, "x").empty()) continue;
    const double e = std::hypot(csv.number(i, "error_x"), csv.number(i, "error_y"));
    const double c = csv.number(i, "clearance");
    const double tc = csv.number(i, "touchdown_clearance");
    if (c > e + 1e-9) {
      ++decided_by_clearance;
      EXPECT_EQ(csv.at(i, "touchdown_safe"), "1") << "row " << i;
      EXPECT_GE(tc, c - e - 1e-9) << "row " << i;
    }
    if (csv.at(i, "touchdown_safe") == "0") {
      ++unsafe;
      EXPECT_LE(c, e + 1e-9) << "row " << i;
    }
  }
  EXPECT_GT(decided_by_clearance, 0);
  EXPECT_GT(unsafe, 0);  // exact's optimum touches: some touchdowns overlap
}

TEST_F(DispersionCli, TouchdownsDoNotDependOnJobs) {
  const std::vector<std::string> sigma = {"--sigma", "0.1,0.1", "--sigma-heading", "2"};
  std::vector<std::string> one = sigma, two = sigma;
  one.insert(one.end(), {"--jobs", "1"});
  two.insert(two.end(), {"--jobs", "2"});
  ASSERT_EQ(montecarlo(out("a"), one).exit_code, 0);
  ASSERT_EQ(montecarlo(out("b"), two).exit_code, 0);
  const Csv a = read_csv(out("a") / "trials.csv");
  const Csv b = read_csv(out("b") / "trials.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    for (const std::string c : {"x", "y", "theta", "error_x", "error_y", "error_theta",
                                "touchdown_safe", "touchdown_clearance"}) {
      EXPECT_EQ(a.at(i, c), b.at(i, c)) << "row " << i << " column " << c;
    }
  }
  const auto ja = nlohmann::json::parse(slurp(out("a") / "summary.json"));
  const auto jb = nlohmann::json::parse(slurp(out("b") / "summary.json"));
  EXPECT_EQ(ja.at("touchdown_errors"), jb.at("touchdown_errors"));
}

TEST_F(DispersionCli, MontecarloWithAGuaranteedProbabilitySolvesRobustPoses) {
  // --min-safe-probability with the same model as the sampled errors: every pose carries its
  // proven bound and the error bounds it absorbs, and the sampled touchdowns agree with it.
  const fs::path folder = out("guaranteed");
  const ProcessResult r = montecarlo(
      folder, {"--sigma", "0.1,0.08,0.3", "--sigma-heading", "3", "--min-safe-probability", "0.9"},
      "12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = read_csv(folder / "trials.csv");
  ASSERT_EQ(csv.rows.size(), 24u);
  const Scenario scenario = paper_scenario();
  std::map<std::string, std::pair<int, int>> counts;  // method -> (touchdowns, safe)
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    ASSERT_FALSE(csv.at(i, "x").empty()) << "row " << i;
    EXPECT_GE(csv.number(i, "safe_probability_bound"), 0.9) << "row " << i;
    EXPECT_GT(csv.number(i, "dispersion_a"), 0.0) << "row " << i;
    EXPECT_GT(csv.number(i, "dispersion_b"), 0.0) << "row " << i;
    EXPECT_GT(csv.number(i, "heading_error_deg"), 0.0) << "row " << i;
    const Pose2 pose{{csv.number(i, "x"), csv.number(i, "y")}, csv.number(i, "theta")};
    EXPECT_TRUE(verify(scenario, pose).safe) << "row " << i;
    auto& c = counts[csv.at(i, "method")];
    ++c.first;
    c.second += csv.at(i, "touchdown_safe") == "1" ? 1 : 0;
  }
  const auto summary = nlohmann::json::parse(slurp(folder / "summary.json"));
  for (const std::string m : {"exact", "circle"}) {
    const auto& s = summary.at("touchdown_errors").at("per_method").at(m);
    EXPECT_EQ(s.at("touchdowns").get<int>(), counts[m].first) << m;
    EXPECT_EQ(s.at("safe").get<int>(), counts[m].second) << m;
    // Each touchdown is safe with probability >= 0.9: the interval must not lie below it.
    EXPECT_GE(s.at("ci_high").get<double>(), 0.9) << m;
  }
}

TEST_F(DispersionCli, WithoutSigmaNothingChanges) {
  ASSERT_EQ(montecarlo(out("plain"), {}).exit_code, 0);
  const Csv csv = read_csv(out("plain") / "trials.csv");
  for (const std::string c : {"error_x", "touchdown_safe", "touchdown_clearance",
                              "safe_probability_bound", "dispersion_a"}) {
    EXPECT_EQ(std::count(csv.header.begin(), csv.header.end(), c), 0) << c;
  }
  const auto summary = nlohmann::json::parse(slurp(out("plain") / "summary.json"));
  EXPECT_FALSE(summary.contains("touchdown_errors"));
  EXPECT_EQ(slurp(out("plain") / "report.md").find("Touchdown errors"), std::string::npos);
}

void expect_rejected_and_nothing_written(const ProcessResult& r, const fs::path& folder,
                                         const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << what << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("landsite: error: ", 0), 0u) << what << "\n" << r.err;
  EXPECT_FALSE(fs::exists(folder)) << what;
}

TEST_F(DispersionCli, BadErrorModelsExitTwoAndWriteNothing) {
  const fs::path folder = out("bad");
  for (const std::string sigma : {"-0.1,0.1", "0.1,-1", "0.1,0.1,1", "0.1,0.1,-1", "0.1,0.1,1.5",
                                  "nan,0.1", "0.1", "a,b", "0.1,0.1,0,4"}) {
    const ProcessResult r =
        run_landsite({"montecarlo", example_path("paper_map.json"), "--trials", "2", "--methods",
                      "circle", "--sigma", sigma, "--out", folder.string()});
    expect_rejected_and_nothing_written(r, folder, "montecarlo --sigma " + sigma);
    EXPECT_NE(r.err.find("--sigma"), std::string::npos) << r.err;
  }
  for (const std::string heading : {"-1", "180", "nan"}) {
    const ProcessResult r =
        run_landsite({"montecarlo", example_path("paper_map.json"), "--trials", "2", "--methods",
                      "circle", "--sigma-heading", heading, "--out", folder.string()});
    expect_rejected_and_nothing_written(r, folder, "montecarlo --sigma-heading " + heading);
  }
  const std::vector<std::vector<std::string>> dispersion = {
      {"--sigma", "-0.1,0.1"},
      {"--sigma", "0.1,0.1,1"},
      {"--sigma", "0,0", "--sigma-heading", "0"},
      {"--probabilities", "0.5,1"},
      {"--probabilities", "0.9,0.5"},
      {"--probabilities", "0,0.5"},
      {"--probabilities", "x"},
      {"--targets", "0"},
      {"--samples", "0"},
      {"--methods", "exact,nope"},
  };
  for (const auto& extra : dispersion) {
    std::vector<std::string> args = {"experiment", "dispersion", example_path("paper_map.json"),
                                     "--quick",    "--out",      folder.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    expect_rejected_and_nothing_written(run_landsite(args), folder,
                                        "experiment dispersion " + extra[0] + " " + extra[1]);
  }
}

// The dispersion experiment's quick run: every pose passes verify, its proven bound reaches P,
// and the offsets are ordered in P as docs/certificate.md section 8.5 argues: per target, a
// larger P never has an answer where a smaller one has none, and never a smaller offset beyond
// the exact solver's tolerance and the model's discretisation slack.
TEST_F(DispersionCli, DispersionQuickRunIsVerifiedAndOrderedInP) {
  const fs::path folder = out("dispersion");
  const fs::path doc = out("results.md");
  std::ofstream(doc) << "# Results\n\nsome text\n";
  const ProcessResult r = run_landsite({"experiment", "dispersion", "--quick", "--jobs", "2",
                                        "--out", folder.string(), "--doc", doc.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"dispersion.csv", "summary.json", "dispersion.svg", "report.md"}) {
    EXPECT_TRUE(fs::is_regular_file(folder / f)) << f;
  }
  const Scenario scenario = paper_scenario();
  const Csv csv = read_csv(folder / "dispersion.csv");
  ASSERT_EQ(csv.rows.size(), 3u * 4u * 2u);  // P x targets x methods
  // offset[method][target] per P, in the CSV's P order (increasing).
  std::map<std::string, std::map<std::string, std::vector<double>>> offsets;
  int poses = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const double p = csv.number(i, "p_min");
    auto& series = offsets[csv.at(i, "method")][csv.at(i, "target")];
    if (csv.at(i, "x").empty()) {
      series.push_back(INFINITY);
      continue;
    }
    ++poses;
    series.push_back(csv.number(i, "offset_pct"));
    const Pose2 pose{{csv.number(i, "x"), csv.number(i, "y")}, csv.number(i, "theta")};
    EXPECT_TRUE(verify(scenario, pose).safe) << "row " << i;
    EXPECT_GE(csv.number(i, "safe_probability_bound"), p) << "row " << i;
    // The estimate agrees with the proof: its upper 95 % end is not below P.
    EXPECT_GE(csv.number(i, "ci_high"), p) << "row " << i;
    EXPECT_EQ(csv.at(i, "samples"), "2000");
  }
  EXPECT_GT(poses, 12);
  const double slack_pct = 0.05;  // of D_sr: far above 1e-6 tolerance and 6.1e-4 r hull slack
  for (const auto& [method, targets] : offsets) {
    for (const auto& [target, series] : targets) {
      ASSERT_EQ(series.size(), 3u);
      for (std::size_t k = 1; k < series.size(); ++k) {
        EXPECT_GE(series[k], series[k - 1] - slack_pct)
            << method << " target " << target << " P index " << k;
      }
    }
  }
  const auto summary = nlohmann::json::parse(slurp(folder / "summary.json"));
  double previous = -1.0;
  int exact_rows = 0;
  for (const auto& row : summary.at("rows")) {
    if (row.at("method") != "exact") continue;
    if (!row.at("common_mean_offset_pct").is_number()) continue;
    ++exact_rows;
    const double mean = row.at("common_mean_offset_pct").get<double>();
    EXPECT_GE(mean, previous - slack_pct) << row.dump();
    previous = mean;
    EXPECT_GE(row.at("min_bound").get<double>(), row.at("p_min").get<double>());
  }
  EXPECT_GE(exact_rows, 2);  // a trend needs two levels of P
  const std::string svg = slurp(folder / "dispersion.svg");
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_NE(svg.find("exact (conforming)"), std::string::npos);
  EXPECT_NE(svg.find("circle (enclosing circle)"), std::string::npos);
  // The document keeps its text and gains the section once, also after a second run.
  const std::string first = slurp(doc);
  EXPECT_EQ(first.rfind("# Results\n\nsome text\n", 0), 0u);
  EXPECT_NE(first.find("## The price of safety"), std::string::npos);
  EXPECT_NE(first.find("(dispersion/dispersion.svg)"), std::string::npos);
  ASSERT_EQ(run_landsite({"experiment", "dispersion", "--quick", "--out", folder.string(), "--doc",
                          doc.string()})
                .exit_code,
            0);
  const std::string second = slurp(doc);
  EXPECT_EQ(second.find("## The price of safety"), second.rfind("## The price of safety"));
}

}  // namespace
}  // namespace landsite::testing
