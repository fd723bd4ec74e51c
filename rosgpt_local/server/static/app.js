// rosgpt_local web page: text or speech -> POST api/execute -> commands, step table, animation.
// Relative URLs only, so the page works behind any host, port or path prefix; no libraries.
"use strict";

const $ = (id) => document.getElementById(id);
const canvas = $("canvas"), ctx = canvas.getContext("2d");
let world = null, animation = null, poses = [];
let languages = [], lang = null, health = null, rec = null;

// -- languages: the page's messages and the speech recognition language (api/languages) ---------
// msg("translated", {ms: 120}) -> "translated in 120 ms" in the chosen language; before the
// languages have loaded (server unreachable), the key's English fallback or the key itself.
const FALLBACK = { unreachable: "server unreachable", connecting: "connecting…" };
function msg(key, vars = {}) {
  const text = (lang && lang.messages[key]) || FALLBACK[key] || key;
  return text.replace(/\{(\w+)\}/g, (_, k) => (k in vars ? vars[k] : `{${k}}`));
}

// The saved choice, else the browser's first language the page has, else English.
function initialLanguage() {
  const saved = localStorage.getItem("rosgpt-lang");
  if (languages.some((l) => l.code === saved)) return saved;
  for (const tag of navigator.languages || [navigator.language || "en"]) {
    const code = tag.toLowerCase().split("-")[0];
    if (languages.some((l) => l.code === code)) return code;
  }
  return "en";
}

function applyLanguage(code) {
  lang = languages.find((l) => l.code === code) || languages[0];
  localStorage.setItem("rosgpt-lang", lang.code);
  document.documentElement.lang = lang.code;
  $("lang").value = lang.code;
  for (const el of document.querySelectorAll("[data-i18n]")) el.textContent = msg(el.dataset.i18n);
  for (const el of document.querySelectorAll("[data-i18n-placeholder]")) el.placeholder = msg(el.dataset.i18nPlaceholder);
  for (const el of document.querySelectorAll("[data-i18n-title]")) el.title = msg(el.dataset.i18nTitle);
  if (rec) rec.lang = lang.speech;
  $("mic").dataset.lang = lang.speech;  // what the recogniser listens for (tests read it)
  if (!Recognition) $("mic-status").textContent = msg("no_speech");
  showHealth();
}

async function loadLanguages() {
  try {
    const r = await fetch("api/languages");
    const found = r.ok ? await r.json() : null;
    if (!Array.isArray(found) || !found.length) return;
    languages = found;
  } catch (e) {
    return;  // the page stays in English; pollHealth reports the server unreachable
  }
  const select = $("lang");
  for (const l of languages) select.add(new Option(l.name, l.code));
  select.addEventListener("change", () => applyLanguage(select.value));
  applyLanguage(initialLanguage());
}

function setStatus(text, isError = false) {
  $("status").textContent = text;
  $("status").className = "note" + (isError ? " error" : "");
}

// -- health: poll until the model is ready -----------------------------------------------------
async function pollHealth() {
  try {
    const r = await fetch("healthz");
    health = await r.json();
    showHealth();
    $("send").disabled = health.status !== "ready";
    if (health.status === "failed") setStatus(health.error || msg("failed"), true);
    if (health.status === "ready") { if (!world) await loadWorld(); return; }
  } catch (e) {
    $("health").textContent = msg("unreachable");
  }
  setTimeout(pollHealth, 1000);
}

// The pill, and a note where the chosen language is not one the model was trained to read.
function showHealth() {
  if (!health) return;
  const pill = $("health");
  pill.className = "pill " + health.status;
  pill.textContent = health.status === "ready" ? `${msg("ready")} · ${health.model} · ${health.mode}` :
    msg(health.status === "failed" ? "failed" : "loading");
  const read = health.languages || [];
  const name = (code) => (languages.find((l) => l.code === code) || { name: code }).name;
  $("lang-note").textContent = health.status === "ready" && lang && !read.includes(lang.code) ?
    msg("untrained", { model: health.model, languages: read.map(name).join(", ") }) : "";
}

// -- drawing -----------------------------------------------------------------------------------
function transform() {
  const [x0, y0, x1, y1] = world.bounds, pad = 20;
  const s = Math.min((canvas.width - 2 * pad) / (x1 - x0), (canvas.height - 2 * pad) / (y1 - y0));
  return { s, tx: (x) => pad + (x - x0) * s, ty: (y) => canvas.height - pad - (y - y0) * s };
}

