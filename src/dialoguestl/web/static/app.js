// DialogueSTL's page: record demonstrations, run the dialogue, show the formula, learn a policy.
// All state lives on the server; this keeps only the demonstration being recorded.
"use strict";

const page = {
  world: null,        // /api/world: settings, actions, keys, limits
  actions: [],        // the demonstration being recorded
  demos: [],          // saved: {actions, positive}
  session: null,      // the open session's view
  pictures: new Map(),
  queue: Promise.resolve(),
  polling: 0,
  down: 0,            // the reconnect timer while the server does not answer
};
const $ = (id) => document.getElementById(id);
const WIDE_WORLD = 800;  // pixels: a picture wider than this would be shrunk past reading in its column
const COLOURS = ["#3a5bd9", "#d9822b", "#1e7a3c", "#b3261e", "#7b3fb5", "#0f8a8a"];

class ApiError extends Error {
  constructor(message, status, data) { super(message); this.status = status; this.data = data; }
}

async function api(method, path, body) {
  const options = { method, headers: {} };
  if (body !== undefined) {
    options.headers["Content-Type"] = "application/json";
    options.body = JSON.stringify(body);
  }
  let response;
  try {
    response = await fetch(path, options);
  } catch (error) {  // no answer at all: the server is down or restarting
    serverDown();
    throw new ApiError("the server does not answer; the page will reconnect when it is back", 0, {});
  }
  serverUp();
  const data = await response.json().catch(() => ({ error: `the server answered ${response.status}` }));
  if (!response.ok) throw new ApiError(data.error || `the server answered ${response.status}`, response.status, data);
  return data;
}

// --- the connection -------------------------------------------------------------------

function serverDown() {
  if (page.down) return;
  page.down = setInterval(async () => {  // until the server answers again
    try {
      const response = await fetch("/api/world");
      if (response.ok) {
        serverUp();
        loadSessions();
        // the session as the server has it now, but the task, settings and demonstrations as
        // the person left them: anything edited while the server was away stays
        if (page.session) openView(await api("GET", `/api/sessions/${page.session.id}`), false);
      }
    } catch (error) { /* still down */ }
  }, 2000);
  $("offline").hidden = false;
}

function serverUp() {
  if (!page.down) return;
  clearInterval(page.down);
  page.down = 0;
  $("offline").hidden = true;
}

function showError(where, message) {  // in view, beside what it is about
  const element = $(where);
  element.textContent = message;
  if (message) element.scrollIntoView({ block: "nearest", behavior: "smooth" });
}

function settings() {  // the settings that differ from the world's start
  const chosen = {};
  for (const select of document.querySelectorAll("#settings select")) {
    if (select.value && select.value !== page.world.start[select.name]) chosen[select.name] = select.value;
  }
  return chosen;
}

async function picture(actions, start = settings()) {
  const key = JSON.stringify([start, actions]);
  if (!page.pictures.has(key)) {
    const response = await fetch("/api/world/picture", {
      method: "POST", headers: { "Content-Type": "application/json" },
      body: JSON.stringify({ settings: start, actions }),
    });
    if (!response.ok) throw new Error((await response.json()).error);
    page.pictures.set(key, URL.createObjectURL(await response.blob()));
  }
  return page.pictures.get(key);
}

// --- recording ------------------------------------------------------------------------

function serial(task) {  // key presses apply one after another, in order
  page.queue = page.queue.then(task).catch((error) => showError("demo-error", error.message));
  return page.queue;
}

function step(move) {
  return serial(async () => {
    const answer = await api("POST", "/api/world/step", { settings: settings(), actions: page.actions, ...move });
    page.actions = answer.actions;
    showError("demo-error", "");
    await showRecording(answer.state);
  });
}

async function showRecording(state = "") {
  stopAnimation();
  $("world").src = await picture(page.actions);
  const steps = page.actions.length;
  $("demo-status").textContent = `${steps} step${steps === 1 ? "" : "s"}${state ? " · " + state : ""}`;
}

