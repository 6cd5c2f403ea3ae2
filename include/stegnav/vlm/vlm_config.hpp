#pragma once
// The VLM section of a run config: a plain struct read strictly (an unknown
// key is an error naming the file and the field), and the CLI overrides
// --vlm offline|openai|replay, --vlm-base-url URL, --vlm-model NAME.
#include <optional>
#include <string>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/vlm/accounting.hpp"
#include "stegnav/vlm/image_encoding.hpp"
#include "stegnav/vlm/offline_reasoner.hpp"
#include "stegnav/vlm/response_cache.hpp"
#include "stegnav/vlm/retry_policy.hpp"

namespace stegnav::vlm {

struct VlmConfig {
  std::string backend = "offline";                     // "offline" or "openai"
  std::string base_url = "https://api.openai.com/v1";  // API root of an OpenAI-compatible server
  std::string model = "gpt-5.4-mini";                  // model name sent and priced
  std::string api_key_env = "OPENAI_API_KEY";          // variable holding the key; "" = no key
  std::string api_key_file;                            // when set, the key is this file's first line instead
  std::string cache_dir;                               // record/replay directory (needed unless cache_mode off)
  CacheMode cache_mode = CacheMode::off;               // off, record, replay, replay_or_record
  double temperature = 0.95;                           // in [0, 2] (paper: 0.95)
  int max_tokens = 4096;                               // output tokens per completion (paper: 4096)
  std::string max_tokens_field = "max_completion_tokens";  // or "max_tokens" for older servers
  int n = 1;                                           // completions per request (paper: 1)
  ImageEncoding image;                                 // size_px 512, png, jpeg_quality 90, detail auto
  long connect_timeout_ms = 10000;                     // "timeouts": {"connect_ms"}
  long total_timeout_ms = 120000;                      // "timeouts": {"total_ms"}, per attempt
  RetryPolicy retries;                                 // max_retries 4, backoff 500 ms .. 20 s
  int concurrency = 4;                                 // most requests in flight per backend
  PriceTable prices;                                   // model -> USD per million tokens
  OfflineReasonerConfig offline;                       // "offline": the offline reasoner (seed, priors, rule weights)

  // Throws stegnav::Error naming the bad field, prefixed by `where`.
  void validate(const std::string& where) const;
  // The field list (core/config_fields.hpp), in vlm_config.cpp.
  void serialize(ConfigReader* a);
  void serialize(ConfigWriter* a);
};

// Reads the fields of `fields` (e.g. JsonFields(file, "run.json").object("vlm"))
// over the defaults, validates, and rejects unknown keys.
VlmConfig read_vlm_config(JsonFields fields);

struct VlmOverrides {
  std::optional<std::string> vlm;       // --vlm offline|openai|replay
  std::optional<std::string> base_url;  // --vlm-base-url URL
  std::optional<std::string> model;     // --vlm-model NAME
};
// offline / openai choose the backend; replay keeps the configured backend
// and sets cache_mode replay (a cache_dir must be configured). Throws
// stegnav::Error naming the flag for a bad value.
void apply_vlm_overrides(const VlmOverrides& overrides, VlmConfig* config);

}  // namespace stegnav::vlm
