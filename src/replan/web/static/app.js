// The replan page: one session at a time, every action a call to the local server, the
// session id in the URL so that a reload (or a server restart) shows the same session.
import { renderTree } from "./graph.js";
import { startRecording } from "./mic.js";
import { renderVerify } from "./verify.js";

const $ = (id) => document.getElementById(id);
const state = { info: null, session: null, busy: false };

// ---------------------------------------------------------------- helpers

async function api(method, url, body) {
  const opts = { method, headers: {} };
  if (body instanceof FormData) opts.body = body;
  else if (body !== undefined) {
    opts.body = JSON.stringify(body);
    opts.headers["Content-Type"] = "application/json";
  }
  const res = await fetch(url, opts);
  const data = res.headers.get("content-type")?.includes("json") ? await res.json() : await res.text();
  if (!res.ok) throw new Error(typeof data === "object" && data.detail ? data.detail : `HTTP ${res.status}`);
  return data;
}

function toast(message, kind = "error") {
  const t = $("toast");
  t.textContent = message;
  t.className = kind;
  t.hidden = false;
  clearTimeout(toast.timer);
  toast.timer = setTimeout(() => { t.hidden = true; }, kind === "error" ? 9000 : 3500);
}

function node(tag, attrs = {}, ...kids) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else if (v !== false && v !== undefined && v !== null) e.setAttribute(k, v === true ? "" : v);
  }
  for (const k of kids) e.append(k);
  return e;
}

function option(value, text, selected) {
  const o = node("option", { value }, text ?? value);
  o.selected = selected === true;
  return o;
}

async function guarded(button, fn) {
  if (state.busy) return;
  state.busy = true;
  const buttons = document.querySelectorAll("button");
  buttons.forEach((b) => { b.dataset.wasDisabled = b.disabled; b.disabled = true; });
  try { await fn(); } catch (err) { toast(err.message); } finally {
    buttons.forEach((b) => { b.disabled = b.dataset.wasDisabled === "true"; });
    state.busy = false;
  }
}

const sid = () => state.session?.id;

// ---------------------------------------------------------------- start panel

async function loadInfo() {
  const info = await api("GET", "/api/info");
  state.info = info;
  const ex = $("example-select");
  ex.replaceChildren(...info.examples.map((e) => option(e.name, `${e.name}: ${e.description}`)));
  const demos = $("demo-select");
  demos.replaceChildren(...info.demos.map((d) => option(d.name, `${d.name}: ${d.description}`)));
  $("demo-row").hidden = info.demos.length === 0;
  $("backend-badge").textContent = info.settings.backend;
  await loadSessionList();
}

async function loadSessionList() {
  const list = await api("GET", "/api/sessions");
  $("session-select").replaceChildren(...list.map((s) => option(s.id, `#${s.id} ${s.name} · ${s.created_at.slice(0, 16).replace("T", " ")} · v${s.head}`, s.id === sid())));
}

async function createFrom(url, body) {
  const res = await api("POST", url, body);
  if (res.session) await openSession(res.session.id);
  if (res.job) await followJob(res.job);
  await loadSessionList();
}

async function followJob(job) {
  const box = $("job");
  box.hidden = false;
  try {
    for (;;) {
      $("job-text").textContent = `${job.kind}: ${job.message || job.state}`;
      $("job-progress").value = job.progress;
      if (job.state === "done" || job.state === "failed") break;
      await new Promise((r) => setTimeout(r, 400));
      job = await api("GET", `/api/jobs/${job.id}`);
    }
    if (job.state === "failed") throw new Error(`${job.kind} failed: ${job.message}`);
  } finally {
    box.hidden = true;
    const target = job.result?.session ?? sid();
    if (target) await openSession(target);
  }
  return job;
}

// ---------------------------------------------------------------- session rendering

