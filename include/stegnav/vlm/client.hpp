#pragma once
// What the agent talks to: a backend plus the run's accounting, and ask(),
// which reads a reply with a strict parser, re-asks once when the reply does
// not parse, and then falls back to a value the caller supplies.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "stegnav/vlm/accounting.hpp"
#include "stegnav/vlm/backend.hpp"
#include "stegnav/vlm/output_parsers.hpp"

namespace stegnav::vlm {

enum class AskOutcome {
  parsed,              // the first reply parsed
  parsed_after_reask,  // the first did not, the re-ask's reply did
  fallback,            // neither did: the value is the caller's fallback
};
std::string_view to_string(AskOutcome outcome);

template <typename T>
struct Asked {
  T value{};
  AskOutcome outcome = AskOutcome::parsed;
  int reasks = 0;                         // 0 or 1
  bool fell_back = false;
  std::vector<std::string> parse_errors;  // one per rejected reply
  std::vector<VlmReply> replies;          // every reply, in order (for traces)
};

// The re-ask's text; "{error}" stands for the parse error. Kept once, here;
// record reask_template_hash() with results that used it.
const std::string& reask_template();
std::string reask_template_hash();
// The original messages, then the rejected reply as an assistant message,
// then a user message with reask_template() filled in.
VlmRequest reask_request(const VlmRequest& original, const std::string& rejected_reply,
                         const std::string& parse_error);

class VlmClient {
 public:
  explicit VlmClient(BackendPtr backend, PriceTable prices = {});

  // The backend's reply, accounted. A failure is counted and rethrown.
  VlmReply complete(const VlmRequest& request);

  // `parse(std::string_view) -> T` throws ParseError for a bad reply;
  // `fallback() -> T` gives the documented fallback value. Backend errors
  // (network, timeouts) propagate: they are not parse failures.
  template <typename Parse, typename Fallback>
  auto ask(const VlmRequest& request, Parse parse, Fallback fallback)
      -> Asked<decltype(parse(std::string_view{}))>;

  const RunAccounting& accounting() const { return accounting_; }
  Backend& backend() { return *backend_; }

 private:
  BackendPtr backend_;
  RunAccounting accounting_;
};

template <typename Parse, typename Fallback>
auto VlmClient::ask(const VlmRequest& request, Parse parse, Fallback fallback)
    -> Asked<decltype(parse(std::string_view{}))> {
  Asked<decltype(parse(std::string_view{}))> asked;
  VlmRequest current = request;
  // the first attempt, then at most one re-ask carrying the parse error
  for (int attempt = 0; attempt < 2; ++attempt) {
    asked.replies.push_back(complete(current));
    try {
      asked.value = parse(std::string_view(asked.replies.back().text));
      asked.outcome = attempt == 0 ? AskOutcome::parsed : AskOutcome::parsed_after_reask;
      return asked;
    } catch (const ParseError& e) {
      asked.parse_errors.push_back(e.what());
    }
    if (attempt == 0) {
      accounting_.add_reask(request.kind);
      ++asked.reasks;
      current = reask_request(request, asked.replies.back().text, asked.parse_errors.back());
    }
  }
  accounting_.add_fallback(request.kind);
  asked.value = fallback();
  asked.fell_back = true;
  asked.outcome = AskOutcome::fallback;
  return asked;
}

}  // namespace stegnav::vlm
