#include "stegnav/vlm/backend_factory.hpp"

#include <cstdlib>
#include <fstream>

#include "stegnav/core/error.hpp"
#include "stegnav/vlm/offline_reasoner.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm {

OpenAiOptions openai_options(const VlmConfig& config) {
  OpenAiOptions options;
  options.base_url = config.base_url;
  options.model = config.model;
  options.chat.temperature = config.temperature;
  options.chat.max_tokens = config.max_tokens;
  options.chat.max_tokens_field = config.max_tokens_field;
  options.chat.n = config.n;
  options.chat.image = config.image;
  options.connect_timeout_ms = config.connect_timeout_ms;
  options.total_timeout_ms = config.total_timeout_ms;
  options.retry = config.retries;
  options.concurrency = config.concurrency;
  return options;
}

std::string read_api_key(const VlmConfig& config) {
  if (!config.api_key_file.empty()) {
    std::ifstream in(config.api_key_file);
    if (!in) throw Error(cat(config.api_key_file, ": cannot open the API key file"));
    std::string line;
    std::getline(in, line);
    const std::string key = detail::trim(line);
    if (key.empty()) throw Error(cat(config.api_key_file, ": the API key file's first line is empty"));
    return key;
  }
  if (config.api_key_env.empty()) return "";
  const char* value = std::getenv(config.api_key_env.c_str());
  const std::string key = value == nullptr ? "" : detail::trim(value);
  if (key.empty()) {
    throw Error(cat("vlm: no API key: environment variable ", config.api_key_env,
                    " is not set (or set api_key_file, or api_key_env \"\" for a server without keys)"));
  }
  return key;
}

BackendPtr make_backend(const VlmConfig& config) {
  config.validate("vlm config");
  BackendPtr backend;
  if (config.backend == "offline") {
    // the embedded default: no network, no key
    backend = std::make_unique<OfflineReasoner>(config.offline, config.image);
  } else {
    // replay never reaches the network, so it needs no key
    const std::string key = config.cache_mode == CacheMode::replay ? "" : read_api_key(config);
    backend = std::make_unique<OpenAiBackend>(openai_options(config), key);
  }
  if (config.cache_mode == CacheMode::off) return backend;
  return std::make_unique<CachedBackend>(std::move(backend), config.cache_dir, config.cache_mode);
}

VlmClient make_client(const VlmConfig& config) {
  return VlmClient(make_backend(config), config.prices);
}

}  // namespace stegnav::vlm
