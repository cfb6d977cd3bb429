"use strict";
// The disphd web page: the job list (#/) and a page per job (#/jobs/ID), read from the JSON API (docs/api.md)
// with the bearer token the page asks for when the API answers 401. Text from the server is only ever set as
// text, never parsed as HTML.

const POLL_MS = 2000;
const TOKEN_KEY = "disph.token";
const LOG_LINES = 40;
const PLOTS = [
  ["total", "total energy [J]"],
  ["kinetic", "kinetic energy [J]"],
  ["max_v", "max |v| [m/s]"],
  ["dt", "time step dt [s]"],
];

let view = 0;          // bumped when the page changes: work of an older view stops touching the page
let timer = null;      // the pending poll
let blobUrls = [];     // preview images of the current view, released when it changes

class AuthNeeded extends Error {}

class ApiError extends Error {
  constructor(status, detail, retryAfter) {
    super(`${status}: ${detail}`);
    this.status = status;
    this.retryAfter = retryAfter;
  }
}

function authHeaders() {
  const token = sessionStorage.getItem(TOKEN_KEY);
  return token ? { Authorization: "Bearer " + token } : {};
}

async function api(path, as = "json") {
  const answer = await fetch(path, { headers: authHeaders(), cache: "no-store" });
  if (answer.status === 401) throw new AuthNeeded();
  if (!answer.ok) {
    let detail = answer.statusText;
    try {
      detail = (await answer.json()).detail || detail;
    } catch (_) {
      // not a problem document: keep the status text
    }
    throw new ApiError(answer.status, detail, Number(answer.headers.get("Retry-After")) || 0);
  }
  if (as === "blob") return answer.blob();
  return as === "text" ? answer.text() : answer.json();
}

// el("td", {class: "x"}, "text", childNode, ...): attributes as attributes, children as text or nodes.
function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) node.setAttribute(name, value);
  for (const child of children) node.append(child instanceof Node ? child : String(child));
  return node;
}

function svg(tag, attrs = {}, text = null) {
  const node = document.createElementNS("http://www.w3.org/2000/svg", tag);
  for (const [name, value] of Object.entries(attrs)) node.setAttribute(name, value);
  if (text !== null) node.textContent = text;
  return node;
}

function fmt(v) {
  if (v === null || v === undefined || Number.isNaN(v)) return "–";
  if (v === 0) return "0";
  const a = Math.abs(v);
  return a >= 1e5 || a < 1e-3 ? v.toExponential(3) : String(Number(v.toPrecision(4)));
}

// A tick label with the digits that tell ticks `span` apart (a total energy drifts in its fifth digit).
function tick(v, span) {
  const a = Math.abs(v);
  if (a === 0 || !(span > 0)) return fmt(v);
  const digits = Math.min(12, Math.max(3, Math.ceil(Math.log10(a / span)) + 2));
  return a >= 1e5 || a < 1e-3 ? v.toExponential(digits - 1) : String(Number(v.toPrecision(digits)));
}

function percent(job) {
  return Math.floor(100 * job.progress.fraction) + " %";
}

function progressCell(job) {
  return el("span", { class: "progress" },
    el("progress", { max: "1", value: String(job.progress.fraction) }), " ", el("span", { class: "percent" }, percent(job)));
}

function stateBadge(state) {
  return el("span", { class: "state state-" + state }, state);
}

function finished(job) {
  return job.state === "successful" || job.state === "failed" || job.state === "dismissed";
}

function show(...nodes) {
  document.getElementById("main").replaceChildren(...nodes);
}

function schedule(fn, ms = POLL_MS) {
  clearTimeout(timer);
  const mine = view;
  timer = setTimeout(() => { if (mine === view) fn(); }, ms);
}

function failed(err, retry) {
  if (err instanceof AuthNeeded)
    return askForToken(sessionStorage.getItem(TOKEN_KEY) ? "The server refused this token." : "");
  show(el("p", { class: "error" }, "The server did not answer: " + err.message));
  schedule(retry, 5 * POLL_MS);
}

// --- The token -------------------------------------------------------------------------------------------

function askForToken(message = "") {
  const form = document.getElementById("token-form");
  form.hidden = false;
  document.getElementById("token-error").textContent = message;
  show();
}

function setUpToken() {
  const form = document.getElementById("token-form");
  form.addEventListener("submit", (event) => {
    event.preventDefault();
    const input = document.getElementById("token-input");
    sessionStorage.setItem(TOKEN_KEY, input.value.trim());
    input.value = "";
    form.hidden = true;
    route();
  });
  const forget = document.getElementById("forget-token");
  forget.addEventListener("click", () => {
    sessionStorage.removeItem(TOKEN_KEY);
    route();
  });
}

function tokenState() {
  document.getElementById("forget-token").hidden = !sessionStorage.getItem(TOKEN_KEY);
}

