// Faults in a whole run (issue 9, item 3a): `stegnav eval` with STEGNav and
// the OpenAI backend against a local server (tests/support/fault_server.hpp)
// that answers with the offline reasoner and fails a seeded 5 to 20 % of the
// requests: 500, 429 with Retry-After, replies slower than the client's
// timeout, 502 with an HTML page, dropped connections, garbled contents (a
// valid reply no parser accepts) and cut-off JSON in a 200. The run must
// finish with a result line for every subtask, and the retries and fallbacks
// of summary.json must agree with what the server did. Figures:
// docs/hardening.md, "Faults in a whole run".
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "support/eval_runs.hpp"
#include "support/fault_server.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

// The client's settings: short timeouts and backoff so faults cost little,
// more retries than the server's faults in a row (2), so no call gives up.
nlohmann::json fault_test_vlm(const std::string& api_key_env) {
  return {{"backend", "openai"},
          {"model", "fault-test-model"},
          {"api_key_env", api_key_env},
          {"image", {{"size_px", 256}}},
          {"timeouts", {{"connect_ms", 500}, {"total_ms", 1500}}},
          {"retries", {{"max_retries", 4}, {"initial_backoff_ms", 10}, {"max_backoff_ms", 40}, {"max_retry_after_ms", 50}}},
          {"concurrency", 2}};
}

}  // namespace

