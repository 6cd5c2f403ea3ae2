#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sample_requests.hpp"
#include "stegnav/vlm/offline_reasoner.hpp"
#include "stegnav/vlm/output_parsers.hpp"
#include "support/run_command.hpp"
#include "stegnav/vlm/backend_factory.hpp"
#include "support/http_test_server.hpp"
#include "support/temp_dir.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using stegnav::test::HttpTestServer;
using stegnav::test::chat_reply;

namespace {

constexpr const char* kEnv = "STEGNAV_TEST_VLM_KEY";
constexpr const char* kFactoryKey = "sk-factory-KNOWN-KEY";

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

namespace {

VlmConfig offline_config() {
  VlmConfig config;  // backend "offline" by default
  config.offline.priors_path = stegnav::test::source_dir() + "/configs/priors/reasoner.json";
  config.offline.room_priors_path = stegnav::test::source_dir() + "/configs/priors/room_categories.json";
  return config;
}

}  // namespace

TEST_CASE("the offline backend is the offline reasoner", "[vlm][factory]") {
  const BackendPtr backend = make_backend(offline_config());
  CHECK(dynamic_cast<OfflineReasoner*>(backend.get()) != nullptr);
  CHECK(backend->identity().backend == "offline");
  CHECK(backend->identity().model == "offline-reasoner-v1");
  const VlmReply reply = backend->complete(samples::stop_request());
  CHECK(reply.meta.backend == "offline");
  // the sample carries prompt 4's system line and output format; no sofa was seen
  CHECK_FALSE(parse_yes_no(reply.text));
}

TEST_CASE("the offline backend records and replays through the cache", "[vlm][factory]") {
  stegnav::test::TempDir dir;
  VlmConfig record = offline_config();
  record.cache_dir = dir.root();
  record.cache_mode = CacheMode::record;
  const std::string text = make_backend(record)->complete(samples::stop_request()).text;
  VlmConfig replay = record;
  replay.cache_mode = CacheMode::replay;
  const VlmReply again = make_backend(replay)->complete(samples::stop_request());
  CHECK(again.text == text);
  CHECK(again.meta.cache_hit);
}

TEST_CASE("a bad offline priors path is an error naming the file", "[vlm][factory]") {
  VlmConfig config = offline_config();
  config.offline.room_priors_path = "/nonexistent/rooms.json";
  CHECK_THROWS_WITH(make_backend(config), "/nonexistent/rooms.json: cannot open file");
}

TEST_CASE("the key comes from the environment and is sent, not shown", "[vlm][factory]") {
  HttpTestServer server(HttpTestServer::sequence({chat_reply("Yes")}));
  ::setenv(kEnv, kFactoryKey, 1);
  VlmClient client = make_client(openai_config(server.base_url()));
  ::unsetenv(kEnv);
  CHECK(client.complete(samples::stop_request()).text == "Yes");
  CHECK(server.requests().at(0).headers.at("authorization") == std::string("Bearer ") + kFactoryKey);
  CHECK(client.backend().identity().parameters.dump().find(kFactoryKey) == std::string::npos);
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
  std::ofstream(dir.path("key")) << "  " << kFactoryKey << "  \nsecond line\n";
  VlmConfig config = openai_config("http://127.0.0.1:9/v1");
  config.api_key_file = dir.path("key");
  CHECK(read_api_key(config) == kFactoryKey);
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
    ::setenv(kEnv, kFactoryKey, 1);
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
