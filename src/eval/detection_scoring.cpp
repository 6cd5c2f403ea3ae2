#include "stegnav/eval/detection_scoring.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>

#include "stegnav/core/error.hpp"
#include "detection_persistence.hpp"

namespace stegnav::eval {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kIouThresholds = 10;  // 0.5, 0.55, ..., 0.95 (COCO's)

double ratio(long part, long whole) { return whole > 0 ? static_cast<double>(part) / whole : kNaN; }

double box_area(const Box2i& b) { return b.empty() ? 0.0 : static_cast<double>(b.width_px()) * b.height_px(); }

// the mean AP of the categories `take` accepts
template <typename Take>
ApSummary mean_ap(const std::vector<CategoryScore>& categories, Take take) {
  ApSummary s;
  for (const CategoryScore& c : categories) {
    if (!take(c)) continue;
    ++s.categories;
    s.ap50 += c.ap50;
    s.ap += c.ap;
  }
  s.ap50 = s.categories > 0 ? s.ap50 / s.categories : kNaN;
  s.ap = s.categories > 0 ? s.ap / s.categories : kNaN;
  return s;
}

// per category: the outcomes of its detections over all views at one IoU
// threshold, most confident first (ties: view order, then list order)
std::map<std::string, std::vector<bool>> ranked_outcomes(const std::vector<ScoredView>& views, double iou_threshold) {
  struct Ranked {
    float confidence;
    bool matched;
  };
  std::map<std::string, std::vector<Ranked>> by_category;
  for (const ScoredView& view : views) {
    const ViewMatch match = match_view(view, iou_threshold, LabelRule::same_category);
    for (size_t d = 0; d < view.detections.size(); ++d) {
      const int t = match.truth_of_detection[d];
      if (t >= 0 && view.truth[static_cast<size_t>(t)].ignored) continue;
      by_category[view.detections[d].category].push_back({view.detections[d].confidence, t >= 0});
    }
  }
  std::map<std::string, std::vector<bool>> out;
  for (auto& [category, ranked] : by_category) {
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const Ranked& a, const Ranked& b) { return a.confidence > b.confidence; });
    std::vector<bool>& outcomes = out[category];
    for (const Ranked& r : ranked) outcomes.push_back(r.matched);
  }
  return out;
}

// truth counts and view shares by category (those with truth only)
std::vector<CategoryScore> categories_with_truth(const std::vector<ScoredView>& views) {
  std::map<std::string, CategoryScore> by_name;
  for (const ScoredView& view : views) {
    std::map<std::string, bool> in_view;
    for (const TruthBox& t : view.truth) {
      if (t.ignored) continue;
      CategoryScore& c = by_name[t.category];
      c.category = t.category;
      ++c.truth;
      if (!in_view[t.category]) ++c.views_with;
      in_view[t.category] = true;
    }
  }
  std::vector<CategoryScore> out;
  for (auto& [name, c] : by_name) {
    c.view_share = static_cast<double>(c.views_with) / static_cast<double>(views.size());
    c.frequency = frequency_bucket(c.view_share);
    out.push_back(c);
  }
  return out;
}

// AP50 and AP@[.5:.95] of every category with truth
void score_categories(const std::vector<ScoredView>& views, std::vector<CategoryScore>* categories) {
  for (int k = 0; k < kIouThresholds; ++k) {
    const double threshold = 0.5 + 0.05 * k;
    const std::map<std::string, std::vector<bool>> ranked = ranked_outcomes(views, threshold);
    for (CategoryScore& c : *categories) {
      const auto it = ranked.find(c.category);
      const double ap = it == ranked.end() ? 0.0 : interpolated_ap(it->second, c.truth);
      if (k == 0) c.ap50 = ap;
      c.ap += ap / kIouThresholds;
    }
  }
}

