#include "stegnav/vlm/retry_policy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>

#include "stegnav/core/error.hpp"

namespace stegnav::vlm {
namespace {

// A whole string as a finite non-negative number (after trimming spaces).
std::optional<double> parse_non_negative(const std::string& value) {
  const size_t first = value.find_first_not_of(" \t");
  if (first == std::string::npos) return std::nullopt;
  const std::string text = value.substr(first, value.find_last_not_of(" \t\r\n") - first + 1);
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(number) || number < 0) return std::nullopt;
  return number;
}

// An IMF-fixdate ("Wed, 21 Oct 2015 07:28:00 GMT") as Unix seconds.
std::optional<double> parse_http_date(const std::string& value) {
  std::tm tm{};
  const char* end = strptime(value.c_str(), "%a, %d %b %Y %H:%M:%S GMT", &tm);
  if (end == nullptr) return std::nullopt;
  return static_cast<double>(timegm(&tm));
}

}  // namespace

void RetryPolicy::validate(const std::string& where) const {
  if (max_retries < 0 || max_retries > 100) {
    throw Error(cat(where, ".max_retries = ", max_retries, ": must be in [0, 100]"));
  }
  if (!(initial_backoff_ms > 0.0)) {
    throw Error(cat(where, ".initial_backoff_ms = ", initial_backoff_ms, ": must be > 0"));
  }
  if (!(max_backoff_ms >= initial_backoff_ms)) {
    throw Error(cat(where, ".max_backoff_ms = ", max_backoff_ms,
                    ": must be >= initial_backoff_ms = ", initial_backoff_ms));
  }
  if (!(max_retry_after_ms >= 0.0)) {
    throw Error(cat(where, ".max_retry_after_ms = ", max_retry_after_ms, ": must be >= 0"));
  }
}

double RetryPolicy::delay_ms(int retry, double unit_random, std::optional<double> retry_after_ms) const {
  if (retry_after_ms) return std::min(*retry_after_ms, max_retry_after_ms);
  const double exponential = initial_backoff_ms * std::pow(2.0, std::min(retry, 60));
  const double capped = std::min(exponential, max_backoff_ms);
  // "equal jitter": half fixed, half random, so waits never collapse to zero
  return capped * (0.5 + 0.5 * std::clamp(unit_random, 0.0, 1.0));
}

bool is_retryable_status(long http_status) {
  return http_status == 429 || (http_status >= 500 && http_status <= 599);
}

std::optional<double> parse_retry_after_ms(const std::string& value, double now_unix_s) {
  if (const auto seconds = parse_non_negative(value)) return *seconds * 1000.0;
  if (const auto date = parse_http_date(value)) return std::max(0.0, (*date - now_unix_s) * 1000.0);
  return std::nullopt;
}

std::optional<double> parse_retry_after_ms_header(const std::string& value) {
  return parse_non_negative(value);
}

}  // namespace stegnav::vlm
