// The page of `workcell serve`: polls the API, draws what it says, and sends a person's reports.
"use strict";

const token = new URLSearchParams(location.search).get("token") || "";
const headers = token ? { Authorization: "Bearer " + token } : {};
const withToken = (path) => (token ? path + (path.includes("?") ? "&" : "?") + "token=" + encodeURIComponent(token) : path);
const $ = (id) => document.getElementById(id);

let seenEvents = 0;
let ganttKey = "";
let frameCount = 0;
let finished = false;
const panelKeys = new Map();

async function getJson(path) {
  const res = await fetch(path, { headers, cache: "no-store" });
  if (res.status === 401 || res.status === 403) throw new Error("the server wants its token (open the address it printed)");
  if (!res.ok) throw new Error(path + ": " + res.status);
  return res.json();
}

function text(tag, content, cls) {
  const el = document.createElement(tag);
  el.textContent = content;
  if (cls) el.className = cls;
  return el;
}

function showStatus(state) {
  const el = $("status");
  el.className = "status " + (state.status === "running" ? "running" : state.status);
  if (state.status === "running") {
    el.textContent = state.waiting.length ? "waiting for a person" : "running";
  } else {
    el.textContent = state.status + ", makespan " + state.makespan.toFixed(1) + " s";
  }
  $("note").textContent = state.reason ? "why: " + state.reason : "";
}

async function report(task, status, reason, message, buttons) {
  message.textContent = "";
  for (const b of buttons) b.disabled = true;
  const body = status === "done" ? { status } : { status, reason };
  try {
    const res = await fetch("/api/human/" + encodeURIComponent(task), {
      method: "POST",
      headers: Object.assign({ "Content-Type": "application/json" }, headers),
      body: JSON.stringify(body),
    });
    if (!res.ok) {
      const answer = await res.json().catch(() => ({ error: "HTTP " + res.status }));
      message.textContent = answer.error;
      for (const b of buttons) b.disabled = false;
      return;
    }
  } catch (err) {
    message.textContent = "cannot reach the server: " + err.message;
    for (const b of buttons) b.disabled = false;
    return;
  }
  poll();
}

function personPanel(worker, state) {
  const running = state.tasks.find((t) => t.worker === worker.worker && t.state === "running");
  const waiting = state.waiting.find((w) => w.worker === worker.worker);
  const key = JSON.stringify([running && running.task, waiting && waiting.task, state.status]);
  const panel = document.querySelector(`.person[data-worker="${CSS.escape(worker.worker)}"]`) || (() => {
    const p = document.createElement("div");
    p.className = "person";
    p.dataset.worker = worker.worker;
    $("people").appendChild(p);
    return p;
  })();
  if (panelKeys.get(worker.worker) === key) return;
  panelKeys.set(worker.worker, key);
  panel.replaceChildren();
  delete panel.dataset.task;
  const title = text("h3", worker.worker + " ");
  title.appendChild(text("span", worker.browser ? "you, at this page" : "simulated", "who"));
  panel.appendChild(title);
  if (!running) {
    panel.appendChild(text("div", state.status === "running" ? "no task now" : "the episode has ended", "idle"));
    return;
  }
  panel.appendChild(text("div", "task " + running.task + " since " + running.start.toFixed(1) + " s", "task"));
  if (!waiting) return;
  panel.dataset.task = waiting.task;
  panel.appendChild(text("div", waiting.what + " (about " + waiting.nominal.toFixed(0) + " s)", "what"));
  const actions = document.createElement("div");
  actions.className = "actions";
  const message = text("div", "", "report-error");
  const done = text("button", "done", "done");
  done.dataset.action = "done";
  done.dataset.task = waiting.task;
  const reason = document.createElement("input");
  reason.placeholder = "what went wrong";
  reason.maxLength = 500;
  reason.setAttribute("aria-label", "reason of the failure");
  const failed = text("button", "failed (reason)", "failed");
  failed.dataset.action = "failed";
  failed.dataset.task = waiting.task;
  done.onclick = () => report(waiting.task, "done", "", message, [done, failed]);
  failed.onclick = () => {
    if (!reason.value.trim()) {
      message.textContent = "write what went wrong first";
      reason.focus();
      return;
    }
    report(waiting.task, "failed", reason.value, message, [done, failed]);
  };
  actions.append(done, reason, failed);
  panel.append(actions, message);
}

function showEvents(lines) {
  const list = $("events");
  for (const e of lines) {
    const li = document.createElement("li");
    li.className = e.type;
    li.appendChild(text("span", e.t.toFixed(2).padStart(7) + "  ", "t"));
    const rest = Object.entries(e).filter(([k]) => k !== "t" && k !== "type");
    const brief = rest.map(([k, v]) => k + "=" + (typeof v === "object" ? JSON.stringify(v) : v)).join(" ");
    li.appendChild(document.createTextNode(e.type + " " + brief));
    li.title = JSON.stringify(e);
    list.prepend(li);
  }
  while (list.children.length > 400) list.lastChild.remove();
}

async function refreshGantt(state) {
  const key = state.events + ":" + (state.status === "running" ? Math.floor(state.t) : "end");
  if (key === ganttKey) return;
  ganttKey = key;
  const res = await fetch("/api/gantt.svg", { headers, cache: "no-store" });
  if (!res.ok) return;
  const svg = await res.text();
  const doc = new DOMParser().parseFromString(svg, "image/svg+xml");
  $("gantt").replaceChildren(document.importNode(doc.documentElement, true));
}

function refreshFrame(state) {
  if (!state.frame) return;
  $("view").hidden = false;
  const img = $("frame");
  if (img.dataset.loading === "1") return;
  img.dataset.loading = "1";
  img.onload = img.onerror = () => { img.dataset.loading = "0"; };
  img.src = withToken("/api/frame.png?n=" + (frameCount++));
}

// one poll at a time: a report's poll and the loop's must not both append the same events
let polling = false;
let pollAgain = false;

async function poll() {
  if (polling) {
    pollAgain = true;
    return;
  }
  polling = true;
  try {
    const state = await getJson("/api/state");
    $("job").textContent = state.job;
    document.title = "workcell: " + state.job;
    $("time").textContent = state.t.toFixed(1);
    showStatus(state);
    for (const w of state.workers.filter((w) => w.kind === "human")) personPanel(w, state);
    if (state.events > seenEvents) {
      const from = seenEvents;
      const lines = await getJson("/api/events?from=" + from);
      seenEvents = from + lines.length;
      showEvents(lines);
    }
    await refreshGantt(state);
    refreshFrame(state);
    finished = state.status !== "running";
    document.body.dataset.status = state.status;
  } catch (err) {
    $("status").textContent = finished ? "the server has stopped" : "cannot reach the server: " + err.message;
  } finally {
    polling = false;
  }
  if (pollAgain) {
    pollAgain = false;
    await poll();
  }
}

async function loop() {
  await poll();
  setTimeout(loop, finished ? 2000 : 250);
}
loop();
