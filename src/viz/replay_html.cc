#include "sinav/viz/replay_html.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "scene_draw.h"

namespace sinav {

namespace {

using nlohmann::json;

double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

json episode_json(const EpisodeRecord& rec, const std::string& title) {
  const int n = rec.scene.num_agents();
  json agents = json::array();
  for (const AgentParams& a : rec.scene.agents) {
    agents.push_back({{"r", a.radius},
                      {"rp", a.r_prox},
                      {"start", {mm(a.start.x), mm(a.start.y)}},
                      {"goal", {mm(a.goal.x), mm(a.goal.y)}}});
  }
  json t = json::array(), heading = json::array(), active = json::array(), pos = json::array(),
       viol = json::array();
  for (const RecordedStep& s : rec.steps) {
    t.push_back(mm(s.world.time));
    heading.push_back(mm(s.world.robot_heading));
    active.push_back(s.robot_active ? 1 : 0);
    json p = json::array();
    for (int a = 0; a < n; ++a) {
      p.push_back(mm(s.world.pos[a].x));
      p.push_back(mm(s.world.pos[a].y));
    }
    pos.push_back(std::move(p));
    viol.push_back(s.robot_violations);
  }
  const viz::Bounds b = viz::record_bounds(rec, true);
  return {{"title", title.empty() ? rec.policy : title},
          {"scene", rec.scene.name},
          {"policy", rec.policy},
          {"caption", viz::episode_caption(rec)},
          {"dt", rec.scene.config.dt},
          {"holonomic", rec.scene.config.kinematics == Kinematics::kHolonomic},
          {"bounds", {mm(b.xmin), mm(b.xmax), mm(b.ymin), mm(b.ymax)}},
          {"agents", std::move(agents)},
          {"t", std::move(t)},
          {"heading", std::move(heading)},
          {"active", std::move(active)},
          {"pos", std::move(pos)},
          {"viol", std::move(viol)}};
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

constexpr const char* kHead = R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>sinav replay</title>
<style>
  body { font: 14px/1.4 system-ui, -apple-system, "Segoe UI", sans-serif; color: #1f1f1f;
         margin: 12px; background: #fafafa; }
  h1 { font-size: 17px; margin: 0 0 2px 0; }
  #caption { color: #555; margin-bottom: 8px; }
  #stage { background: #fff; border: 1px solid #bbb; display: block; }
  .bar { display: flex; flex-wrap: wrap; align-items: center; gap: 8px; margin: 8px 0; }
  button { font: inherit; padding: 3px 10px; }
  #scrub { flex: 1 1 240px; }
  #readout { font-variant-numeric: tabular-nums; min-width: 190px; }
  .legend { display: flex; flex-wrap: wrap; gap: 14px; color: #333; font-size: 13px; }
  .legend span { display: inline-flex; align-items: center; gap: 5px; }
  .sw { width: 14px; height: 14px; border-radius: 50%; display: inline-block; }
</style>
</head>
<body>
<h1 id="title"></h1>
<div id="caption"></div>
<div class="bar">
  <label id="episode-label">episode <select id="episode"></select></label>
  <button id="play">&#9654; play</button>
  <button id="pause">&#10074;&#10074; pause</button>
  <button id="back" title="one step back">&#9664;</button>
  <button id="fwd" title="one step forward">&#9654;|</button>
  <label>speed <select id="speed">
    <option value="0.25">0.25&times;</option><option value="0.5">0.5&times;</option>
    <option value="1" selected>1&times;</option><option value="2">2&times;</option>
    <option value="4">4&times;</option></select></label>
</div>
<div class="bar"><input id="scrub" type="range" min="0" max="0" value="0" step="1">
  <span id="readout"></span></div>
<canvas id="stage" width="860" height="520"></canvas>
<div class="bar legend">
  <span><i class="sw" style="background:#1a1a1f"></i>robot (white tick: heading)</span>
  <span><i class="sw" style="background:#0072b2"></i><i class="sw" style="background:#e69f00"></i>humans</span>
  <span><i class="sw" style="background:rgba(0,114,178,.16);border:1px dashed #0072b2"></i>personal space (red outline: violated now)</span>
  <span style="color:#db1414">&#10039;</span><span>personal-space violation</span>
  <span>&#9633; start &nbsp; &#10005; goal</span>
  <span>faded discs: earlier positions, one per second</span>
</div>
<script type="application/json" id="sinav-data">)HTML";

constexpr const char* kTail = R"HTML(</script>
<script>
(function () {
  "use strict";
  var DATA = JSON.parse(document.getElementById("sinav-data").textContent);
  var PALETTE = ["#0072b2", "#e69f00", "#009e73", "#9467bd", "#56b4e9", "#cc79a7", "#8c564b",
                 "#bcbd21", "#17becf", "#808080"];
  var ROBOT = "#1a1a1f", RED = "#db1414";
  var canvas = document.getElementById("stage"), ctx = canvas.getContext("2d");
  var el = function (id) { return document.getElementById(id); };
  var ep = 0, k = 0, playing = false, speed = 1, acc = 0, lastTs = null;

  function E() { return DATA.episodes[ep]; }
  function frames() { return E().t.length; }
  function color(a) { return a === 0 ? ROBOT : PALETTE[(a - 1) % PALETTE.length]; }
  function rgba(hex, al) {
    var n = parseInt(hex.slice(1), 16);
    return "rgba(" + (n >> 16 & 255) + "," + (n >> 8 & 255) + "," + (n & 255) + "," + al + ")";
  }
  function robotLast(upTo) {
    var e = E(), r = 0;
    for (var s = 0; s <= upTo; s++) if (e.active[s]) r = s;
    return r;
  }

  function layout() {
    var e = E(), b = e.bounds, pad = 0.4;
    var w = Math.max(320, Math.min(window.innerWidth - 30, 1100));
    var bw = b[1] - b[0] + 2 * pad, bh = b[3] - b[2] + 2 * pad;
    var h = Math.max(220, Math.min(620, w * bh / bw));
    if (canvas.width !== Math.round(w) || canvas.height !== Math.round(h)) {
      canvas.width = Math.round(w); canvas.height = Math.round(h);
    }
    var s = Math.min((canvas.width - 8) / bw, (canvas.height - 8) / bh);
    return { s: s, ox: (canvas.width - bw * s) / 2 - (b[0] - pad) * s,
             oy: (canvas.height - bh * s) / 2 + (b[3] + pad) * s,
             xmin: b[0] - pad, xmax: b[1] + pad, ymin: b[2] - pad, ymax: b[3] + pad };
  }

  function draw() {
    var e = E(), v = layout(), n = e.agents.length, rl = robotLast(k);
    var X = function (x) { return v.ox + x * v.s; }, Y = function (y) { return v.oy - y * v.s; };
    var P = function (s, a) { return [e.pos[s][2 * a], e.pos[s][2 * a + 1]]; };
    var last = function (a) { return a === 0 ? Math.min(k, rl) : k; };
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, canvas.width, canvas.height);
    // 1 m grid.
    ctx.strokeStyle = "#e8e8ea"; ctx.lineWidth = 1; ctx.beginPath();
    for (var gx = Math.ceil(v.xmin); gx <= v.xmax; gx++) { ctx.moveTo(X(gx), Y(v.ymin)); ctx.lineTo(X(gx), Y(v.ymax)); }
    for (var gy = Math.ceil(v.ymin); gy <= v.ymax; gy++) { ctx.moveTo(X(v.xmin), Y(gy)); ctx.lineTo(X(v.xmax), Y(gy)); }
    ctx.stroke();
    // Disc instants: one per second up to now.
    var inst = [0];
    for (var s = 1; s <= k; s++) if (Math.floor(e.t[s] + 1e-9) > Math.floor(e.t[s - 1] + 1e-9)) inst.push(s);
    var tEnd = Math.max(1e-9, e.t[k] - e.t[0]);
    var a, i, p;
    // Trajectories so far.
    for (a = 0; a < n; a++) {
      ctx.beginPath();
      for (s = 0; s <= last(a); s++) { p = P(s, a); if (s === 0) ctx.moveTo(X(p[0]), Y(p[1])); else ctx.lineTo(X(p[0]), Y(p[1])); }
      ctx.strokeStyle = rgba(color(a), a === 0 ? 0.75 : 0.55); ctx.lineWidth = a === 0 ? 1.6 : 1.2; ctx.stroke();
    }
    // Goals and starts.
    for (a = 0; a < n; a++) {
      var g = e.agents[a].goal, st = e.agents[a].start, h = Math.max(3, Math.min(6, 0.09 * v.s));
      ctx.strokeStyle = color(a); ctx.lineWidth = 1.6; ctx.beginPath();
      ctx.moveTo(X(g[0]) - h, Y(g[1]) - h); ctx.lineTo(X(g[0]) + h, Y(g[1]) + h);
      ctx.moveTo(X(g[0]) - h, Y(g[1]) + h); ctx.lineTo(X(g[0]) + h, Y(g[1]) - h); ctx.stroke();
      if (a === 0) { ctx.beginPath(); ctx.arc(X(g[0]), Y(g[1]), 1.6 * h, 0, 2 * Math.PI); ctx.stroke(); }
      ctx.fillStyle = "#fff"; ctx.lineWidth = 1.2;
      ctx.fillRect(X(st[0]) - 0.6 * h, Y(st[1]) - 0.6 * h, 1.2 * h, 1.2 * h);
      ctx.strokeRect(X(st[0]) - 0.6 * h, Y(st[1]) - 0.6 * h, 1.2 * h, 1.2 * h);
    }
    // Faded past discs.
    for (var q = 0; q < inst.length; q++) {
      s = inst[q];
      var f = (e.t[s] - e.t[0]) / tEnd, al = 0.06 + 0.3 * f;
      for (a = 0; a < n; a++) {
        if (s >= last(a)) continue;
        p = P(s, a);
        ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), e.agents[a].r * v.s, 0, 2 * Math.PI);
        ctx.fillStyle = rgba(color(a), al); ctx.fill();
      }
    }
    // Personal spaces now; red outline when the robot is inside.
    var now = e.active[k] ? e.viol[k] : [];
    for (a = 1; a < n; a++) {
      var rp = e.agents[a].rp; if (rp <= 0) continue;
      p = P(k, a); var hit = now.indexOf(a) >= 0;
      ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), (e.agents[a].r + rp) * v.s, 0, 2 * Math.PI);
      ctx.fillStyle = rgba(hit ? RED : color(a), hit ? 0.2 : 0.14); ctx.fill();
      ctx.setLineDash([4, 3]); ctx.strokeStyle = hit ? RED : rgba(color(a), 0.7);
      ctx.lineWidth = hit ? 2 : 1; ctx.stroke(); ctx.setLineDash([]);
    }
    // Current discs, the robot on top with its heading.
    var order = []; for (a = 1; a < n; a++) order.push(a); order.push(0);
    for (var o = 0; o < order.length; o++) {
      a = order[o];
      var sa = last(a); p = P(sa, a); var r = e.agents[a].r * v.s;
      ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), r, 0, 2 * Math.PI);
      ctx.fillStyle = rgba(color(a), 0.92); ctx.fill();
      ctx.strokeStyle = color(a); ctx.lineWidth = 1.2; ctx.stroke();
      if (a === 0) {
        var th = e.heading[sa];
        if (e.holonomic) {  // no heading state: the direction of the last move, else the goal
          var pp = P(Math.max(0, sa - 1), 0), gg = e.agents[0].goal;
          th = Math.hypot(p[0] - pp[0], p[1] - pp[1]) > 1e-6 ? Math.atan2(p[1] - pp[1], p[0] - pp[0])
                                                            : Math.atan2(gg[1] - p[1], gg[0] - p[0]);
        }
        ctx.beginPath(); ctx.moveTo(X(p[0]), Y(p[1]));
        ctx.lineTo(X(p[0]) + 0.9 * r * Math.cos(th), Y(p[1]) - 0.9 * r * Math.sin(th));
        ctx.strokeStyle = "#fff"; ctx.lineWidth = Math.max(1.5, 0.18 * r); ctx.lineCap = "round"; ctx.stroke(); ctx.lineCap = "butt";
      }
    }
    // Every violation so far: a red spark between the two surfaces.
    var vcount = 0;
    for (s = 0; s <= Math.min(k, rl); s++) {
      if (!e.active[s]) continue;
      for (var j = 0; j < e.viol[s].length; j++) {
        i = e.viol[s][j]; vcount++;
        var p0 = P(s, 0), pi = P(s, i), dx = pi[0] - p0[0], dy = pi[1] - p0[1], d = Math.hypot(dx, dy);
        var gap = Math.max(0, d - e.agents[0].r - e.agents[i].r), u = d > 1e-9 ? Math.min(d, e.agents[0].r + gap / 2) / d : 0;
        spark(X(p0[0] + dx * u), Y(p0[1] + dy * u), Math.max(4, Math.min(9, 0.13 * v.s)), s === k);
      }
    }
    // Scale bar.
    var len = 1; [0.5, 1, 2, 5, 10, 20].forEach(function (c) { if (c * v.s <= 0.25 * canvas.width) len = c; });
    var bx = 12, by = canvas.height - 14;
    ctx.fillStyle = "rgba(255,255,255,.8)"; ctx.fillRect(bx - 5, by - 22, len * v.s + 10, 28);
    ctx.fillStyle = "#1f1f1f"; ctx.fillRect(bx, by - 3, len * v.s, 3);
    ctx.font = "11px sans-serif"; ctx.textAlign = "center"; ctx.fillText(len + " m", bx + len * v.s / 2, by - 8);
    ctx.textAlign = "left"; ctx.font = "13px sans-serif";
    ctx.fillText("t = " + e.t[k].toFixed(1) + " s" + (e.active[k] ? "" : "  (robot done, humans walk on)"), 10, 18);
    el("readout").textContent = "step " + k + " / " + (frames() - 1) + "   t = " + e.t[k].toFixed(1) +
      " s   violations " + vcount;
    el("scrub").value = String(k);
  }

  function spark(x, y, r, fresh) {
    ctx.beginPath();
    for (var m = 0; m < 16; m++) {
      var ang = Math.PI * m / 8 - Math.PI / 2, rad = m % 2 === 0 ? r : 0.38 * r;
      var px = x + rad * Math.cos(ang), py = y + rad * Math.sin(ang);
      if (m === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
    }
    ctx.closePath(); ctx.fillStyle = RED; ctx.fill();
    ctx.strokeStyle = fresh ? "#000" : "#730000"; ctx.lineWidth = fresh ? 1 : 0.5; ctx.stroke();
  }

  function setFrame(n) {
    k = Math.max(0, Math.min(frames() - 1, Math.round(Number(n) || 0)));
    draw();
    return k;
  }
  function select(i) {
    ep = Math.max(0, Math.min(DATA.episodes.length - 1, Number(i) || 0));
    el("episode").value = String(ep);
    el("title").textContent = E().title + (E().scene ? " \u2014 " + E().scene : "");
    el("caption").textContent = E().caption;
    el("scrub").max = String(frames() - 1);
    acc = 0;
    return setFrame(0);
  }
  function play() {
    if (k >= frames() - 1) setFrame(0);
    playing = true; lastTs = null; requestAnimationFrame(tick);
  }
  function pause() { playing = false; }
  function tick(ts) {
    if (!playing) return;
    if (lastTs !== null) {
      acc += (ts - lastTs) / 1000 * speed / E().dt;
      var adv = Math.floor(acc);
      if (adv > 0) { acc -= adv; setFrame(k + adv); }
      if (k >= frames() - 1) { playing = false; return; }
    }
    lastTs = ts; requestAnimationFrame(tick);
  }
  function drawnPixels() {
    var img = ctx.getImageData(0, 0, canvas.width, canvas.height).data, c = 0;
    for (var m = 0; m < img.length; m += 4) if (img[m] < 245 || img[m + 1] < 245 || img[m + 2] < 245) c++;
    return c;
  }

  DATA.episodes.forEach(function (e, i) {
    var opt = document.createElement("option"); opt.value = String(i); opt.textContent = e.title || ("episode " + i);
    el("episode").appendChild(opt);
  });
  if (DATA.episodes.length < 2) el("episode-label").style.display = "none";
  el("episode").addEventListener("change", function () { pause(); select(this.value); });
  el("play").addEventListener("click", play);
  el("pause").addEventListener("click", pause);
  el("back").addEventListener("click", function () { pause(); setFrame(k - 1); });
  el("fwd").addEventListener("click", function () { pause(); setFrame(k + 1); });
  el("scrub").addEventListener("input", function () { pause(); setFrame(this.value); });
  el("speed").addEventListener("change", function () { speed = Number(this.value) || 1; });
  window.addEventListener("resize", draw);

  window.sinavReplay = {
    get frames() { return frames(); },
    get episodes() { return DATA.episodes.length; },
    step: setFrame, frame: function () { return k; }, play: play, pause: pause, select: select,
    drawnPixels: drawnPixels
  };
  select(0);

  // "#selftest": step through every frame of every episode, end mid-episode, report in the DOM.
  if (location.hash.indexOf("selftest") >= 0) {
    var ok = true, total = 0;
    for (var x = 0; x < DATA.episodes.length; x++) {
      select(x);
      for (var f = 0; f < frames(); f++) { if (setFrame(f) !== f) ok = false; total++; }
    }
    select(0);
    setFrame(Math.floor(frames() / 2));
    var pixels = drawnPixels();
    var out = document.createElement("div");
    out.id = "selftest-result";
    out.setAttribute("data-ok", ok && pixels > 1000 ? "1" : "0");
    out.textContent = "selftest frames=" + total + " drawn=" + pixels + " ok=" + (ok ? 1 : 0);
    document.body.appendChild(out);
  }
})();
</script>
</body>
</html>
)HTML";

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
  const json data = {{"episodes", std::move(episodes)}};
  return std::string(kHead) +
         script_safe(data.dump(-1, ' ', false, json::error_handler_t::replace)) + kTail;
}

void write_replay_html(const std::vector<EpisodeRecord>& recs,
                       const std::vector<std::string>& titles, const std::string& path) {
  const std::string page = replay_html(recs, titles);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write replay page '" + path + "'");
  out << page;
  out.close();
  if (!out) throw std::runtime_error("cannot write replay page '" + path + "'");
}

void write_replay_html(const EpisodeRecord& rec, const std::string& path) {
  write_replay_html(std::vector<EpisodeRecord>{rec}, {}, path);
}

}  // namespace sinav
