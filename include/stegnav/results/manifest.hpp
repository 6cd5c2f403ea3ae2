#pragma once
// manifest.json: what a run folder's results were produced by, written once
// when the run starts (atomically) and checked when it is resumed or merged.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stegnav::results {

constexpr const char* kManifestFile = "manifest.json";

struct ShardSpec {
  int index = 0;  // this shard, in [0, count)
  int count = 1;  // shards the split was cut into; 1 = the whole split
};
// "i/N" with 0 <= i < N; throws stegnav::Error naming `what` otherwise.
ShardSpec parse_shard(const std::string& text, const std::string& what = "--shard");
std::string to_string(const ShardSpec& shard);  // "i/N"

// One shard a merged run was made from.
struct MergedShard {
  std::string folder;      // the shard's run folder, as given to merge
  ShardSpec shard;         // its --shard
  std::string host;        // where it ran
  std::string start_time;  // when it started (ISO-8601, UTC)
};

// A data file the run read, by its role: "prompt grounding",
// "priors reasoner", "episodes content/X.json.gz", "scene val/X/X.glb", ...
struct DataFile {
  std::string path;    // where it was read (absolute, or as given)
  std::string sha256;  // of its bytes, lower-case hex
  bool operator==(const DataFile& o) const { return path == o.path && sha256 == o.sha256; }
};

// One resume of the run.
struct ResumeEntry {
  std::string start_time;                 // when it carried on (ISO-8601, UTC)
  std::string host;                       // where
  std::vector<std::string> command_line;  // with what
};

struct Manifest {
  nlohmann::json config = nlohmann::json::object();  // the run's whole config, as loaded
  std::map<std::string, std::uint64_t> seeds;        // every seed by its use ("detector", "episodes", ...)
  std::string version;                    // version_string() of the binary
  std::string git_revision;               // git_revision() of the binary
  std::string vlm_backend;                // e.g. "offline", "openai"
  std::string vlm_model;                  // e.g. "gpt-5.4-mini"; "" for the offline reasoner
  std::string protocol;                   // success protocol name: paper, goat-official, objectnav
  std::string profile;                    // the config profile's name, e.g. "paper"
  std::string agent;                      // e.g. "stegnav"
  std::string ablation;                   // e.g. "full", "sg+qig"; "" when none applies
  std::string scenes_dir;                 // --scenes
  std::string episodes_dir;               // --episodes (the split)
  ShardSpec shard;                        // --shard; 0/1 for the whole split
  std::string host;                       // host name
  std::string start_time;                 // ISO-8601, UTC, e.g. "2026-03-01T12:00:00Z"
  std::vector<std::string> command_line;  // argv, program name first
  std::map<std::string, std::string> prompt_hashes;  // prompt template name -> hash of its text
  std::map<std::string, DataFile> files;  // every data file the run read, by role
  std::vector<ResumeEntry> resumes;       // every later --resume of this folder
  std::vector<MergedShard> merged_from;   // for a merged run: its shards; empty otherwise
};

// The fields of this binary and machine: version, git revision, host, start time now.
Manifest manifest_for_this_process(std::vector<std::string> command_line);

// The current time as ISO-8601 in UTC ("2026-03-01T12:00:00Z").
std::string iso8601_utc_now();
std::string host_name();

nlohmann::json to_json(const Manifest& manifest);
// Strict: throws naming `source` and the field for a missing, bad or unknown key.
Manifest manifest_from_json(const nlohmann::json& j, const std::string& source);

void write_manifest(const std::string& run_dir, const Manifest& manifest);  // atomic
Manifest read_manifest(const std::string& run_dir);

enum class Compatibility {
  resume,  // the same run carried on: also the same shard
  merge,   // shards of one run: the same shard count, any index
};
// Throws stegnav::Error naming the first setting that differs, its value on
// both sides and how many more differ, e.g.
//   "--resume: detector.miss_rate is 0.2 here but 0.1 in RUN/manifest.json"
// (config fields by their dotted path, data files by role and SHA-256, then
// seeds, protocol, prompts, shard). `other_source` is the side described as
// "here". A different version or git revision only logs a warning, and so
// does a data file that moved with its bytes unchanged.
void check_compatible(const Manifest& existing, const Manifest& other, Compatibility what,
                      const std::string& existing_source, const std::string& other_source);

}  // namespace stegnav::results
