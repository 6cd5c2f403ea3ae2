#include <catch2/catch.hpp>

#include <algorithm>
#include <iostream>
#include <thread>

#include "offline_prompts.hpp"
#include "stegnav/vlm/backend_factory.hpp"
#include "stegnav/vlm/client.hpp"
#include "stegnav/vlm/output_parsers.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using namespace stegnav::vlm::offline_test;

namespace {

// One request of each prompt, filled from the templates.
VlmRequest prefilter_request() {
  Fill fill;
  fill.fields["<QUESTION>"] = "Can you find the chair?";
  fill.fields["<SCENE_GRAPH>"] = "1: chair, bedroom, [2]\n2: bed, bedroom, [1]\n3: sofa, living room, []";
  fill.fields["<MAX_SELECTED>"] = "20";
  return fill_prompt("prefilter", PromptKind::category_prefilter, fill);
}

VlmRequest grounding_request() {
  Fill fill;
  fill.fields["<CLASS>"] = "chair";
  fill.fields["<QUERY_LINE>"] = "Reference image:";
  fill.images["<REFERENCE_IMAGE>"] = solid(32, kRed);
  fill.lists["<CANDIDATES>"] = {{"Instance 4: chair, room bedroom, position (1.00, 2.00, 0.40), near 5 bed",
                                 solid(32, kRed)},
                                {"Instance 6: chair, room kitchen, position (3.00, 2.00, 0.40), near (none)",
                                 solid(32, kBlue)}};
  return fill_prompt("grounding", PromptKind::instance_grounding, fill);
}

VlmRequest navigation_request() {
  Fill fill;
  fill.fields["<B>"] = "50";
  fill.fields["<QUESTION>"] = "Can you find the chair?";
  fill.fields["<SERIALIZED_EVENT_GRAPH>"] =
      "Query Event: target chair, modality object\nAgent Node: position (0.00, 0.00), heading 0 deg, step 1 of 50\n"
      "Object Nodes:\n(none)\nFrontier Nodes:\n"
      "Frontier 1: position (2.00, 1.00), reachable yes, path cost 2.50 m, gain 3.00 m2, visited no, anchors [], image 1\n"
      "Frontier 2: position (2.00, 1.00), reachable yes, path cost 2.50 m, gain 3.00 m2, visited no, anchors [], image 2\n"
      "Object Relations:\n(none)\nRecent Events:\n(none)\nHistorical Anchors:\n(none)\n"
      "Visual Evidence:\nImage 1: frontier 1\nImage 2: frontier 2";
  fill.lists["<ORDERED_IMAGE_LIST>"] = {{"Image 1: frontier 1", solid(32, kGreen)},
                                        {"Image 2: frontier 2", solid(32, kBlue)}};
  return fill_prompt("navigation", PromptKind::navigation, fill);
}

VlmRequest verification_request() {
  Fill fill;
  fill.fields["<QUESTION>"] = "Can you find the chair?";
  fill.lists["<TERMINAL_OBSERVATIONS>"] = {
      {"Observation 1 (step 4, view 0): detector sees chair 0.88 at 1.10 m", solid(32, kRed)}};
  return fill_prompt("verification", PromptKind::stop_verification, fill);
}

VlmRequest identity_request() {
  Fill fill;
  fill.fields["<OLD_QUERY>"] = "Can you find the chair shown in the reference image?";
  fill.fields["<NEW_QUERY>"] = "Can you find the chair shown in the reference image?";
  fill.images["<OLD_REFERENCE_IMAGE>"] = solid(32, kRed);
  fill.images["<NEW_REFERENCE_IMAGE>"] = solid(32, kRed);
  return fill_prompt("identity", PromptKind::identity_verification, fill);
}

// Parses `reply` as the reply to `kind`'s request above; throws ParseError.
void parse_as(PromptKind kind, const std::string& reply) {
  switch (kind) {
    case PromptKind::category_prefilter: parse_ranked_ids(reply, {1, 2, 3}); break;
    case PromptKind::instance_grounding: parse_grounding_scores(reply, {4, 6}); break;
    case PromptKind::navigation: parse_navigation_choice(reply, {{}, {1, 2}, {1, 2}}); break;
    case PromptKind::stop_verification:
    case PromptKind::identity_verification: parse_yes_no(reply); break;
  }
}

std::vector<VlmRequest> all_requests() {
  return {prefilter_request(), grounding_request(), navigation_request(), verification_request(),
          identity_request()};
}

}  // namespace

TEST_CASE("every reply of the offline reasoner parses with its prompt's parser", "[vlm][offline]") {
  OfflineReasoner reasoner(test_config());
  for (const VlmRequest& request : all_requests()) {
    const VlmReply reply = reasoner.complete(request);
    INFO(to_string(request.kind) << ": " << reply.text);
    CHECK_NOTHROW(parse_as(request.kind, reply.text));
  }
}

