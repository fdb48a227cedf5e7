// Eq. 13 in CPLEX LP format (lp_export.hpp). Written from the assembled Eigen matrices, so that
// the file is exactly the problem that assemble_matrices() describes.

#include "miqp/lp_export.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

namespace landsite {
namespace {

// 17 significant digits: every double survives the round trip through the text.
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Appends " + c name" / " - c name", or "c name" / "- c name" for the first term.
void term(std::string& out, bool& first, double coef, const std::string& name) {
  if (first) {
    if (coef < 0.0) out += "- ";
  } else {
    out += coef < 0.0 ? " - " : " + ";
  }
  out += num(std::abs(coef));
  out += ' ';
  out += name;
  first = false;
}

}  // namespace

std::string lp_comment_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (byte == '\\') {
      out += "\\\\";
    } else if (byte >= 0x20 && byte < 0x7f) {
      out += ch;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", byte);
      out += buf;
    }
  }
  return out;
}

std::string to_cplex_lp(const MiqpInstance& inst, std::string_view title) {
  const MiqpMatrices mat = assemble_matrices(inst);
  const auto n_rows = static_cast<Eigen::Index>(inst.rows.size());
  const auto n_pairs = static_cast<Eigen::Index>(inst.pairs.size());

  // Names (lp_export.hpp). "eps_" and not "e_": LP format reads e followed by a digit as an
  // exponent.
  std::vector<std::string> var(static_cast<std::size_t>(mat.variables()));
  var[0] = "x";
  var[1] = "y";
  var[2] = "theta";
  const auto pair_tag = [&inst](std::uint32_t p) {
    const MiqpPair& pair = inst.pairs[p];
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    std::string tag = "h";
    tag += std::to_string(pair.piece);
    tag += "_k";
    tag += std::to_string(pair.hazard);
    return tag;
  };
  for (std::size_t b = 0; b < inst.binaries.size(); ++b) {
    const MiqpBinary& bin = inst.binaries[b];
    var[3 + b] = "eps_" + pair_tag(bin.pair) + "_" + std::to_string(bin.beta);
  }
  std::vector<std::string> row_name(static_cast<std::size_t>(mat.constraints()));
  for (Eigen::Index r = 0; r < n_rows; ++r) {
    const MiqpRow& row = inst.rows[static_cast<std::size_t>(r)];
    const MiqpBinary& bin = inst.binaries[row.binary];
    std::string name = "sat_" + pair_tag(bin.pair) + "_" + std::to_string(bin.beta);
    if (inst.vertex_form) name += "_v" + std::to_string(row.vertex);
    row_name[static_cast<std::size_t>(3 + r)] = std::move(name);
  }
  for (Eigen::Index p = 0; p < n_pairs; ++p) {
    row_name[static_cast<std::size_t>(3 + n_rows + p)] =
        "pick_" + pair_tag(static_cast<std::uint32_t>(p));
  }

  std::string out;
  out.reserve(static_cast<std::size_t>(120 * mat.constraints() + 1024));
  out += "\\ landsite: the MIQP of Nelson & Schaub, Eq. 13\n";
  out += "\\ " + lp_comment_text(title) + "\n";
  out += "\\ search set: ";
  out += inst.search_set == SearchSet::kCoarse ? "coarse (+/- the S axes)" : "fine (face normals)";
  out += inst.vertex_form ? ", vertex form" : ", paper form";
  out += "; reference angle theta_R/S = " + num(inst.theta_ref_rad * 180.0 / kPi) +
         " deg; heading = theta_R/S - theta (radians)\n";
  out += "\\ D_i = " + num(inst.big_m) + ", D_sr = " + num(inst.upper_bound) + "\n";
  out += "\\ variables: " + std::to_string(mat.variables()) + " (3 continuous, " +
         std::to_string(inst.binaries.size()) + " binary); rows: " + std::to_string(n_rows) +
         " of Eq. 10c, " + std::to_string(n_pairs) +
         " of Eq. 10d, each range written as two rows\n";
  out += "\\ objective constant left out: 1/2 L'QL = " + num(mat.objective_constant) +
         " (objective + constant = 1/2 weighted offset^2)\n";

  out += "Minimize\n obj: ";
  bool first = true;
  for (Eigen::Index j = 0; j < mat.variables(); ++j) {
    if (mat.c(j) != 0.0) term(out, first, mat.c(j), var[static_cast<std::size_t>(j)]);
  }
  if (first) term(out, first, 0.0, "x");
  out += " + [ ";
  bool qfirst = true;
  for (int k = 0; k < mat.q.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(mat.q, k); it; ++it) {
      if (it.row() > it.col() || it.value() == 0.0) continue;
      const std::string& vi = var[static_cast<std::size_t>(it.row())];
      const std::string& vj = var[static_cast<std::size_t>(it.col())];
      if (it.row() == it.col()) {
        term(out, qfirst, it.value(), vi + " ^ 2");
      } else {
        term(out, qfirst, 2.0 * it.value(), vi + " * " + vj);  // Q symmetric
      }
    }
  }
  out += " ] / 2\nSubject To\n";
  for (Eigen::Index i = 3; i < mat.constraints(); ++i) {
    std::string expr;
    bool efirst = true;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(mat.a, i); it; ++it) {
      if (it.value() != 0.0) {
        term(expr, efirst, it.value(), var[static_cast<std::size_t>(it.col())]);
      }
    }
    const std::string& name = row_name[static_cast<std::size_t>(i)];
    if (std::isfinite(mat.l(i))) out += " " + name + "_lo: " + expr + " >= " + num(mat.l(i)) + "\n";
    if (std::isfinite(mat.u(i))) out += " " + name + "_hi: " + expr + " <= " + num(mat.u(i)) + "\n";
  }
  out += "Bounds\n";
  for (Eigen::Index j = 0; j < 3; ++j) {
    out += " " + num(mat.l(j)) + " <= " + var[static_cast<std::size_t>(j)] +
           " <= " + num(mat.u(j)) + "\n";
  }
  out += "Binaries\n";
  for (std::size_t b = 0; b < inst.binaries.size(); ++b) out += " " + var[3 + b] + "\n";
  out += "End\n";
  return out;
}

}  // namespace landsite
