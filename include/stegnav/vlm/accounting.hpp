#pragma once
// Per-run accounting of VLM use: calls by prompt kind, tokens, latency,
// retries, cache hits, re-asks, fallbacks, failures, and an estimated cost
// from a price table. Thread safe: one object is shared by every worker.
#include <array>
#include <map>
#include <mutex>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/vlm/message.hpp"

namespace stegnav::vlm {

// Prices of one model (in US dollars per million tokens).
struct Price {
  double input_per_million_usd = 0.0;   // prompt tokens
  double output_per_million_usd = 0.0;  // completion tokens
};
// Model name -> price, as in the config's "prices".
using PriceTable = std::map<std::string, Price>;

struct KindTotals {
  long calls = 0;              // replies received (network and cache)
  long cache_hits = 0;         // of which from the cache
  long failures = 0;           // complete() calls that threw
  long prompt_tokens = 0;      // all replies, cache hits included (as recorded)
  long completion_tokens = 0;
  long retries = 0;            // HTTP attempts beyond the first
  long reasks = 0;             // unparseable replies asked again (ask())
  long fallbacks = 0;          // asks that ended in the fallback value
  long unpriced_calls = 0;     // network replies of a model missing from the price table
  double latency_ms = 0.0;     // summed over calls
  double max_latency_ms = 0.0;
  double cost_usd = 0.0;       // estimated, network replies only
  double cached_cost_usd = 0.0;  // what the cache hits would have cost

  void add(const KindTotals& other);
  nlohmann::json to_json() const;  // also the mean latency
};

class RunAccounting {
 public:
  explicit RunAccounting(PriceTable prices = {});

  void add_call(const CallMetadata& meta);
  void add_failure(PromptKind kind);
  void add_reask(PromptKind kind);
  void add_fallback(PromptKind kind);

  KindTotals totals(PromptKind kind) const;
  KindTotals overall() const;
  // {"by_kind": {"navigation": {...}, ...}, "total": {...}}
  nlohmann::json to_json() const;

 private:
  PriceTable prices_;
  mutable std::mutex mutex_;
  std::array<KindTotals, kPromptKindCount> by_kind_{};
};

}  // namespace stegnav::vlm
