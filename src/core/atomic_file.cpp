#include "stegnav/core/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "stegnav/core/error.hpp"

namespace stegnav {

void write_file_atomically(const std::string& path, std::string_view bytes, std::string_view what) {
  const std::string temporary = path + ".tmp";
  const auto fail = [&](int error) {
    std::remove(temporary.c_str());
    throw Error(cat(path, ": cannot write ", what, ": ", error != 0 ? std::strerror(error) : "write failed"));
  };
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) throw Error(cat(path, ": cannot write ", what, ": ", std::strerror(errno)));
  errno = 0;
  bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  written = std::fflush(file) == 0 && written;
  const int write_errno = errno;
  written = std::fclose(file) == 0 && written;
  if (!written) fail(write_errno != 0 ? write_errno : errno);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) fail(errno);
}

}  // namespace stegnav
