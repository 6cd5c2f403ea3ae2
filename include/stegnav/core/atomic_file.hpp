#pragma once
// Writing a whole file so that a reader never sees half of it.
#include <string>
#include <string_view>

namespace stegnav {

// Writes `bytes` to `path`.tmp and renames it over `path`. A failed write
// (full disk, read-only folder) removes the temporary file, leaves `path` as
// it was and throws stegnav::Error "<path>: cannot write <what>: <reason>"
// with the system's reason.
void write_file_atomically(const std::string& path, std::string_view bytes, std::string_view what);

}  // namespace stegnav
