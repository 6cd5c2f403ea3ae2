#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "stegnav/vlm/accounting.hpp"

using namespace stegnav::vlm;

namespace {

CallMetadata call(PromptKind kind, long prompt_tokens, long completion_tokens, bool hit = false,
                  const std::string& model = "gpt-5.4-mini") {
  CallMetadata meta;
  meta.kind = kind;
  meta.model = model;
  meta.prompt_tokens = prompt_tokens;
  meta.completion_tokens = completion_tokens;
  meta.cache_hit = hit;
  meta.latency_ms = hit ? 0.5 : 800.0;
  meta.retries = hit ? 0 : 1;
  return meta;
}

}  // namespace

TEST_CASE("accounting sums calls by prompt kind and prices them", "[vlm]") {
  RunAccounting accounting({{"gpt-5.4-mini", {0.5, 4.0}}});
  accounting.add_call(call(PromptKind::navigation, 2000000, 100000));
  accounting.add_call(call(PromptKind::navigation, 1000000, 0, /*hit=*/true));
  accounting.add_call(call(PromptKind::stop_verification, 10, 2, false, "other-model"));
  accounting.add_reask(PromptKind::navigation);
  accounting.add_fallback(PromptKind::navigation);
  accounting.add_failure(PromptKind::stop_verification);

  const KindTotals navigation = accounting.totals(PromptKind::navigation);
  CHECK(navigation.calls == 2);
  CHECK(navigation.cache_hits == 1);
  CHECK(navigation.prompt_tokens == 3000000);
  CHECK(navigation.completion_tokens == 100000);
  CHECK(navigation.retries == 1);
  CHECK(navigation.reasks == 1);
  CHECK(navigation.fallbacks == 1);
  CHECK(navigation.cost_usd == Approx(2 * 0.5 + 0.1 * 4.0));
  CHECK(navigation.cached_cost_usd == Approx(0.5));
  CHECK(navigation.max_latency_ms == Approx(800.0));

  const KindTotals stop = accounting.totals(PromptKind::stop_verification);
  CHECK(stop.unpriced_calls == 1);
  CHECK(stop.cost_usd == 0.0);
  CHECK(stop.failures == 1);

  const KindTotals total = accounting.overall();
  CHECK(total.calls == 3);
  CHECK(total.latency_ms == Approx(1600.5));

  const nlohmann::json json = accounting.to_json();
  CHECK(json["by_kind"]["navigation"]["calls"] == 2);
  CHECK(json["by_kind"]["category_prefilter"]["calls"] == 0);
  CHECK(json["total"]["estimated_cost_usd"].get<double>() == Approx(1.4));
  CHECK(json["total"]["latency_ms_mean"].get<double>() == Approx(1600.5 / 3));
}
