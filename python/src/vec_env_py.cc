// sinav._sinav.VecEnv: the C++ VecEnv with its buffers exposed as numpy views (EnvPool style).
// The views are made once; their data pointers are the C++ buffers, and each view holds a
// reference to the VecEnv object so the buffers outlive every array. step() releases the GIL.
#include <chrono>
#include <mutex>

#include "bindings.h"
#include "sinav/env/vec_env.h"

namespace sinav::py_bind {
namespace {

class PyVecEnv {
 public:
  PyVecEnv(const ExperimentConfig& config, int num_envs, uint64_t seed, int threads)
      : vec_(config.env, num_envs, seed, threads) {}

  void reset() {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    vec_.reset();
    started_ = true;
  }

  // Returns the indices of the envs whose episode ended in this step (they were reset already).
  py::list step(const py::handle& actions) {
    auto a = checked_action(actions, {vec_.num_envs(), Env::kActionSize}, "actions");
    {
      py::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(mutex_);
      if (!started_) throw std::logic_error("VecEnv.step called before reset");
      vec_.step(a.data());
    }
    py::list done;
    const uint8_t* term = vec_.terminated();
    const uint8_t* trunc = vec_.truncated();
    for (int i = 0; i < vec_.num_envs(); ++i) {
      if (term[i] | trunc[i]) done.append(i);
    }
    return done;
  }

  VecEnv& vec() { return vec_; }

 private:
  VecEnv vec_;
  bool started_ = false;
  std::mutex mutex_;
};

template <typename T>
py::array view(py::object owner, T* data, std::vector<py::ssize_t> shape, py::dtype dtype) {
  std::vector<py::ssize_t> strides(shape.size());
  py::ssize_t s = static_cast<py::ssize_t>(sizeof(T));
  for (size_t k = shape.size(); k-- > 0;) {
    strides[k] = s;
    s *= shape[k];
  }
  return py::array(dtype, shape, strides, data, owner);
}

py::dict views(py::object self) {
  PyVecEnv& p = self.cast<PyVecEnv&>();
  VecEnv& v = p.vec();
  const py::ssize_t n = v.num_envs(), h = v.max_humans(), row = v.row_size();
  const py::dtype f32 = py::dtype::of<float>(), boolean("bool");
  py::dict d;
  d["obs"] = view(self, v.observations(), {n, h, row}, f32);
  d["mask"] = view(self, v.masks(), {n, h}, f32);
  d["rewards"] = view(self, v.rewards(), {n}, f32);
  d["terminated"] = view(self, v.terminated(), {n}, boolean);  // uint8 0/1 is numpy's bool
  d["truncated"] = view(self, v.truncated(), {n}, boolean);
  d["final_obs"] = view(self, v.final_observations(), {n, h, row}, f32);
  d["final_mask"] = view(self, v.final_masks(), {n, h}, f32);
  return d;
}

// The C++ reference loop of the benchmark: the same VecEnv stepped with the same actions, no
// Python per step. Returns seconds for the stepping (reset excluded).
double bench_cpp_vec_env(const ExperimentConfig& config, int num_envs, uint64_t seed, int threads,
                         py::array_t<float, py::array::c_style | py::array::forcecast> actions) {
  if (actions.ndim() != 3 || actions.shape(1) != num_envs || actions.shape(2) != 2) {
    throw py::value_error("actions must have shape (steps, num_envs, 2)");
  }
  const float* a = actions.data();
  const py::ssize_t steps = actions.shape(0);
  py::gil_scoped_release nogil;
  VecEnv vec(config.env, num_envs, seed, threads);
  vec.reset();
  const auto t0 = std::chrono::steady_clock::now();
  for (py::ssize_t t = 0; t < steps; ++t) vec.step(a + t * num_envs * 2);
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(t1 - t0).count();
}

}  // namespace

void bind_vec_env(py::module_& m) {
  py::class_<PyVecEnv>(m, "VecEnv", "N C++ envs stepped together (use sinav.VecEnv).")
      .def(py::init<const ExperimentConfig&, int, uint64_t, int>(), py::arg("config"),
           py::arg("num_envs"), py::arg("seed"), py::arg("threads") = 1)
      .def("reset", &PyVecEnv::reset)
      .def("step", &PyVecEnv::step, py::arg("actions"))
      .def("_views", &views, "The numpy views onto the C++ buffers (made once by the wrapper).")
      .def_property_readonly("num_envs", [](PyVecEnv& p) { return p.vec().num_envs(); })
      .def_property_readonly("max_humans", [](PyVecEnv& p) { return p.vec().max_humans(); })
      .def_property_readonly("row_size", [](PyVecEnv& p) { return p.vec().row_size(); })
      .def("info", [](PyVecEnv& p, int i) {
        if (i < 0 || i >= p.vec().num_envs()) throw py::index_error("env index out of range");
        return info_to_dict(p.vec().info(i));
      }, py::arg("env"))
      .def("world", [](PyVecEnv& p, int i) {
        if (i < 0 || i >= p.vec().num_envs()) throw py::index_error("env index out of range");
        return world_to_dict(p.vec().env(i).world());
      }, py::arg("env"))
      .def("scene", [](PyVecEnv& p, int i) {
        if (i < 0 || i >= p.vec().num_envs()) throw py::index_error("env index out of range");
        return scene_to_dict(p.vec().env(i).scene());
      }, py::arg("env"))
      .def("_buffer_addresses", [](PyVecEnv& p) {
        py::dict d;
        d["obs"] = reinterpret_cast<uintptr_t>(p.vec().observations());
        d["mask"] = reinterpret_cast<uintptr_t>(p.vec().masks());
        d["rewards"] = reinterpret_cast<uintptr_t>(p.vec().rewards());
        d["terminated"] = reinterpret_cast<uintptr_t>(p.vec().terminated());
        d["truncated"] = reinterpret_cast<uintptr_t>(p.vec().truncated());
        d["final_obs"] = reinterpret_cast<uintptr_t>(p.vec().final_observations());
        d["final_mask"] = reinterpret_cast<uintptr_t>(p.vec().final_masks());
        return d;
      }, "Addresses of the C++ buffers (for the zero-copy test).");

  m.def("_bench_cpp_vec_env", &bench_cpp_vec_env, py::arg("config"), py::arg("num_envs"),
        py::arg("seed"), py::arg("threads"), py::arg("actions"),
        "C++ reference loop: seconds to step a VecEnv through (steps, num_envs, 2) actions.");
}

}  // namespace sinav::py_bind
