#include "stegnav/eval/oracle_agent.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"

namespace stegnav::eval {

agent::SubtaskOutcome OracleAgent::run_subtask(const Query& query, agent::Embodiment& body) {
  (void)query;
  STEGNAV_CHECK(simulator_ != nullptr, "OracleAgent::prepare was not called");
  agent::SubtaskOutcome outcome;
  agent::DecisionRecord record;
  record.step = 1;
  record.goal = "oracle";
  record.goal_kind = "oracle";
  record.prompts = nlohmann::json::array();
  dataset::ActionPlanConfig config;
  config.goal_radius_m = stop_distance_m_;
  const std::optional<std::vector<Action>> plan = dataset::plan_actions(simulator_->body(), goals_m_, config);
  if (plan) {
    for (Action action : *plan) {
      if (body.actions_left() <= 1) break;  // keep one for the stop
      const Observation obs = body.execute(action);
      ++record.actions;
      if (action == Action::move_forward) record.path.push_back(obs.pose.position_m);
    }
    record.outcome = "reached";
  } else {
    record.outcome = "no_plan";
  }
  if (body.actions_left() > 0) {
    body.execute(Action::subtask_stop);
    ++record.actions;
    outcome.called_stop = true;
  }
  outcome.high_level_steps = 1;
  outcome.stop_reason = plan ? "oracle" : "no_plan";
  outcome.decisions.push_back(std::move(record));
  return outcome;
}

}  // namespace stegnav::eval
