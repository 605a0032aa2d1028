// Config loading for Python (sinav.make / sinav.VecEnv / sinav.load_config) and the conversions
// shared by the env bindings.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "bindings.h"
#include "sinav/base/rng.h"
#include "sinav/env/scenario.h"
#include "sinav/env/vec_env.h"
#include "sinav/io/config_yaml.h"
#include "sinav/io/scenario_catalogue.h"
#include "sinav/io/scenario_yaml.h"

namespace sinav::py_bind {

ExperimentConfig load_config(const std::string& name_or_path,
                             const std::vector<std::string>& overrides) {
  if (is_scene_path(name_or_path)) {
    if (!std::filesystem::exists(name_or_path)) {
      throw std::invalid_argument(name_or_path + ": no such file (expected a built-in scenario " +
                                  "name, a scene file or an experiment config)");
    }
    if (!is_scene_file(name_or_path)) return load_experiment_config(name_or_path, overrides);
  }
  // A built-in name or a scene file: the defaults plus scenario.name, through the strict reader.
  std::string name = name_or_path;
  if (is_scene_path(name)) name = std::filesystem::absolute(name).lexically_normal().string();
  std::vector<std::string> all{scenario_name_override(name)};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return parse_experiment_config("", "sinav.make", all);
}

py::array_t<float> copy_floats(const float* data, const std::vector<py::ssize_t>& shape) {
  py::array_t<float> out(shape);
  std::copy(data, data + out.size(), out.mutable_data());
  return out;
}

namespace {

// `a` as the array of `shape` (ValueError naming `what` otherwise); null `a` means not an array.
template <typename Array>
void check_action_shape(const Array& a, const py::handle& action,
                        const std::vector<py::ssize_t>& shape, const char* what) {
  if (!a) {
    throw py::value_error(std::string(what) + " must be a float array of shape " +
                          py::repr(py::tuple(py::cast(shape))).cast<std::string>() + ", got " +
                          py::repr(action.get_type()).cast<std::string>());
  }
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (size_t k = 0; ok && k < shape.size(); ++k) ok = a.shape(k) == shape[k];
  if (!ok) {
    std::vector<py::ssize_t> got(a.shape(), a.shape() + a.ndim());
    throw py::value_error(std::string(what) + " has shape " +
                          py::repr(py::tuple(py::cast(got))).cast<std::string>() + ", expected " +
                          py::repr(py::tuple(py::cast(shape))).cast<std::string>());
  }
}

template <typename Array>
Array ensure_array(const py::handle& action) {
  try {
    return Array::ensure(action);
  } catch (const py::error_already_set&) {
    return Array();
  }
}

}  // namespace

py::array_t<float, py::array::c_style | py::array::forcecast> checked_action(
    const py::handle& action, const std::vector<py::ssize_t>& shape, const char* what) {
  using Arr = py::array_t<float, py::array::c_style | py::array::forcecast>;
  if (py::isinstance<py::array_t<float>>(action)) {
    // float32 already: used as it is (no copy when C-contiguous); it cannot hold a value that
    // the cast below would turn into inf.
    Arr a = ensure_array<Arr>(action);
    check_action_shape(a, action, shape, what);
    return a;
  }
  // Anything else (float64, ints, lists) is read as float64 and cast after clipping: finite
  // values are clipped to [-1, 1] by the env anyway (SPEC §3), and a float64 of 1e300 cast first
  // would become inf and be rejected as "not finite". NaN and +-inf stay what they are and are
  // rejected (or zeroed) by the env.
  using Arr64 = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Arr64 d = ensure_array<Arr64>(action);
  check_action_shape(d, action, shape, what);
  Arr a(shape);
  float* out = a.mutable_data();
  for (py::ssize_t i = 0; i < d.size(); ++i) {
    const double v = d.data()[i];
    out[i] = static_cast<float>(std::isfinite(v) ? std::clamp(v, -1.0, 1.0) : v);
  }
  return a;
}

py::object ledger_value(EpisodeEnd end) { return py::cast(episode_end_name(end)); }
template <typename T>
py::object ledger_value(const T& v) {
  return py::cast(v);
}

py::dict ledger_to_dict(const EpisodeLedger& e) {
  py::dict d;
#define SINAV_MEMBER(type, member, name) d[#name] = ledger_value(e.member);
  SINAV_EPISODE_LEDGER_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
  return d;
}

py::dict info_to_dict(const StepInfo& info) {
  py::dict reward;
  reward["terminal"] = info.reward.terminal;
  reward["progress"] = info.reward.progress;
  reward["time"] = info.reward.time;
  reward["social"] = info.reward.social;
  reward["velocity"] = info.reward.velocity;
  reward["proxemic"] = info.reward.proxemic;
  reward["humans_in_range"] = info.reward.humans_in_range;
  reward["total"] = info.reward.total;
  py::dict events;
  events["robot_collisions"] = py::cast(info.events.robot_collisions);
  events["robot_violations"] = py::cast(info.events.robot_violations);
  events["robot_entries"] = py::cast(info.events.robot_entries);
  events["human_collisions"] = info.events.human_collisions;
  events["human_violations"] = info.events.human_violations;
  events["robot_at_goal"] = info.events.robot_at_goal;
  events["min_robot_surface"] = info.events.min_robot_surface;
  py::dict d;
  d["reward"] = reward;
  d["events"] = events;
  d["end"] = episode_end_name(info.end);
  d["is_success"] = info.end == EpisodeEnd::kSuccess;
  d["invalid_action_components"] = info.invalid_action_components;
  // "summary", not "episode": Gymnasium's RecordEpisodeStatistics owns info["episode"].
  d["summary"] = ledger_to_dict(info.episode);
  return d;
}

namespace {
py::array_t<double> vec2_column(const std::vector<Vec2>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
  auto r = out.mutable_unchecked<2>();
  for (size_t i = 0; i < v.size(); ++i) {
    r(i, 0) = v[i].x;
    r(i, 1) = v[i].y;
  }
  return out;
}
}  // namespace

py::dict world_to_dict(const World& w) {
  py::dict d;
  d["time"] = w.time;
  d["step"] = w.step;
  d["pos"] = vec2_column(w.pos);
  d["vel"] = vec2_column(w.vel);
  d["at_goal"] = py::array_t<uint8_t>(static_cast<py::ssize_t>(w.at_goal.size()), w.at_goal.data())
                     .attr("astype")("bool");
  d["path_length"] = py::array_t<double>(static_cast<py::ssize_t>(w.path_length.size()),
                                         w.path_length.data());
  d["arrival_time"] = py::array_t<double>(static_cast<py::ssize_t>(w.arrival_time.size()),
                                          w.arrival_time.data());
  d["robot_heading"] = w.robot_heading;
  d["hash"] = hash_world(w);
  return d;
}

py::dict scene_to_dict(const Scene& s) {
  py::list agents;
  for (const AgentParams& a : s.agents) {
    py::dict d;
    d["start"] = py::make_tuple(a.start.x, a.start.y);
    d["goal"] = py::make_tuple(a.goal.x, a.goal.y);
    d["radius"] = a.radius;
    d["v_pref"] = a.v_pref;
    d["cooperation"] = a.cooperation;
    d["r_prox"] = a.r_prox;
    d["start_heading"] = a.start_heading;
    d["policy"] = a.policy == HumanPolicy::kOrca ? "orca" : "static";
    agents.append(d);
  }
  py::dict d;
  d["name"] = s.name;
  d["dt"] = s.config.dt;
  d["time_limit"] = s.time_limit;
  d["agents"] = agents;
  return d;
}

void bind_config(py::module_& m) {
  py::class_<ExperimentConfig>(m, "Config",
                               "A validated experiment config (env + policy + ppo + train).")
      .def_property_readonly("scenario", [](const ExperimentConfig& c) { return c.env.scenario.name; })
      .def_property_readonly("num_humans",
                             [](const ExperimentConfig& c) { return scenario_num_humans(c.env.scenario); })
      .def_property_readonly("history", [](const ExperimentConfig& c) { return c.env.observation.history; })
      .def_property_readonly("max_humans",
                             [](const ExperimentConfig& c) { return c.env.observation.max_humans; })
      .def_property_readonly("row_size",
                             [](const ExperimentConfig& c) { return c.env.observation.row_size(); })
      .def_property_readonly("frame",
                             [](const ExperimentConfig& c) {
                               return std::string(observation_frame_name(c.env.observation.frame));
                             })
      .def_property_readonly("reward_model",
                             [](const ExperimentConfig& c) { return reward_model_name(c.env.reward_model); })
      .def_property_readonly("dt", [](const ExperimentConfig& c) { return c.env.scenario.sim.dt; })
      .def_property_readonly("train_num_envs", [](const ExperimentConfig& c) { return c.train.num_envs; })
      .def_property_readonly("train_seed", [](const ExperimentConfig& c) { return c.train.seed; })
      .def("to_yaml", [](const ExperimentConfig& c) { return experiment_config_to_yaml(c); },
           "The fully resolved config as YAML (what `sinav config` prints).")
      // Read-only from Python, so a copy may be the object itself: Gymnasium deep-copies the
      // kwargs of gymnasium.make (a Config among them) whenever it makes an env again.
      .def("__copy__", [](const py::object& self) { return self; })
      .def("__deepcopy__", [](const py::object& self, const py::dict&) { return self; })
      .def("__repr__", [](const ExperimentConfig& c) {
        return "<sinav.Config scenario=" + c.env.scenario.name +
               " humans=" + std::to_string(scenario_num_humans(c.env.scenario)) +
               " history=" + std::to_string(c.env.observation.history) +
               " max_humans=" + std::to_string(c.env.observation.max_humans) +
               " reward_model=" + reward_model_name(c.env.reward_model) + ">";
      });

  m.def("load_config", &load_config, py::arg("name_or_path"),
        py::arg("overrides") = std::vector<std::string>{},
        "Reads a built-in scenario name, a scene file or an experiment config with 'key.path=value' "
        "overrides (strict: ValueError with the reader's message).");
  m.def("scenario_names", [] { return scenario_names(); });
  m.def("reward_model_names", [] { return reward_model_names().names(); });
  m.def("mix_seed", &mix_seed, py::arg("seed"), py::arg("stream"),
        "The seed of episode `stream` of seed stream `seed` (as the C++ VecEnv and evaluator use).");
  m.def("vec_env_seed", &vec_env_seed, py::arg("seed"), py::arg("index"),
        "The seed stream of env `index` of a VecEnv seeded `seed` (`seed` itself for env 0).");
}

}  // namespace sinav::py_bind
