#include "stegnav/vlm/accounting.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace stegnav::vlm {

void KindTotals::add(const KindTotals& other) {
  calls += other.calls;
  cache_hits += other.cache_hits;
  failures += other.failures;
  prompt_tokens += other.prompt_tokens;
  completion_tokens += other.completion_tokens;
  retries += other.retries;
  reasks += other.reasks;
  fallbacks += other.fallbacks;
  unpriced_calls += other.unpriced_calls;
  latency_ms += other.latency_ms;
  max_latency_ms = std::max(max_latency_ms, other.max_latency_ms);
  cost_usd += other.cost_usd;
  cached_cost_usd += other.cached_cost_usd;
}

nlohmann::json KindTotals::to_json() const {
  return {{"calls", calls},
          {"cache_hits", cache_hits},
          {"failures", failures},
          {"prompt_tokens", prompt_tokens},
          {"completion_tokens", completion_tokens},
          {"retries", retries},
          {"reasks", reasks},
          {"fallbacks", fallbacks},
          {"unpriced_calls", unpriced_calls},
          {"latency_ms_total", latency_ms},
          {"latency_ms_mean", calls > 0 ? latency_ms / static_cast<double>(calls) : 0.0},
          {"latency_ms_max", max_latency_ms},
          {"estimated_cost_usd", cost_usd},
          {"cached_cost_usd", cached_cost_usd}};
}

RunAccounting::RunAccounting(PriceTable prices) : prices_(std::move(prices)) {}

void RunAccounting::add_call(const CallMetadata& meta) {
  // the price is looked up before taking the lock
  const auto price = prices_.find(meta.model);
  const double cost =
      price == prices_.end()
          ? 0.0
          : (static_cast<double>(meta.prompt_tokens) * price->second.input_per_million_usd +
             static_cast<double>(meta.completion_tokens) * price->second.output_per_million_usd) / 1e6;
  std::lock_guard<std::mutex> lock(mutex_);
  KindTotals& totals = by_kind_[static_cast<size_t>(meta.kind)];
  ++totals.calls;
  totals.prompt_tokens += meta.prompt_tokens;
  totals.completion_tokens += meta.completion_tokens;
  totals.retries += meta.retries;
  totals.latency_ms += meta.latency_ms;
  totals.max_latency_ms = std::max(totals.max_latency_ms, meta.latency_ms);
  if (meta.cache_hit) {
    ++totals.cache_hits;
    totals.cached_cost_usd += cost;
  } else {
    totals.cost_usd += cost;
    if (price == prices_.end()) ++totals.unpriced_calls;
  }
}

void RunAccounting::add_failure(PromptKind kind) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++by_kind_[static_cast<size_t>(kind)].failures;
}

void RunAccounting::add_reask(PromptKind kind) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++by_kind_[static_cast<size_t>(kind)].reasks;
}

void RunAccounting::add_fallback(PromptKind kind) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++by_kind_[static_cast<size_t>(kind)].fallbacks;
}

KindTotals RunAccounting::totals(PromptKind kind) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return by_kind_[static_cast<size_t>(kind)];
}

KindTotals RunAccounting::overall() const {
  std::lock_guard<std::mutex> lock(mutex_);
  KindTotals sum;
  for (const KindTotals& totals : by_kind_) sum.add(totals);
  return sum;
}

nlohmann::json RunAccounting::to_json() const {
  nlohmann::json by_kind = nlohmann::json::object();
  for (PromptKind kind : all_prompt_kinds()) by_kind[std::string(to_string(kind))] = totals(kind).to_json();
  return {{"by_kind", by_kind}, {"total", overall().to_json()}};
}

}  // namespace stegnav::vlm
