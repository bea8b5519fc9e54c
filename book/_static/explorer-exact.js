// Exact forward kinematics of a 3-RPR in the browser: the engine of the
// book's explorer (book/explorer.md), with no floating point in any decision.
//
// Leg lengths are read as exact rationals (the grammar of
// rpr3.core.numbers.positive_rational). Every count, multiplicity and
// "on the unit circle" is decided in exact arithmetic over the Gaussian
// rationals Q(i) (BigInt numerators and denominators), following the
// closed form of rpr3.algebra.sextic and rpr3.algebra.shape:
//
//   S(t) = N_x N_y - s_a^2 t D^2,  t = cisbar_alpha,
//   E    = S with the factors it shares with D divided out (the divided
//          eliminant: those roots carry no solution),
//   cis_a = -N_x / (s_a t D), cis_alpha = 1/t, cis_b, cis_c linear in them,
//          all reduced to polynomials h(t) modulo E.
//
// E is split into square-free factors F_m (Yun), so a root of F_m has
// multiplicity m; the roots of F_m on the unit circle are the real roots of
// its real Cayley form R(tau) = c (tau + i)^n F_m((tau - i)/(tau + i)), and
// t = 1 when F_m(1) = 0. They are counted with a Sturm sequence and isolated
// by bisection on dyadic rationals. Angles and platform joints come from h
// at an exact point of the isolating interval; the interval is narrowed
// until a proven bound on their error (the width of the interval times
// sum k |h_k|, the Lipschitz constant of h on the closed unit disc) is below
// ACCURACY. When t = cisbar_alpha does not separate two solutions (they
// share one orientation) the closed form does not apply; the engine says
// so, and the page takes the answer from a table that rpr3 wrote, or leaves
// it to `python -m rpr3 solve`.
//
// Exposed as window.rpr3Exact (parseLeg, solve) for explorer.js.
(function () {
  "use strict";

  // --- exact rationals: [numerator, denominator], denominator > 0, reduced ----
  const ZERO = [0n, 1n], ONE = [1n, 1n];
  const babs = (a) => (a < 0n ? -a : a);
  function bgcd(a, b) {
    a = babs(a); b = babs(b);
    while (b) [a, b] = [b, a % b];
    return a;
  }
  function q(n, d = 1n) {
    if (d < 0n) { n = -n; d = -d; }
    const g = bgcd(n, d);
    return g > 1n ? [n / g, d / g] : [n, d];
  }
  const qadd = (a, b) => (a[1] === b[1] ? q(a[0] + b[0], a[1]) : q(a[0] * b[1] + b[0] * a[1], a[1] * b[1]));
  const qsub = (a, b) => (a[1] === b[1] ? q(a[0] - b[0], a[1]) : q(a[0] * b[1] - b[0] * a[1], a[1] * b[1]));
  const qmul = (a, b) => (a[0] === 0n || b[0] === 0n ? ZERO : q(a[0] * b[0], a[1] * b[1]));
  const qdiv = (a, b) => {
    if (b[0] === 0n) throw new Error("division by zero");
    return q(a[0] * b[1], a[1] * b[0]);
  };
  const qneg = (a) => [-a[0], a[1]];
  const qzero = (a) => a[0] === 0n;
  const qsign = (a) => (a[0] > 0n ? 1 : a[0] < 0n ? -1 : 0);
  const qabs = (a) => [babs(a[0]), a[1]];

  function bitlen(n) {
    n = babs(n);
    return n === 0n ? 0 : n.toString(2).length;
  }
  // The double nearest n/d to within one unit in the last place.
  function qfloat(a) {
    const [n, d] = a;
    if (n === 0n) return 0;
    const shift = bitlen(n) - bitlen(d) - 64;
    const m = shift >= 0 ? babs(n) / (d << BigInt(shift)) : (babs(n) << BigInt(-shift)) / d;
    const v = Number(m) * Math.pow(2, shift);
    return n < 0n ? -v : v;
  }

  // --- Gaussian rationals [re, im] ---------------------------------------------
  const GZERO = [ZERO, ZERO], GONE = [ONE, ZERO], GI = [ZERO, ONE];
  const gadd = (a, b) => [qadd(a[0], b[0]), qadd(a[1], b[1])];
  const gsub = (a, b) => [qsub(a[0], b[0]), qsub(a[1], b[1])];
  const gmul = (a, b) => [qsub(qmul(a[0], b[0]), qmul(a[1], b[1])), qadd(qmul(a[0], b[1]), qmul(a[1], b[0]))];
  const gconj = (a) => [a[0], qneg(a[1])];
  const gnorm = (a) => qadd(qmul(a[0], a[0]), qmul(a[1], a[1]));
  const gzero = (a) => qzero(a[0]) && qzero(a[1]);
  const greal = (r) => [r, ZERO];
  function gdiv(a, b) {
    const n = gnorm(b);
    if (qzero(n)) throw new Error("division by zero");
    const c = gmul(a, gconj(b));
    return [qdiv(c[0], n), qdiv(c[1], n)];
  }
  const gfloat = (a) => [qfloat(a[0]), qfloat(a[1])];

  // --- polynomials over Q(i): coefficient arrays, lowest degree first ------------
  function trim(p) {
    let n = p.length;
    while (n > 0 && gzero(p[n - 1])) n--;
    return p.slice(0, n);
  }
  const deg = (p) => p.length - 1; // -1 for the zero polynomial
  const lc = (p) => p[p.length - 1];
  function padd(a, b) {
    const out = [];
    for (let k = 0; k < Math.max(a.length, b.length); k++) out.push(gadd(a[k] || GZERO, b[k] || GZERO));
    return trim(out);
  }
  const pscale = (p, c) => trim(p.map((x) => gmul(x, c)));
  const psub = (a, b) => padd(a, pscale(b, [qneg(ONE), ZERO]));
  function pmul(a, b) {
    if (!a.length || !b.length) return [];
    const out = Array.from({ length: a.length + b.length - 1 }, () => GZERO);
    a.forEach((x, i) => { if (!gzero(x)) b.forEach((y, j) => { out[i + j] = gadd(out[i + j], gmul(x, y)); }); });
    return trim(out);
  }
  function pdivrem(a, b) {
    if (!b.length) throw new Error("division by the zero polynomial");
    let r = a.slice();
    const quo = Array.from({ length: Math.max(a.length - b.length + 1, 0) }, () => GZERO);
    const inv = gdiv(GONE, lc(b));
    while (r.length >= b.length) {
      const k = r.length - b.length, c = gmul(lc(r), inv);
      quo[k] = c;
      for (let j = 0; j < b.length; j++) r[k + j] = gsub(r[k + j], gmul(c, b[j]));
      r = trim(r.slice(0, r.length - 1));
    }
    return [trim(quo), r];
  }
  const pmonic = (p) => pscale(p, gdiv(GONE, lc(p)));
  function pgcd(a, b) {
    while (b.length) [a, b] = [b, pdivrem(a, b)[1]];
    return a.length ? pmonic(a) : a;
  }
  const pderiv = (p) => trim(p.slice(1).map((c, k) => gmul(c, greal(q(BigInt(k + 1))))));
  function peval(p, z) {
    let acc = GZERO;
    for (let k = p.length - 1; k >= 0; k--) acc = gadd(gmul(acc, z), p[k]);
    return acc;
  }
  // a^-1 modulo m (gcd(a, m) = 1), by the extended Euclidean algorithm.
  function pinverse(a, m) {
    let [r0, r1] = [m, pdivrem(a, m)[1]];
    let [s0, s1] = [[], [GONE]];
    while (r1.length) {
      const [quo, rem] = pdivrem(r0, r1);
      [r0, r1] = [r1, rem];
      [s0, s1] = [s1, psub(s0, pmul(quo, s1))];
    }
    if (deg(r0) !== 0) throw new Error("not invertible");
    return pdivrem(pscale(s0, gdiv(GONE, r0[0])), m)[1];
  }
  // --- a quick proof of square-freeness modulo a prime p = 1 (mod 4) ----------------
  // Q(i) maps to F_p with i -> a square root of -1; if p divides no denominator
  // and not the leading coefficient, gcd(f, f') modulo p has degree at least that
  // of gcd(f, f') over Q(i). So a unit gcd modulo p proves f square-free.
  const PRIMES = [1000000009n, 998244353n];
  function modpow(b, e, m) {
    let r = 1n;
    for (b %= m; e > 0n; e >>= 1n, b = (b * b) % m) if (e & 1n) r = (r * b) % m;
    return r;
  }
  const mod = (a, m) => ((a % m) + m) % m;
  const SQRT_MINUS_ONE = PRIMES.map((m) => {
    for (let g = 2n; ; g++) {
      const r = modpow(g, (m - 1n) / 4n, m);
      if ((r * r) % m === m - 1n) return r;
    }
  });
  function reduceMod(f, j) {
    const m = PRIMES[j], I = SQRT_MINUS_ONE[j];
    const part = (x) => {
      if (x[1] % m === 0n) return null;
      return mod(x[0] * modpow(mod(x[1], m), m - 2n, m), m);
    };
    const out = [];
    for (const c of f) {
      const re = part(c[0]), im = part(c[1]);
      if (re === null || im === null) return null;
      out.push((re + I * im) % m);
    }
    return out;
  }
  function gcdDegreeMod(a, b, m) {
    const strip = (p) => { while (p.length && p[p.length - 1] === 0n) p.pop(); return p; };
    a = strip(a.slice()); b = strip(b.slice());
    while (b.length) {
      const inv = modpow(b[b.length - 1], m - 2n, m);
      while (a.length >= b.length) {
        const k = a.length - b.length, c = (a[a.length - 1] * inv) % m;
        for (let j = 0; j < b.length; j++) a[k + j] = mod(a[k + j] - c * b[j], m);
        strip(a);
      }
      [a, b] = [b, a];
    }
    return a.length - 1;
  }
  function squarefreeModP(f) {
    const df = pderiv(f);
    for (let j = 0; j < PRIMES.length; j++) {
      const a = reduceMod(f, j), b = reduceMod(df, j);
      if (a === null || b === null || a[a.length - 1] === 0n) continue;
      return gcdDegreeMod(a, b, PRIMES[j]) === 0;
    }
    return false;
  }

  // Yun's square-free factorisation of a monic p: [[F_1, 1], [F_2, 2], ...], F_m monic.
  function squarefree(p) {
    if (deg(p) <= 1 || squarefreeModP(p)) return deg(p) >= 1 ? [[p, 1]] : [];
    const out = [];
    const dp = pderiv(p);
    const a0 = pgcd(p, dp);
    let b = pdivrem(p, a0)[0], c = pdivrem(dp, a0)[0];
    let d = psub(c, pderiv(b));
    for (let m = 1; deg(b) > 0; m++) {
      const a = pgcd(b, d);
      b = pdivrem(b, a)[0];
      c = pdivrem(d, a)[0];
      d = psub(c, pderiv(b));
      if (deg(a) > 0) out.push([pmonic(a), m]);
    }
    return out;
  }

  // --- real polynomials over Q, as integer coefficient arrays (BigInt) ------------
  // p with rational coefficients, times a positive integer, as integers.
  function integral(p) {
    let l = 1n;
    p.forEach((c) => { l = (l / bgcd(l, c[1])) * c[1]; });
    return p.map((c) => c[0] * (l / c[1]));
  }
  const rtrim = (p) => { let n = p.length; while (n > 0 && p[n - 1] === 0n) n--; return p.slice(0, n); };
  // Sign of p(m / 2^e) for an integer polynomial p.
  function rsign(p, m, e) {
    let acc = 0n, scale = 1n;
    const s = 1n << BigInt(e);
    // Horner on the homogenised form: acc = 2^(e deg p) p(m / 2^e).
    for (let k = p.length - 1; k >= 0; k--) { acc = acc * m + p[k] * scale; scale *= s; }
    return acc > 0n ? 1 : acc < 0n ? -1 : 0;
  }
  // Remainder of a by b over Q, scaled to integers by a positive factor.
  function rrem(a, b) {
    let r = a.map((c) => q(c));
    const bb = b.map((c) => q(c));
    while (r.length >= bb.length && r.length) {
      const k = r.length - bb.length, c = qdiv(r[r.length - 1], bb[bb.length - 1]);
      for (let j = 0; j < bb.length; j++) r[k + j] = qsub(r[k + j], qmul(c, bb[j]));
      r = r.slice(0, r.length - 1);
      while (r.length && qzero(r[r.length - 1])) r = r.slice(0, r.length - 1);
    }
    return r.length ? integral(r) : [];
  }
  function sturm(p) {
    const chain = [p, rtrim(p.slice(1).map((c, k) => c * BigInt(k + 1)))];
    while (chain[chain.length - 1].length > 1) {
      const r = rrem(chain[chain.length - 2], chain[chain.length - 1]);
      if (!r.length) break;
      chain.push(r.map((c) => -c));
    }
    return chain;
  }
  function variations(chain, m, e) {
    let v = 0, last = 0;
    for (const p of chain) {
      const s = rsign(p, m, e);
      if (s !== 0) { if (last !== 0 && s !== last) v++; last = s; }
    }
    return v;
  }

  // Isolating intervals [m/2^e, (m+1)/2^e] (or exact points) of the real roots of
  // a square-free integer polynomial p, by Sturm counts and bisection.
  function realRoots(p) {
    if (p.length < 2) return [];
    const n = p.length - 1;
    // Cauchy's bound, rounded up to a power of two: every root lies in (-2^k, 2^k).
    let ratio = 0n;
    for (let j = 0; j < n; j++) {
      const r = (babs(p[j]) + babs(p[n]) - 1n) / babs(p[n]);
      if (r > ratio) ratio = r;
    }
    const k = bitlen(ratio + 1n) + 1;
    const chain = sturm(p);
    const found = [];
    // Work with intervals (lo, hi] = (a / 2^e, b / 2^e].
    const stack = [[-(1n << BigInt(k)), 1n << BigInt(k), 0]];
    while (stack.length) {
      let [a, b, e] = stack.pop();
      const count = variations(chain, a, e) - variations(chain, b, e);
      if (count === 0) continue;
      if (count === 1) { found.push({ a, b, e }); continue; }
      const mid = a + b; // the midpoint (a + b) / 2^(e+1)
      stack.push([2n * a, mid, e + 1], [mid, 2n * b, e + 1]);
    }
    return found.map((iv) => ({ p, ...iv }));
  }
  // Narrow (a/2^e, b/2^e] with one root of p until its width is at most 2^-bits.
  function refine(iv, bits) {
    let { p, a, b, e } = iv;
    if (rsign(p, b, e) === 0) return { a: b, b, e, exact: true };
    while ((b - a) << BigInt(bits) > 1n << BigInt(e)) {
      const mid = a + b;
      a *= 2n; b *= 2n; e += 1;
      const s = rsign(p, mid, e);
      if (s === 0) return { a: mid, b: mid, e, exact: true };
      if (s === rsign(p, b, e)) b = mid; else a = mid;
    }
    return { a, b, e, exact: false };
  }

  // --- the 3-RPR -------------------------------------------------------------------
  // Leg text as an exact positive rational, or an Error with the reason.
  const NUM = "(?:[0-9]+(?:\\.[0-9]*)?|\\.[0-9]+)(?:[eE][+-]?[0-9]+)?";
  const LEG = new RegExp(`^[ \\t]*([+-]?)[ \\t]*(${NUM})(?:/(${NUM}))?[ \\t]*$`);
  const MAX_DIGITS = 120, MAX_EXPONENT = 60;
  function decimal(text) {
    const [mant, exp] = text.toLowerCase().split("e");
    const e = exp === undefined ? 0 : Number(exp);
    if (Math.abs(e) > MAX_EXPONENT) throw new Error(`exponent too large in '${text}'`);
    const [whole, frac = ""] = mant.split(".");
    let r = q(BigInt((whole || "0") + frac), 10n ** BigInt(frac.length));
    return e >= 0 ? qmul(r, [10n ** BigInt(e), 1n]) : qdiv(r, [10n ** BigInt(-e), 1n]);
  }
  function parseLeg(value, name = "leg") {
    const text = typeof value === "number" ? String(value) : String(value ?? "");
    if (text.length > MAX_DIGITS) throw new Error(`${name}: number too long (${text.length} characters, at most ${MAX_DIGITS})`);
    if (!text.trim()) throw new Error(`${name}: empty number`);
    const m = LEG.exec(text);
    if (!m) throw new Error(`${name}: not a rational number: '${text}' (write 7/2, 3.25 or 1e-3)`);
    let r = decimal(m[2]);
    if (m[3] !== undefined) {
      const den = decimal(m[3]);
      if (qzero(den)) throw new Error(`${name}: zero denominator in '${text}'`);
      r = qdiv(r, den);
    }
    if (m[1] === "-") r = qneg(r);
    if (qsign(r) <= 0) throw new Error(`${name} must be positive, got '${text.trim()}'`);
    return r;
  }
  const qstr = (r) => (r[1] === 1n ? `${r[0]}` : `${r[0]}/${r[1]}`);
  const gparse = (pair) => [parseRational(pair[0]), parseRational(pair[1])];
  function parseRational(s) {
    const [n, d = "1"] = s.split("/");
    return q(BigInt(n), BigInt(d));
  }

  // The closed-form pieces of one design, as polynomials in t (leg-free parts).
  // The joints are scaled to Gaussian integers first (by the least common
  // multiple of their denominators, `scale`; legs are scaled with them): angles
  // and multiplicities do not change, joints are scaled back, and integer data
  // keep the rational arithmetic below cheap.
  function designParts(design) {
    let scale = 1n;
    [...design.base, ...design.platform].flat().map(parseRational).forEach((x) => { scale = (scale / bgcd(scale, x[1])) * x[1]; });
    const up = (z) => gmul(gparse(z), greal([scale, 1n]));
    const base = design.base.map(up), plat = design.platform.map(up);
    const p = [gsub(plat[1], plat[0]), gsub(plat[2], plat[0])];
    const d = [gsub(base[1], base[0]), gsub(base[2], base[0])];
    const t = [GZERO, GONE];
    const P = [0, 1].map((k) => padd(pscale(t, gconj(p[k])), [gsub(GZERO, gconj(d[k]))]));
    const Q = [0, 1].map((k) => psub([p[k]], pscale(t, d[k])));
    const D = psub(pmul(P[0], Q[1]), pmul(P[1], Q[0]));
    return { base, p, d, P, Q, D, t, scale: [scale, 1n] };
  }

  const ACCURACY = 1e-12; // proven bound on the error of every angle (degrees) and joint

  // Sum of k |h_k|: a bound of |h'| on the closed unit disc (floats, rounded up).
  function lipschitz(h) {
    let s = 0;
    h.forEach((c, k) => { if (k) s += k * Math.hypot(Math.abs(qfloat(c[0])), Math.abs(qfloat(c[1]))); });
    return s * (1 + 1e-12) + 1e-300;
  }
  const degrees = (z) => {
    const a = (Math.atan2(z[1], z[0]) * 180) / Math.PI;
    return a === -180 ? 180 : a;
  };

  // The whole answer for exact legs s = [s_a, s_b, s_c] (rationals).
  function solveExact(design, parts, legs) {
    const { P, Q, D, t, base, p, d, scale } = parts;
    const s = legs.map((x) => qmul(x, scale));
    const u = s.map((x) => qmul(x, x));
    const c = [0, 1].map((k) => padd(pscale(t, greal(qsub(u[0], u[k + 1]))), pmul(Q[k], P[k])));
    const Nx = psub(pmul(c[0], Q[1]), pmul(c[1], Q[0]));
    const Ny = psub(pmul(P[0], c[1]), pmul(P[1], c[0]));
    const S = psub(pmul(Nx, Ny), pscale(pmul(t, pmul(D, D)), greal(u[0])));
    if (!S.length || !D.length) return { decided: false, reason: "the closed form degenerates (S or D vanishes identically)" };
    // E: S with the roots it shares with D divided out.
    let E = pmonic(S), spurious = [GONE];
    for (let g = pgcd(E, D); deg(g) > 0; g = pgcd(E, g)) {
      E = pdivrem(E, g)[0];
      spurious = pmul(spurious, g);
    }
    const common = pgcd(pgcd(spurious, Nx), Ny);
    if (deg(common) > 0 && circleRootCount(common) > 0) {
      return { decided: false, reason: "two postures share one orientation: t = cisbar_alpha does not separate them" };
    }
    if (deg(E) <= 0) return { decided: true, E, factors: [], postures: [], spuriousDegree: deg(spurious) };
    // h(t) modulo E for cis_a, cis_b, cis_c, cis_alpha.
    const invT = pinverse(t, E);
    const saX = pdivrem(pscale(pmul(Nx, pmul(invT, pinverse(D, E))), [qneg(ONE), ZERO]), E)[1];
    const h = [
      pscale(saX, greal(qdiv(ONE, s[0]))),
      pscale(psub(padd(saX, pscale(invT, p[0])), [d[0]]), greal(qdiv(ONE, s[1]))),
      pscale(psub(padd(saX, pscale(invT, p[1])), [d[1]]), greal(qdiv(ONE, s[2]))),
      invT,
    ].map((x) => pdivrem(x, E)[1]);
    const L = Math.max(...h.map(lipschitz)) * Math.max(1, ...legs.map(qfloat));
    const bits = Math.max(60, Math.ceil(Math.log2(L / ACCURACY)) + 4);
    const factors = squarefree(E);
    const postures = [];
    for (const [F, m] of factors) {
      for (const root of circleRoots(F, bits)) {
        const cis = h.map((hk) => peval(hk, root.t));
        const joints = [0, 1, 2].map((k) => gadd(base[k], gmul(greal(s[k]), cis[k]))).map((z) => gdiv(z, greal(scale)));
        const fc = cis.map(gfloat);
        const err = root.width * L;
        postures.push({
          theta_a: degrees(fc[0]), theta_b: degrees(fc[1]), theta_c: degrees(fc[2]), alpha: degrees(fc[3]),
          platform: joints.map(gfloat), multiplicity: m, singular: m > 1,
          error: (err * 180) / Math.PI / Math.max(1e-300, 1 - err) + 1e-15 * 360, t: gfloat(root.t),
        });
      }
    }
    postures.sort((x, y) => x.theta_a - y.theta_a || x.theta_b - y.theta_b || x.theta_c - y.theta_c || x.alpha - y.alpha);
    return { decided: true, E, factors, postures, spuriousDegree: deg(spurious) };
  }

  // The real Cayley form of a self-inversive F as an integer polynomial in tau.
  function cayley(F) {
    const n = deg(F);
    const minus = [gsub(GZERO, GI), GONE], plus = [GI, GONE]; // tau - i, tau + i
    let P = [];
    const powM = [[GONE]], powP = [[GONE]];
    for (let k = 1; k <= n; k++) { powM.push(pmul(powM[k - 1], minus)); powP.push(pmul(powP[k - 1], plus)); }
    F.forEach((c, k) => { P = padd(P, pscale(pmul(powM[k], powP[n - k]), c)); });
    const unit = gdiv(GONE, lc(P));
    const R = pscale(P, unit);
    if (!R.every((x) => qzero(x[1]))) throw new Error("internal: the Cayley form is not real");
    return integral(R.map((x) => x[0]));
  }
  function circleRootCount(G) {
    // roots of G on the circle are roots of gcd(G, G*), a self-inversive polynomial
    const n = deg(G);
    const star = trim(G.map((_, k) => gconj(G[n - k])));
    const H = pgcd(G, star);
    if (deg(H) <= 0) return 0;
    const sf = squarefree(H).map(([f]) => f).reduce(pmul, [GONE]);
    return realRoots(cayley(sf)).length + (gzero(peval(sf, GONE)) ? 1 : 0);
  }
  // Roots of a square-free self-inversive F on the unit circle, each as an exact
  // point t of the circle within `width` of the root.
  function circleRoots(F, bits) {
    const out = [];
    if (gzero(peval(F, GONE))) out.push({ t: GONE, width: 0 });
    for (const iv of realRoots(cayley(F))) {
      const r = refine(iv, bits);
      const m = r.a + r.b, e = r.e + 1; // the midpoint tau = m / 2^e
      const s = 1n << BigInt(e);
      const den = m * m + s * s;
      out.push({ t: [q(m * m - s * s, den), q(-2n * m * s, den)], width: r.exact ? 0 : Number(r.b - r.a) * Math.pow(2, -r.e) });
    }
    return out;
  }

  window.rpr3Exact = { parseLeg, parseRational, designParts, solveExact, qstr, qfloat, gfloat, pdivrem, squarefree, ACCURACY };
})();
