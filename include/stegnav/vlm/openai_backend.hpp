#pragma once
// A backend for any OpenAI-compatible chat-completions endpoint (OpenAI,
// vLLM, llama.cpp's server, ...): POST <base_url>/chat/completions with the
// messages, images as base64 data URLs. Retries 429, 5xx and network errors
// with exponential backoff and jitter (honouring Retry-After); at most
// `concurrency` requests in flight, shared by every thread using the object.
// The API key lives only in memory: it is never logged, never part of an
// error message, an identity or a cache record.
#include <memory>
#include <string>

#include "stegnav/vlm/backend.hpp"
#include "stegnav/vlm/openai_wire.hpp"
#include "stegnav/vlm/retry_policy.hpp"

namespace stegnav::vlm {

struct OpenAiOptions {
  std::string base_url = "https://api.openai.com/v1";  // API root; "/chat/completions" is appended
  std::string model = "gpt-5.4-mini";                  // the paper's backbone
  ChatParameters chat;                                 // temperature, max tokens, n, images
  long connect_timeout_ms = 10000;                     // connect limit per attempt (in milliseconds)
  long total_timeout_ms = 120000;                      // whole-attempt limit (in milliseconds)
  RetryPolicy retry;                                   // which failures are retried, and the waits
  int concurrency = 4;                                 // most requests in flight at once, >= 1

  // Throws stegnav::Error naming the bad field (prefix `where`, e.g. "vlm.json").
  void validate(const std::string& where) const;
};

class OpenAiBackend : public Backend {
 public:
  // An empty api_key sends no Authorization header (local servers).
  OpenAiBackend(OpenAiOptions options, std::string api_key);
  ~OpenAiBackend() override;

  // Throws stegnav::Error with one line naming the endpoint: for a 4xx other
  // than 429 at once, for a malformed reply at once, and after the last retry
  // with the last status or network error.
  VlmReply complete(const VlmRequest& request) override;
  // {"openai", model, chat.to_json()}.
  BackendIdentity identity() const override;
  // "<base_url>/chat/completions".
  const std::string& endpoint() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stegnav::vlm
