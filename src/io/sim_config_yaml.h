// Reads a SimConfig section strictly (shared by scene files and env configs). Private to src/io.
#pragma once

#include "sinav/world.h"
#include "yaml_strict.h"

namespace sinav::io {

void read_sim_config(StrictMap& map, SimConfig* cfg);

}  // namespace sinav::io
