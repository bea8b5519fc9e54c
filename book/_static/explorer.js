// The offline explorer of the rpr3-gauss book (book/explorer.md).
//
// Everything runs here, in the browser: for the legs set by the sliders it
// evaluates the coefficients of the eliminant S(t), t = cisbar_alpha, from the
// closed-form tensor that rpr3 exports (window.RPR3_DESIGNS, written by
// rpr3.display.explorer), finds all its roots (Aberth's iteration, then Newton
// polishing), keeps the roots on the unit circle and recovers the posture over
// each by the linear back-substitution for O_a. State is exposed as
// window.rpr3Explorer.state for the book's browser test.
(function () {
  "use strict";

  // --- complex numbers as [re, im] -------------------------------------------
  const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
  const mul = (a, b) => [a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0]];
  const div = (a, b) => {
    const n = b[0] * b[0] + b[1] * b[1];
    return [(a[0] * b[0] + a[1] * b[1]) / n, (a[1] * b[0] - a[0] * b[1]) / n];
  };
  const abs = (a) => Math.hypot(a[0], a[1]);
  const conj = (a) => [a[0], -a[1]];
  const scale = (a, s) => [a[0] * s, a[1] * s];

  // Coefficients c_0..c_6 of S for the legs: sum over leg monomials of
  // u_a^i u_b^j u_c^k times the tensor row, u = squared legs.
  function coefficients(design, monomials, legs) {
    const u = legs.map((s) => s * s);
    const c = Array.from({ length: 7 }, () => [0, 0]);
    monomials.forEach((e, m) => {
      const w = Math.pow(u[0], e[0]) * Math.pow(u[1], e[1]) * Math.pow(u[2], e[2]);
      for (let k = 0; k < 7; k++) c[k] = add(c[k], scale(design.tensor[m][k], w));
    });
    const big = Math.max(...c.map(abs));
    while (c.length > 1 && abs(c[c.length - 1]) <= 1e-13 * big) c.pop();
    return c; // lowest degree first
  }

  // p(z) and p'(z) by Horner's rule; coefficients lowest degree first.
  function horner(c, z) {
    let p = [0, 0], dp = [0, 0];
    for (let k = c.length - 1; k >= 0; k--) {
      dp = add(mul(dp, z), p);
      p = add(mul(p, z), c[k]);
    }
    return [p, dp];
  }

  // All roots by Aberth's simultaneous iteration, then Newton polishing.
  function roots(c) {
    const n = c.length - 1;
    if (n < 1) return [];
    const lead = c[n];
    const radius = 1 + Math.max(...c.slice(0, n).map((a) => abs(div(a, lead))));
    let z = Array.from({ length: n }, (_, k) => {
      const a = (2 * Math.PI * k) / n + 0.4;
      return [0.5 * radius * Math.cos(a), 0.5 * radius * Math.sin(a)];
    });
    for (let it = 0; it < 500; it++) {
      let moved = 0;
      z = z.map((zk, k) => {
        const [p, dp] = horner(c, zk);
        if (abs(p) === 0) return zk;
        const ratio = div(p, dp);
        let s = [0, 0];
        z.forEach((zj, j) => { if (j !== k) s = add(s, div([1, 0], sub(zk, zj))); });
        const step = div(ratio, sub([1, 0], mul(ratio, s)));
        moved = Math.max(moved, abs(step) / Math.max(1, abs(zk)));
        return sub(zk, step);
      });
      if (moved < 1e-15) break;
    }
    return z.map((zk) => {
      for (let it = 0; it < 3; it++) {
        const [p, dp] = horner(c, zk);
        if (abs(dp) === 0) break;
        const next = sub(zk, div(p, dp));
        if (!(abs(horner(c, next)[0]) < abs(p))) break;
        zk = next;
      }
      return zk;
    });
  }

  // The posture over a root t on the circle: w = cis(alpha) = conj(t);
  // |z + P_k|^2 - |z|^2 = s_k^2 - s_a^2 (k = b, c) is linear in z = O_a - A.
  function posture(design, legs, t) {
    const w = scale(conj(t), 1 / abs(t));
    const P = design.p.map((pk, k) => sub(mul(pk, w), design.d[k]));
    const r0 = legs[1] * legs[1] - legs[0] * legs[0] - abs(P[0]) ** 2;
    const r1 = legs[2] * legs[2] - legs[0] * legs[0] - abs(P[1]) ** 2;
    const det = 2 * (P[0][0] * P[1][1] - P[0][1] * P[1][0]);
    if (Math.abs(det) < 1e-12 * abs(P[0]) * abs(P[1])) return null;
    const z = [(r0 * P[1][1] - r1 * P[0][1]) / det, (r1 * P[0][0] - r0 * P[1][0]) / det];
    if (Math.abs(abs(z) - legs[0]) > 1e-6 * legs[0]) return null;
    const A = design.base[0];
    const Oa = add(A, z);
    const joints = [Oa, add(Oa, mul(design.p[0], w)), add(Oa, mul(design.p[1], w))];
    return { alpha: (Math.atan2(w[1], w[0]) * 180) / Math.PI, joints };
  }

  function solve(design, monomials, legs) {
    const c = coefficients(design, monomials, legs);
    const all = roots(c);
    const onCircle = all.filter((t) => Math.abs(abs(t) - 1) < 1e-7);
    const postures = onCircle.map((t) => posture(design, legs, t)).filter((p) => p);
    postures.sort((a, b) => a.alpha - b.alpha);
    return { degree: c.length - 1, roots: all, circleRoots: onCircle, postures };
  }

  // --- drawing ------------------------------------------------------------------
  const SVG = "http://www.w3.org/2000/svg";
  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG, name);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    if (parent) parent.appendChild(e);
    return e;
  }
  const fmt = (x) => (Math.abs(x) < 5e-4 ? 0 : x).toFixed(3);

  function drawCircle(box, result) {
    box.textContent = "";
    const svg = el("svg", { viewBox: "-1.6 -1.6 3.2 3.2", role: "img",
      "aria-label": `Roots of the eliminant in the complex plane: ${result.circleRoots.length} of ${result.roots.length} on the unit circle` }, box);
    el("circle", { cx: 0, cy: 0, r: 1, fill: "none", stroke: "#444", "stroke-width": 0.02 }, svg);
    el("line", { x1: -1.5, y1: 0, x2: 1.5, y2: 0, stroke: "#999", "stroke-width": 0.01 }, svg);
    el("line", { x1: 0, y1: -1.5, x2: 0, y2: 1.5, stroke: "#999", "stroke-width": 0.01 }, svg);
    for (const t of result.roots) {
      const on = Math.abs(abs(t) - 1) < 1e-7;
      const r = abs(t), s = r > 1.45 ? 1.45 / r : 1; // roots far out are drawn at the edge
      el("circle", { cx: t[0] * s, cy: -t[1] * s, r: 0.06, fill: on ? "#1f77b4" : "white",
        stroke: on ? "#1f77b4" : "#d62728", "stroke-width": 0.02 }, svg);
    }
  }

  function drawPostures(box, design, legs, result) {
    box.textContent = "";
    const pts = design.base.slice();
    result.postures.forEach((p) => pts.push(...p.joints));
    const xs = pts.map((q) => q[0]), ys = pts.map((q) => q[1]);
    const pad = 0.08 * Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys), 1);
    const x0 = Math.min(...xs) - pad, x1 = Math.max(...xs) + pad;
    const y0 = Math.min(...ys) - pad, y1 = Math.max(...ys) + pad;
    const sw = 0.006 * Math.max(x1 - x0, y1 - y0);
    result.postures.forEach((p, k) => {
      const fig = document.createElement("figure");
      fig.className = "rpr3-explorer-posture";
      const svg = el("svg", { viewBox: `${x0} ${-y1} ${x1 - x0} ${y1 - y0}`, role: "img",
        "aria-label": `Posture ${k + 1}: platform rotated by ${p.alpha.toFixed(2)} degrees, legs ${legs.join(", ")}` }, null);
      fig.appendChild(svg);
      const flip = (q) => `${q[0]},${-q[1]}`;
      el("polygon", { points: design.base.map(flip).join(" "), fill: "none", stroke: "#999",
        "stroke-width": sw, "stroke-dasharray": `${3 * sw} ${2 * sw}` }, svg);
      el("polygon", { points: p.joints.map(flip).join(" "), fill: "#cfd8e3", stroke: "#333", "stroke-width": sw }, svg);
      p.joints.forEach((j, i) => {
        const b = design.base[i];
        el("line", { x1: b[0], y1: -b[1], x2: j[0], y2: -j[1], stroke: "#1f77b4", "stroke-width": 2 * sw }, svg);
        el("circle", { cx: b[0], cy: -b[1], r: 3 * sw, fill: "#333" }, svg);
        el("circle", { cx: j[0], cy: -j[1], r: 2.5 * sw, fill: "white", stroke: "#333", "stroke-width": sw }, svg);
      });
      const cap = document.createElement("figcaption");
      cap.textContent = `(${String.fromCharCode(97 + k)}) α = ${p.alpha.toFixed(2)}°`;
      fig.appendChild(cap);
      box.appendChild(fig);
    });
  }

  // --- page wiring ---------------------------------------------------------------
  function start() {
    const root = document.getElementById("rpr3-explorer");
    if (!root || !window.RPR3_DESIGNS) return;
    const data = window.RPR3_DESIGNS;
    const select = root.querySelector("#rpr3-design");
    const sliders = ["a", "b", "c"].map((k) => root.querySelector(`#rpr3-leg-${k}`));
    const shown = ["a", "b", "c"].map((k) => root.querySelector(`#rpr3-leg-${k}-value`));
    const summary = root.querySelector("#rpr3-summary");
    const table = root.querySelector("#rpr3-roots");
    const api = { state: null };

    function update() {
      const design = data.designs[select.value];
      const legs = sliders.map((s) => Number(s.value));
      legs.forEach((s, k) => { shown[k].textContent = s.toFixed(2); });
      const result = solve(design, data.leg_monomials, legs);
      api.state = { design: select.value, legs, degree: result.degree,
        roots: result.roots, circleRoots: result.circleRoots,
        count: result.postures.length, alphas: result.postures.map((p) => p.alpha) };
      summary.textContent = `${result.postures.length} real posture${result.postures.length === 1 ? "" : "s"}: ` +
        `${result.circleRoots.length} of the ${result.degree} roots of S lie on the unit circle.`;
      table.textContent = "";
      result.roots.slice().sort((a, b) => Math.atan2(a[1], a[0]) - Math.atan2(b[1], b[0])).forEach((t) => {
        const tr = document.createElement("tr");
        const on = Math.abs(abs(t) - 1) < 1e-7;
        [fmt(t[0]), fmt(t[1]), abs(t).toFixed(6), on ? "yes" : "no"].forEach((v) => {
          const td = document.createElement("td"); td.textContent = v; tr.appendChild(td);
        });
        table.appendChild(tr);
      });
      drawCircle(root.querySelector("#rpr3-circle"), result);
      drawPostures(root.querySelector("#rpr3-postures"), design, legs, result);
    }

    function choose() {
      const design = data.designs[select.value];
      sliders.forEach((s, k) => {
        s.min = design.range[0]; s.max = design.range[1]; s.step = 0.01; s.value = design.legs[k];
      });
      update();
    }

    Object.entries(data.designs).forEach(([key, d]) => {
      const o = document.createElement("option"); o.value = key; o.textContent = d.label; select.appendChild(o);
    });
    select.addEventListener("change", choose);
    sliders.forEach((s) => s.addEventListener("input", update));
    window.rpr3Explorer = api;
    choose();
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
