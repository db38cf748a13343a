// knotasp classroom: the page reads every answer from the JSON API under /api/, whose
// answers are the command line's --format json answers.
"use strict";

const $ = (id) => document.getElementById(id);
// the states visited, as API queries ({knot} or {state}); the last is on screen
const visited = [];
// the bundled knot files, by name: their fixed and grasped ends and manipulators
const knots = {};
// the state a page opens on when its address names none: the paper's Fig. 2
const FIRST = {knot: "fig2"};
// what of a state's query goes into the address
const STATE_KEYS = ["knot", "state", "code", "code_format"];

function query(params) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) {
    if (v !== undefined && v !== null && v !== "") q.append(k, v);
  }
  return q.toString();
}

async function api(path, params) {
  const q = params instanceof URLSearchParams ? params.toString() : query(params);
  const response = await fetch(`/api/${path}?${q}`);
  const doc = await response.json();
  if (!response.ok) {
    const message = doc && doc.error ? doc.error.message : response.statusText;
    throw new Error(message);
  }
  return doc;
}

function say(text) { $("message").textContent = text || ""; }

function element(tag, text, attrs = {}) {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
}

function renderFacts(show, knot) {
  const facts = $("facts");
  facts.replaceChildren();
  const rows = [["crossings", show.crossings], ["segments", show.segments.join(", ")],
                ["ends", `E_l in ${show.ends.E_l}, E_r in ${show.ends.E_r}`],
                ["closure", show.closure === "arc" ? "an arc in the ends' face"
                                                   : "an arc above the rope"],
                ["knot", knot.knot || "(not named)"]];
  for (const [name, value] of rows) {
    facts.append(element("dt", name), element("dd", String(value)));
  }
  const faces = $("faces");
  faces.replaceChildren();
  for (const f of show.faces) faces.append(element("li", `${f.id}: ${f.segments.join(" ")}`));
}

function movesOf(next) {
  // the operations of a /api/next answer (the network of depth 1 from state 1), each
  // with its kind and the state it reaches, sorted by name
  const notation = Object.fromEntries(next.states.map((s) => [s.id, s.notation]));
  const ops = [];
  for (const t of next.transitions) {
    if (t.source !== 1) continue;
    for (const op of t.operations) ops.push({op, kind: t.kind, target: notation[t.target]});
  }
  return ops.sort((a, b) => a.op.localeCompare(b.op, "en", {numeric: true}));
}

function renderOperations(next) {
  const list = $("operations");
  list.replaceChildren();
  const ops = movesOf(next);
  $("ops-count").textContent = `(${ops.length}, ${$("ops-select").value})`;
  if (!ops.length) list.append(element("li", "none: no rule derives an operation here"));
  for (const {op, kind, target} of ops) {
    const li = element("li");
    const apply = element("button", op, {type: "button", "data-op": op,
                                          "aria-label": `apply ${op} (${kind})`});
    apply.addEventListener("click", () => open({state: target}, true));
    const why = element("button", "why", {type: "button", class: "secondary",
                                          "aria-label": `why ${op} applies`});
    why.addEventListener("click", () => explain(op));
    const rules = element("button", "rules", {type: "button", class: "secondary",
                                              "aria-label": `the rules that derive ${op}`});
    rules.addEventListener("click", () => { $("rules-op").value = op; showTab("rules"); });
    li.append(apply, why, rules, element("span", `${kind} → ${target}`, {class: "result"}));
    list.append(li);
  }
}

function describeReasons(doc) {
  // explain --op's answer in words: the rule that derives the operation, or the
  // preconditions that fail, each with its file and line
  const lines = [`${doc.operation}: ${doc.applies ? "applies" : "does not apply"}`];
  const walk = (node, depth) => {
    if (!node) return;
    const pad = "  ".repeat(depth);
    if (node.rule) lines.push(`${pad}${node.rule}: ${node.text}`);
    for (const b of node.body || []) {
      lines.push(`${pad}  ${b.literal}${b.doc ? `   (${b.doc})` : ""}`);
      walk(b.because, depth + 2);
    }
  };
  for (const r of doc.reasons || []) {
    if (r.derives) walk(r, 1);
    for (const f of r.fails || []) {
      lines.push(`  fails: ${f.literal} in ${f.rule}: ${f.text}`);
      if (f.doc) lines.push(`    (${f.doc})`);
    }
  }
  return lines.join("\n");
}

async function explain(op) {
  $("why-input").value = op;
  try {
    $("why").textContent = describeReasons(await api("explain", {...current(), op}));
    say("");
  } catch (e) {
    $("why").textContent = "";
    say(e.message);
  }
}

function current() { return visited[visited.length - 1]; }

function renderBreadcrumb() {
  const crumbs = $("breadcrumb");
  crumbs.replaceChildren(...visited.map((v) => element("li", v.label || v.state || v.knot)));
  $("undo-button").disabled = visited.length < 2;
}

