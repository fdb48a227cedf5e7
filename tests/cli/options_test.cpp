// Every command-line option that no other test passes, through the real executable, each with
// a check of its effect against what the option promises (docs/FORMATS.md "Solve options",
// docs/miqp.md, the commands' --help): a value read back from the written file, an answer
// compared with an independent computation, never only the exit code.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_support.hpp"
#include "landsite/verify.hpp"

namespace landsite::testing {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The one JSON record `landsite solve ... --json` prints.
Json solve_record(std::vector<std::string> args) {
  args.insert(args.begin(), "solve");
  args.push_back("--json");
  const ProcessResult r = run_landsite(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? Json::parse(r.out) : Json::object();
}

Pose2 pose_of(const Json& p) {
  return {{p["x"].get<double>(), p["y"].get<double>()}, p["theta"].get<double>()};
}

// Distance from p to a convex polygon, 0 inside: by its edges (brute force, no library code).
double distance_to(const ConvexPolygon& poly, Vec2 p) {
  const auto v = poly.vertices();
  bool inside = true;
  double best = INFINITY;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i];
    const Vec2 b = v[(i + 1) % v.size()];
    const Vec2 ab = b - a;
    const Vec2 ap = p - a;
    if (ab.x * ap.y - ab.y * ap.x < 0.0) inside = false;  // right of a CCW edge
    const double t =
        std::clamp((ab.x * ap.x + ab.y * ap.y) / (ab.x * ab.x + ab.y * ab.y), 0.0, 1.0);
    best = std::min(best, std::hypot(ap.x - t * ab.x, ap.y - t * ab.y));
  }
  return inside ? 0.0 : best;
}

double nearest_hazard(const Scenario& s, Vec2 p) {
  double best = INFINITY;
  for (const ConvexPolygon& h : s.hazards) best = std::min(best, distance_to(h, p));
  return best;
}

// The lander's enclosing radius about F, from its vertices.
double enclosing_radius(const Scenario& s) {
  double r = 0.0;
  for (const ConvexPolygon& piece : s.lander) {
    for (const Vec2 v : piece.vertices()) r = std::max(r, std::hypot(v.x, v.y));
  }
  return r;
}

// ---- solve --------------------------------------------------------------------------------

TEST_F(CliTest, SolveNoIndexGivesTheAnswersOfTheIndex) {
  // --no-index scans every hazard: the reference the spatial index must match, target by target
  // and method by method (time_ms aside).
  const std::string map = example_path("paper_map.json");
  const std::string targets = put("t.csv", "6,8.5\n4,12.5\n15.5,10.5\n1,1\n10,19\n");
  for (const std::string method : {"exact", "circle", "sweep"}) {
    SCOPED_TRACE(method);
    const std::vector<std::string> args{"solve",  map,        "--targets", targets,
                                        "--json", "--method", method};
    const ProcessResult indexed = run_landsite(args);
    std::vector<std::string> scan_args = args;
    scan_args.push_back("--no-index");
    const ProcessResult scanned = run_landsite(scan_args);
    ASSERT_EQ(indexed.exit_code, 0) << indexed.err;
    ASSERT_EQ(scanned.exit_code, 0) << scanned.err;
    const auto a = lines_of(indexed.out);
    const auto b = lines_of(scanned.out);
    ASSERT_EQ(a.size(), 5U);
    ASSERT_EQ(b.size(), 5U);
    for (std::size_t i = 0; i < a.size(); ++i) {
      Json ja = Json::parse(a[i]);
      Json jb = Json::parse(b[i]);
      ja.erase("time_ms");
      jb.erase("time_ms");
      EXPECT_EQ(ja, jb);
      EXPECT_TRUE(ja["pose"].is_object()) << ja.dump();
    }
  }
}

