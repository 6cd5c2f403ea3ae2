// Secrets (issue 9, item 5): a whole STEGNav run against a local
// OpenAI-compatible server (tests/support/fault_server.hpp) with a known API
// key, read the way the project reads keys (the environment variable named
// by the config's vlm.api_key_env), with trace images and the record cache
// on. The server checks that every request carried "Authorization: Bearer
// <key>" (so the key was in use) and, to tempt the error paths, quotes the
// key in its error bodies (500, 502, a 200 of cut-off JSON) and answers one
// request with 401 invalid_api_key quoting it. Then no file written under the
// run folder or the cache folder, and neither of the run's output streams,
// may hold the key: raw, as "Bearer <key>", or base64-encoded at any
// alignment. Figures: docs/hardening.md, "Secrets".
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/base64.hpp"
#include "support/eval_runs.hpp"
#include "support/fault_server.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

constexpr const char* kKey = "sk-stegnav-secret-test-7Qf2Lx9RmZ4vWc8Tn1Ys6Hb3Kd5Pj0Ge";
constexpr const char* kKeyVariable = "STEGNAV_SECRET_TEST_API_KEY";

std::string base64_of(const std::string& text) {
  return base64_encode(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

// What must not appear anywhere: the key, "Bearer <key>", and their base64
// forms. A base64 text encodes its input in groups of 3 bytes, so a secret
// inside a larger encoded blob shows as the encoding of its bytes from the
// first group boundary within it: one needle for each of the 3 alignments
// (whole groups only).
std::vector<std::pair<std::string, std::string>> needles() {
  std::vector<std::pair<std::string, std::string>> found;
  for (const std::string& secret : {std::string(kKey), "Bearer " + std::string(kKey)}) {
    found.push_back({"raw " + secret.substr(0, 6), secret});
    for (size_t skip = 0; skip < 3; ++skip) {
      const std::string part = secret.substr(skip);
      found.push_back({cat("base64 (alignment ", skip, ") of ", secret.substr(0, 6)),
                       base64_of(part.substr(0, part.size() / 3 * 3))});
    }
    found.push_back({"base64 of " + secret.substr(0, 6) + " (padded)", base64_of(secret)});
  }
  return found;
}

}  // namespace

TEST_CASE("secrets cli: the API key reaches the server and no file the run writes", "[cli][secrets][long]") {
  const TempDir dir("stegnav-secrets");
  make_tiny_split(dir.root());

  FaultServerOptions options;
  options.seed = 5;
  options.mix.server_error = 0.03;
  options.mix.garbage = 0.03;
  options.mix.malformed = 0.01;
  options.every_kind_period = 10;  // each kind at least once, whatever requests the run makes
  options.max_consecutive_faults = 2;
  options.expected_api_key = kKey;
  options.echo_key_in_errors = true;
  options.unauthorized_at = 3;
  options.priors_dir = source_dir() + "/configs/priors";
  FaultServer server(options);

  const std::string cache = dir.path("cache");
  const std::string config = dir.path("config.json");
  write_json(config, default_config_with(
                         {{"threads", 1},
                          {"vlm",
                           {{"backend", "openai"},
                            {"model", "secrets-test-model"},
                            {"api_key_env", kKeyVariable},
                            {"cache_dir", cache},
                            {"cache_mode", "record"},
                            {"image", {{"size_px", 256}}},
                            {"timeouts", {{"connect_ms", 500}, {"total_ms", 2000}}},
                            {"retries", {{"max_retries", 4}, {"initial_backoff_ms", 10}, {"max_backoff_ms", 40}}}}}}));
  const std::string out = dir.path("run");
  const CommandResult run = stegnav_in_source(
      "eval --config " + shell_quote(config) + " --scenes " + shell_quote(dir.path("scenes")) + " --episodes " +
          shell_quote(dir.path("episodes")) + " --out " + shell_quote(out) +
          " --threads 1 --agent stegnav --vlm openai --trace-images --vlm-base-url " + shell_quote(server.base_url()),
      std::string(kKeyVariable) + "=" + shell_quote(kKey));
  server.stop();
  const FaultCounts c = server.counts();
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);

  // the key was in use: on every request
  INFO("requests " << c.requests << ", with the key " << c.auth_ok << ", without " << c.auth_bad);
  CHECK(c.requests > 0);
  CHECK(c.auth_ok == c.requests);
  CHECK(c.auth_bad == 0);
  CHECK(c.unauthorized == 1);
  CHECK(c.server_error + c.garbage > 0);
  CHECK(c.malformed > 0);

  // the 401 quoting the key failed its call: the subtask records the message, masked
  int saw_401 = 0;
  int crashed = 0;
  for (const nlohmann::json& line : read_jsonl(out + "/subtasks.jsonl")) {
    if (!line.at("crashed").get<bool>()) continue;
    ++crashed;
    const std::string reason = line.at("failure_reason").get<std::string>();
    if (reason.find("HTTP 401") != std::string::npos) {
      ++saw_401;
      CHECK_THAT(reason, Catch::Contains("Incorrect API key provided: ***."));
    }
  }
  CHECK(saw_401 == 1);
  CHECK(crashed == 1 + c.malformed);

  // the run wrote traces with images, and the cache recorded replies
  std::vector<std::string> files = files_under(out);
  const std::vector<std::string> cached = files_under(cache);
  CHECK(std::filesystem::exists(out + "/traces/images"));
  CHECK(!files_under(out + "/traces/images").empty());
  CHECK(!cached.empty());
  files.insert(files.end(), cached.begin(), cached.end());

  // and none of it holds the key in any form
  size_t bytes = 0;
  std::vector<std::string> holders;  // "file: form"
  auto scan = [&](const std::string& name, const std::string& text) {
    bytes += text.size();
    for (const auto& [what, needle] : needles()) {
      if (text.find(needle) != std::string::npos) holders.push_back(name + ": " + what);
    }
  };
  // (the scan finds the key wherever it is: raw, or base64 at any alignment)
  for (size_t skip = 0; skip < 3; ++skip) {
    const std::string padding(skip, '#');
    for (const std::string& text : {padding + "Authorization: Bearer " + kKey + "\r\n",
                                    base64_of(padding + "Authorization: Bearer " + kKey + "\r\n"),
                                    base64_of(padding + kKey + "}")}) {
      int found = 0;
      for (const auto& needle : needles()) found += text.find(needle.second) != std::string::npos;
      INFO("planted: " << text);
      CHECK(found > 0);
    }
  }
  for (const std::string& file : files) scan(file, read_text(file));
  scan("standard output", run.stdout_text);
  scan("standard error", run.stderr_text);
  for (const std::string& holder : holders) UNSCOPED_INFO("holds the key: " << holder);
  CHECK(holders.empty());
  std::printf("secrets: %d requests, all with the key; %d faults quoting it (500 %d, 502 %d, malformed 200 %d, 401 %d); "
              "%zu files (%zu under traces/images, %zu in the cache), %.1f MB scanned for %zu forms: none holds it\n",
              c.requests, c.server_error + c.garbage + c.malformed + c.unauthorized, c.server_error, c.garbage,
              c.malformed, c.unauthorized, files.size(), files_under(out + "/traces/images").size(), cached.size(),
              bytes / 1e6, needles().size());
}

}  // namespace stegnav::test
