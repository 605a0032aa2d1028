// The ETH/UCY recordings (data/eth_ucy/, its README): a strict reader for the plain-text format
// `frame  id  x  y` and the five standard scenes as scenario names (docs/scenarios.md).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "sinav/env/recording.h"
#include "sinav/env/scenario.h"

namespace sinav {

// Reads one recording. Errors (std::invalid_argument) name the file and line: a line without
// four decimal numbers (quoted cut to 60 bytes, control bytes escaped), a non-integer frame or
// id, a non-finite x or y or one beyond ±100 km (the scene files' limit), a frame going
// backwards, a frame with more than kMaxHumans people, a person seen twice in one frame, a person
// whose annotations are not contiguous (every track in the eight files is: a gap is refused, not
// interpolated across); and a file without pedestrians. The time base is 0.4 s per 10 frames,
// except biwi_eth's 2/3 s per 10 frames (docs/recorded.md: the file was resampled from the
// original's 6-frame, 0.4 s steps).
Recording parse_eth_ucy(const std::string& text, const std::string& source_name);

// A recording file is at most this large (the eight files: 110-880 KB).
constexpr size_t kMaxRecordingBytes = size_t{64} << 20;
// parse_eth_ucy of a file; its errors, and a missing, unreadable or too large file, are
// std::runtime_error naming the file (bad file contents: the CLI's exit code 1).
Recording read_eth_ucy(const std::string& path);

// The directory holding the recordings: $SINAV_DATA_DIR/eth_ucy if set, else the source tree's
// data/eth_ucy.
std::string eth_ucy_dir();

// eth, hotel, univ, zara1, zara2 and the same with _reactive (replay_reactive people).
const std::vector<std::string>& recorded_scene_names();
bool is_recorded_scene_name(const std::string& name);

// The files of a scene (without the directory): eth biwi_eth; hotel biwi_hotel; univ
// students001, students003; zara1 crowds_zara01; zara2 crowds_zara02.
std::vector<std::string> recorded_scene_files(const std::string& name);

// The scenario of a recorded scene name, with the default walks beyond the view
// (RecordedScene::walks_beyond_view); each file is read once per walk length while any scenario
// holds it. A recording that cannot be read throws std::runtime_error naming the file.
ScenarioSpec recorded_scenario(const std::string& name);

// Gives the spec's recorded scene, or every recorded part of its mixture, walks beyond the view
// of `seconds` (`scenario.walks_beyond_view`; 0: the recordings as they are).
void set_walks_beyond_view(ScenarioSpec& spec, double seconds);

// Every scenario name: the built-in ones, then the recorded scenes.
std::vector<std::string> all_scenario_names();

}  // namespace sinav