TEST_F(CliTest, AlternativesAreRankedSafeAndSeparatedByTheSeparation) {
  const std::string map = example_path("paper_map.json");
  const Scenario s = load(map);
  // --separation defaults to the lander's enclosing diameter (FORMATS.md "Solve options").
  const double diameter = 2.0 * enclosing_radius(s);
  for (const double separation : {0.0, 3.0}) {
    std::vector<std::string> args{map, "--alternatives", "3"};
    if (separation > 0.0) args.insert(args.end(), {"--separation", std::to_string(separation)});
    const double wanted = separation > 0.0 ? separation : diameter;
    const Json j = solve_record(args);
    ASSERT_TRUE(j["alternatives"].is_array()) << j.dump();
    ASSERT_EQ(j["alternatives"].size(), 3U) << j.dump();
    std::vector<Pose2> poses{pose_of(j["pose"])};
    double previous = j["offset"].get<double>();
    for (const Json& alt : j["alternatives"]) {
      poses.push_back(pose_of(alt));
      EXPECT_TRUE(verify(s, poses.back()).safe) << alt.dump();
      EXPECT_GE(alt["offset"].get<double>(), previous);  // ranked by offset
      previous = alt["offset"].get<double>();
    }
    double closest = INFINITY;
    for (std::size_t a = 0; a < poses.size(); ++a) {
      for (std::size_t b = a + 1; b < poses.size(); ++b) {
        closest = std::min(closest, norm(poses[a].t - poses[b].t));
      }
    }
    // The keep-out is a polygon circumscribing the disc (FORMATS.md): never closer.
    EXPECT_GE(closest, wanted - 1e-9) << "separation " << wanted;
    // The separation binds: the nearest backup sits near its edge, not far beyond it.
    EXPECT_LT(closest, 1.05 * wanted) << "separation " << wanted;
  }
}

TEST_F(CliTest, ToleranceLoosensTheProofOfOptimality) {
  // exact's --tolerance: the returned offset is within FRACTION x D_sr of the proven bound.
  const std::string map = example_path("paper_map.json");
  const double d_sr = load(map).d_sr();
  const Json tight = solve_record({map});
  const Json loose = solve_record({map, "--tolerance", "0.05"});
  for (const auto& [j, fraction] : {std::pair{tight, 1e-6}, std::pair{loose, 0.05}}) {
    ASSERT_EQ(j["status"], "optimal") << j.dump();
    const double gap = j["offset"].get<double>() - j["bound"].get<double>();
    EXPECT_GE(gap, -1e-12);
    EXPECT_LE(gap, fraction * d_sr + 1e-12) << j.dump();
  }
  // Looser, the search stops earlier and proves less.
  EXPECT_LT(loose["nodes"].get<int>(), tight["nodes"].get<int>());
  EXPECT_GT(loose["offset"].get<double>() - loose["bound"].get<double>(), 1e-6 * d_sr);
}

TEST_F(CliTest, FootprintRadiusIsTheCircleThatClearsEveryHazard) {
  const std::string map = example_path("paper_map.json");
  const Scenario s = load(map);
  const Json plain = solve_record({map, "--method", "circle"});
  const Json wide = solve_record({map, "--method", "circle", "--footprint-radius", "1.5"});
  EXPECT_DOUBLE_EQ(plain["footprint_radius"].get<double>(), enclosing_radius(s));
  EXPECT_DOUBLE_EQ(wide["footprint_radius"].get<double>(), 1.5);
  // The centre keeps the radius from every hazard (brute force over the hazards' edges) and
  // from the region's border; the default circle's centre is closer than 1.5 to some hazard.
  const Vec2 c = pose_of(wide["pose"]).t;
  EXPECT_GE(nearest_hazard(s, c), 1.5 - 1e-9);
  EXPECT_LT(nearest_hazard(s, pose_of(plain["pose"]).t), 1.5);
  EXPECT_GT(wide["offset"].get<double>(), plain["offset"].get<double>());
}

// A fine-method record's counters with one MIQP option set.
Json fine_record(const std::vector<std::string>& extra) {
  std::vector<std::string> args{example_path("paper_map.json"), "--method", "fine"};
  args.insert(args.end(), extra.begin(), extra.end());
  return solve_record(args);
}

TEST_F(CliTest, IterationFactorAndZetaSetTheNodeBudget) {
  // docs/miqp.md: the budget Lambda = factor x depth node QPs, shrunk by zeta at each new
  // incumbent. A depth-first search with a larger budget visits a superset of the nodes.
  const Json base = fine_record({});
  const Json f1 = fine_record({"--iteration-factor", "1"});
  const Json f5 = fine_record({"--iteration-factor", "5"});
  const Json z1 = fine_record({"--zeta", "0.1"});
  const Json z9 = fine_record({"--zeta", "0.9"});
  const auto nodes = [](const Json& j) { return j["nodes"].get<long>(); };
  EXPECT_LT(nodes(f1), nodes(f5));
  EXPECT_LT(nodes(f5), nodes(base));
  EXPECT_LT(nodes(z1), nodes(base));
  EXPECT_LT(nodes(base), nodes(z9));
  // Each still returns a safe pose.
  const Scenario s = load(example_path("paper_map.json"));
  for (const Json* j : {&base, &f1, &f5, &z1, &z9}) {
    ASSERT_TRUE((*j)["pose"].is_object()) << j->dump();
    EXPECT_TRUE(verify(s, pose_of((*j)["pose"])).safe) << j->dump();
  }
}

