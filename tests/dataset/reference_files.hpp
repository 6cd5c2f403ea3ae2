#pragma once
// The real GOAT-Bench reference files, read in place from
// ../shared/reference/goat_bench (next to the repository), never copied.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace stegnav::test {

// The split folder (holding content/), or "" after a WARN when it is absent.
inline std::string reference_split_dir() {
  const std::string dir = source_dir() + "/../shared/reference/goat_bench/val_unseen";
  std::error_code error;
  if (!std::filesystem::is_directory(dir + "/content", error)) {
    WARN("GOAT-Bench reference files absent (" << dir << "/content): test skipped");
    return "";
  }
  return dir;
}

inline std::string reference_file(const std::string& scene) {
  const std::string dir = reference_split_dir();
  return dir.empty() ? "" : dir + "/content/" + scene + ".json.gz";
}

}  // namespace stegnav::test
