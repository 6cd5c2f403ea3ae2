#include "stegnav/vlm/client.hpp"

#include "stegnav/core/sha256.hpp"

namespace stegnav::vlm {

std::string_view to_string(AskOutcome outcome) {
  switch (outcome) {
    case AskOutcome::parsed: return "parsed";
    case AskOutcome::parsed_after_reask: return "parsed_after_reask";
    case AskOutcome::fallback: return "fallback";
  }
  return "unknown";
}

const std::string& reask_template() {
  static const std::string text =
      "Your previous reply could not be read: {error}. Reply again using exactly the output "
      "format given above, with only the identifiers given in the input.";
  return text;
}

std::string reask_template_hash() { return sha256_hex(reask_template()); }

VlmRequest reask_request(const VlmRequest& original, const std::string& rejected_reply,
                         const std::string& parse_error) {
  std::string text = reask_template();
  const std::string marker = "{error}";
  text.replace(text.find(marker), marker.size(), parse_error);
  VlmRequest request = original;
  // an empty reply still needs a part: the schema wants non-empty content arrays
  request.messages.push_back({Role::assistant, {text_part(rejected_reply)}});
  request.messages.push_back({Role::user, {text_part(std::move(text))}});
  return request;
}

VlmClient::VlmClient(BackendPtr backend, PriceTable prices)
    : backend_(std::move(backend)), accounting_(std::move(prices)) {
  STEGNAV_CHECK(backend_ != nullptr, "VlmClient: no backend");
}

VlmReply VlmClient::complete(const VlmRequest& request) {
  try {
    VlmReply reply = backend_->complete(request);
    accounting_.add_call(reply.meta);
    return reply;
  } catch (const Error&) {
    accounting_.add_failure(request.kind);
    throw;
  }
}

}  // namespace stegnav::vlm