function buttonLabel(key, actions) {
  const arrows = { ArrowUp: "↑", ArrowDown: "↓", ArrowLeft: "←", ArrowRight: "→" };
  if (arrows[key]) return arrows[key];
  const verbs = [...new Set(actions.map((a) => a.split(":")[0]))];
  return `${verbs.join("/")} (${key})`;
}

function buildControls() {
  const controls = $("controls");
  for (const [key, actions] of Object.entries(page.world.keys)) {
    const button = document.createElement("button");
    button.type = "button";
    button.textContent = buttonLabel(key, actions);
    button.dataset.key = key;
    button.title = actions.join(", ");
    button.addEventListener("click", () => step({ key }));
    controls.append(button);
  }
  const box = $("settings");
  for (const [name, words] of Object.entries(page.world.settings)) {
    const label = document.createElement("label");
    const select = document.createElement("select");
    select.name = name;
    select.id = `setting-${name}`;
    const start = page.world.start[name];  // shown, and chosen until the person changes it
    const none = start === undefined ? `<option value="">(none, as it starts)</option>` : "";  // in no room, say
    select.innerHTML = none + words.map((w) => `<option value="${w}">${w}${w === start ? " (as it starts)" : ""}</option>`).join("");
    select.value = start || "";
    select.addEventListener("change", () => { page.actions = []; showRecording(); });
    label.append(`${name} `, select);
    box.append(label);
  }
}

function onKey(event) {
  if (event.target.closest("input, select, textarea")) return;
  if (event.ctrlKey || event.metaKey || event.altKey) return;
  if (event.key === "Backspace") {
    event.preventDefault();
    undo();
  } else if (page.world.keys[event.key]) {
    event.preventDefault();
    step({ key: event.key });
  }
}

function undo() {
  return serial(async () => { page.actions = page.actions.slice(0, -1); await showRecording(); });
}

function saveDemo(positive) {
  if (!page.actions.length) {
    showError("demo-error", "record a demonstration first: focus the world and use the keys");
    return;
  }
  const saved = { actions: page.actions, positive };
  page.demos.push(saved);
  page.actions = [];
  showDemos();
  serial(async () => {  // the saved path stays in view until the next key
    $("world").src = await picture(saved.actions);
    $("demo-status").textContent = `saved demonstration ${page.demos.length}; the next key starts another`;
  });
}

function showDemos() {
  const list = $("demos");
  list.replaceChildren(...page.demos.map((demo, i) => {
    const item = document.createElement("li");
    item.innerHTML = `Demonstration ${i + 1}<span class="tag ${demo.positive ? "positive" : "negative"}">${demo.positive ? "positive" : "negative"}</span>${demo.actions.length} steps `;
    const show = document.createElement("button");
    show.type = "button";
    show.textContent = "Show";
    show.addEventListener("click", () => animate($("world"), demo.actions));
    const remove = document.createElement("button");
    remove.type = "button";
    remove.textContent = "Remove";
    remove.addEventListener("click", () => { page.demos.splice(i, 1); showDemos(); });
    item.append(show, " ", remove);
    return item;
  }));
}

// --- animation ------------------------------------------------------------------------

function stopAnimation(image = $("world")) {
  image.animation = null;  // the running loop sees it is no longer current and ends
}

async function animate(image, actions, start = settings(), loop = false) {
  const token = {};
  image.animation = token;  // each picture runs its own animation
  const current = () => image.animation === token && image.isConnected;
  for (let t = 0; t <= actions.length; t++) {
    if (!current()) return;
    const frame = await picture(actions.slice(0, t), start);
    if (!current()) return;
    image.src = frame;
    await new Promise((done) => setTimeout(done, 250));
  }
  if (loop && current()) {
    setTimeout(() => { if (current()) animate(image, actions, start, true); }, 1200);
  }
}

// --- the dialogue ---------------------------------------------------------------------

