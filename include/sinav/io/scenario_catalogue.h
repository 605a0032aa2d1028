// The scenario catalogue (docs/scenarios.md): every name a scenario is given by — `--scenario`, a
// config's `scenario.name`, a sweep's `eval.scenarios`, Python's `sinav.make` — is resolved here,
// once per command. A name is a built-in generator (`circle_crossing`, ...), a recorded scene
// (`eth`, ..., `zara2_reactive`), a mixture of those joined by '+' (`circle_crossing*3+hotel`)
// or the path of a scene file (ending in .yaml or .yml).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sinav/env/scenario.h"

namespace sinav {

// A name that is not in the catalogue, or a number of humans that does not fit the scenario:
// key() says which, so that the CLI names the option and the config reader the key's line. The
// message names neither.
class ScenarioNameError : public std::invalid_argument {
 public:
  enum class Key { kName, kHumans };
  ScenarioNameError(Key key, const std::string& what) : std::invalid_argument(what), key_(key) {}
  Key key() const { return key_; }

 private:
  Key key_;
};

// The catalogue's names: the built-in generators, then the recorded scenes.
const std::vector<std::string>& scenario_names();
// The built-in generators: circle_crossing (HO or HE, 1/2 each), circle_crossing_ho,
// circle_crossing_he, passing_prox, passing_noprox, standing_prox, standing_noprox,
// pedestrian_zone, square_crossing.
const std::vector<std::string>& built_in_scenario_names();
// eth, hotel, univ, zara1, zara2 (people who replay their tracks), then the same with _reactive.
const std::vector<std::string>& recorded_scene_names();

// Throws ScenarioNameError listing the catalogue unless `name` is one of scenario_names(). Reads
// nothing.
void check_scenario_name(const std::string& name);

// The scenario of a catalogue name (not a mixture, not a file). Throws as check_scenario_name,
// and std::runtime_error naming the file for a recording that cannot be read.
ScenarioSpec named_scenario(const std::string& name);

// Whether a name is a mixture: parts joined by '+' (a scene path never is).
bool is_mixture_name(const std::string& name);

// Any scenario name. A mixture's parts are catalogue names, each with an optional weight `*W`
// (W > 0, default 1): `circle_crossing*3+hotel+univ` draws 3/5 of its episodes in the circle
// crossing, 1/5 in each scene; at most one part is a circle or square crossing. A scene file's
// agents and time limit become a FileScenario, its `sim` section the spec's SimConfig.
//
// humans >= 0 sets the number of humans of a circle or square crossing (a mixture's, if it has
// one); the passing layouts have exactly 2, a scene file its own count, a recorded scene none to
// set. Throws ScenarioNameError for the name or the humans, std::runtime_error naming the file for
// a scene file or recording that cannot be read (their contents).
ScenarioSpec resolve_scenario(const std::string& name, int humans = -1);

}  // namespace sinav
