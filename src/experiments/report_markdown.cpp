#include "experiments/report_markdown.hpp"

#include <fmt/format.h>

#include <cmath>

namespace landsite::experiments {

std::string format_fixed(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "-";
}

std::string summary_tables_markdown(const Summary& s) {
  std::string md;
  md +=
      "| method | with pose | optimal | no solution | infeasible | mean offset % | median % | "
      "max % | mean time ms | median ms | p95 ms |\n"
      "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const MethodSummary& m : s.methods) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                      to_string(m.method), m.with_pose, m.optimal, m.no_solution, m.infeasible,
                      format_fixed(m.offset_pct.mean), format_fixed(m.offset_pct.median),
                      format_fixed(m.offset_pct.max), format_fixed(m.time_ms.mean),
                      format_fixed(m.time_ms.median), format_fixed(m.time_ms.p95));
  }
  if (!s.paired.empty()) {
    md +=
        "\nPaired, trial by trial, over the trials where both methods found a pose (a - b: "
        "negative means a is closer; time increase 100 (t_a / t_b - 1), the paper's Fig. 10):\n\n"
        "| a - b | both | a closer | b closer | ties | only a | only b | mean diff % | median % | "
        "min % | max % | mean time increase % | median % | min % | max % |\n"
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
        "| ---: | ---: |\n";
    for (const PairedSummary& p : s.paired) {
      md += fmt::format(
          "| {} - {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
          to_string(p.a), to_string(p.b), p.both, p.a_closer, p.b_closer, p.ties, p.only_a,
          p.only_b, format_fixed(p.offset_diff_pct.mean), format_fixed(p.offset_diff_pct.median),
          format_fixed(p.offset_diff_pct.min), format_fixed(p.offset_diff_pct.max),
          format_fixed(p.time_increase_pct.mean, 1), format_fixed(p.time_increase_pct.median, 1),
          format_fixed(p.time_increase_pct.min, 1), format_fixed(p.time_increase_pct.max, 1));
    }
  }
  if (!s.gaps.empty()) {
    md += fmt::format(
        "\nGap to the certified optimum (method exact, trials where it proved optimality; "
        "\"at optimum\": within {:g}% of D_sr):\n\n"
        "| method | certified | compared | at optimum | no pose where one exists | mean gap % | "
        "median % | p95 % | max % | below exact's bound |\n"
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n",
        s.tie_tolerance_pct);
    for (const GapSummary& g : s.gaps) {
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                        to_string(g.method), g.certified, g.compared, g.at_optimum, g.missed,
                        format_fixed(g.gap_pct.mean), format_fixed(g.gap_pct.median),
                        format_fixed(g.gap_pct.p95), format_fixed(g.gap_pct.max), g.below_bound);
    }
  }
  return md;
}

std::string settings_markdown(const SolveSettings& s) {
  std::string md;
  const MiqpSettings m = s.miqp_or_default();
  md += fmt::format("- sweep: {} headings\n", s.headings_or_default());
  md += fmt::format("- time limit per solve: {:g} s\n", s.time_limit_or_default());
  md += fmt::format("- optimality tolerance: {:g} of D_sr\n", s.tolerance_or_default());
  md += fmt::format("- hazard margin: {:g}\n", s.margin);
  md += fmt::format("- circle radius: {}\n", s.footprint_radius
                                                 ? fmt::format("{:g}", *s.footprint_radius)
                                                 : std::string("the lander's enclosing radius"));
  md += fmt::format(
      "- MIQP (fine, coarse): {} reference angles{}, Lambda = {:g} x tree depth, zeta = {:g}, "
      "tau = {:g}, big-M D_i = {}, axes {}, constraint form {}, pruning {}\n",
      m.reference_angles,
      m.reference_angle_deg ? fmt::format(" (only {:g} deg)", *m.reference_angle_deg)
                            : std::string(),
      m.iteration_factor, m.zeta, m.tau,
      m.big_m ? fmt::format("{:g}", *m.big_m) : std::string("D_sr"),
      m.complete_axes ? "complete (with the lander's normals)" : "paper",
      m.vertex_form ? "vertex" : "paper", m.prune ? "on" : "off");
  return md;
}

}  // namespace landsite::experiments