// -- the address: every page's state is in it, and restored from it --------------------
function stateOf(params) {
  return Object.fromEntries(STATE_KEYS.filter((k) => params[k]).map((k) => [k, params[k]]));
}

function address(tab, extra = {}) {
  if (tab === "exercises") return exAddress();
  const q = new URLSearchParams(query({...stateOf(current() || FIRST), ...extra}));
  if (tab === "network") {
    q.set("ops", $("net-ops").value);
    if ($("net-max").value) q.set("max_crossings", $("net-max").value);
    if ($("net-depth").value) q.set("depth", $("net-depth").value);
  }
  if (tab === "plan") {
    for (const [k, v] of planParams()) if (k !== "state" && k !== "name") q.append(k, v);
    if (planned) q.set("go", "1");   // a link to it plans at once
  }
  if (tab === "rules" && $("rules-op").value.trim()) q.set("op", $("rules-op").value.trim());
  const path = tab === "state" ? "/" : `/${tab}`;
  return `${path}?${q}`;
}

function remember(tab, push) {
  const url = address(tab);
  if (url === location.pathname + location.search) return;
  if (push) history.pushState({tab}, "", url); else history.replaceState({tab}, "", url);
}

// the command line's words in a message, as the page names the same things
function pageWords(message) {
  return message.replace(/--max-crossings N/g, "'at most N crossings'")
                .replace(/--depth K/g, "'at most K operations away'")
                .replace(/--max-crossings/g, "'at most ... crossings'")
                .replace(/--depth/g, "'operations away'");
}

function tabOf(path) {
  const name = path.replace(/^\//, "");
  return TABS.includes(name) ? name : "state";
}

// the plan form of a bundled knot: its file's fixed and grasped ends, manipulators
function planFormFor(params) {
  const k = params.knot && knots[params.knot];
  if (!k) return;
  for (const end of ["left", "right"]) {
    $(`fixed-${end}`).checked = k.fixed.includes(end);
    $(`grasped-${end}`).checked = k.grasped.includes(end);
  }
  if (k.manipulators) $("manipulators").value = k.manipulators;
}

// the page as its address says: the tab, the state, the forms
async function restore() {
  const q = new URLSearchParams(location.search);
  const tab = tabOf(location.pathname);
  const params = Object.fromEntries(STATE_KEYS.filter((k) => q.get(k)).map((k) => [k, q.get(k)]));
  const state = Object.keys(params).length ? params : FIRST;
  if (tab === "network") {
    if (q.get("ops")) $("net-ops").value = q.get("ops");
    $("net-max").value = q.get("max_crossings") || "";
    $("net-depth").value = q.get("depth") || "";
  }
  if (tab === "rules") $("rules-op").value = q.get("op") || "";
  if (tab === "exercises") {   // the exercise and the moves its address names
    if (!current()) await open(state, true, false);
    showTab(tab, false);
    await exFromAddress(q);
    return;
  }
  if (tab === "plan") {
    planFormFor(state);
    for (const end of ["left", "right"]) {
      if (q.has("fixed")) $(`fixed-${end}`).checked = q.getAll("fixed").includes(end);
      if (q.has("grasped")) $(`grasped-${end}`).checked = q.getAll("grasped").includes(end);
    }
    if (q.get("manipulators")) $("manipulators").value = q.get("manipulators");
    if (q.get("goal_knot")) {
      document.querySelector("input[name=goal-kind][value=knot]").checked = true;
      $("goal-knot").value = q.get("goal_knot");
    } else if (q.get("goal")) {
      document.querySelector("input[name=goal-kind][value=state]").checked = true;
      $("goal-state").value = q.get("goal");
    }
  }
  const same = current() && JSON.stringify(stateOf(current())) === JSON.stringify(state);
  if (!same) await open(state, !current(), false);
  showTab(tab, false);
  if (tab === "network" && q.get("ops")) drawNetwork();
  if (tab === "plan" && q.get("go")) { planned = true; plan(); }
}

async function open(params, push, address = true) {
  say("");
  try {
    const [show, knot, drawing, next] = await Promise.all([
      api("show", params), api("identify", params), api("draw", params),
      api("next", {...params, ops: $("ops-select").value})]);
    const entry = {...params, label: show.notation};
    if (push && current() && current().label === show.notation) push = false;  // shown
    if (push) visited.push(entry); else visited[visited.length - 1] = entry;
    $("notation").textContent = show.notation;
    $("drawing").innerHTML = drawing.svg;
    renderFacts(show, knot);
    renderOperations(next);
    $("why").textContent = "";
    $("state-view").hidden = false;
    renderBreadcrumb();
    planFormFor(params);
    if (address) remember("state", push);
    window.scrollTo(0, 0);
  } catch (e) {
    say(e.message);
  }
  // how many states have been asked for and answered (the browser tests wait on it)
  document.body.dataset.opened = String(Number(document.body.dataset.opened || 0) + 1);
}

// -- tabs -------------------------------------------------------------------------------
const TABS = ["state", "network", "plan", "rules", "exercises"];

function showTab(name, push = true) {
  for (const t of TABS) {
    $(`tab-${t}`).setAttribute("aria-selected", String(t === name));
    $(`page-${t}`).hidden = t !== name;
  }
  if (push !== null) remember(name, push);
  if (name === "rules") showRules();
  if (name === "exercises") listExercises();
}

// -- the rules and their ground instances ----------------------------------------------
function rulesOf(node, out = new Set()) {
  // every file:line an explanation names (the rule that derives the operation and those
  // below it, or the rules whose preconditions fail)
  if (Array.isArray(node)) { for (const x of node) rulesOf(x, out); return out; }
  if (node && typeof node === "object") {
    if (typeof node.rule === "string") out.add(node.rule);
    for (const v of Object.values(node)) rulesOf(v, out);
  }
  return out;
}

async function showRules() {
  if (!current()) { $("rules-summary").textContent = "show a state first"; return; }
  const op = $("rules-op").value.trim();
  let doc, why = null;
  try {
    [doc, why] = await Promise.all([
      api("ground", {...current(), ops: $("ops-select").value}),
      op ? api("explain", {...stateOf(current()), op}) : null]);
  } catch (e) { say(e.message); return; }
  const keep = why ? rulesOf(why.reasons) : null;
  const box = $("rules");
  box.replaceChildren();
  const headers = Object.fromEntries((doc.files || []).map((f) => [f.file, f.header]));
  let file = null, derives = 0, shown = 0;
  for (const r of doc.rules) {
    if (keep && !keep.has(r.rule)) continue;
    const [name] = r.rule.split(":");
    if (name !== file) {
      file = name;
      box.append(element("h3", name, {class: "file"}));
      if (headers[name]) box.append(element("pre", headers[name], {class: "header"}));
    }
    const operation = r.text.startsWith("op(") && r.ground.length > 0;
    derives += operation;
    shown += 1;
    const div = element("div", `${r.rule}  ${r.text}`,
                        {class: operation ? "rule derives" : "rule"});
    if (operation) div.setAttribute("aria-label", `${r.rule}, derives an operation`);
    for (const g of r.ground) div.append(element("div", g, {class: "ground"}));
    box.append(div);
  }
  $("rules-summary").textContent = why
    ? `${shown} rules for ${why.operation} in ${doc.state}: it ` +
      (why.applies ? "applies, by the rules below" : "does not apply; the rules below " +
                     "are those whose preconditions fail")
    : `${doc.rules.length} rules for ${doc.state}; ${derives} derive an operation that applies`;
}

// -- the network (paper Fig. 6) ------------------------------------------------------------
const SVG = "http://www.w3.org/2000/svg";

function svgElement(tag, attrs) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
}

