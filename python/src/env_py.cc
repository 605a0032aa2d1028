// sinav._sinav.Env: one C++ Env with its own observation buffers. Observations are returned as
// fresh numpy arrays (a single env is for users who keep observations around); the GIL is
// released while the C++ step runs. The Gymnasium-style API (seeding streams, spaces, render
// mode) lives in python/sinav/env.py.
#include <mutex>
#include <stdexcept>

#include "bindings.h"
#include "sinav/eval/record.h"
#ifdef SINAV_PY_HAS_VIZ
#include "sinav/viz/figure.h"
#endif

namespace sinav::py_bind {
namespace {

class PyEnv {
 public:
  PyEnv(const ExperimentConfig& config, bool record)
      : env_(config.env), record_(record), obs_(env_.obs_size()), mask_(env_.max_humans()) {}

  py::tuple reset(uint64_t scene_seed) {
    {
      py::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(mutex_);
      env_.reset(scene_seed, obs_.data(), mask_.data());
      start_record();
    }
    return py::make_tuple(observation(), info_to_dict(env_.info()));
  }

  py::tuple step(const py::handle& action) {
    auto a = checked_action(action, {Env::kActionSize}, "action");
    StepResult r;
    {
      py::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(mutex_);
      if (!started_) throw std::logic_error("step called before reset");
      r = env_.step(a.data(), obs_.data(), mask_.data());
      if (record_) {
        RecordedStep s;
        s.world = env_.world();
        s.robot_violations = env_.info().events.robot_violations;
        record_data_.steps.push_back(std::move(s));
        record_data_.end = env_.info().end;
      }
    }
    return py::make_tuple(observation(), r.reward, r.terminated, r.truncated,
                          info_to_dict(env_.info()));
  }

  py::array_t<uint8_t> render(int width, int height) const {
#ifdef SINAV_PY_HAS_VIZ
    if (!record_) throw std::logic_error("render() needs the env made with render_mode='rgb_array'");
    if (record_data_.steps.empty()) throw std::logic_error("render() called before reset");
    std::vector<uint8_t> rgb = render_rgb(record_data_, static_cast<int>(record_data_.steps.size()) - 1,
                                          width, height);
    py::array_t<uint8_t> out({static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width),
                              py::ssize_t{3}});
    std::copy(rgb.begin(), rgb.end(), out.mutable_data());
    return out;
#else
    (void)width;
    (void)height;
    PyErr_SetString(PyExc_NotImplementedError,
                    "render() needs the figure renderer (sinav_viz), which this build of sinav "
                    "does not include");
    throw py::error_already_set();
#endif
  }

  const Env& env() const { return env_; }

 private:
  void start_record() {
    started_ = true;
    if (!record_) return;
    record_data_ = EpisodeRecord{};
    record_data_.scene = env_.scene();
    record_data_.policy = "python";
    RecordedStep s;
    s.world = env_.world();
    record_data_.steps.push_back(std::move(s));
  }

  py::dict observation() const {
    const py::ssize_t h = env_.max_humans(), row = env_.row_size();
    py::dict d;
    d["obs"] = copy_floats(obs_.data(), {h, row});
    d["mask"] = copy_floats(mask_.data(), {h});
    return d;
  }

  Env env_;
  bool record_ = false;
  bool started_ = false;
  std::vector<float> obs_, mask_;
  EpisodeRecord record_data_;
  std::mutex mutex_;
};

// The C++ reference for the trajectory tests: one episode of the C++ Env with given actions,
// no Python in the loop. Stops early when the episode ends.
py::dict rollout_cpp(const ExperimentConfig& config, uint64_t scene_seed,
                     py::array_t<float, py::array::c_style | py::array::forcecast> actions) {
  if (actions.ndim() != 2 || actions.shape(1) != Env::kActionSize) {
    throw py::value_error("actions must have shape (T, 2)");
  }
  Env env(config.env);
  const py::ssize_t steps = actions.shape(0), h = env.max_humans(), row = env.row_size();
  py::array_t<float> obs({steps + 1, h, row}), mask({steps + 1, h});
  py::array_t<double> rewards(steps);
  py::array_t<uint64_t> hashes(steps + 1);
  py::ssize_t taken = 0;
  {
    float* o = obs.mutable_data();
    float* m = mask.mutable_data();
    double* rw = rewards.mutable_data();
    uint64_t* hs = hashes.mutable_data();
    const float* a = actions.data();
    py::gil_scoped_release nogil;
    env.reset(scene_seed, o, m);
    hs[0] = hash_world(env.world());
    while (taken < steps && !env.done()) {
      const StepResult r = env.step(a + 2 * taken, o + (taken + 1) * h * row, m + (taken + 1) * h);
      rw[taken] = r.reward;
      ++taken;
      hs[taken] = hash_world(env.world());
    }
  }
  py::dict d;
  py::slice obs_part(0, taken + 1, 1), step_part(0, taken, 1);
  d["obs"] = obs[obs_part];
  d["mask"] = mask[obs_part];
  d["rewards"] = rewards[step_part];
  d["hashes"] = hashes[obs_part];
  d["steps"] = taken;
  d["end"] = episode_end_name(env.info().end);
  d["summary"] = ledger_to_dict(env.info().episode);
  return d;
}

}  // namespace

void bind_env(py::module_& m) {
  py::class_<PyEnv>(m, "Env", "One C++ environment (use sinav.make for the Gymnasium-style API).")
      .def(py::init<const ExperimentConfig&, bool>(), py::arg("config"), py::arg("record") = false)
      .def("reset", &PyEnv::reset, py::arg("scene_seed"),
           "Draws the scene of `scene_seed` (raw, not a stream) -> (obs dict, info).")
      .def("step", &PyEnv::step, py::arg("action"),
           "Steps with a normalised action (2,) in [-1, 1] -> (obs, reward, terminated, truncated, info).")
      .def("render", &PyEnv::render, py::arg("width"), py::arg("height"))
      .def_property_readonly("obs_size", [](const PyEnv& e) { return e.env().obs_size(); })
      .def_property_readonly("max_humans", [](const PyEnv& e) { return e.env().max_humans(); })
      .def_property_readonly("row_size", [](const PyEnv& e) { return e.env().row_size(); })
      .def_property_readonly("done", [](const PyEnv& e) { return e.env().done(); })
      .def("info", [](const PyEnv& e) { return info_to_dict(e.env().info()); })
      .def("world", [](const PyEnv& e) { return world_to_dict(e.env().world()); })
      .def("scene", [](const PyEnv& e) { return scene_to_dict(e.env().scene()); })
      .def("world_hash", [](const PyEnv& e) { return hash_world(e.env().world()); });

  m.def("_rollout_cpp", &rollout_cpp, py::arg("config"), py::arg("scene_seed"), py::arg("actions"),
        "C++ reference: one episode of the C++ Env with the given (T, 2) actions.");
}

}  // namespace sinav::py_bind
