// Internal to sinav_viz: the files of src/viz/assets/, embedded at build time
// (cmake/embed_asset.cmake).
#pragma once

#include <string_view>

namespace sinav::assets {

extern const std::string_view replay_page;    // src/viz/assets/replay.html
extern const std::string_view replay_script;  // src/viz/assets/replay.js

}  // namespace sinav::assets