//: the colour of each operation type's edges, and the legend's words (types.lp's types;
//: an extension's own type is grey)
const TYPE_COLOURS = {I: "#1b7e5f", II: "#c4470b", III: "#5a4fa3", IV: "#c2185b"};
const TYPE_WORDS = {I: "type I: a loop (RO_I, CO_I)", II: "type II: two strands (RO_II, CO_II)",
                    III: "type III: a triangle (AO_III)", IV: "type IV: an end (RO_IV, CO_IV)"};
let netAbort = null;   // the network request under way, to cancel it

function netWarning(params) {
  // a network of every kind without a bound on its size can run for minutes
  const big = params.ops !== "raveling" && params.ops !== "raveling,arranging";
  if (big && !params.depth && (!params.max_crossings || Number(params.max_crossings) > 4)) {
    return "with every kind of operation the network grows fast: more than 4 crossings, " +
           "or no limit on how many operations away, can take minutes; draw it anyway?";
  }
  return null;
}

async function drawNetwork() {
  if (!current()) { say("show a state first"); return; }
  const params = {...stateOf(current()), ops: $("net-ops").value};
  if ($("net-max").value) params.max_crossings = $("net-max").value;
  if ($("net-depth").value) params.depth = $("net-depth").value;
  const warning = netWarning(params);
  if (warning && !window.confirm(warning)) return;
  say("");
  $("network-summary").textContent = "";
  $("network").replaceChildren();
  $("network-legend").hidden = true;
  if (netAbort) netAbort.abort();
  const abort = new AbortController();
  netAbort = abort;
  const t0 = Date.now();
  $("network-button").disabled = true;
  $("network-cancel").disabled = false;
  const tick = () => { $("network-progress").textContent =
    `working out the network (${Math.round((Date.now() - t0) / 1000)} s)`; };
  tick();
  const timer = setInterval(tick, 1000);
  let net;
  try {
    const response = await fetch(`/api/network?${query(params)}`, {signal: abort.signal});
    net = await response.json();
    if (!response.ok) throw new Error(net && net.error ? net.error.message : response.statusText);
  } catch (e) {
    if (e.name !== "AbortError") say(pageWords(e.message));
    net = null;
  } finally {
    clearInterval(timer);
    if (netAbort === abort) netAbort = null;
    $("network-button").disabled = false;
    $("network-cancel").disabled = true;
    $("network-progress").textContent = abort.signal.aborted ? "cancelled" : "";
  }
  if (!net) return;
  await layOut(net, params);
}

