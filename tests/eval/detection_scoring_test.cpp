// The detection scores on hand-made views whose AP, buckets and persistence
// counts are known.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "stegnav/eval/detection_scoring.hpp"

namespace stegnav::test {
namespace {

using eval::DetectedBox;
using eval::ScoredView;
using eval::TruthBox;

TruthBox truth(std::uint32_t id, const std::string& category, Box2i box, bool ignored = false) {
  return TruthBox{id, category, box, ignored};
}

DetectedBox found(const std::string& category, float confidence, Box2i box) {
  return DetectedBox{category, confidence, box};
}

ScoredView view(std::vector<TruthBox> t, std::vector<DetectedBox> d, std::uint32_t sequence = 0, int side_px = 640) {
  ScoredView v;
  v.width_px = side_px;
  v.height_px = side_px;
  v.sequence = sequence;
  v.truth = std::move(t);
  v.detections = std::move(d);
  return v;
}

const Box2i kChairBox{10, 10, 110, 110};     // 100 x 100
const Box2i kTableBox{200, 200, 400, 300};   // 200 x 100
const Box2i kEmptyWall{500, 500, 600, 600};  // no object there

const eval::CategoryScore& category(const eval::DetectionScores& s, const std::string& name) {
  for (const eval::CategoryScore& c : s.categories) {
    if (c.category == name) return c;
  }
  FAIL("no category " << name);
  return s.categories.front();
}

}  // namespace

TEST_CASE("detection scoring: box IoU of half-open boxes", "[eval]") {
  CHECK(eval::box_iou(kChairBox, kChairBox) == Approx(1.0));
  CHECK(eval::box_iou(Box2i{0, 0, 10, 10}, Box2i{5, 0, 15, 10}) == Approx(50.0 / 150.0));
  CHECK(eval::box_iou(Box2i{0, 0, 10, 10}, Box2i{10, 0, 20, 10}) == 0.0);  // touching, no overlap
  CHECK(eval::box_iou(Box2i{}, Box2i{}) == 0.0);
}

TEST_CASE("detection scoring: a perfect detector has AP 1, precision and recall 1", "[eval]") {
  const std::vector<ScoredView> views = {
      view({truth(1, "chair", kChairBox), truth(2, "table", kTableBox)},
           {found("table", 0.9f, kTableBox), found("chair", 0.8f, kChairBox)}),
      view({truth(1, "chair", kChairBox)}, {found("chair", 0.7f, kChairBox)}, 1)};
  const eval::DetectionScores s = eval::score_detections(views);
  CHECK(s.views == 2);
  CHECK(s.truth == 3);
  REQUIRE(s.categories.size() == 2);
  CHECK(s.overall.categories == 2);
  CHECK(s.overall.ap == Approx(1.0));
  CHECK(s.overall.ap50 == Approx(1.0));
  CHECK(s.all_sizes.recall() == Approx(1.0));
  CHECK(s.all_sizes.precision() == Approx(1.0));
  CHECK(s.label_accuracy() == Approx(1.0));
  CHECK(s.false_positives == 0);
  CHECK(s.false_positives_per_view() == 0.0);
  CHECK(s.miss.outcomes == 0);
}

TEST_CASE("detection scoring: a false positive ranked above the true one halves AP", "[eval]") {
  // one chair: ranked [FP, TP] is precision 1/2 at every recall
  const eval::DetectionScores above = eval::score_detections(
      {view({truth(1, "chair", kChairBox)}, {found("chair", 0.9f, kEmptyWall), found("chair", 0.8f, kChairBox)})});
  CHECK(above.overall.ap50 == Approx(0.5));
  CHECK(above.overall.ap == Approx(0.5));
  CHECK(above.false_positives == 1);
  // ranked below the true one it costs nothing
  const eval::DetectionScores below = eval::score_detections(
      {view({truth(1, "chair", kChairBox)}, {found("chair", 0.7f, kEmptyWall), found("chair", 0.8f, kChairBox)})});
  CHECK(below.overall.ap50 == Approx(1.0));
  // the interpolation: [TP, FP, TP] of 2 truths is precision 1 up to recall
  // 0.5 (51 of the 101 points), then 2/3 (50 points)
  CHECK(eval::interpolated_ap({true, false, true}, 2) == Approx((51.0 + 50.0 * 2.0 / 3.0) / 101.0));
  // a truth never found caps recall: [TP] of 2 truths is 1 up to 0.5
  CHECK(eval::interpolated_ap({true}, 2) == Approx(51.0 / 101.0));
  CHECK(eval::interpolated_ap({}, 3) == 0.0);
}

TEST_CASE("detection scoring: AP@[.5:.95] counts the IoU thresholds a box passes", "[eval]") {
  // IoU 0.78: it matches at 0.5, 0.55, ..., 0.75 (6 of the 10 thresholds)
  const Box2i truth_box{0, 0, 100, 100};
  const Box2i loose{0, 0, 100, 78};
  const eval::DetectionScores s =
      eval::score_detections({view({truth(1, "chair", truth_box)}, {found("chair", 0.9f, loose)})});
  CHECK(eval::box_iou(truth_box, loose) == Approx(0.78));
  CHECK(s.overall.ap50 == Approx(1.0));
  CHECK(s.overall.ap == Approx(0.6));
  // IoU 0.4 matches nothing: a miss and a false positive
  const eval::DetectionScores poor =
      eval::score_detections({view({truth(1, "chair", truth_box)}, {found("chair", 0.9f, Box2i{0, 0, 100, 40})})});
  CHECK(poor.overall.ap50 == 0.0);
  CHECK(poor.miss.outcomes == 1);
  CHECK(poor.false_positives == 1);
}

TEST_CASE("detection scoring: the mean is over categories with truth", "[eval]") {
  const std::vector<ScoredView> views = {
      // chair: perfect; table: a false positive above the true one (AP 0.5)
      view({truth(1, "chair", kChairBox), truth(2, "table", kTableBox)},
           {found("chair", 0.9f, kChairBox), found("table", 0.9f, kEmptyWall), found("table", 0.5f, kTableBox),
            // sofa: no truth anywhere, left out of the mean
            found("sofa", 0.6f, Box2i{300, 0, 400, 100})}),
      // bed: truth, never detected: AP 0, in the mean
      view({truth(3, "bed", kTableBox)}, {}, 1)};
  const eval::DetectionScores s = eval::score_detections(views);
  REQUIRE(s.categories.size() == 3);
  CHECK(category(s, "chair").ap50 == Approx(1.0));
  CHECK(category(s, "table").ap50 == Approx(0.5));
  CHECK(category(s, "bed").ap50 == 0.0);
  CHECK(s.overall.categories == 3);
  CHECK(s.overall.ap50 == Approx(0.5));
  // greedy matching stays within the label: the table detection on the chair is no match
  const eval::DetectionScores crossed =
      eval::score_detections({view({truth(1, "chair", kChairBox)}, {found("table", 0.9f, kChairBox)})});
  CHECK(crossed.overall.ap50 == 0.0);
  CHECK(crossed.label_matches == 1);  // ignoring labels it matches, with the wrong one
  CHECK(crossed.label_right == 0);
  CHECK(crossed.false_positives == 0);
  CHECK(crossed.wrong_label.outcomes == 1);
}

TEST_CASE("detection scoring: frequency buckets by the share of views a category is in", "[eval]") {
  CHECK(eval::frequency_bucket(0.0) == eval::FrequencyBucket::rare);
  CHECK(eval::frequency_bucket(0.0199) == eval::FrequencyBucket::rare);
  CHECK(eval::frequency_bucket(0.02) == eval::FrequencyBucket::common);
  CHECK(eval::frequency_bucket(0.0999) == eval::FrequencyBucket::common);
  CHECK(eval::frequency_bucket(0.10) == eval::FrequencyBucket::frequent);
  // 100 views: a chair in all of them (found), a bed in one (missed), a
  // table in five (found)
  std::vector<ScoredView> views;
  for (std::uint32_t k = 0; k < 100; ++k) {
    ScoredView v = view({truth(1, "chair", kChairBox)}, {found("chair", 0.9f, kChairBox)}, k);
    if (k == 0) v.truth.push_back(truth(2, "bed", kTableBox));
    if (k >= 10 && k < 15) {
      v.truth.push_back(truth(3, "table", kTableBox));
      v.detections.push_back(found("table", 0.8f, kTableBox));
    }
    views.push_back(v);
  }
  const eval::DetectionScores s = eval::score_detections(views);
  CHECK(category(s, "bed").view_share == Approx(0.01));
  CHECK(category(s, "bed").frequency == eval::FrequencyBucket::rare);
  CHECK(category(s, "table").frequency == eval::FrequencyBucket::common);
  CHECK(category(s, "chair").frequency == eval::FrequencyBucket::frequent);
  CHECK(s.by_frequency[0].categories == 1);
  CHECK(s.by_frequency[0].ap50 == 0.0);
  CHECK(s.by_frequency[1].ap50 == Approx(1.0));
  CHECK(s.by_frequency[2].ap50 == Approx(1.0));
}

TEST_CASE("detection scoring: size buckets are shares of the frame, the same at any resolution", "[eval]") {
  for (int side : {640, 256}) {
    const double k = side / 640.0;
    const auto square = [k](int at, int size_at_640) {
      return Box2i{int(at * k), int(at * k), int(at * k) + int(size_at_640 * k), int(at * k) + int(size_at_640 * k)};
    };
    CHECK(eval::size_bucket(square(0, 20), side, side) == eval::SizeBucket::small);
    CHECK(eval::size_bucket(square(0, 50), side, side) == eval::SizeBucket::medium);
    CHECK(eval::size_bucket(square(0, 200), side, side) == eval::SizeBucket::large);
  }
  CHECK(eval::size_bucket(Box2i{0, 0, 31, 32}, 640, 640) == eval::SizeBucket::small);
  CHECK(eval::size_bucket(Box2i{0, 0, 32, 32}, 640, 640) == eval::SizeBucket::medium);  // COCO: small is < 32^2
  CHECK(eval::size_bucket(Box2i{0, 0, 96, 96}, 640, 640) == eval::SizeBucket::large);
  // small missed, medium and large found, and a small false positive
  const Box2i small{0, 0, 20, 20}, medium{100, 100, 150, 150}, large{300, 300, 500, 500};
  const eval::DetectionScores s = eval::score_detections({view(
      {truth(1, "vase", small), truth(2, "chair", medium), truth(3, "bed", large)},
      {found("chair", 0.9f, medium), found("bed", 0.9f, large), found("vase", 0.5f, Box2i{600, 0, 620, 20})})});
  CHECK(s.by_size[0].truth == 1);
  CHECK(s.by_size[0].recall() == 0.0);
  CHECK(s.by_size[0].detections == 1);
  CHECK(s.by_size[0].precision() == 0.0);
  CHECK(s.by_size[1].recall() == Approx(1.0));
  CHECK(s.by_size[1].precision() == Approx(1.0));
  CHECK(s.by_size[2].recall() == Approx(1.0));
  CHECK(s.all_sizes.recall() == Approx(2.0 / 3.0));
  CHECK(s.all_sizes.precision() == Approx(2.0 / 3.0));
}

TEST_CASE("detection scoring: an ignored truth box is neither missed nor a false positive", "[eval]") {
  const Box2i tiny{0, 0, 3, 3};
  const eval::DetectionScores s = eval::score_detections({view(
      {truth(1, "chair", kChairBox), truth(2, "vase", tiny, true), truth(3, "cup", Box2i{50, 0, 53, 3}, true)},
      {found("chair", 0.9f, kChairBox), found("vase", 0.95f, tiny)})});
  CHECK(s.truth == 1);
  CHECK(s.truth_ignored == 2);
  CHECK(s.categories.size() == 1);  // vase has no truth that counts
  CHECK(s.overall.ap == Approx(1.0));
  CHECK(s.false_positives == 0);
  CHECK(s.miss.outcomes == 0);  // the undetected cup does not count
  CHECK(s.all_sizes.detections == 1);
}

TEST_CASE("detection scoring: the operating point drops detections below the threshold, AP keeps them", "[eval]") {
  eval::ScoringSettings settings;
  settings.min_confidence = 0.3f;
  const eval::DetectionScores s = eval::score_detections(
      {view({truth(1, "chair", kChairBox)}, {found("chair", 0.2f, kChairBox), found("chair", 0.25f, kEmptyWall)})},
      settings);
  CHECK(s.detections == 2);
  CHECK(s.detections_used == 0);
  CHECK(s.overall.ap50 == Approx(0.5));  // [FP 0.25, TP 0.2]
  CHECK(s.all_sizes.recall() == 0.0);
  CHECK(s.false_positives == 0);
  CHECK(s.miss.outcomes == 1);
  // a second detection of a found object is a false positive
  const eval::DetectionScores twice = eval::score_detections(
      {view({truth(1, "chair", kChairBox)}, {found("chair", 0.9f, kChairBox), found("chair", 0.8f, kChairBox)})});
  CHECK(twice.false_positives == 1);
  CHECK(twice.overall.ap50 == Approx(1.0));
}

TEST_CASE("detection scoring: persistence counts the next view of the same object", "[eval]") {
  // sequence 0: the chair is missed, missed, found, missed; the table found
  // throughout; sequence 1: the chair missed once (no pair across sequences)
  std::vector<ScoredView> views;
  for (int k = 0; k < 4; ++k) {
    ScoredView v = view({truth(1, "chair", kChairBox), truth(2, "table", kTableBox)}, {found("table", 0.9f, kTableBox)});
    if (k == 2) v.detections.push_back(found("chair", 0.9f, kChairBox));
    views.push_back(v);
  }
  views.push_back(view({truth(1, "chair", kChairBox)}, {}, 1));
  const eval::DetectionScores s = eval::score_detections(views);
  CHECK(s.miss.occurrences == 9);
  CHECK(s.miss.outcomes == 4);
  CHECK(s.miss.base_rate() == Approx(4.0 / 9.0));
  CHECK(s.miss.pairs == 2);     // views 0 and 1 of sequence 0 (view 3 has no next view)
  CHECK(s.miss.repeated == 1);  // view 0 -> 1
  CHECK(s.miss.rate() == Approx(0.5));
  CHECK(s.miss.all_pairs == 6);       // three a sequence-0 object
  CHECK(s.miss.all_pairs_next == 2);  // the chair's views 1 and 3
  CHECK(s.miss.base_rate_next() == Approx(1.0 / 3.0));
  // independent views at the chair's size: it is missed in 4 of its 5 views
  // (the table, another size, never), so 0.8 a pair
  CHECK(s.miss.expected_repeated == Approx(1.6));
  CHECK(s.miss.independent_rate() == Approx(0.8));
  CHECK(s.wrong_label.outcomes == 0);
  CHECK(std::isnan(s.wrong_label.rate()));
}

TEST_CASE("detection scoring: the next view is the next one at a similar apparent size", "[eval]") {
  // a vase missed at 10x10, 40x40 (area ratio 16: not similar), 12x12
  const std::vector<ScoredView> views = {view({truth(7, "vase", Box2i{0, 0, 10, 10})}, {}),
                                         view({truth(7, "vase", Box2i{0, 0, 40, 40})}, {}),
                                         view({truth(7, "vase", Box2i{0, 0, 12, 12})}, {})};
  const eval::DetectionScores s = eval::score_detections(views);
  CHECK(s.miss.pairs == 1);  // 10x10 -> 12x12; 40x40 has no similar view after it
  CHECK(s.miss.repeated == 1);
  // a wrong label persists: a stool every time
  std::vector<ScoredView> stools;
  for (int k = 0; k < 3; ++k) {
    stools.push_back(view({truth(1, "chair", kChairBox)}, {found(k == 1 ? "chair" : "stool", 0.8f, kChairBox)}));
  }
  const eval::DetectionScores w = eval::score_detections(stools);
  CHECK(w.wrong_label.outcomes == 2);
  CHECK(w.wrong_label.pairs == 1);  // view 0 -> 1, which has the right label
  CHECK(w.wrong_label.repeated == 0);
  CHECK(w.label_accuracy() == Approx(1.0 / 3.0));
  CHECK(w.miss.outcomes == 0);
}

}  // namespace stegnav::test
