// Andrew's monotone chain and the depth of a point in a convex polygon.
#include "sinav/base/convex_hull.h"

#include <algorithm>

namespace sinav {

std::vector<Vec2> convex_hull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](Vec2 a, Vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  size_t k = 0;
  // Lower chain left to right, then upper chain right to left; a corner that does not turn
  // left is dropped.
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && det(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && det(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

double depth_in_hull(const std::vector<Vec2>& hull, Vec2 q) {
  double depth = 1e300;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], e = hull[(i + 1) % hull.size()] - a;
    depth = std::min(depth, det(e, q - a) / norm(e));  // left of a counter-clockwise edge: inside
  }
  return depth;
}

}  // namespace sinav
