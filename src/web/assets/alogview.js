// alogview's page: pMarineViewer's map (viewer.js) with the replay on top of it: a time
// slider, play/pause and speed, the helm pane, the IvP functions drawn as the original's
// alogview draws them (a surface over course and speed), the variable histories and two log
// plots. The replay itself runs in alogview; this page sends what the user asks and draws
// what comes back. window.alv is the hook tests read.
"use strict";
(function () {
  const pmv = window.pmv;
  const send = pmv.send;
  const state = { replay: null, nodes: [], helm: null, ipf: null, vars: null, plots: {},
                  ipfYaw: -30, ipfTilt: 55, ipfChoice: "collective", helmMode: "warnings" };

  // ---- layout ----
  const bar = document.createElement("div");
  bar.id = "replay";
  bar.innerHTML =
    '<div class="row">' +
    '<button id="rp-play" title="space">Play</button>' +
    '<button id="rp-slower" title="z">&laquo;</button><span id="rp-warp"></span>' +
    '<button id="rp-faster" title="a">&raquo;</button>' +
    '<input id="rp-slider" type="range" min="0" max="1" step="0.01" value="0">' +
    '<span id="rp-time"></span><span id="rp-progress"></span></div>' +
    '<div class="row">Helm: <select id="rp-helm"></select> IPF: <select id="rp-ipf"></select>' +
    ' Var: <select id="rp-var-node"></select><select id="rp-var"></select>' +
    '<button id="rp-var-set">Set</button><button id="rp-var-add">Add</button>' +
    '<button id="rp-var-del">Del</button>' +
    ' Plot: <select id="rp-plot-left"></select><select id="rp-plot-right"></select></div>';
  const panes = document.createElement("div");
  panes.id = "panes";
  panes.innerHTML =
    '<div id="pane-helm" class="hidden"></div>' +
    '<div id="pane-ipf" class="hidden"><div class="ipf-bar"><select id="ipf-choice"></select>' +
    ' <span id="ipf-info"></span></div><canvas id="ipf-canvas" width="360" height="280"></canvas></div>' +
    '<div id="pane-vars" class="hidden"></div>' +
    '<div id="pane-plot" class="hidden"><canvas id="plot-canvas" width="520" height="200"></canvas></div>';
  document.body.appendChild(bar);
  document.body.appendChild(panes);
  const $ = (id) => document.getElementById(id);

  function fmtTime(t) { return t === undefined || t === null ? "" : Number(t).toFixed(2); }
  function option(sel, value, text) {
    const o = document.createElement("option");
    o.value = value; o.textContent = text; sel.appendChild(o);
  }
  function fillSelect(sel, values, none) {
    const keep = sel.value;
    sel.textContent = "";
    if (none !== undefined) option(sel, "", none);
    for (const v of values) option(sel, v[0], v[1]);
    if (Array.from(sel.options).some((o) => o.value === keep)) sel.value = keep;
  }

  // ---- replay control ----
  let dragging = false;
  $("rp-slider").addEventListener("input", () => {
    dragging = true;
    send({ t: "seek", time: Number($("rp-slider").value) });
  });
  $("rp-slider").addEventListener("change", () => { dragging = false; });
  $("rp-play").onclick = () => send({ t: "play", on: "toggle" });
  $("rp-faster").onclick = () => send({ t: "warp", dir: "up" });
  $("rp-slower").onclick = () => send({ t: "warp", dir: "down" });
  function step(d) { send({ t: "step", d: d }); }
  window.addEventListener("keydown", (ev) => {
    if (ev.target.tagName === "SELECT" || ev.target.tagName === "INPUT") return;
    const k = ev.key;
    let used = true;
    if (k === "]") step(ev.ctrlKey ? 0.1 : 1);
    else if (k === "[") step(ev.ctrlKey ? -0.1 : -1);
    else if (k === "}" || k === ">") step(5);
    else if (k === "{" || k === "<") step(-5);
    else if (k === "a" || k === "A") send({ t: "warp", dir: "up" });
    else if (k === "z" && !ev.ctrlKey) send({ t: "warp", dir: "down" });
    else if (k === " ") send({ t: "play", on: "toggle" });
    else if (ipfHover && k.startsWith("Arrow")) {
      if (k === "ArrowLeft") state.ipfYaw -= 10;
      if (k === "ArrowRight") state.ipfYaw += 10;
      if (k === "ArrowUp") state.ipfTilt = Math.max(0, state.ipfTilt - 5);
      if (k === "ArrowDown") state.ipfTilt = Math.min(90, state.ipfTilt + 5);
      drawIpf();
    } else if (ipfHover && (k === "c" || k === "C")) {
      state.ipfChoice = state.ipfChoice === "collective" ? "" : "collective";
      drawIpf();
    } else used = false;
    if (used) { ev.preventDefault(); ev.stopImmediatePropagation(); }
  }, true);

  pmv.on("replay", (m) => {
    state.replay = m;
    const s = $("rp-slider");
    s.min = m.start; s.max = m.end;
    if (!dragging) s.value = m.time;
    $("rp-play").textContent = m.playing ? "Pause" : "Play";
    $("rp-time").textContent = "Time: " + fmtTime(m.time) + " / " + fmtTime(m.end);
    const warp = "x" + (m.warp >= 1 ? m.warp : "1/" + Math.round(1 / m.warp));
    $("rp-warp").textContent = warp;
    $("rp-progress").textContent = m.complete ? "" : "indexing " + Math.round(100 * m.progress) + "%";
    let title = "alogview";
    if (m.playing) {
      title += " (Time Warp = " + (m.warp >= 1 ? m.warp : m.warp.toFixed(3));
      if (m.actual > 0 && Math.abs(m.actual - m.warp) > 0.1 * m.warp) title += " (Actual:" + m.actual.toFixed(2) + ")";
      title += ")";
    } else title += " (PAUSED)";
    document.title = title;
    if (m.nodes) onNodes(m.nodes);
    drawPlot();
  });

  function onNodes(nodes) {
    state.nodes = nodes;
    fillSelect($("rp-helm"), nodes.filter((n) => n.helm).map((n) => [n.name, n.name]), "(none)");
    fillSelect($("rp-ipf"), nodes.filter((n) => n.ipf).map((n) => [n.name, n.name]), "(none)");
    fillSelect($("rp-var-node"), nodes.map((n) => [n.name, n.name]));
    fillVars();
    const numeric = [];
    for (const n of nodes) for (const v of n.vars) if (v[1]) numeric.push([n.name + ":" + v[0], n.name + ":" + v[0]]);
    fillSelect($("rp-plot-left"), numeric, "(left plot)");
    fillSelect($("rp-plot-right"), numeric, "(right plot)");
  }
  function fillVars() {
    const n = state.nodes.find((x) => x.name === $("rp-var-node").value);
    fillSelect($("rp-var"), n ? n.vars.map((v) => [v[0], v[0]]) : []);
  }
  $("rp-var-node").onchange = fillVars;
  $("rp-helm").onchange = () => {
    $("pane-helm").classList.toggle("hidden", !$("rp-helm").value);
    send({ t: "helm", node: $("rp-helm").value });
  };
  $("rp-ipf").onchange = () => {
    $("pane-ipf").classList.toggle("hidden", !$("rp-ipf").value);
    send({ t: "ipf", node: $("rp-ipf").value });
  };
  for (const op of ["set", "add", "del"])
    $("rp-var-" + op).onclick = () => {
      $("pane-vars").classList.remove("hidden");
      send({ t: "vars", op: op, node: $("rp-var-node").value, var: $("rp-var").value });
    };
  for (const side of ["left", "right"])
    $("rp-plot-" + side).onchange = () => {
      const v = $("rp-plot-" + side).value, c = v.indexOf(":");
      $("pane-plot").classList.remove("hidden");
      send({ t: "plot", side: side, node: c < 0 ? "" : v.slice(0, c), var: c < 0 ? "" : v.slice(c + 1) });
      if (!v) { delete state.plots[side]; drawPlot(); }
    };

  // ---- helm pane ----
  function onHelm(m) {
    state.helm = m;
    $("pane-helm").classList.remove("hidden");
    const lines = [];
    lines.push("Helm: " + m.node + "   Time: " + fmtTime(m.time) + "   State: " + (m.state || "n/a"));
    lines.push("Iteration: " + (m.iter || "n/a") + "   IvP functions: " + (m.ofnum || "0") +
               "   Halted: " + (m.halted || "false") + " (" + (m.warnings || "0") + " warnings)");
    lines.push("Mode(s): " + ((m.modes || []).join(", ") || "none"));
    lines.push("Decision: " + (m.domain || "") + "  " + (m.decision || []).map((d) => d[0] + "=" + d[1]).join("  "));
    const titles = { active: "Active", running: "Running", idle: "Idle", disabled: "Disabled", completed: "Completed" };
    for (const g of ["active", "running", "idle", "disabled", "completed"]) {
      const list = (m.groups && m.groups[g]) || [];
      if (g === "disabled" && !list.length) continue;
      lines.push("Behaviors " + titles[g] + ": ----- (" + list.length + ")");
      for (const b of list) {
        let l = "  " + b.name + " [" + Number(b.secs).toFixed(1) + "]";
        if (g === "active") l += " (pwt=" + Number(b.pwt) + ") (pcs=" + b.pcs + ")";
        l += " (upd=" + b.upd + ")";
        lines.push(l);
      }
    }
    const modes = { warnings: ["bhv_warnings", "Behavior Warnings"], errors: ["bhv_errors", "Behavior Errors"],
                    modes: [null, "Mode History"], life: ["life", "Life Events"] };
    let choose = "";
    for (const k in modes) {
      const e = modes[k][0] ? m[modes[k][0]] : null;
      const count = e ? " (" + e.upto + "/" + e.total + ")" : "";
      choose += (k === state.helmMode ? "[x] " : "[ ] ") + modes[k][1] + count + "   ";
    }
    lines.push("", choose);
    const which = modes[state.helmMode][0];
    const list = which ? m[which].list : m.mode_history;
    for (const e of list || []) lines.push("  " + fmtTime(e[0]) + "  " + e[1]);
    $("pane-helm").textContent = lines.join("\n");
  }
  pmv.on("helm", onHelm);
  // A click on the pane shows the next of its lists (warnings, errors, modes, life events).
  $("pane-helm").addEventListener("click", () => {
    const order = ["warnings", "errors", "modes", "life"];
    state.helmMode = order[(order.indexOf(state.helmMode) + 1) % order.length];
    if (state.helm) onHelm(state.helm);
  });

  // ---- IvP function pane ----
  let ipfHover = false;
  $("ipf-canvas").addEventListener("mouseenter", () => { ipfHover = true; });
  $("ipf-canvas").addEventListener("mouseleave", () => { ipfHover = false; });
  $("ipf-choice").onchange = () => { state.ipfChoice = $("ipf-choice").value; drawIpf(); };
  pmv.on("ipf", (m) => {
    state.ipf = m;
    $("pane-ipf").classList.remove("hidden");
    const choices = [];
    if (m.collective) choices.push(["collective", "Collective"]);
    for (const f of m.functions || []) choices.push([f.name, f.name + " (pwt=" + Number(f.pwt) + ")"]);
    fillSelect($("ipf-choice"), choices);
    if (!choices.some((c) => c[0] === state.ipfChoice) && choices.length) state.ipfChoice = choices[0][0];
    $("ipf-choice").value = state.ipfChoice;
    drawIpf();
  });
  // Blue (low) through green and yellow to red (high), as the original colors its functions.
  function ramp(f) {
    f = Math.max(0, Math.min(1, f));
    const stops = [[0, 0, 160], [0, 160, 255], [0, 200, 0], [255, 230, 0], [230, 0, 0]];
    const x = f * (stops.length - 1), i = Math.min(stops.length - 2, Math.floor(x)), u = x - i;
    const c = stops[i].map((a, k) => Math.round(a + (stops[i + 1][k] - a) * u));
    return "rgb(" + c[0] + "," + c[1] + "," + c[2] + ")";
  }
  function chosenIpf() {
    const m = state.ipf;
    if (!m) return null;
    if (state.ipfChoice === "collective" && m.collective) return m.collective;
    return (m.functions || []).find((f) => f.name === state.ipfChoice) || m.collective || (m.functions || [])[0];
  }
  function drawIpf() {
    const cv = $("ipf-canvas"), g = cv.getContext("2d");
    g.fillStyle = "#000"; g.fillRect(0, 0, cv.width, cv.height);
    const f = chosenIpf(), m = state.ipf;
    if (!f || !f.xs) { $("ipf-info").textContent = m ? "no function at this time" : ""; return; }
    $("ipf-info").textContent = "iter " + m.iter + "  pcs " + f.pcs + "  [" + Number(f.min).toFixed(1) + ", " + Number(f.max).toFixed(1) + "]";
    const span = f.max > f.min ? f.max - f.min : 1;
    const yaw = state.ipfYaw * Math.PI / 180, tilt = state.ipfTilt * Math.PI / 180;
    const R = 110, H = 70, cx = cv.width / 2, cy = cv.height / 2 + 30;
    // Course is the angle (north up, clockwise), speed the radius, utility the height.
    const polar = f.xv === "course" && f.yv;
    const ymax = f.ys[f.ys.length - 1] || 1;
    function point(ix, iy, v) {
      let x, y;
      if (polar) {
        const a = f.xs[ix] * Math.PI / 180, r = R * f.ys[iy] / ymax;
        x = r * Math.sin(a); y = r * Math.cos(a);
      } else {
        x = -R + 2 * R * ix / Math.max(1, f.xs.length - 1); y = f.yv ? -R + 2 * R * iy / Math.max(1, f.ys.length - 1) : 0;
      }
      const z = v === null ? 0 : H * (v - f.min) / span;
      const xr = x * Math.cos(yaw) - y * Math.sin(yaw), yr = x * Math.sin(yaw) + y * Math.cos(yaw);
      return [cx + xr, cy - (yr * Math.cos(tilt) + z * Math.sin(tilt)), yr * Math.sin(tilt) - z * Math.cos(tilt)];
    }
    const nx = f.xs.length, ny = f.ys.length, quads = [];
    if (ny === 1) {
      g.strokeStyle = "#f33"; g.beginPath();
      for (let ix = 0; ix < nx; ix++) {
        const v = f.v[ix], px = 20 + (cv.width - 40) * ix / Math.max(1, nx - 1);
        const py = cv.height - 20 - (cv.height - 40) * (v === null ? 0 : (v - f.min) / span);
        if (ix) g.lineTo(px, py); else g.moveTo(px, py);
      }
      g.stroke();
      return;
    }
    const wrap = polar && f.xs[nx - 1] - f.xs[0] > 300;
    for (let iy = 0; iy + 1 < ny; iy++)
      for (let ix = 0; ix < (wrap ? nx : nx - 1); ix++) {
        const jx = (ix + 1) % nx;
        const vs = [f.v[iy * nx + ix], f.v[iy * nx + jx], f.v[(iy + 1) * nx + jx], f.v[(iy + 1) * nx + ix]];
        if (vs.some((v) => v === null)) continue;
        const ps = [point(ix, iy, vs[0]), point(jx, iy, vs[1]), point(jx, iy + 1, vs[2]), point(ix, iy + 1, vs[3])];
        const mean = (vs[0] + vs[1] + vs[2] + vs[3]) / 4;
        quads.push({ ps: ps, depth: ps.reduce((a, p) => a + p[2], 0) / 4, color: ramp((mean - f.min) / span) });
      }
    quads.sort((a, b) => b.depth - a.depth);
    for (const q of quads) {
      g.beginPath();
      g.moveTo(q.ps[0][0], q.ps[0][1]);
      for (let k = 1; k < 4; k++) g.lineTo(q.ps[k][0], q.ps[k][1]);
      g.closePath();
      g.fillStyle = q.color; g.fill();
      g.strokeStyle = q.color; g.lineWidth = 0.5; g.stroke();
    }
    // The pin: the helm's decision, standing above the surface.
    if (polar && m.decision && m.decision.course !== undefined && m.decision.speed !== undefined) {
      const a = m.decision.course * Math.PI / 180, r = R * m.decision.speed / ymax;
      const x = r * Math.sin(a), y = r * Math.cos(a);
      const xr = x * Math.cos(yaw) - y * Math.sin(yaw), yr = x * Math.sin(yaw) + y * Math.cos(yaw);
      const base = [cx + xr, cy - yr * Math.cos(tilt)];
      const top = [cx + xr, cy - (yr * Math.cos(tilt) + 1.3 * H * Math.sin(tilt))];
      g.strokeStyle = "#c0f"; g.lineWidth = 2;
      g.beginPath(); g.moveTo(base[0], base[1]); g.lineTo(top[0], top[1]); g.stroke();
      g.fillStyle = "#c0f"; g.beginPath(); g.arc(top[0], top[1], 4, 0, 2 * Math.PI); g.fill();
    }
    g.fillStyle = "#ccc"; g.font = "11px monospace";
    g.fillText(f.name, 6, 14);
  }

  // ---- variable histories ----
  pmv.on("vars", (m) => {
    state.vars = m;
    $("pane-vars").classList.remove("hidden");
    const esc = (s) => String(s).replace(/[&<>]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;" }[c]));
    let h = "<table><tr><th>Time</th><th>Node</th><th>Variable</th><th>Source</th><th>Aux</th><th>Value</th></tr>";
    const row = (r, cls) => "<tr class='" + cls + "'>" + [fmtTime(r[0]), r[1], r[2], r[3], r[4], r[5]].map((c) => "<td>" + esc(c) + "</td>").join("") + "</tr>";
    for (const r of m.past) h += row(r, "past");
    m.future.forEach((r, i) => { h += row(r, i === 0 ? "future now" : "future"); });
    if (!m.future.length) h += "<tr class='now'><td colspan='6'></td></tr>";
    $("pane-vars").innerHTML = h + "</table>";
    const now = $("pane-vars").querySelector("tr.now");
    if (now) now.scrollIntoView({ block: "center" });
  });

  // ---- log plots ----
  pmv.on("plot", (m) => { state.plots[m.side] = m; $("pane-plot").classList.remove("hidden"); drawPlot(); });
  function drawPlot() {
    const cv = $("plot-canvas"), g = cv.getContext("2d"), r = state.replay;
    g.fillStyle = "#fff"; g.fillRect(0, 0, cv.width, cv.height);
    if (!r) return;
    const x0 = 40, x1 = cv.width - 40, y0 = 10, y1 = cv.height - 20;
    const tx = (t) => x0 + (x1 - x0) * (t - r.start) / Math.max(1e-9, r.end - r.start);
    const colors = { left: "#c00", right: "#00a" };
    for (const side of ["left", "right"]) {
      const p = state.plots[side];
      if (!p || !p.ts) continue;
      const span = p.max > p.min ? p.max - p.min : 1;
      const ty = (v) => y1 - (y1 - y0) * (v - p.min) / span;
      g.strokeStyle = colors[side]; g.lineWidth = 1; g.beginPath();
      p.ts.forEach((t, i) => {
        const x = tx(t);
        if (i) g.lineTo(x, ty(p.hi[i])); else g.moveTo(x, ty(p.hi[i]));
        if (p.lo[i] !== p.hi[i]) g.lineTo(x, ty(p.lo[i]));
      });
      g.stroke();
      g.fillStyle = colors[side]; g.font = "11px sans-serif";
      const label = p.node + ":" + p.var;
      const ax = side === "left" ? 2 : x1 + 2;
      g.fillText(Number(p.max).toFixed(1), ax, y0 + 8);
      g.fillText(Number(p.min).toFixed(1), ax, y1);
      g.fillText(label, side === "left" ? x0 + 4 : x1 - 4 - g.measureText(label).width, y0 + 10);
    }
    g.strokeStyle = "#f00"; g.lineWidth = 2; g.beginPath();
    g.moveTo(tx(r.time), y0); g.lineTo(tx(r.time), y1); g.stroke();
  }
  $("plot-canvas").addEventListener("click", (ev) => {
    const r = state.replay, cv = $("plot-canvas");
    if (!r) return;
    const b = cv.getBoundingClientRect(), x = (ev.clientX - b.left) * cv.width / b.width;
    send({ t: "seek", time: r.start + (r.end - r.start) * (x - 40) / (cv.width - 80) });
  });

  window.alv = {
    state: state,
    seek: (t) => send({ t: "seek", time: t }),
    play: (on) => send({ t: "play", on: on ? "true" : "false" }),
    helm: (node) => { $("rp-helm").value = node; $("rp-helm").onchange(); },
    ipf: (node) => { $("rp-ipf").value = node; $("rp-ipf").onchange(); },
    vars: (node, v) => send({ t: "vars", op: "set", node: node, var: v }),
    plot: (side, node, v) => send({ t: "plot", side: side, node: node, var: v }),
  };
})();
