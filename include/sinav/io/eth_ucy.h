// The ETH/UCY recordings (data/eth_ucy/, its README): a strict reader for the plain-text format
// `frame  id  x  y`, and the recorded scenes' recordings (their names: io/scenario_catalogue.h).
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

// Fills rs->recordings from the files rs->files (data/eth_ucy/FILE.txt) with walks beyond the
// view of rs->walks_beyond_view seconds, and rs->max_people; each file is read once per walk
// length while any scenario holds it (a file changed after that is read again). A recording that
// cannot be read throws std::runtime_error naming the file.
void load_recordings(RecordedScene* rs);

// Gives the spec's recorded scene, or every recorded part of its mixture, walks beyond the view
// of `seconds` (`scenario.walks_beyond_view`; 0: the recordings as they are).
void set_walks_beyond_view(ScenarioSpec& spec, double seconds);

}  // namespace sinav