// The arm (simulator robotic_arm) is seen from the side: the floor, and its links at a pose.
function drawArm(tx, ty, pose) {
  ctx.strokeStyle = "#666"; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(tx(world.bounds[0]), ty(0)); ctx.lineTo(tx(world.bounds[2]), ty(0)); ctx.stroke();
  if (!pose) return;
  const [sx, sy] = pose.points[0];
  ctx.strokeStyle = "#1b5e20"; ctx.lineWidth = 6;
  ctx.beginPath();
  pose.points.forEach(([x, y], i) => (i ? ctx.lineTo(tx(x), ty(y)) : ctx.moveTo(tx(x), ty(y))));
  ctx.stroke();
  const [ox, oy] = pose.object;
  ctx.fillStyle = pose.holding ? "#fb8c00" : "#8d6e63";
  ctx.fillRect(tx(ox) - 6, ty(oy) - 6, 12, 12);
  canvas.dataset.armX = pose.points[pose.points.length - 1][0].toFixed(3);
  canvas.dataset.baseX = sx.toFixed(3) + "," + sy.toFixed(3);
}

function drawWorld(trail = [], robot = null, pose = null) {
  if (!world) return;
  const { s, tx, ty } = transform();
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.lineCap = "round";
  ctx.strokeStyle = "#333"; ctx.lineWidth = Math.max(2, world.wall_thickness * s);
  for (const [x1, y1, x2, y2] of world.walls) {
    ctx.beginPath(); ctx.moveTo(tx(x1), ty(y1)); ctx.lineTo(tx(x2), ty(y2)); ctx.stroke();
  }
  ctx.fillStyle = "#c9b79c";
  for (const ob of world.obstacles) {
    ctx.beginPath();
    ob.polygon.forEach(([x, y], i) => (i ? ctx.lineTo(tx(x), ty(y)) : ctx.moveTo(tx(x), ty(y))));
    ctx.closePath(); ctx.fill();
  }
  ctx.font = "12px system-ui"; ctx.textAlign = "center";
  for (const p of world.places) {
    ctx.fillStyle = "#1565c0";
    ctx.beginPath(); ctx.arc(tx(p.x), ty(p.y), 3, 0, 2 * Math.PI); ctx.fill();
    ctx.fillText(p.name, tx(p.x), ty(p.y) - 7);
  }
  if (trail.length > 1) {
    ctx.strokeStyle = "#e65100"; ctx.lineWidth = 2;
    ctx.beginPath();
    trail.forEach((p, i) => (i ? ctx.lineTo(tx(p[1]), ty(p[2])) : ctx.moveTo(tx(p[1]), ty(p[2]))));
    ctx.stroke();
  }
  if (world.simulator === "robotic_arm") { drawArm(tx, ty, pose); return; }
  if (robot) {
    const [x, y, yaw] = robot, r = Math.max(6, 0.2 * s);
    ctx.fillStyle = "#43a047"; ctx.strokeStyle = "#1b5e20"; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(tx(x), ty(y), r, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    ctx.beginPath(); ctx.moveTo(tx(x), ty(y));
    ctx.lineTo(tx(x) + Math.cos(yaw) * r, ty(y) - Math.sin(yaw) * r); ctx.stroke();
    canvas.dataset.robotX = x.toFixed(3); canvas.dataset.robotY = y.toFixed(3);
    if (robot.length > 3) {  // a drone: its altitude
      ctx.fillStyle = "#333"; ctx.textAlign = "left";
      ctx.fillText(`altitude ${robot[3].toFixed(1)} m`, 24, 24);
      canvas.dataset.altitude = robot[3].toFixed(2);
    }
  }
}

async function loadWorld(robot = null) {
  const r = await fetch("api/world" + (robot ? `?robot=${encodeURIComponent(robot)}` : ""));
  if (!r.ok) return;
  world = await r.json();
  const select = $("robot");
  if (!select.options.length) {
    for (const name of world.robots) select.add(new Option(name, name));
  }
  select.value = world.robot;
  canvas.dataset.robot = world.robot;
  poses = [];
  const start = world.places.find((p) => p.name === world.start);
  drawWorld([], start ? [start.x, start.y, start.yaw || 0] : null);
}

// Replays the trajectory [t, x, y, yaw, step(, altitude)] at 4x real time (long plans: at most
// ~8 s); an arm shows its pose after the step before the one running.
function animate(traj) {
  if (animation) cancelAnimationFrame(animation);
  canvas.dataset.animation = "running";
  if (!traj.length) { canvas.dataset.animation = "done"; return; }
  const t0 = traj[0][0], t1 = traj[traj.length - 1][0];
  const speed = Math.max(4, (t1 - t0) / 8);
  const wall0 = performance.now();
  let i = 0;
  const frame = (now) => {
    const t = t0 + ((now - wall0) / 1000) * speed;
    while (i < traj.length - 1 && traj[i + 1][0] <= t) i++;
    const p = traj[i];
    const pose = poses.filter((q) => q.step < p[4]).pop() || poses[0];
    drawWorld(traj.slice(0, i + 1), p.length > 5 ? [p[1], p[2], p[3], p[5]] : [p[1], p[2], p[3]],
      i === traj.length - 1 ? poses[poses.length - 1] : pose);
    if (i < traj.length - 1) animation = requestAnimationFrame(frame);
    else { animation = null; canvas.dataset.animation = "done"; }
  };
  animation = requestAnimationFrame(frame);
}

// -- results -----------------------------------------------------------------------------------
// The parts of the text that became no step, and why ("not done: vacuum under the bed (no such action)").
function showDropped(parts) {
  const ul = $("dropped");
  ul.replaceChildren(...(parts || []).map((d) => {
    const li = document.createElement("li");
    li.textContent = msg("not_done", { text: d.text, reason: d.reason });
    return li;
  }));
}

function showSteps(report) {
  const body = $("steps").querySelector("tbody");
  body.innerHTML = "";
  for (const s of report ? report.steps : []) {
    const tr = document.createElement("tr");
    const moved = ["rejected", "skipped"].includes(s.status) ? "" :
      `${s.distance.toFixed(2)} m, ${s.rotation_deg.toFixed(1)}°`;
    for (const [text, cls] of [[s.index], [s.action], [s.status, s.status], [moved], [s.message || s.warnings.join("; ")]]) {
      const td = document.createElement("td");
      td.textContent = text; if (cls) td.className = cls; tr.appendChild(td);
    }
    tr.dataset.status = s.status;
    body.appendChild(tr);
  }
  const fp = report && report.final_pose;
  const last = report && report.steps.length ? report.steps[report.steps.length - 1] : null;
  const alt = last && last.end_altitude !== undefined ? `, ${msg("altitude")} ${last.end_altitude.toFixed(1)} m` : "";
  $("final-pose").textContent = fp ?
    `${msg("final_pose")}: x=${fp.x.toFixed(2)} m, y=${fp.y.toFixed(2)} m, yaw=${fp.yaw_deg.toFixed(0)}°${alt} · ` +
    msg("simulated", { s: report.sim_time.toFixed(1) }) : "";
}

async function send(text) {
  $("send").disabled = true;
  setStatus(msg("translating"));
  $("commands").textContent = "…";
  try {
    // A JSON list is run as commands, for any robot; other text is translated first.
    let commands = null;
    if (text.startsWith("[")) {
      try { commands = JSON.parse(text); } catch (e) { setStatus(msg("not_json", { error: e.message }), true); return; }
    }
    const body = commands ? { commands, robot: $("robot").value } :
      { text, mode: $("free").checked ? "free" : "constrained", robot: $("robot").value };
    const r = await fetch("api/execute", {
      method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body),
    });
    let data;
    try { data = await r.json(); } catch (e) { data = { detail: `HTTP ${r.status}` }; }
    if (!r.ok) {
      setStatus(msg("http_error", { status: r.status, detail: data.detail }), true);
      $("commands").textContent = "–";
      showDropped([]);
      return;
    }
    const t = data.translation;
    showDropped(t ? t.dropped : []);
    if (t) {
      $("commands").textContent = t.commands === null ? msg("no_valid", { status: t.status }) :
        JSON.stringify(t.commands, null, 2);
      setStatus(msg("translated", { ms: t.latency_ms.toFixed(0) }) + (t.warnings.length ? ` · ${t.warnings.join("; ")}` : ""));
    } else {
      $("commands").textContent = JSON.stringify(commands, null, 2);
      setStatus(msg("ran_list"));
    }
    showSteps(data.report);
    poses = data.report && data.report.poses ? data.report.poses : [];
    if (data.report) animate(data.report.trajectory);
  } catch (e) {
    setStatus(msg("request_failed", { error: e }), true);
  } finally {
    $("send").disabled = false;
  }
}

