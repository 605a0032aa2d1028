#include "sinav/env/policy_runner.h"

#include <stdexcept>

namespace sinav {

void PolicyRunner::check_compatible(const ObservationConfig& obs, Kinematics kinematics) const {
  const ObservationConfig& want = info_.observation;
  std::string diff;
  if (obs.history != want.history) {
    diff += " history k: expected " + std::to_string(want.history) + ", got " +
            std::to_string(obs.history) + ";";
  }
  if (obs.row_size() != info_.row_size) {
    diff += " row size: expected " + std::to_string(info_.row_size) + ", got " +
            std::to_string(obs.row_size()) + ";";
  }
  if (obs.frame != want.frame) {
    diff += std::string(" observation.frame: expected ") + observation_frame_name(want.frame) +
            ", got " + observation_frame_name(obs.frame) + ";";
  }
  if (obs.normalize != want.normalize) {
    diff += std::string(" observation.normalize: expected ") + (want.normalize ? "true" : "false") +
            ", got " + (obs.normalize ? "true" : "false") + ";";
  }
  if (observation_cues(obs) != observation_cues(want)) {
    diff += " observation cues: expected '" + observation_cues(want) + "', got '" +
            observation_cues(obs) + "';";
  }
  const std::string k = kinematics_name(kinematics);
  if (k != info_.kinematics) diff += " kinematics: expected " + info_.kinematics + ", got " + k + ";";
  if (!diff.empty()) {
    diff.pop_back();
    throw std::runtime_error("policy model " + path_ + " does not fit these observations:" + diff);
  }
}

}  // namespace sinav
