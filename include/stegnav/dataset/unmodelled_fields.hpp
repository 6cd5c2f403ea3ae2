#pragma once
// The fields of a GOAT-Bench episode file that the reader (goat_io.hpp) does
// not model: it ignores them, and `stegnav dataset compare` reports them
// (a newer GOAT-Bench release may add some), not as an error.
#include <cstddef>
#include <map>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace stegnav::dataset {

// Field paths with their counts: "episodes[].info", "goals.*[].object_name",
// "goals.*[].image_goals[].camera", "goals.*[].view_points[].agent_state.sensor".
std::map<std::string, size_t> unmodelled_fields(const nlohmann::json& goat_file);

}  // namespace stegnav::dataset
