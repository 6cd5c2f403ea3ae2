#include "stegnav/core/action.hpp"

#include <array>
#include <utility>

#include "stegnav/core/error.hpp"

namespace stegnav {
namespace {

constexpr std::array<std::pair<Action, std::string_view>, 7> kNames = {{
    {Action::stop, "stop"},
    {Action::move_forward, "move_forward"},
    {Action::turn_left, "turn_left"},
    {Action::turn_right, "turn_right"},
    {Action::look_up, "look_up"},
    {Action::look_down, "look_down"},
    {Action::subtask_stop, "subtask_stop"},
}};

}  // namespace

std::string_view to_string(Action action) {
  for (const auto& [value, name] : kNames) {
    if (value == action) return name;
  }
  return "unknown";
}

}  // namespace stegnav
