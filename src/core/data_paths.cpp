#include "stegnav/core/data_paths.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "stegnav/core/error.hpp"

#ifndef STEGNAV_SOURCE_DATA_DIR
#define STEGNAV_SOURCE_DATA_DIR ""
#endif

namespace stegnav {
namespace fs = std::filesystem;
namespace {

std::string executable_dir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string() : exe.parent_path().string();
}

std::string find_data_root() {
  std::string tried;
  const auto holds_configs = [&](const std::string& dir) {
    if (dir.empty()) return false;
    tried += (tried.empty() ? "" : ", ") + dir;
    std::error_code error;
    return fs::is_directory(fs::path(dir) / "configs", error);
  };
  if (const char* env = std::getenv("STEGNAV_DATA_DIR"); env != nullptr && *env != '\0') {
    if (holds_configs(env)) return fs::absolute(env).lexically_normal().string();
    throw Error(cat("STEGNAV_DATA_DIR=", env, ": no configs/ folder there"));
  }
  const std::string exe = executable_dir();
  if (!exe.empty()) {
    const std::string installed = (fs::path(exe).parent_path() / "share" / "stegnav").string();
    if (holds_configs(installed)) return installed;
  }
  if (holds_configs(STEGNAV_SOURCE_DATA_DIR)) return STEGNAV_SOURCE_DATA_DIR;
  throw Error(cat("the data folder (configs/, prompts and priors) is not found (tried ", tried,
                  "); set STEGNAV_DATA_DIR"));
}

}  // namespace

std::string data_root() {
  static std::once_flag once;
  static std::string root;
  static std::string failure;
  std::call_once(once, [] {
    try {
      root = find_data_root();
      while (root.size() > 1 && root.back() == '/') root.pop_back();
    } catch (const Error& e) {
      failure = e.what();
    }
  });
  if (!failure.empty()) throw Error(failure);
  return root;
}

std::string resolve_data_path(const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return data_root() + "/" + path;
}

}  // namespace stegnav
