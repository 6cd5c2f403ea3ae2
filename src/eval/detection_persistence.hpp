#pragma once
// Whether a bad outcome of an object (a miss, a wrong label) repeats in its
// next view: the later view of the same sequence that sees the same instance
// at a similar apparent size (detection_scoring.hpp's area ratio range).
#include <vector>

#include "stegnav/eval/detection_scoring.hpp"

namespace stegnav::eval {

// What happened to one truth box at the operating point (IoU 0.5, any label).
enum class ObjectOutcome { right, wrong_label, missed };

// Adds the counts of `outcome` to *score. `outcomes[v][t]` is the outcome of
// truth box t of view v; ignored truth boxes are left out.
void count_persistence(const std::vector<ScoredView>& views, const std::vector<std::vector<ObjectOutcome>>& outcomes,
                       ObjectOutcome outcome, PersistenceScore* score);

}  // namespace stegnav::eval
