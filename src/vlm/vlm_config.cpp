#include "stegnav/vlm/vlm_config.hpp"

#include "stegnav/vlm/openai_wire.hpp"

namespace stegnav::vlm {
namespace {

void read_timeouts(JsonFields fields, VlmConfig* config) {
  fields.read("connect_ms", &config->connect_timeout_ms, [](long v) { return v >= 1; }, ">= 1");
  fields.read("total_ms", &config->total_timeout_ms, [](long v) { return v >= 1; }, ">= 1");
  fields.finish();
}

void read_retries(JsonFields fields, RetryPolicy* retry) {
  fields.read("max_retries", &retry->max_retries, [](int v) { return v >= 0 && v <= 100; }, "in [0, 100]");
  fields.read("initial_backoff_ms", &retry->initial_backoff_ms, [](double v) { return v > 0; }, "> 0");
  fields.read("max_backoff_ms", &retry->max_backoff_ms, [](double v) { return v > 0; }, "> 0");
  fields.read("max_retry_after_ms", &retry->max_retry_after_ms, [](double v) { return v >= 0; }, ">= 0");
  fields.finish();
}

void read_image(JsonFields fields, ImageEncoding* image) {
  fields.read("size_px", &image->size_px, [](int v) { return v >= 0 && v <= 4096; },
              "0 (keep) or in [1, 4096]");
  std::string format(to_string(image->format));
  fields.read("format", &format, [](const std::string& v) { return v == "png" || v == "jpeg"; },
              "png or jpeg");
  image->format = parse_image_format(format);
  fields.read("jpeg_quality", &image->jpeg_quality, [](int v) { return v >= 1 && v <= 100; },
              "in [1, 100]");
  fields.read("detail", &image->detail, [](const std::string& v) {
    return v == "auto" || v == "low" || v == "high";
  }, "auto, low or high");
  fields.finish();
}

// "prices": {"<model>": {"input_per_million_usd": x, "output_per_million_usd": y}, ...}
void read_prices(JsonFields* parent, PriceTable* prices) {
  nlohmann::json table = nlohmann::json::object();
  parent->read("prices", &table);
  // the dotted path of "prices" inside the file, for messages
  const std::string path = parent->where("prices").substr(parent->source().size() + 2);
  JsonFields all(table, parent->source(), path);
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

VlmConfig read_vlm_config(JsonFields fields) {
  VlmConfig config;
  fields.read("backend", &config.backend,
              [](const std::string& v) { return v == "offline" || v == "openai"; }, "offline or openai");
  fields.read("base_url", &config.base_url);
  fields.read("model", &config.model, [](const std::string& v) { return !v.empty(); }, "non-empty");
  fields.read("api_key_env", &config.api_key_env);
  fields.read("api_key_file", &config.api_key_file);
  fields.read("cache_dir", &config.cache_dir);
  std::string mode(to_string(config.cache_mode));
  fields.read("cache_mode", &mode, [](const std::string& v) {
    return v == "off" || v == "record" || v == "replay" || v == "replay_or_record";
  }, "off, record, replay or replay_or_record");
  config.cache_mode = parse_cache_mode(mode);
  fields.read("temperature", &config.temperature, [](double v) { return v >= 0 && v <= 2; }, "in [0, 2]");
  fields.read("max_tokens", &config.max_tokens, [](int v) { return v >= 1; }, ">= 1");
  fields.read("max_tokens_field", &config.max_tokens_field, [](const std::string& v) {
    return v == "max_completion_tokens" || v == "max_tokens";
  }, "max_completion_tokens or max_tokens");
  fields.read("n", &config.n, [](int v) { return v >= 1 && v <= 128; }, "in [1, 128]");
  read_image(fields.object("image"), &config.image);
  read_timeouts(fields.object("timeouts"), &config);
  read_retries(fields.object("retries"), &config.retries);
  fields.read("concurrency", &config.concurrency, [](int v) { return v >= 1 && v <= 1024; }, "in [1, 1024]");
  read_prices(&fields, &config.prices);
  config.offline = read_offline_reasoner_config(fields.object("offline"));
  fields.finish();
  config.validate(fields.section());
  return config;
}

VlmConfig read_vlm_config_file(const std::string& path) {
  const nlohmann::json file = read_json_file(path);
  return read_vlm_config(JsonFields(file, path));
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
