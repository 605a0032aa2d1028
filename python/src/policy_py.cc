// sinav._sinav.PolicyRunner: the C++ inference of `sinav eval` (include/sinav/policy_runner.h;
// fused or TorchScript), for comparing it with torch.jit.load in Python; and export_policy, the
// writer of model.pt for networks trained in Python (sinav.sb3.export). Built only when sinav_rl
// (libtorch) exists; sinav.features()["policy_runner"] reports it.
#include "bindings.h"

#include <cmath>

#ifdef SINAV_PY_HAS_RL
#include "sinav/rl/policy_export.h"
#include "sinav/rl/policy_file.h"
#endif

namespace sinav::py_bind {

void bind_policy(py::module_& m) {
#ifdef SINAV_PY_HAS_RL
  py::class_<PolicyRunner, std::shared_ptr<PolicyRunner>>(m, "PolicyRunner",
                                                          "A model.pt loaded by the C++ side.")
      .def(py::init([](const std::string& path, const std::string& inference) {
             return std::shared_ptr<PolicyRunner>(
                 load_policy_runner(path, policy_inference_names().parse(inference)));
           }),
           py::arg("path"), py::arg("inference") = "fused",
           "inference: 'fused' (src/nn, as in training) or 'torchscript' (libtorch, the "
           "reference); the actions agree to ~1e-6")
      .def_property_readonly("inference", &PolicyRunner::inference,
                             "'fused' or 'torchscript': which implementation acts")
      .def_property_readonly(
          "info",
          [](const PolicyRunner& r) {
            const PolicyModelInfo& i = r.info();
            py::dict d;  // the model file's attributes, by their names in the file
            auto value = [](const auto& v) { return py::cast(v); };
            auto frame = [](ObservationFrame f) { return py::cast(observation_frame_name(f)); };
            auto cues = [](const ObservationConfig& o) { return py::cast(observation_cues(o)); };
#define SINAV_PUT(kind, name, member, hashed, lo, hi) \
  d[#name] = SINAV_PY_##kind(i.member);
#define SINAV_PY_int value
#define SINAV_PY_bool value
#define SINAV_PY_string value
#define SINAV_PY_frame frame
#define SINAV_PY_cues cues
            SINAV_POLICY_MODEL_ATTRIBUTES(SINAV_PUT)
#undef SINAV_PY_int
#undef SINAV_PY_bool
#undef SINAV_PY_string
#undef SINAV_PY_frame
#undef SINAV_PY_cues
#undef SINAV_PUT
            return d;
          })
      .def(
          "act",
          [](PolicyRunner& r, py::array_t<float, py::array::c_style | py::array::forcecast> obs,
             py::array_t<float, py::array::c_style | py::array::forcecast> mask) {
            if (obs.ndim() != 3 || obs.shape(2) != r.row_size()) {
              throw py::value_error("obs must have shape (batch, rows, " +
                                    std::to_string(r.row_size()) + ")");
            }
            if (mask.ndim() != 2 || mask.shape(0) != obs.shape(0) ||
                mask.shape(1) != obs.shape(1)) {
              throw py::value_error("mask must have shape (batch, rows)");
            }
            const int batch = static_cast<int>(obs.shape(0)), rows = static_cast<int>(obs.shape(1));
            const float* values = obs.data();
            for (py::ssize_t k = 0; k < obs.size(); ++k) {
              if (!std::isfinite(values[k])) {
                throw py::value_error("obs holds a non-finite value (NaN or inf) at flat index " +
                                      std::to_string(k));
              }
            }
            py::array_t<float> out({static_cast<py::ssize_t>(batch), py::ssize_t{2}});
            float* o = out.mutable_data();
            const float* ob = obs.data();
            const float* mk = mask.data();
            py::gil_scoped_release nogil;
            r.act(ob, mk, batch, rows, o);
            return out;
          },
          py::arg("obs"), py::arg("mask"),
          "Deterministic actions (batch, 2): the Gaussian mean clipped to [-1, 1].");
  m.def(
      "export_policy",
      [](ExperimentConfig config, const py::dict& tensors, const std::string& path,
         int lstm_hidden, std::vector<int> policy_layers, std::vector<int> value_layers,
         const std::string& activation) {
        config.policy.lstm_hidden = lstm_hidden;
        config.policy.policy_layers = std::move(policy_layers);
        config.policy.value_layers = std::move(value_layers);
        config.policy.activation = activation_names().parse(activation);
        std::vector<NamedTensor> named;
        for (const auto& [key, value] : tensors) {
          using Floats = py::array_t<float, py::array::c_style | py::array::forcecast>;
          const Floats a = Floats::ensure(value);
          NamedTensor t;
          t.name = key.cast<std::string>();
          if (!a) throw py::value_error("policy tensor '" + t.name + "' is not a float array");
          t.shape.assign(a.shape(), a.shape() + a.ndim());
          t.values.assign(a.data(), a.data() + a.size());
          named.push_back(std::move(t));
        }
        export_named_policy(config, named, path);
      },
      py::arg("config"), py::arg("tensors"), py::arg("path"), py::kw_only(),
      py::arg("lstm_hidden"), py::arg("policy_layers"), py::arg("value_layers"),
      py::arg("activation"),
      "Writes model.pt of a network given as {name: float array} (include/sinav/rl/"
      "policy_export.h: the names and shapes) for the env of `config`.");
#else
  (void)m;
#endif
}

}  // namespace sinav::py_bind