async function openSession(id) {
  const s = await api("GET", `/api/sessions/${encodeURIComponent(id)}`);
  state.session = s;
  localStorage.setItem("replan.session", s.id);
  const url = new URL(location.href);
  url.searchParams.set("session", s.id);
  history.replaceState(null, "", url);
  render();
  if (s.job && s.job.state !== "done" && s.job.state !== "failed" && !state.following) {
    state.following = true;
    followJob(s.job).catch((e) => toast(e.message)).finally(() => { state.following = false; });
  }
}

function render() {
  const s = state.session;
  $("session-name").textContent = `${s.name} · ${s.source.kind}${s.source.name ? " " + s.source.name : ""}`;
  renderDemo(s.vision);
  const cur = s.current;
  for (const id of ["plan", "refine", "export", "verify"]) $(id).hidden = !cur;
  if (!cur) return;
  $("version-title").textContent = `version ${cur.n}${cur.request ? " · " + cur.request : ""}`;
  renderTree($("graph"), cur.tree);
  renderPoses(cur.poses, s.catalog);
  renderResult(cur);
  renderVersions(s);
  renderVerify(s.verify);
  $("dl-exe").href = `/api/sessions/${s.id}/export/exe.xml`;
  $("dl-sem").href = `/api/sessions/${s.id}/export/sem.xml`;
  $("xml-preview").textContent = cur.sem_xml;
}

function renderDemo(vision) {
  $("demo").hidden = !vision;
  if (!vision) return;
  const video = $("video");
  if (vision.video_url && video.getAttribute("src") !== vision.video_url) video.src = vision.video_url;
  video.hidden = !vision.video_url;
  const tl = $("timeline");
  const marks = vision.key_instants.map((k) => {
    const pct = vision.duration_s ? (100 * k.t_s) / vision.duration_s : 0;
    const m = node("div", { class: "mark", style: `left:${pct}%`, "data-t": k.t_s, title: `${k.label} at ${k.t_s.toFixed(2)} s`,
      onclick: () => { video.currentTime = k.t_s; } }, node("span", {}, k.label));
    return m;
  });
  tl.replaceChildren(...marks);
  $("vision-warnings").replaceChildren(...vision.warnings.map((w) => node("li", {}, `warning: ${w}`)));
  $("mi-figure").hidden = !vision.mi_plot_url;
  if (vision.mi_plot_url) $("mi-plot").src = vision.mi_plot_url;
}

function renderPoses(poses, catalog) {
  const box = $("poses");
  box.replaceChildren();
  const { verticals, axes } = state.info;
  for (const traj of poses) {
    box.append(node("div", { class: "traj-title" },
      `${traj.object} relative to ${traj.reference} · stiffness ${traj.stiffness}`));
    const ips = catalog[traj.reference] || [];
    const rows = traj.waypoints.map((w) => poseRow(traj, w, ips, verticals, axes));
    box.append(node("table", { class: "poses", "data-path": traj.path },
      node("thead", {}, node("tr", {}, ...["TP", "interaction point", "vertical", "axis", "angle [°]", "duration [s]", ""]
        .map((h) => node("th", {}, h)))),
      node("tbody", {}, ...rows)));
  }
}

function poseRow(traj, w, ips, verticals, axes) {
  const ip = node("select", { class: "ip" }, ...ips.map((n) => option(n, n, n === w.ip)));
  const vertical = node("select", { class: "vertical" }, ...verticals.map((n) => option(n, n, n === w.vertical)));
  const axis = node("select", { class: "axis" }, ...axes.map((n) => option(n, n, n === w.axis)));
  const angle = node("input", { class: "angle", type: "number", step: "1", min: "-179", max: "180", value: w.angle_deg });
  const duration = node("input", { class: "duration", type: "number", step: "0.1", min: "0.1", value: w.duration_s });
  const apply = node("button", { type: "button", class: "apply", disabled: true }, "Apply");
  const dirty = () => { apply.disabled = false; };
  [ip, vertical, axis, angle, duration].forEach((e) => e.addEventListener("change", dirty));
  [angle, duration].forEach((e) => e.addEventListener("input", dirty));
  apply.addEventListener("click", () => guarded(apply, async () => {
    await api("POST", `/api/sessions/${sid()}/poses`, {
      path: traj.path, index: w.index, ip: ip.value, vertical: vertical.value, axis: axis.value,
      angle_deg: Number(angle.value), duration_s: Number(duration.value),
    });
    await openSession(sid());
  }));
  return node("tr", { class: w.status || "", "data-index": w.index },
    node("td", {}, `TP${w.index}`), node("td", {}, ip), node("td", {}, vertical), node("td", {}, axis),
    node("td", {}, angle), node("td", {}, duration), node("td", {}, apply));
}

