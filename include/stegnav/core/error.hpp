#pragma once
// One error policy for the whole project:
//  - stegnav::Error is thrown for bad input or data (a missing file, a malformed
//    mesh, a config typo). Its message names the file, line or field.
//  - STEGNAV_CHECK guards our own invariants (bugs). It is active in every build.
#include <sstream>
#include <stdexcept>
#include <string>

namespace stegnav {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Joins any streamable values into one string: cat("x = ", 3) == "x = 3".
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

[[noreturn]] void fail_check(const char* condition, const char* file, int line,
                             const std::string& message);

}  // namespace stegnav

#define STEGNAV_CHECK(condition, message)                                 \
  do {                                                                    \
    if (!(condition)) {                                                   \
      ::stegnav::fail_check(#condition, __FILE__, __LINE__, (message));   \
    }                                                                     \
  } while (false)