async function layOut(net, params) {
  // ELK's layered layout (elk.bundled.js): one partition per crossing count, so the
  // rows go by crossings as in Fig. 6, and the edges routed between the boxes
  const pictures = net.states.length <= 40;   // small drawings while the network is small
  const labelled = net.transitions.length <= 60;
  const w = pictures ? 150 : 64, h = pictures ? 130 : 34;
  const most = Math.max(...net.states.map((s) => s.crossings));
  const graph = {
    id: "network",
    layoutOptions: {"elk.algorithm": "layered", "elk.direction": "DOWN",
                    "elk.partitioning.activate": "true", "elk.edgeRouting": "ORTHOGONAL",
                    "elk.spacing.nodeNode": "36",
                    "elk.layered.spacing.nodeNodeBetweenLayers": "70",
                    "elk.spacing.edgeLabel": "4", "elk.edgeLabels.inline": "false"},
    children: net.states.map((s) => ({
      id: `S${s.id}`, width: w, height: h,
      layoutOptions: {"elk.partitioning.partition": String(most - s.crossings)}})),
    edges: net.transitions.map((t, i) => ({
      id: `e${i}`, sources: [`S${t.source}`], targets: [`S${t.target}`],
      labels: labelled ? [{text: t.operations.join(", "),
                           width: 7 * t.operations.join(", ").length, height: 14}] : []})),
  };
  const done = await new ELK().layout(graph);
  const width = done.width + 20, height = done.height + 20;
  const svg = svgElement("svg", {width, height, viewBox: `-10 -10 ${width} ${height}`,
                                 role: "group",
                                 "aria-label": `${net.states.length} states in rows by ` +
                                               "their crossings, and the transitions"});
  const defs = svgElement("defs", {});
  const types = [...new Set(net.transitions.map((t) => t.type))].sort();
  for (const ty of types) {
    const m = svgElement("marker", {id: `arrow-${ty}`, viewBox: "0 0 10 10", refX: 9, refY: 5,
                                    markerWidth: 7, markerHeight: 7, orient: "auto-start-reverse"});
    m.append(svgElement("path", {d: "M0,0 L10,5 L0,10 z", fill: TYPE_COLOURS[ty] || "#666"}));
    defs.append(m);
  }
  svg.append(defs);
  done.edges.forEach((e, i) => {
    const t = net.transitions[i], colour = TYPE_COLOURS[t.type] || "#666";
    for (const sec of e.sections || []) {
      const pts = [sec.startPoint, ...(sec.bendPoints || []), sec.endPoint];
      const line = svgElement("polyline", {points: pts.map((p) => `${p.x},${p.y}`).join(" "),
                                           class: "edge", stroke: colour,
                                           "marker-end": `url(#arrow-${t.type})`});
      const title = svgElement("title", {});
      title.textContent = `S${t.source} → S${t.target}: ${t.operations.join(", ")}`;
      line.append(title);
      svg.append(line);
    }
    for (const l of e.labels || []) {
      const text = svgElement("text", {x: l.x, y: l.y + 11, class: "edge-label", fill: colour});
      text.textContent = l.text;
      svg.append(text);
    }
  });
  for (const node of done.children) {
    const s = net.states.find((x) => `S${x.id}` === node.id);
    const {x, y} = node;
    const g = svgElement("g", {class: "node", tabindex: 0, role: "button",
                               "data-state": s.notation,
                               "aria-label": `open S${s.id}: ${s.notation}`});
    g.append(svgElement("rect", {x, y, width: w, height: h, rx: 6}));
    if (pictures) {
      // a placeholder until the drawing has come
      const wait = svgElement("text", {x: x + w / 2, y: y + h / 2 + 8, class: "waiting",
                                       "text-anchor": "middle"});
      wait.textContent = "drawing…";
      const img = svgElement("image", {x: x + 4, y: y + 18, width: w - 8, height: h - 22,
                                       href: `/api/draw.svg?${query({state: s.notation})}`});
      img.addEventListener("load", () => wait.remove());
      img.addEventListener("error", () => { wait.textContent = "no drawing"; });
      g.append(wait, img);
    }
    const label = svgElement("text", {x: x + 6, y: y + 14, class: "name"});
    label.textContent = `S${s.id} (${s.crossings})`;
    const title = svgElement("title", {});
    title.textContent = s.notation;
    g.append(label, title);
    const openIt = () => { showTab("state", null); open({state: s.notation}, true); };
    g.addEventListener("click", openIt);
    g.addEventListener("keydown", (e) => { if (e.key === "Enter" || e.key === " ") openIt(); });
    svg.append(g);
  }
  $("network").replaceChildren(svg);
  const legend = $("network-legend");
  legend.replaceChildren(...types.map((ty) => {
    const item = element("li");
    const swatch = element("span", "", {class: "swatch"});
    swatch.style.background = TYPE_COLOURS[ty] || "#666";
    item.append(swatch, document.createTextNode(TYPE_WORDS[ty] || `type ${ty}`));
    return item;
  }));
  legend.hidden = !types.length;
  $("network-summary").textContent =
    `${net.states.length} states, ${net.transitions.length} transitions (${params.ops})` +
    (labelled ? "" : "; hover over an edge for its operations");
}

