#pragma once
// Two runs of the same subtasks compared subtask by subtask: how many
// subtasks one config solved that the other did not, whether that differs
// from chance (McNemar's exact test), and the mean SPL difference with a
// bootstrap interval. Pairing removes the variance between subtasks, so a
// component's gain on a small split can be told from noise (docs/evaluation.md,
// "Paired comparison").
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "stegnav/results/subtask_result.hpp"

namespace stegnav::results {

struct PairedComparison {
  size_t pairs = 0;        // subtasks in both runs (and in the subset)
  size_t gained = 0;       // failed in `before`, succeeded in `after`
  size_t lost = 0;         // succeeded in `before`, failed in `after`
  double mcnemar_p = 1.0;  // exact two-sided binomial test of gained against lost
  double delta_sr = 0.0;   // after minus before, fractions
  double delta_spl = 0.0;
  double delta_spl_low = 0.0;   // 2.5 % and 97.5 % of the paired bootstrap of delta_spl
  double delta_spl_high = 0.0;
};

struct PairedOptions {
  int resamples = 2000;
  std::uint64_t seed = 1;  // the bootstrap's: a table comes out the same every time
};

// Pairs the subtasks by (scene, episode, index); those in one run only are
// left out. `keep` picks the subset (by the `after` run's line); null = all.
PairedComparison compare_paired(const std::vector<SubtaskResult>& before, const std::vector<SubtaskResult>& after,
                                const std::function<bool(const SubtaskResult&)>& keep = nullptr,
                                const PairedOptions& options = {});

// P(min(X, n - X) <= min(gained, lost)) for X ~ Binomial(n, 1/2), n = gained + lost,
// capped at 1: McNemar's exact test. 1 when n = 0.
double mcnemar_exact_p(size_t gained, size_t lost);

}  // namespace stegnav::results
