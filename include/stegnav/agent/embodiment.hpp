#pragma once
// The robot the agent drives. The evaluation implements it with the
// simulator and the detector; the agent only ever sees Observations.
#include "stegnav/core/action.hpp"
#include "stegnav/core/observation.hpp"

namespace stegnav::agent {

class Embodiment {
 public:
  virtual ~Embodiment() = default;
  // `count` views from where the body stands: the current heading first,
  // then turning left by `spacing_deg` each (the paper's seven views 40
  // degrees apart). The sensor turns, the body does not: no action is spent.
  virtual Observation look_around(int count, double spacing_deg) = 0;
  // Applies one discrete action; the observation holds the one forward view.
  // After subtask_stop or stop the subtask is over for the evaluation.
  virtual Observation execute(Action action) = 0;
  // Low-level actions the current subtask may still spend (0 = exhausted).
  virtual int actions_left() const = 0;
};

}  // namespace stegnav::agent
