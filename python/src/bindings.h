// Shared pieces of the pybind11 module `sinav._sinav` (python/src/*.cc): config loading and the
// conversions of C++ results into Python dicts. See docs/python.md.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "sinav/config/experiment_config.h"
#include "sinav/env/env.h"

namespace sinav::py_bind {

namespace py = pybind11;

// A built-in scenario name, a scene file (.yaml with robot/humans) or an experiment config file
// (.yaml with scenario/sim/observation/... sections), with "key.path=value" overrides, read by the
// same strict reader as the CLI. Throws std::invalid_argument (ValueError) with its message.
ExperimentConfig load_config(const std::string& name_or_path,
                             const std::vector<std::string>& overrides);

// info dict of one step (mirrors StepInfo; StepInfo::episode is info["summary"]).
py::dict info_to_dict(const StepInfo& info);
py::dict ledger_to_dict(const EpisodeLedger& e);
py::dict world_to_dict(const World& w);
py::dict scene_to_dict(const Scene& s);

// A float32 array of `shape` copied from `data`.
py::array_t<float> copy_floats(const float* data, const std::vector<py::ssize_t>& shape);

// Checks that `action` converts to float32 with exactly `shape`; the message names both shapes.
py::array_t<float, py::array::c_style | py::array::forcecast> checked_action(
    const py::handle& action, const std::vector<py::ssize_t>& shape, const char* what);

void bind_config(py::module_& m);
void bind_env(py::module_& m);
void bind_vec_env(py::module_& m);
void bind_eval(py::module_& m);
void bind_policy(py::module_& m);
void bind_recordings(py::module_& m);

}  // namespace sinav::py_bind
