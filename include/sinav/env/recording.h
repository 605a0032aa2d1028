// Recorded pedestrians (ETH/UCY; docs/scenarios.md): each person's positions at the recording's
// annotated frames. io/eth_ucy.h reads them; the recorded scenarios (env/scenario.h) draw their
// episodes from them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sinav/base/math.h"

namespace sinav {

struct RecordedPerson {
  int64_t id = 0;
  int64_t first_frame = 0;   // the frame of points[0]
  std::vector<Vec2> points;  // m, one per frame_step frames (the track is contiguous)
  // points[0, walk_in) and the last walk_out points are not annotated: the walk from beyond the
  // camera's view and on beyond it (with_walks_beyond_view).
  int walk_in = 0;
  int walk_out = 0;
};

struct Recording {
  std::string name;                    // the file's stem, e.g. biwi_eth
  int64_t frame_step = 10;             // frames between two annotations of a person
  double seconds_per_frame = 0.04;     // 0.4 s per 10 frames (biwi_eth: 2/3 s)
  std::vector<RecordedPerson> people;  // by first frame, then id
  int64_t annotated_frames = 0;        // distinct frames with anybody in them
  int max_people_in_frame = 0;
  // The convex hull of every annotated position (counter-clockwise): the part of the scene the
  // annotators saw, outside which nobody is ever recorded.
  std::vector<Vec2> area;

  double time_of(int64_t frame) const { return static_cast<double>(frame) * seconds_per_frame; }
  double first_time(const RecordedPerson& p) const { return time_of(p.first_frame); }
  double last_time(const RecordedPerson& p) const {
    return time_of(p.first_frame + frame_step * (static_cast<int64_t>(p.points.size()) - 1));
  }
};

// Puts people in Recording::people's order: by first frame, then id.
void sort_people(std::vector<RecordedPerson>* people);

// The recording with everyone who enters the view at its edge walking in from beyond it, and
// everyone who leaves there walking on, for `seconds` (rounded to whole annotation intervals,
// halves up) at their velocity at the edge (docs/recorded.md): nobody is annotated beyond the
// camera's view, where the robot may drive. A person is extended at its start when its first
// point lies less than `edge_band` inside the area, it walks (0.2 m/s at least over its first
// three annotation intervals) and the walk ends outside the area; likewise at its end.
// max_people_in_frame counts the walks.
Recording with_walks_beyond_view(const Recording& rec, double seconds, double edge_band);

// Where person p is at time t (s), linear between its annotated frames (docs/scenarios.md);
// t must lie within [first_time(p), last_time(p)].
Vec2 recorded_position(const Recording& r, const RecordedPerson& p, double t);

}  // namespace sinav
