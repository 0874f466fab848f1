// pMarineViewer's page. The viewer sends what to draw as primitives in local metres (the
// scene's drawing, made in C++: docs/scene-and-rendering.md); this page keeps them by item
// id, draws them on a canvas with its own pan and zoom, and sends back clicks, buttons,
// menu choices and its view. window.pmv is the hook tests and benchmarks read.
"use strict";
(function () {
  const canvas = document.getElementById("map");
  const ctx = canvas.getContext("2d");
  const items = new Map();  // id -> {l, p, max}
  let sorted = null;  // items in layer order, made again after a change
  let outlines = {};
  let hello = null;
  let settings = {};
  let status = null;
  let view = { cx: 0, cy: 0, mpp: 0.5 };
  let userMoved = false;
  let dirty = true;
  let ws = null;
  let background = null;  // {img, x_west, x_east, y_south, y_north}
  let leftKey = "", rightKey = "";
  let selNode = "", selApp = "";
  let continuous = /[?&]bench=1/.test(location.search);
  const stats = { frames: 0, messages: 0, bytes: 0, errors: [], started: performance.now() };
  window.addEventListener("error", (e) => stats.errors.push(String(e.message)));

  function send(obj) {
    if (ws && ws.readyState === 1) ws.send(JSON.stringify(obj));
  }

  // ---- view ----
  function size() {
    const r = canvas.getBoundingClientRect();
    return { w: Math.max(1, Math.round(r.width)), h: Math.max(1, Math.round(r.height)) };
  }
  function toScreen(x, y) {
    const s = size();
    return [(x - view.cx) / view.mpp + s.w / 2, s.h / 2 - (y - view.cy) / view.mpp];
  }
  function toWorld(px, py) {
    const s = size();
    return [view.cx + (px - s.w / 2) * view.mpp, view.cy - (py - s.h / 2) * view.mpp];
  }
  let viewTimer = null;
  function viewChanged(byUser) {
    if (byUser) userMoved = true;
    dirty = true;
    if (viewTimer) return;
    viewTimer = setTimeout(() => {
      viewTimer = null;
      const s = size();
      send({ t: "view", cx: view.cx, cy: view.cy, mpp: view.mpp, w: s.w, h: s.h });
    }, 150);
  }
  function zoom(f) { view.mpp = Math.min(1000, Math.max(0.005, view.mpp / f)); viewChanged(true); }
  function pan(dx, dy) { view.cx += dx; view.cy += dy; viewChanged(true); }

  function contentBounds() {
    let b = null;
    const grow = (x, y) => {
      if (!b) b = { x0: x, x1: x, y0: y, y1: y };
      b.x0 = Math.min(b.x0, x); b.x1 = Math.max(b.x1, x);
      b.y0 = Math.min(b.y0, y); b.y1 = Math.max(b.y1, y);
    };
    for (const it of items.values())
      for (const p of it.p) {
        if (p.k === "text") continue;
        for (let i = 0; i + 1 < p.p.length; i += 2) grow(p.p[i], p.p[i + 1]);
        if (p.k === "circ" && p.p.length >= 2) { grow(p.p[0] - p.r, p.p[1] - p.r); grow(p.p[0] + p.r, p.p[1] + p.r); }
      }
    return b;
  }
  function fit() {
    const b = contentBounds();
    if (!b) return;
    const s = size();
    view.cx = (b.x0 + b.x1) / 2;
    view.cy = (b.y0 + b.y1) / 2;
    const w = Math.max(50, (b.x1 - b.x0) * 1.2), h = Math.max(50, (b.y1 - b.y0) * 1.2);
    view.mpp = Math.max(w / s.w, h / s.h);
    viewChanged(false);
  }

  // ---- drawing ----
  function rgba(hex, a) {
    if (a === undefined || a >= 1) return hex;
    const n = parseInt(hex.slice(1), 16);
    return "rgba(" + (n >> 16) + "," + ((n >> 8) & 255) + "," + (n & 255) + "," + a + ")";
  }
  function path(p, close) {
    ctx.beginPath();
    for (let i = 0; i + 1 < p.length; i += 2) {
      const s = toScreen(p[i], p[i + 1]);
      if (i === 0) ctx.moveTo(s[0], s[1]); else ctx.lineTo(s[0], s[1]);
    }
    if (close) ctx.closePath();
  }
  function stroke(p) {
    if (!p.e || (p.w !== undefined && p.w <= 0)) return;
    ctx.strokeStyle = rgba(p.e, p.ea);
    ctx.lineWidth = p.w === undefined ? 1 : p.w;
    ctx.stroke();
  }
  function fill(p) {
    if (!p.f) return;
    ctx.fillStyle = rgba(p.f, p.fa);
    ctx.fill();
  }
  function drawPrim(p) {
    switch (p.k) {
      case "poly": path(p.p, true); fill(p); stroke(p); break;
      case "line": path(p.p, false); stroke(p); break;
      case "pts": {
        if (!p.e) break;
        const w = p.w === undefined ? 1 : p.w;
        ctx.fillStyle = rgba(p.e, p.ea);
        for (let i = 0; i + 1 < p.p.length; i += 2) {
          const s = toScreen(p.p[i], p.p[i + 1]);
          ctx.fillRect(s[0] - w / 2, s[1] - w / 2, w, w);
        }
        break;
      }
      case "circ": {
        const s = toScreen(p.p[0], p.p[1]);
        ctx.beginPath();
        ctx.arc(s[0], s[1], Math.max(0, p.r / view.mpp), 0, 2 * Math.PI);
        fill(p); stroke(p);
        break;
      }
      case "text": {
        if (!p.e) break;
        const s = toScreen(p.p[0], p.p[1]);
        ctx.fillStyle = p.e;
        ctx.fillText(p.t, s[0] + p.dx, s[1] - p.dy);
        break;
      }
      case "body": {
        const o = outlines[p.s] || outlines.ship;
        if (!o) break;
        const len = Math.max(p.len, p.min * view.mpp);
        const a = p.h * Math.PI / 180, c = Math.cos(a), sn = Math.sin(a);
        const pts = [];
        for (let i = 0; i + 1 < o.length; i += 2) {
          const bx = o[i], by = o[i + 1];
          pts.push(p.p[0] + len * (bx * c + by * sn), p.p[1] + len * (-bx * sn + by * c));
        }
        path(pts, true);
        fill(p);
        ctx.strokeStyle = p.e || "#000";
        ctx.lineWidth = 1;
        ctx.stroke();
        break;
      }
    }
  }
  function drawHash(s) {
    if (!settings.hash_viewable) return;
    const d = settings.hash_delta || 100;
    const [x0, y1] = toWorld(0, 0), [x1, y0] = toWorld(s.w, s.h);
    if ((x1 - x0) / d > 400 || (y1 - y0) / d > 400) return;
    const g = Math.round((settings.hash_shade || 0.65) * 255);
    ctx.strokeStyle = "rgb(" + g + "," + g + "," + g + ")";
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let x = Math.floor(x0 / d) * d; x <= x1; x += d) { const a = toScreen(x, 0)[0]; ctx.moveTo(a, 0); ctx.lineTo(a, s.h); }
    for (let y = Math.floor(y0 / d) * d; y <= y1; y += d) { const b = toScreen(0, y)[1]; ctx.moveTo(0, b); ctx.lineTo(s.w, b); }
    ctx.stroke();
  }
  function draw() {
    const s = size();
    if (canvas.width !== s.w || canvas.height !== s.h) { canvas.width = s.w; canvas.height = s.h; }
    const g = Math.round((settings.back_shade === undefined ? 0.55 : settings.back_shade) * 255);
    ctx.fillStyle = "rgb(" + g + "," + g + "," + g + ")";
    ctx.fillRect(0, 0, s.w, s.h);
    if (background && background.img.complete && settings.tiff_viewable !== false) {
      const a = toScreen(background.x_west, background.y_north), b = toScreen(background.x_east, background.y_south);
      ctx.drawImage(background.img, a[0], a[1], b[0] - a[0], b[1] - a[1]);
    }
    drawHash(s);
    if (!sorted) sorted = Array.from(items.values()).sort((a, b) => a.l - b.l);
    ctx.font = "12px sans-serif";
    for (const it of sorted) for (const p of it.p) drawPrim(p);
    if (settings.datum_viewable !== false) {
      const d = toScreen(0, 0), w = 2 * (settings.datum_size || 2);
      ctx.fillStyle = settings.datum_color_hex || "#ff0000";
      ctx.fillRect(d[0] - w / 2, d[1] - w / 2, w, w);
    }
    stats.frames++;
  }
  function frame() {
    if (settings.center_view && status && !userMoved) {
      const c = centerTarget();
      if (c && (c[0] !== view.cx || c[1] !== view.cy)) { view.cx = c[0]; view.cy = c[1]; dirty = true; }
    }
    if (dirty || continuous) { dirty = false; draw(); }
    requestAnimationFrame(frame);
  }
  function vehicles() {
    const out = {};
    for (const [id, it] of items) {
      if (!id.startsWith("vehicle:")) continue;
      const b = it.p.find((p) => p.k === "body");
      if (b) out[id.slice(8)] = { x: b.p[0], y: b.p[1], heading: b.h, color: b.f, screen: toScreen(b.p[0], b.p[1]) };
    }
    return out;
  }
  function centerTarget() {
    const v = vehicles(), names = Object.keys(v);
    if (!names.length) return null;
    if (settings.center_view === "active" && status && status.active && v[status.active.name])
      return [v[status.active.name].x, v[status.active.name].y];
    let x = 0, y = 0;
    for (const n of names) { x += v[n].x; y += v[n].y; }
    return [x / names.length, y / names.length];
  }

  // ---- messages ----
  function onScene(m) {
    sorted = null;
    if (m.full) items.clear();
    for (const id in m.set) items.set(id, m.set[id]);
    for (const id of m.del) items.delete(id);
    for (const id in m.app) {
      const it = items.get(id);
      if (!it || !it.p.length) continue;
      const p = it.p[0].p;
      for (const v of m.app[id]) p.push(v);
      const max = 2 * (it.max || 100);
      if (p.length > max) p.splice(0, p.length - max);
    }
    if (!userMoved && !(hello && hello.view)) fit();
    dirty = true;
  }
  function fmt(v, n) { return v === undefined || v === null ? "" : Number(v).toFixed(n); }
  function onStatus(m) {
    status = m;
    const a = m.active || {};
    const set = (id, v) => { document.getElementById(id).textContent = v; };
    set("f-vname", a.name || "n/a"); set("f-vtype", a.type || "");
    set("f-x", fmt(a.x, 1)); set("f-y", fmt(a.y, 1)); set("f-lat", fmt(a.lat, 6)); set("f-lon", fmt(a.lon, 6));
    set("f-spd", fmt(a.spd, 2)); set("f-hdg", fmt(a.hdg, 1)); set("f-dep", fmt(a.dep, 1)); set("f-age", fmt(a.age, 1));
    set("f-time", fmt(m.time, 1)); set("f-warp", m.warp);
    const sc = m.scope || {};
    set("scope-time", sc.time === undefined ? "" : fmt(sc.time, 1));
    set("scope-value", sc.value === undefined ? "" : sc.value);
    const sel = document.getElementById("scope-var");
    if (sc.var && sel.value !== sc.var) sel.value = sc.var;
  }
  function paneRow(parent, text, cls, onclick) {
    const d = document.createElement("div");
    d.textContent = text;
    if (cls) d.className = cls;
    d.onclick = onclick;
    parent.appendChild(d);
  }
  function counts(r) { return " " + r.ac + " " + r.cw + " " + r.rw; }
  // The infocast panes show the appcasts or pRealm's realmcasts (content_mode, "a"); the
  // viewer sends both kinds of message and the page draws the one chosen.
  let lastAppcast = null, lastRealm = null;
  function realmMode() { return settings.content_mode === "realmcast"; }
  function onAppcast(m) {
    lastAppcast = m;
    if (realmMode()) return;
    selNode = m.node; selApp = m.app;
    const nodes = document.getElementById("nodes"), apps = document.getElementById("apps");
    nodes.textContent = ""; apps.textContent = "";
    paneRow(nodes, "Node  AC CW RW", "", null);
    for (const n of m.nodes)
      paneRow(nodes, n.name + counts(n), (n.name === m.node ? "sel " : "") + (n.rw ? "warn" : ""),
              () => send({ t: "select", node: n.name, app: "" }));
    paneRow(apps, "App  AC CW RW", "", null);
    for (const a of m.apps)
      paneRow(apps, a.name + counts(a), (a.name === m.app ? "sel " : "") + (a.rw ? "warn" : ""),
              () => send({ t: "select", node: m.node, app: a.name }));
    document.getElementById("report").textContent = m.report;
  }
  // Nodes, then the watch cluster keys; the node's channels (RC: realmcasts received) or the
  // cluster's variables; the realmcast or the cluster's table; the seven format switches.
  const realmSwitches = [["realmcast_show_source", "Source"], ["realmcast_show_community", "Comm"],
                         ["realmcast_show_subscriptions", "Subs"], ["realmcast_show_masked", "Mask"],
                         ["realmcast_wrap_content", "Wrap"], ["realmcast_trunc_content", "Trunc"],
                         ["realmcast_time_format_utc", "UTC"]];
  function onRealmcast(m) {
    lastRealm = m;
    if (!realmMode()) return;
    const nodes = document.getElementById("nodes"), apps = document.getElementById("apps");
    nodes.textContent = ""; apps.textContent = "";
    paneRow(nodes, "Node", "", null);
    for (const n of m.nodes)
      paneRow(nodes, n.name, (n.name === m.node ? "sel " : "") + (n.cluster ? "cluster" : ""),
              () => send({ t: "rselect", node: n.name, channel: "" }));
    const cluster = m.nodes.some((n) => n.cluster && n.name === m.node);
    paneRow(apps, cluster ? "Variable" : "Channel  RC", "", null);
    for (const c of m.channels)
      paneRow(apps, c.name + (cluster ? "" : "  " + c.count), c.name === m.channel ? "sel" : "",
              () => send({ t: "rselect", node: m.node, channel: c.name }));
    document.getElementById("report").textContent = m.lines.join("\n");
    const b = document.getElementById("realm-buttons"); b.textContent = "";
    for (const [name, label] of realmSwitches) {
      const e = document.createElement("button");
      e.textContent = label; e.id = "rc-" + name; e.className = m.format[name] ? "on" : "";
      e.onclick = () => toggle(name);
      b.appendChild(e);
    }
  }
  function showContent() {
    const realm = realmMode();
    const pane = document.getElementById("infocast");
    pane.dataset.scheme = realm ? settings.realmcast_color_scheme : settings.appcast_color_scheme;
    document.getElementById("realm-buttons").classList.toggle("hidden", !realm);
    if (realm && lastRealm) onRealmcast(lastRealm);
    if (!realm && lastAppcast) onAppcast(lastAppcast);
  }
  function setInfocastViewable(on) {
    document.getElementById("infocast").classList.toggle("hidden", !on);
    send({ t: "set", name: "infocast_viewable", value: on ? "true" : "false" });
    dirty = true;
  }
  function menuItem(menu, text, state, onclick) {
    const d = document.createElement("div");
    d.textContent = text;
    if (state === true) d.className = "on"; else if (state === false) d.className = "off";
    d.onclick = onclick;
    menu.appendChild(d);
    return d;
  }
  function toggle(name) { send({ t: "set", name: name, value: "toggle" }); }
  function buildMenus() {
    const bv = document.getElementById("menu-backview"); bv.textContent = "";
    for (const n of ["hash_viewable", "tiff_viewable", "datum_viewable", "full_screen"])
      menuItem(bv, n, !!settings[n], () => (n === "full_screen" ? fullScreen(!settings.full_screen) : toggle(n)));
    menuItem(bv, "zoom in (i)", null, () => zoom(1.25));
    menuItem(bv, "zoom out (o)", null, () => zoom(0.8));
    menuItem(bv, "fit all (ctrl+z)", null, () => { userMoved = false; fit(); });
    const ga = document.getElementById("menu-geoattr"); ga.textContent = "";
    for (const k of ["polygon", "seglist", "point", "circle", "vector", "seglr", "marker", "grid",
                     "range_pulse", "comms_pulse"]) {
      menuItem(ga, k + "_viewable_all", settings[k + "_viewable_all"] !== false, () => toggle(k + "_viewable_all"));
      menuItem(ga, k + "_viewable_labels", settings[k + "_viewable_labels"] !== false, () => toggle(k + "_viewable_labels"));
    }
    const vm = document.getElementById("menu-vehicles"); vm.textContent = "";
    for (const n of ["vehicles_viewable", "trails_viewable", "trails_connect_viewable"])
      menuItem(vm, n, !!settings[n], () => toggle(n));
    for (const mode of ["names", "names+mode", "names+shortmode", "names+depth", "off"])
      menuItem(vm, "vehicles_name_mode=" + mode, settings.vehicles_name_mode === mode,
               () => send({ t: "set", name: "vehicles_name_mode", value: mode }));
    for (const c of ["active", "average"])
      menuItem(vm, "center_view=" + c, settings.center_view === c, () => { userMoved = false; send({ t: "set", name: "center_view", value: c }); });
    menuItem(vm, "cycle active vehicle (v)", null, () => send({ t: "cmd", c: "cycle_active" }));
    menuItem(vm, "remove stale vehicles (alt+k)", null, () => send({ t: "cmd", c: "remove_stale" }));
    menuItem(vm, "clear all trails (ctrl+9)", null, () => send({ t: "cmd", c: "clear_trails" }));
    const ic = document.getElementById("menu-infocast"); ic.textContent = "";
    const pane = document.getElementById("infocast");
    menuItem(ic, "infocast_viewable (ctrl+a)", !pane.classList.contains("hidden"), () => { setInfocastViewable(pane.classList.contains("hidden")); buildMenus(); });
    for (const c of ["appcast", "realmcast"])
      menuItem(ic, "content_mode=" + c + " (a)", settings.content_mode === c, () => send({ t: "set", name: "content_mode", value: c }));
    for (const r of ["paused", "events", "streaming"])
      menuItem(ic, "refresh_mode=" + r, settings.refresh_mode === r, () => send({ t: "set", name: "refresh_mode", value: r }));
    for (const [name] of realmSwitches)
      menuItem(ic, name, lastRealm ? !!lastRealm.format[name] : null, () => toggle(name));
    for (const [name, key] of [["appcast_color_scheme", "alt+a"], ["realmcast_color_scheme", "alt+A"]])
      menuItem(ic, name + "=" + settings[name] + " (" + key + ")", null, () => send({ t: "set", name: name, value: "cycle" }));
  }
  function fullScreen(on) {
    settings.full_screen = on;
    document.getElementById("bottom").classList.toggle("hidden", on);
    document.getElementById("infocast").classList.toggle("hidden", on || !hello.infocast.viewable);
    dirty = true;
  }
  function onHello(m) {
    hello = m;
    outlines = m.outlines;
    document.getElementById("title").textContent = m.title;
    document.title = m.title;
    if (m.view) { view = m.view; userMoved = false; }
    const b = document.getElementById("buttons"); b.textContent = "";
    for (const btn of m.buttons) {
      const e = document.createElement("button");
      e.textContent = btn.label; e.title = btn.tip; e.id = "button-" + btn.i;
      e.onclick = () => send({ t: "button", i: btn.i });
      b.appendChild(e);
    }
    const am = document.getElementById("menu-action"); am.textContent = "";
    document.getElementById("menu-action-wrap").style.display = m.actions.length ? "" : "none";
    m.actions.forEach((a, i) => {
      menuItem(am, a.label + (a.key ? "   <" + a.key + ">" : ""), null, () => send({ t: "action", i: i }));
      if (a.sep) am.appendChild(document.createElement("hr"));
    });
    const cm = document.getElementById("menu-context"); cm.textContent = "";
    document.getElementById("menu-context-wrap").style.display = m.left.length || m.right.length ? "" : "none";
    leftKey = m.left.length ? m.left[0] : ""; rightKey = m.right.length ? m.right[0] : "";
    const ctxMenu = () => {
      cm.textContent = "";
      for (const [side, keys] of [["left", m.left], ["right", m.right]]) {
        if (!keys.length) continue;
        for (const k of ["no-action"].concat(keys))
          menuItem(cm, side + "_context: " + k, (side === "left" ? leftKey : rightKey) === k, () => {
            if (side === "left") leftKey = k; else rightKey = k;
            ctxMenu();
          });
      }
    };
    ctxMenu();
    const sel = document.getElementById("scope-var"); sel.textContent = "";
    for (const v of m.scope) { const o = document.createElement("option"); o.textContent = v; sel.appendChild(o); }
    sel.onchange = () => send({ t: "scope", "var": sel.value });
    if (m.background) {
      const img = new Image();
      img.onload = () => { dirty = true; };
      img.src = m.background.url;
      background = Object.assign({ img: img }, m.background);
    }
    document.getElementById("infocast").classList.toggle("hidden", !m.infocast.viewable);
    document.getElementById("infocast").style.width = m.infocast.width + "%";
    buildCommander();
    fullScreen(!!m.full_screen);
    dirty = true;
  }
  function buildCommander() {
    const panes = document.getElementById("cmd-panes"); panes.textContent = "";
    for (const r in hello.commander) {
      const h = document.createElement("h4"); h.textContent = r; panes.appendChild(h);
      for (const label of hello.commander[r]) {
        const e = document.createElement("button"); e.textContent = label;
        e.onclick = () => send({ t: "commander", label: label, receiver: r });
        panes.appendChild(e);
      }
    }
  }
  // Messages of other kinds go to the handlers a page's own script registers (pmv.on):
  // alogview's replay panes, for one.
  const handlers = {};
  function onMessage(ev) {
    stats.messages++;
    stats.bytes += ev.data.length;
    const m = JSON.parse(ev.data);
    if (m.t === "hello") onHello(m);
    else if (m.t === "scene") onScene(m);
    else if (m.t === "status") onStatus(m);
    else if (m.t === "appcast") onAppcast(m);
    else if (m.t === "realmcast") { onRealmcast(m); buildMenus(); }
    else if (m.t === "settings") { settings = m.values; buildMenus(); showContent(); dirty = true; }
    else if (m.t === "posted") {
      const log = document.getElementById("cmd-log");
      log.textContent = m.pokes.join("\n") + "\n" + log.textContent.slice(0, 4000);
      stats.lastPosted = m.pokes;
    }
    else if (handlers[m.t]) handlers[m.t](m);
  }
  function connect() {
    ws = new WebSocket((location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/ws");
    ws.onopen = () => { document.getElementById("conn").textContent = "live"; const s = size(); send({ t: "hello", w: s.w, h: s.h }); };
    ws.onmessage = onMessage;
    ws.onclose = () => { document.getElementById("conn").textContent = "disconnected; retrying"; setTimeout(connect, 1000); };
  }

  // ---- input ----
  function click(ev, side) {
    const r = canvas.getBoundingClientRect();
    const w = toWorld(ev.clientX - r.left, ev.clientY - r.top);
    send({ t: "click", side: side, x: w[0], y: w[1], key: side === "left" ? leftKey : rightKey });
  }
  let drag = null;
  canvas.addEventListener("mousedown", (ev) => { if (ev.button === 0) drag = { x: ev.clientX, y: ev.clientY, moved: false }; });
  window.addEventListener("mousemove", (ev) => {
    if (!drag) return;
    const dx = ev.clientX - drag.x, dy = ev.clientY - drag.y;
    if (!drag.moved && Math.abs(dx) + Math.abs(dy) < 4) return;
    drag.moved = true;
    pan(-dx * view.mpp, dy * view.mpp);
    drag.x = ev.clientX; drag.y = ev.clientY;
  });
  window.addEventListener("mouseup", (ev) => {
    if (drag && !drag.moved && ev.button === 0 && ev.target === canvas) click(ev, "left");
    drag = null;
  });
  canvas.addEventListener("contextmenu", (ev) => { ev.preventDefault(); click(ev, "right"); });
  canvas.addEventListener("wheel", (ev) => {
    ev.preventDefault();
    const r = canvas.getBoundingClientRect();
    const before = toWorld(ev.clientX - r.left, ev.clientY - r.top);
    zoom(ev.deltaY < 0 ? 1.15 : 1 / 1.15);
    const after = toWorld(ev.clientX - r.left, ev.clientY - r.top);
    pan(before[0] - after[0], before[1] - after[1]);
  }, { passive: false });
  window.addEventListener("keydown", (ev) => {
    if (ev.target.tagName === "SELECT" || ev.target.tagName === "INPUT") return;
    const step = ev.ctrlKey ? 0.1 : ev.altKey ? 1 : 20;
    const k = ev.key;
    if (k === "ArrowLeft") pan(-step, 0);
    else if (k === "ArrowRight") pan(step, 0);
    else if (k === "ArrowUp") pan(0, step);
    else if (k === "ArrowDown") pan(0, -step);
    else if (k === "i" || k === "I") zoom(1.25);
    else if (k === "o" || k === "O") zoom(0.8);
    else if (k === "z" && ev.ctrlKey) { userMoved = false; fit(); }
    else if (k === "v" || k === "V") send({ t: "cmd", c: "cycle_active" });
    else if (k === "t" || k === "T") toggle("trails_viewable");
    else if (k === "y" || k === "Y") toggle("trails_connect_viewable");
    else if (k === "h" || k === "H") toggle("hash_viewable");
    else if (k === "b" || k === "B") toggle("tiff_viewable");
    else if (k === "f" || k === "F") fullScreen(!settings.full_screen);
    else if ((k === "a" || k === "A") && ev.ctrlKey) setInfocastViewable(document.getElementById("infocast").classList.contains("hidden"));
    else if ((k === "a" || k === "A") && ev.altKey) send({ t: "set", name: k === "a" ? "appcast_color_scheme" : "realmcast_color_scheme", value: "cycle" });
    else if (k === "a" || k === "A") send({ t: "set", name: "content_mode", value: "toggle" });
    else if (k === "c") { userMoved = false; send({ t: "set", name: "center_view", value: "average" }); }
    else if (k === "C") { userMoved = false; send({ t: "set", name: "center_view", value: "active" }); }
    else if (k === "k" && ev.altKey) send({ t: "cmd", c: "remove_stale" });
    else if (k === "9" && ev.ctrlKey) send({ t: "cmd", c: "clear_trails" });
    else if (k === " ") { document.getElementById("commander").classList.toggle("hidden"); ev.preventDefault(); }
    else return;
    ev.preventDefault();
  });
  window.addEventListener("resize", () => { dirty = true; viewChanged(false); });

  window.pmv = {
    vehicles: vehicles,
    items: () => items,
    view: () => Object.assign({}, view, size()),
    toScreen: toScreen,
    toWorld: toWorld,
    stats: stats,
    status: () => status,
    settings: () => settings,
    report: () => document.getElementById("report").textContent,
    appSelection: () => ({ node: selNode, app: selApp }),
    realmcast: () => lastRealm,
    setContinuous: (on) => { continuous = on; },
    send: send,
    on: (type, fn) => { handlers[type] = fn; },
    redraw: () => { dirty = true; },
  };
  connect();
  requestAnimationFrame(frame);
})();
