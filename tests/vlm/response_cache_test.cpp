#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sample_requests.hpp"
#include "stegnav/vlm/openai_backend.hpp"
#include "stegnav/vlm/request_hash.hpp"
#include "stegnav/vlm/response_cache.hpp"
#include "support/http_test_server.hpp"
#include "support/temp_dir.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using stegnav::test::HttpTestServer;
using stegnav::test::chat_reply;
namespace fs = std::filesystem;

namespace {

constexpr const char* kCacheKey = "sk-cache-test-KNOWN-KEY-42";

BackendPtr http_backend(const std::string& base_url) {
  OpenAiOptions options;
  options.base_url = base_url;
  options.model = "test-model";
  options.retry.max_retries = 0;
  options.connect_timeout_ms = 200;
  options.total_timeout_ms = 1000;
  return std::make_unique<OpenAiBackend>(options, kCacheKey);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> files_under(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path().string());
  }
  return files;
}

// Odd bytes: unicode, quotes, new lines, trailing spaces.
const std::string kReplyText = "Image 4, armchair  \n\"Reasoning\": the chair is \xc3\xa9l\xc3\xa9gant\t\n";

}  // namespace

TEST_CASE("record then replay gives byte-identical replies without network", "[vlm][cache]") {
  stegnav::test::TempDir dir;
  std::vector<std::string> recorded;
  std::string base_url;
  {
    HttpTestServer server([](const stegnav::test::RecordedRequest&, int index) {
      return chat_reply(kReplyText + std::to_string(index));
    });
    base_url = server.base_url();
    CachedBackend backend(http_backend(base_url), dir.root(), CacheMode::record);
    recorded.push_back(backend.complete(samples::navigation_request("chair")).text);
    recorded.push_back(backend.complete(samples::navigation_request("sofa")).text);
    recorded.push_back(backend.complete(samples::stop_request()).text);
    CHECK(server.request_count() == 3);
  }
  // the server is gone: replay must not need it
  CachedBackend replay(http_backend(base_url), dir.root(), CacheMode::replay);
  const VlmReply first = replay.complete(samples::navigation_request("chair"));
  CHECK(first.text == recorded[0]);
  CHECK(replay.complete(samples::navigation_request("sofa")).text == recorded[1]);
  CHECK(replay.complete(samples::stop_request()).text == recorded[2]);
  CHECK(first.meta.cache_hit);
  CHECK(first.meta.backend == "openai");
  CHECK(first.meta.model == "test-model");
  CHECK(first.meta.prompt_tokens == 12);
  CHECK(first.meta.request_hash.size() == 64);
}

TEST_CASE("a replay miss is an error naming the request hash", "[vlm][cache]") {
  stegnav::test::TempDir dir;
  CachedBackend replay(http_backend("http://127.0.0.1:9/v1"), dir.root(), CacheMode::replay);
  const std::string hash = request_hash(replay.identity(), samples::stop_request());
  CHECK_THROWS_WITH(replay.complete(samples::stop_request()),
                    "vlm cache miss (replay): request " + hash + " (stop_verification) not in " + dir.root());
}

TEST_CASE("replay_or_record asks only on a miss", "[vlm][cache]") {
  stegnav::test::TempDir dir;
  HttpTestServer server(HttpTestServer::sequence({chat_reply("Yes")}));
  CachedBackend backend(http_backend(server.base_url()), dir.root(), CacheMode::replay_or_record);
  CHECK_FALSE(backend.complete(samples::stop_request()).meta.cache_hit);
  CHECK(backend.complete(samples::stop_request()).meta.cache_hit);
  CHECK(server.request_count() == 1);
  backend.complete(samples::navigation_request());
  CHECK(server.request_count() == 2);
}

TEST_CASE("record mode always asks and overwrites", "[vlm][cache]") {
  stegnav::test::TempDir dir;
  HttpTestServer server(HttpTestServer::sequence({chat_reply("No"), chat_reply("Yes")}));
  CachedBackend record(http_backend(server.base_url()), dir.root(), CacheMode::record);
  record.complete(samples::stop_request());
  record.complete(samples::stop_request());
  CHECK(server.request_count() == 2);
  CachedBackend replay(http_backend(server.base_url()), dir.root(), CacheMode::replay);
  CHECK(replay.complete(samples::stop_request()).text == "Yes");
}

TEST_CASE("cache files are readable JSON at <hash[0:2]>/<hash>.json without the key", "[vlm][cache]") {
  stegnav::test::TempDir dir;
  HttpTestServer server(HttpTestServer::sequence({chat_reply(kReplyText)}));
  CachedBackend backend(http_backend(server.base_url()), dir.root(), CacheMode::record);
  const VlmReply reply = backend.complete(samples::navigation_request());
  const std::string hash = reply.meta.request_hash;
  CHECK(hash == request_hash(backend.identity(), samples::navigation_request()));

  const std::string path = cache_file_path(dir.root(), hash);
  CHECK(path == dir.root() + "/" + hash.substr(0, 2) + "/" + hash + ".json");
  const auto record = nlohmann::json::parse(read_text(path));
  CHECK(record["format"] == "stegnav-vlm-cache-v1");
  CHECK(record["hash"] == hash);
  CHECK(record["reply"]["text"] == kReplyText);
  CHECK(record["request"]["model"] == "test-model");
  CHECK(record["request"]["kind"] == "navigation");
  CHECK(record["request"]["messages"][1]["parts"][0]["text"] == "Question: Find the red armchair");
  CHECK(record["request"]["messages"][1]["parts"][1]["image"]["width"] == 64);
  CHECK(record["metadata"]["prompt_tokens"] == 12);
  // one file, no temporary left behind, and the key in none of them
  const auto files = files_under(dir.root());
  CHECK(files.size() == 1);
  for (const std::string& file : files) CHECK(read_text(file).find(kCacheKey) == std::string::npos);
  // the key is in what the server saw, so the test would catch a leak
  CHECK(server.requests().at(0).headers.at("authorization").find(kCacheKey) != std::string::npos);
}

TEST_CASE("a damaged cache file is an error naming the file", "[vlm][cache]") {
  stegnav::test::TempDir dir;
  CachedBackend replay(http_backend("http://127.0.0.1:9/v1"), dir.root(), CacheMode::replay);
  const std::string path = cache_file_path(dir.root(), request_hash(replay.identity(), samples::stop_request()));
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << "{\"format\": \"stegnav-vlm-cache-v1\", \"hash\": ";
  CHECK_THROWS_WITH(replay.complete(samples::stop_request()), Catch::StartsWith(path + ": bad cache file:"));
}

TEST_CASE("cache modes parse and need a directory", "[vlm][cache]") {
  CHECK(parse_cache_mode("replay_or_record") == CacheMode::replay_or_record);
  CHECK_THROWS_WITH(parse_cache_mode("replay-or-record"),
                    "unknown cache mode \"replay-or-record\" (off, record, replay or replay_or_record)");
  CHECK_THROWS_WITH(CachedBackend(http_backend("http://127.0.0.1:9/v1"), "", CacheMode::record),
                    "vlm cache: cache_mode record needs a cache_dir");
}
