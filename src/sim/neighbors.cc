#include "sinav/neighbors.h"

#include <algorithm>
#include <cmath>

namespace sinav {

void neighbors_brute_force(const std::vector<Vec2>& pos, int i, double radius,
                           std::vector<int>* out) {
  const double r_sq = radius * radius;
  const int n = static_cast<int>(pos.size());
  for (int j = 0; j < n; ++j) {
    if (j != i && abs_sq(pos[j] - pos[i]) < r_sq) out->push_back(j);
  }
}

int NeighborGrid::cell_of(Vec2 p, int* cx, int* cy) const {
  *cx = std::clamp(static_cast<int>((p.x - origin_.x) * inv_cell_), 0, nx_ - 1);
  *cy = std::clamp(static_cast<int>((p.y - origin_.y) * inv_cell_), 0, ny_ - 1);
  return *cy * nx_ + *cx;
}

void NeighborGrid::build(const std::vector<Vec2>& pos, double radius) {
  radius_ = radius;
  inv_cell_ = 1.0 / radius;
  const int n = static_cast<int>(pos.size());
  Vec2 lo{0, 0}, hi{0, 0};
  if (n > 0) lo = hi = pos[0];
  for (const Vec2& p : pos) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  origin_ = lo;
  // Cap the grid size: a few far-away agents must not make the grid huge.
  nx_ = std::clamp(static_cast<int>((hi.x - lo.x) * inv_cell_) + 1, 1, 1024);
  ny_ = std::clamp(static_cast<int>((hi.y - lo.y) * inv_cell_) + 1, 1, 1024);
  cell_start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  agent_cell_.resize(n);
  int cx, cy;
  for (int i = 0; i < n; ++i) {
    agent_cell_[i] = cell_of(pos[i], &cx, &cy);
    ++cell_start_[agent_cell_[i] + 1];
  }
  for (size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  sorted_.resize(n);
  // Filling in index order keeps each cell's list ascending.
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < n; ++i) sorted_[cursor_[agent_cell_[i]]++] = i;
}

void NeighborGrid::query(const std::vector<Vec2>& pos, int i, std::vector<int>* out) const {
  const size_t first = out->size();
  const double r_sq = radius_ * radius_;
  int cx, cy;
  cell_of(pos[i], &cx, &cy);
  for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, ny_ - 1); ++y) {
    for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, nx_ - 1); ++x) {
      const int c = y * nx_ + x;
      for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const int j = sorted_[k];
        if (j != i && abs_sq(pos[j] - pos[i]) < r_sq) out->push_back(j);
      }
    }
  }
  // Same order as brute force, so ORCA sees the same half-planes in the same order.
  std::sort(out->begin() + static_cast<std::ptrdiff_t>(first), out->end());
}

}  // namespace sinav
