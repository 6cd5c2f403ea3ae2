#include "stegnav/vlm/vlm_config.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/vlm/openai_wire.hpp"

namespace stegnav::vlm {
namespace {

// "prices": {"<model>": {"input_per_million_usd": x, "output_per_million_usd": y}, ...}
void read_prices(JsonFields* parent, PriceTable* prices) {
  nlohmann::json table = nlohmann::json::object();
  parent->read("prices", &table);
  if (!parent->has("prices")) return;
  // the dotted path of "prices" inside the file, for messages
  const std::string path = parent->where("prices").substr(parent->source().size() + 2);
  JsonFields all(table, parent->source(), path);
  prices->clear();
  for (auto it = table.begin(); it != table.end(); ++it) {
    JsonFields entry = all.object(it.key().c_str());
    Price price;
    const auto non_negative = [](double v) { return v >= 0; };
    entry.read("input_per_million_usd", &price.input_per_million_usd, non_negative, ">= 0");
    entry.read("output_per_million_usd", &price.output_per_million_usd, non_negative, ">= 0");
    entry.finish();
    (*prices)[it.key()] = price;
  }
}

nlohmann::json prices_json(const PriceTable& prices) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [model, price] : prices) {
    out[model] = {{"input_per_million_usd", price.input_per_million_usd},
                  {"output_per_million_usd", price.output_per_million_usd}};
  }
  return out;
}

// The field list of the "vlm" section: read, written and compared through it.
template <typename Archive>
void vlm_fields(Archive* a, VlmConfig* c) {
  a->field("backend", &c->backend, [](const std::string& v) { return v == "offline" || v == "openai"; },
           "offline or openai");
  a->field("base_url", &c->base_url);
  a->field("model", &c->model, [](const std::string& v) { return !v.empty(); }, "non-empty");
  a->field("api_key_env", &c->api_key_env);
  a->field("api_key_file", &c->api_key_file);
  a->field("cache_dir", &c->cache_dir);
  a->field_as(
      "cache_mode", &c->cache_mode, [](CacheMode m) { return std::string(to_string(m)); },
      [](const std::string& v) { return parse_cache_mode(v); },
      [](const std::string& v) { return v == "off" || v == "record" || v == "replay" || v == "replay_or_record"; },
      "off, record, replay or replay_or_record");
  a->field("temperature", &c->temperature, [](double v) { return v >= 0 && v <= 2; }, "in [0, 2]");
  a->field("max_tokens", &c->max_tokens, [](int v) { return v >= 1; }, ">= 1");
  a->field("max_tokens_field", &c->max_tokens_field,
           [](const std::string& v) { return v == "max_completion_tokens" || v == "max_tokens"; },
           "max_completion_tokens or max_tokens");
  a->field("n", &c->n, [](int v) { return v >= 1 && v <= 128; }, "in [1, 128]");
  a->group("image", [c](auto* g) {
    ImageEncoding& image = c->image;
    g->field("size_px", &image.size_px, [](int v) { return v >= 0 && v <= 4096; }, "0 (keep) or in [1, 4096]");
    g->field_as(
        "format", &image.format, [](ImageFormat f) { return std::string(to_string(f)); },
        [](const std::string& v) { return parse_image_format(v); },
        [](const std::string& v) { return v == "png" || v == "jpeg"; }, "png or jpeg");
    g->field("jpeg_quality", &image.jpeg_quality, [](int v) { return v >= 1 && v <= 100; }, "in [1, 100]");
    g->field("detail", &image.detail,
             [](const std::string& v) { return v == "auto" || v == "low" || v == "high"; }, "auto, low or high");
  });
  a->group("timeouts", [c](auto* g) {
    g->field("connect_ms", &c->connect_timeout_ms, [](long v) { return v >= 1; }, ">= 1");
    g->field("total_ms", &c->total_timeout_ms, [](long v) { return v >= 1; }, ">= 1");
  });
  a->group("retries", [c](auto* g) {
    RetryPolicy& retry = c->retries;
    g->field("max_retries", &retry.max_retries, [](int v) { return v >= 0 && v <= 100; }, "in [0, 100]");
    g->field("initial_backoff_ms", &retry.initial_backoff_ms, [](double v) { return v > 0; }, "> 0");
    g->field("max_backoff_ms", &retry.max_backoff_ms, [](double v) { return v > 0; }, "> 0");
    g->field("max_retry_after_ms", &retry.max_retry_after_ms, [](double v) { return v >= 0; }, ">= 0");
  });
  a->field("concurrency", &c->concurrency, [](int v) { return v >= 1 && v <= 1024; }, "in [1, 1024]");
  if constexpr (Archive::kReading) {
    read_prices(&a->fields(), &c->prices);
  } else {
    nlohmann::json prices = prices_json(c->prices);
    a->json("prices", &prices);
  }
  a->section("offline", &c->offline);
}

}  // namespace

void VlmConfig::validate(const std::string& where) const {
  if (backend != "offline" && backend != "openai") {
    throw Error(cat(where, ": backend = \"", backend, "\": must be offline or openai"));
  }
  if (cache_mode != CacheMode::off && cache_dir.empty()) {
    throw Error(cat(where, ": cache_mode = ", to_string(cache_mode), ": needs a cache_dir"));
  }
  ChatParameters chat{temperature, max_tokens, max_tokens_field, n, image};
  chat.validate(where);
  retries.validate(cat(where, ": retries"));
  if (total_timeout_ms < connect_timeout_ms) {
    throw Error(cat(where, ": timeouts.total_ms = ", total_timeout_ms,
                    ": must be >= timeouts.connect_ms = ", connect_timeout_ms));
  }
  if (concurrency < 1 || concurrency > 1024) {
    throw Error(cat(where, ": concurrency = ", concurrency, ": must be in [1, 1024]"));
  }
  offline.validate(where);
}

void VlmConfig::serialize(ConfigReader* a) { vlm_fields(a, this); }
void VlmConfig::serialize(ConfigWriter* a) { vlm_fields(a, this); }

VlmConfig read_vlm_config(JsonFields fields) {
  VlmConfig config;
  read_config_fields(&fields, &config);
  config.validate(fields.section());
  return config;
}

void apply_vlm_overrides(const VlmOverrides& overrides, VlmConfig* config) {
  if (overrides.vlm) {
    const std::string& value = *overrides.vlm;
    if (value == "replay") {
      config->cache_mode = CacheMode::replay;
    } else if (value == "offline" || value == "openai") {
      config->backend = value;
    } else {
      throw Error(cat("--vlm ", value, ": must be offline, openai or replay"));
    }
  }
  if (overrides.base_url) {
    if (overrides.base_url->rfind("http://", 0) != 0 && overrides.base_url->rfind("https://", 0) != 0) {
      throw Error(cat("--vlm-base-url ", *overrides.base_url, ": must start with http:// or https://"));
    }
    config->base_url = *overrides.base_url;
  }
  if (overrides.model) {
    if (overrides.model->empty()) throw Error("--vlm-model: must not be empty");
    config->model = *overrides.model;
  }
  config->validate("command line");
}

}  // namespace stegnav::vlm
