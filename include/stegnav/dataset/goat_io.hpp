#pragma once
// Reading and writing GOAT-Bench episode files (goat_episode.hpp). Reading
// is strict on the fields used (a missing one or one of the wrong type, an
// unknown task type, a task whose object_id is not in the goals, an image
// index out of range: a stegnav::Error naming the file, episode and field),
// and ignores fields it does not use, as real files carry more.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/dataset/goat_episode.hpp"

namespace stegnav::dataset {

// `source` names the file in errors. The result is validated (validate_goat_file).
GoatFile goat_from_json(const nlohmann::json& json, const std::string& source);
// What write_goat_file writes: episode ids that are all digits as integers
// (as GOAT-Bench), numbers rounded to 1e-5 except the image-goal cameras.
nlohmann::json goat_to_json(const GoatFile& file);

// A .json or .json.gz file.
GoatFile read_goat_file(const std::string& path);
// Compact JSON, gzip when the path ends in ".gz".
void write_goat_file(const std::string& path, const GoatFile& file);

}  // namespace stegnav::dataset