async function start() {
  showError("teach-error", "");
  const sentence = $("sentence").value.trim();
  if (!sentence) { showError("teach-error", "type the task first"); return; }
  const demos = page.demos.length ? page.demos : (page.actions.length ? [{ actions: page.actions, positive: true }] : []);
  if (!demos.length) { showError("demo-error", "show the robot the task first: record a demonstration"); return; }
  try {
    const view = await api("POST", "/api/sessions", { sentence, demos, settings: settings() });
    if (!page.demos.length) { page.demos = demos; page.actions = []; showDemos(); showRecording(); }
    openView(view);
    loadSessions();
  } catch (error) {  // a demonstration's step goes beside the world, the rest beside the button
    showError(/demo \d+: step \d+/.test(error.message) ? "demo-error" : "teach-error", error.message);
  }
}

function message(who, text) {
  const bubble = document.createElement("div");
  bubble.className = `message ${who}`;
  bubble.textContent = text;
  $("chat").append(bubble);
  return bubble;
}

function openView(view, restoreInput = true) {
  page.session = view;
  history.replaceState(null, "", `#session=${view.id}`);
  if (restoreInput) restore(view);
  $("chat").replaceChildren();
  $("answer").replaceChildren();
  $("answer-error").textContent = "";
  message("person", view.sentence);
  for (const exchange of view.exchanges) {
    message("robot", exchange.question);
    message("person", exchange.answer);
  }
  if (view.question) ask(view.question, view.settings);
  if (view.status === "failed") {
    message("robot", `I could not find a formula: ${view.error}`);
    const edit = document.createElement("button");
    edit.type = "button";
    edit.textContent = "Edit and try again";
    edit.addEventListener("click", () => editAgain(view));
    $("answer").append(edit);
  }
  if (view.exchanges.length && view.status !== "done") {
    const back = document.createElement("button");
    back.type = "button";
    back.textContent = "Take back my last answer";
    back.addEventListener("click", async () => {
      try {
        openView(await api("DELETE", `/api/sessions/${view.id}/answers/${view.exchanges.length}`), false);
      } catch (error) {
        $("answer-error").textContent = error.message;
      }
    });
    $("answer").append(back);
  }
  showResult(view);
  for (const item of document.querySelectorAll("#sessions li")) {
    item.classList.toggle("current", Number(item.dataset.id) === view.id);
  }
}

function restore(view) {  // the task, its start state and its demonstrations, as the session has them
  $("sentence").value = view.sentence;
  for (const select of document.querySelectorAll("#settings select")) {
    select.value = view.settings[select.name] || page.world.start[select.name] || "";
  }
  page.demos = view.demos.map((d) => ({ ...d }));
  page.actions = [];
  showDemos();
  showRecording();
}

function editAgain(view) {
  restore(view);
  $("sentence").focus();
}

function ask(question, start) {
  const bubble = message("robot", question.text);
  bubble.classList.add("question");
  if (question.demo) {
    const image = document.createElement("img");
    image.alt = "The behaviour to judge";
    bubble.append(image);
    animate(image, question.demo, start, true);
  }
  const area = $("answer");
  const send = (text) => reply(text);
  if (question.widget === "yesno") {
    for (const word of ["Yes", "No"]) {
      const button = document.createElement("button");
      button.type = "button";
      button.textContent = word;
      button.addEventListener("click", () => send(word.toLowerCase()));
      area.append(button);
    }
  } else if (question.widget === "choice") {
    for (const choice of question.choices) {
      const button = document.createElement("button");
      button.type = "button";
      button.textContent = choice.label;
      button.addEventListener("click", () => send(choice.value));
      area.append(button);
    }
  } else {
    // text even for a number of seconds: "no limit" and "does not apply" are answers too
    const input = document.createElement("input");
    input.id = "answer-input";
    input.type = "text";
    if (question.widget === "number") { input.inputMode = "numeric"; input.placeholder = "seconds, e.g. 10"; }
    input.setAttribute("aria-label", question.text);
    input.addEventListener("keydown", (event) => { if (event.key === "Enter") send(input.value); });
    const button = document.createElement("button");
    button.type = "button";
    button.textContent = "Send";
    button.addEventListener("click", () => send(input.value));
    area.append(input, button);
    if (question.widget === "number") {
      for (const words of ["no limit", "does not apply"]) {
        const choice = document.createElement("button");
        choice.type = "button";
        choice.className = "answer-word";
        choice.textContent = words;
        choice.addEventListener("click", () => send(words));
        area.append(choice);
      }
    }
    setTimeout(() => input.focus(), 0);
  }
}