TEST_CASE("fault injection cli: a whole STEGNav run through a failing server completes and counts its retries and fallbacks",
          "[cli][faults][long]") {
  const TempDir dir("stegnav-faults");
  make_tiny_split(dir.root());

  FaultServerOptions options;
  options.seed = 20261214;
  options.mix.server_error = 0.025;
  options.mix.rate_limited = 0.02;
  options.mix.slow = 0.01;
  options.mix.garbage = 0.02;
  options.mix.dropped = 0.02;
  options.mix.garbled = 0.02;
  options.malformed_from = 100;  // one cut-off 200, on the first attempt of a request from the 101st on
  options.every_kind_period = 10;  // each kind at least once, whatever requests the run makes
  options.reask_garbled = 0.5;  // so that some calls fall back (each re-ask follows a garbled or unreadable reply)
  options.max_consecutive_faults = 2;
  options.slow_ms = 1800;  // past the client's 1500 ms
  options.late_ms = 1500;
  options.priors_dir = source_dir() + "/configs/priors";
  FaultServer server(options);

  const std::string config = dir.path("config.json");
  write_json(config, default_config_with({{"threads", 1}, {"vlm", fault_test_vlm("")}}));
  const std::string out = dir.path("run");
  const auto started = std::chrono::steady_clock::now();
  const CommandResult run = stegnav_in_source(
      "eval --config " + shell_quote(config) + " --scenes " + shell_quote(dir.path("scenes")) + " --episodes " +
      shell_quote(dir.path("episodes")) + " --out " + shell_quote(out) + " --threads 1 --agent stegnav --vlm openai" +
      " --vlm-base-url " + shell_quote(server.base_url()));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  server.stop();
  const FaultCounts c = server.counts();
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  const int split_subtasks = tiny_split_subtasks(dir.root());
  CHECK_THAT(run.stdout_text, Catch::Contains(cat(split_subtasks, " subtasks")));

  // every subtask and episode has exactly one line
  const std::vector<nlohmann::json> subtasks = read_jsonl(out + "/subtasks.jsonl");
  std::set<SubtaskKey> keys;
  int retries = 0;
  int fallbacks = 0;
  int crashed = 0;
  for (const nlohmann::json& line : subtasks) {
    keys.insert(subtask_key(line));
    retries += line.at("vlm_retries").get<int>();
    fallbacks += line.at("vlm_fallbacks").get<int>();
    if (line.at("crashed").get<bool>()) {
      ++crashed;
      // the only fault that fails a call: a 200 of cut-off JSON (not retried)
      CHECK_THAT(line.at("failure_reason").get<std::string>(), Catch::Contains("malformed reply JSON"));
    }
  }
  CHECK(subtasks.size() == static_cast<size_t>(split_subtasks));
  CHECK(keys.size() == static_cast<size_t>(split_subtasks));
  const std::vector<nlohmann::json> episodes = read_jsonl(out + "/episodes.jsonl");
  CHECK(episodes.size() == kTinySplitEpisodes);
  for (const nlohmann::json& episode : episodes) CHECK_FALSE(episode.at("crashed").get<bool>());

  // the server failed 5 to 25 % of the requests, with every kind of fault:
  // the mix's 11.5 % plus half the re-asks garbled (re-asks were 18 % of the
  // requests on the cluttered tiny split: 1054 requests, 226 faults under ASan)
  INFO("requests " << c.requests << ", faults " << c.faults() << ": 500 " << c.server_error << ", 429 "
                   << c.rate_limited << ", slow " << c.slow << ", 502 " << c.garbage << ", dropped "
                   << c.dropped_fresh << " + " << c.dropped_reused << " on kept-alive connections, garbled "
                   << c.garbled << " (" << c.garbled_on_reask << " to re-asks), malformed " << c.malformed
                   << "; answered " << c.answered << ", late " << c.late << " (near " << c.near_late
                   << "), re-asks " << c.reasks
                   << " (after garbled " << c.reasks_after_garbled << "), max answer " << c.max_answer_ms << " ms");
  CHECK(c.unreadable == 0);
  CHECK(c.faults() >= 0.05 * c.requests);
  CHECK(c.faults() <= 0.25 * c.requests);
  CHECK(c.server_error > 0);
  CHECK(c.rate_limited > 0);
  CHECK(c.slow > 0);
  CHECK(c.garbage > 0);
  CHECK(c.dropped_fresh + c.dropped_reused > 0);
  CHECK(c.garbled > 0);
  CHECK(c.malformed > 0);

  // summary.json counts them, and agrees with the lines and the server
  const nlohmann::json summary = nlohmann::json::parse(read_text(out + "/summary.json"));
  const nlohmann::json& vlm = summary.at("vlm");
  INFO("summary.vlm " << vlm.dump() << ", crashed subtasks " << summary.at("crashed_subtasks"));
  CHECK(summary.at("subtasks") == split_subtasks);
  CHECK(vlm.at("retries").get<int>() == retries);
  CHECK(vlm.at("fallbacks").get<int>() == fallbacks);
  CHECK(summary.at("crashed_subtasks").get<int>() == crashed);
  CHECK(vlm.at("retries").get<int>() > 0);
  CHECK(vlm.at("fallbacks").get<int>() > 0);
  // a retry for every fault the client retries and sees (none gives up: at
  // most two faults in a row, four retries); a reply later than the timeout
  // (c.late) is a timeout to the client too, one close to it (c.near_late)
  // may be
  const int retries_seen = vlm.at("retries").get<int>();
  CHECK(retries_seen >= c.visible_retried_faults() + c.late);
  CHECK(retries_seen <= c.visible_retried_faults() + c.late + c.near_late);
  // every 2xx with a readable body that arrived in time is one call
  const int calls = vlm.at("calls").get<int>();
  CHECK(calls <= c.answered + c.garbled);
  CHECK(calls >= c.answered + c.garbled - c.near_late);
  CHECK(calls - (c.answered + c.garbled) == c.visible_retried_faults() + c.late - retries_seen);
  // a garbled reply to a first ask is re-asked once; one to a re-ask falls back
  CHECK(c.reasks_after_garbled == c.garbled - c.garbled_on_reask);
  CHECK(vlm.at("fallbacks").get<int>() >= c.garbled_on_reask);
  CHECK(vlm.at("fallbacks").get<int>() <= c.reasks);
  CHECK(crashed == c.malformed);

  // the traces hold every fallback of the subtasks that finished
  int traced_fallbacks = 0;
  for (const std::string& file : files_under(out + "/traces")) {
    if (file.size() < 5 || file.compare(file.size() - 5, 5, ".json") != 0) continue;
    const nlohmann::json trace = nlohmann::json::parse(read_text(file));
    for (const nlohmann::json& subtask : trace.at("subtasks")) {
      for (const nlohmann::json& decision : subtask.at("decisions")) {
        for (const nlohmann::json& call : decision.value("prompts", nlohmann::json::array())) {
          if (call.at("fell_back").get<bool>()) ++traced_fallbacks;
        }
      }
    }
  }
  CHECK(traced_fallbacks <= vlm.at("fallbacks").get<int>());
  if (crashed == 0) CHECK(traced_fallbacks == vlm.at("fallbacks").get<int>());

  std::printf(
      "faults in a whole run: %.1f s; %d requests, %d faults (%.1f %%): 500 %d, 429 %d, slow %d, 502 %d, dropped %d+%d, "
      "garbled %d (%d to re-asks), malformed %d; late %d, near %d, answer mean %.0f max %.0f ms; summary: calls %d, "
      "retries %d, fallbacks %d (traced %d), re-asks seen %d, crashed subtasks %d, SR %.3f\n",
      seconds, c.requests, c.faults(), 100.0 * c.faults() / std::max(1, c.requests), c.server_error, c.rate_limited,
      c.slow, c.garbage, c.dropped_fresh, c.dropped_reused, c.garbled, c.garbled_on_reask, c.malformed, c.late,
      c.near_late, c.answer_ms_total / std::max(1, c.answered + c.late), c.max_answer_ms, vlm.at("calls").get<int>(), vlm.at("retries").get<int>(), vlm.at("fallbacks").get<int>(),
      traced_fallbacks, c.reasks, crashed, summary.at("success_rate").get<double>());
}

}  // namespace stegnav::test
