// ObjectNav episode JSON (dataset::objectnav_from_json). A file that reads
// must also write and read back with the same episodes and goals.
#include <nlohmann/json.hpp>

#include "fuzz/fuzz_support.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/dataset/objectnav_episode.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stegnav;
  const std::optional<nlohmann::json> json = fuzz::input_json(data, size);
  if (!json) return 0;
  dataset::ObjectNavFile file;
  try {
    file = dataset::objectnav_from_json(*json, "fuzz.json");
  } catch (const Error&) {
    return 0;
  }
  for (const auto& episode : file.episodes) {
    fuzz::fuzz_require(!dataset::episode_goals(file, episode).empty(), "a read episode has goals");
  }
  const dataset::ObjectNavFile again =
      dataset::objectnav_from_json(dataset::objectnav_to_json(file), "written.json");
  fuzz::fuzz_require(again.episodes.size() == file.episodes.size(), "episode count survives a round trip");
  fuzz::fuzz_require(again.goals_by_category.size() == file.goals_by_category.size(),
                     "goal keys survive a round trip");
  return 0;
}