// -- exercises: the student plans, the proof answers -----------------------------------------
let exercises = null;  // the server's (knotasp serve --exercises FILE)
let ex = null;         // the exercise under way

const proofs = new Map();   // the proofs answered, by their question

function solveOnce(params) {
  // one proof (the /api/solve stream), resolved with its result; asked once per page
  const key = JSON.stringify(params);
  if (!proofs.has(key)) {
    proofs.set(key, ask(params));
    proofs.get(key).catch(() => proofs.delete(key));
  }
  return proofs.get(key);
}

function ask(params) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) {
    for (const x of Array.isArray(v) ? v : [v]) if (x !== undefined && x !== null) q.append(k, x);
  }
  return new Promise((resolve, reject) => {
    const stream = new EventSource(`/api/solve?${q}`);
    stream.addEventListener("result", (e) => { stream.close(); resolve(JSON.parse(e.data)); });
    stream.addEventListener("error", (e) => {
      stream.close();
      reject(new Error(e.data ? JSON.parse(e.data).error.message : "the connection to the " +
                                                                    "server was lost"));
    });
  });
}

async function listExercises() {
  if (exercises === null) {
    try { exercises = (await api("exercises", {})).exercises; } catch (e) { say(e.message); return; }
  }
  const list = $("exercise-list");
  list.replaceChildren();
  if (!exercises.length) {
    list.append(element("li", "This server has no exercises: start it with knotasp serve " +
                              "--exercises FILE, or open a link that names a start and a goal."));
  }
  exercises.forEach((x, i) => {
    const b = element("button", `${i + 1}. ${x.name}`, {type: "button", class: "secondary",
                                                         "data-exercise": String(i + 1)});
    b.addEventListener("click", () => { startExercise(x, i + 1); exRemember(true); });
    const li = element("li");
    li.append(b, element("span", ` ${x.initial} → ${x.goal} (${x.ops})`, {class: "result"}));
    list.append(li);
  });
}

function exAddress() {
  if (!ex) return "/exercises";
  const q = new URLSearchParams();
  if (ex.number) q.set("n", String(ex.number));
  else {
    const t = ex.task;
    q.set("state", t.initial);
    q.set("goal", t.goal);
    q.set("ops", t.ops);
    for (const e of t.fixed) q.append("fixed", e);
    for (const e of t.grasped) q.append("grasped", e);
    if (t.manipulators) q.set("manipulators", String(t.manipulators));
  }
  for (const to of ex.path.slice(1)) q.append("to", to);   // each move by the state it reached
  return `/exercises?${q}`;
}

function exRemember(push) {
  const url = exAddress();
  if (url === location.pathname + location.search) return;
  if (push) history.pushState({tab: "exercises"}, "", url);
  else history.replaceState({tab: "exercises"}, "", url);
}

async function exFromAddress(q) {
  await listExercises();
  let task = null, number = null;
  if (q.get("n") && exercises && exercises[Number(q.get("n")) - 1]) {
    number = Number(q.get("n"));
    task = exercises[number - 1];
  } else if (q.get("state")) {
    task = {name: "an exercise", initial: q.get("state"), goal: q.get("goal") || "E_l-E_r",
            ops: q.get("ops") || "all", fixed: q.getAll("fixed"), grasped: q.getAll("grasped"),
            manipulators: q.get("manipulators") ? Number(q.get("manipulators")) : null,
            hint: "", description: ""};
  }
  if (!task) { $("exercise").hidden = true; ex = null; return; }
  const reached = q.getAll("to");
  startExercise(task, number, false);
  // the moves replayed: each reaches a state by an operation of the state before it
  for (const to of reached) {
    const next = await api("next", {state: ex.path[ex.path.length - 1], ops: task.ops});
    const s = next.states.find((x) => x.id !== 1 && x.notation === to);
    const t = s && next.transitions.find((x) => x.source === 1 && x.target === s.id);
    if (!t) { say(`no operation reaches ${to} from ${ex.path[ex.path.length - 1]}: ` +
                  "the moves stop there"); break; }
    ex.path.push(to);
    ex.moves.push(t.operations[0]);
  }
  await exRender();
}

