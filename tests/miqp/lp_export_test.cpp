// The CPLEX LP export (lp_export.hpp), read back by a small independent parser: the sections,
// the sizes as the paper states them, every row against the Eigen matrices of Eq. 13, and the
// branch and bound's own answer as a feasible point of the exported problem with the same cost.

#include "miqp/lp_export.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "miqp/branch_and_bound.hpp"
#include "miqp/formulation.hpp"
#include "support/miqp_scenarios.hpp"

namespace landsite {
namespace {

using test::options_for;
using Terms = std::map<std::string, double>;

struct LpRow {
  Terms terms;
  bool greater = true;  // >= rhs, else <= rhs
  double rhs = 0.0;
};

struct LpFile {
  Terms linear;     // objective, linear part
  Terms quadratic;  // objective, inside [ ] / 2: "x ^ 2" -> coefficient
  std::map<std::string, LpRow> rows;
  std::map<std::string, std::pair<double, double>> bounds;
  std::set<std::string> binaries;
  bool ended = false;
  std::size_t longest_line = 0;
};

// "c1 a + c2 b - c3 c" (each term: sign, number, name; names may be "x ^ 2").
Terms parse_terms(const std::string& text) {
  Terms out;
  std::istringstream in(text);
  std::string tok;
  double sign = 1.0;
  while (in >> tok) {
    if (tok == "+") {
      sign = 1.0;
      continue;
    }
    if (tok == "-") {
      sign = -1.0;
      continue;
    }
    const double coef = std::stod(tok);
    std::string name;
    in >> name;
    std::streampos pos = in.tellg();
    std::string next;
    if (in >> next && next == "^") {
      std::string power;
      in >> power;
      name += " ^ " + power;
    } else {
      in.clear();
      in.seekg(pos);
    }
    out[name] += sign * coef;
    sign = 1.0;
  }
  return out;
}

LpFile parse_lp(const std::string& text) {
  LpFile f;
  std::istringstream in(text);
  std::string line;
  std::string section;
  while (std::getline(in, line)) {
    f.longest_line = std::max(f.longest_line, line.size());
    if (line.empty() || line[0] == '\\') continue;
    if (line == "Minimize" || line == "Subject To" || line == "Bounds" || line == "Binaries") {
      section = line;
      continue;
    }
    if (line == "End") {
      f.ended = true;
      continue;
    }
    if (section == "Minimize") {
      const auto colon = line.find(':');
      const auto open = line.find('[');
      const auto close = line.find(']');
      f.linear = parse_terms(line.substr(colon + 1, open - colon - 1));
      // The linear part ends with "+" before the bracket; parse_terms ignores a lone sign.
      f.quadratic = parse_terms(line.substr(open + 1, close - open - 1));
      EXPECT_NE(line.find("] / 2", close), std::string::npos);
    } else if (section == "Subject To") {
      const auto colon = line.find(':');
      const std::string name = line.substr(1, colon - 1);
      std::string rest = line.substr(colon + 1);
      LpRow row;
      auto sense = rest.find(">=");
      row.greater = sense != std::string::npos;
      if (!row.greater) sense = rest.find("<=");
      row.terms = parse_terms(rest.substr(0, sense));
      row.rhs = std::stod(rest.substr(sense + 2));
      EXPECT_TRUE(f.rows.emplace(name, row).second) << "duplicate row " << name;
    } else if (section == "Bounds") {
      std::istringstream b(line);
      std::string lo, le1, var, le2, hi;
      b >> lo >> le1 >> var >> le2 >> hi;
      EXPECT_EQ(le1, "<=");
      EXPECT_EQ(le2, "<=");
      f.bounds[var] = {std::stod(lo), std::stod(hi)};
    } else if (section == "Binaries") {
      std::istringstream b(line);
      std::string var;
      b >> var;
      f.binaries.insert(var);
    }
  }
  return f;
}

std::string binary_name(const MiqpInstance& inst, std::size_t b) {
  const MiqpBinary& bin = inst.binaries[b];
  const MiqpPair& p = inst.pairs[bin.pair];
  return "eps_h" + std::to_string(p.piece) + "_k" + std::to_string(p.hazard) + "_" +
         std::to_string(bin.beta);
}

// Every row of the file against the matrices: row i of Eq. 10c is sat_..._lo (>= l_i) and
// sat_..._hi (<= u_i) with the coefficients of A_i.
void check_against_matrices(const MiqpInstance& inst, const LpFile& f) {
  const MiqpMatrices m = assemble_matrices(inst);
  std::vector<std::string> var{"x", "y", "theta"};
  for (std::size_t b = 0; b < inst.binaries.size(); ++b) var.push_back(binary_name(inst, b));
  std::size_t rows_checked = 0;
  for (Eigen::Index i = 3; i < m.constraints(); ++i) {
    std::string name;
    if (i < 3 + static_cast<Eigen::Index>(inst.rows.size())) {
      const MiqpRow& row = inst.rows[static_cast<std::size_t>(i - 3)];
      name = "sat" + binary_name(inst, row.binary).substr(3);
      if (inst.vertex_form) name += "_v" + std::to_string(row.vertex);
    } else {
      const MiqpPair& p =
          inst.pairs[static_cast<std::size_t>(i - 3 - static_cast<Eigen::Index>(inst.rows.size()))];
      name = "pick_h" + std::to_string(p.piece) + "_k" + std::to_string(p.hazard);
    }
    Terms want;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(m.a, i); it; ++it) {
      if (it.value() != 0.0) want[var[static_cast<std::size_t>(it.col())]] = it.value();
    }
    for (const char* side : {"_lo", "_hi"}) {
      const auto found = f.rows.find(name + side);
      ASSERT_NE(found, f.rows.end()) << name << side;
      EXPECT_EQ(found->second.terms, want) << name << side;  // %.17g: exact round trip
      EXPECT_EQ(found->second.greater, std::string(side) == "_lo");
      EXPECT_EQ(found->second.rhs, std::string(side) == "_lo" ? m.l(i) : m.u(i));
      ++rows_checked;
    }
  }
  EXPECT_EQ(rows_checked, f.rows.size());
  EXPECT_EQ(f.linear.at("x"), m.c(0));
  EXPECT_EQ(f.linear.at("y"), m.c(1));
  EXPECT_EQ(f.quadratic.at("x ^ 2"), inst.weights.x);
  EXPECT_EQ(f.quadratic.at("y ^ 2"), inst.weights.y);
  EXPECT_EQ(f.bounds.at("x"), (std::pair{inst.lo.x, inst.hi.x}));
  EXPECT_EQ(f.bounds.at("y"), (std::pair{inst.lo.y, inst.hi.y}));
  EXPECT_EQ(f.bounds.at("theta"), (std::pair{inst.lo.t, inst.hi.t}));
}

TEST(LpExport, CoarseFileHasThePaperSizesAndTheMatrices) {
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  std::vector<std::uint32_t> hz(s.hazards.size());
  for (std::uint32_t k = 0; k < hz.size(); ++k) hz[k] = k;
  MiqpInstance inst;
  build_instance(g, options_for(s, SearchSet::kCoarse, 0.6), hz, inst);
  const LpFile f = parse_lp(to_cplex_lp(inst, "paper map"));
  EXPECT_TRUE(f.ended);
  EXPECT_LE(f.longest_line, 510u);  // CPLEX truncates longer lines
  EXPECT_EQ(f.binaries.size(), 4 * s.lander.size() * s.hazards.size());  // 4 H K
  for (const std::string& b : f.binaries) {
    // LP format reads "e" followed by a digit or "e" as an exponent, not a name.
    ASSERT_FALSE(b.size() > 1 && (b[0] == 'e' || b[0] == 'E') &&
                 (std::isdigit(static_cast<unsigned char>(b[1])) || b[1] == 'e'));
  }
  check_against_matrices(inst, f);
}

TEST(LpExport, FreeTextInTheTitleCannotEndTheComment) {
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  std::vector<std::uint32_t> hz{0, 1};
  MiqpInstance inst;
  build_instance(g, options_for(s, SearchSet::kCoarse, 0.0), hz, inst);
  const std::string evil = "map\nSubject To\n bad: x >= 1\r\nEnd\n\\ \x01\xc3\xa9";
  const std::string text = to_cplex_lp(inst, evil);
  // One comment line holds the whole title, escaped; the file parses as without it.
  const std::string title =
      "\\ map\\x0aSubject To\\x0a bad: x >= 1\\x0d\\x0aEnd\\x0a\\\\ "
      "\\x01\\xc3\\xa9\n";
  EXPECT_NE(text.find("\n" + title), std::string::npos) << text.substr(0, 400);
  // The sections appear once each, where the writer put them.
  EXPECT_EQ(text.find("\nSubject To\n"), text.rfind("\nSubject To\n"));
  EXPECT_EQ(text.find("\nEnd\n"), text.size() - 5);
  const LpFile f = parse_lp(text);
  EXPECT_EQ(f.rows.count("bad"), 0u);
  check_against_matrices(inst, f);
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    EXPECT_TRUE(byte == '\n' || (byte >= 0x20 && byte < 0x7f)) << int{byte};
  }
}

