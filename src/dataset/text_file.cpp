#include "stegnav/dataset/text_file.hpp"

#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/atomic_file.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/strings.hpp"

namespace stegnav::dataset {
namespace {

bool is_gzip(const std::string& bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

// Inflates one or more concatenated gzip members.
std::string gunzip(const std::string& bytes, const std::string& path) {
  z_stream stream{};
  if (inflateInit2(&stream, 15 + 16) != Z_OK) throw Error(cat(path, ": cannot start gzip decompression"));
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  stream.avail_in = static_cast<uInt>(bytes.size());
  std::string text;
  char chunk[1 << 16];
  int status = Z_OK;
  while (true) {
    stream.next_out = reinterpret_cast<Bytef*>(chunk);
    stream.avail_out = sizeof(chunk);
    status = inflate(&stream, Z_NO_FLUSH);
    text.append(chunk, sizeof(chunk) - stream.avail_out);
    if (status == Z_STREAM_END && stream.avail_in > 0) {
      inflateReset(&stream);  // another member follows
      continue;
    }
    if (status != Z_OK) break;
  }
  const std::string message = stream.msg != nullptr ? stream.msg : "";
  inflateEnd(&stream);
  if (status == Z_STREAM_END) return text;
  if (status == Z_BUF_ERROR) {
    throw Error(cat(path, ": truncated gzip data (the stream ends after ", text.size(), " bytes of text)"));
  }
  throw Error(cat(path, ": corrupt gzip data (zlib: ", message.empty() ? cat("error ", status) : message, ")"));
}

std::string gzip(const std::string& text, const std::string& path) {
  z_stream stream{};
  if (deflateInit2(&stream, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw Error(cat(path, ": cannot start gzip compression"));
  }
  std::string bytes(deflateBound(&stream, static_cast<uLong>(text.size())), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  stream.avail_in = static_cast<uInt>(text.size());
  stream.next_out = reinterpret_cast<Bytef*>(bytes.data());
  stream.avail_out = static_cast<uInt>(bytes.size());
  const int status = deflate(&stream, Z_FINISH);
  bytes.resize(bytes.size() - stream.avail_out);
  deflateEnd(&stream);
  if (status != Z_STREAM_END) throw Error(cat(path, ": gzip compression failed"));
  return bytes;
}

}  // namespace

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open file"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw Error(cat(path, ": read failed"));
  std::string bytes = buffer.str();
  if (is_gzip(bytes)) return gunzip(bytes, path);
  if (ends_with(path, ".gz")) throw Error(cat(path, ": not gzip data (no gzip header)"));
  return bytes;
}

void write_text_file(const std::string& path, const std::string& text) {
  write_file_atomically(path, ends_with(path, ".gz") ? gzip(text, path) : text, "file");
}

nlohmann::json read_json_text_file(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(cat(path, ": invalid JSON at byte ", e.byte, ": ", e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // a number beyond a double (nlohmann's error 406, e.g. 1e999)
    throw Error(cat(path, ": invalid JSON: ", e.what()));
  }
}

}  // namespace stegnav::dataset
