#pragma once
// When and how long the HTTP backend waits before trying a request again:
// retries on 429, 5xx and network errors, exponential backoff with jitter,
// and the server's Retry-After (or OpenAI's retry-after-ms) when it sends one.
#include <optional>
#include <string>

namespace stegnav::vlm {

struct RetryPolicy {
  int max_retries = 4;                // attempts beyond the first, >= 0
  double initial_backoff_ms = 500.0;  // wait before the first retry, before jitter (> 0)
  double max_backoff_ms = 20000.0;    // cap of the exponential wait (>= initial_backoff_ms)
  double max_retry_after_ms = 60000.0;  // cap on a server's Retry-After (>= 0)

  // Throws stegnav::Error naming the bad field (prefix `where`, e.g. "vlm.json: retries").
  void validate(const std::string& where) const;

  // The wait before retry number `retry` (0 = the first retry): the
  // exponential backoff min(max, initial * 2^retry), scaled by a jitter
  // factor in [0.5, 1] from unit_random in [0, 1]; or, when the server asked
  // for one, retry_after_ms capped at max_retry_after_ms.
  double delay_ms(int retry, double unit_random, std::optional<double> retry_after_ms) const;
};

// 429 (rate limit) and every 5xx are worth retrying; other statuses are not.
bool is_retryable_status(long http_status);

// A Retry-After value in milliseconds: delta-seconds ("2", "1.5") or an
// HTTP-date (relative to now_unix_s). nullopt when it is neither.
std::optional<double> parse_retry_after_ms(const std::string& value, double now_unix_s);
// OpenAI's retry-after-ms header: a non-negative number of milliseconds.
std::optional<double> parse_retry_after_ms_header(const std::string& value);

}  // namespace stegnav::vlm