// --- The job list ------------------------------------------------------------------------------------------

async function showList() {
  const mine = view;
  let page;
  try {
    page = await api("/v1/jobs?limit=100");
  } catch (err) {
    if (mine === view) failed(err, showList);
    return;
  }
  if (mine !== view) return;
  document.title = "disph jobs";
  const rows = page.jobs.map((job) => el("tr", { "data-job": job.id, "data-state": job.state },
    el("td", {}, el("a", { href: "#/jobs/" + job.id }, job.name || job.id)),
    el("td", { class: "mono" }, job.id),
    el("td", {}, stateBadge(job.state)),
    el("td", {}, progressCell(job)),
    el("td", { class: "num" }, job.progress.step),
    el("td", { class: "num" }, job.particles.fluid + job.particles.wall),
    el("td", {}, job.created)));
  const table = rows.length
    ? el("table", { id: "jobs" },
      el("thead", {}, el("tr", {}, ...["Name", "Id", "State", "Progress", "Step", "Particles", "Created"].map((h) => el("th", {}, h)))),
      el("tbody", {}, ...rows))
    : el("p", { class: "muted" }, "No jobs yet. Submit one with disphctl submit SPEC or POST /v1/jobs.");
  show(el("h1", {}, "Jobs"), table);
  schedule(showList);
}

// --- A job -------------------------------------------------------------------------------------------------

function summary(job) {
  const p = job.progress;
  const items = [
    ["State", stateBadge(job.state)],
    ["Progress", progressCell(job)],
    ["Simulation time", `${fmt(p.time)} s of ${p.t_end ? fmt(p.t_end) + " s" : "–"}`],
    ["Step", p.dt > 0 ? `${p.step} (dt ${fmt(p.dt)} s${p.limiter ? ", " + p.limiter : ""})` : String(p.step)],
    ["Particles", `${job.particles.fluid} fluid, ${job.particles.wall} wall`],
    ["Message", job.message + (job.reason ? ` (reason: ${job.reason})` : "")],
    ["Created", job.created],
    ["Started", job.started || "–"],
    ["Finished", job.finished || (job.state === "running" ? `ETA ${fmt(p.eta_seconds)} s` : "–")],
    ["Attempts", job.attempts],
  ];
  return el("dl", { id: "summary" }, ...items.flatMap(([k, v]) => [el("dt", {}, k), el("dd", {}, v)]));
}

// Every k-th row (and the last) so that a long run draws at most `max` points.
function thin(rows, max = 800) {
  const k = Math.max(1, Math.ceil(rows.length / max));
  return rows.filter((_, i) => i % k === 0 || i === rows.length - 1);
}

