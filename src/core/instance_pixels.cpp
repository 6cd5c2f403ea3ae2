#include "stegnav/core/instance_pixels.hpp"

#include <algorithm>
#include <limits>

#include "stegnav/core/error.hpp"

namespace stegnav {

void InstancePixelGroups::group(const InstanceImage& instance, const DepthImage& depth) {
  if (depth.width() != instance.width() || depth.height() != instance.height()) {
    throw Error(cat("instance pixels: depth is ", depth.width(), "x", depth.height(), ", instance is ",
                    instance.width(), "x", instance.height(), ": must match"));
  }
  instances_.clear();
  const int w = instance.width(), h = instance.height();
  const std::uint32_t* ids = instance.data();
  const float* d = depth.data();
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  std::uint32_t max_id = 0;
  for (size_t i = 0; i < n; ++i) max_id = std::max(max_id, ids[i]);
  slot_.assign(static_cast<size_t>(max_id) + 1, 0);
  // first pass, run by run of equal ids along each row: area, box and
  // valid-depth count per id, in order of first sight
  std::vector<size_t> valid;
  for (int y = 0; y < h; ++y) {
    const std::uint32_t* row = ids + static_cast<size_t>(y) * static_cast<size_t>(w);
    const float* row_depth = d + static_cast<size_t>(y) * static_cast<size_t>(w);
    for (int x = 0; x < w;) {
      const std::uint32_t id = row[x];
      const int start = x;
      size_t with_depth = 0;
      for (; x < w && row[x] == id; ++x) with_depth += row_depth[x] > 0.0f ? 1 : 0;
      if (id == 0) continue;
      std::uint32_t& slot = slot_[id];
      if (slot == 0) {
        InstancePixels pixels;
        pixels.id = id;
        pixels.box = {start, y, x, y + 1};
        instances_.push_back(pixels);
        valid.push_back(0);
        slot = static_cast<std::uint32_t>(instances_.size());
      }
      InstancePixels& pixels = instances_[slot - 1];
      pixels.area_px += x - start;
      pixels.box.x0 = std::min(pixels.box.x0, start);
      pixels.box.x1 = std::max(pixels.box.x1, x);
      pixels.box.y1 = y + 1;  // rows only grow
      valid[slot - 1] += with_depth;
    }
  }
  // by increasing id, the depth ranges laid out in that order
  std::vector<size_t> order(instances_.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return instances_[a].id < instances_[b].id; });
  std::vector<InstancePixels> sorted;
  sorted.reserve(instances_.size());
  size_t offset = 0;
  for (size_t k : order) {
    InstancePixels pixels = instances_[k];
    pixels.depth_begin = pixels.depth_end = offset;
    offset += valid[k];
    sorted.push_back(pixels);
    slot_[pixels.id] = static_cast<std::uint32_t>(sorted.size());
  }
  instances_ = std::move(sorted);
  // second pass: the depths
  depths_m_.resize(offset);
  for (size_t i = 0; i < n; ++i) {
    if (ids[i] == 0 || !(d[i] > 0.0f)) continue;
    InstancePixels& pixels = instances_[slot_[ids[i]] - 1];
    depths_m_[pixels.depth_end++] = d[i];
  }
}

double InstancePixelGroups::median_depth_m(const InstancePixels& pixels) {
  if (pixels.depth_end <= pixels.depth_begin) return std::numeric_limits<double>::infinity();
  const auto begin = depths_m_.begin() + static_cast<std::ptrdiff_t>(pixels.depth_begin);
  const auto end = depths_m_.begin() + static_cast<std::ptrdiff_t>(pixels.depth_end);
  const auto middle = begin + (end - begin) / 2;
  std::nth_element(begin, middle, end);
  return *middle;
}

}  // namespace stegnav
