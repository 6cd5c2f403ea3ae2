#pragma once
// Minimal thread-safe logging to stderr. Levels below the threshold are dropped.
#include <string>

#include "stegnav/core/error.hpp"

namespace stegnav {

enum class LogLevel { debug = 0, info = 1, warn = 2, error = 3, quiet = 4 };

void set_log_level(LogLevel level);
LogLevel log_level();
void log_message(LogLevel level, const std::string& message);

template <typename... Parts>
void log_warn(const Parts&... parts) {
  if (log_level() <= LogLevel::warn) log_message(LogLevel::warn, cat(parts...));
}
template <typename... Parts>
void log_debug(const Parts&... parts) {
  if (log_level() <= LogLevel::debug) log_message(LogLevel::debug, cat(parts...));
}

}  // namespace stegnav