TEST_F(CliTest, TauIsTheFeasibilityToleranceOfTheBinaries) {
  // docs/miqp.md: a binary fixed within [-tau, tau] relaxes a row by up to D tau (D = D_sr = 20
  // here), so the MIQP pose may overlap by that much before the repair; the returned pose is
  // safe either way.
  const Scenario s = load(example_path("paper_map.json"));
  const double d = s.d_sr();
  const Json strict = fine_record({});
  const Json loose = fine_record({"--tau", "1e-3"});
  EXPECT_GE(strict["linearised_clearance"].get<double>(), -1e-9);
  EXPECT_LT(loose["linearised_clearance"].get<double>(), -1e-3);
  EXPECT_GE(loose["linearised_clearance"].get<double>(), -1e-3 * d - 1e-9);
  EXPECT_EQ(loose["repaired"].get<int>(), 1);
  EXPECT_TRUE(verify(s, pose_of(loose["pose"])).safe);
}

// ---- render -------------------------------------------------------------------------------

// The SVG's <path .../> lines.
std::vector<std::string> path_lines(const std::string& svg) {
  std::vector<std::string> out;
  for (const std::string& line : lines_of(svg)) {
    if (line.rfind("<path ", 0) == 0) out.push_back(line);
  }
  return out;
}

TEST_F(CliTest, RenderPiecesAddsTheOutlineOfEveryConvexPiece) {
  // An L-shaped hazard: two convex pieces (docs/shapes.md), each a quadrilateral.
  const std::string map =
      put("ell.json", R"({"name": "ell", "region": {"min": [0, 0], "max": [10, 10]},
    "lander": [[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]],
    "hazards": [[[2, 2], [6, 2], [6, 3], [3, 3], [3, 6], [2, 6]]], "target": [5, 5]})");
  ASSERT_EQ(run_landsite({"render", map, "-o", path("plain.svg")}).exit_code, 0);
  ASSERT_EQ(run_landsite({"render", map, "-o", path("pieces.svg"), "--pieces"}).exit_code, 0);
  const std::vector<std::string> plain = path_lines(slurp(path("plain.svg")));
  const std::vector<std::string> pieces = path_lines(slurp(path("pieces.svg")));
  // Every path of the plain picture is there, in order; the rest are the two outlines.
  std::vector<std::string> added;
  std::size_t k = 0;
  for (const std::string& line : pieces) {
    if (k < plain.size() && line == plain[k]) {
      ++k;
    } else {
      added.push_back(line);
    }
  }
  EXPECT_EQ(k, plain.size());
  ASSERT_EQ(added.size(), 2U) << slurp(path("pieces.svg"));
  for (const std::string& outline : added) {
    EXPECT_NE(outline.find("fill:none"), std::string::npos) << outline;
    const std::size_t d = outline.find(" d=\"");
    ASSERT_NE(d, std::string::npos);
    const std::string data = outline.substr(d);
    EXPECT_EQ(std::count(data.begin(), data.end(), 'L'), 3) << outline;  // four corners
    EXPECT_NE(data.find(" Z"), std::string::npos) << outline;
  }
}

// ---- generate -----------------------------------------------------------------------------

