// The HTML replay's player. It paints what src/viz/replay_html.cc computed into #sinav-data:
// positions, display headings, colours, the disc instants, the robot's last active step, the
// contact point of every violation and the running violation count. Only the view (canvas size,
// metres to pixels, which scale bar fits) is decided here.
(function () {
  "use strict";
  var DATA = JSON.parse(document.getElementById("sinav-data").textContent);
  var STYLE = DATA.style, SC = STYLE.scene;  // SC: scene_draw.h's SINAV_SCENE_STYLE
  var canvas = document.getElementById("stage"), ctx = canvas.getContext("2d");
  var el = function (id) { return document.getElementById(id); };
  var ep = 0, k = 0, playing = false, speed = 1, acc = 0, lastTs = null;

  function E() { return DATA.episodes[ep]; }
  function frames() { return E().t.length; }
  function rgba(c, alpha) { return "rgba(" + c[0] + "," + c[1] + "," + c[2] + "," + alpha + ")"; }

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
    var e = E(), v = layout(), n = e.agents.length, robotStep = e.robot_step[k];
    var X = function (x) { return v.ox + x * v.s; }, Y = function (y) { return v.oy - y * v.s; };
    var P = function (s, a) { return [e.pos[s][2 * a], e.pos[s][2 * a + 1]]; };
    var last = function (a) { return a === 0 ? robotStep : k; };
    var color = function (a) { return e.agents[a].color; };
    // A recorded person is in the scene from span[0] to span[1] (replay_html.cc).
    var here = function (s, a) { var sp = e.agents[a].span; return !sp || (s >= sp[0] && s <= sp[1]); };
    var a, p, s;
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, canvas.width, canvas.height);
    // The grid (1 m, coarser for large scenes: scene_draw.cc's grid_spacing).
    ctx.strokeStyle = rgba(STYLE.grid, 1); ctx.lineWidth = SC.grid_width; ctx.beginPath();
    var gs = e.grid;
    for (var gx = Math.ceil(v.xmin / gs) * gs; gx <= v.xmax; gx += gs) { ctx.moveTo(X(gx), Y(v.ymin)); ctx.lineTo(X(gx), Y(v.ymax)); }
    for (var gy = Math.ceil(v.ymin / gs) * gs; gy <= v.ymax; gy += gs) { ctx.moveTo(X(v.xmin), Y(gy)); ctx.lineTo(X(v.xmax), Y(gy)); }
    ctx.stroke();
    // Trajectories so far.
    for (a = 0; a < n; a++) {
      ctx.beginPath();
      for (s = 0; s <= last(a); s++) { p = P(s, a); if (s === 0) ctx.moveTo(X(p[0]), Y(p[1])); else ctx.lineTo(X(p[0]), Y(p[1])); }
      ctx.strokeStyle = rgba(color(a), a === 0 ? SC.path_alpha_robot : SC.path_alpha_human);
      ctx.lineWidth = a === 0 ? SC.path_width_robot : SC.path_width_human; ctx.stroke();
    }
    // Goals and starts, as scene_draw.cc draws them: a cross for a human's goal, a ring with a
    // cross for the robot's, a square for a start.
    var h = clamp(SC.marker_per_metre * v.s, SC.marker_min, SC.marker_max);
    var ring = clamp(SC.robot_goal_per_metre * v.s, SC.robot_goal_min, SC.robot_goal_max);
    for (a = 0; a < n; a++) {
      if (e.agents[a].span) continue;
      var g = e.agents[a].goal, st = e.agents[a].start, q = SC.start_half * h;
      if (a === 0) {
        ctx.beginPath(); ctx.arc(X(g[0]), Y(g[1]), ring, 0, 2 * Math.PI);
        ctx.fillStyle = "#fff"; ctx.fill();
        ctx.strokeStyle = rgba(color(a), 1); ctx.lineWidth = SC.robot_goal_width; ctx.stroke();
        cross(X(g[0]), Y(g[1]), SC.robot_goal_cross * ring, color(a), SC.robot_goal_width);
      } else {
        cross(X(g[0]), Y(g[1]), h, color(a), SC.goal_cross_width);
      }
      ctx.fillStyle = "#fff"; ctx.strokeStyle = rgba(color(a), 1);
      ctx.lineWidth = SC.start_outline_width;
      ctx.fillRect(X(st[0]) - q, Y(st[1]) - q, 2 * q, 2 * q);
      ctx.strokeRect(X(st[0]) - q, Y(st[1]) - q, 2 * q, 2 * q);
    }
    // Faded past discs at the disc instants up to now, older ones lighter.
    var tEnd = Math.max(1e-9, e.t[k] - e.t[0]);
    var q;
    for (q = 0; q < e.discs.length && e.discs[q] < k; q++) {  // past personal spaces first
      s = e.discs[q];
      var spaceAlpha = SC.trail_space_alpha_base + SC.trail_space_alpha_gain * (e.t[s] - e.t[0]) / tEnd;
      for (a = 1; a < n; a++) {
        if (e.agents[a].rp <= 0 || !here(s, a)) continue;
        p = P(s, a);
        ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), (e.agents[a].r + e.agents[a].rp) * v.s, 0, 2 * Math.PI);
        ctx.fillStyle = rgba(color(a), spaceAlpha); ctx.fill();
      }
    }
    for (q = 0; q < e.discs.length && e.discs[q] <= k; q++) {
      s = e.discs[q];
      var alpha = SC.trail_alpha_base + SC.trail_alpha_gain * (e.t[s] - e.t[0]) / tEnd;
      for (a = 0; a < n; a++) {
        if (s >= last(a) || !here(s, a)) continue;
        p = P(s, a);
        ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), e.agents[a].r * v.s, 0, 2 * Math.PI);
        ctx.fillStyle = rgba(color(a), alpha); ctx.fill();
        ctx.strokeStyle = rgba(color(a), Math.min(1, alpha + SC.trail_outline_extra));
        ctx.lineWidth = SC.trail_outline_width; ctx.stroke();
      }
    }
    // Personal spaces now; red outline when the robot is inside.
    var now = e.viol[k];
    for (a = 1; a < n; a++) {
      var rp = e.agents[a].rp; if (rp <= 0 || !here(k, a)) continue;
      p = P(k, a); var hit = now.indexOf(a) >= 0;
      ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), (e.agents[a].r + rp) * v.s, 0, 2 * Math.PI);
      ctx.fillStyle = rgba(color(a), hit ? SC.space_alpha_violated : SC.space_alpha); ctx.fill();
      ctx.setLineDash([SC.space_dash_on, SC.space_dash_off]);
      ctx.strokeStyle = rgba(hit ? STYLE.violation : color(a), SC.space_outline_alpha);
      ctx.lineWidth = hit ? SC.space_outline_width_violated : SC.space_outline_width;
      ctx.stroke(); ctx.setLineDash([]);
    }
    // Current discs, the robot on top with its heading.
    var order = []; for (a = 1; a < n; a++) order.push(a); order.push(0);
    for (var o = 0; o < order.length; o++) {
      a = order[o];
      var sa = last(a); if (!here(sa, a)) continue;
      p = P(sa, a); var r = e.agents[a].r * v.s;
      ctx.beginPath(); ctx.arc(X(p[0]), Y(p[1]), r, 0, 2 * Math.PI);
      ctx.fillStyle = rgba(color(a), SC.agent_alpha); ctx.fill();
      ctx.strokeStyle = rgba(color(a), 1); ctx.lineWidth = SC.disc_outline_width; ctx.stroke();
      if (a === 0) {
        var th = e.heading[sa];
        ctx.beginPath(); ctx.moveTo(X(p[0]), Y(p[1]));
        ctx.lineTo(X(p[0]) + SC.heading_tick * r * Math.cos(th), Y(p[1]) - SC.heading_tick * r * Math.sin(th));
        ctx.strokeStyle = "#fff"; ctx.lineWidth = Math.max(1, SC.heading_width * r); ctx.lineCap = "round"; ctx.stroke(); ctx.lineCap = "butt";
      }
    }
    // Every violation so far: a red spark at its contact point.
    var sparkR = Math.max(SC.spark_min, Math.min(SC.spark_max, SC.spark_per_metre * v.s));
    for (s = 0; s <= robotStep; s++) {
      for (var j = 0; j < e.sparks[s].length; j++) {
        spark(X(e.sparks[s][j][0]), Y(e.sparks[s][j][1]), sparkR, s === k);
      }
    }
    // Scale bar: the longest of the offered lengths that fits its share of the canvas.
    var len = STYLE.scale_bars[0];
    STYLE.scale_bars.forEach(function (c) { if (c * v.s <= SC.scale_bar_fit * canvas.width) len = c; });
    var bx = SC.scale_bar_inset, by = canvas.height - SC.scale_bar_inset, pad = SC.scale_bar_pad;
    ctx.fillStyle = "rgba(255,255,255," + SC.scale_bar_box_alpha + ")";
    ctx.fillRect(bx - pad, by - SC.scale_bar_box_top, len * v.s + 2 * pad, SC.scale_bar_box_height);
    ctx.fillStyle = rgba(STYLE.text, 1);
    ctx.fillRect(bx, by - SC.scale_bar_thickness, len * v.s, SC.scale_bar_thickness);
    ctx.font = "11px sans-serif"; ctx.textAlign = "center"; ctx.fillText(len + " m", bx + len * v.s / 2, by - 8);
    ctx.textAlign = "left"; ctx.font = "13px sans-serif";
    ctx.fillText("t = " + e.t[k].toFixed(1) + " s" + (e.active[k] ? "" : "  (robot done, humans walk on)"), 10, 18);
    el("readout").textContent = "step " + k + " / " + (frames() - 1) + "   t = " + e.t[k].toFixed(1) +
      " s   violations " + e.violations_so_far[k];
    el("scrub").value = String(k);
  }

  function spark(x, y, r, fresh) {
    ctx.beginPath();
    for (var m = 0; m < 2 * SC.spark_rays; m++) {
      var ang = Math.PI * m / SC.spark_rays - Math.PI / 2, rad = m % 2 === 0 ? r : SC.spark_inner * r;
      var px = x + rad * Math.cos(ang), py = y + rad * Math.sin(ang);
      if (m === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
    }
    ctx.closePath(); ctx.fillStyle = rgba(STYLE.violation, 1); ctx.fill();
    ctx.strokeStyle = fresh ? rgba(STYLE.spark_now, 1) : rgba(STYLE.spark_outline, SC.spark_outline_alpha);
    ctx.lineWidth = fresh ? SC.spark_now_width : SC.spark_outline_width; ctx.stroke();
  }

  function clamp(x, lo, hi) { return Math.max(lo, Math.min(hi, x)); }

  // A goal's cross of half size s (round caps, as the figures').
  function cross(x, y, s, c, width) {
    ctx.beginPath(); ctx.moveTo(x - s, y - s); ctx.lineTo(x + s, y + s);
    ctx.moveTo(x - s, y + s); ctx.lineTo(x + s, y - s);
    ctx.strokeStyle = rgba(c, 1); ctx.lineWidth = width; ctx.lineCap = "round"; ctx.stroke();
    ctx.lineCap = "butt";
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

  // The legend's swatches in the page's colours.
  var swatches = { robot: rgba(STYLE.robot, 1), human0: rgba(STYLE.humans[0], 1),
                   human1: rgba(STYLE.humans[1], 1), violation: rgba(STYLE.violation, 1) };
  document.querySelectorAll("[data-color]").forEach(function (node) {
    var name = node.getAttribute("data-color");
    if (name === "space") {
      node.style.background = rgba(STYLE.humans[0], SC.space_alpha);
      node.style.border = "1px dashed " + rgba(STYLE.humans[0], 1);
    } else if (node.tagName === "I") {
      node.style.background = swatches[name];
    } else {
      node.style.color = swatches[name];
    }
  });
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
