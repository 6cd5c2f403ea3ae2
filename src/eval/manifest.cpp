#include "stegnav/eval/manifest.hpp"

#include <unistd.h>

#include <ctime>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/log.hpp"
#include "stegnav/core/version.hpp"

namespace stegnav::eval {
namespace {

template <typename T>
T need(JsonFields& fields, const char* key) {
  if (!fields.has(key)) throw Error(cat(fields.where(key), ": missing"));
  T value{};
  fields.read(key, &value);
  return value;
}

nlohmann::json shard_json(const ShardSpec& shard) { return {{"index", shard.index}, {"count", shard.count}}; }

ShardSpec shard_from(JsonFields fields) {
  ShardSpec shard;
  shard.index = need<int>(fields, "index");
  shard.count = need<int>(fields, "count");
  fields.finish();
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw Error(cat(fields.section(), " = ", shard.index, "/", shard.count, ": must be i/N with 0 <= i < N"));
  }
  return shard;
}

}  // namespace

ShardSpec parse_shard(const std::string& text, const std::string& what) {
  const size_t slash = text.find('/');
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 7 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash != std::string::npos && digits(text.substr(0, slash)) && digits(text.substr(slash + 1))) {
    ShardSpec shard{std::stoi(text.substr(0, slash)), std::stoi(text.substr(slash + 1))};
    if (shard.count >= 1 && shard.index < shard.count) return shard;
  }
  throw Error(cat(what, " = '", text, "': must be i/N with 0 <= i < N, e.g. 0/4"));
}

std::string to_string(const ShardSpec& shard) { return cat(shard.index, "/", shard.count); }

std::string iso8601_utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return name;
}

Manifest manifest_for_this_process(std::vector<std::string> command_line) {
  Manifest manifest;
  manifest.version = version_string();
  manifest.git_revision = git_revision();
  manifest.host = host_name();
  manifest.start_time = iso8601_utc_now();
  manifest.command_line = std::move(command_line);
  return manifest;
}

nlohmann::json to_json(const Manifest& m) {
  nlohmann::json resumes = nlohmann::json::array();
  for (const ResumeEntry& r : m.resumes) {
    resumes.push_back({{"start_time", r.start_time}, {"host", r.host}, {"command_line", r.command_line}});
  }
  nlohmann::json merged = nlohmann::json::array();
  for (const MergedShard& s : m.merged_from) {
    merged.push_back(
        {{"folder", s.folder}, {"shard", shard_json(s.shard)}, {"host", s.host}, {"start_time", s.start_time}});
  }
  return {{"config", m.config},
          {"seeds", m.seeds},
          {"version", m.version},
          {"git_revision", m.git_revision},
          {"vlm", {{"backend", m.vlm_backend}, {"model", m.vlm_model}}},
          {"protocol", m.protocol},
          {"profile", m.profile},
          {"agent", m.agent},
          {"ablation", m.ablation},
          {"scenes_dir", m.scenes_dir},
          {"episodes_dir", m.episodes_dir},
          {"shard", shard_json(m.shard)},
          {"host", m.host},
          {"start_time", m.start_time},
          {"command_line", m.command_line},
          {"prompt_hashes", m.prompt_hashes},
          {"resumes", resumes},
          {"merged_from", merged}};
}

