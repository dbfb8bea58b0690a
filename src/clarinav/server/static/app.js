// clarinav web page: token, world, a conversation of errands, the map with the robot where it is and the
// session's plans in order (each new one animated from the robot's place), preferences.
// Plain browser JavaScript (no build step, no CDN); it talks only to this server's /api.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const SCALE = 60;      // SVG units per world metre
const PAD = 12;
const ANIMATION_MS = 2500;

const state = { token: "", world: null, sessionId: null, finished: false, robot: null, plans: [] };
const $ = (id) => document.getElementById(id);

// ---- HTTP ------------------------------------------------------------------------------------------
async function api(method, path, body) {
  const headers = { Authorization: `Bearer ${state.token}` };
  if (body !== undefined) headers["Content-Type"] = "application/json";
  const response = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  const data = await response.json().catch(() => ({}));
  if (!response.ok) throw new Error(data.message || `${response.status} ${response.statusText}`);
  return data;
}

function showStatus(text) { $("status").textContent = text || ""; }

// ---- geometry ---------------------------------------------------------------------------------------
function toScreen([x, y]) {
  const [[x0], [, y1]] = state.world.bounds;
  return [(x - x0) * SCALE + PAD, (y1 - y) * SCALE + PAD];
}

function centroid(points) {
  let area = 0, cx = 0, cy = 0;
  points.forEach(([x1, y1], i) => {
    const [x2, y2] = points[(i + 1) % points.length];
    const cross = x1 * y2 - x2 * y1;
    area += cross; cx += (x1 + x2) * cross; cy += (y1 + y2) * cross;
  });
  if (Math.abs(area) < 1e-12) return points[0];
  return [cx / (3 * area), cy / (3 * area)];
}

function regionColour(region) {
  const colour = (region.attributes || {}).color || (region.attributes || {}).colour;
  if (typeof colour === "string" && CSS.supports("color", colour.replace(/\s+/g, ""))) return colour.replace(/\s+/g, "");
  return region.kind === "free" ? "#eeeeee" : "#cfd8e3";
}

function svg(tag, attributes, parent) {
  const element = document.createElementNS(SVG_NS, tag);
  for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, value);
  if (parent) parent.appendChild(element);
  return element;
}

// ---- map -------------------------------------------------------------------------------------------
function drawWorld() {
  const map = $("map");
  map.replaceChildren();
  const [[x0, y0], [x1, y1]] = state.world.bounds;
  map.setAttribute("viewBox", `0 0 ${(x1 - x0) * SCALE + 2 * PAD} ${(y1 - y0) * SCALE + 2 * PAD}`);
  const defs = svg("defs", {}, map);
  const hatch = svg("pattern", { id: "hatch", width: 8, height: 8, patternUnits: "userSpaceOnUse",
                                 patternTransform: "rotate(45)" }, defs);
  svg("line", { x1: 0, y1: 0, x2: 0, y2: 8, stroke: "#b42318", "stroke-width": 2 }, hatch);
  const forbidden = new Set(state.world.forbidden);
  const regions = svg("g", { id: "regions" }, map);
  const labels = svg("g", { id: "labels" }, map);
  for (const region of state.world.regions) {
    const points = region.shape.polygon;
    const polygon = svg("polygon", { class: "region", "data-id": region.id,
                                     points: points.map((p) => toScreen(p).join(",")).join(" "),
                                     fill: regionColour(region), "fill-opacity": region.kind === "free" ? 1 : 0.55 },
                        regions);
    svg("title", {}, polygon).textContent = `${region.name} (${region.id})`;
    if (forbidden.has(region.id)) {
      polygon.classList.add("forbidden");
      svg("polygon", { points: polygon.getAttribute("points"), fill: "url(#hatch)", "fill-opacity": 0.5 }, regions);
    }
    const [cx, cy] = toScreen(centroid(points));
    svg("text", { class: "label", x: cx, y: cy - 7 }, labels).textContent = region.name;
    svg("text", { class: "label id", x: cx, y: cy + 9 }, labels).textContent = region.id;
  }
  const start = startPoint();
  const [sx, sy] = toScreen(start);
  svg("circle", { class: "start", cx: sx, cy: sy, r: 7 }, map);
  svg("text", { class: "label start-label", x: sx + 12, y: sy }, map).textContent = "start";
  svg("g", { id: "plans-drawn" }, map);
  map.dataset.world = state.world.name;
  placeRobot(state.robot || start, regionAt(state.robot || start));
}

function startPoint() {
  return typeof state.world.start === "string"
    ? centroid(state.world.regions.find((r) => r.id === state.world.start).shape.polygon) : state.world.start;
}