// precision and recall by size, same label at IoU 0.5, at the operating point
void score_sizes(const std::vector<ScoredView>& views, float min_confidence, DetectionScores* s) {
  for (const ScoredView& view : views) {
    const ViewMatch match = match_view(view, 0.5, LabelRule::same_category, min_confidence);
    for (size_t t = 0; t < view.truth.size(); ++t) {
      if (view.truth[t].ignored) continue;
      const bool found = match.detection_of_truth[t] >= 0;
      for (SizeScore* size : {&s->by_size[static_cast<size_t>(size_bucket(view.truth[t].box, view.width_px, view.height_px))],
                              &s->all_sizes}) {
        ++size->truth;
        size->truth_found += found;
      }
    }
    for (size_t d = 0; d < view.detections.size(); ++d) {
      const int t = match.truth_of_detection[d];
      if (t == -2 || (t >= 0 && view.truth[static_cast<size_t>(t)].ignored)) continue;
      const Box2i& box = view.detections[d].box;
      for (SizeScore* size : {&s->by_size[static_cast<size_t>(size_bucket(box, view.width_px, view.height_px))],
                              &s->all_sizes}) {
        ++size->detections;
        size->detections_right += t >= 0;
      }
    }
  }
}

// label accuracy and false positives (any label at IoU 0.5), and each truth
// box's outcome for the persistence counts
std::vector<std::vector<ObjectOutcome>> score_labels(const std::vector<ScoredView>& views, float min_confidence,
                                                     DetectionScores* s) {
  std::vector<std::vector<ObjectOutcome>> outcomes(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    const ScoredView& view = views[v];
    const ViewMatch match = match_view(view, 0.5, LabelRule::any_category, min_confidence);
    for (size_t d = 0; d < view.detections.size(); ++d) {
      const int t = match.truth_of_detection[d];
      if (t == -2) continue;
      ++s->detections_used;
      if (t == -1) {
        ++s->false_positives;
      } else if (!view.truth[static_cast<size_t>(t)].ignored) {
        ++s->label_matches;
        s->label_right += view.detections[d].category == view.truth[static_cast<size_t>(t)].category;
      }
    }
    outcomes[v].resize(view.truth.size(), ObjectOutcome::right);
    for (size_t t = 0; t < view.truth.size(); ++t) {
      const int d = match.detection_of_truth[t];
      if (d < 0) {
        outcomes[v][t] = ObjectOutcome::missed;
      } else if (view.detections[static_cast<size_t>(d)].category != view.truth[t].category) {
        outcomes[v][t] = ObjectOutcome::wrong_label;
      }
    }
  }
  return outcomes;
}

}  // namespace

double box_iou(const Box2i& a, const Box2i& b) {
  const Box2i both{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
  const double inter = box_area(both);
  const double either = box_area(a) + box_area(b) - inter;
  return either > 0.0 ? inter / either : 0.0;
}

ViewMatch match_view(const ScoredView& view, double iou_threshold, LabelRule rule, float min_confidence) {
  ViewMatch m;
  m.truth_of_detection.assign(view.detections.size(), -1);
  m.detection_of_truth.assign(view.truth.size(), -1);
  std::vector<size_t> order(view.detections.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return view.detections[a].confidence > view.detections[b].confidence;
  });
  for (size_t d : order) {
    const DetectedBox& det = view.detections[d];
    if (det.confidence < min_confidence) {
      m.truth_of_detection[d] = -2;
      continue;
    }
    int best = -1;
    double best_iou = 0.0;
    for (size_t t = 0; t < view.truth.size(); ++t) {
      const TruthBox& truth = view.truth[t];
      if (m.detection_of_truth[t] >= 0) continue;
      if (rule == LabelRule::same_category && truth.category != det.category) continue;
      const double iou = box_iou(det.box, truth.box);
      if (iou < iou_threshold) continue;
      // a box that is not ignored beats an ignored one whatever their IoU
      if (best >= 0) {
        const bool best_ignored = view.truth[static_cast<size_t>(best)].ignored;
        if (best_ignored != truth.ignored ? truth.ignored : iou <= best_iou) continue;
      }
      best = static_cast<int>(t);
      best_iou = iou;
    }
    m.truth_of_detection[d] = best;
    if (best >= 0) m.detection_of_truth[static_cast<size_t>(best)] = static_cast<int>(d);
  }
  return m;
}