// `landsite generate - ARGS`: the scenario it prints, parsed.
Json generated(std::vector<std::string> args) {
  args.insert(args.begin(), {"generate", "-"});
  const ProcessResult r = run_landsite(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? Json::parse(r.out) : Json::object();
}

// Largest distance between two vertices of each hazard: between 1.2 r and 2 r for a boulder
// of radius r (its vertices lie at 0.7 r to r from the centre, at least 120 degrees apart for
// some pair: src/generate/boulder_field.cpp).
std::vector<double> diameters(const Json& scenario) {
  std::vector<double> out;
  for (const Json& h : scenario["hazards"]) {
    double d = 0.0;
    for (const Json& a : h) {
      for (const Json& b : h) {
        d = std::max(d, std::hypot(a[0].get<double>() - b[0].get<double>(),
                                   a[1].get<double>() - b[1].get<double>()));
      }
    }
    out.push_back(d);
  }
  return out;
}

TEST_F(CliTest, GenerateRegionNameAndTheDefaultTargetAtItsCentre) {
  const Json j = generated(
      {"--count", "200", "--region", "10,20,30,50", "--r-max", "1", "--name", "my field"});
  EXPECT_EQ(j["name"], "my field");
  EXPECT_EQ(j["region"]["min"], Json::array({10, 20}));
  EXPECT_EQ(j["region"]["max"], Json::array({30, 50}));
  EXPECT_EQ(j["target"], Json::array({20, 35}));
  ASSERT_EQ(j["hazards"].size(), 200U);
  // Centres are drawn in the region: no vertex lies beyond it by more than r_max.
  for (const Json& h : j["hazards"]) {
    for (const Json& v : h) {
      EXPECT_GE(v[0].get<double>(), 9.0);
      EXPECT_LE(v[0].get<double>(), 31.0);
      EXPECT_GE(v[1].get<double>(), 19.0);
      EXPECT_LE(v[1].get<double>(), 51.0);
    }
  }
}

TEST_F(CliTest, GenerateRadiiStayWithinRMinAndRMax) {
  const std::vector<double> d =
      diameters(generated({"--count", "300", "--r-min", "1", "--r-max", "1.5"}));
  ASSERT_EQ(d.size(), 300U);
  for (const double x : d) {
    EXPECT_GE(x, 1.2 * 1.0 - 1e-3);  // rounding to 4 decimals moves a vertex by <= 7.1e-5
    EXPECT_LE(x, 2.0 * 1.5 + 1e-3);
  }
  // The defaults (0.1 to 2) draw boulders far smaller than r = 1.
  const std::vector<double> defaults = diameters(generated({"--count", "300"}));
  EXPECT_LT(*std::min_element(defaults.begin(), defaults.end()), 1.0);
}

TEST_F(CliTest, GenerateAlphaIsTheSlopeOfTheSizeDistribution) {
  // N(>r) ~ r^-alpha on [0.5, 4]: P(R > r) = (r^-a - 4^-a) / (0.5^-a - 4^-a). A diameter above
  // 2 means r > 1 and implies r > 2 / 2 = 1; r > 2 / 1.2 implies a diameter above 2. So the
  // share of diameters above 2 lies in [P(R > 1.667), P(R > 1)], up to sampling noise.
  const auto p_above = [](double r, double a) {
    return (std::pow(r, -a) - std::pow(4.0, -a)) / (std::pow(0.5, -a) - std::pow(4.0, -a));
  };
  for (const double alpha : {1.0, 3.0}) {
    SCOPED_TRACE(alpha);
    const std::vector<double> d =
        diameters(generated({"--count", "2000", "--region", "0,0,2000,2000", "--r-min", "0.5",
                             "--r-max", "4", "--alpha", std::to_string(alpha), "--seed", "5"}));
    ASSERT_EQ(d.size(), 2000U);
    const double share =
        static_cast<double>(std::count_if(d.begin(), d.end(), [](double x) { return x > 2.0; })) /
        2000.0;
    const double noise = 4.0 * std::sqrt(0.25 / 2000.0);  // 4 sigma of a share
    EXPECT_GE(share, p_above(2.0 / 1.2, alpha) - noise);
    EXPECT_LE(share, p_above(1.0, alpha) + noise);
  }
}

TEST_F(CliTest, GenerateVerticesBoundsEveryBoulder) {
  const Json triangles = generated({"--count", "100", "--vertices", "3,3"});
  for (const Json& h : triangles["hazards"]) EXPECT_EQ(h.size(), 3U);
  const Json many = generated({"--count", "100", "--vertices", "10,12"});
  std::size_t most = 0;
  for (const Json& h : many["hazards"]) {
    EXPECT_LE(h.size(), 12U);
    most = std::max(most, h.size());
  }
  EXPECT_GE(most, 10U);
}

TEST_F(CliTest, GenerateDecimalsRoundEveryCoordinate) {
  const auto on_grid = [](const Json& j, double step) {
    for (const Json& h : j["hazards"]) {
      for (const Json& v : h) {
        for (const Json& c : v) {
          const double k = c.get<double>() / step;
          if (std::abs(k - std::round(k)) > 1e-6) return false;
        }
      }
    }
    return true;
  };
  EXPECT_TRUE(on_grid(generated({"--count", "50", "--r-min", "0.5", "--decimals", "2"}), 0.01));
  EXPECT_FALSE(on_grid(generated({"--count", "50", "--r-min", "0.5"}), 0.01));
}

TEST_F(CliTest, GenerateLanderFromAnotherScenario) {
  const std::string from = put("tri.json", R"({"region": {"min": [0, 0], "max": [5, 5]},
    "lander": [[[-1, -0.5], [1, -0.5], [0, 1.25]]], "hazards": []})");
  const Json j = generated({"--count", "3", "--lander-from", from});
  EXPECT_EQ(j["lander"], Json::parse("[[[-1, -0.5], [1, -0.5], [0, 1.25]]]"));
  // Without it, the paper's lander of five pieces.
  EXPECT_EQ(generated({"--count", "3"})["lander"].size(), 5U);
}