function startExercise(task, number, render = true) {
  ex = {task, number, path: [task.initial], moves: [], optimum: [], best: []};
  $("exercise").hidden = false;
  $("exercise-heading").textContent = task.name;
  const ends = task.fixed.length ? `, ${task.fixed.map((e) => `E_${e[0]}`).join(" and ")} fixed`
                                 : "";
  $("exercise-task").textContent =
    `From ${task.initial} to ${task.goal}, by ${task.ops} operations${ends}` +
    (task.manipulators ? `, at most ${task.manipulators} manipulators` : "") + ".";
  $("hint").textContent = task.hint || "no hint for this one";
  $("hint").hidden = true;
  $("exercise-verdict").textContent = "";
  if (render) exRender();
}

function exParams(state) {
  const t = ex.task;
  const p = {state, goal: t.goal, ops: t.ops, fixed: t.fixed, plans: 1};
  if (t.manipulators) p.manipulators = t.manipulators;
  if (state === t.initial) p.grasped = t.grasped;
  return p;
}

async function exRender() {
  const here = ex.path[ex.path.length - 1];
  $("exercise-notation").textContent = here;
  $("exercise-undo").disabled = !ex.moves.length;
  const moves = $("exercise-moves");
  moves.replaceChildren(...ex.moves.map((m, i) => element("li", `${m} → ${ex.path[i + 1]}`)));
  if (!ex.moves.length) moves.append(element("li", "none yet", {class: "result"}));
  const [drawing, next] = await Promise.all([api("draw", {state: here}),
                                             api("next", {state: here, ops: ex.task.ops})]);
  $("exercise-drawing").innerHTML = drawing.svg;
  const ops = $("exercise-ops");
  ops.replaceChildren();
  const found = movesOf(next);
  for (const {op, target} of found) {
    const b = element("button", op, {type: "button", "data-move": op, "data-to": target,
                                     "aria-label": `move: ${op} to ${target}`});
    b.addEventListener("click", () => exMove(op, target));
    const li = element("li");
    li.append(b, element("span", ` → ${target}`, {class: "result"}));
    ops.append(li);
  }
  if (!found.length) ops.append(element("li", "none", {class: "result"}));
  await exJudge();
}

async function exMove(op, target) {
  ex.path.push(target);
  ex.moves.push(op);
  exRemember(true);
  await exRender();
}

async function exJudge() {
  // the optimum from here, and what the last move did to it
  const k = ex.path.length - 1, here = ex.path[k];
  $("exercise-status").textContent = "proving the optimum from here…";
  $("exercise-verdict").textContent = "";
  document.body.dataset.judged = "";
  let doc;
  try {
    doc = ex.best[k] || await solveOnce(exParams(here));
  } catch (e) {
    $("exercise-status").textContent = `no plan from here to the goal: ${e.message}`;
    document.body.dataset.judged = "no plan";
    return;
  }
  ex.best[k] = doc;
  const n = doc.N_t;
  const lines = [n === 0 ? "You are at the goal."
                         : `From here the optimum takes ${n} step${n === 1 ? "" : "s"}` +
                           (doc.optimal ? " (proven: no plan takes fewer)." : ".")];
  if (k > 0) {
    // (a replayed link has not proven the state before: it is proven now)
    try { ex.best[k - 1] = ex.best[k - 1] || await solveOnce(exParams(ex.path[k - 1])); }
    catch (e) { ex.best[k - 1] = null; }
  }
  if (k > 0 && ex.best[k - 1]) {
    const before = ex.best[k - 1], was = before.N_t, plan = before.plans[0];
    if (n === was - 1) lines.push("Your last move kept an optimal plan possible.");
    else {
      lines.push(`Your last move did not keep an optimal plan possible: from the state ` +
                 `before it the optimum was ${was} steps, and the best of those plans ` +
                 `goes on by ${plan.operations[0]} to ` +
                 `${plan.states[1]}; from the state you reached it is ${n} more, so your ` +
                 `plan takes at least ${k + n} steps where ${k - 1 + was} were possible.`);
    }
  }
  $("exercise-status").textContent = lines.join(" ");
  if (n === 0 && k > 0) await exGrade();
  document.body.dataset.judged = String(k);
}

function value(x) { return x === null || x === undefined ? "unknown" : String(x); }

