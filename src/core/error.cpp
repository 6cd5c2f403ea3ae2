#include "stegnav/core/error.hpp"

namespace stegnav {

void fail_check(const char* condition, const char* file, int line,
                const std::string& message) {
  throw std::logic_error(
      cat("internal check failed: ", condition, " at ", file, ":", line, ": ", message));
}

}  // namespace stegnav
