#include "stegnav/vlm/response_cache.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/vlm/request_hash.hpp"
#include "stegnav/core/elapsed.hpp"

namespace stegnav::vlm {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kRecordFormat = "stegnav-vlm-cache-v1";

// Writes `text` to a temporary file beside `path` (unique per process and
// call, so concurrent writers never share one), then renames it over `path`.
void write_file_atomically(const std::string& path, const std::string& text) {
  static std::atomic<unsigned long> counter{0};
  const std::string temporary = cat(path, ".tmp.", getpid(), ".", counter++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(cat(path, ": cannot open for writing"));
    out << text;
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw Error(cat(path, ": write failed (disk full?)"));
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw Error(cat(path, ": cannot replace file"));
  }
}

json metadata_json(const CallMetadata& meta) {
  return {{"backend", meta.backend},
          {"model", meta.model},
          {"kind", std::string(to_string(meta.kind))},
          {"latency_ms", meta.latency_ms},
          {"prompt_tokens", meta.prompt_tokens},
          {"completion_tokens", meta.completion_tokens},
          {"retries", meta.retries},
          {"finish_reason", meta.finish_reason}};
}

// The recorded metadata, as a cache hit reports it (latency and retries are
// the hit's own, filled by the caller).
CallMetadata metadata_from(const json& record) {
  CallMetadata meta;
  meta.backend = record.at("backend").get<std::string>();
  meta.model = record.at("model").get<std::string>();
  meta.kind = parse_prompt_kind(record.at("kind").get<std::string>());
  meta.prompt_tokens = record.at("prompt_tokens").get<long>();
  meta.completion_tokens = record.at("completion_tokens").get<long>();
  meta.finish_reason = record.at("finish_reason").get<std::string>();
  return meta;
}

}  // namespace

std::string_view to_string(CacheMode mode) {
  switch (mode) {
    case CacheMode::off: return "off";
    case CacheMode::record: return "record";
    case CacheMode::replay: return "replay";
    case CacheMode::replay_or_record: return "replay_or_record";
  }
  return "unknown";
}

CacheMode parse_cache_mode(std::string_view name) {
  for (CacheMode mode : {CacheMode::off, CacheMode::record, CacheMode::replay,
                         CacheMode::replay_or_record}) {
    if (to_string(mode) == name) return mode;
  }
  throw Error(cat("unknown cache mode \"", name, "\" (off, record, replay or replay_or_record)"));
}

std::string cache_file_path(const std::string& cache_dir, const std::string& hash) {
  STEGNAV_CHECK(hash.size() > 2, "cache_file_path: hash too short");
  return cat(cache_dir, "/", hash.substr(0, 2), "/", hash, ".json");
}

CachedBackend::CachedBackend(BackendPtr inner, std::string cache_dir, CacheMode mode)
    : inner_(std::move(inner)), cache_dir_(std::move(cache_dir)), mode_(mode) {
  STEGNAV_CHECK(inner_ != nullptr, "CachedBackend: no inner backend");
  if (mode_ != CacheMode::off && cache_dir_.empty()) {
    throw Error(cat("vlm cache: cache_mode ", to_string(mode_), " needs a cache_dir"));
  }
}

VlmReply CachedBackend::complete(const VlmRequest& request) {
  if (mode_ == CacheMode::off) return inner_->complete(request);
  const auto start = std::chrono::steady_clock::now();
  const std::string hash = request_hash(inner_->identity(), request);
  const std::string path = cache_file_path(cache_dir_, hash);

  // replay modes: a hit is answered from the file
  if (mode_ != CacheMode::record && fs::exists(path)) {
    VlmReply reply = read_record(path, hash);
    reply.meta.latency_ms = ms_since(start);
    return reply;
  }
  if (mode_ == CacheMode::replay) {
    throw Error(cat("vlm cache miss (replay): request ", hash, " (", to_string(request.kind),
                    ") not in ", cache_dir_));
  }
  // record modes: ask the backend, then store what it said
  VlmReply reply = inner_->complete(request);
  reply.meta.request_hash = hash;
  write_record(path, hash, request, reply);
  return reply;
}

VlmReply CachedBackend::read_record(const std::string& path, const std::string& hash) const {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open cache file"));
  std::stringstream text;
  text << in.rdbuf();
  try {
    const json record = json::parse(text.str());
    if (record.at("format") != kRecordFormat) throw Error(cat(path, ": not a ", kRecordFormat, " file"));
    if (record.at("hash") != hash) throw Error(cat(path, ": records hash ", record.at("hash").dump()));
    VlmReply reply;
    reply.text = record.at("reply").at("text").get<std::string>();
    reply.meta = metadata_from(record.at("metadata"));
    reply.meta.request_hash = hash;
    reply.meta.cache_hit = true;
    return reply;
  } catch (const json::exception& e) {
    throw Error(cat(path, ": bad cache file: ", e.what()));
  }
}

void CachedBackend::write_record(const std::string& path, const std::string& hash,
                                 const VlmRequest& request, const VlmReply& reply) const {
  const json record = {{"format", kRecordFormat},
                       {"hash", hash},
                       {"request", canonical_request(inner_->identity(), request)},
                       {"reply", {{"text", reply.text}}},
                       {"metadata", metadata_json(reply.meta)}};
  std::error_code error;
  fs::create_directories(fs::path(path).parent_path(), error);
  if (error) throw Error(cat(fs::path(path).parent_path().string(), ": cannot create directory: ",
                             error.message()));
  write_file_atomically(path, record.dump(2) + "\n");
}

}  // namespace stegnav::vlm