// ---- export-miqp --------------------------------------------------------------------------

TEST_F(CliTest, ExportMiqpWritesTheReferenceStepAndTheBigM) {
  const std::string lp = path("model.lp");
  const ProcessResult r = run_landsite({"export-miqp", "--reference-angle", "0",
                                        "--reference-angles", "6", "--big-m", "55", "-o", lp});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = slurp(lp);
  // Eq. 10b: the attitude within half the reference step, 360 / 6 / 2 = 30 degrees.
  std::istringstream in(text);
  std::string line;
  bool bounded = false;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    if (line.find("<= theta <=") != std::string::npos) {
      double lo = 0.0;
      double hi = 0.0;
      ASSERT_EQ(std::sscanf(line.c_str(), " %lf <= theta <= %lf", &lo, &hi), 2) << line;
      EXPECT_NEAR(lo, -kPi / 6.0, 1e-15);
      EXPECT_NEAR(hi, kPi / 6.0, 1e-15);
      bounded = true;
    }
    // Eq. 10c: every row's binary carries the big-M D_i.
    if (line.rfind(" sat_", 0) == 0) {
      ++rows;
      EXPECT_NE(line.find(" - 55 eps_"), std::string::npos) << line;
    }
  }
  EXPECT_TRUE(bounded) << text.substr(0, 2000);
  EXPECT_GT(rows, 100U);
  EXPECT_NE(text.find("D_i = 55, D_sr = 20"), std::string::npos);
}

// ---- montecarlo ---------------------------------------------------------------------------

std::set<std::string> trial_pictures(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename();
    if (name.rfind("trial_", 0) == 0) {
      names.insert(name);
      EXPECT_EQ(slurp(e.path()).substr(0, 8), "\x89PNG\r\n\x1a\n") << name;
    }
  }
  return names;
}

