// The recorded pedestrians as the C++ reads them (io/eth_ucy.h), for Python's analyses
// (scripts/recorded_contacts.py, scripts/prediction_error.py), and the planners' constants
// (plan/prediction.h): one reader and one time base, not a copy of them.
#include <pybind11/numpy.h>

#include "bindings.h"
#include "sinav/io/eth_ucy.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/plan/crossing_search.h"
#include "sinav/plan/prediction.h"
#include "sinav/plan/safety_shield.h"

namespace sinav::py_bind {
namespace {

py::dict recording_to_dict(const Recording& r) {
  py::list people;
  for (const RecordedPerson& p : r.people) {
    py::array_t<double> points({static_cast<py::ssize_t>(p.points.size()), py::ssize_t{2}});
    auto out = points.mutable_unchecked<2>();
    for (size_t k = 0; k < p.points.size(); ++k) {
      out(k, 0) = p.points[k].x;
      out(k, 1) = p.points[k].y;
    }
    py::dict d;
    d["id"] = p.id;
    d["first_frame"] = p.first_frame;
    d["points"] = points;
    d["walk_in"] = p.walk_in;
    d["walk_out"] = p.walk_out;
    people.append(d);
  }
  py::dict d;
  d["name"] = r.name;
  d["frame_step"] = r.frame_step;
  d["seconds_per_frame"] = r.seconds_per_frame;
  d["annotation_seconds"] = static_cast<double>(r.frame_step) * r.seconds_per_frame;
  d["max_people_in_frame"] = r.max_people_in_frame;
  d["people"] = people;
  return d;
}

// The recordings of a recorded scene, with walks beyond the view of `walks_beyond_view` seconds.
py::list recordings_of(const std::string& scene, double walks_beyond_view) {
  ScenarioSpec spec = named_scenario(scene);
  if (!std::holds_alternative<RecordedScene>(spec.kind)) {
    throw py::value_error("'" + scene + "' is not a recorded scene (one of " +
                          join_names(recorded_scene_names()) + ")");
  }
  set_walks_beyond_view(spec, walks_beyond_view);
  py::list out;
  for (const auto& r : std::get<RecordedScene>(spec.kind).recordings) {
    out.append(recording_to_dict(*r));
  }
  return out;
}

py::dict planner_constants() {
  py::dict d;
  d["dt"] = SimConfig{}.dt;
  d["plan_clearance"] = kPlanClearance;
  d["predict_clearance_growth"] = kPredictClearanceGrowth;
  d["predict_horizon"] = kPredictHorizon;
  d["unseen_walker_speed"] = kUnseenWalkerSpeed;
  d["shield_test_horizon"] = kShieldTestHorizon;
  d["shield_policy_hold"] = kShieldPolicyHoldSeconds;
  return d;
}

}  // namespace

void bind_recordings(py::module_& m) {
  m.def(
      "recorded_scene_names", [] { return recorded_scene_names(); },
      "eth, hotel, univ, zara1, zara2, then the same with _reactive.");
  m.def("recordings", &recordings_of, py::arg("scene"), py::arg("walks_beyond_view") = 0.0,
        "The recordings of a recorded scene as sinav reads them (data/eth_ucy/, or "
        "$SINAV_DATA_DIR/eth_ucy/): one dict per file, {name, frame_step, seconds_per_frame, "
        "annotation_seconds, max_people_in_frame, people: [{id, first_frame, points (n, 2) m, "
        "walk_in, walk_out}]}; person p is at points[k] at frame first_frame + k frame_step. "
        "walks_beyond_view (s): the walks in from and on beyond the camera's view "
        "(scenario.walks_beyond_view; 0: the files as they are).");
  m.def("planner_constants", &planner_constants,
        "The planners' and the shield's constants (docs/recorded.md): dt (sim.dt's default, s), "
        "plan_clearance (m), predict_clearance_growth (m/s), predict_horizon (s), "
        "unseen_walker_speed (m/s), shield_test_horizon (s), shield_policy_hold (s).");
}

}  // namespace sinav::py_bind