TEST(LpExport, FineAndVertexFormsMatchTheMatrices) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 6; ++trial) {
    const Scenario s = test::small_scenario(rng, 2, 3, 5);
    const MiqpGeometry g = preprocess(s);
    std::vector<std::uint32_t> hz{0, 1, 2};
    FormulationOptions o = options_for(s, SearchSet::kFine, 0.4 * trial);
    o.vertex_form = trial % 2 == 1;
    o.complete_axes = trial >= 4;
    MiqpInstance inst;
    build_instance(g, o, hz, inst);
    check_against_matrices(inst, parse_lp(to_cplex_lp(inst, "small")));
  }
}

// The value of a row's left-hand side at a point.
double eval(const Terms& t, const std::map<std::string, double>& at) {
  double v = 0.0;
  for (const auto& [name, coef] : t) v += coef * at.at(name);
  return v;
}

TEST(LpExport, TheBranchAndBoundAnswerIsFeasibleForTheFileWithTheSameCost) {
  // Binaries: eps_b = 1 exactly when b's rows hold at z with eps_b = 1. Rows of binaries left
  // at 0 were inactive at the leaf (their active rows fail), and every row holds with its upper
  // bound u + D once eps = 1, so this assignment satisfies Eq. 10c-d.
  const Scenario s = test::example("paper_map");
  const MiqpGeometry g = preprocess(s);
  std::vector<std::uint32_t> hz(s.hazards.size());
  for (std::uint32_t k = 0; k < hz.size(); ++k) hz[k] = k;
  for (SearchSet set : {SearchSet::kCoarse, SearchSet::kFine}) {
    MiqpInstance inst;
    build_instance(g, options_for(s, set, 0.0), hz, inst);
    BranchAndBound bnb;
    const BnbResult r = bnb.run(inst, BnbSettings{});
    ASSERT_TRUE(r.found);
    std::map<std::string, double> at{{"x", r.z.x}, {"y", r.z.y}, {"theta", r.z.t}};
    for (std::size_t b = 0; b < inst.binaries.size(); ++b) {
      bool holds = true;
      for (std::uint32_t k = inst.binaries[b].row_begin; k < inst.binaries[b].row_end; ++k) {
        const MiqpRow& row = inst.rows[k];
        if (dot(row.a, r.z) - inst.big_m < row.l - 1e-9) holds = false;
      }
      at[binary_name(inst, b)] = holds ? 1.0 : 0.0;
    }
    const LpFile f = parse_lp(to_cplex_lp(inst, "paper map"));
    for (const auto& [name, row] : f.rows) {
      const double v = eval(row.terms, at);
      if (row.greater) {
        EXPECT_GE(v, row.rhs - 1e-9) << name;
      } else {
        EXPECT_LE(v, row.rhs + 1e-9) << name;
      }
    }
    // Objective + the constant in the header comment = 1/2 offset^2 = the B&B's cost.
    const MiqpMatrices m = assemble_matrices(inst);
    const double objective = eval(f.linear, at) + 0.5 * (f.quadratic.at("x ^ 2") * r.z.x * r.z.x +
                                                         f.quadratic.at("y ^ 2") * r.z.y * r.z.y);
    EXPECT_NEAR(objective + m.objective_constant, r.cost, 1e-9);
  }
}

}  // namespace
}  // namespace landsite
