#pragma once
// Small string helpers shared by the stages.
#include <string_view>

namespace stegnav {

inline bool ends_with(std::string_view text, std::string_view tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace stegnav
