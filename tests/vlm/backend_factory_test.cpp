#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>

#include "sample_requests.hpp"
#include "stegnav/vlm/backend_factory.hpp"
#include "support/http_test_server.hpp"
#include "support/temp_dir.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using stegnav::test::HttpTestServer;
using stegnav::test::chat_reply;

namespace {

constexpr const char* kEnv = "STEGNAV_TEST_VLM_KEY";
constexpr const char* kKey = "sk-factory-KNOWN-KEY";

VlmConfig openai_config(const std::string& base_url) {
  VlmConfig config;
  config.backend = "openai";
  config.base_url = base_url;
  config.api_key_env = kEnv;
  config.retries.max_retries = 0;
  config.connect_timeout_ms = 200;
  config.total_timeout_ms = 1000;
  return config;
}

}  // namespace

TEST_CASE("the offline backend is not available yet", "[vlm][factory]") {
  CHECK_THROWS_WITH(make_backend(VlmConfig{}),
                    "vlm backend \"offline\" is not available yet (the offline reasoner comes with the agent)");
}

TEST_CASE("the key comes from the environment and is sent, not shown", "[vlm][factory]") {
  HttpTestServer server(HttpTestServer::sequence({chat_reply("Yes")}));
  ::setenv(kEnv, kKey, 1);
  VlmClient client = make_client(openai_config(server.base_url()));
  ::unsetenv(kEnv);
  CHECK(client.complete(samples::stop_request()).text == "Yes");
  CHECK(server.requests().at(0).headers.at("authorization") == std::string("Bearer ") + kKey);
  CHECK(client.backend().identity().parameters.dump().find(kKey) == std::string::npos);
}

TEST_CASE("a missing key is an error naming the variable", "[vlm][factory]") {
  ::unsetenv(kEnv);
  CHECK_THROWS_WITH(make_backend(openai_config("http://127.0.0.1:9/v1")),
                    Catch::StartsWith("vlm: no API key: environment variable STEGNAV_TEST_VLM_KEY is not set"));
  VlmConfig no_key = openai_config("http://127.0.0.1:9/v1");
  no_key.api_key_env = "";
  CHECK(read_api_key(no_key).empty());
}

TEST_CASE("a key file wins over the environment", "[vlm][factory]") {
  stegnav::test::TempDir dir;
  std::ofstream(dir.path("key")) << "  " << kKey << "  \nsecond line\n";
  VlmConfig config = openai_config("http://127.0.0.1:9/v1");
  config.api_key_file = dir.path("key");
  CHECK(read_api_key(config) == kKey);
  std::ofstream(dir.path("empty")) << "\n";
  config.api_key_file = dir.path("empty");
  CHECK_THROWS_WITH(read_api_key(config), dir.path("empty") + ": the API key file's first line is empty");
  config.api_key_file = dir.path("absent");
  CHECK_THROWS_WITH(read_api_key(config), dir.path("absent") + ": cannot open the API key file");
}

TEST_CASE("replay needs no key and no network", "[vlm][factory]") {
  stegnav::test::TempDir dir;
  std::string base_url;
  {
    HttpTestServer server(HttpTestServer::sequence({chat_reply("No")}));
    base_url = server.base_url();
    VlmConfig record = openai_config(base_url);
    record.cache_dir = dir.root();
    record.cache_mode = CacheMode::record;
    ::setenv(kEnv, kKey, 1);
    make_backend(record)->complete(samples::stop_request());
    ::unsetenv(kEnv);
  }
  VlmConfig replay = openai_config(base_url);
  replay.cache_dir = dir.root();
  apply_vlm_overrides({std::string("replay"), std::nullopt, std::nullopt}, &replay);
  VlmClient client = make_client(replay);
  const VlmReply reply = client.complete(samples::stop_request());
  CHECK(reply.text == "No");
  CHECK(reply.meta.cache_hit);
  CHECK(client.accounting().totals(PromptKind::stop_verification).cache_hits == 1);
}
