// GOAT-Bench episode JSON (dataset::goat_from_json). A file that reads must
// also write and read back (goat_to_json) with the same episodes, tasks and
// goals: what the generator writes, the runner must be able to read.
#include <nlohmann/json.hpp>

#include "fuzz/fuzz_support.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/dataset/goat_io.hpp"

namespace {

size_t task_count(const stegnav::dataset::GoatFile& file) {
  size_t tasks = 0;
  for (const auto& episode : file.episodes) tasks += episode.tasks.size();
  return tasks;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stegnav;
  const std::optional<nlohmann::json> json = fuzz::input_json(data, size);
  if (!json) return 0;
  dataset::GoatFile file;
  try {
    file = dataset::goat_from_json(*json, "fuzz.json");
  } catch (const Error&) {
    return 0;
  }
  // outside the try: an Error here is a finding
  const dataset::GoatFile again = dataset::goat_from_json(dataset::goat_to_json(file), "written.json");
  fuzz::fuzz_require(again.episodes.size() == file.episodes.size(), "episode count survives a round trip");
  fuzz::fuzz_require(task_count(again) == task_count(file), "task count survives a round trip");
  fuzz::fuzz_require(again.goals.size() == file.goals.size(), "goal keys survive a round trip");
  return 0;
}
