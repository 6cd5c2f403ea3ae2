// ask(): parse, one re-ask, then the fallback; against the real test server.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "sample_requests.hpp"
#include "stegnav/vlm/client.hpp"
#include "stegnav/vlm/openai_backend.hpp"
#include "support/http_test_server.hpp"
#include "support/json_schema.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using stegnav::test::HttpTestServer;
using stegnav::test::chat_reply;
using stegnav::test::error_reply;

namespace {

VlmClient client_for(const HttpTestServer& server) {
  OpenAiOptions options;
  options.base_url = server.base_url();
  options.model = "test-model";
  options.retry.max_retries = 0;
  options.connect_timeout_ms = 200;
  options.total_timeout_ms = 1000;
  return VlmClient(std::make_unique<OpenAiBackend>(options, "k"), {{"test-model", {1.0, 2.0}}});
}

const NavigationIds kClientIds{{3, 12}, {7}, {}};

NavigationChoice nearest_frontier() {
  NavigationChoice choice;
  choice.target = NavigationChoice::Target::frontier;
  choice.id = 7;
  return choice;
}

auto navigation_parser() {
  return [](std::string_view reply) { return parse_navigation_choice(reply, kClientIds); };
}

}  // namespace

TEST_CASE("a reply that parses is used as it is", "[vlm][ask]") {
  HttpTestServer server(HttpTestServer::sequence({chat_reply("Object 12\nclosest match")}));
  VlmClient client = client_for(server);
  const auto asked = client.ask(samples::navigation_request(), navigation_parser(), nearest_frontier);
  CHECK(asked.outcome == AskOutcome::parsed);
  CHECK(asked.value.id == 12);
  CHECK(asked.reasks == 0);
  CHECK(asked.replies.size() == 1);
  CHECK(client.accounting().totals(PromptKind::navigation).calls == 1);
  CHECK(client.accounting().totals(PromptKind::navigation).reasks == 0);
}

TEST_CASE("an unparseable reply gets one re-ask carrying the error", "[vlm][ask]") {
  HttpTestServer server(HttpTestServer::sequence({chat_reply("I would go to Object 99."), chat_reply("Object 3")}));
  VlmClient client = client_for(server);
  const auto asked = client.ask(samples::navigation_request(), navigation_parser(), nearest_frontier);
  CHECK(asked.outcome == AskOutcome::parsed_after_reask);
  CHECK(asked.value.id == 3);
  CHECK(asked.reasks == 1);
  REQUIRE(asked.parse_errors.size() == 1);
  CHECK(client.accounting().totals(PromptKind::navigation).reasks == 1);
  CHECK(client.accounting().totals(PromptKind::navigation).calls == 2);

  // the re-ask is the conversation so far plus the rejected reply and the error
  const auto body = nlohmann::json::parse(server.requests().at(1).body);
  const auto& messages = body["messages"];
  REQUIRE(messages.size() == 4);
  CHECK(messages[2]["role"] == "assistant");
  CHECK(messages[2]["content"] == "I would go to Object 99.");
  CHECK(messages[3]["role"] == "user");
  CHECK(messages[3]["content"].get<std::string>().find(asked.parse_errors[0]) != std::string::npos);
}

TEST_CASE("two unparseable replies end in the fallback, counted", "[vlm][ask]") {
  HttpTestServer server(HttpTestServer::sequence({chat_reply("Maybe."), chat_reply("Still maybe.")}));
  VlmClient client = client_for(server);
  const auto asked = client.ask(samples::stop_request(), parse_yes_no, [] { return false; });
  CHECK(asked.outcome == AskOutcome::fallback);
  CHECK(asked.fell_back);
  CHECK_FALSE(asked.value);
  CHECK(asked.parse_errors.size() == 2);
  const KindTotals totals = client.accounting().totals(PromptKind::stop_verification);
  CHECK(totals.calls == 2);
  CHECK(totals.reasks == 1);
  CHECK(totals.fallbacks == 1);
  CHECK(totals.cost_usd == Approx(2 * (12 * 1.0 + 3 * 2.0) / 1e6));
  CHECK(server.request_count() == 2);
}

TEST_CASE("backend failures propagate and are counted, not parsed", "[vlm][ask]") {
  HttpTestServer server(HttpTestServer::sequence({error_reply(400, "bad request")}));
  VlmClient client = client_for(server);
  CHECK_THROWS_WITH(client.ask(samples::stop_request(), parse_yes_no, [] { return false; }),
                    Catch::Contains("HTTP 400: bad request"));
  CHECK(client.accounting().totals(PromptKind::stop_verification).failures == 1);
  CHECK(client.accounting().totals(PromptKind::stop_verification).fallbacks == 0);
}

TEST_CASE("the re-ask template is kept once, with its hash", "[vlm][ask]") {
  CHECK(reask_template().find("{error}") != std::string::npos);
  CHECK(reask_template_hash().size() == 64);
  const VlmRequest reask = reask_request(samples::stop_request(), "", "yes/no reply: empty");
  REQUIRE(reask.messages.size() == 4);
  CHECK(reask.messages[2].role == Role::assistant);
  CHECK(reask.messages[3].parts[0].text.find("yes/no reply: empty") != std::string::npos);
  CHECK(reask.messages[3].parts[0].text.find("{error}") == std::string::npos);
}