function renderResult(cur) {
  $("result").hidden = !(cur.message || cur.repairs.length || cur.changes.length);
  $("backend-message").textContent = cur.message || "";
  $("backend-message").className = "";
  $("repairs").replaceChildren(...cur.repairs.map((r) => node("li", {}, `repair: ${r}`)));
  $("changes").replaceChildren(...cur.changes.map((c) => node("li", {}, c)));
  document.querySelectorAll("button.rate").forEach((b) => {
    b.classList.toggle("chosen", b.dataset.rating === cur.rating);
  });
  $("undo").disabled = cur.parent === null;
}

function renderVersions(s) {
  const rows = [...s.versions].reverse().map((v) => node("tr", { class: v.id === s.head ? "head" : "", "data-version": v.id },
    node("td", {}, String(v.n)), node("td", {}, v.request || `(${v.kind})`), node("td", {}, v.backend || ""),
    node("td", {}, v.rating || ""),
    node("td", {}, v.id === s.head ? "current" : node("button", { type: "button", class: "restore",
      onclick: (e) => guarded(e.target, async () => {
        await api("POST", `/api/sessions/${s.id}/versions/${v.id}/restore`);
        await openSession(s.id);
      }) }, "Restore"))));
  $("versions").querySelector("tbody").replaceChildren(...rows);
}

// ---------------------------------------------------------------- refinement

async function refine(text) {
  const request = text.trim();
  if (!request) { toast("type or speak a request first"); return; }
  const res = await api("POST", `/api/sessions/${sid()}/refine`, { request });
  await openSession(sid());
  if (!res.ok) {
    $("result").hidden = false;
    $("backend-message").textContent = res.error;
    $("backend-message").className = "error";
  }
}

function setupMic() {
  const mic = $("mic");
  let recording = null;
  const start = async (ev) => {
    ev.preventDefault();
    if (recording || state.busy || !sid()) return;
    try {
      recording = await startRecording();
      mic.classList.add("recording");
      mic.textContent = "Recording… release to send";
    } catch (err) { recording = null; toast(`microphone: ${err.message}`); }
  };
  const stop = async () => {
    if (!recording) return;
    const rec = recording;
    recording = null;
    mic.classList.remove("recording");
    mic.textContent = "Hold to talk";
    const blob = await rec.stop();
    await guarded(mic, async () => {
      $("transcript").textContent = "transcribing…";
      const form = new FormData();
      form.append("audio", blob, `speech.${rec.extension}`);
      const res = await api("POST", `/api/sessions/${sid()}/transcribe`, form);
      $("transcript").textContent = `you said: “${res.text}”`;
      $("request").value = res.text;
      await refine(res.text);
    });
  };
  mic.addEventListener("pointerdown", start);
  mic.addEventListener("pointerup", stop);
  mic.addEventListener("pointerleave", stop);
  mic.addEventListener("keydown", (e) => { if ((e.key === " " || e.key === "Enter") && !e.repeat) start(e); });
  mic.addEventListener("keyup", (e) => { if (e.key === " " || e.key === "Enter") stop(); });
}

// ---------------------------------------------------------------- export and settings