async function exGrade() {
  // the student's plan, ranked by its grasps along the states it went through,
  // against the best plan from the start
  const t = ex.task;
  $("exercise-verdict").textContent = "grading your plan…";
  let mine, best;
  try {
    ex.best[0] = ex.best[0] || await solveOnce(exParams(t.initial));
    best = ex.best[0].plans[0];
    mine = (await solveOnce({...exParams(t.initial), via: ex.path.slice(1, -1),
                             max_steps: ex.moves.length})).plans[0];
  } catch (e) { $("exercise-verdict").textContent = e.message; return; }
  const rows = [["N_t (transitions)", mine.N_t, best.N_t],
                ["N_c (grasp changes)", mine.N_c, best.N_c],
                ["realizability", mine.realizability, best.realizability]];
  let verdict = "Your plan is as good as the best on every criterion.";
  if (mine.N_t > best.N_t) {
    verdict = `Your plan takes more transitions than the best (N_t ${mine.N_t} > ` +
              `${best.N_t}); no plan takes fewer than ${best.N_t} (proven by the ` +
              `${ex.best[0].method} search).`;
  } else if (mine.N_c !== null && best.N_c !== null && mine.N_c > best.N_c) {
    verdict = `Your plan takes as few transitions as the best, but changes grasps more ` +
              `often (N_c ${mine.N_c} > ${best.N_c}).`;
  } else if (mine.realizability !== null && best.realizability !== null &&
             mine.realizability < best.realizability) {
    verdict = `Your plan takes as few transitions and grasp changes as the best, but its ` +
              `realizability is lower (${mine.realizability} < ${best.realizability}).`;
  }
  const table = rows.map(([c, a, b]) => `${c}: yours ${value(a)}, best ${value(b)}`).join("; ");
  $("exercise-verdict").textContent = `${verdict} ${table}.`;
}

// -- plans ------------------------------------------------------------------------------------
let source = null;   // the stream of the proof running, if one is
let planned = false; // a plan was asked for on this page (its address then plans again)

function planParams() {
  const p = {state: current().label, manipulators: $("manipulators").value};
  if (current().knot) p.name = current().knot;   // the storyboard's title
  const kind = document.querySelector("input[name=goal-kind]:checked").value;
  if (kind === "state") p.goal = $("goal-state").value.trim();
  if (kind === "knot") p.goal_knot = $("goal-knot").value.trim();
  const q = new URLSearchParams(query(p));
  for (const end of ["left", "right"]) {
    if ($(`fixed-${end}`).checked) q.append("fixed", end);
    if ($(`grasped-${end}`).checked) q.append("grasped", end);
  }
  return q;
}

function grasp(g) { return `${g.motion || "hold"} of ${g.segment}${g.new ? "*" : ""}`; }

function renderPlans(doc) {
  const table = $("plan-table");
  table.replaceChildren();
  const head = element("tr");
  const steps = doc.plans.length ? doc.plans[0].steps.length : 0;
  for (const name of ["plan", ...Array.from({length: steps}, (_, i) => `step ${i + 1}`),
                      "max N_m", "N_t", "N_c", "realizability"]) {
    head.append(element("th", name, {scope: "col"}));
  }
  table.append(head);
  doc.plans.forEach((p, i) => {
    const row = element("tr");
    row.append(element("td", String(i + 1)));
    for (const st of p.steps) {
      const cell = element("td");
      cell.append(element("div", st.grasps.map(grasp).join(", ")),
                  element("div", st.operation, {class: "result"}));
      row.append(cell);
    }
    for (let k = p.steps.length; k < steps; k++) row.append(element("td", ""));
    row.append(element("td", String(p.N_m)), element("td", String(p.N_t)),
               element("td", String(p.N_c)), element("td", String(p.realizability)));
    table.append(row);
  });
  $("storyboard").innerHTML = doc.storyboard || "";
}

function plan() {
  if (!current()) { say("show a state first"); return; }
  const kind = document.querySelector("input[name=goal-kind]:checked").value;
  if (kind === "knot" && !$("goal-knot").value.trim()) {
    say("type the knot to tie, such as 3_1 left, or choose another goal"); return;
  }
  if (kind === "state" && !$("goal-state").value.trim()) {
    say("type the goal state, such as E_l-C1+a-C1+b-E_r, or choose another goal"); return;
  }
  if (source) source.close();
  const q = planParams();
  say("");
  $("plan-result").hidden = true;
  $("plan-button").disabled = true;
  $("cancel-button").disabled = false;
  $("plan-progress").textContent = "starting";
  source = new EventSource(`/api/solve?${q}`);
  const done = () => { source.close(); source = null; $("plan-button").disabled = false;
                       $("cancel-button").disabled = true; };
  source.addEventListener("progress", (e) => {
    const d = JSON.parse(e.data);
    // the line's own seconds (the proof's) give way to the page's (since Plan)
    $("plan-progress").textContent = `${d.line.replace(/\s*\(\d+ s\)$/, "")} (${d.seconds} s)`;
  });
  source.addEventListener("result", async (e) => {
    const doc = JSON.parse(e.data);
    done();
    if (!doc.plans.length) { $("plan-progress").textContent = `no plan: ${doc.message}`; return; }
    $("plan-progress").textContent =
      `N_t = ${doc.N_t}${doc.optimal ? ", proven optimal" : ""}, in ${doc.seconds} s` +
      (doc.ranking_stopped ? "; the time limit stopped the ranking by grasps: the best " +
                             "plans found by then, not proven best" : "");
    renderPlans(doc);
    $("plan-result").hidden = false;
    $("why-optimal").textContent = "…";
    try {
      const why = await api("why-optimal", q);
      $("why-optimal").textContent = describeOptimal(why);
    } catch (err) { $("why-optimal").textContent = err.message; }
  });
  source.addEventListener("error", (e) => {
    if (e.data) say(JSON.parse(e.data).error.message);
    else if (source) say("the connection to the server was lost");
    $("plan-progress").textContent = "";
    done();
  });
}

