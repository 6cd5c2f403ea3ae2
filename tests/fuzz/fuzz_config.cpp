// The run configuration: a whole profile (eval::read_eval_config, which reads
// the nested vlm, detector and agent sections) and a VLM file on its own
// (vlm::read_vlm_config), on the same JSON value.
#include <nlohmann/json.hpp>

#include "fuzz/fuzz_support.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/eval/eval_config.hpp"
#include "stegnav/vlm/vlm_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stegnav;
  const std::optional<nlohmann::json> json = fuzz::input_json(data, size);
  if (!json) return 0;
  try {
    const eval::EvalConfig config = eval::read_eval_config(*json, "fuzz.json");
    fuzz::fuzz_require(config.threads >= 1, "threads >= 1");
    eval::to_json(config).dump();  // what every manifest writes
  } catch (const Error&) {
  }
  try {
    vlm::read_vlm_config(JsonFields(*json, "vlm.json"));
  } catch (const Error&) {
  }
  return 0;
}