async function reply(text) {
  const asked = page.session.question;
  try {
    openView(await api("POST", `/api/sessions/${page.session.id}/answers`,
                       { answer: String(text), question: asked.number }), false);
    loadSessions();
  } catch (error) {
    if (error.status === 409) {  // answered elsewhere meanwhile: show what is open now, or how it ended
      openView(error.data.session || await api("GET", `/api/sessions/${page.session.id}`), false);
    }
    $("answer-error").textContent = error.message;  // the question and what was typed stay
  }
}

// --- the result -----------------------------------------------------------------------

function showResult(view) {
  const result = view.result;
  $("result").hidden = !result;
  clearInterval(page.polling);
  if (!result) return;
  message("robot", `Here is the task as a formula: ${result.english}`);
  for (const note of result.notes || []) message("robot", `Note: ${note}.`);
  $("formula").textContent = result.formula;
  $("english").textContent = result.english;
  const ruled = $("ruled-out").querySelector("ul");
  ruled.replaceChildren(...result.ruled_out.map(({ candidate, by }) => {
    const item = document.createElement("li");
    item.innerHTML = "<code></code>: ";
    item.firstChild.textContent = candidate;
    item.append(by);
    return item;
  }));
  if (!result.ruled_out.length) ruled.innerHTML = "<li>none: the sentence and the answers settled it</li>";
  $("plots").replaceChildren(...result.demos.map((demo, i) => plot(demo, i, result.atoms)));
  $("export").href = `/api/sessions/${view.id}/export`;
  showPolicy(view.policy);
}

function niceStep(span, ticks) {  // 1, 2 or 5 times a power of ten, about span / ticks
  const raw = Math.max(span / ticks, 1e-9);
  const power = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * power).find((m) => m >= raw);
}

