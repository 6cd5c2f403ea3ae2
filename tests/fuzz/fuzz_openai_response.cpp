// An OpenAI chat-completions reply body (vlm::parse_chat_completion) and the
// one-line summary of an error body (vlm::error_summary), which must stay one
// line and short whatever the server sent.
#include "fuzz/fuzz_support.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/vlm/openai_wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stegnav;
  const std::string body = fuzz::input_text(data, size);
  try {
    vlm::parse_chat_completion(body, "fuzz reply");
  } catch (const Error&) {
  }
  for (size_t max_chars : {size_t{0}, size_t{16}, size_t{200}}) {
    const std::string summary = vlm::error_summary(body, max_chars);
    fuzz::fuzz_require(summary.find('\n') == std::string::npos, "the error summary is one line");
    fuzz::fuzz_require(summary == "(empty body)" || summary.size() <= max_chars + 3, "the summary is short");
  }
  return 0;
}
