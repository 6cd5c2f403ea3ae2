#include "occupancy_columns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stegnav::mapping {
namespace {

constexpr std::uint8_t kDirty = 1;      // column touched since the last refresh()
constexpr std::uint8_t kFootprint = 2;  // the body stood on the column
constexpr int kSlackXz = 32;            // columns added on a side that grows, so growth is rare
constexpr int kSlackY = 4;              // voxel layers added on a side that grows

// The new [lo, hi) range holding [old_lo, old_lo + old_n) (when old_n > 0) and [want_lo, want_hi].
void grow_range(int old_lo, int old_n, int want_lo, int want_hi, int slack, int* lo, int* n) {
  if (want_lo > want_hi) {
    *lo = old_lo;
    *n = old_n;
    return;
  }
  if (old_n > 0 && want_lo >= old_lo && want_hi < old_lo + old_n) {
    *lo = old_lo;
    *n = old_n;
    return;
  }
  const int new_lo = old_n > 0 ? std::min(old_lo, want_lo - slack) : want_lo - slack;
  const int new_hi = old_n > 0 ? std::max(old_lo + old_n, want_hi + 1 + slack) : want_hi + 1 + slack;
  *lo = new_lo;
  *n = new_hi - new_lo;
}

}  // namespace

void KeyBox::extend(int kx, int ky, int kz) {
  if (x_lo > x_hi) {
    x_lo = x_hi = kx;
    z_lo = z_hi = kz;
  } else {
    x_lo = std::min(x_lo, kx);
    x_hi = std::max(x_hi, kx);
    z_lo = std::min(z_lo, kz);
    z_hi = std::max(z_hi, kz);
  }
  if (y_lo > y_hi) {
    y_lo = y_hi = ky;
  } else {
    y_lo = std::min(y_lo, ky);
    y_hi = std::max(y_hi, ky);
  }
}

void ColumnCache::ensure(const KeyBox& box) {
  int nx0 = 0, nz0 = 0, ny0 = 0, ncols = 0, nrows = 0, nlayers = 0;
  grow_range(x0_, cols_, box.x_lo, box.x_hi, kSlackXz, &nx0, &ncols);
  grow_range(z0_, rows_, box.z_lo, box.z_hi, kSlackXz, &nz0, &nrows);
  grow_range(y0_, layers_, box.y_lo, box.y_hi, kSlackY, &ny0, &nlayers);
  if (nx0 == x0_ && nz0 == z0_ && ny0 == y0_ && ncols == cols_ && nrows == rows_ && nlayers == layers_) return;

  const size_t new_columns = static_cast<size_t>(ncols) * nrows;
  std::vector<Cell> state(new_columns, Cell::unexplored);
  std::vector<std::uint8_t> flags(new_columns, 0);
  std::vector<float> log_odds(new_columns * nlayers, std::numeric_limits<float>::quiet_NaN());
  std::vector<std::uint32_t> stamps(log_odds.size(), 0);
  dirty_.clear();
  for (int z = 0; z < rows_; ++z) {
    for (int x = 0; x < cols_; ++x) {
      const size_t from = static_cast<size_t>(z) * cols_ + x;
      const size_t to = static_cast<size_t>(z + z0_ - nz0) * ncols + (x + x0_ - nx0);
      state[to] = state_[from];
      flags[to] = flags_[from];
      if (flags[to] & kDirty) dirty_.push_back(static_cast<std::int32_t>(to));
      for (int y = 0; y < layers_; ++y) {
        const size_t v_from = from * layers_ + y, v_to = to * nlayers + (y + y0_ - ny0);
        log_odds[v_to] = log_odds_[v_from];
        stamps[v_to] = stamps_[v_from];
      }
    }
  }
  x0_ = nx0;
  z0_ = nz0;
  y0_ = ny0;
  cols_ = ncols;
  rows_ = nrows;
  layers_ = nlayers;
  state_.swap(state);
  flags_.swap(flags);
  log_odds_.swap(log_odds);
  stamps_.swap(stamps);
}

void ColumnCache::begin_frame() {
  ++frame_;
  if (frame_ >= (1u << (32 - kMarkBits))) {  // the stamp's frame field wraps: forget every mark
    std::fill(stamps_.begin(), stamps_.end(), 0u);
    frame_ = 1;
  }
}

void ColumnCache::touch(size_t column) {
  if (flags_[column] & kDirty) return;
  flags_[column] |= kDirty;
  dirty_.push_back(static_cast<std::int32_t>(column));
}

void ColumnCache::set_footprint(size_t column) {
  flags_[column] |= kFootprint;
  touch(column);
}

Cell ColumnCache::column_state(size_t column, const Band& band, float occupied_log_odds) const {
  // the band's layers that the box holds (voxels outside it were never inserted)
  const int lo = std::max(band.floor_lo, y0_), hi = std::min(band.top, y0_ + layers_ - 1);
  bool known = false;
  const float* layer = log_odds_.data() + column * layers_;
  for (int ky = lo; ky <= hi; ++ky) {
    const float l = layer[ky - y0_];
    if (std::isnan(l)) continue;
    if (ky >= band.obstacle_lo && l >= occupied_log_odds) return Cell::occupied;
    known = true;
  }
  return known || (flags_[column] & kFootprint) ? Cell::free : Cell::unexplored;
}

void ColumnCache::refresh(const Band& band, float occupied_log_odds) {
  if (band != band_) {
    dirty_.clear();
    for (size_t i = 0; i < flags_.size(); ++i) {
      flags_[i] |= kDirty;
      dirty_.push_back(static_cast<std::int32_t>(i));
    }
    band_ = band;
  }
  for (const std::int32_t i : dirty_) {
    state_[i] = column_state(static_cast<size_t>(i), band, occupied_log_odds);
    flags_[i] &= static_cast<std::uint8_t>(~kDirty);
  }
  dirty_.clear();
}

}  // namespace stegnav::mapping
