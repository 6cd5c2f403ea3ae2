#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "stegnav/vlm/vlm_config.hpp"
#include "support/temp_dir.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using nlohmann::json;

namespace {

VlmConfig read(const std::string& text) { return read_vlm_config(JsonFields(json::parse(text), "vlm.json")); }

}  // namespace

TEST_CASE("the default config follows the paper", "[vlm][config]") {
  const VlmConfig config = read("{}");
  CHECK(config.backend == "offline");
  CHECK(config.model == "gpt-5.4-mini");
  CHECK(config.temperature == 0.95);
  CHECK(config.max_tokens == 4096);
  CHECK(config.n == 1);
  CHECK(config.image.size_px == 512);
  CHECK(config.api_key_env == "OPENAI_API_KEY");
  CHECK(config.cache_mode == CacheMode::off);
}

TEST_CASE("every key is read", "[vlm][config]") {
  const VlmConfig config = read(R"({
    "backend": "openai", "base_url": "http://127.0.0.1:8000/v1", "model": "qwen2.5-vl",
    "api_key_env": "", "api_key_file": "/run/key", "cache_dir": "cache", "cache_mode": "replay_or_record",
    "temperature": 0.2, "max_tokens": 512, "max_tokens_field": "max_tokens", "n": 2,
    "image": {"size_px": 256, "format": "jpeg", "jpeg_quality": 80, "detail": "low"},
    "timeouts": {"connect_ms": 500, "total_ms": 30000},
    "retries": {"max_retries": 2, "initial_backoff_ms": 100, "max_backoff_ms": 1000, "max_retry_after_ms": 5000},
    "concurrency": 8,
    "prices": {"qwen2.5-vl": {"input_per_million_usd": 0.1, "output_per_million_usd": 0.3}}})");
  CHECK(config.backend == "openai");
  CHECK(config.base_url == "http://127.0.0.1:8000/v1");
  CHECK(config.model == "qwen2.5-vl");
  CHECK(config.api_key_env.empty());
  CHECK(config.api_key_file == "/run/key");
  CHECK(config.cache_dir == "cache");
  CHECK(config.cache_mode == CacheMode::replay_or_record);
  CHECK(config.temperature == 0.2);
  CHECK(config.max_tokens == 512);
  CHECK(config.max_tokens_field == "max_tokens");
  CHECK(config.n == 2);
  CHECK(config.image.size_px == 256);
  CHECK(config.image.format == ImageFormat::jpeg);
  CHECK(config.image.jpeg_quality == 80);
  CHECK(config.image.detail == "low");
  CHECK(config.connect_timeout_ms == 500);
  CHECK(config.total_timeout_ms == 30000);
  CHECK(config.retries.max_retries == 2);
  CHECK(config.retries.initial_backoff_ms == 100);
  CHECK(config.retries.max_backoff_ms == 1000);
  CHECK(config.retries.max_retry_after_ms == 5000);
  CHECK(config.concurrency == 8);
  CHECK(config.prices.at("qwen2.5-vl").output_per_million_usd == 0.3);
}

TEST_CASE("config errors name the file and the field", "[vlm][config]") {
  CHECK_THROWS_WITH(read(R"({"temprature": 0.5})"), "vlm.json: temprature: unknown field");
  CHECK_THROWS_WITH(read(R"({"timeouts": {"total": 5}})"), "vlm.json: timeouts.total: unknown field");
  CHECK_THROWS_WITH(read(R"({"temperature": 3})"), "vlm.json: temperature = 3.0: must be in [0, 2]");
  CHECK_THROWS_WITH(read(R"({"backend": "gemini"})"),
                    "vlm.json: backend = \"gemini\": must be offline or openai");
  CHECK_THROWS_WITH(read(R"({"cache_mode": "replay"})"), "vlm.json: cache_mode = replay: needs a cache_dir");
  CHECK_THROWS_WITH(read(R"({"n": "one"})"), "vlm.json: n: expected an integer, got \"one\"");
  CHECK_THROWS_WITH(read(R"({"image": {"format": "gif"}})"),
                    "vlm.json: image.format = \"gif\": must be png or jpeg");
  CHECK_THROWS_WITH(read(R"({"prices": {"m": {"input_per_million": 1}}})"),
                    "vlm.json: prices.m.input_per_million: unknown field");
  CHECK_THROWS_WITH(read(R"({"prices": {"m": {"output_per_million_usd": -1}}})"),
                    "vlm.json: prices.m.output_per_million_usd = -1.0: must be >= 0");
  CHECK_THROWS_WITH(read(R"({"retries": {"initial_backoff_ms": 100, "max_backoff_ms": 50}})"),
                    "vlm.json: retries.max_backoff_ms = 50: must be >= initial_backoff_ms = 100");
}

