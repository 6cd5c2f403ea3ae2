#include "stegnav/vlm/request_hash.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/sha256.hpp"

namespace stegnav::vlm {

using nlohmann::json;

std::string image_fingerprint(const RgbImage& image) {
  Sha256 hash;
  hash.update(cat("rgb8 ", image.width(), " ", image.height(), "\n"));
  hash.update(image.data(), image.values().size());
  return hash.finish_hex();
}

json canonical_request(const BackendIdentity& identity, const VlmRequest& request) {
  json messages = json::array();
  for (const Message& message : request.messages) {
    json parts = json::array();
    for (const ContentPart& part : message.parts) {
      if (part.type == ContentPart::Type::text) {
        parts.push_back({{"text", part.text}});
      } else {
        parts.push_back({{"image", {{"width", part.image.width()},
                                    {"height", part.image.height()},
                                    {"rgb_sha256", image_fingerprint(part.image)}}}});
      }
    }
    messages.push_back({{"role", std::string(to_string(message.role))}, {"parts", std::move(parts)}});
  }
  return {{"format", "stegnav-vlm-request-v1"},
          {"backend", identity.backend},
          {"model", identity.model},
          {"parameters", identity.parameters},
          {"kind", std::string(to_string(request.kind))},
          {"messages", std::move(messages)}};
}

std::string request_hash(const BackendIdentity& identity, const VlmRequest& request) {
  // nlohmann's objects keep keys sorted, and dump() without indent adds no
  // spaces: the same request always gives the same bytes
  std::string canonical;
  try {
    canonical = canonical_request(identity, request).dump();
  } catch (const json::type_error& e) {
    throw Error(cat("vlm request (", to_string(request.kind), "): cannot serialise: ", e.what()));
  }
  return sha256_hex(canonical);
}

}  // namespace stegnav::vlm
