#pragma once
// What an open-vocabulary detector reports for an object in one view: the
// value types an agent's Observation carries (detectors: perception stage).
#include <cstdint>
#include <string>

#include "stegnav/core/image.hpp"

namespace stegnav {

// An axis-aligned pixel box, half-open: columns [x0, x1), rows [y0, y1).
struct Box2i {
  int x0 = 0;  // first column (in pixels)
  int y0 = 0;  // first row (in pixels)
  int x1 = 0;  // one past the last column (in pixels)
  int y1 = 0;  // one past the last row (in pixels)

  int width_px() const { return x1 - x0; }
  int height_px() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const Box2i& o) const {
    return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1;
  }
};

// A binary mask cropped to its detection's box: width_px() x height_px() of
// the box, pixel (x, y) of the mask is frame pixel (box.x0 + x, box.y0 + y);
// 255 = object, 0 = not.
using Mask = Image<std::uint8_t, 1>;

struct Detection {
  std::string category;     // a vocabulary category, e.g. "chair"
  float confidence = 0.0f;  // detector score in [0, 1]
  Box2i box;                // tight box of the (uneroded) visible object
  Mask mask;                // cropped to `box` (see Mask)
};

}  // namespace stegnav