function plot(rows, x, y, label) {
  const W = 360, H = 200, L = 84, R = 10, T = 22, B = 34;
  const points = rows.filter((r) => Number.isFinite(r[x]) && Number.isFinite(r[y]));
  const box = svg("svg", { viewBox: `0 0 ${W} ${H}`, class: "plot", role: "img", "aria-label": label });
  box.append(svg("text", { x: L, y: 14, class: "plot-title" }, label));
  if (!points.length) {
    box.append(svg("text", { x: W / 2, y: H / 2, "text-anchor": "middle", class: "muted" }, "no data yet"));
    return box;
  }
  const xs = points.map((r) => r[x]), ys = points.map((r) => r[y]);
  let [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  if (x1 === x0) x1 = x0 + 1;
  if (y1 === y0) { const d = Math.abs(y0) * 0.01 || 1; y0 -= d; y1 += d; }
  const px = (v) => L + (v - x0) / (x1 - x0) * (W - L - R);
  const py = (v) => H - B - (v - y0) / (y1 - y0) * (H - T - B);
  box.append(svg("rect", { x: L, y: T, width: W - L - R, height: H - T - B, class: "frame" }));
  for (const v of [y0, (y0 + y1) / 2, y1])
    box.append(svg("text", { x: L - 4, y: py(v) + 4, "text-anchor": "end", class: "tick" }, tick(v, (y1 - y0) / 2)));
  for (const v of [x0, (x0 + x1) / 2, x1])
    box.append(svg("text", { x: px(v), y: H - B + 14, "text-anchor": "middle", class: "tick" }, tick(v, (x1 - x0) / 2)));
  box.append(svg("text", { x: (L + W - R) / 2, y: H - 4, "text-anchor": "middle", class: "tick" }, "time [s]"));
  const path = points.map((r, i) => `${i ? "L" : "M"}${px(r[x]).toFixed(1)},${py(r[y]).toFixed(1)}`).join("");
  box.append(svg("path", { d: path, class: "line" }));
  return box;
}

function diagnosticsPlots(diag) {
  const col = Object.fromEntries(diag.columns.map((c, i) => [c, i]));
  const rows = thin(diag.rows).map((r) => Object.fromEntries(Object.entries(col).map(([c, i]) => [c, r[i]])));
  return PLOTS.filter(([c]) => c in col).map(([c, label]) => plot(rows, "time", c, label));
}

// Fetches previews one after another (the server renders few at once), retrying while it is busy.
class Previews {
  constructor(mine) {
    this.mine = mine;
    this.figures = new Map();   // snapshot name -> figure
    this.queue = [];
    this.running = false;
    this.node = el("div", { id: "previews", class: "gallery" });
  }

  update(snapshots) {
    for (const s of snapshots) {
      if (this.figures.has(s.name)) continue;
      const img = el("img", { class: "preview", alt: `quick-look of ${s.name}`, "data-snapshot": s.name });
      const caption = el("figcaption", {}, `${s.name.replace(".hdf5", "")} · t = ${fmt(s.time)} s · step ${s.step}`);
      const figure = el("figure", { class: "loading" }, img, caption);
      this.figures.set(s.name, figure);
      this.node.append(figure);
      this.queue.push([s, img, figure]);
    }
    if (!this.figures.size) this.node.replaceChildren(el("p", { class: "muted" }, "No snapshots yet."));
    else this.node.querySelector("p.muted")?.remove();
    this.next();
  }

  async next() {
    if (this.running || !this.queue.length || this.mine !== view) return;
    this.running = true;
    const [s, img, figure] = this.queue.shift();
    for (let attempt = 0; ; ++attempt) {
      try {
        const url = URL.createObjectURL(await api(s.preview, "blob"));
        blobUrls.push(url);
        img.addEventListener("load", () => { img.dataset.loaded = "true"; figure.classList.remove("loading"); }, { once: true });
        img.src = url;
        break;
      } catch (err) {
        if (err instanceof ApiError && err.status === 503 && err.retryAfter && attempt < 30) {
          await new Promise((done) => setTimeout(done, 1000 * err.retryAfter));
          continue;
        }
        figure.classList.remove("loading");
        figure.append(el("p", { class: "error" }, "no preview: " + err.message));
        break;
      }
    }
    this.running = false;
    this.next();
  }
}

async function showJob(id) {
  const mine = view;
  const base = "/v1/jobs/" + id;
  const parts = {
    summary: el("div"), plots: el("div", { id: "diagnostics", class: "plots" }),
    log: el("pre", { id: "log" }), spec: el("pre", { id: "spec" }),
  };
  const previews = new Previews(mine);
  const title = el("h1", {}, id);
  show(el("p", {}, el("a", { href: "#/" }, "← all jobs")), title, parts.summary,
    el("h2", {}, "Diagnostics"), parts.plots,
    el("h2", {}, "Snapshots"), previews.node,
    el("h2", {}, `Log (last ${LOG_LINES} lines)`), parts.log,
    el("h2", {}, "Spec (normalised, with every default)"), parts.spec);

  try {
    parts.spec.textContent = JSON.stringify(await api(base + "/spec"), null, 2);
  } catch (err) {
    if (mine === view) failed(err, () => showJob(id));
    return;
  }
  const refresh = async () => {
    try {
      const job = await api(base);
      const [diag, snaps, log] = await Promise.all([api(base + "/diagnostics"), api(base + "/snapshots"), api(base + "/log", "text")]);
      if (mine !== view) return;
      document.title = `${job.name} · disph`;
      title.replaceChildren(job.name + " ", el("span", { class: "mono muted" }, job.id));
      parts.summary.replaceChildren(summary(job));
      parts.plots.replaceChildren(...diagnosticsPlots(diag));
      parts.log.textContent = log.split("\n").filter(Boolean).slice(-LOG_LINES).join("\n");
      previews.update(snaps.snapshots);
      if (!finished(job)) schedule(refresh);
    } catch (err) {
      if (mine === view) failed(err, () => showJob(id));
    }
  };
  refresh();
}

// --- Routing -----------------------------------------------------------------------------------------------

function route() {
  ++view;
  clearTimeout(timer);
  for (const url of blobUrls) URL.revokeObjectURL(url);
  blobUrls = [];
  tokenState();
  const job = /^#\/jobs\/([0-9a-f]{16})$/.exec(location.hash);
  if (job) showJob(job[1]);
  else showList();
}

async function showServer() {
  try {
    const health = await fetch("/healthz", { cache: "no-store" }).then((r) => r.json());
    document.getElementById("server").textContent = `${health.version} · ${health.status}`;
  } catch (_) {
    document.getElementById("server").textContent = "disphd (no answer from /healthz)";
  }
}

document.addEventListener("DOMContentLoaded", () => {
  setUpToken();
  showServer();
  window.addEventListener("hashchange", route);
  route();
});
