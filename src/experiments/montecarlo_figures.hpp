#pragma once
// The figures of a Monte Carlo run (PNG, through plots.hpp and render): offsets per method
// (paper Fig. 9), paired differences (Fig. 10), gaps to the optimum, where methods failed
// (Sec. IV.D), and the most telling trials drawn (Fig. 8).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/summary.hpp"
#include "experiments/trials.hpp"
#include "landsite/expected.hpp"
#include "landsite/scenario.hpp"

namespace landsite::experiments {

/// Colour of a method in every figure (0xRRGGBB).
unsigned method_colour(Method method) noexcept;

/// A written figure and the caption a report shows under it.
struct Figure {
  std::string file;  ///< relative to the folder
  std::string caption;
};

/// Writes offsets.png, paired_A_B.png per pair, gaps.png (when exact ran) and failures.png
/// (when some trial got no pose) into `folder`.
Expected<std::vector<Figure>> write_monte_carlo_figures(const Scenario& scenario,
                                                        const TrialGrid& grid,
                                                        const Summary& summary,
                                                        const std::filesystem::path& folder);

/// A trial worth drawing, and why.
struct TellingTrial {
  std::size_t trial = 0;
  std::string why;
};

/// The most telling trials, at most `max_count`, each once: the extremes of every paired
/// difference (the first pair first), each method's largest gap to the certified optimum, and
/// one trial per method where it found no pose but another method did.
std::vector<TellingTrial> telling_trials(const TrialGrid& grid, const Summary& summary,
                                         std::size_t max_count);

/// Draws each of `trials` into trial_NNNN.png in `folder` (every method's footprint with its
/// true rotation and enclosing circle) and returns the Markdown that shows them.
Expected<std::string> draw_telling_trials(const Scenario& scenario, const TrialGrid& grid,
                                          const std::vector<TellingTrial>& trials,
                                          const std::filesystem::path& folder);

}  // namespace landsite::experiments
