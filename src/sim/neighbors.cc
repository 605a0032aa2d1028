#include "sinav/sim/neighbors.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sinav {
namespace {

// Cell coordinate of x along one axis, clamped to [0, n) before the conversion to int (a huge or
// non-finite coordinate must not overflow the cast).
int clamped_cell(double x, double origin, double inv_cell, int n) {
  const double c = (x - origin) * inv_cell;
  if (!(c >= 0.0)) return 0;  // also NaN
  if (c >= static_cast<double>(n - 1)) return n - 1;
  return static_cast<int>(c);
}

// Sorts out[first..) ascending. The ids are distinct; when their span is small compared with
// their count a bitset is cheaper than a comparison sort (the usual case: a query returns a few
// dozen ids out of a few thousand).
void sort_ids(std::vector<int>* out, size_t first, std::vector<uint64_t>* bits) {
  const size_t count = out->size() - first;
  if (count < 2) return;
  int* ids = out->data() + first;
  int lo = ids[0], hi = ids[0];
  for (size_t k = 1; k < count; ++k) {
    lo = std::min(lo, ids[k]);
    hi = std::max(hi, ids[k]);
  }
  const int w0 = lo >> 6, w1 = hi >> 6;
  const size_t words = static_cast<size_t>(w1 - w0) + 1;
  if (words > 4 * count) {
    std::sort(ids, ids + count);
    return;
  }
  bits->assign(words, 0);
  uint64_t* b = bits->data();
  for (size_t k = 0; k < count; ++k) {
    const int rel = ids[k] - (w0 << 6);
    b[rel >> 6] |= uint64_t{1} << (rel & 63);
  }
  int* dst = ids;
  for (size_t w = 0; w < words; ++w) {
    uint64_t word = b[w];
    while (word != 0) {
      *dst++ = (w0 << 6) + static_cast<int>(w << 6) + __builtin_ctzll(word);
      word &= word - 1;
    }
  }
}

}  // namespace

void neighbors_brute_force(const std::vector<Vec2>& pos, int i, double radius,
                           std::vector<int>* out) {
  const double r_sq = radius * radius;
  const int n = static_cast<int>(pos.size());
  const size_t first = out->size();
  out->resize(first + static_cast<size_t>(n));
  int* dst = out->data() + first;
  const Vec2 p = pos[i];
  size_t count = 0;
  // Branch-free filter: always write, advance only on a hit (the hit pattern is unpredictable).
  for (int j = 0; j < n; ++j) {
    dst[count] = j;
    count += static_cast<size_t>((abs_sq(pos[j] - p) < r_sq) & (j != i));
  }
  out->resize(first + count);
}

int NeighborGrid::cell_of(Vec2 p, int* cx, int* cy) const {
  *cx = clamped_cell(p.x, origin_.x, inv_cell_, nx_);
  *cy = clamped_cell(p.y, origin_.y, inv_cell_, ny_);
  return *cy * nx_ + *cx;
}

void NeighborGrid::build(const std::vector<Vec2>& pos, double radius) {
  radius_ = radius;
  // Cells a hair wider than the radius: two agents closer than `radius` then never land two
  // cells apart through the rounding of (x - origin) / cell, wherever the origin lies.
  const double cell = radius * (1.0 + 1e-9);
  inv_cell_ = 1.0 / cell;
  const int n = static_cast<int>(pos.size());
  Vec2 lo{0, 0}, hi{0, 0};
  if (n > 0) lo = hi = pos[0];
  for (const Vec2& p : pos) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  // Cap the grid size at about 4 n cells (2 sqrt(n) per axis): a few far-away agents must not
  // make the grid huge. Along an axis whose extent exceeds the cap, the window of `cap` cells is
  // centred on the agents' median, so the crowd keeps its cells and the outliers fall into the
  // border rows/columns. That stays exact: a neighbour of an agent in true column c >= cap - 1
  // is in true column >= c - 1, clamped to cap - 2 or cap - 1, both searched (and symmetrically
  // at column 0).
  const int cap =
      std::clamp(2 * static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))) + 2, 4, 1024);
  auto axis = [&](double lo_a, double hi_a, double Vec2::*coord, double* origin) {
    const double c = (hi_a - lo_a) * inv_cell_;
    if (c >= 0.0 && c < cap - 1) {
      *origin = lo_a;
      return static_cast<int>(c) + 1;
    }
    median_.resize(n);
    for (int i = 0; i < n; ++i) median_[i] = pos[i].*coord;
    std::nth_element(median_.begin(), median_.begin() + n / 2, median_.end());
    *origin = median_[n / 2] - 0.5 * cap * cell;
    return cap;
  };
  nx_ = axis(lo.x, hi.x, &Vec2::x, &origin_.x);
  ny_ = axis(lo.y, hi.y, &Vec2::y, &origin_.y);
  cell_start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  agent_cell_.resize(n);
  int cx, cy;
  for (int i = 0; i < n; ++i) {
    agent_cell_[i] = cell_of(pos[i], &cx, &cy);
    ++cell_start_[agent_cell_[i] + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  sorted_.resize(n);
  sorted_pos_.resize(n);
  // Filling in index order keeps each cell's list ascending.
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) {
    const int k = cursor_[agent_cell_[i]]++;
    sorted_[k] = i;
    sorted_pos_[k] = pos[i];
  }
}

void NeighborGrid::query(const std::vector<Vec2>& pos, int i, std::vector<int>* out) const {
  std::vector<uint64_t> scratch;
  query(pos, i, out, &scratch);
}

void NeighborGrid::query(const std::vector<Vec2>& pos, int i, std::vector<int>* out,
                         std::vector<uint64_t>* scratch) const {
  const size_t first = out->size();
  const double r_sq = radius_ * radius_;
  const Vec2 p = pos[i];
  int cx, cy;
  cell_of(p, &cx, &cy);
  const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, nx_ - 1);
  for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y) {
    // The cells x0..x1 of a row are contiguous in sorted_.
    const int begin = cell_start_[y * nx_ + x0];
    const int end = cell_start_[y * nx_ + x1 + 1];
    const size_t base = out->size();
    out->resize(base + static_cast<size_t>(end - begin));
    int* dst = out->data() + base;
    size_t count = 0;
    for (int k = begin; k < end; ++k) {
      const int j = sorted_[k];
      dst[count] = j;
      count += static_cast<size_t>((abs_sq(sorted_pos_[k] - p) < r_sq) & (j != i));
    }
    out->resize(base + count);
  }
  // Same order as brute force, so ORCA sees the same half-planes in the same order.
  sort_ids(out, first, scratch);
}

}  // namespace sinav