TEST_CASE("a nested vlm section names its path", "[vlm][config]") {
  const json file = json::parse(R"({"vlm": {"model": "m", "bogus": 1}})");
  JsonFields fields(file, "run.json");
  CHECK_THROWS_WITH(read_vlm_config(fields.object("vlm")), "run.json: vlm.bogus: unknown field");
  const json nested = json::parse(R"({"vlm": {"cache_mode": "record"}})");
  JsonFields nested_fields(nested, "run.json");
  CHECK_THROWS_WITH(read_vlm_config(nested_fields.object("vlm")),
                    "run.json: vlm: cache_mode = record: needs a cache_dir");
}

TEST_CASE("the offline section is read strictly", "[vlm][config]") {
  const VlmConfig defaults = read("{}");
  CHECK(defaults.offline.seed == 0);
  CHECK(defaults.offline.priors_path == "configs/priors/reasoner.json");
  CHECK(defaults.offline.room_priors_path == "configs/priors/room_categories.json");
  CHECK(defaults.offline.navigation.relevance_threshold == 0.5);
  const VlmConfig config = read(R"({"offline": {"seed": 42, "priors_path": "p.json", "room_priors_path": "r.json",
    "noise": 0.1, "centre_fraction": 0.5, "prefilter": {"diversity": 0.3}, "grounding": {"sharpness": 6},
    "navigation": {"relevance_threshold": 0.6}, "verification": {"max_distance_m": 1.0},
    "identity": {"image_similarity": 0.8}}})");
  CHECK(config.offline.seed == 42);
  CHECK(config.offline.priors_path == "p.json");
  CHECK(config.offline.room_priors_path == "r.json");
  CHECK(config.offline.noise == 0.1);
  CHECK(config.offline.centre_fraction == 0.5);
  CHECK(config.offline.prefilter.diversity == 0.3);
  CHECK(config.offline.grounding.sharpness == 6);
  CHECK(config.offline.navigation.relevance_threshold == 0.6);
  CHECK(config.offline.verification.max_distance_m == 1.0);
  CHECK(config.offline.identity.image_similarity == 0.8);
  CHECK(config.offline.to_json().at("prefilter").at("diversity") == 0.3);
  CHECK_THROWS_WITH(read(R"({"offline": {"sead": 1}})"), "vlm.json: offline.sead: unknown field");
  CHECK_THROWS_WITH(read(R"({"offline": {"prefilter": {"lookalike": 1}}})"),
                    "vlm.json: offline.prefilter.lookalike: unknown field");
  CHECK_THROWS_WITH(read(R"({"offline": {"seed": -1}})"), "vlm.json: offline.seed = -1: must be >= 0");
  CHECK_THROWS_WITH(read(R"({"offline": {"navigation": {"relevance_threshold": 2}}})"),
                    "vlm.json: offline.navigation.relevance_threshold = 2.0: must be in [0, 1]");
  CHECK_THROWS_WITH(read(R"({"offline": {"centre_fraction": 0}})"),
                    "vlm.json: offline.centre_fraction = 0.0: must be in (0, 1]");
}

TEST_CASE("command-line overrides", "[vlm][config]") {
  VlmConfig config;
  config.cache_dir = "cache";
  apply_vlm_overrides({std::string("openai"), std::string("http://localhost:8000/v1"), std::string("qwen")}, &config);
  CHECK(config.backend == "openai");
  CHECK(config.base_url == "http://localhost:8000/v1");
  CHECK(config.model == "qwen");
  CHECK(config.cache_mode == CacheMode::off);
  // replay keeps the backend and replays its cache
  apply_vlm_overrides({std::string("replay"), std::nullopt, std::nullopt}, &config);
  CHECK(config.backend == "openai");
  CHECK(config.cache_mode == CacheMode::replay);

  VlmConfig plain;
  CHECK_THROWS_WITH(apply_vlm_overrides({std::string("claude"), std::nullopt, std::nullopt}, &plain),
                    "--vlm claude: must be offline, openai or replay");
  CHECK_THROWS_WITH(apply_vlm_overrides({std::string("replay"), std::nullopt, std::nullopt}, &plain),
                    "command line: cache_mode = replay: needs a cache_dir");
  CHECK_THROWS_WITH(apply_vlm_overrides({std::nullopt, std::string("localhost:8000"), std::nullopt}, &plain),
                    "--vlm-base-url localhost:8000: must start with http:// or https://");
}
