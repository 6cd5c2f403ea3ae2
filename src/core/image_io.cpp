#include "stegnav/core/image_io.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "stegnav/core/atomic_file.hpp"

namespace stegnav {
namespace {

// Encodes in memory, writes `path`.tmp and renames it over `path`: a failed
// write (full disk, read-only folder) is one Error naming the file and the
// system error, and leaves neither a partial image nor libpng's own message
// on stderr (cv::imwrite prints "libpng error: Write Error" and fails).
void write_mat(const std::string& path, const cv::Mat& mat) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (extension.empty()) extension = ".png";
  std::vector<std::uint8_t> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(extension, mat, bytes);
  } catch (const cv::Exception& e) {
    throw Error(cat(path, ": cannot write image: ", e.what()));
  }
  if (!ok) throw Error(cat(path, ": cannot write image (cannot encode it as ", extension, ")"));
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), "image");
}

RgbImage rgb_from_bgr_mat(const cv::Mat& decoded, const std::string& what) {
  cv::Mat bgr;
  if (decoded.depth() != CV_8U) {
    decoded.convertTo(bgr, CV_8U, decoded.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  } else {
    bgr = decoded;
  }
  cv::Mat rgb;
  switch (bgr.channels()) {
    case 1: cv::cvtColor(bgr, rgb, cv::COLOR_GRAY2RGB); break;
    case 3: cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB); break;
    case 4: cv::cvtColor(bgr, rgb, cv::COLOR_BGRA2RGB); break;
    default: throw Error(cat(what, ": unsupported channel count ", bgr.channels()));
  }
  RgbImage image(rgb.cols, rgb.rows);
  for (int y = 0; y < rgb.rows; ++y) {
    std::memcpy(image.pixel(0, y), rgb.ptr(y), static_cast<size_t>(rgb.cols) * 3);
  }
  return image;
}

cv::Mat bgr_mat_from_rgb(const RgbImage& image) {
  cv::Mat rgb(image.height(), image.width(), CV_8UC3, const_cast<std::uint8_t*>(image.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

cv::Mat read_mat(const std::string& path, int flags) {
  // checked first: OpenCV would print its own warning for a missing file
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(cat(path, ": cannot read image (missing file)"));
  cv::Mat mat = cv::imread(path, flags);
  if (mat.empty()) throw Error(cat(path, ": cannot read image (missing or not an image)"));
  return mat;
}

}  // namespace

void write_rgb_png(const std::string& path, const RgbImage& image) {
  write_mat(path, bgr_mat_from_rgb(image));
}

RgbImage read_rgb_image(const std::string& path) {
  return rgb_from_bgr_mat(read_mat(path, cv::IMREAD_COLOR), path);
}

RgbImage decode_rgb_image(const std::uint8_t* bytes, size_t size, const std::string& what) {
  cv::Mat decoded;
  try {
    decoded = cv::imdecode(cv::Mat(1, static_cast<int>(size), CV_8U, const_cast<std::uint8_t*>(bytes)),
                           cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw Error(cat(what, ": cannot decode image: ", e.what()));
  }
  if (decoded.empty()) throw Error(cat(what, ": cannot decode image"));
  return rgb_from_bgr_mat(decoded, what);
}

std::vector<std::uint8_t> encode_rgb_png(const RgbImage& image) {
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", bgr_mat_from_rgb(image), bytes)) throw Error("cannot encode PNG");
  return bytes;
}

void write_depth_png_mm(const std::string& path, const DepthImage& depth) {
  cv::Mat mm(depth.height(), depth.width(), CV_16UC1);
  for (int y = 0; y < depth.height(); ++y) {
    auto* row = mm.ptr<std::uint16_t>(y);
    for (int x = 0; x < depth.width(); ++x) {
      const double value = std::round(static_cast<double>(depth.at(x, y)) * 1000.0);
      row[x] = static_cast<std::uint16_t>(std::clamp(value, 0.0, 65535.0));
    }
  }
  write_mat(path, mm);
}

DepthImage read_depth_png_mm(const std::string& path) {
  const cv::Mat mm = read_mat(path, cv::IMREAD_UNCHANGED);
  if (mm.type() != CV_16UC1) throw Error(cat(path, ": depth PNG must be 16-bit single channel"));
  DepthImage depth(mm.cols, mm.rows);
  for (int y = 0; y < mm.rows; ++y) {
    for (int x = 0; x < mm.cols; ++x) depth.at(x, y) = mm.at<std::uint16_t>(y, x) / 1000.0f;
  }
  return depth;
}

void write_instance_png16(const std::string& path, const InstanceImage& instance) {
  cv::Mat ids(instance.height(), instance.width(), CV_16UC1);
  for (int y = 0; y < instance.height(); ++y) {
    auto* row = ids.ptr<std::uint16_t>(y);
    for (int x = 0; x < instance.width(); ++x) {
      const std::uint32_t id = instance.at(x, y);
      if (id > 65535) throw Error(cat(path, ": instance id ", id, " does not fit a 16-bit PNG"));
      row[x] = static_cast<std::uint16_t>(id);
    }
  }
  write_mat(path, ids);
}

InstanceImage read_instance_png16(const std::string& path) {
  const cv::Mat ids = read_mat(path, cv::IMREAD_UNCHANGED);
  if (ids.type() != CV_16UC1) throw Error(cat(path, ": instance PNG must be 16-bit single channel"));
  InstanceImage instance(ids.cols, ids.rows);
  for (int y = 0; y < ids.rows; ++y) {
    for (int x = 0; x < ids.cols; ++x) instance.at(x, y) = ids.at<std::uint16_t>(y, x);
  }
  return instance;
}

}  // namespace stegnav
