#include <catch2/catch.hpp>

#include <vector>

#include "results/result_fixtures.hpp"
#include "stegnav/results/paired_comparison.hpp"

namespace stegnav::test {
namespace {

using dataset::Modality;

// n subtasks of one scene, succeeding where `success[i]`, SPL `spl[i]`
std::vector<results::SubtaskResult> run_of(const std::vector<bool>& success, const std::vector<double>& spl) {
  std::vector<results::SubtaskResult> run;
  for (size_t i = 0; i < success.size(); ++i) {
    results::SubtaskResult r = make_subtask("s0", "e" + std::to_string(i / 4), static_cast<int>(i % 4),
                                         i % 2 == 0 ? Modality::object : Modality::image, success[i], 2.0, 2.0);
    r.spl = spl[i];
    run.push_back(r);
  }
  return run;
}

}  // namespace

TEST_CASE("paired comparison: McNemar's exact p", "[results]") {
  CHECK(results::mcnemar_exact_p(0, 0) == 1.0);
  CHECK(results::mcnemar_exact_p(3, 3) == 1.0);
  // 10 against 0: 2 / 2^10
  CHECK(results::mcnemar_exact_p(10, 0) == Approx(2.0 / 1024.0).epsilon(1e-9));
  CHECK(results::mcnemar_exact_p(0, 10) == Approx(2.0 / 1024.0).epsilon(1e-9));
  // 7 against 1: 2 (1 + 8) / 2^8
  CHECK(results::mcnemar_exact_p(7, 1) == Approx(18.0 / 256.0).epsilon(1e-9));
  // large n stays finite: 600 against 400 is far from chance
  const double p = results::mcnemar_exact_p(600, 400);
  CHECK(p > 0.0);
  CHECK(p < 1e-9);
}

TEST_CASE("paired comparison: identical runs differ by nothing", "[results]") {
  const auto run = run_of({true, false, true, true, false, true}, {0.5, 0.0, 1.0, 0.7, 0.0, 0.2});
  const results::PairedComparison c = results::compare_paired(run, run);
  CHECK(c.pairs == 6);
  CHECK(c.gained == 0);
  CHECK(c.lost == 0);
  CHECK(c.mcnemar_p == 1.0);
  CHECK(c.delta_sr == 0.0);
  CHECK(c.delta_spl == 0.0);
  CHECK(c.delta_spl_low == 0.0);
  CHECK(c.delta_spl_high == 0.0);
}

TEST_CASE("paired comparison: gained, lost, differences and the bootstrap interval", "[results]") {
  const auto before = run_of({false, false, true, true, false, false, false, true},
                             {0.0, 0.0, 0.6, 0.8, 0.0, 0.0, 0.0, 0.5});
  const auto after = run_of({true, true, true, false, true, false, true, true},
                            {0.9, 0.4, 0.6, 0.0, 0.5, 0.0, 1.0, 0.7});
  const results::PairedComparison c = results::compare_paired(before, after);
  CHECK(c.pairs == 8);
  CHECK(c.gained == 4);  // subtasks 0, 1, 4, 6
  CHECK(c.lost == 1);    // subtask 3
  CHECK(c.mcnemar_p == Approx(results::mcnemar_exact_p(4, 1)));
  CHECK(c.delta_sr == Approx(3.0 / 8.0));
  // SPL differences 0.9, 0.4, 0, -0.8, 0.5, 0, 1.0, 0.2: mean 2.2 / 8
  CHECK(c.delta_spl == Approx(2.2 / 8.0));
  CHECK(c.delta_spl_low < c.delta_spl);
  CHECK(c.delta_spl_high > c.delta_spl);
  CHECK(c.delta_spl_low >= -0.8);
  CHECK(c.delta_spl_high <= 1.0);
  // seeded: the same interval every time, another seed another one
  const results::PairedComparison again = results::compare_paired(before, after);
  CHECK(again.delta_spl_low == c.delta_spl_low);
  CHECK(again.delta_spl_high == c.delta_spl_high);
  results::PairedOptions other;
  other.seed = 2;
  const results::PairedComparison reseeded = results::compare_paired(before, after, nullptr, other);
  CHECK((reseeded.delta_spl_low != c.delta_spl_low || reseeded.delta_spl_high != c.delta_spl_high));

  // a subset: the image subtasks (odd positions) only
  const results::PairedComparison images = results::compare_paired(
      before, after, [](const results::SubtaskResult& r) { return r.record.modality == Modality::image; });
  // subtasks 1 (gained), 3 (lost), 5 (both fail) and 7 (both succeed)
  CHECK(images.pairs == 4);
  CHECK(images.gained == 1);
  CHECK(images.lost == 1);
  CHECK(images.delta_sr == 0.0);
}

TEST_CASE("paired comparison: subtasks in one run only are left out", "[results]") {
  auto before = run_of({true, false, false}, {1.0, 0.0, 0.0});
  auto after = run_of({true, true, true, true}, {1.0, 1.0, 1.0, 1.0});
  const results::PairedComparison c = results::compare_paired(before, after);
  CHECK(c.pairs == 3);
  CHECK(c.gained == 2);
  CHECK(c.lost == 0);
  before.clear();
  const results::PairedComparison none = results::compare_paired(before, after);
  CHECK(none.pairs == 0);
  CHECK(none.mcnemar_p == 1.0);
}

}  // namespace stegnav::test
