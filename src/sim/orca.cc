#include "sinav/sim/orca.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace sinav {
namespace {

constexpr double kEpsilon = 1e-9;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// linear_program3 moves a bisector's point nearer the origin when it lies beyond 1e4 speed-disc
// radii: the cancellation error, ~abs_sq(point) * 1e-16, is ~1e-8 m/s there and grows beyond.
// Rarely reached: no output changed in 7e5 ORCA steps of simulate runs of the built-in scenes.
constexpr double kFarPointSq = 1e8;

// mask ? a : b for an all-ones or all-zeros mask, without a branch.
inline double select(uint64_t mask, double a, double b) {
  uint64_t ua, ub;
  std::memcpy(&ua, &a, sizeof ua);
  std::memcpy(&ub, &b, sizeof ub);
  const uint64_t r = (ua & mask) | (ub & ~mask);
  double out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

// Optimises on the line lines[line_no] subject to lines[0..line_no) and the speed disc.
bool linear_program1(const std::vector<OrcaLine>& lines, size_t line_no, double radius, Vec2 opt,
                     bool direction_opt, Vec2* result) {
  const OrcaLine& line = lines[line_no];
  const double dot_product = dot(line.point, line.direction);
  const double discriminant = dot_product * dot_product + radius * radius - abs_sq(line.point);
  // The line misses the speed disc.
  if (discriminant < 0.0) return false;
  const double sqrt_discriminant = std::sqrt(discriminant);
  double t_left = -dot_product - sqrt_discriminant;
  double t_right = -dot_product + sqrt_discriminant;

  for (size_t i = 0; i < line_no; ++i) {
    const double denominator = det(line.direction, lines[i].direction);
    const double numerator = det(lines[i].direction, line.point - lines[i].point);
    if (std::fabs(denominator) <= kEpsilon) {
      // Parallel lines: either line_no lies wholly outside line i, or line i adds nothing.
      if (numerator < 0.0) return false;
      continue;
    }
    const double t = numerator / denominator;
    // denominator > 0: line i bounds line_no on the right; < 0: on the left. Written as selects
    // (the sign is unpredictable); t_left only grows and t_right only shrinks, so testing
    // t_left > t_right once after the loop gives the same answer as testing it every time.
    const uint64_t right = denominator >= 0.0 ? ~uint64_t{0} : uint64_t{0};
    t_right = std::min(t_right, select(right, t, kInfinity));
    t_left = std::max(t_left, select(right, -kInfinity, t));
  }
  if (t_left > t_right) return false;

  if (direction_opt) {
    // Go as far as possible along the optimisation direction.
    *result = line.point + (dot(opt, line.direction) > 0.0 ? t_right : t_left) * line.direction;
  } else {
    // Project the optimum onto the feasible interval of the line.
    const double t = dot(line.direction, opt - line.point);
    *result = line.point + std::clamp(t, t_left, t_right) * line.direction;
  }
  return true;
}

// The half-plane of one neighbour (inv_tau = 1 / time_horizon, inv_dt = 1 / dt).
inline OrcaLine half_plane(const OrcaAgent& self, const OrcaNeighbor& other, double inv_tau,
                           double inv_dt) {
  const Vec2 rel_pos = other.pos - self.pos;
  const Vec2 rel_vel = self.vel - other.vel;
  const double dist_sq = abs_sq(rel_pos);
  const double r = other.combined_radius;
  const double r_sq = r * r;

  OrcaLine line;
  Vec2 u;
  if (dist_sq > r_sq) {
    // No overlap yet: the velocity obstacle is a cone truncated by a disc at time_horizon.
    const Vec2 w = rel_vel - inv_tau * rel_pos;  // from the cut-off disc's centre to rel_vel
    const double w_len_sq = abs_sq(w);
    const double dot1 = dot(w, rel_pos);
    if (dot1 < 0.0 && dot1 * dot1 > r_sq * w_len_sq) {
      // Closest boundary point is on the cut-off circle.
      const double w_len = std::sqrt(w_len_sq);
      const Vec2 unit_w = w * (1.0 / w_len);
      line.direction = {unit_w.y, -unit_w.x};
      u = (r * inv_tau - w_len) * unit_w;
    } else {
      // Closest boundary point is on one of the cone's legs.
      const double leg = std::sqrt(dist_sq - r_sq);
      const double inv_dist_sq = 1.0 / dist_sq;
      if (det(rel_pos, w) > 0.0) {
        // Project on the left leg.
        line.direction =
            Vec2{rel_pos.x * leg - rel_pos.y * r, rel_pos.x * r + rel_pos.y * leg} * inv_dist_sq;
      } else {
        // Project on the right leg.
        line.direction =
            -Vec2{rel_pos.x * leg + rel_pos.y * r, -rel_pos.x * r + rel_pos.y * leg} * inv_dist_sq;
      }
      u = dot(rel_vel, line.direction) * line.direction - rel_vel;
    }
  } else {
    // Already overlapping: leave the overlap within one time step (cut-off disc at dt).
    const Vec2 w = rel_vel - inv_dt * rel_pos;
    const double w_len = norm(w);
    // Coincident centres with equal velocities leave no direction; pick a fixed one.
    const Vec2 unit_w = w_len > 0.0 ? w * (1.0 / w_len) : Vec2{1.0, 0.0};
    line.direction = {unit_w.y, -unit_w.x};
    u = (r * inv_dt - w_len) * unit_w;
  }
  line.point = self.vel + self.cooperation * u;
  return line;
}

}  // namespace

size_t linear_program2(const std::vector<OrcaLine>& lines, double radius, Vec2 opt,
                       bool direction_opt, Vec2* result) {
  if (direction_opt) {
    *result = opt * radius;  // opt is a unit vector: the optimum is on the disc's rim
  } else if (abs_sq(opt) > radius * radius) {
    *result = normalized(opt) * radius;  // the optimum outside the disc: its closest rim point
  } else {
    *result = opt;  // the optimum inside the disc
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    // The current result violates line i: the new optimum lies on line i.
    if (det(lines[i].direction, lines[i].point - *result) > 0.0) {
      const Vec2 previous = *result;
      if (!linear_program1(lines, i, radius, opt, direction_opt, result)) {
        *result = previous;
        return i;
      }
    }
  }
  return lines.size();
}

void linear_program3(const std::vector<OrcaLine>& lines, size_t begin_line, double radius,
                     Vec2* result, std::vector<OrcaLine>& projected) {
  double distance = 0.0;  // the largest violation so far
  for (size_t i = begin_line; i < lines.size(); ++i) {
    // Only lines violated by more than the current worst violation change the result.
    if (det(lines[i].direction, lines[i].point - *result) <= distance) continue;
    // Project lines 0..i onto line i: the bisectors of each pair, along which both are violated
    // equally.
    projected.clear();
    for (size_t j = 0; j < i; ++j) {
      OrcaLine line;
      const double determinant = det(lines[i].direction, lines[j].direction);
      if (std::fabs(determinant) <= kEpsilon) {
        // Parallel and same direction: line j is implied by line i.
        if (dot(lines[i].direction, lines[j].direction) > 0.0) continue;
        // Parallel and opposite: the bisector is the midline.
        line.point = 0.5 * (lines[i].point + lines[j].point);
      } else {
        line.point = lines[i].point +
                     (det(lines[j].direction, lines[i].point - lines[j].point) / determinant) *
                         lines[i].direction;
      }
      line.direction = normalized(lines[j].direction - lines[i].direction);
      // Nearly antiparallel lines meet far outside the speed disc (|t| ~ 1 / determinant; 8.6e4
      // m/s in a found case). linear_program1 would then intersect the bisector with the disc as
      // dot^2 + radius^2 - abs_sq(point), differences of numbers ~|point|^2 that lose ~1e-6 m/s to
      // cancellation although the answer is well conditioned. Slide the point along the bisector
      // to its foot nearest the origin: the same line, and the cancellation happens once, at
      // ulp(|point|). Only far points are moved, so ordinary steps keep their bits.
      if (abs_sq(line.point) > kFarPointSq * radius * radius) {
        line.point = line.point - dot(line.point, line.direction) * line.direction;
      }
      projected.push_back(line);
    }
    const Vec2 previous = *result;
    // Move as far as possible into line i's permitted side, along its normal.
    const Vec2 inward{-lines[i].direction.y, lines[i].direction.x};
    if (linear_program2(projected, radius, inward, true, result) < projected.size()) {
      // Should not happen: the result is on the rim of the projected feasible region already.
      // Floating-point error can land here; keep the previous result.
      *result = previous;
    }
    distance = det(lines[i].direction, lines[i].point - *result);
  }
}

OrcaLine orca_half_plane(const OrcaAgent& self, const OrcaNeighbor& other, double dt) {
  return half_plane(self, other, 1.0 / other.time_horizon, 1.0 / dt);
}

Vec2 orca_velocity(const OrcaAgent& self, const OrcaNeighbor* neighbors, size_t count, double dt,
                   OrcaScratch& scratch) {
  std::vector<OrcaLine>& lines = scratch.lines;
  lines.clear();
  // c = 0 ignores others entirely (a half-plane through v_i would still constrain it).
  if (self.cooperation <= 0.0) count = 0;
  lines.resize(count);
  const double inv_dt = 1.0 / dt;
  for (size_t k = 0; k < count; ++k) {
    lines[k] = half_plane(self, neighbors[k], 1.0 / neighbors[k].time_horizon, inv_dt);
  }
  Vec2 result;
  const size_t failed = linear_program2(lines, self.max_speed, self.pref_vel, false, &result);
  if (failed < lines.size()) {
    linear_program3(lines, failed, self.max_speed, &result, scratch.projected);
  }
  return result;
}

}  // namespace sinav
