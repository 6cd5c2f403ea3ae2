#pragma once
// The discrete actions of the agent body (GOAT-Bench's action space).
#include <string>
#include <string_view>

namespace stegnav {

enum class Action {
  stop,          // ends the episode
  move_forward,  // translate along the heading
  turn_left,     // yaw +turn amount
  turn_right,    // yaw -turn amount
  look_up,       // camera pitch +tilt amount
  look_down,     // camera pitch -tilt amount
  subtask_stop,  // declares the current subtask's goal reached
};

std::string_view to_string(Action action);

}  // namespace stegnav
