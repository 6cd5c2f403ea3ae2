#include "stegnav/results/manifest.hpp"

#include <unistd.h>

#include <ctime>
#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/log.hpp"
#include "stegnav/core/version.hpp"

namespace stegnav::results {
namespace {

nlohmann::json files_json(const std::map<std::string, DataFile>& files) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [role, file] : files) out[role] = {{"path", file.path}, {"sha256", file.sha256}};
  return out;
}

std::map<std::string, DataFile> files_from(JsonFields fields, const nlohmann::json& raw) {
  std::map<std::string, DataFile> files;
  for (auto it = raw.begin(); it != raw.end(); ++it) {
    JsonFields entry = fields.object(it.key().c_str());
    DataFile file;
    file.path = entry.required<std::string>("path");
    file.sha256 = entry.required<std::string>("sha256");
    entry.finish();
    files[it.key()] = file;
  }
  return files;
}

nlohmann::json shard_json(const ShardSpec& shard) { return {{"index", shard.index}, {"count", shard.count}}; }

ShardSpec shard_from(JsonFields fields) {
  ShardSpec shard;
  shard.index = fields.required<int>("index");
  shard.count = fields.required<int>("count");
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
          {"files", files_json(m.files)},
          {"resumes", resumes},
          {"merged_from", merged}};
}

Manifest manifest_from_json(const nlohmann::json& j, const std::string& source) {
  JsonFields fields(j, source);
  Manifest m;
  if (!fields.has("config")) throw Error(cat(fields.where("config"), ": missing"));
  fields.read("config", &m.config);
  m.seeds = fields.required<std::map<std::string, std::uint64_t>>("seeds");
  m.version = fields.required<std::string>("version");
  m.git_revision = fields.required<std::string>("git_revision");
  {
    JsonFields vlm = fields.object("vlm");
    m.vlm_backend = vlm.required<std::string>("backend");
    m.vlm_model = vlm.required<std::string>("model");
    vlm.finish();
  }
  m.protocol = fields.required<std::string>("protocol");
  m.profile = fields.required<std::string>("profile");
  m.agent = fields.required<std::string>("agent");
  m.ablation = fields.required<std::string>("ablation");
  m.scenes_dir = fields.required<std::string>("scenes_dir");
  m.episodes_dir = fields.required<std::string>("episodes_dir");
  if (!fields.has("shard")) throw Error(cat(fields.where("shard"), ": missing"));
  m.shard = shard_from(fields.object("shard"));
  m.host = fields.required<std::string>("host");
  m.start_time = fields.required<std::string>("start_time");
  m.command_line = fields.required<std::vector<std::string>>("command_line");
  m.prompt_hashes = fields.required<std::map<std::string, std::string>>("prompt_hashes");
  // older manifests have no "files"
  nlohmann::json files = nlohmann::json::object();
  fields.read("files", &files);
  m.files = files_from(fields.object("files"), files);
  nlohmann::json resumes = nlohmann::json::array(), merged = nlohmann::json::array();
  fields.read("resumes", &resumes);
  fields.read("merged_from", &merged);
  for (size_t i = 0; i < resumes.size(); ++i) {
    JsonFields r(resumes[i], source, cat("resumes[", i, "]"));
    m.resumes.push_back({r.required<std::string>("start_time"), r.required<std::string>("host"),
                         r.required<std::vector<std::string>>("command_line")});
    r.finish();
  }
  for (size_t i = 0; i < merged.size(); ++i) {
    JsonFields s(merged[i], source, cat("merged_from[", i, "]"));
    MergedShard shard;
    shard.folder = s.required<std::string>("folder");
    shard.shard = shard_from(s.object("shard"));
    shard.host = s.required<std::string>("host");
    shard.start_time = s.required<std::string>("start_time");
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

namespace {

// "0.2", "\"stegnav\"", "absent"
std::string shown(const nlohmann::json& value) { return value.is_null() ? "absent" : value.dump(); }

}  // namespace

void check_compatible(const Manifest& existing, const Manifest& other, Compatibility what,
                      const std::string& existing_source, const std::string& other_source) {
  // each difference: what differs, its value here (other) and there (existing)
  struct Difference {
    std::string name, here, there;
  };
  std::vector<Difference> differences;
  for (const ConfigDifference& d : config_differences(other.config, existing.config)) {
    differences.push_back({d.path, shown(d.here), shown(d.there)});
  }
  std::set<std::string> roles;
  for (const auto& [role, file] : existing.files) roles.insert(role);
  for (const auto& [role, file] : other.files) roles.insert(role);
  for (const std::string& role : roles) {
    const auto a = other.files.find(role);
    const auto b = existing.files.find(role);
    const auto hash = [](const auto& it, const auto& end) {
      return it == end ? std::string("absent") : "sha256 " + it->second.sha256.substr(0, 12);
    };
    if (a == other.files.end() || b == existing.files.end() || a->second.sha256 != b->second.sha256) {
      differences.push_back({cat("file ", role), hash(a, other.files.end()), hash(b, existing.files.end())});
    } else if (a->second.path != b->second.path) {
      log_warn(other_source, ": file ", role, " is ", a->second.path, " here and ", b->second.path, " in ",
               existing_source, " (the same bytes)");
    }
  }
  const auto compare = [&](const char* name, const auto& here, const auto& there) {
    if (!(here == there)) differences.push_back({name, nlohmann::json(here).dump(), nlohmann::json(there).dump()});
  };
  compare("seeds", other.seeds, existing.seeds);
  compare("vlm.backend", other.vlm_backend, existing.vlm_backend);
  compare("vlm.model", other.vlm_model, existing.vlm_model);
  compare("protocol", other.protocol, existing.protocol);
  compare("profile", other.profile, existing.profile);
  compare("agent", other.agent, existing.agent);
  compare("ablation", other.ablation, existing.ablation);
  compare("episodes_dir", other.episodes_dir, existing.episodes_dir);
  compare("prompt_hashes", other.prompt_hashes, existing.prompt_hashes);
  compare("shard.count", other.shard.count, existing.shard.count);
  if (what == Compatibility::resume) compare("shard.index", other.shard.index, existing.shard.index);
  if (!differences.empty()) {
    const Difference& first = differences.front();
    std::string more;
    if (differences.size() > 1) {
      more = cat("; ", differences.size() - 1, " more differ:");
      for (size_t i = 1; i < differences.size() && i < 9; ++i) more += cat(i == 1 ? " " : ", ", differences[i].name);
      if (differences.size() > 9) more += ", ...";
    }
    throw Error(cat(other_source, ": ", first.name, " is ", first.here, " here but ", first.there, " in ",
                    existing_source, more,
                    what == Compatibility::resume ? "" : " (shards of different runs cannot be merged)"));
  }
  if (existing.git_revision != other.git_revision) {
    log_warn(other_source, ": git revision ", other.git_revision, " differs from ", existing_source, "'s ",
             existing.git_revision);
  }
}

}  // namespace stegnav::results