function describeOptimal(d) {
  const lines = [`N_t = ${d.N_t}, proven by the ${d.method} search`];
  if (d.bound) lines.push(`lower bound: ${d.bound.fewest_transitions} transitions ` +
                          `(${d.bound.source} bound)`);
  for (const h of d.horizons || []) lines.push(`  horizon ${h.horizon}: refuted by ${h.refuted_by}`);
  const c = (x) => x ? `N_t ${x.N_t}, N_c ${x.N_c}, realizability ${x.realizability}, ` +
                       `max N_m ${x.N_m}` : "none";
  lines.push(`best plan: ${c(d.best)}`, `next best: ${c(d.next)}`);
  if (d.separated_by) lines.push(`separated by ${d.separated_by}`);
  return lines.join("\n");
}

async function start() {
  for (const t of TABS) $(`tab-${t}`).addEventListener("click", () => showTab(t));
  // the tab list's keys: the arrows go to the tab before or after, Home and End to the ends
  $("tabs").addEventListener("keydown", (e) => {
    const at = TABS.findIndex((t) => $(`tab-${t}`).getAttribute("aria-selected") === "true");
    const to = {ArrowRight: at + 1, ArrowLeft: at - 1, Home: 0, End: TABS.length - 1}[e.key];
    if (to === undefined) return;
    e.preventDefault();
    const name = TABS[(to + TABS.length) % TABS.length];
    showTab(name);
    $(`tab-${name}`).focus();
  });
  $("network-form").addEventListener("submit", (e) => {
    e.preventDefault(); remember("network", false); drawNetwork();
  });
  $("network-cancel").addEventListener("click", () => { if (netAbort) netAbort.abort(); });
  $("rules-form").addEventListener("submit", (e) => {
    e.preventDefault(); remember("rules", true); showRules();
  });
  $("plan-form").addEventListener("submit", (e) => {
    e.preventDefault(); planned = true; remember("plan", false); plan();
  });
  $("cancel-button").addEventListener("click", () => {
    if (source) { source.close(); source = null; }
    $("plan-progress").textContent = "cancelled";
    $("plan-button").disabled = false;
    $("cancel-button").disabled = true;
  });
  $("state-form").addEventListener("submit", (event) => {
    event.preventDefault();
    const state = $("state-input").value.trim();
    const knot = $("knot-select").value;
    const format = $("code-format").value;
    if (state && format !== "paper") open({code: state, code_format: format}, true);
    else if (state) open({state}, true);
    else if (knot) open({knot}, true);
    else say("type a state or choose a bundled knot");
  });
  $("ops-select").addEventListener("change", () => { if (current()) open(current(), false); });
  $("knot-select").addEventListener("change", () => {
    if ($("knot-select").value) { $("state-input").value = ""; }
  });
  $("why-form").addEventListener("submit", (event) => {
    event.preventDefault();
    if (current() && $("why-input").value.trim()) explain($("why-input").value.trim());
  });
  $("curve-file").addEventListener("change", async () => {
    const file = $("curve-file").files[0];
    if (!file) return;
    const format = file.name.toLowerCase().endsWith(".json") ? "json" : "csv";
    say("");
    try {
      const response = await fetch(`/api/from-curve?points_format=${format}`,
                                   {method: "POST", body: await file.text()});
      const doc = await response.json();
      if (!response.ok) throw new Error(doc.error.message);
      open({state: doc.state}, true);
    } catch (e) { say(e.message); }
  });
  $("undo-button").addEventListener("click", () => {
    if (visited.length > 1) { visited.pop(); open(current(), false); }
  });
  try {
    for (const k of await api("knots", {})) {
      knots[k.name] = k;
      $("knot-select").append(element("option", `${k.name} (${k.initial_crossings} crossings)`,
                                      {value: k.name}));
    }
  } catch (e) {
    say(e.message);
  }
  $("hint-button").addEventListener("click", () => { $("hint").hidden = !$("hint").hidden; });
  $("exercise-undo").addEventListener("click", async () => {
    if (!ex || !ex.moves.length) return;
    ex.moves.pop(); ex.path.pop(); ex.best.length = ex.path.length;
    exRemember(true);
    await exRender();
  });
  $("exercise-restart").addEventListener("click", async () => {
    if (!ex) return;
    ex.moves = []; ex.path = [ex.task.initial]; ex.best.length = 1;
    exRemember(true);
    await exRender();
  });
  window.addEventListener("popstate", () => { restore(); });
  await restore();
}

start();
