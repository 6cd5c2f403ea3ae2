#pragma once
// The content address of a request: SHA-256 of a canonical serialisation of
// everything that decides the answer (backend, model, parameters, prompt kind,
// messages). Images enter through their size and the SHA-256 of their pixels,
// so the address does not depend on PNG or JPEG encoder versions.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/vlm/backend.hpp"

namespace stegnav::vlm {

// {"format": "stegnav-vlm-request-v1", "backend", "model", "parameters",
//  "kind", "messages": [{"role", "parts": [{"text": ...} | {"image": {"width",
//  "height", "rgb_sha256"}}]}]}. Also the request summary of a cache file.
nlohmann::json canonical_request(const BackendIdentity& identity, const VlmRequest& request);
// SHA-256 (hex) of canonical_request(...) dumped compactly with sorted keys.
// Throws stegnav::Error when a text is not valid UTF-8.
std::string request_hash(const BackendIdentity& identity, const VlmRequest& request);
// SHA-256 (hex) of "rgb8 <width> <height>\n" followed by the pixels, row-major.
std::string image_fingerprint(const RgbImage& image);

}  // namespace stegnav::vlm
