#pragma once
// Eq. 13 in CPLEX LP format, so that Gurobi, CPLEX, SCIP (or any MIQP solver reading LP files)
// can solve the same problem as the branch and bound:
//
//   Minimize   obj: c' z + [ z' Q z ] / 2            (Eq. 13a; the constant 1/2 L'QL is left
//                                                   out and given in a comment)
//   Subject To every row of Eq. 10c and Eq. 10d, each range l <= a z <= u written as two
//              rows NAME_lo (>= l) and NAME_hi (<= u), since LP format has no portable range row
//   Bounds     Eq. 10a-b (the identity block of Eq. 12)
//   Binaries   every eps (Eq. 13c)
//
// Names: variables x, y, theta (theta_F/R; heading = theta_R/S - theta) and
// eps_h<piece>_k<hazard>_<beta>; rows sat_h<piece>_k<hazard>_<beta>[_v<vertex>] (Eq. 10c) and
// pick_h<piece>_k<hazard> (Eq. 10d).

#include <string>
#include <string_view>

#include "miqp/formulation.hpp"

namespace landsite {

/// The LP text of Eq. 13 for `instance`; `title` (free text: a scenario name, a path) goes into
/// the header comment through lp_comment_text.
std::string to_cplex_lp(const MiqpInstance& instance, std::string_view title);

/// `text` made safe for one LP comment line: a comment runs from `\` to the end of the line, so
/// a line break in a scenario name would end it and let the rest be read as LP sections
/// (`Subject To` ... `End`). Printable ASCII stays, `\` becomes `\\`, every other byte (line
/// breaks, control characters, bytes of UTF-8 sequences, which not every LP reader accepts)
/// becomes `\xNN`.
std::string lp_comment_text(std::string_view text);

}  // namespace landsite