function plot(demo, index, atoms) {
  const figure = document.createElement("figure");
  const width = 420, height = 160, left = 36, right = 10, top = 10, bottom = 30;
  const series = Object.entries(demo.series);
  const values = series.flatMap(([, v]) => v.filter((x) => x !== null));
  const low = Math.min(0, ...values), high = Math.max(0, ...values);
  const steps = Math.max(1, ...series.map(([, v]) => v.length - 1));
  const x = (t) => left + (t / steps) * (width - left - right);
  const y = (v) => height - bottom - ((v - low) / (high - low || 1)) * (height - top - bottom);
  const lines = series.map(([atom, v], i) => {
    const points = v.map((value, t) => (value === null ? null : `${x(t).toFixed(1)},${y(value).toFixed(1)}`)).filter(Boolean);
    return `<polyline fill="none" stroke="${COLOURS[i % COLOURS.length]}" stroke-width="2" points="${points.join(" ")}"><title>${atom}</title></polyline>`;
  });
  const zero = `<line x1="${left}" x2="${width - right}" y1="${y(0)}" y2="${y(0)}" stroke="#999" stroke-dasharray="3 3"/>`;
  // y labels in the left margin; a label too close to one already placed (0 first) is left out
  const placed = [];
  const yLabels = [0, high, low].filter((v, i, all) => all.indexOf(v) === i).flatMap((v) => {
    if (placed.some((at) => Math.abs(at - y(v)) < 12)) return [];
    placed.push(y(v));
    return [`<text x="${left - 4}" y="${(y(v) + 3).toFixed(1)}" font-size="10" fill="#5b6475" text-anchor="end">${v}</text>`];
  });
  const every = Math.max(1, niceStep(steps, 8));  // whole time steps: no 0.5 s tick on a short trace
  const xTicks = [];
  for (let t = 0; t <= steps; t += every) {
    xTicks.push(`<line x1="${x(t)}" x2="${x(t)}" y1="${height - bottom}" y2="${height - bottom + 4}" stroke="#999"/>` +
      `<text x="${x(t)}" y="${height - bottom + 14}" font-size="10" fill="#5b6475" text-anchor="middle">${t}</text>`);
  }
  const axes = `<line x1="${left}" x2="${width - right}" y1="${height - bottom}" y2="${height - bottom}" stroke="#bbb"/>` +
    `<line x1="${left}" x2="${left}" y1="${top}" y2="${height - bottom}" stroke="#bbb"/>` +
    `<text x="${width - right}" y="${height - 2}" font-size="10" fill="#5b6475" text-anchor="end">time (s)</text>`;
  figure.innerHTML = `<figcaption></figcaption><svg viewBox="0 0 ${width} ${height}" role="img">${axes}${zero}${lines.join("")}${yLabels.join("")}${xTicks.join("")}</svg><div class="legend"></div>`;
  const kind = demo.positive ? "positive" : "negative";
  const verdict = demo.satisfied ? "satisfies the formula" : "does not satisfy it";
  const margin = demo.robustness === null ? "∞" : demo.robustness;
  figure.querySelector("figcaption").textContent = `Demonstration ${index + 1} (${kind}) ${verdict}, by a margin of ${margin}`;
  const legend = figure.querySelector(".legend");
  series.forEach(([atom], i) => {
    const name = document.createElement("span");
    name.style.setProperty("--swatch", COLOURS[i % COLOURS.length]);
    const english = atoms.find((a) => a.atom === atom);
    name.textContent = english ? `${atom}: ${english.english}` : atom;
    legend.append(name);
  });
  return figure;
}

// --- the policy -----------------------------------------------------------------------

async function learn() {
  try {
    showPolicy(await api("POST", `/api/sessions/${page.session.id}/policy`, {}));
  } catch (error) {
    $("policy-status").textContent = error.message;
  }
}

async function cancel() {
  try {
    showPolicy(await api("DELETE", `/api/sessions/${page.session.id}/policy`));
  } catch (error) {
    $("policy-status").textContent = error.message;
  }
}

function showPolicy(policy) {
  const progress = $("policy-progress");
  const status = $("policy-status");
  const running = policy && policy.status === "running";
  delete status.dataset.success;
  $("learn").disabled = running;
  $("learn").textContent = policy && !running && !(policy.result && policy.status === "done") && policy.status !== "failed"
    ? "Learn again" : "Learn a policy";
  $("cancel").hidden = !running;
  $("policy-picture").hidden = !(policy && policy.result);
  clearInterval(page.polling);
  if (!(policy && policy.result)) stopAnimation($("policy-picture"));
  progress.hidden = !running;
  if (!policy) { status.textContent = ""; return; }
  progress.max = policy.steps;
  progress.value = policy.done_steps;
  if (running) {
    const doing = policy.phase && policy.phase !== "training" ? ` (${policy.phase})` : "";
    status.textContent = `Training with deep Q-learning: ${policy.done_steps.toLocaleString()} of ` +
      `${policy.steps.toLocaleString()} steps${doing}`;
    const id = page.session.id;
    page.polling = setInterval(async () => {
      if (!page.session || page.session.id !== id) return clearInterval(page.polling);
      try { showPolicy(await api("GET", `/api/sessions/${id}/policy`)); } catch (error) { /* reconnecting */ }
    }, 500);
    return;
  }
  if (policy.status === "interrupted") {
    status.textContent = `Training was interrupted after ${policy.done_steps.toLocaleString()} of ` +
      `${policy.steps.toLocaleString()} steps: the server stopped. Press "Learn again" to start over.`;
    return;
  }
  if (policy.error) { status.textContent = `No policy: ${policy.error}`; return; }
  if (!policy.result) { status.textContent = `Training ${policy.status}. Press "Learn again" to start over.`; return; }
  const r = policy.result;
  const verdict = r.success ? "satisfies the formula" : "does not satisfy the formula";
  const shortest = r.optimum === null ? " (the planner gave up on the shortest)"
    : r.optimum.length ? ` (the shortest possible: ${r.optimum.length})` : "";
  status.textContent = `Training ${policy.status} after ${r.episodes.toLocaleString()} episodes. ` +
    `The learned behaviour ${verdict}: the task is done after ${r.done_after ?? r.length} steps${shortest}.`;
  status.dataset.success = String(r.success);
  animate($("policy-picture"), r.actions, page.session.settings, true);
}

