// The pybind11 module sinav._sinav. The public Python API is python/sinav/__init__.py.
#include "bindings.h"

PYBIND11_MODULE(_sinav, m) {
  namespace sp = sinav::py_bind;
  m.doc() = "sinav C++ core: configs, Env, VecEnv (numpy views), evaluation";
  sp::bind_config(m);
  sp::bind_env(m);
  sp::bind_vec_env(m);
  sp::bind_eval(m);
  sp::bind_policy(m);
  sp::bind_recordings(m);
  pybind11::dict features;
#ifdef SINAV_PY_HAS_VIZ
  features["render"] = true;
#else
  features["render"] = false;
#endif
#ifdef SINAV_PY_HAS_EVAL
  features["evaluate"] = true;
#else
  features["evaluate"] = false;
#endif
#ifdef SINAV_PY_HAS_RL
  features["policy_runner"] = true;
#else
  features["policy_runner"] = false;
#endif
  m.attr("_features") = features;
}
