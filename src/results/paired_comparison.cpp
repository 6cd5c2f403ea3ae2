#include "stegnav/results/paired_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <tuple>

#include "stegnav/results/episode_result.hpp"

namespace stegnav::results {
namespace {

SubtaskKey key_of(const SubtaskResult& r) {
  return {r.record.scene_id, r.record.episode_id.str(), r.record.subtask_index};
}

// the q-quantile of sorted values, linear between neighbours
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double at = q * static_cast<double>(sorted.size() - 1);
  const size_t low = static_cast<size_t>(std::floor(at));
  const size_t high = std::min(sorted.size() - 1, low + 1);
  return sorted[low] + (at - static_cast<double>(low)) * (sorted[high] - sorted[low]);
}

}  // namespace

double mcnemar_exact_p(size_t gained, size_t lost) {
  const size_t n = gained + lost;
  if (n == 0) return 1.0;
  const size_t k = std::min(gained, lost);
  // sum of C(n, i) / 2^n for i <= k, in logs (n may be thousands)
  const double log_half_n = static_cast<double>(n) * std::log(0.5);
  double tail = 0.0;
  for (size_t i = 0; i <= k; ++i) {
    const double log_choose = std::lgamma(static_cast<double>(n) + 1.0) - std::lgamma(static_cast<double>(i) + 1.0) -
                              std::lgamma(static_cast<double>(n - i) + 1.0);
    tail += std::exp(log_choose + log_half_n);
  }
  return std::min(1.0, 2.0 * tail);
}

PairedComparison compare_paired(const std::vector<SubtaskResult>& before, const std::vector<SubtaskResult>& after,
                                const std::function<bool(const SubtaskResult&)>& keep,
                                const PairedOptions& options) {
  std::map<SubtaskKey, const SubtaskResult*> earlier;
  for (const SubtaskResult& r : before) earlier[key_of(r)] = &r;
  PairedComparison c;
  std::vector<double> spl_differences;
  double sr_sum = 0.0;
  for (const SubtaskResult& b : after) {
    if (keep && !keep(b)) continue;
    const auto found = earlier.find(key_of(b));
    if (found == earlier.end()) continue;
    const SubtaskResult& a = *found->second;
    ++c.pairs;
    c.gained += !a.success && b.success;
    c.lost += a.success && !b.success;
    sr_sum += static_cast<double>(b.success) - static_cast<double>(a.success);
    spl_differences.push_back(b.spl - a.spl);
  }
  c.mcnemar_p = mcnemar_exact_p(c.gained, c.lost);
  if (c.pairs == 0) return c;
  double spl_sum = 0.0;
  for (double d : spl_differences) spl_sum += d;
  c.delta_sr = sr_sum / static_cast<double>(c.pairs);
  c.delta_spl = spl_sum / static_cast<double>(c.pairs);

  std::mt19937_64 random(options.seed);
  std::uniform_int_distribution<size_t> pick(0, spl_differences.size() - 1);
  std::vector<double> means;
  means.reserve(static_cast<size_t>(std::max(0, options.resamples)));
  for (int s = 0; s < options.resamples; ++s) {
    double sum = 0.0;
    for (size_t i = 0; i < spl_differences.size(); ++i) sum += spl_differences[pick(random)];
    means.push_back(sum / static_cast<double>(spl_differences.size()));
  }
  std::sort(means.begin(), means.end());
  c.delta_spl_low = means.empty() ? c.delta_spl : quantile(means, 0.025);
  c.delta_spl_high = means.empty() ? c.delta_spl : quantile(means, 0.975);
  return c;
}

}  // namespace stegnav::results
