#pragma once
// Building the configured backend: the HTTP backend ("openai") or the offline
// reasoner ("offline", offline_reasoner.hpp), wrapped in the record/replay
// cache unless cache_mode is off.
#include <string>

#include "stegnav/vlm/backend.hpp"
#include "stegnav/vlm/client.hpp"
#include "stegnav/vlm/openai_backend.hpp"
#include "stegnav/vlm/vlm_config.hpp"

namespace stegnav::vlm {

// The HTTP backend's options from the config (everything but the key).
OpenAiOptions openai_options(const VlmConfig& config);

// The API key: the first line of api_key_file when set, else the variable
// api_key_env ("" when api_key_env is ""). Throws stegnav::Error naming the
// file or the variable (never the key) when it is missing or empty.
std::string read_api_key(const VlmConfig& config);

// Throws stegnav::Error for a missing key (openai) or a bad priors file
// (offline). In replay mode no key is read: the network is never used.
BackendPtr make_backend(const VlmConfig& config);

// make_backend(config) with the config's price table.
VlmClient make_client(const VlmConfig& config);

}  // namespace stegnav::vlm
