// The HTTP backend against a real server on 127.0.0.1 (tests/support).
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "sample_requests.hpp"
#include "stegnav/vlm/openai_backend.hpp"
#include "support/http_test_server.hpp"
#include "support/json_schema.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using stegnav::test::HttpTestServer;
using stegnav::test::ScriptedResponse;
using stegnav::test::chat_reply;
using stegnav::test::error_reply;

namespace {

constexpr const char* kBackendKey = "sk-test-SECRET-0123456789";

// Fast settings: short timeouts and backoff, so every test takes well under a second.
OpenAiOptions fast_options(const HttpTestServer& server) {
  OpenAiOptions options;
  options.base_url = server.base_url();
  options.model = "test-model";
  options.connect_timeout_ms = 200;
  options.total_timeout_ms = 1000;
  options.retry.max_retries = 2;
  options.retry.initial_backoff_ms = 5;
  options.retry.max_backoff_ms = 20;
  return options;
}

ScriptedResponse with_action(ScriptedResponse response, ScriptedResponse::Action action) {
  response.action = action;
  return response;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_CASE("a reply comes back with its metadata", "[vlm][http]") {
  HttpTestServer server(HttpTestServer::sequence({chat_reply("Object 3\nThe armchair is red.")}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  const VlmReply reply = backend.complete(samples::navigation_request());
  CHECK(reply.text == "Object 3\nThe armchair is red.");
  CHECK(reply.meta.backend == "openai");
  CHECK(reply.meta.model == "test-model");
  CHECK(reply.meta.kind == PromptKind::navigation);
  CHECK(reply.meta.prompt_tokens == 12);
  CHECK(reply.meta.completion_tokens == 3);
  CHECK(reply.meta.retries == 0);
  CHECK_FALSE(reply.meta.cache_hit);
  CHECK(reply.meta.latency_ms > 0.0);
  CHECK(reply.meta.finish_reason == "stop");

  const auto requests = server.requests();
  REQUIRE(requests.size() == 1);
  CHECK(requests[0].method == "POST");
  CHECK(requests[0].path == "/v1/chat/completions");
  CHECK(requests[0].headers.at("authorization") == std::string("Bearer ") + kBackendKey);
  CHECK(requests[0].headers.at("content-type") == "application/json");
  CHECK(backend.endpoint() == server.base_url() + "/chat/completions");
}

TEST_CASE("the request body the server receives validates against the schema", "[vlm][http][schema]") {
  const std::string path = stegnav::test::openai_schema_path();
  if (path.empty()) {
    WARN("SKIPPED: ../shared/reference/openai/chat-completions.schema.json is absent");
    return;
  }
  HttpTestServer server(HttpTestServer::sequence({chat_reply("Yes")}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  backend.complete(samples::navigation_request());
  backend.complete(samples::stop_request());
  const auto schema = stegnav::test::JsonSchema::load(path);
  for (const auto& request : server.requests()) {
    const auto errors = schema.validate(nlohmann::json::parse(request.body),
                                        "#/components/schemas/CreateChatCompletionRequest");
    CHECK(errors.empty());
  }
}

TEST_CASE("429 with Retry-After waits as long as the server asks", "[vlm][http]") {
  ScriptedResponse limited = error_reply(429, "Rate limit reached");
  limited.headers = {{"Retry-After", "1"}};
  HttpTestServer server(HttpTestServer::sequence({limited, chat_reply("No")}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  const auto start = std::chrono::steady_clock::now();
  const VlmReply reply = backend.complete(samples::stop_request());
  CHECK(seconds_since(start) >= 0.95);  // not the 5 ms backoff
  CHECK(reply.text == "No");
  CHECK(reply.meta.retries == 1);
  CHECK(server.request_count() == 2);
}

TEST_CASE("OpenAI's retry-after-ms header is honoured too", "[vlm][http]") {
  ScriptedResponse limited = error_reply(429, "Rate limit reached");
  limited.headers = {{"retry-after-ms", "250"}, {"Retry-After", "1"}};
  HttpTestServer server(HttpTestServer::sequence({limited, chat_reply("No")}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  const auto start = std::chrono::steady_clock::now();
  backend.complete(samples::stop_request());
  const double elapsed_s = seconds_since(start);
  CHECK(elapsed_s >= 0.24);
  CHECK(elapsed_s < 0.9);
}

TEST_CASE("500 then success is retried", "[vlm][http]") {
  HttpTestServer server(HttpTestServer::sequence({error_reply(500, "boom"), chat_reply("Frontier 7")}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  const VlmReply reply = backend.complete(samples::navigation_request());
  CHECK(reply.text == "Frontier 7");
  CHECK(reply.meta.retries == 1);
}

TEST_CASE("after the last retry the error names the endpoint and the last status", "[vlm][http]") {
  HttpTestServer server(HttpTestServer::sequence({error_reply(503, "overloaded")}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  CHECK_THROWS_WITH(backend.complete(samples::stop_request()),
                    "POST " + server.base_url() + "/chat/completions: giving up after 3 attempts; "
                    "last: HTTP 503: overloaded");
  CHECK(server.request_count() == 3);
}

TEST_CASE("a reply slower than the timeout is a network error, retried then reported", "[vlm][http]") {
  ScriptedResponse slow = chat_reply("Yes");
  slow.delay_ms = 1000;
  HttpTestServer server(HttpTestServer::sequence({slow}));
  OpenAiOptions options = fast_options(server);
  options.connect_timeout_ms = 100;
  options.total_timeout_ms = 150;
  options.retry.max_retries = 1;
  OpenAiBackend backend(options, kBackendKey);
  const auto start = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(backend.complete(samples::stop_request()),
                    Catch::Contains("giving up after 2 attempts; last: network error:") &&
                        Catch::Contains("imed out"));
  CHECK(seconds_since(start) < 0.9);
}

TEST_CASE("a slow reply within the timeout is fine", "[vlm][http]") {
  ScriptedResponse slow = chat_reply("Yes");
  slow.delay_ms = 100;
  HttpTestServer server(HttpTestServer::sequence({slow}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  CHECK(backend.complete(samples::stop_request()).text == "Yes");
}

TEST_CASE("malformed JSON is an error at once, not retried", "[vlm][http]") {
  ScriptedResponse garbage;
  garbage.body = "{\"choices\": [{\"message\": ";
  HttpTestServer server(HttpTestServer::sequence({garbage}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  CHECK_THROWS_WITH(backend.complete(samples::stop_request()),
                    Catch::StartsWith("POST " + server.base_url() + "/chat/completions: malformed reply JSON"));
  CHECK(server.request_count() == 1);
}

TEST_CASE("a truncated body is a network error and is retried", "[vlm][http]") {
  const ScriptedResponse truncated = with_action(chat_reply("Yes"), ScriptedResponse::Action::truncate);
  HttpTestServer server(HttpTestServer::sequence({truncated, chat_reply("Yes")}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  const VlmReply reply = backend.complete(samples::stop_request());
  CHECK(reply.text == "Yes");
  CHECK(reply.meta.retries == 1);

  HttpTestServer always(HttpTestServer::sequence({truncated}));
  OpenAiBackend failing(fast_options(always), kBackendKey);
  CHECK_THROWS_WITH(failing.complete(samples::stop_request()), Catch::Contains("last: network error"));
}

TEST_CASE("a dropped connection is retried", "[vlm][http]") {
  const ScriptedResponse dropped = with_action(chat_reply("Yes"), ScriptedResponse::Action::drop);
  HttpTestServer server(HttpTestServer::sequence({dropped, dropped, chat_reply("No")}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  const VlmReply reply = backend.complete(samples::stop_request());
  CHECK(reply.text == "No");
  CHECK(reply.meta.retries == 2);
}

TEST_CASE("a refused connection is a network error", "[vlm][http]") {
  std::string base_url;
  {
    HttpTestServer server(HttpTestServer::sequence({chat_reply("x")}));
    base_url = server.base_url();
  }
  OpenAiOptions options;
  options.base_url = base_url;
  options.retry.max_retries = 1;
  options.retry.initial_backoff_ms = 5;
  options.retry.max_backoff_ms = 5;
  OpenAiBackend backend(options, kBackendKey);
  CHECK_THROWS_WITH(backend.complete(samples::stop_request()),
                    Catch::Contains("giving up after 2 attempts; last: network error"));
}

TEST_CASE("other 4xx fail at once, with the key masked if the server echoes it", "[vlm][http]") {
  HttpTestServer server(HttpTestServer::sequence(
      {error_reply(401, std::string("Incorrect API key provided: ") + kBackendKey)}));
  OpenAiBackend backend(fast_options(server), kBackendKey);
  try {
    backend.complete(samples::stop_request());
    FAIL("no error");
  } catch (const Error& e) {
    const std::string message = e.what();
    CHECK(message == "POST " + server.base_url() + "/chat/completions: HTTP 401: Incorrect API key provided: ***");
    CHECK(message.find(kBackendKey) == std::string::npos);
  }
  CHECK(server.request_count() == 1);
}

TEST_CASE("without a key no Authorization header is sent", "[vlm][http]") {
  HttpTestServer server(HttpTestServer::sequence({chat_reply("Yes")}));
  OpenAiBackend backend(fast_options(server), "");
  backend.complete(samples::stop_request());
  CHECK(server.requests().at(0).headers.count("authorization") == 0);
}

TEST_CASE("the concurrency limit is shared by every thread using the backend", "[vlm][http]") {
  ScriptedResponse slow = chat_reply("Yes");
  slow.delay_ms = 100;
  HttpTestServer server(HttpTestServer::sequence({slow}));
  OpenAiOptions options = fast_options(server);
  options.concurrency = 2;
  OpenAiBackend backend(options, kBackendKey);
  std::vector<std::thread> threads;
  std::atomic<int> answered{0};
  std::atomic<double> max_queue_ms{0.0};
  for (int i = 0; i < 6; ++i) {
    threads.emplace_back([&] {
      const VlmReply reply = backend.complete(samples::stop_request());
      if (reply.text == "Yes") ++answered;
      for (double seen = max_queue_ms; reply.meta.queue_ms > seen &&
                                       !max_queue_ms.compare_exchange_weak(seen, reply.meta.queue_ms);) {
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  CHECK(answered == 6);
  CHECK(server.max_in_flight() == 2);
  CHECK(max_queue_ms > 150.0);  // the last pair waited for two rounds
}

TEST_CASE("backend options are validated naming the field", "[vlm]") {
  OpenAiOptions options;
  options.base_url = "api.openai.com";
  CHECK_THROWS_WITH(OpenAiBackend(options, ""),
                    "openai backend: base_url = \"api.openai.com\": must start with http:// or https://");
  options = OpenAiOptions{};
  options.total_timeout_ms = 5;
  CHECK_THROWS_WITH(OpenAiBackend(options, ""),
                    "openai backend: timeouts.total_ms = 5: must be >= timeouts.connect_ms = 10000");
  options = OpenAiOptions{};
  options.concurrency = 0;
  CHECK_THROWS_WITH(OpenAiBackend(options, ""), "openai backend: concurrency = 0: must be in [1, 1024]");
}
