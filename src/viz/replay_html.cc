#include "sinav/base/files.h"
#include "sinav/viz/replay_html.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "assets.h"
#include "draw.h"
#include "scene_draw.h"

namespace sinav {

namespace {

using nlohmann::json;

double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

json rgb_json(viz::Rgb c) {
  auto byte = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  return {byte(c.r), byte(c.g), byte(c.b)};
}

// One episode as the page's script paints it: everything but the view is computed here, with
// the functions the figures use (scene_draw.h), so the replay and the figures cannot disagree.
json episode_json(const EpisodeRecord& rec, const std::string& title) {
  const int n = rec.scene.num_agents();
  const int steps = static_cast<int>(rec.steps.size());
  json agents = json::array();
  for (int a = 0; a < n; ++a) {
    const AgentParams& p = rec.scene.agents[a];
    json agent = {{"r", p.radius},
                  {"rp", p.r_prox},
                  {"start", {mm(p.start.x), mm(p.start.y)}},
                  {"goal", {mm(p.goal.x), mm(p.goal.y)}},
                  {"color", rgb_json(viz::agent_color(a))}};
    if (is_recorded(rec.scene, a)) {
      // A recorded person: drawn only in the steps it is in the scene (as the figures do), and
      // without start and goal markers.
      int first = steps, last = -1;
      for (int k = 0; k < steps; ++k) {
        if (!agent_present(rec.scene, rec.steps[k].world.step, a)) continue;
        first = std::min(first, k);
        last = k;
      }
      agent["span"] = {first, last};
    }
    agents.push_back(std::move(agent));
  }
  json t = json::array(), heading = json::array(), active = json::array(), pos = json::array(),
       viol = json::array(), sparks = json::array(), robot_step = json::array(),
       so_far = json::array();
  int violations = 0, robot_last = 0;  // robot_last: viz::robot_last_step(rec, k), kept running
  for (int k = 0; k < steps; ++k) {
    const RecordedStep& s = rec.steps[k];
    t.push_back(mm(s.world.time));
    heading.push_back(mm(viz::robot_heading(rec, s.world)));
    active.push_back(s.robot_active ? 1 : 0);
    if (s.robot_active) robot_last = k;
    robot_step.push_back(robot_last);
    json p = json::array();
    for (int a = 0; a < n; ++a) {
      p.push_back(mm(s.world.pos[a].x));
      p.push_back(mm(s.world.pos[a].y));
    }
    pos.push_back(std::move(p));
    // Violations count while the robot is active (as the figures' and the metrics').
    json now = json::array(), at = json::array();
    if (s.robot_active) {
      for (int i : s.robot_violations) {
        const Vec2 c = viz::contact_point(rec, s.world, i);
        now.push_back(i);
        at.push_back({mm(c.x), mm(c.y)});
        ++violations;
      }
    }
    viol.push_back(std::move(now));
    sparks.push_back(std::move(at));
    so_far.push_back(violations);
  }
  const viz::Bounds b = viz::record_bounds(rec, true);
  return {{"title", title.empty() ? rec.policy : title},
          {"scene", rec.scene.name},
          {"policy", rec.policy},
          {"caption", viz::episode_caption(rec)},
          {"dt", rec.scene.config.dt},
          {"bounds", {mm(b.xmin), mm(b.xmax), mm(b.ymin), mm(b.ymax)}},
          {"grid", viz::grid_spacing(b)},
          {"agents", std::move(agents)},
          {"t", std::move(t)},
          {"heading", std::move(heading)},
          {"active", std::move(active)},
          {"robot_step", std::move(robot_step)},
          {"discs", viz::disc_steps(rec, 1.0, steps - 1)},
          {"pos", std::move(pos)},
          {"viol", std::move(viol)},
          {"sparks", std::move(sparks)},
          {"violations_so_far", std::move(so_far)}};
}

// The colours and scale-bar lengths every episode shares.
json style_json() {
  json humans = json::array();
  for (int h = 0; h < 2; ++h) humans.push_back(rgb_json(viz::human_color(h)));
  json bars = json::array();
  for (double len : viz::kScaleBarLengths) bars.push_back(len);
  json scene;
#define SINAV_STYLE(name, value, what) scene[#name] = viz::kSceneStyle.name;
  SINAV_SCENE_STYLE(SINAV_STYLE)
#undef SINAV_STYLE
  return {{"robot", rgb_json(viz::kRobotColor)},
          {"violation", rgb_json(viz::kViolationColor)},
          {"text", rgb_json(viz::kTextColor)},
          {"grid", rgb_json(viz::kGridColor)},
          {"spark_outline", rgb_json(viz::kSparkOutlineColor)},
          {"spark_now", rgb_json(viz::kSparkNowColor)},
          {"humans", std::move(humans)},
          {"scale_bars", std::move(bars)},
          {"scene", std::move(scene)}};
}

// JSON that is safe inside <script>: no "</" (closing tag) and no "<!--".
std::string script_safe(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (size_t k = 0; k < s.size(); ++k) {
    if (s[k] == '<' && k + 1 < s.size() && (s[k + 1] == '/' || s[k + 1] == '!')) {
      out += "\\u003c";
    } else {
      out += s[k];
    }
  }
  return out;
}

// The page with `token` replaced by `text` (each token appears once in the asset).
void fill(std::string* page, const std::string& token, std::string_view text) {
  const size_t at = page->find(token);
  if (at == std::string::npos) throw std::logic_error("replay.html lacks " + token);
  page->replace(at, token.size(), text.data(), text.size());
}

}  // namespace

std::string replay_html(const std::vector<EpisodeRecord>& recs,
                        const std::vector<std::string>& titles) {
  if (recs.empty()) throw std::invalid_argument("write_replay_html: no episode records");
  if (!titles.empty() && titles.size() != recs.size()) {
    throw std::invalid_argument("write_replay_html: " + std::to_string(titles.size()) +
                                " titles for " + std::to_string(recs.size()) + " records");
  }
  json episodes = json::array();
  for (size_t k = 0; k < recs.size(); ++k) {
    const EpisodeRecord& r = recs[k];
    if (r.steps.empty()) {
      throw std::invalid_argument("write_replay_html: episode record " + std::to_string(k) +
                                  " has no steps");
    }
    for (const RecordedStep& s : r.steps) {
      if (s.world.num_agents() != r.scene.num_agents()) {
        throw std::invalid_argument("write_replay_html: episode record " + std::to_string(k) +
                                    ": a world's agent count differs from the scene's");
      }
    }
    episodes.push_back(episode_json(r, titles.empty() ? "" : titles[k]));
  }
  const json data = {{"style", style_json()}, {"episodes", std::move(episodes)}};
  std::string page(assets::replay_page);
  // The script first: the data may contain the other token's text (a title), the script not.
  fill(&page, "{{script}}", assets::replay_script);
  fill(&page, "{{data}}", script_safe(data.dump(-1, ' ', false, json::error_handler_t::replace)));
  return page;
}

void write_replay_html(const std::vector<EpisodeRecord>& recs,
                       const std::vector<std::string>& titles, const std::string& path) {
  write_file_atomic(path, replay_html(recs, titles));
}

void write_replay_html(const EpisodeRecord& rec, const std::string& path) {
  write_replay_html(std::vector<EpisodeRecord>{rec}, {}, path);
}

}  // namespace sinav
