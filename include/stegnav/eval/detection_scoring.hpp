#pragma once
// Scoring a detector's boxes against the ground truth of rendered views, the
// way COCO and LVIS score a detector (docs/perception.md, "Measuring the
// detector"): greedy matching by confidence, 101-point interpolated AP per
// category at IoU 0.5 and averaged over 0.5:0.95, AP by how often a category
// is seen (LVIS's rare / common / frequent), precision and recall by box size,
// label accuracy, false positives, and whether a miss or a wrong label
// persists into the next view of the same object.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "stegnav/core/detection.hpp"

namespace stegnav::eval {

// A ground-truth object of one view: a visible instance of a detectable
// category.
struct TruthBox {
  std::uint32_t instance = 0;  // its semantic id
  std::string category;
  Box2i box;                   // tight box of its visible pixels
  // below the least visible size (COCO's "ignore"): not counted when missed,
  // and a detection that matches it is neither right nor a false positive
  bool ignored = false;
};

// What a detector reported (Detection without its mask).
struct DetectedBox {
  std::string category;
  float confidence = 0.0f;  // in [0, 1]
  Box2i box;
};

// One view: its frame size, the sequence it belongs to (a sequence's views
// are consecutive in the list, in the order they were taken), its truth and
// its detections.
struct ScoredView {
  int width_px = 0;   // frame width (in pixels)
  int height_px = 0;  // frame height (in pixels)
  std::uint32_t sequence = 0;
  std::vector<TruthBox> truth;
  std::vector<DetectedBox> detections;
};

// Intersection over union of two half-open boxes; 0 when either is empty.
double box_iou(const Box2i& a, const Box2i& b);

// Whether a detection may match a truth box of another category.
enum class LabelRule {
  same_category,  // only its own category (AP, precision, recall)
  any_category,   // any (label accuracy, false positives, persistence)
};

// The matching of one view, COCO's: detections at or above `min_confidence`,
// most confident first (ties in list order), each takes the unmatched truth
// box of highest IoU >= `iou_threshold` the rule allows, a box that is not
// ignored before one that is.
struct ViewMatch {
  std::vector<int> truth_of_detection;  // per detection: the truth box it took, -1 none, -2 below min_confidence
  std::vector<int> detection_of_truth;  // per truth box: the detection that took it, -1 none
};
ViewMatch match_view(const ScoredView& view, double iou_threshold, LabelRule rule, float min_confidence = 0.0f);

// COCO's 101-point interpolated average precision of one category:
// `ranked` holds its detections' outcomes (true = matched a truth box),
// most confident first (those that matched an ignored box left out);
// `truth_count` its truth boxes that are not ignored (> 0).
double interpolated_ap(const std::vector<bool>& ranked, long truth_count);

// Size buckets: a box's share of the frame area, with COCO's thresholds
// (32² and 96² pixels) scaled from a 640x640 image, so that they do not
// depend on the resolution.
enum class SizeBucket { small, medium, large };
constexpr double kSmallMaxShare = (32.0 * 32.0) / (640.0 * 640.0);   // small: share below this
constexpr double kMediumMaxShare = (96.0 * 96.0) / (640.0 * 640.0);  // medium: below this; large: the rest
SizeBucket size_bucket(const Box2i& box, int width_px, int height_px);
const char* to_string(SizeBucket bucket);

// Frequency buckets, LVIS's rare / common / frequent by the share of views in
// which a category has a truth box that is not ignored.
enum class FrequencyBucket { rare, common, frequent };
constexpr double kRareMaxViewShare = 0.02;    // rare: in fewer than 2 % of the views
constexpr double kCommonMaxViewShare = 0.10;  // common: fewer than 10 %; frequent: the rest
FrequencyBucket frequency_bucket(double view_share);
const char* to_string(FrequencyBucket bucket);

// Persistence: the next view of the same sequence that sees an object at a
// similar apparent size (box area ratio in this range) is its "next view".
constexpr double kSimilarAreaMinRatio = 0.5;
constexpr double kSimilarAreaMaxRatio = 2.0;

struct ScoringSettings {
  // the operating point of precision, recall, labels, false positives and
  // persistence: detections below this score are dropped (AP ranks them all)
  float min_confidence = 0.0f;
};

struct CategoryScore {
  std::string category;
  long truth = 0;           // truth boxes not ignored
  long views_with = 0;      // views with at least one of them
  double view_share = 0.0;  // views_with / views
  FrequencyBucket frequency = FrequencyBucket::rare;
  double ap50 = 0.0;        // AP at IoU 0.5, [0, 1]
  double ap = 0.0;          // mean AP over IoU 0.5, 0.55, ..., 0.95, [0, 1]
};

// Mean AP over a set of categories (those with truth); NaN when it is empty.
struct ApSummary {
  int categories = 0;
  double ap50 = 0.0;
  double ap = 0.0;
};

// Precision and recall of one size bucket at IoU 0.5, same label.
struct SizeScore {
  long truth = 0;               // truth boxes of this size (not ignored)
  long truth_found = 0;         // ... matched
  long detections = 0;          // detections of this size at the operating point, not matching an ignored box
  long detections_right = 0;    // ... that matched a truth box
  double recall() const;        // NaN without truth
  double precision() const;     // NaN without detections
};

// How often a bad outcome (a miss, a wrong label) repeats in an object's next
// view, beside how often it happens at all.
struct PersistenceScore {
  long pairs = 0;            // (view, next view) pairs whose first view had the outcome
  long repeated = 0;         // ... and whose next view had it again
  long occurrences = 0;      // truth boxes (not ignored) of every view
  long outcomes = 0;         // ... with the outcome
  long all_pairs = 0;        // (view, next view) pairs, whatever the first outcome
  long all_pairs_next = 0;   // ... whose next view had the outcome
  // the repeats independent views would give, where an object's chance of
  // the outcome is that of all truth boxes of its size (the next view's box,
  // in bins of a factor sqrt(2) in its frame share): the sum over the pairs
  double expected_repeated = 0.0;
  double rate() const;            // repeated / pairs: P(again | now); NaN without pairs
  double base_rate() const;       // outcomes / occurrences: P(outcome)
  double base_rate_next() const;  // all_pairs_next / all_pairs: P(outcome in a next view)
  double independent_rate() const;  // expected_repeated / pairs: rate() if views were independent given size
};

struct DetectionScores {
  long views = 0;
  long truth = 0;             // truth boxes not ignored
  long truth_ignored = 0;
  long detections = 0;        // all
  long detections_used = 0;   // at the operating point
  std::vector<CategoryScore> categories;  // categories with truth, by name
  ApSummary overall;
  std::array<ApSummary, 3> by_frequency;  // by FrequencyBucket
  std::array<SizeScore, 3> by_size;       // by SizeBucket
  SizeScore all_sizes;
  long label_matches = 0;     // detections matching a truth box at IoU 0.5, any label
  long label_right = 0;       // ... with its label
  long false_positives = 0;   // detections matching no truth box at IoU 0.5, any label
  PersistenceScore miss;         // the object has no detection (IoU 0.5, any label)
  PersistenceScore wrong_label;  // its detection has another label
  double label_accuracy() const;             // NaN without matches
  double false_positives_per_view() const;   // NaN without views
};

DetectionScores score_detections(const std::vector<ScoredView>& views, const ScoringSettings& settings = {});

}  // namespace stegnav::eval
