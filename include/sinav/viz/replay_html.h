// A self-contained HTML page that replays episodes on a <canvas>: inline JS and CSS, the data as
// embedded JSON, no external URLs. Controls: #play, #pause, #scrub (range), #speed (select),
// #episode (select, one entry per record), #readout (step and time). The page exposes
// window.sinavReplay = {frames, step(n), frame(), play(), pause(), select(i), episodes} so a test
// can drive it. Opening it with "#selftest" in the URL steps every frame and writes
// <div id="selftest-result"> with the drawn pixel count into the DOM.
#pragma once

#include <string>
#include <vector>

#include "sinav/eval/record.h"

namespace sinav {

// One episode. Throws std::invalid_argument for an empty record, std::runtime_error naming the
// file when it cannot be written.
void write_replay_html(const EpisodeRecord& rec, const std::string& path);

// Several episodes, selectable in the page; titles.size() must equal recs.size() (or be empty:
// the records' policy labels are used).
void write_replay_html(const std::vector<EpisodeRecord>& recs,
                       const std::vector<std::string>& titles, const std::string& path);

// The page as a string (what write_replay_html writes).
std::string replay_html(const std::vector<EpisodeRecord>& recs,
                        const std::vector<std::string>& titles);

}  // namespace sinav
