// Optimal Reciprocal Collision Avoidance (van den Berg, Guy, Lin, Manocha 2011, "Reciprocal n-body
// collision avoidance"), written for sinav with per-agent cooperation and personal space.
//
// Each neighbour j induces one half-plane of permitted velocities for agent i: the truncated
// velocity obstacle of j (apex at the relative position, radius = combined radius, cut off at
// time_horizon) gives u, the smallest change of relative velocity that leaves it; the half-plane
// passes through v_i + c_i * u with outward normal u. The new velocity is the point of the
// half-planes' intersection inside the speed disc closest to the preferred velocity (a 2-D linear
// program); when the intersection is empty, the velocity that least violates the half-planes (the
// 3-D program).
#pragma once

#include <cstddef>
#include <vector>

#include "sinav/base/math.h"

namespace sinav {

// A directed line; the permitted half-plane lies to its left.
struct OrcaLine {
  Vec2 point;      // m/s
  Vec2 direction;  // unit
};

// A neighbour as the planning agent sees it.
struct OrcaNeighbor {
  Vec2 pos;                // m
  Vec2 vel;                // m/s, its current velocity
  double combined_radius;  // m, distance the centres must keep (radii + personal space + margin)
  double time_horizon;     // s, tau: how far ahead collisions with this neighbour are avoided
};

struct OrcaAgent {
  Vec2 pos;                  // m
  Vec2 vel;                  // m/s, current velocity
  Vec2 pref_vel;             // m/s, preferred velocity
  double max_speed = 1.0;    // m/s
  double cooperation = 0.5;  // share c of the avoidance this agent takes on
};

// Scratch buffers, one per thread; reused so the hot path does not allocate.
struct OrcaScratch {
  std::vector<OrcaLine> lines;
  std::vector<OrcaLine> projected;
};

// The ORCA half-plane that neighbour `other` induces for `self` (dt: the step used when the two
// already overlap, to resolve the overlap within one step).
OrcaLine orca_half_plane(const OrcaAgent& self, const OrcaNeighbor& other, double dt);

// The new velocity of `self` given its neighbours.
Vec2 orca_velocity(const OrcaAgent& self, const OrcaNeighbor* neighbors, size_t count, double dt,
                   OrcaScratch& scratch);

// The linear programs, exposed for tests. Both write the optimum to *result.
// 2-D program on the disc of `radius`: returns lines.size() on success, else the index of the
// first line that could not be satisfied (*result then holds the optimum up to that line).
// With direction_opt, opt is a unit direction to go as far as possible along.
size_t linear_program2(const std::vector<OrcaLine>& lines, double radius, Vec2 opt,
                       bool direction_opt, Vec2* result);
// 3-D fallback starting at begin_line: minimises the largest violation of any half-plane.
void linear_program3(const std::vector<OrcaLine>& lines, size_t begin_line, double radius,
                     Vec2* result, std::vector<OrcaLine>& projected);

}  // namespace sinav
