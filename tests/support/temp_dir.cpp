#include "support/temp_dir.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "stegnav/core/error.hpp"

namespace stegnav::test {

TempDir::TempDir(const std::string& prefix) {
  std::string pattern = "/tmp/" + prefix + "-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) {
    throw Error(cat(pattern, ": cannot create directory: ", std::strerror(errno)));
  }
  root_ = buffer.data();
}

TempDir::~TempDir() {
  // best effort: a destructor must not throw
  std::error_code ignored;
  std::filesystem::remove_all(root_, ignored);
}

std::string TempDir::path(const std::string& name) const { return root_ + "/" + name; }

}  // namespace stegnav::test
