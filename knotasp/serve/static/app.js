// knotasp classroom: the page reads every answer from the JSON API under /api/, whose
// answers are the command line's --format json answers.
"use strict";

const $ = (id) => document.getElementById(id);
// the states visited, as API queries ({knot} or {state}); the last is on screen
const visited = [];

function query(params) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) {
    if (v !== undefined && v !== null && v !== "") q.append(k, v);
  }
  return q.toString();
}

async function api(path, params) {
  const response = await fetch(`/api/${path}?${query(params)}`);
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

function renderOperations(next) {
  const list = $("operations");
  list.replaceChildren();
  const notation = Object.fromEntries(next.states.map((s) => [s.id, s.notation]));
  const ops = [];
  for (const t of next.transitions) {
    if (t.source !== 1) continue;
    for (const op of t.operations) ops.push({op, kind: t.kind, target: notation[t.target]});
  }
  ops.sort((a, b) => a.op.localeCompare(b.op, "en", {numeric: true}));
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
    li.append(apply, why, element("span", `${kind} → ${target}`, {class: "result"}));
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

async function open(params, push) {
  say("");
  try {
    const [show, knot, drawing, next] = await Promise.all([
      api("show", params), api("identify", params), api("draw", params),
      api("next", {...params, ops: $("ops-select").value})]);
    const entry = {...params, label: show.notation};
    if (push) visited.push(entry); else visited[visited.length - 1] = entry;
    $("notation").textContent = show.notation;
    $("drawing").innerHTML = drawing.svg;
    renderFacts(show, knot);
    renderOperations(next);
    $("why").textContent = "";
    $("state-view").hidden = false;
    renderBreadcrumb();
    window.scrollTo(0, 0);
  } catch (e) {
    say(e.message);
  }
}

async function start() {
  $("state-form").addEventListener("submit", (event) => {
    event.preventDefault();
    const state = $("state-input").value.trim();
    const knot = $("knot-select").value;
    if (state) open({state}, true);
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
  $("undo-button").addEventListener("click", () => {
    if (visited.length > 1) { visited.pop(); open(current(), false); }
  });
  try {
    for (const k of await api("knots", {})) {
      $("knot-select").append(element("option", `${k.name} (${k.initial_crossings} crossings)`,
                                      {value: k.name}));
    }
  } catch (e) {
    say(e.message);
  }
}

start();
