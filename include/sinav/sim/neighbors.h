// Neighbour search: all agents whose centres are within a radius of an agent, in ascending index
// order. Brute force for small crowds, a uniform grid for large ones; both return the same lists.
#pragma once

#include <cstdint>
#include <vector>

#include "sinav/base/math.h"

namespace sinav {

// Appends to *out the indices j != i with |pos[j] - pos[i]| < radius, ascending.
void neighbors_brute_force(const std::vector<Vec2>& pos, int i, double radius,
                           std::vector<int>* out);

// A uniform grid with cells of side `radius`, rebuilt every step (counting sort, no allocation
// once warm). query() returns exactly what neighbors_brute_force returns.
class NeighborGrid {
 public:
  void build(const std::vector<Vec2>& pos, double radius);
  void query(const std::vector<Vec2>& pos, int i, std::vector<int>* out) const;
  // The same with caller-owned scratch (one per thread), so the hot path does not allocate.
  void query(const std::vector<Vec2>& pos, int i, std::vector<int>* out,
             std::vector<uint64_t>* scratch) const;

 private:
  int cell_of(Vec2 p, int* cx, int* cy) const;

  double radius_ = 1.0;
  double inv_cell_ = 1.0;
  Vec2 origin_;
  int nx_ = 0, ny_ = 0;
  std::vector<int> cell_start_;   // (nx*ny + 1), offsets into sorted_
  std::vector<int> sorted_;       // agent indices grouped by cell, ascending within a cell
  std::vector<Vec2> sorted_pos_;  // m, positions in the order of sorted_ (contiguous scans)
  std::vector<int> agent_cell_;   // (n)
  std::vector<int> cursor_;       // (nx*ny), fill positions while building
  std::vector<double> median_;    // (n), scratch for the median of an axis
};

}  // namespace sinav
