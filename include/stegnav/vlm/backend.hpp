#pragma once
// The one interface every VLM backend implements: the OpenAI-compatible HTTP
// backend, the record/replay cache wrapped around another backend, and the
// offline reasoner (which receives exactly the messages an HTTP VLM would
// receive, text and images, and nothing else).
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "stegnav/vlm/message.hpp"

namespace stegnav::vlm {

// Everything besides the messages that decides what a backend answers: it is
// part of the cache key. Never holds credentials.
struct BackendIdentity {
  std::string backend;        // "openai", "offline", ...
  std::string model;          // the model name
  nlohmann::json parameters;  // decoding and image settings (temperature, max tokens, n, image size, ...)
};

class Backend {
 public:
  virtual ~Backend() = default;

  // Answers one request. Safe to call from several threads at once. Throws
  // stegnav::Error with a one-line message when no reply can be had.
  virtual VlmReply complete(const VlmRequest& request) = 0;
  virtual BackendIdentity identity() const = 0;
};

using BackendPtr = std::unique_ptr<Backend>;

}  // namespace stegnav::vlm