double interpolated_ap(const std::vector<bool>& ranked, long truth_count) {
  STEGNAV_CHECK(truth_count > 0, "AP of a category without truth");
  const size_t n = ranked.size();
  std::vector<double> precision(n), recall(n);
  long tp = 0;
  for (size_t i = 0; i < n; ++i) {
    tp += ranked[i];
    recall[i] = static_cast<double>(tp) / static_cast<double>(truth_count);
    precision[i] = static_cast<double>(tp) / static_cast<double>(i + 1);
  }
  // the precision envelope: the best precision at this recall or beyond
  for (size_t i = n; i-- > 1;) precision[i - 1] = std::max(precision[i - 1], precision[i]);
  double sum = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const auto at = std::lower_bound(recall.begin(), recall.end(), k / 100.0);
    if (at != recall.end()) sum += precision[static_cast<size_t>(at - recall.begin())];
  }
  return sum / 101.0;
}

SizeBucket size_bucket(const Box2i& box, int width_px, int height_px) {
  const double share = box_area(box) / (static_cast<double>(width_px) * height_px);
  if (share < kSmallMaxShare) return SizeBucket::small;
  return share < kMediumMaxShare ? SizeBucket::medium : SizeBucket::large;
}

const char* to_string(SizeBucket bucket) {
  constexpr const char* kNames[] = {"small", "medium", "large"};
  return kNames[static_cast<size_t>(bucket)];
}

FrequencyBucket frequency_bucket(double view_share) {
  if (view_share < kRareMaxViewShare) return FrequencyBucket::rare;
  return view_share < kCommonMaxViewShare ? FrequencyBucket::common : FrequencyBucket::frequent;
}

const char* to_string(FrequencyBucket bucket) {
  constexpr const char* kNames[] = {"rare", "common", "frequent"};
  return kNames[static_cast<size_t>(bucket)];
}

double SizeScore::recall() const { return ratio(truth_found, truth); }
double SizeScore::precision() const { return ratio(detections_right, detections); }
double PersistenceScore::rate() const { return ratio(repeated, pairs); }
double PersistenceScore::base_rate() const { return ratio(outcomes, occurrences); }
double PersistenceScore::base_rate_next() const { return ratio(all_pairs_next, all_pairs); }
double PersistenceScore::independent_rate() const { return pairs > 0 ? expected_repeated / pairs : kNaN; }
double DetectionScores::label_accuracy() const { return ratio(label_right, label_matches); }
double DetectionScores::false_positives_per_view() const { return ratio(false_positives, views); }

DetectionScores score_detections(const std::vector<ScoredView>& views, const ScoringSettings& settings) {
  DetectionScores s;
  s.views = static_cast<long>(views.size());
  for (const ScoredView& view : views) {
    for (const TruthBox& t : view.truth) ++(t.ignored ? s.truth_ignored : s.truth);
    s.detections += static_cast<long>(view.detections.size());
  }
  s.categories = categories_with_truth(views);
  score_categories(views, &s.categories);
  s.overall = mean_ap(s.categories, [](const CategoryScore&) { return true; });
  for (FrequencyBucket f : {FrequencyBucket::rare, FrequencyBucket::common, FrequencyBucket::frequent}) {
    s.by_frequency[static_cast<size_t>(f)] = mean_ap(s.categories, [f](const CategoryScore& c) { return c.frequency == f; });
  }
  score_sizes(views, settings.min_confidence, &s);
  const std::vector<std::vector<ObjectOutcome>> outcomes = score_labels(views, settings.min_confidence, &s);
  count_persistence(views, outcomes, ObjectOutcome::missed, &s.miss);
  count_persistence(views, outcomes, ObjectOutcome::wrong_label, &s.wrong_label);
  return s;
}

}  // namespace stegnav::eval
