// sinav._sinav.evaluate: the Table II evaluator (src/eval) with a baseline or a Python policy.
// Built only when the sinav_eval library exists; sinav.features() reports it.
#include "bindings.h"

#ifdef SINAV_PY_HAS_EVAL
#include "sinav/eval/evaluate.h"
#include "sinav/eval/shielded_policy.h"
#include "sinav/sim/robot.h"
#endif
#if defined(SINAV_PY_HAS_EVAL) && defined(SINAV_PY_HAS_RL)
#include "sinav/env/policy_runner.h"
#endif

namespace sinav::py_bind {

#ifdef SINAV_PY_HAS_EVAL
namespace {

py::dict mean_std(const MeanStd& m) {
  py::dict d;
  d["mean"] = m.mean;
  d["std"] = m.std;
  d["count"] = m.count;
  return d;
}

py::object as_py(const MeanStd& m) { return mean_std(m); }
template <typename T>
py::object as_py(const T& v) {
  return py::cast(v);
}

py::dict scenario_metrics(const ScenarioMetrics& s) {
  py::dict d;
#define SINAV_MEMBER(type, name) d[#name] = as_py(s.name);
  SINAV_SCENARIO_METRICS_MEMBERS(SINAV_MEMBER)
#undef SINAV_MEMBER
  return d;
}

// The per-episode outputs (the CSV's columns) and the humans' ratios themselves.
py::dict episode_metrics(const EpisodeMetrics& e) {
  py::dict d;
#define SINAV_OUTPUT(name, value, decimals) d[#name] = py::cast(value);
  SINAV_EPISODE_OUTPUTS(SINAV_OUTPUT)
#undef SINAV_OUTPUT
  d["human_distance_ratios"] = py::cast(e.human_distance_ratios);
  d["human_time_ratios"] = py::cast(e.human_time_ratios);
  return d;
}

py::dict evaluate_py(const ExperimentConfig& config, const py::object& policy, int episodes,
                     uint64_t seed, const std::string& name, bool shield) {
  RobotPolicy p;
#ifdef SINAV_PY_HAS_RL
  if (py::isinstance<PolicyRunner>(policy)) {
    p = model_robot_policy(policy.cast<std::shared_ptr<PolicyRunner>>(), "model");
  } else
#endif
  if (py::isinstance<py::str>(policy)) {
    p = baseline_robot_policy(baseline_policy_names().parse(policy.cast<std::string>()));
  } else {
    if (!PyCallable_Check(policy.ptr())) {
      throw py::type_error(
          "policy must be a robot policy name, a PolicyRunner or a callable (obs, mask) -> action");
    }
    const py::ssize_t h = config.env.observation.max_humans, row = config.env.observation.row_size();
    p.name = name.empty() ? "python" : name;
    p.act = [policy, h, row](const Env&, const float* obs, const float* mask, float* action) {
      py::object a = policy(copy_floats(obs, {h, row}), copy_floats(mask, {h}));
      auto arr = checked_action(a, {2}, "the policy's action");
      action[0] = arr.data()[0];
      action[1] = arr.data()[1];
    };
  }
  if (!name.empty()) p.name = name;
  if (shield) p = shielded_policy(p);
  EvalOptions options;
  options.episodes = episodes;
  options.seed = seed;
  const EvalResult r = evaluate(config.env, p, options);
  py::list eps;
  for (const EpisodeMetrics& e : r.episodes) eps.append(episode_metrics(e));
  py::dict d;
  d["summary"] = scenario_metrics(r.summary);
  d["episodes"] = eps;
  return d;
}

}  // namespace
#endif

void bind_eval(py::module_& m) {
#ifdef SINAV_PY_HAS_EVAL
  m.def("evaluate", &evaluate_py, py::arg("config"), py::arg("policy"), py::arg("episodes") = 100,
        py::arg("seed") = 0, py::arg("name") = "", py::arg("shield") = false,
        "Table II metrics of a policy (a robot policy name, a PolicyRunner or a callable (obs, "
        "mask) -> action), with the safety shield if `shield`, over `episodes` episodes; episode "
        "e uses mix_seed(seed, e), as `sinav eval`.");
#else
  (void)m;
#endif
}

}  // namespace sinav::py_bind
