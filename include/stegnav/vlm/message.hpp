#pragma once
// What the agent sends to a vision-language model and what comes back. A
// request is a list of messages made of text and image parts, exactly what an
// OpenAI-style chat endpoint receives (and what the offline reasoner will
// receive): no scene, no ground truth, nothing else.
#include <string>
#include <string_view>
#include <vector>

#include "stegnav/core/image.hpp"

namespace stegnav::vlm {

// The five prompts of the paper (appendix "Core Prompt Templates"), used for
// accounting and recorded with every call.
enum class PromptKind {
  category_prefilter,     // prompt 1: ranked scene-graph object ids
  instance_grounding,     // prompt 2: "<id> <relevance> <description>" per candidate
  navigation,             // prompt 3: "Object <ID>" / "Frontier <ID>" / "Image <ID>, <CLASS>"
  stop_verification,      // prompt 4: "Yes" / "No"
  identity_verification,  // prompt 5: "Yes" / "No"
};
constexpr int kPromptKindCount = 5;

std::string_view to_string(PromptKind kind);
// Throws stegnav::Error naming the unknown kind.
PromptKind parse_prompt_kind(std::string_view name);
// All kinds, in the enum's order.
const std::vector<PromptKind>& all_prompt_kinds();

enum class Role {
  system,     // instructions; text parts only
  user,       // the task: text and image parts
  assistant,  // an earlier reply (used by the re-ask); text parts only
};
std::string_view to_string(Role role);

// One part of a message: text, or an image (the backend encodes it).
struct ContentPart {
  enum class Type { text, image };
  Type type = Type::text;
  std::string text;  // the text, for Type::text
  RgbImage image;    // the pixels, for Type::image (any size; resized when sent)
};
ContentPart text_part(std::string text);
ContentPart image_part(RgbImage image);

struct Message {
  Role role = Role::user;
  std::vector<ContentPart> parts;  // in order; at least one
};

struct VlmRequest {
  PromptKind kind = PromptKind::navigation;  // which prompt this is (accounting, cache record)
  std::vector<Message> messages;             // system first (optional), then user / assistant
};

// Throws stegnav::Error naming the first problem: no messages, a message
// without parts, an empty image, or an image in a system or assistant message.
void validate_request(const VlmRequest& request);

// Per-call facts, filled by the backend (and the cache on a hit).
struct CallMetadata {
  std::string backend;             // "openai", "offline", ...
  std::string model;               // the model name sent / recorded
  PromptKind kind = PromptKind::navigation;
  std::string request_hash;        // SHA-256 of the canonical request (hex), "" without cache
  double latency_ms = 0.0;         // wall time of complete(), retries and waits included
  double queue_ms = 0.0;           // part of latency_ms spent waiting for a concurrency slot
  long prompt_tokens = 0;          // usage.prompt_tokens (0 when the reply has no usage)
  long completion_tokens = 0;      // usage.completion_tokens
  bool cache_hit = false;          // true when the reply came from the record/replay cache
  int retries = 0;                 // attempts beyond the first
  std::string finish_reason;       // "stop", "length", ... ("" when unknown)
};

struct VlmReply {
  std::string text;   // the first choice's message content
  CallMetadata meta;
};

}  // namespace stegnav::vlm
