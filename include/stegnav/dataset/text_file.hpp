#pragma once
// Episode files on disk: plain text, or gzip when the name ends in ".gz"
// (GOAT-Bench's and habitat-lab's content/<scene>.json.gz). Every failure is
// a stegnav::Error naming the file: missing, unreadable, or a gzip stream
// that is truncated or corrupt.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace stegnav::dataset {

// The file's text, decompressed when it starts with the gzip magic bytes.
std::string read_text_file(const std::string& path);
// Writes `text`, gzip-compressed when the path ends in ".gz", atomically (a
// temporary file renamed over `path`).
void write_text_file(const std::string& path, const std::string& text);

// read_text_file, then JSON parsing (errors name the file and the byte).
nlohmann::json read_json_text_file(const std::string& path);

}  // namespace stegnav::dataset
