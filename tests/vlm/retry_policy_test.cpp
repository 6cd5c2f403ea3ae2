#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "stegnav/vlm/retry_policy.hpp"

using namespace stegnav::vlm;

TEST_CASE("backoff doubles up to the cap with jitter in [0.5, 1]", "[vlm]") {
  RetryPolicy policy;
  policy.initial_backoff_ms = 100;
  policy.max_backoff_ms = 1000;
  CHECK(policy.delay_ms(0, 1.0, std::nullopt) == Approx(100));
  CHECK(policy.delay_ms(0, 0.0, std::nullopt) == Approx(50));
  CHECK(policy.delay_ms(2, 1.0, std::nullopt) == Approx(400));
  CHECK(policy.delay_ms(5, 1.0, std::nullopt) == Approx(1000));
  CHECK(policy.delay_ms(200, 0.5, std::nullopt) == Approx(750));
}

TEST_CASE("a server's Retry-After wins, capped", "[vlm]") {
  RetryPolicy policy;
  policy.max_retry_after_ms = 5000;
  CHECK(policy.delay_ms(0, 0.3, 1200.0) == Approx(1200));
  CHECK(policy.delay_ms(0, 0.3, 90000.0) == Approx(5000));
}

TEST_CASE("429 and 5xx are retried, other statuses are not", "[vlm]") {
  CHECK(is_retryable_status(429));
  CHECK(is_retryable_status(500));
  CHECK(is_retryable_status(503));
  CHECK_FALSE(is_retryable_status(400));
  CHECK_FALSE(is_retryable_status(401));
  CHECK_FALSE(is_retryable_status(404));
  CHECK_FALSE(is_retryable_status(200));
}

TEST_CASE("Retry-After is read as seconds or as an HTTP date", "[vlm]") {
  CHECK(*parse_retry_after_ms("2", 0) == Approx(2000));
  CHECK(*parse_retry_after_ms(" 1.5 ", 0) == Approx(1500));
  // Wed, 21 Oct 2015 07:28:00 GMT = 1445412480
  CHECK(*parse_retry_after_ms("Wed, 21 Oct 2015 07:28:00 GMT", 1445412477.0) == Approx(3000));
  CHECK(*parse_retry_after_ms("Wed, 21 Oct 2015 07:28:00 GMT", 1445412490.0) == Approx(0));
  CHECK_FALSE(parse_retry_after_ms("soon", 0).has_value());
  CHECK_FALSE(parse_retry_after_ms("-3", 0).has_value());
  CHECK(*parse_retry_after_ms_header("250") == Approx(250));
  CHECK_FALSE(parse_retry_after_ms_header("250ms").has_value());
}

TEST_CASE("retry policies are validated naming the field", "[vlm]") {
  RetryPolicy policy;
  policy.max_backoff_ms = 10;
  CHECK_THROWS_WITH(policy.validate("vlm.json: retries"),
                    "vlm.json: retries.max_backoff_ms = 10: must be >= initial_backoff_ms = 500");
  policy = RetryPolicy{};
  policy.max_retries = -1;
  CHECK_THROWS_WITH(policy.validate("r"), "r.max_retries = -1: must be in [0, 100]");
}
