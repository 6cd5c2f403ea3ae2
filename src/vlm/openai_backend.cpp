#include "stegnav/vlm/openai_backend.hpp"

#include <chrono>
#include <mutex>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "http_transport.hpp"
#include "stegnav/core/elapsed.hpp"

namespace stegnav::vlm {
namespace {

using Clock = std::chrono::steady_clock;

std::string chat_endpoint(std::string base_url) {
  while (!base_url.empty() && base_url.back() == '/') base_url.pop_back();
  return base_url + "/chat/completions";
}

// What one attempt came to, for the retry loop.
enum class AttemptOutcome { success, retry, fail };

}  // namespace

void OpenAiOptions::validate(const std::string& where) const {
  if (base_url.rfind("http://", 0) != 0 && base_url.rfind("https://", 0) != 0) {
    throw Error(cat(where, ": base_url = \"", base_url, "\": must start with http:// or https://"));
  }
  if (model.empty()) throw Error(cat(where, ": model: must not be empty"));
  chat.validate(where);
  if (connect_timeout_ms < 1) {
    throw Error(cat(where, ": timeouts.connect_ms = ", connect_timeout_ms, ": must be >= 1"));
  }
  if (total_timeout_ms < connect_timeout_ms) {
    throw Error(cat(where, ": timeouts.total_ms = ", total_timeout_ms,
                    ": must be >= timeouts.connect_ms = ", connect_timeout_ms));
  }
  retry.validate(cat(where, ": retries"));
  if (concurrency < 1 || concurrency > 1024) {
    throw Error(cat(where, ": concurrency = ", concurrency, ": must be in [1, 1024]"));
  }
}

struct OpenAiBackend::Impl {
  OpenAiOptions options;
  std::string api_key;  // never copied into a message, a record or a log line
  std::string endpoint;
  detail::ConnectionPool pool;
  std::mutex random_mutex;
  std::mt19937_64 random{std::random_device{}()};

  Impl(OpenAiOptions o, std::string key)
      : options(std::move(o)), api_key(std::move(key)), endpoint(chat_endpoint(options.base_url)),
        pool(options.concurrency) {}

  double unit_random() {
    std::lock_guard<std::mutex> lock(random_mutex);
    return std::uniform_real_distribution<double>(0.0, 1.0)(random);
  }

  // Any text that might reach a message, with the key masked (a server may
  // echo it, e.g. in a 401 body).
  std::string redact(std::string text) const {
    if (api_key.empty()) return text;
    for (size_t at = text.find(api_key); at != std::string::npos; at = text.find(api_key, at)) {
      text.replace(at, api_key.size(), "***");
    }
    return text;
  }

  std::vector<std::string> headers() const {
    std::vector<std::string> lines = {"Content-Type: application/json", "Accept: application/json"};
    if (!api_key.empty()) lines.push_back("Authorization: Bearer " + api_key);
    return lines;
  }

  // One POST; on failure `last_error` says why in a few words.
  AttemptOutcome attempt(const std::string& body, double* queue_ms, detail::HttpResponse* response,
                         std::string* last_error) {
    const Clock::time_point queued = Clock::now();
    detail::ConnectionPool::Lease connection = pool.acquire();
    *queue_ms += ms_since(queued);
    *response = connection->post(endpoint, headers(),
                                 body, {options.connect_timeout_ms, options.total_timeout_ms});
    if (!response->network_error.empty()) {
      *last_error = redact("network error: " + response->network_error);
      return AttemptOutcome::retry;
    }
    if (response->status >= 200 && response->status < 300) return AttemptOutcome::success;
    *last_error = redact(cat("HTTP ", response->status, ": ", error_summary(response->body)));
    return is_retryable_status(response->status) ? AttemptOutcome::retry : AttemptOutcome::fail;
  }

  VlmReply reply_from(const detail::HttpResponse& response, const VlmRequest& request) const {
    ChatCompletion completion;
    try {
      completion = parse_chat_completion(response.body, "POST " + endpoint);
    } catch (const Error& e) {
      throw Error(redact(e.what()));
    }
    VlmReply reply;
    reply.text = std::move(completion.text);
    reply.meta.backend = "openai";
    reply.meta.model = options.model;
    reply.meta.kind = request.kind;
    reply.meta.prompt_tokens = completion.prompt_tokens;
    reply.meta.completion_tokens = completion.completion_tokens;
    reply.meta.finish_reason = completion.finish_reason;
    return reply;
  }
};

OpenAiBackend::OpenAiBackend(OpenAiOptions options, std::string api_key) {
  options.validate("openai backend");
  impl_ = std::make_unique<Impl>(std::move(options), std::move(api_key));
}

OpenAiBackend::~OpenAiBackend() = default;

const std::string& OpenAiBackend::endpoint() const { return impl_->endpoint; }

BackendIdentity OpenAiBackend::identity() const {
  return {"openai", impl_->options.model, impl_->options.chat.to_json()};
}

VlmReply OpenAiBackend::complete(const VlmRequest& request) {
  const Clock::time_point start = Clock::now();
  std::string body;
  try {
    body = build_chat_request(impl_->options.model, impl_->options.chat, request).dump();
  } catch (const nlohmann::json::type_error& e) {
    throw Error(cat("vlm request (", to_string(request.kind), "): cannot serialise: ", e.what()));
  }
  const RetryPolicy& retry = impl_->options.retry;
  double queue_ms = 0.0;
  std::string last_error;
  for (int attempt = 0; attempt <= retry.max_retries; ++attempt) {
    detail::HttpResponse response;
    const AttemptOutcome outcome = impl_->attempt(body, &queue_ms, &response, &last_error);
    if (outcome == AttemptOutcome::success) {
      VlmReply reply = impl_->reply_from(response, request);
      reply.meta.retries = attempt;
      reply.meta.queue_ms = queue_ms;
      reply.meta.latency_ms = ms_since(start);
      return reply;
    }
    if (outcome == AttemptOutcome::fail) throw Error(cat("POST ", impl_->endpoint, ": ", last_error));
    if (attempt == retry.max_retries) break;
    // wait without holding a connection, so other threads may go on
    const double wait_ms = retry.delay_ms(attempt, impl_->unit_random(), response.retry_after_ms);
    std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(wait_ms));
  }
  throw Error(cat("POST ", impl_->endpoint, ": giving up after ", retry.max_retries + 1,
                  " attempts; last: ", last_error));
}

}  // namespace stegnav::vlm