// --- sessions -------------------------------------------------------------------------

const SESSIONS_PAGE = 50;

async function loadSessions(older = false) {  // the newest first; "Older sessions" adds the next page
  const shown = older ? [...document.querySelectorAll("#sessions li")] : [];
  const last = shown.length ? `&before=${shown[shown.length - 1].dataset.id}` : "";
  const sessions = await api("GET", `/api/sessions?limit=${SESSIONS_PAGE}${last}`);
  $("older-sessions").hidden = sessions.length < SESSIONS_PAGE;
  $("sessions").replaceChildren(...shown, ...sessions.map((s) => {
    const item = document.createElement("li");
    item.dataset.id = s.id;
    item.textContent = s.sentence;
    const when = document.createElement("span");
    when.className = "when";
    when.textContent = `#${s.id} · ${new Date(s.created).toLocaleString([], { dateStyle: "short", timeStyle: "short" })}`;
    const detail = document.createElement("span");
    detail.className = "formula";
    detail.textContent = s.formula || s.status;
    item.append(when, detail);
    item.classList.toggle("current", page.session && page.session.id === s.id);
    item.addEventListener("click", async () => openView(await api("GET", `/api/sessions/${s.id}`)));
    return item;
  }));
}

function newSession() {
  page.session = null;
  page.demos = [];
  page.actions = [];
  history.replaceState(null, "", location.pathname);
  $("sentence").value = "";
  for (const select of document.querySelectorAll("#settings select")) select.value = page.world.start[select.name] || "";
  $("chat").innerHTML = '<p class="hint">The questions appear here once you start.</p>';
  $("answer").replaceChildren();
  $("result").hidden = true;
  clearInterval(page.polling);
  showDemos();
  showRecording();
  loadSessions();
}

async function main() {
  page.world = await api("GET", "/api/world");
  $("ruled-out-timed").hidden = page.world.untimed;
  $("ruled-out-untimed").hidden = !page.world.untimed;
  // a wide world (floors side by side) gets the width of two columns, so that it can be read
  $("world").addEventListener("load", () => {
    document.querySelector("main").classList.toggle("wide", $("world").naturalWidth > WIDE_WORLD);
  });
  buildControls();
  document.addEventListener("keydown", onKey);
  $("stage").addEventListener("click", () => $("stage").focus());
  $("undo").addEventListener("click", undo);
  $("reset").addEventListener("click", () => serial(async () => { page.actions = []; await showRecording(); }));
  $("save-positive").addEventListener("click", () => saveDemo(true));
  $("save-negative").addEventListener("click", () => saveDemo(false));
  $("start").addEventListener("click", start);
  $("learn").addEventListener("click", learn);
  $("cancel").addEventListener("click", cancel);
  $("new-session").addEventListener("click", newSession);
  $("older-sessions").addEventListener("click", () => loadSessions(true));
  await showRecording();
  await loadSessions();
  const opened = location.hash.match(/session=(\d+)/);
  if (opened) openView(await api("GET", `/api/sessions/${opened[1]}`));
  document.body.dataset.ready = "true";
}

main().catch((error) => showError("teach-error", error.message));
