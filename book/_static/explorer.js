// The offline explorer of the rpr3-gauss book (book/explorer.md).
//
// The answer for a design and three legs comes from the exact engine in
// explorer-exact.js (window.rpr3Exact): counts, multiplicities and which roots
// lie on the unit circle are decided in exact rational arithmetic, never by a
// float compared with a tolerance. Floating point is used here only to draw:
// the roots of the divided eliminant off the unit circle are placed by
// Aberth's iteration. The designs and their joints come from
// explorer-data.js (window.RPR3_DESIGNS, written by rpr3.display.explorer).
//
// Entry point for scripts and the book's browser test:
//
//   window.rpr3Explorer.solve(designName, [sa, sb, sc])
//     -> {count, singular, postures: [{alpha, theta_a, theta_b, theta_c,
//         multiplicity, singular, platform}], complex_solutions, decided,
//         source, accuracy, near, roots, reason}
//
// legs as numbers (read by their shortest decimal form) or strings ("7/2",
// "3.25", "1e-3"); angles in degrees in (-180, 180]; platform joints
// [[re, im], ...]; `accuracy` a proven bound on the error of every angle and
// joint; `count` null (and `decided` false) where the page cannot decide.
// Invalid legs throw an Error whose message says why.
(function () {
  "use strict";
  const X = window.rpr3Exact;
  const DATA = window.RPR3_DESIGNS;
  if (!X || !DATA) return;

  const parts = {};
  const partsOf = (name) => (parts[name] ||= X.designParts(DATA.designs[name]));
  // Two roots this close (in t), or a root this close to the unit circle, mean a
  // singular posture is near: the count changes under a small change of a leg.
  const NEAR = 1e-2;

  // --- display-only floats: roots of a polynomial by Aberth's iteration ---------
  const cadd = (a, b) => [a[0] + b[0], a[1] + b[1]];
  const csub = (a, b) => [a[0] - b[0], a[1] - b[1]];
  const cmul = (a, b) => [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]];
  const cdiv = (a, b) => {
    const n = b[0] * b[0] + b[1] * b[1];
    return [(a[0] * b[0] + a[1] * b[1]) / n, (a[1] * b[0] - a[0] * b[1]) / n];
  };
  const cabs = (a) => Math.hypot(a[0], a[1]);
  function horner(c, z) {
    let p = [0, 0], dp = [0, 0];
    for (let k = c.length - 1; k >= 0; k--) { dp = cadd(cmul(dp, z), p); p = cadd(cmul(p, z), c[k]); }
    return [p, dp];
  }
  function aberth(c) {
    const n = c.length - 1;
    if (n < 1) return [];
    const radius = 1 + Math.max(...c.slice(0, n).map((a) => cabs(cdiv(a, c[n]))));
    let z = Array.from({ length: n }, (_, k) => {
      const a = (2 * Math.PI * k) / n + 0.4;
      return [0.5 * radius * Math.cos(a), 0.5 * radius * Math.sin(a)];
    });
    for (let it = 0; it < 500; it++) {
      let moved = 0;
      z = z.map((zk, k) => {
        const [p, dp] = horner(c, zk);
        if (cabs(p) === 0) return zk;
        const ratio = cdiv(p, dp);
        let s = [0, 0];
        z.forEach((zj, j) => { if (j !== k) s = cadd(s, cdiv([1, 0], csub(zk, zj))); });
        const step = cdiv(ratio, csub([1, 0], cmul(ratio, s)));
        moved = Math.max(moved, cabs(step) / Math.max(1, cabs(zk)));
        return csub(zk, step);
      });
      if (moved < 1e-15) break;
    }
    return z;
  }

  // The roots of the divided eliminant E, each once: the circle roots exactly
  // (from the postures), the others placed by Aberth on each square-free factor.
  function rootsOf(result, postures) {
    const roots = [];
    for (const [F, m] of result.factors) {
      const onCircle = postures.filter((p) => p.multiplicity === m).map((p) => p.t);
      let approx = aberth(F.map(X.gfloat));
      for (const t of onCircle) {
        let best = 0;
        approx.forEach((z, k) => { if (cabs(csub(z, t)) < cabs(csub(approx[best], t))) best = k; });
        approx = approx.filter((_, k) => k !== best);
        roots.push({ value: t, multiplicity: m, on_unit_circle: true });
      }
      approx.forEach((z) => roots.push({ value: z, multiplicity: m, on_unit_circle: false }));
    }
    return roots;
  }

  function solve(designName, legs) {
    const design = DATA.designs[designName];
    if (!design) throw new Error(`unknown design '${designName}'; known: ${Object.keys(DATA.designs).join(", ")}`);
    if (!Array.isArray(legs) || legs.length !== 3) throw new Error("need three legs [s_a, s_b, s_c]");
    const exact = legs.map((v, k) => X.parseLeg(v, `s_${"abc"[k]}`));
    const r = X.solveExact(design, partsOf(designName), exact);
    const text = exact.map(X.qstr);
    if (!r.decided) {
      const hit = design.table.find((e) => e.legs.every((v, k) => v === text[k]));
      if (hit) return { ...hit.result, decided: true, source: "table", accuracy: 0, near: true, roots: [], reason: r.reason, legs: text };
      return { count: null, singular: null, postures: [], complex_solutions: null, decided: false, source: "none",
        near: true, roots: [], reason: r.reason, legs: text };
    }
    const roots = rootsOf(r, r.postures);
    let near = r.postures.some((p) => p.singular);
    roots.forEach((a, i) => {
      if (!a.on_unit_circle && Math.abs(cabs(a.value) - 1) < NEAR) near = true;
      roots.forEach((b, j) => { if (j > i && cabs(csub(a.value, b.value)) < NEAR) near = true; });
    });
    return {
      count: r.postures.length,
      singular: r.postures.some((p) => p.singular),
      complex_solutions: r.factors.reduce((n, [F]) => n + F.length - 1, 0),
      postures: r.postures.map(({ t, error, ...p }) => p),
      decided: true, source: "exact",
      accuracy: Math.max(0, ...r.postures.map((p) => p.error)),
      near, roots, legs: text,
      eliminant_degree: r.E.length - 1, spurious_degree: r.spuriousDegree,
    };
  }

  // --- drawing -------------------------------------------------------------------
  const SVG = "http://www.w3.org/2000/svg";
  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (parent) parent.appendChild(e);
    return e;
  }
  const fixed = (x, n) => (Math.abs(x) < 0.5 * Math.pow(10, -n) ? 0 : x).toFixed(n);

  function drawCircle(box, result) {
    box.textContent = "";
    const on = result.roots.filter((r) => r.on_unit_circle).length;
    const svg = el("svg", { viewBox: "-1.6 -1.6 3.2 3.2", role: "img", class: "rpr3-plane",
      "aria-label": `Roots of the divided eliminant E in the complex plane of t: ${on} of ${result.roots.length} on the unit circle` }, box);
    el("line", { x1: -1.5, y1: 0, x2: 1.5, y2: 0, class: "rpr3-axis" }, svg);
    el("line", { x1: 0, y1: -1.5, x2: 0, y2: 1.5, class: "rpr3-axis" }, svg);
    el("circle", { cx: 0, cy: 0, r: 1, class: "rpr3-unit-circle" }, svg);
    for (const root of result.roots) {
      const t = root.value, r = cabs(t), s = r > 1.45 ? 1.45 / r : 1; // far roots drawn at the edge
      el("circle", { cx: t[0] * s, cy: -t[1] * s, r: root.multiplicity > 1 ? 0.09 : 0.06,
        class: root.on_unit_circle ? "rpr3-root-real" : "rpr3-root-complex" }, svg);
    }
  }

  function drawPostures(box, design, result) {
    box.textContent = "";
    const base = design.base.map((z) => z.map((v) => X.qfloat(X.parseRational(v))));
    const pts = base.slice();
    result.postures.forEach((p) => pts.push(...p.platform));
    const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
    const pad = 0.08 * Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys), 1);
    const x0 = Math.min(...xs) - pad, x1 = Math.max(...xs) + pad;
    const y0 = Math.min(...ys) - pad, y1 = Math.max(...ys) + pad;
    const sw = 0.006 * Math.max(x1 - x0, y1 - y0);
    result.postures.forEach((p, k) => {
      const fig = document.createElement("figure");
      fig.className = "rpr3-explorer-posture";
      const svg = el("svg", { viewBox: `${x0} ${-y1} ${x1 - x0} ${y1 - y0}`, role: "img",
        "aria-label": `Posture ${k + 1}: platform at alpha = ${p.alpha.toFixed(2)} degrees` }, null);
      fig.appendChild(svg);
      const flip = (q) => `${q[0]},${-q[1]}`;
      el("polygon", { points: base.map(flip).join(" "), class: "rpr3-base", "stroke-width": sw,
        "stroke-dasharray": `${3 * sw} ${2 * sw}` }, svg);
      el("polygon", { points: p.platform.map(flip).join(" "), class: "rpr3-platform", "stroke-width": sw }, svg);
      p.platform.forEach((j, i) => {
        const b = base[i];
        el("line", { x1: b[0], y1: -b[1], x2: j[0], y2: -j[1], class: "rpr3-leg", "stroke-width": 2 * sw }, svg);
        el("circle", { cx: b[0], cy: -b[1], r: 3 * sw, class: "rpr3-base-joint" }, svg);
        el("circle", { cx: j[0], cy: -j[1], r: 2.5 * sw, class: "rpr3-platform-joint", "stroke-width": sw }, svg);
      });
      const cap = document.createElement("figcaption");
      cap.textContent = `(${String.fromCharCode(97 + k)}) α = ${p.alpha.toFixed(2)}°` + (p.singular ? `, singular (multiplicity ${p.multiplicity})` : "");
      fig.appendChild(cap);
      box.appendChild(fig);
    });
  }

  function fillRows(tbody, rows) {
    tbody.textContent = "";
    for (const row of rows) {
      const tr = document.createElement("tr");
      for (const v of row) { const td = document.createElement("td"); td.textContent = v; tr.appendChild(td); }
      tbody.appendChild(tr);
    }
  }

  // --- page wiring -------------------------------------------------------------------
  function start() {
    const root = document.getElementById("rpr3-explorer");
    if (!root) return;
    const $ = (sel) => root.querySelector(sel);
    const select = $("#rpr3-design");
    const keys = ["a", "b", "c"];
    const sliders = keys.map((k) => $(`#rpr3-leg-${k}`));
    const texts = keys.map((k) => $(`#rpr3-leg-${k}-text`));
    const range = { lo: $("#rpr3-range-lo"), hi: $("#rpr3-range-hi"), step: $("#rpr3-range-step") };
    const message = $("#rpr3-message");
    const legs = ["", "", ""]; // the exact legs in force, as typed or set by a slider
    let pending = false;

    function complain(text) {
      message.textContent = text;
      message.hidden = !text;
    }

    function readRange() {
      try {
        const lo = X.qfloat(X.parseLeg(range.lo.value, "slider minimum"));
        const hi = X.qfloat(X.parseLeg(range.hi.value, "slider maximum"));
        const step = X.qfloat(X.parseLeg(range.step.value, "slider step"));
        if (!(lo < hi)) throw new Error("the slider minimum must be below its maximum");
        if ((hi - lo) / step > 1e6) throw new Error("the slider step is too small for its range (at most a million steps)");
        [range.lo, range.hi, range.step].forEach((e) => e.removeAttribute("aria-invalid"));
        sliders.forEach((s) => { s.min = lo; s.max = hi; s.step = step; });
        return true;
      } catch (err) {
        complain(err.message);
        return false;
      }
    }

    function update() {
      pending = false;
      const bad = [];
      texts.forEach((t, k) => {
        try { X.parseLeg(t.value, `s_${keys[k]}`); t.removeAttribute("aria-invalid"); legs[k] = t.value.trim(); }
        catch (err) { t.setAttribute("aria-invalid", "true"); bad.push(err.message); }
      });
      if (bad.length) {
        complain(bad.join("; ") + ". The answer below is for the last valid legs.");
        return;
      }
      complain("");
      const name = select.value, design = DATA.designs[name];
      const result = solve(name, legs);
      api.state = { design: name, legs: result.legs, result };
      const n = result.count;
      const where = `${name} design, legs (${result.legs.join(", ")})`;
      const summary = $("#rpr3-summary");
      if (!result.decided) {
        summary.textContent = `Not decided in the browser: ${result.reason}. ` +
          `Run python -m rpr3 solve --legs ${result.legs.join(" ")} --geometry ${name}.`;
      } else {
        const sing = result.postures.filter((p) => p.singular);
        summary.textContent = `${n} real posture${n === 1 ? "" : "s"} (${where})` +
          (result.source === "table" ? ", from the table rpr3 wrote for these legs (the orientation does not separate two postures here)" : "") +
          (sing.length ? `; ${sing.length} singular: multiplicity ${sing.map((p) => p.multiplicity).join(", ")}` : "") +
          (result.source === "exact" ? `. ${result.complex_solutions} complex solutions; E has degree ${result.eliminant_degree}` +
            (result.spurious_degree ? ` (S has degree 6: its ${result.spurious_degree} spurious roots, shared with D, are divided out)` : "") + "." : ".");
      }
      $("#rpr3-near").hidden = !(result.decided && result.near);
      fillRows($("#rpr3-roots"), result.roots.slice().sort((a, b) => Math.atan2(a.value[1], a.value[0]) - Math.atan2(b.value[1], b.value[0]))
        .map((r) => [fixed(r.value[0], 6), fixed(r.value[1], 6), fixed(cabs(r.value), 6), String(r.multiplicity),
          r.on_unit_circle ? "yes (exact)" : "no (exact); position approximate"]));
      fillRows($("#rpr3-posture-table"), result.postures.map((p, k) => [`(${String.fromCharCode(97 + k)})`,
        p.alpha.toFixed(6), p.theta_a.toFixed(6), p.theta_b.toFixed(6), p.theta_c.toFixed(6), String(p.multiplicity)]));
      drawCircle($("#rpr3-circle"), result);
      drawPostures($("#rpr3-postures"), design, result);
    }
    const schedule = () => { if (!pending) { pending = true; requestAnimationFrame(update); } };

    function choose() {
      const design = DATA.designs[select.value];
      range.lo.value = String(design.range[0]);
      range.hi.value = String(design.range[1]);
      range.step.value = "0.01";
      readRange();
      texts.forEach((t, k) => { t.value = design.legs[k]; });
      sliders.forEach((s, k) => { s.value = X.qfloat(X.parseLeg(design.legs[k])); });
      update();
    }

    Object.entries(DATA.designs).forEach(([key, d]) => {
      const o = document.createElement("option"); o.value = key; o.textContent = `${key}: ${d.label}`; select.appendChild(o);
    });
    select.addEventListener("change", choose);
    sliders.forEach((s, k) => s.addEventListener("input", () => { texts[k].value = s.value; schedule(); }));
    texts.forEach((t, k) => t.addEventListener("input", () => {
      try {
        const v = X.qfloat(X.parseLeg(t.value));
        if (v < Number(sliders[k].min) || v > Number(sliders[k].max)) {
          range.lo.value = String(Math.min(Number(range.lo.value), v));
          range.hi.value = String(Math.max(Number(range.hi.value), v));
          const span = Number(range.hi.value) - Number(range.lo.value);
          if (span / Number(range.step.value) > 1e6) range.step.value = String(Math.pow(10, Math.ceil(Math.log10(span / 1e4))));
          readRange();
        }
        sliders[k].value = v;
      } catch (err) { /* the message comes from update() */ }
      schedule();
    }));
    Object.values(range).forEach((e) => e.addEventListener("change", () => { if (readRange()) complain(""); else e.setAttribute("aria-invalid", "true"); }));
    choose();
  }

  const api = { solve, designs: Object.keys(DATA.designs), accuracy: X.ACCURACY, state: null };
  window.rpr3Explorer = api;
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