async function copyXml(kind) {
  const text = await api("GET", `/api/sessions/${sid()}/export/${kind}.xml`);
  try { await navigator.clipboard.writeText(text); } catch {
    const ta = node("textarea", {}, text);
    document.body.append(ta);
    ta.select();
    document.execCommand("copy");
    ta.remove();
  }
  toast(`${kind === "exe" ? "exeBT" : "SemBT"} copied to the clipboard`, "info");
}

async function openSettings() {
  const s = await api("GET", "/api/settings");
  $("set-backend").replaceChildren(...state.info.backends.map((b) => option(b, b, b === s.backend)));
  $("set-base-url").value = s.base_url || "";
  $("set-model").value = s.model || "";
  $("set-timeout").value = s.timeout_s;
  $("key-note").textContent = s.api_key_present
    ? `API key: read from $${s.api_key_env} (never stored).`
    : `No API key in $${s.api_key_env}; local servers (Ollama, llama.cpp) usually need none.`;
  $("settings").showModal();
}

async function saveSettings() {
  const body = { backend: $("set-backend").value, base_url: $("set-base-url").value || null,
    model: $("set-model").value || null, timeout_s: Number($("set-timeout").value) };
  const s = await api("PUT", "/api/settings", body);
  $("backend-badge").textContent = s.backend;
  toast(`backend: ${s.backend}`, "info");
}

// ---------------------------------------------------------------- wiring

function wire() {
  $("example-load").addEventListener("click", (e) => guarded(e.target, () =>
    createFrom("/api/sessions", { source: "example", name: $("example-select").value })));
  $("demo-load").addEventListener("click", (e) => guarded(e.target, () =>
    createFrom("/api/sessions", { source: "demo", name: $("demo-select").value })));
  $("video-upload").addEventListener("click", (e) => guarded(e.target, async () => {
    const f = $("video-file").files[0];
    if (!f) throw new Error("choose a video file first");
    const form = new FormData();
    form.append("file", f);
    await createFrom("/api/sessions/video", form);
  }));
  $("plan-upload").addEventListener("click", (e) => guarded(e.target, async () => {
    const f = $("plan-file").files[0];
    if (!f) throw new Error("choose a plan file first");
    const form = new FormData();
    form.append("file", f);
    await createFrom("/api/sessions/plan", form);
  }));
  $("session-open").addEventListener("click", (e) => guarded(e.target, () => openSession($("session-select").value)));
  $("send").addEventListener("click", (e) => guarded(e.target, () => refine($("request").value)));
  $("request").addEventListener("keydown", (e) => {
    if (e.key === "Enter" && (e.ctrlKey || e.metaKey)) $("send").click();
  });
  document.querySelectorAll("button.rate").forEach((b) => b.addEventListener("click", () => guarded(b, async () => {
    await api("POST", `/api/sessions/${sid()}/versions/${state.session.current.id}/rating`, { rating: b.dataset.rating });
    await openSession(sid());
  })));
  $("undo").addEventListener("click", (e) => guarded(e.target, async () => {
    await api("POST", `/api/sessions/${sid()}/undo`);
    await openSession(sid());
  }));
  $("verify-btn").addEventListener("click", (e) => guarded(e.target, async () => {
    const res = await api("POST", `/api/sessions/${sid()}/verify`);
    await followJob(res.job);
  }));
  $("copy-exe").addEventListener("click", (e) => guarded(e.target, () => copyXml("exe")));
  $("copy-sem").addEventListener("click", (e) => guarded(e.target, () => copyXml("sem")));
  $("settings-btn").addEventListener("click", () => openSettings().catch((e) => toast(e.message)));
  $("settings").addEventListener("close", () => {
    if ($("settings").returnValue === "save") saveSettings().catch((e) => toast(e.message));
  });
  setupMic();
}

async function boot() {
  wire();
  try {
    await loadInfo();
    const wanted = new URL(location.href).searchParams.get("session") || localStorage.getItem("replan.session");
    if (wanted) await openSession(wanted).catch(() => localStorage.removeItem("replan.session"));
  } catch (err) { toast(err.message); }
  document.body.dataset.ready = "1";
}

boot();
