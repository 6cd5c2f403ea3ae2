#pragma once
// The record/replay cache: a backend wrapped around another one, storing each
// reply under the SHA-256 of its whole request (request_hash.hpp). A run
// replayed from its cache gives the same replies, byte for byte, without
// network. One JSON file per request, written atomically, that a person can
// open: cache_dir/<hash[0:2]>/<hash>.json holding
//   {"format", "hash", "request": canonical request (no credentials),
//    "reply": {"text"}, "metadata": {backend, model, kind, latency_ms,
//    prompt_tokens, completion_tokens, retries, finish_reason}}.
#include <string>
#include <string_view>

#include "stegnav/vlm/backend.hpp"

namespace stegnav::vlm {

enum class CacheMode {
  off,               // always ask the backend, store nothing
  record,            // always ask the backend, store (overwrite) every reply
  replay,            // only read the cache; a miss is an error naming the request hash
  replay_or_record,  // read the cache; on a miss ask the backend and store the reply
};
std::string_view to_string(CacheMode mode);
// Throws stegnav::Error naming the unknown mode.
CacheMode parse_cache_mode(std::string_view name);

// cache_dir/<hash[0:2]>/<hash>.json
std::string cache_file_path(const std::string& cache_dir, const std::string& hash);

class CachedBackend : public Backend {
 public:
  // `inner` answers misses (it is never called in replay mode). Throws
  // stegnav::Error when cache_dir is empty and the mode is not off.
  CachedBackend(BackendPtr inner, std::string cache_dir, CacheMode mode);

  // Throws stegnav::Error on a replay miss ("vlm cache miss (replay): request
  // <hash> (<kind>) not in <dir>") and for a cache file that cannot be read
  // (naming the file).
  VlmReply complete(const VlmRequest& request) override;
  BackendIdentity identity() const override { return inner_->identity(); }

  CacheMode mode() const { return mode_; }
  const std::string& cache_dir() const { return cache_dir_; }

 private:
  VlmReply read_record(const std::string& path, const std::string& hash) const;
  void write_record(const std::string& path, const std::string& hash, const VlmRequest& request,
                    const VlmReply& reply) const;

  BackendPtr inner_;
  std::string cache_dir_;
  CacheMode mode_;
};

}  // namespace stegnav::vlm
