// The convex hull of a point set, and how deep a point lies in it (the recorded scenes' areas,
// docs/recorded.md).
#pragma once

#include <vector>

#include "sinav/base/math.h"

namespace sinav {

// The hull's corners, counter-clockwise, without collinear points (Andrew's monotone chain);
// fewer than 3 corners when the points are all on one line.
std::vector<Vec2> convex_hull(std::vector<Vec2> points);

// The distance from q to the nearest edge's line, positive inside the hull, negative outside
// (there its magnitude is at most the distance to the hull). The hull has 3 corners at least.
double depth_in_hull(const std::vector<Vec2>& hull, Vec2 q);

}  // namespace sinav
