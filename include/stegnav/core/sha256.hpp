#pragma once
// SHA-256 (FIPS 180-4), self-contained: the VLM cache's content addresses,
// image fingerprints, prompt hashes and the data files a run's manifest names.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace stegnav {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, size_t size_bytes);
  void update(std::string_view text) { update(text.data(), text.size()); }
  // The digest; the object must not be updated afterwards.
  std::array<std::uint8_t, 32> finish();
  // finish() as 64 lowercase hex digits.
  std::string finish_hex();

 private:
  void compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_;
  std::array<std::uint8_t, 64> buffer_{};
  size_t buffered_ = 0;            // bytes waiting in buffer_
  std::uint64_t total_bytes_ = 0;  // message length so far
  bool finished_ = false;
};

// One-shot digest as 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);
// The digest of a file's bytes; throws stegnav::Error naming the file when
// it cannot be read.
std::string file_sha256_hex(const std::string& path);

}  // namespace stegnav
