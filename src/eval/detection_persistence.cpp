#include "detection_persistence.hpp"

#include <cmath>
#include <map>

#include "stegnav/core/error.hpp"

namespace stegnav::eval {
namespace {

// one sighting of an instance in a sequence
struct Sighting {
  double area_px = 0.0;  // its box's area
  int size_bin = 0;      // its half-octave of frame share (size_bin_of)
  ObjectOutcome outcome = ObjectOutcome::right;
};

// per size bin: truth boxes and those with the outcome
using BinRates = std::map<int, std::pair<long, long>>;

bool similar_size(double a, double b) {
  return b >= kSimilarAreaMinRatio * a && b <= kSimilarAreaMaxRatio * a;
}

double box_area_px(const Box2i& box) { return static_cast<double>(box.width_px()) * box.height_px(); }

// floor(2 log2(share of the frame)): bins of a factor sqrt(2) in area
int size_bin_of(const Box2i& box, const ScoredView& view) {
  const double share = box_area_px(box) / (static_cast<double>(view.width_px) * view.height_px);
  return share > 0.0 ? static_cast<int>(std::floor(2.0 * std::log2(share))) : -1000;
}

// the share of truth boxes of each size bin with the outcome, over all views
BinRates rates_by_size(const std::vector<ScoredView>& views, const std::vector<std::vector<ObjectOutcome>>& outcomes,
                       ObjectOutcome outcome) {
  BinRates rates;
  for (size_t v = 0; v < views.size(); ++v) {
    for (size_t t = 0; t < views[v].truth.size(); ++t) {
      if (views[v].truth[t].ignored) continue;
      std::pair<long, long>& bin = rates[size_bin_of(views[v].truth[t].box, views[v])];
      ++bin.first;
      bin.second += outcomes[v][t] == outcome;
    }
  }
  return rates;
}

// the counts of one instance's sightings in one sequence, in view order
void count_sightings(const std::vector<Sighting>& sightings, ObjectOutcome outcome, const BinRates& rates,
                     PersistenceScore* score) {
  for (size_t i = 0; i < sightings.size(); ++i) {
    const bool now = sightings[i].outcome == outcome;
    ++score->occurrences;
    score->outcomes += now;
    // the next view that sees it at a similar size
    size_t next = i + 1;
    while (next < sightings.size() && !similar_size(sightings[i].area_px, sightings[next].area_px)) ++next;
    if (next == sightings.size()) continue;
    const bool again = sightings[next].outcome == outcome;
    ++score->all_pairs;
    score->all_pairs_next += again;
    if (!now) continue;
    ++score->pairs;
    score->repeated += again;
    const std::pair<long, long>& bin = rates.at(sightings[next].size_bin);
    score->expected_repeated += static_cast<double>(bin.second) / static_cast<double>(bin.first);
  }
}

}  // namespace

void count_persistence(const std::vector<ScoredView>& views, const std::vector<std::vector<ObjectOutcome>>& outcomes,
                       ObjectOutcome outcome, PersistenceScore* score) {
  STEGNAV_CHECK(outcomes.size() == views.size(), "an outcome list per view");
  const BinRates rates = rates_by_size(views, outcomes, outcome);
  size_t begin = 0;
  while (begin < views.size()) {
    // one sequence: consecutive views with its number
    size_t end = begin;
    std::map<std::uint32_t, std::vector<Sighting>> by_instance;
    for (; end < views.size() && views[end].sequence == views[begin].sequence; ++end) {
      for (size_t t = 0; t < views[end].truth.size(); ++t) {
        const TruthBox& truth = views[end].truth[t];
        if (truth.ignored) continue;
        by_instance[truth.instance].push_back(
            {box_area_px(truth.box), size_bin_of(truth.box, views[end]), outcomes[end][t]});
      }
    }
    for (const auto& [instance, sightings] : by_instance) count_sightings(sightings, outcome, rates, score);
    begin = end;
  }
}

}  // namespace stegnav::eval