$("form").addEventListener("submit", (ev) => {
  ev.preventDefault();
  const text = $("command").value.trim();
  if (!text) { setStatus(msg("empty"), true); return; }
  send(text);
});

// -- speech (Web Speech API where the browser has it) ------------------------------------------
const Recognition = window.SpeechRecognition || window.webkitSpeechRecognition;
// It listens in the chosen language (applyLanguage sets rec.lang from api/languages).
if (!Recognition) {
  $("mic").disabled = true;
  $("mic-status").textContent = msg("no_speech");
} else {
  rec = new Recognition();
  rec.lang = "en-US"; rec.interimResults = false; rec.maxAlternatives = 1;
  rec.onresult = (ev) => {
    const text = ev.results[0][0].transcript;
    $("command").value = text;
    $("mic-status").textContent = msg("heard", { text });
    send(text);
  };
  rec.onerror = (ev) => { $("mic-status").textContent = msg("speech_failed", { error: ev.error }); };
  rec.onend = () => { $("mic").textContent = msg("speak"); };
  $("mic").addEventListener("click", () => {
    $("mic").textContent = msg("listening");
    $("mic-status").textContent = "";
    rec.start();
  });
}

$("robot").addEventListener("change", () => loadWorld($("robot").value));
$("send").disabled = true;
loadLanguages().finally(pollHealth);  // health is polled whatever became of the languages
