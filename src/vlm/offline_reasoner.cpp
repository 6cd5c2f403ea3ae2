#include "stegnav/vlm/offline_reasoner.hpp"

#include <chrono>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/sha256.hpp"
#include "offline_rules.hpp"

namespace stegnav::vlm {
namespace {

constexpr const char* kCannotAnswer = "I cannot answer this request.";

// Estimated tokens of a text: a quarter of its characters, rounded up.
long text_tokens(size_t characters) { return static_cast<long>((characters + 3) / 4); }

}  // namespace

OfflineReasoner::OfflineReasoner(OfflineReasonerConfig config, ImageEncoding encoding)
    : OfflineReasoner(config, read_reasoner_priors_file(config.priors_path),
                      read_room_priors_file(config.room_priors_path), encoding) {
  room_priors_sha256_ = file_sha256_hex(config_.room_priors_path);
}

OfflineReasoner::OfflineReasoner(OfflineReasonerConfig config, ReasonerPriors priors, RoomPriors room_priors,
                                 ImageEncoding encoding)
    : config_(std::move(config)),
      priors_(std::move(priors)),
      room_priors_(std::move(room_priors)),
      encoding_(std::move(encoding)) {
  config_.validate("offline reasoner");
  encoding_.validate("offline reasoner: image");
}

std::string OfflineReasoner::answer(const std::vector<Message>& messages) const {
  using namespace offline;
  const PromptText prompt = read_prompt(messages);
  const Context context{config_, priors_, room_priors_, Noise(config_.seed, prompt.all_text)};
  switch (prompt.prompt) {
    case Prompt::prefilter: return answer_prefilter(prompt, context);
    case Prompt::grounding: return answer_grounding(prompt, context);
    case Prompt::navigation: return answer_navigation(prompt, context);
    case Prompt::verification: return answer_verification(prompt, context);
    case Prompt::identity: return answer_identity(prompt, context);
    case Prompt::unknown: break;
  }
  return kCannotAnswer;
}

VlmReply OfflineReasoner::complete(const VlmRequest& request) {
  const auto start = std::chrono::steady_clock::now();
  validate_request(request);
  // the images as an HTTP model would decode them (resized, through the codec)
  const VlmRequest sent = request_as_sent(request, encoding_);
  VlmReply reply;
  reply.text = answer(sent.messages);
  size_t characters = 0;
  long images = 0;
  for (const Message& message : sent.messages) {
    for (const ContentPart& part : message.parts) {
      if (part.type == ContentPart::Type::text) characters += part.text.size();
      else ++images;
    }
  }
  reply.meta.backend = "offline";
  reply.meta.model = kModel;
  reply.meta.kind = request.kind;  // passed through for accounting only; answer() never sees it
  reply.meta.prompt_tokens = text_tokens(characters) + images * kImageTokens;
  reply.meta.completion_tokens = text_tokens(reply.text.size());
  reply.meta.finish_reason = "stop";
  reply.meta.latency_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return reply;
}

BackendIdentity OfflineReasoner::identity() const {
  // the priors by content, not by path, so a moved checkout keeps its cache keys
  nlohmann::json parameters = config_.to_json();
  parameters.erase("priors_path");
  parameters.erase("room_priors_path");
  parameters["priors_sha256"] = priors_.sha256;
  parameters["room_priors_sha256"] = room_priors_sha256_;
  parameters["image"] = {{"size_px", encoding_.size_px},
                         {"format", std::string(to_string(encoding_.format))},
                         {"jpeg_quality", encoding_.jpeg_quality}};
  return {"offline", kModel, parameters};
}

}  // namespace stegnav::vlm