function regionAt([x, y]) {
  // The first region (file order) whose polygon holds the point: ray casting, boundary counted inside enough.
  for (const region of state.world.regions) {
    const points = region.shape.polygon;
    let inside = false;
    for (let i = 0, j = points.length - 1; i < points.length; j = i++) {
      const [xi, yi] = points[i], [xj, yj] = points[j];
      if ((yi > y) !== (yj > y) && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
    }
    if (inside) return region.id;
  }
  return typeof state.world.start === "string" ? state.world.start : "";
}

// ---- the robot --------------------------------------------------------------------------------------
function placeRobot(point, region) {
  const map = $("map");
  let robot = $("robot");
  if (!robot) robot = svg("circle", { id: "robot", r: 9 }, map);
  else map.appendChild(robot);             // keep it on top of the paths
  const [x, y] = toScreen(point);
  robot.setAttribute("cx", x); robot.setAttribute("cy", y);
  robot.dataset.region = region || "";
  state.robot = point;
  $("robot-place").textContent = region ? `Robot: in ${regionName(region)}` : "";
}

function listPlan(plan) {
  const item = document.createElement("li");
  item.textContent = `${plan.regions.map(regionName).join(" → ")} · ${plan.cost.toFixed(2)} m`;
  $("plans").appendChild(item);
}

function drawPlan(plan) {
  const map = $("map");
  const layer = map.querySelector("#plans-drawn");
  for (const old of map.querySelectorAll("#plan-path, #plan-cycle")) {
    old.removeAttribute("id");
    old.classList.add("earlier");
  }
  state.plans.push(plan);
  listPlan(plan);
  const points = plan.waypoints.map(toScreen);
  const path = svg("polyline", { id: "plan-path", class: "plan", "data-errand": state.plans.length,
                                 points: points.map((p) => p.join(",")).join(" ") }, layer);
  const loop = plan.cycle_waypoints || [];
  if (Array.isArray(plan.cycle) && plan.cycle.length && loop.length > 1) {
    // An ongoing task: the loop it repeats forever (`cycle` regions, `cycle_waypoints` one closed lap),
    // drawn dashed over the path that reaches it.
    svg("polyline", { id: "plan-cycle", class: "cycle", "data-regions": plan.cycle.join(" "),
                      points: loop.map(toScreen).map((p) => p.join(",")).join(" ") }, layer);
  }
  placeRobot(plan.waypoints[0], plan.regions[0]);
  const robot = $("robot");
  const length = path.getTotalLength();
  path.style.strokeDasharray = `${length}`;
  path.style.strokeDashoffset = `${length}`;
  map.dataset.path = "drawing";
  const began = performance.now();
  function step(now) {
    const t = Math.min(1, (now - began) / ANIMATION_MS);
    path.style.strokeDashoffset = `${length * (1 - t)}`;
    const at = path.getPointAtLength(length * t);
    robot.setAttribute("cx", at.x); robot.setAttribute("cy", at.y);
    if (t < 1) requestAnimationFrame(step);
    else {
      placeRobot(plan.waypoints[plan.waypoints.length - 1], plan.regions[plan.regions.length - 1]);
      map.dataset.path = "drawn";
      map.dataset.plans = String(state.plans.length);
    }
  }
  requestAnimationFrame(step);
  $("plan-summary").textContent =
    `Path: ${plan.regions.map(regionName).join(" → ")} · ${plan.cost.toFixed(2)} m · ${plan.planner}`;
}

function regionName(id) {
  const region = state.world && state.world.regions.find((r) => r.id === id);
  return region ? region.name : id;
}

// ---- conversation -----------------------------------------------------------------------------------
function say(role, text, extraClass) {
  const item = document.createElement("li");
  item.className = role + (extraClass ? ` ${extraClass}` : "");
  item.textContent = text;
  $("transcript").appendChild(item);
  item.scrollIntoView({ block: "end" });
  return item;
}

function showEvent(event) {
  const options = $("options");
  options.replaceChildren();
  if (event.type === "question") {
    say("robot", event.text, "question").dataset.kind = event.kind;
    const answers = event.kind === "confirm" ? ["yes", "no"] : event.options.map(regionName);
    for (const answer of answers) {
      const button = document.createElement("button");
      button.type = "button";
      button.textContent = answer;
      button.addEventListener("click", () => send(answer));
      options.appendChild(button);
    }
  } else if (event.type === "spec") {
    const item = say("robot", `I understood: ${event.english}`, "spec");
    const formula = document.createElement("code");
    formula.className = "ltl";
    formula.textContent = `LTL: ${event.ltl}`;
    item.appendChild(formula);
  } else if (event.type === "plan") {
    say("robot", `Here is my plan: ${event.regions.map(regionName).join(" → ")}`, "plan");
    drawPlan(event);
  } else if (event.type === "infeasible") {
    say("robot", `I cannot do this: ${event.reason}`, "error");
  } else if (event.type === "error") {
    say("robot", `Sorry: ${event.message}`, "error");
  } else if (event.type === "info") {
    say("robot", event.text, "info").dataset.kind = event.kind;
    const details = event.details || {};
    if (event.kind === "position" && Array.isArray(details.point)) placeRobot(details.point, details.region);
  }
}

async function send(text) {
  const message = text.trim();
  if (!message || !state.world) return;
  say("you", message);
  $("message").value = "";
  showStatus("");
  try {
    const turn = state.sessionId && !state.finished
      ? await api("POST", `/api/sessions/${state.sessionId}/messages`, { text: message })
      : await api("POST", "/api/sessions", { world: state.world.name, instruction: message,
                                             confirm: $("confirm").checked });
    state.sessionId = turn.session.id;
    state.finished = turn.session.finished;
    turn.events.forEach(showEvent);
    $("message").placeholder = state.finished ? "The conversation ended: a new instruction starts another"
      : "Next errand, e.g. now go back to where you started";
    await loadPreferences();
  } catch (error) {
    showStatus(error.message);
  }
}

function newConversation() {
  if (state.sessionId && !state.finished) {
    api("POST", `/api/sessions/${state.sessionId}/end`).catch(() => {});   // best effort: the old one ends
  }
  state.sessionId = null;
  state.finished = false;
  state.robot = null;
  state.plans = [];
  $("transcript").replaceChildren();
  $("options").replaceChildren();
  $("plans").replaceChildren();
  $("plan-summary").textContent = "";
  if (state.world) drawWorld();
}

// ---- worlds and preferences ------------------------------------------------------------------------------
async function chooseWorld(name) {
  state.world = await api("GET", `/api/worlds/${encodeURIComponent(name)}`);
  $("world-description").textContent = state.world.description || "";
  newConversation();
}

async function loadPreferences() {
  const { preferences } = await api("GET", "/api/preferences");
  const body = $("preferences");
  body.replaceChildren();
  for (const preference of preferences) {
    const row = document.createElement("tr");
    for (const text of [preference.world, preference.key, preference.regions.join(", ")]) {
      const cell = document.createElement("td");
      cell.textContent = text;
      row.appendChild(cell);
    }
    const action = document.createElement("td");
    const forget = document.createElement("button");
    forget.type = "button";
    forget.className = "secondary";
    forget.textContent = "Forget";
    forget.addEventListener("click", async () => {
      const query = new URLSearchParams({ world: preference.world, key: preference.key });
      try { await api("DELETE", `/api/preferences?${query}`); await loadPreferences(); }
      catch (error) { showStatus(error.message); }
    });
    action.appendChild(forget);
    row.appendChild(action);
    body.appendChild(row);
  }
  $("no-preferences").hidden = preferences.length > 0;
}

async function connect(token) {
  state.token = token;
  try {
    const me = await api("GET", "/api/me");
    sessionStorage.setItem("clarinav-token", token);
    $("who").textContent = `signed in as ${me.name}`;
    const { worlds } = await api("GET", "/api/worlds");
    const select = $("world");
    select.replaceChildren(...worlds.map((w) => new Option(w.name, w.name)));
    $("app").hidden = false;
    showStatus("");
    if (worlds.length) await chooseWorld(worlds.some((w) => w.name === "paper") ? "paper" : worlds[0].name);
    select.value = state.world ? state.world.name : "";
    await loadPreferences();
  } catch (error) {
    $("app").hidden = true;
    showStatus(`Cannot connect: ${error.message}`);
  }
}

document.addEventListener("DOMContentLoaded", () => {
  $("login").addEventListener("submit", (event) => { event.preventDefault(); connect($("token").value.trim()); });
  $("say").addEventListener("submit", (event) => { event.preventDefault(); send($("message").value); });
  $("world").addEventListener("change", (event) => chooseWorld(event.target.value).catch((e) => showStatus(e.message)));
  $("new-session").addEventListener("click", newConversation);
  $("refresh-preferences").addEventListener("click", () => loadPreferences().catch((e) => showStatus(e.message)));
  const saved = sessionStorage.getItem("clarinav-token");
  if (saved) { $("token").value = saved; connect(saved); }
});
