#pragma once
// PNG reading and writing for the project's image types. Every failure is a
// stegnav::Error naming the file.
#include <string>

#include "stegnav/core/image.hpp"

namespace stegnav {

void write_rgb_png(const std::string& path, const RgbImage& image);
RgbImage read_rgb_image(const std::string& path);
// Decodes an encoded image (PNG, JPEG, ...) held in memory; `what` names it in errors.
RgbImage decode_rgb_image(const std::uint8_t* bytes, size_t size, const std::string& what);
std::vector<std::uint8_t> encode_rgb_png(const RgbImage& image);

// 16-bit PNG of depth in millimetres (0 = no hit); values past 65.535 m clamp.
void write_depth_png_mm(const std::string& path, const DepthImage& depth);
DepthImage read_depth_png_mm(const std::string& path);

// 16-bit PNG of instance ids; ids above 65535 are an error.
void write_instance_png16(const std::string& path, const InstanceImage& instance);
InstanceImage read_instance_png16(const std::string& path);

}  // namespace stegnav
