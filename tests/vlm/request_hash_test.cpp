#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "sample_requests.hpp"
#include "stegnav/vlm/openai_wire.hpp"
#include "stegnav/vlm/request_hash.hpp"

using namespace stegnav;
using namespace stegnav::vlm;

namespace {

BackendIdentity openai_identity() { return {"openai", "gpt-5.4-mini", ChatParameters{}.to_json()}; }

}  // namespace

TEST_CASE("the request hash is stable across runs and builds", "[vlm]") {
  // a golden value: a change here means every recorded cache is invalidated,
  // so change it only together with the "stegnav-vlm-request-v1" format name
  VlmRequest request;
  request.kind = PromptKind::stop_verification;
  request.messages.push_back({Role::user, {text_part("Yes or no?"), image_part(samples::solid_image(2, 2, 1, 2, 3))}});
  const nlohmann::json canonical = canonical_request(openai_identity(), request);
  CHECK(canonical.dump() ==
        R"({"backend":"openai","format":"stegnav-vlm-request-v1","kind":"stop_verification",)"
        R"("messages":[{"parts":[{"text":"Yes or no?"},{"image":{"height":2,"rgb_sha256":")" +
            image_fingerprint(request.messages[0].parts[1].image) +
            R"(","width":2}}],"role":"user"}],"model":"gpt-5.4-mini",)"
        R"("parameters":{"image":{"detail":"auto","format":"png","jpeg_quality":0,"size_px":512},)"
        R"("max_tokens":4096,"n":1,"temperature":0.95}})");
  CHECK(request_hash(openai_identity(), request) == request_hash(openai_identity(), request));
  CHECK(request_hash(openai_identity(), request).size() == 64);
}

TEST_CASE("everything that decides the answer changes the hash", "[vlm]") {
  const VlmRequest base = samples::navigation_request();
  const std::string reference = request_hash(openai_identity(), base);

  BackendIdentity identity = openai_identity();
  identity.model = "gpt-5.4";
  CHECK(request_hash(identity, base) != reference);
  identity = openai_identity();
  identity.parameters["temperature"] = 0.5;
  CHECK(request_hash(identity, base) != reference);
  identity = openai_identity();
  identity.backend = "offline";
  CHECK(request_hash(identity, base) != reference);

  VlmRequest changed = base;
  changed.messages[1].parts[0].text += " ";
  CHECK(request_hash(openai_identity(), changed) != reference);
  changed = base;
  changed.messages[1].parts[1].image.at(5, 5, 1) ^= 1;  // one pixel, one bit
  CHECK(request_hash(openai_identity(), changed) != reference);
  changed = base;
  changed.kind = PromptKind::instance_grounding;
  CHECK(request_hash(openai_identity(), changed) != reference);
}

TEST_CASE("image fingerprints cover size and pixels", "[vlm]") {
  const RgbImage a = samples::solid_image(4, 2, 9, 9, 9);
  const RgbImage b = samples::solid_image(2, 4, 9, 9, 9);  // same bytes, other shape
  CHECK(image_fingerprint(a) != image_fingerprint(b));
  CHECK(image_fingerprint(a) == image_fingerprint(samples::solid_image(4, 2, 9, 9, 9)));
}

TEST_CASE("text that is not UTF-8 is an error, not a silent hash", "[vlm]") {
  VlmRequest request = samples::stop_request();
  request.messages[1].parts[0].text = "caf\xe9";
  CHECK_THROWS_WITH(request_hash(openai_identity(), request),
                    Catch::StartsWith("vlm request (stop_verification): cannot serialise:"));
}