Manifest manifest_from_json(const nlohmann::json& j, const std::string& source) {
  JsonFields fields(j, source);
  Manifest m;
  if (!fields.has("config")) throw Error(cat(fields.where("config"), ": missing"));
  fields.read("config", &m.config);
  m.seeds = need<std::map<std::string, std::uint64_t>>(fields, "seeds");
  m.version = need<std::string>(fields, "version");
  m.git_revision = need<std::string>(fields, "git_revision");
  {
    JsonFields vlm = fields.object("vlm");
    m.vlm_backend = need<std::string>(vlm, "backend");
    m.vlm_model = need<std::string>(vlm, "model");
    vlm.finish();
  }
  m.protocol = need<std::string>(fields, "protocol");
  m.profile = need<std::string>(fields, "profile");
  m.agent = need<std::string>(fields, "agent");
  m.ablation = need<std::string>(fields, "ablation");
  m.scenes_dir = need<std::string>(fields, "scenes_dir");
  m.episodes_dir = need<std::string>(fields, "episodes_dir");
  if (!fields.has("shard")) throw Error(cat(fields.where("shard"), ": missing"));
  m.shard = shard_from(fields.object("shard"));
  m.host = need<std::string>(fields, "host");
  m.start_time = need<std::string>(fields, "start_time");
  m.command_line = need<std::vector<std::string>>(fields, "command_line");
  m.prompt_hashes = need<std::map<std::string, std::string>>(fields, "prompt_hashes");
  nlohmann::json resumes = nlohmann::json::array(), merged = nlohmann::json::array();
  fields.read("resumes", &resumes);
  fields.read("merged_from", &merged);
  for (size_t i = 0; i < resumes.size(); ++i) {
    JsonFields r(resumes[i], source, cat("resumes[", i, "]"));
    m.resumes.push_back({need<std::string>(r, "start_time"), need<std::string>(r, "host"),
                         need<std::vector<std::string>>(r, "command_line")});
    r.finish();
  }
  for (size_t i = 0; i < merged.size(); ++i) {
    JsonFields s(merged[i], source, cat("merged_from[", i, "]"));
    MergedShard shard;
    shard.folder = need<std::string>(s, "folder");
    shard.shard = shard_from(s.object("shard"));
    shard.host = need<std::string>(s, "host");
    shard.start_time = need<std::string>(s, "start_time");
    s.finish();
    m.merged_from.push_back(shard);
  }
  fields.finish();
  return m;
}

void write_manifest(const std::string& run_dir, const Manifest& manifest) {
  write_json_file(run_dir + "/" + kManifestFile, to_json(manifest));
}

Manifest read_manifest(const std::string& run_dir) {
  const std::string path = run_dir + "/" + kManifestFile;
  return manifest_from_json(read_json_file(path), path);
}

void check_compatible(const Manifest& existing, const Manifest& other, Compatibility what,
                      const std::string& existing_source, const std::string& other_source) {
  std::vector<std::string> differences;
  const auto compare = [&](const char* name, const auto& a, const auto& b) {
    if (!(a == b)) {
      differences.push_back(cat(name, " (", nlohmann::json(a).dump(), " vs ", nlohmann::json(b).dump(), ")"));
    }
  };
  // the config: name each differing path (a JSON patch between the two)
  const nlohmann::json patch = nlohmann::json::diff(existing.config, other.config);
  for (size_t i = 0; i < patch.size() && i < 8; ++i) {
    differences.push_back(cat("config", patch[i].at("path").get<std::string>()));
  }
  if (patch.size() > 8) differences.push_back(cat("... ", patch.size() - 8, " more config fields"));
  compare("seeds", existing.seeds, other.seeds);
  compare("vlm.backend", existing.vlm_backend, other.vlm_backend);
  compare("vlm.model", existing.vlm_model, other.vlm_model);
  compare("protocol", existing.protocol, other.protocol);
  compare("profile", existing.profile, other.profile);
  compare("agent", existing.agent, other.agent);
  compare("ablation", existing.ablation, other.ablation);
  compare("episodes_dir", existing.episodes_dir, other.episodes_dir);
  compare("prompt_hashes", existing.prompt_hashes, other.prompt_hashes);
  compare("shard.count", existing.shard.count, other.shard.count);
  if (what == Compatibility::resume) compare("shard.index", existing.shard.index, other.shard.index);
  if (!differences.empty()) {
    std::string list;
    for (const std::string& d : differences) list += (list.empty() ? "" : ", ") + d;
    throw Error(cat(other_source, " does not match ", existing_source,
                    what == Compatibility::resume ? " (cannot resume a run with other settings): "
                                                  : " (shards of different runs cannot be merged): ",
                    list));
  }
  if (existing.git_revision != other.git_revision) {
    log_warn(other_source, ": git revision ", other.git_revision, " differs from ", existing_source, "'s ",
             existing.git_revision);
  }
}

}  // namespace stegnav::eval