TEST_F(CliTest, MontecarloDrawLimitsTheTrialPictures) {
  const auto run = [&](const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args{"montecarlo", "--trials", "20",    "--jobs",
                                  "2",          "--quiet",  "--out", path(out)};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = run_landsite(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return trial_pictures(path(out));
  };
  const std::set<std::string> all = run("all", {"--draw", "1000"});
  const std::set<std::string> two = run("two", {"--draw", "2"});
  const std::set<std::string> none = run("none", {"--draw", "0"});
  ASSERT_GT(all.size(), 2U);
  EXPECT_EQ(two.size(), 2U);
  EXPECT_TRUE(std::includes(all.begin(), all.end(), two.begin(), two.end()));
  EXPECT_TRUE(none.empty());
}

// ---- experiment ---------------------------------------------------------------------------

std::vector<Json> jsonl(const fs::path& file) {
  std::vector<Json> out;
  for (const std::string& line : lines_of(slurp(file))) out.push_back(Json::parse(line));
  return out;
}

TEST_F(CliTest, Table1LargeIsTheSecondTrialsTarget) {
  const ProcessResult r =
      run_landsite({"experiment", "table1", "--methods", "exact,circle", "--large", "10,10",
                    "--search", "1", "--jobs", "1", "--out", path("t1")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<Json> records = jsonl(path("t1") + "/results.jsonl");
  ASSERT_EQ(records.size(), 4U);  // trials 1 and 2, two methods each
  for (const std::size_t k : {2U, 3U}) {
    Json got = records[k];
    EXPECT_EQ(got["target"], Json::array({10, 10}));
    Json direct = solve_record({example_path("paper_map.json"), "--target", "10,10", "--method",
                                got["method"].get<std::string>()});
    got.erase("time_ms");
    direct.erase("time_ms");
    EXPECT_EQ(got, direct);
  }
}

TEST_F(CliTest, Table1SearchLooksAtThatManyTargetsForCoarseBeatingFine) {
  const auto run = [&](const std::string& out, const std::string& search) {
    const ProcessResult r = run_landsite({"experiment", "table1", "--methods", "fine,coarse",
                                          "--search", search, "--jobs", "2", "--out", path(out)});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
  };
  const std::string forty = run("forty", "40");
  EXPECT_NE(forty.find("of 40 uniform targets"), std::string::npos) << forty;
  const std::vector<Json> records = jsonl(path("forty") + "/results.jsonl");
  ASSERT_EQ(records.size(), 6U);  // trials 1, 2 and 3
  // Trial 3's target, solved afresh: coarse is closer than fine there.
  const Json& t = records[4]["target"];
  ASSERT_EQ(records[5]["target"], t);
  const std::string target = fmt::format("{:.17g},{:.17g}", t[0].get<double>(), t[1].get<double>());
  const std::string map = example_path("paper_map.json");
  const Json fine = solve_record({map, "--target", target, "--method", "fine"});
  const Json coarse = solve_record({map, "--target", target, "--method", "coarse"});
  EXPECT_LT(coarse["offset"].get<double>(), fine["offset"].get<double>());
  EXPECT_EQ(records[4]["offset"], fine["offset"]);
  EXPECT_EQ(records[5]["offset"], coarse["offset"]);
  // Fewer targets searched: the note says so.
  EXPECT_NE(run("two", "2").find(" 2 uniform targets"), std::string::npos);
}

TEST_F(CliTest, PaperTakesItsMapsAndSourceLabelFromTheCommandLine) {
  // The two maps swapped: the report names each where it was used.
  const std::string grid = example_path("grid_map.json");
  const std::string map = example_path("paper_map.json");
  const ProcessResult r = run_landsite({"experiment", "paper", "--trials", "5", "--jobs", "2",
                                        "--methods", "exact,circle", "--map", grid, "--grid", map,
                                        "--source-label", "build 1a2b3c", "--out", path("p")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(path("p") + "/results.md");
  EXPECT_NE(md.find("- source: build 1a2b3c\n"), std::string::npos) << md.substr(0, 1500);
  EXPECT_NE(
      md.find("- map: `" + grid + "` (" + std::to_string(load(grid).hazards.size()) + " hazards"),
      std::string::npos)
      << md.substr(0, 1500);
  EXPECT_NE(md.find("On `" + map + "`"), std::string::npos) << md;
  // The Monte Carlo targets are drawn in the region of the map given by --map (10 x 10; the
  // default map is 20 x 20).
  const std::vector<std::string> rows = lines_of(slurp(path("p") + "/montecarlo/trials.csv"));
  ASSERT_EQ(rows.size(), 1U + 5U * 2U);
  ASSERT_EQ(rows[0].rfind("trial,target_x,target_y,", 0), 0U) << rows[0];
  for (std::size_t i = 1; i < rows.size(); ++i) {
    double trial = 0.0, x = 0.0, y = 0.0;
    ASSERT_EQ(std::sscanf(rows[i].c_str(), "%lf,%lf,%lf", &trial, &x, &y), 3) << rows[i];
    EXPECT_LE(std::max(x, y), 10.0) << rows[i];
  }
  // Without a label, no source line.
  const ProcessResult unlabelled =
      run_landsite({"experiment", "paper", "--trials", "5", "--jobs", "2", "--methods",
                    "exact,circle", "--out", path("q")});
  ASSERT_EQ(unlabelled.exit_code, 0) << unlabelled.err;
  EXPECT_EQ(slurp(path("q") + "/results.md").find("- source:"), std::string::npos);
}

}  // namespace
}  // namespace landsite::testing
