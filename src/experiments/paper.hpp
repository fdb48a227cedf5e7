#pragma once
// The numbers the paper reports (Nelson & Schaub, Sec. IV), to print beside ours. All offsets
// are in % of D_sr; the paper's map is 20 x 20 units with 14 hazards (our examples/paper_map.json
// is a map built to that description, not the paper's own, which is not published).

namespace landsite::experiments::paper {

inline constexpr int kTrials = 1000;           ///< Sec. IV.C
inline constexpr double kCoarseMeanPct = 6.3;  ///< Fig. 9a, trials with a solution
inline constexpr double kCoarseMaxPct = 29.3;  ///< Fig. 9a
inline constexpr double kFineMeanPct = 4.7;    ///< Fig. 9b
inline constexpr double kFineMaxPct = 24.3;    ///< Fig. 9b
inline constexpr int kCoarseFailures = 32;     ///< Sec. IV.D, of 1000
inline constexpr int kFineFailures = 0;        ///< Sec. IV.D
/// Fig. 10b: fine minus coarse offset, mean and most negative.
inline constexpr double kFineMinusCoarseMeanPct = -1.8;
inline constexpr double kFineMinusCoarseMinPct = -18.9;
/// Fig. 10a: 100 (t_fine / t_coarse - 1), mean, min and max.
inline constexpr double kTimeIncreaseMeanPct = 25.04;
inline constexpr double kTimeIncreaseMinPct = -43.84;
inline constexpr double kTimeIncreaseMaxPct = 94.37;
/// Sec. IV.C as printed: "the average solving time for the fine set and coarse set is 27.8 and
/// 36.7 s, respectively", which contradicts fine being 25% slower; the two are likely swapped.
inline constexpr double kFineMeanTimeS = 27.8;
inline constexpr double kCoarseMeanTimeS = 36.7;

/// Table 1: the three hand-picked trials (their targets are not given in the paper).
struct Table1Row {
  int trial;
  double fine_pct;
  double coarse_pct;
};
inline constexpr Table1Row kTable1[] = {{1, 6.083, 7.387}, {2, 5.331, 21.161}, {3, 7.449, 4.927}};

}  // namespace landsite::experiments::paper