TEST_CASE("the offline reasoner is deterministic for a seed", "[vlm][offline]") {
  for (const VlmRequest& request : all_requests()) {
    OfflineReasoner a(test_config(7));
    OfflineReasoner b(test_config(7));
    CHECK(a.complete(request).text == b.complete(request).text);
    CHECK(a.complete(request).text == a.complete(request).text);
  }
  // the two frontiers are tied: the seed decides, and both are chosen by some seed
  std::set<int> chosen;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    OfflineReasoner reasoner(test_config(seed));
    chosen.insert(parse_navigation_choice(reasoner.complete(navigation_request()).text, {{}, {1, 2}, {}}).id);
  }
  CHECK(chosen == std::set<int>{1, 2});
}

TEST_CASE("the offline reasoner never reads the request kind", "[vlm][offline]") {
  OfflineReasoner reasoner(test_config(3));
  for (const VlmRequest& request : all_requests()) {
    const std::string expected = reasoner.complete(request).text;
    for (PromptKind other : all_prompt_kinds()) {
      VlmRequest relabelled = request;
      relabelled.kind = other;
      CHECK(reasoner.answer(relabelled.messages) == expected);
      CHECK(reasoner.complete(relabelled).text == expected);
    }
  }
}

TEST_CASE("an unknown prompt gets a reply no parser accepts", "[vlm][offline]") {
  OfflineReasoner reasoner(test_config());
  VlmRequest request;
  request.messages.push_back({Role::system, {text_part("You are a helpful assistant.")}});
  request.messages.push_back({Role::user, {text_part("What is the capital of France? Answer Yes or No.")}});
  const std::string reply = reasoner.complete(request).text;
  CHECK(reply == "I cannot answer this request.");
  CHECK_THROWS_AS(parse_yes_no(reply), ParseError);
  CHECK_THROWS_AS(parse_ranked_ids(reply, {1}), ParseError);
  CHECK_THROWS_AS(parse_grounding_scores(reply, {1}), ParseError);
  CHECK_THROWS_AS(parse_navigation_choice(reply, {{1}, {1}, {1}}), ParseError);
}

TEST_CASE("a re-ask gets the same answer as the task", "[vlm][offline]") {
  OfflineReasoner reasoner(test_config());
  const VlmRequest task = verification_request();
  VlmRequest reask = reask_request(task, "Maybe", "the first word is not Yes or No");
  CHECK(reasoner.complete(reask).text == reasoner.complete(task).text);
}

TEST_CASE("offline replies carry metadata for accounting", "[vlm][offline]") {
  VlmClient client(std::make_unique<OfflineReasoner>(test_config()), {});
  const VlmRequest request = grounding_request();
  const VlmReply reply = client.complete(request);
  CHECK(reply.meta.backend == "offline");
  CHECK(reply.meta.model == "offline-reasoner-v1");
  CHECK(reply.meta.kind == PromptKind::instance_grounding);
  CHECK(reply.meta.prompt_tokens > 3 * OfflineReasoner::kImageTokens);  // three images and the text
  CHECK(reply.meta.completion_tokens == static_cast<long>((reply.text.size() + 3) / 4));
  CHECK(reply.meta.latency_ms >= 0.0);
  CHECK_FALSE(reply.meta.cache_hit);
  const auto totals = client.accounting().totals(PromptKind::instance_grounding);
  CHECK(totals.calls == 1);
  CHECK(totals.prompt_tokens == reply.meta.prompt_tokens);
  const BackendIdentity identity = client.backend().identity();
  CHECK(identity.backend == "offline");
  CHECK(identity.parameters.at("priors_sha256").get<std::string>().size() == 64);
  CHECK(identity.parameters.at("room_priors_sha256").get<std::string>().size() == 64);
  CHECK_FALSE(identity.parameters.contains("priors_path"));
}

TEST_CASE("the offline reasoner answers from several threads at once", "[vlm][offline]") {
  OfflineReasoner reasoner(test_config());
  const std::vector<VlmRequest> requests = all_requests();
  std::vector<std::string> expected;
  for (const VlmRequest& r : requests) expected.push_back(reasoner.complete(r).text);
  std::vector<std::string> got(requests.size() * 4);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < got.size(); ++t) {
    threads.emplace_back([&, t] { got[t] = reasoner.complete(requests[t % requests.size()]).text; });
  }
  for (std::thread& thread : threads) thread.join();
  for (size_t t = 0; t < got.size(); ++t) CHECK(got[t] == expected[t % requests.size()]);
}

TEST_CASE("offline reasoner figures", "[.figures]") {
  // median wall time of complete() per prompt, small (32 x 32) images resized to 512 x 512
  OfflineReasoner reasoner(test_config());
  for (const VlmRequest& request : all_requests()) {
    std::vector<double> ms;
    std::string text;
    for (int i = 0; i < 9; ++i) {
      const VlmReply reply = reasoner.complete(request);
      ms.push_back(reply.meta.latency_ms);
      text = reply.text;
    }
    std::sort(ms.begin(), ms.end());
    std::cout << to_string(request.kind) << ": median " << ms[ms.size() / 2] << " ms\n" << text << "\n";
  }
}
