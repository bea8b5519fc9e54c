"""Independent pose-space numerical oracle for the planar 3-RPR manipulator.

This module is used only by the tests.  It does **not** import ``rpr3`` and it
never forms an eliminant (no resultant, no Groebner basis, no univariate
polynomial in ``tan(alpha/2)`` or in the Gauss plane).  Everything is computed
directly on the pose torus with numpy (grids, contours) and mpmath (Newton
refinement at 60 significant digits by default).  Agreement with ``rpr3`` is
therefore evidence that both are right.

Mechanism and notation
----------------------
A :class:`Design` holds the base joints ``A, B, C`` and the platform joints
``a, b, c`` (platform frame) as exact Gaussian rationals.  A pose is
``(theta, alpha)`` in radians: ``theta = theta_a`` is the direction of leg
``a`` and ``alpha`` the platform orientation.  At a fixed leg length ``s_a``::

    O_a = A + s_a e^{i theta},   O_k = O_a + (k - a) e^{i alpha}   (k = b, c),
    z_k = O_k - K  (K = B, C),   u_k = |z_k|^2,   s_k = |z_k|.

The *leg map* is ``F(theta, alpha) = (u_b, u_c)``.  Expanding ``|z_k|^2`` gives
the exact trigonometric form used everywhere below (``d_k = A - K``,
``m_k = k - a``)::

    u_k = c0_k + Re(P_k e^{i theta} + Q_k e^{i alpha} + R_k e^{i(theta - alpha)}),
    c0_k = |d_k|^2 + s_a^2 + |m_k|^2,  P_k = 2 s_a conj(d_k),
    Q_k = 2 conj(d_k) m_k,             R_k = 2 s_a conj(m_k),

so every partial derivative of ``u_k`` is available in closed form.  Products of
derivatives are combined with a small two-variable jet algebra (Leibniz rule).

* ``J = dF/d(theta, alpha)``, ``detJ = u_b,theta u_c,alpha - u_b,alpha u_c,theta``.
* Cusp: ``detJ = 0`` and ``K := grad(detJ) . v = 0`` with the kernel vector
  ``v = (-J12, J11)`` (``K1``) or ``v = (-J22, J21)`` (``K2``).  ``-K1`` is
  the derivative of ``u_b`` along the singular curve (tangent
  ``(-detJ_alpha, detJ_theta)``), ``-K2`` that of ``u_c``: a cusp is a point
  of the singular curve where its image in leg space stops.  ``K1`` also
  vanishes, spuriously, where row 1 of ``J`` vanishes (critical points of
  ``u_b``); such zeros are rejected.  Non-degeneracy (Whitney): the 2x2
  Jacobian of ``(detJ, K)`` is invertible.
* Shared orientation: along the singular curve, the twin ``theta'`` with
  ``u_b(theta', alpha) = u_b(theta, alpha)`` is the reflection
  ``theta' = -theta - 2 arg(P_b + R_b e^{-i alpha})``; zeros of
  ``e = u_c(theta', alpha) - u_c(theta, alpha)`` with ``theta' != theta`` are
  the shared-orientation fold points.

Public API
----------
Parsing and data:
    ``parse_gaussian(x) -> GaussQ``, ``parse_real(x) -> Fraction | mpf``,
    ``Design(A, B, C, a, b, c)`` (frozen; ``Design.scaled(f)``),
    ``Posture``, ``Cusp``, ``NearbyCheck``, ``SharedOrientationPoint``,
    ``ContinuationResult``.
Evaluation (mpmath, at the *current* ``mp.dps`` unless ``dps`` is given):
    ``leg_map(design, sa, theta, alpha) -> (u_b, u_c)``,
    ``leg_lengths(design, sa, theta, alpha) -> (s_a, s_b, s_c)``,
    ``leg_angles(design, sa, theta, alpha) -> (theta_a, theta_b, theta_c, alpha)`` (degrees),
    ``jacobian(design, sa, theta, alpha) -> ((J11, J12), (J21, J22))``,
    ``det_j(design, sa, theta, alpha)``, ``cusp_function(design, sa, theta, alpha, row=1)``.
Vectorised numpy (float64) versions for grids:
    ``leg_map_np``, ``det_j_np``, ``cusp_function_np``.
Geometry of the singular set (high-level routines work at ``dps=60``):
    ``singular_contours(design, sa, n=1024, pad_cells=0) -> list[ndarray]``,
    ``pose_cusps(design, sa, *, n=1024, dps=60) -> list[Cusp]``,
    ``three_postures_nearby(design, sa, cusp, *, h=1e-3, dps=60) -> NearbyCheck``,
    ``shared_orientation_points(design, sa, *, n=1024, dps=60) -> list[SharedOrientationPoint]``.
Forward problem and tracking:
    ``solve_legs(design, legs, *, n_alpha=8192, dps=60) -> list[Posture]``,
    ``continue_posture(design, sa, legs_path, start, ...) -> ContinuationResult``,
    ``match_posture(postures, pose) -> int``, ``torus_distance(p, q)``.

How the forward problem is solved (``solve_legs``)
--------------------------------------------------
With ``q = O_a - A`` and ``w_k(alpha) = m_k e^{i alpha} + d_k`` the loop
equations are ``|q| = s_a`` and ``|q + w_k| = s_k``; subtracting gives two
equations *linear* in ``q``: ``M(alpha) q = r(alpha)``.  For every ``alpha``
on a fine grid the residual ``|q(alpha)|^2 - s_a^2`` is evaluated (multiplied
by ``det(M)^2``, which keeps its sign and removes the double pole), its sign
changes (and near-zero local extrema, for close root pairs) are refined by a
bracketing solver in mpmath, ``theta = arg q``, and the pose is polished by
2-D Newton on the loop equations.  The orientations where ``M`` is singular
(closed form, a degree-1 trigonometric equation) are solved separately as a
line-circle intersection.

What the oracle does NOT share with an eliminant-based implementation
---------------------------------------------------------------------
* no polynomial in one variable is formed, factored or root-isolated; nothing
  is decided exactly (all counts are numerical, from grids + Newton);
* no tan-half-angle / Gauss-plane substitution: angles are used directly;
* cusps are found as Whitney cusps of the leg map on the pose torus (sign
  changes of ``K`` along contours of ``detJ``), not from a discriminant;
* shared-orientation points are found from their definition along the
  singular curve, not from a factor of any eliminant;
* posture tracking is plain predictor-corrector continuation in pose space.

Honest caveat: the scaled residual scanned by ``solve_legs``,
``|adj(M) r|^2 - s_a^2 det(M)^2``, is mathematically a trigonometric
polynomial in ``alpha`` carrying the same roots as an eliminant.  It is never
expanded into coefficients, only evaluated pointwise from the loop equations;
the tests additionally check completeness by brute-force Newton on the torus,
which shares nothing with it.

Remarks (used by the tests as cross-checks, not by the oracle)
--------------------------------------------------------------
Writing ``u_k = const_k(alpha) + Re(W_k e^{i theta})`` one finds
``e = 2 sin((theta' - theta)/2) * g(alpha)`` with ``g`` depending on ``alpha``
only and vanishing exactly where ``det M(alpha) = 0``.  Hence shared-orientation
fold points lie on the (at most two) lines ``alpha = alpha*`` with
``det M(alpha*) = 0``, which do not depend on ``s_a``; on such a line every
singular posture with ``u_b,theta != 0`` is one.  (The singular postures on the
line with ``u_b,theta = 0`` have ``theta' = theta``: column 1 of ``J`` vanishes.)

Consequently completeness is only as good as the grids: features (components
of ``{detJ = 0}``, close root pairs) smaller than the grid spacing can be
missed.  The ``n`` / ``n_alpha`` parameters control that resolution.

The module never changes the global ``mp.dps``; high-level routines use
``mp.workdps(dps)`` internally and return mpf values carrying that precision.
"""

from __future__ import annotations

import cmath
import math
import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from math import comb
from typing import Any, NamedTuple

import contourpy
import mpmath
import numpy as np
from mpmath import mp, mpc, mpf

__all__ = [
    "ContinuationResult",
    "Cusp",
    "Design",
    "GaussQ",
    "NearbyCheck",
    "Posture",
    "SharedOrientationPoint",
    "continue_posture",
    "cusp_function",
    "cusp_function_np",
    "det_j",
    "det_j_np",
    "jacobian",
    "leg_angles",
    "leg_lengths",
    "leg_map",
    "leg_map_np",
    "match_posture",
    "parse_gaussian",
    "parse_real",
    "pose_cusps",
    "shared_orientation_points",
    "singular_contours",
    "solve_legs",
    "three_postures_nearby",
    "torus_distance",
]

DEFAULT_DPS = 60
_EPS = float(np.finfo(float).eps)

# --------------------------------------------------------------------------
# Exact Gaussian rationals and parsing
# --------------------------------------------------------------------------


class GaussQ(NamedTuple):
    """An exact Gaussian rational ``re + im*i``."""

    re: Fraction
    im: Fraction

    def __add__(self, o: GaussQ) -> GaussQ:  # type: ignore[override]
        return GaussQ(self.re + o.re, self.im + o.im)

    def __sub__(self, o: GaussQ) -> GaussQ:
        return GaussQ(self.re - o.re, self.im - o.im)

    def __mul__(self, o: GaussQ) -> GaussQ:  # type: ignore[override]
        return GaussQ(self.re * o.re - self.im * o.im, self.re * o.im + self.im * o.re)

    def __truediv__(self, o: GaussQ) -> GaussQ:
        n = o.re * o.re + o.im * o.im
        if n == 0:
            raise ZeroDivisionError("division by zero Gaussian rational")
        return GaussQ((self.re * o.re + self.im * o.im) / n, (self.im * o.re - self.re * o.im) / n)

    def __neg__(self) -> GaussQ:
        return GaussQ(-self.re, -self.im)

    def to_mpc(self) -> mpc:
        """Value as an mpmath complex at the current precision."""
        return mpc(_frac_to_mpf(self.re), _frac_to_mpf(self.im))

    def to_complex(self) -> complex:
        """Value as a Python (float) complex."""
        return complex(float(self.re), float(self.im))


_ZERO = Fraction(0)
_NUMBER_RE = re.compile(r"(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


def _frac_to_mpf(x: Fraction) -> mpf:
    return mpf(x.numerator) / x.denominator


class _Parser:
    """Recursive-descent parser for ``+ - * /``, parentheses, numbers and ``I``.

    Grammar::

        expr  := term (('+' | '-') term)*
        term  := unary (('*' | '/') unary)*
        unary := ('+' | '-') unary | atom
        atom  := number ['I'] | 'I' | '(' expr ')'

    ``I``, ``i`` and ``j`` all denote the imaginary unit.  Numbers are
    integers, decimals (exact, ``13.236375`` is ``13236375/1000000``) or
    scientific notation; ``p/q`` is an ordinary division.
    """

    def __init__(self, text: str) -> None:
        self.s = text.replace(" ", "").replace("\t", "")
        self.i = 0

    def parse(self) -> GaussQ:
        if not self.s:
            raise ValueError("empty number")
        v = self._expr()
        if self.i != len(self.s):
            raise ValueError(f"cannot parse {self.s!r} at position {self.i}")
        return v

    def _peek(self) -> str:
        return self.s[self.i] if self.i < len(self.s) else ""

    def _expr(self) -> GaussQ:
        v = self._term()
        while self._peek() in ("+", "-") and self._peek():
            op = self._peek()
            self.i += 1
            w = self._term()
            v = v + w if op == "+" else v - w
        return v

    def _term(self) -> GaussQ:
        v = self._unary()
        while self._peek() in ("*", "/") and self._peek():
            op = self._peek()
            self.i += 1
            w = self._unary()
            v = v * w if op == "*" else v / w
        return v

    def _unary(self) -> GaussQ:
        ch = self._peek()
        if ch == "+":
            self.i += 1
            return self._unary()
        if ch == "-":
            self.i += 1
            return -self._unary()
        return self._atom()

    def _atom(self) -> GaussQ:
        ch = self._peek()
        if ch == "(":
            self.i += 1
            v = self._expr()
            if self._peek() != ")":
                raise ValueError(f"unbalanced parenthesis in {self.s!r}")
            self.i += 1
            return v
        if ch in ("I", "i", "j"):
            self.i += 1
            return GaussQ(_ZERO, Fraction(1))
        m = _NUMBER_RE.match(self.s, self.i)
        if not m:
            raise ValueError(f"cannot parse {self.s!r} at position {self.i}")
        self.i = m.end()
        val = Fraction(m.group(0))
        if self._peek() in ("I", "i", "j") and self._peek():  # "16I", "2j"
            self.i += 1
            return GaussQ(_ZERO, val)
        return GaussQ(val, _ZERO)


def parse_gaussian(x: Any) -> GaussQ:
    """Convert a complex-like value to an exact :class:`GaussQ`.

    Parameters
    ----------
    x : GaussQ, tuple, int, Fraction, str, float, complex or mpf
        A pair ``(re, im)`` (each parsed with :func:`parse_real`), a real
        number, or a string such as ``"13+16*I"``, ``"1/3"``, ``"3-I"``,
        ``"13.236375+16.096707*I"`` or ``"10*I"``.  Floats are converted
        exactly (their binary value).

    Returns
    -------
    GaussQ
    """
    if isinstance(x, GaussQ):
        return x
    if isinstance(x, tuple):
        if len(x) != 2:
            raise ValueError("a Gaussian rational tuple must be (re, im)")
        re_, im_ = (parse_real(t) for t in x)
        if not (isinstance(re_, Fraction) and isinstance(im_, Fraction)):
            raise TypeError("design coordinates must be exact")
        return GaussQ(re_, im_)
    if isinstance(x, str):
        return _Parser(x).parse()
    if isinstance(x, complex):
        return GaussQ(Fraction(x.real), Fraction(x.imag))
    if isinstance(x, mpc):
        return GaussQ(_mpf_to_frac(x.real), _mpf_to_frac(x.imag))
    r = parse_real(x)
    if not isinstance(r, Fraction):
        r = _mpf_to_frac(r)
    return GaussQ(r, _ZERO)


def _mpf_to_frac(x: mpf) -> Fraction:
    p, q = mpmath.libmp.to_rational(mpf(x)._mpf_)
    return Fraction(p, q)


def parse_real(x: Any) -> Fraction | mpf:
    """Convert a real value: exact inputs to Fraction, mpf stays mpf.

    Accepts int, Fraction, float (exact binary value), str (``"p/q"``,
    decimals, scientific notation, simple expressions) and mpf.
    """
    if isinstance(x, bool):
        raise TypeError("bool is not a number here")
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int):
        return Fraction(x)
    if isinstance(x, float):
        return Fraction(x)
    if isinstance(x, mpf):
        return x
    if isinstance(x, str):
        g = _Parser(x).parse()
        if g.im != 0:
            raise ValueError(f"{x!r} is not real")
        return g.re
    if isinstance(x, np.floating | np.integer):
        return Fraction(float(x)) if isinstance(x, np.floating) else Fraction(int(x))
    raise TypeError(f"cannot convert {x!r} to a real number")


def _to_mpf(x: Any) -> mpf:
    r = parse_real(x)
    return _frac_to_mpf(r) if isinstance(r, Fraction) else mpf(r)


# --------------------------------------------------------------------------
# Design
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Design:
    """A 3-RPR design: base joints ``A, B, C`` and platform joints ``a, b, c``.

    Each field accepts anything :func:`parse_gaussian` understands and is
    stored as an exact :class:`GaussQ`.
    """

    A: GaussQ
    B: GaussQ
    C: GaussQ
    a: GaussQ
    b: GaussQ
    c: GaussQ

    def __post_init__(self) -> None:
        for name in ("A", "B", "C", "a", "b", "c"):
            object.__setattr__(self, name, parse_gaussian(getattr(self, name)))

    def scaled(self, factor: Any) -> Design:
        """The design with every coordinate multiplied by a real ``factor``."""
        f = GaussQ(Fraction(parse_real(factor)), _ZERO)
        return Design(*(getattr(self, n) * f for n in ("A", "B", "C", "a", "b", "c")))


# --------------------------------------------------------------------------
# Trigonometric coefficients and jets
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class _LegCoef:
    """``u_k = c0 + Re(P e^{i th} + Q e^{i al} + R e^{i(th - al)})``."""

    c0: Any
    P: Any
    Q: Any
    R: Any
    d: Any  # A - K
    m: Any  # k - a


_COEF_CACHE: dict[tuple[Any, ...], tuple[_LegCoef, _LegCoef]] = {}


def _coefs_mp(design: Design, sa: Any) -> tuple[_LegCoef, _LegCoef]:
    """Coefficients of ``u_b`` and ``u_c`` in mpmath at the current precision."""
    sa_r = parse_real(sa)
    key = (design, sa_r, mp.prec)
    hit = _COEF_CACHE.get(key)
    if hit is not None:
        return hit
    s = _frac_to_mpf(sa_r) if isinstance(sa_r, Fraction) else mpf(sa_r)
    out = []
    for K, k in ((design.B, design.b), (design.C, design.c)):
        d = (design.A - K).to_mpc()
        m = (k - design.a).to_mpc()
        c0 = abs(d) ** 2 + s * s + abs(m) ** 2
        out.append(_LegCoef(c0, 2 * s * mpmath.conj(d), 2 * mpmath.conj(d) * m, 2 * s * mpmath.conj(m), d, m))
    res = (out[0], out[1])
    if len(_COEF_CACHE) > 256:
        _COEF_CACHE.clear()
    _COEF_CACHE[key] = res
    return res


def _coefs_np(design: Design, sa: Any) -> tuple[_LegCoef, _LegCoef]:
    """Coefficients of ``u_b`` and ``u_c`` as Python floats / complexes."""
    s = float(parse_real(sa))
    out = []
    for K, k in ((design.B, design.b), (design.C, design.c)):
        d = (design.A - K).to_complex()
        m = (k - design.a).to_complex()
        out.append(
            _LegCoef(abs(d) ** 2 + s * s + abs(m) ** 2, 2 * s * d.conjugate(), 2 * d.conjugate() * m, 2 * s * m.conjugate(), d, m)
        )
    return out[0], out[1]


_IPOW = (1, 1j, -1, -1j)
_NIPOW = (1, -1j, -1, 1j)

Jet = dict[tuple[int, int], Any]
"""Partial derivatives ``{(m, n): d^m/dtheta^m d^n/dalpha^n f}`` up to an order."""


def _u_jet(co: _LegCoef, eth: Any, eal: Any, ethal: Any, order: int) -> Jet:
    """All partials of ``u_k`` of total order <= ``order`` (closed form).

    Works for mpmath scalars and numpy arrays alike.
    """
    jet: Jet = {}
    for mm in range(order + 1):
        for nn in range(order + 1 - mm):
            val = co.R * (_IPOW[mm % 4] * _NIPOW[nn % 4]) * ethal
            if nn == 0:
                val = val + co.P * _IPOW[mm % 4] * eth
            if mm == 0:
                val = val + co.Q * _IPOW[nn % 4] * eal
            v = val.real
            if mm == 0 and nn == 0:
                v = v + co.c0
            jet[(mm, nn)] = v
    return jet


def _jet_order(f: Jet) -> int:
    return max(m + n for m, n in f)


def _jet_d(f: Jet, dm: int, dn: int) -> Jet:
    """Jet of the partial derivative ``d^dm/dtheta d^dn/dalpha f`` (order drops)."""
    o = _jet_order(f) - dm - dn
    return {(m, n): f[(m + dm, n + dn)] for m in range(o + 1) for n in range(o + 1 - m)}


def _jet_mul(f: Jet, g: Jet) -> Jet:
    """Jet of the product (two-variable Leibniz rule)."""
    o = min(_jet_order(f), _jet_order(g))
    out: Jet = {}
    for p in range(o + 1):
        for q in range(o + 1 - p):
            acc = 0
            for i in range(p + 1):
                for j in range(q + 1):
                    acc = acc + comb(p, i) * comb(q, j) * f[(i, j)] * g[(p - i, q - j)]
            out[(p, q)] = acc
    return out


def _jet_sub(f: Jet, g: Jet) -> Jet:
    o = min(_jet_order(f), _jet_order(g))
    return {(m, n): f[(m, n)] - g[(m, n)] for m in range(o + 1) for n in range(o + 1 - m)}


def _det_jet(bj: Jet, cj: Jet) -> Jet:
    """Jet of ``detJ = b_th c_al - b_al c_th`` (order one less than the inputs)."""
    return _jet_sub(_jet_mul(_jet_d(bj, 1, 0), _jet_d(cj, 0, 1)), _jet_mul(_jet_d(bj, 0, 1), _jet_d(cj, 1, 0)))


def _k_jet(dj: Jet, uj: Jet) -> Jet:
    """Jet of ``K = grad(detJ) . (-u_al, u_th)`` for the row of ``u`` (``uj``)."""
    return _jet_sub(_jet_mul(_jet_d(dj, 0, 1), _jet_d(uj, 1, 0)), _jet_mul(_jet_d(dj, 1, 0), _jet_d(uj, 0, 1)))


def _jets_mp(design: Design, sa: Any, theta: Any, alpha: Any, order: int) -> tuple[Jet, Jet]:
    cb, cc = _coefs_mp(design, sa)
    th, al = mpf(theta), mpf(alpha)
    eth, eal = mpmath.expj(th), mpmath.expj(al)
    ethal = eth / eal
    return _u_jet(cb, eth, eal, ethal, order), _u_jet(cc, eth, eal, ethal, order)


def _jets_np(design: Design, sa: Any, theta: Any, alpha: Any, order: int) -> tuple[Jet, Jet]:
    cb, cc = _coefs_np(design, sa)
    th = np.asarray(theta, dtype=float)
    al = np.asarray(alpha, dtype=float)
    eth, eal = np.exp(1j * th), np.exp(1j * al)
    ethal = np.exp(1j * (th - al))
    return _u_jet(cb, eth, eal, ethal, order), _u_jet(cc, eth, eal, ethal, order)


class _Workdps:
    """``mp.workdps(dps)`` if ``dps`` is given, else a no-op context."""

    def __init__(self, dps: int | None) -> None:
        self.ctx = mp.workdps(dps) if dps is not None else None

    def __enter__(self) -> None:
        if self.ctx is not None:
            self.ctx.__enter__()

    def __exit__(self, *exc: object) -> None:
        if self.ctx is not None:
            self.ctx.__exit__(*exc)


# --------------------------------------------------------------------------
# Scalar evaluation (mpmath)
# --------------------------------------------------------------------------


def leg_map(design: Design, sa: Any, theta: Any, alpha: Any, *, dps: int | None = None) -> tuple[mpf, mpf]:
    """Squared leg lengths ``(u_b, u_c)`` at pose ``(theta, alpha)`` (radians).

    Parameters
    ----------
    design : Design
    sa : real
        Fixed length of leg ``a``.
    theta, alpha : real
        Direction of leg ``a`` and platform orientation, radians.
    dps : int, optional
        Working precision; the current ``mp.dps`` when omitted.
    """
    with _Workdps(dps):
        bj, cj = _jets_mp(design, sa, theta, alpha, 0)
        return +bj[(0, 0)], +cj[(0, 0)]


def leg_lengths(design: Design, sa: Any, theta: Any, alpha: Any, *, dps: int | None = None) -> tuple[mpf, mpf, mpf]:
    """Leg lengths ``(s_a, s_b, s_c)`` at a pose."""
    with _Workdps(dps):
        ub, uc = leg_map(design, sa, theta, alpha)
        return _to_mpf(sa), mpmath.sqrt(ub), mpmath.sqrt(uc)


def _platform_points(design: Design, sa: Any, theta: Any, alpha: Any) -> tuple[mpc, mpc, mpc]:
    s = _to_mpf(sa)
    e = mpmath.expj(mpf(alpha))
    Oa = design.A.to_mpc() + s * mpmath.expj(mpf(theta))
    a = design.a.to_mpc()
    return Oa, Oa + (design.b.to_mpc() - a) * e, Oa + (design.c.to_mpc() - a) * e


def _deg(x: Any) -> mpf:
    """Angle in degrees normalised to (-180, 180], with -0 mapped to 0."""
    d = mpmath.degrees(_wrap(mpf(x)))
    if d <= -180:
        d += 360
    if d > 180:
        d -= 360
    if d == 0:
        d = mpf(0)
    return d


def _wrap(x: mpf) -> mpf:
    """Wrap a radian angle to (-pi, pi]."""
    tp = 2 * mp.pi
    y = x - tp * mpmath.floor(x / tp + mpf(1) / 2)
    if y <= -mp.pi:
        y += tp
    if y > mp.pi:
        y -= tp
    return y


def leg_angles(design: Design, sa: Any, theta: Any, alpha: Any, *, dps: int | None = None) -> tuple[mpf, mpf, mpf, mpf]:
    """``(theta_a, theta_b, theta_c, alpha)`` in degrees in (-180, 180].

    ``theta_k = arg(O_k - K)`` is the direction of leg ``k``.
    """
    with _Workdps(dps):
        Oa, Ob, Oc = _platform_points(design, sa, theta, alpha)
        out = []
        for joint, K in ((Oa, design.A), (Ob, design.B), (Oc, design.C)):
            z = joint - K.to_mpc()
            out.append(_deg(mpmath.atan2(z.imag, z.real)))
        return out[0], out[1], out[2], _deg(alpha)


def jacobian(design: Design, sa: Any, theta: Any, alpha: Any, *, dps: int | None = None) -> tuple[tuple[mpf, mpf], tuple[mpf, mpf]]:
    """``J = d(u_b, u_c)/d(theta, alpha)`` as ``((J11, J12), (J21, J22))``."""
    with _Workdps(dps):
        bj, cj = _jets_mp(design, sa, theta, alpha, 1)
        return (bj[(1, 0)], bj[(0, 1)]), (cj[(1, 0)], cj[(0, 1)])


def det_j(design: Design, sa: Any, theta: Any, alpha: Any, *, dps: int | None = None) -> mpf:
    """``det J`` at a pose (zero exactly at singular postures)."""
    (j11, j12), (j21, j22) = jacobian(design, sa, theta, alpha, dps=dps)
    with _Workdps(dps):
        return j11 * j22 - j12 * j21


def cusp_function(design: Design, sa: Any, theta: Any, alpha: Any, *, row: int = 1, dps: int | None = None) -> mpf:
    """``K = grad(detJ) . v`` with ``v = (-J12, J11)`` (row 1) or ``(-J22, J21)`` (row 2)."""
    with _Workdps(dps):
        bj, cj = _jets_mp(design, sa, theta, alpha, 2)
        kj = _k_jet(_det_jet(bj, cj), bj if row == 1 else cj)
        return kj[(0, 0)]


def _sigma(bj: Jet, cj: Jet) -> Any:
    """Scale-free singularity measure ``|detJ| / (|row1| |row2|)`` (sine of the row angle)."""
    j11, j12, j21, j22 = bj[(1, 0)], bj[(0, 1)], cj[(1, 0)], cj[(0, 1)]
    n1 = (j11 * j11 + j12 * j12) ** 0.5 if not isinstance(j11, mpf) else mpmath.hypot(j11, j12)
    n2 = (j21 * j21 + j22 * j22) ** 0.5 if not isinstance(j21, mpf) else mpmath.hypot(j21, j22)
    return abs(j11 * j22 - j12 * j21) / (n1 * n2)


# --------------------------------------------------------------------------
# numpy versions
# --------------------------------------------------------------------------


def leg_map_np(design: Design, sa: Any, theta: Any, alpha: Any) -> tuple[np.ndarray, np.ndarray]:
    """Vectorised ``(u_b, u_c)`` (float64, broadcasting ``theta`` and ``alpha``)."""
    bj, cj = _jets_np(design, sa, theta, alpha, 0)
    return bj[(0, 0)], cj[(0, 0)]


def det_j_np(design: Design, sa: Any, theta: Any, alpha: Any) -> np.ndarray:
    """Vectorised ``det J`` (float64)."""
    bj, cj = _jets_np(design, sa, theta, alpha, 1)
    return bj[(1, 0)] * cj[(0, 1)] - bj[(0, 1)] * cj[(1, 0)]


def cusp_function_np(design: Design, sa: Any, theta: Any, alpha: Any, *, row: int = 1) -> np.ndarray:
    """Vectorised cusp function ``K`` (see :func:`cusp_function`)."""
    bj, cj = _jets_np(design, sa, theta, alpha, 2)
    return _k_jet(_det_jet(bj, cj), bj if row == 1 else cj)[(0, 0)]


# --------------------------------------------------------------------------
# Torus helpers and Newton
# --------------------------------------------------------------------------


def _wrapf(x: float) -> float:
    return (x + math.pi) % (2 * math.pi) - math.pi


def torus_distance(p: Sequence[Any], q: Sequence[Any]) -> float:
    """Euclidean distance of two poses ``(theta, alpha)`` (radians) on the torus."""
    return math.hypot(_wrapf(float(p[0]) - float(q[0])), _wrapf(float(p[1]) - float(q[1])))


def _torus_distance_mp(p: Sequence[Any], q: Sequence[Any]) -> mpf:
    return mpmath.hypot(_wrap(mpf(p[0]) - mpf(q[0])), _wrap(mpf(p[1]) - mpf(q[1])))


NewtonFun = Callable[[mpf, mpf], tuple[mpf, mpf, mpf, mpf, mpf, mpf]]


def _newton2(
    fun: NewtonFun, x0: Sequence[Any], *, maxit: int = 60, max_step: float | None = None, tol: mpf | None = None
) -> tuple[mpf, mpf, bool]:
    """2-D Newton; ``fun(x, y) -> (f1, f2, j11, j12, j21, j22)``.

    Returns ``(x, y, converged)``; converged means the last step was below
    ``tol`` (default ``10**(5 - dps)``), or below ``10**(-dps/2)`` without
    decreasing any more (the rounding floor of an ill-conditioned root).
    """
    x, y = mpf(x0[0]), mpf(x0[1])
    if tol is None:
        tol = mpf(10) ** (5 - mp.dps)
    floor = mpf(10) ** (-mp.dps // 2)
    prev = mpf("inf")
    for _ in range(maxit):
        f1, f2, a, b, c, d = fun(x, y)
        det = a * d - b * c
        if det == 0:
            return x, y, False
        dx = (d * f1 - b * f2) / det
        dy = (a * f2 - c * f1) / det
        nrm = mpmath.hypot(dx, dy)
        if max_step is not None and nrm > max_step:
            dx, dy = dx * max_step / nrm, dy * max_step / nrm
        x, y = x - dx, y - dy
        if nrm < tol:
            return x, y, True
        if nrm < floor and nrm > prev / 4:
            return x, y, True  # quadratic convergence has reached the rounding floor
        prev = nrm
    return x, y, False


FloatNewtonFun = Callable[[float, float], tuple[float, float, float, float, float, float]]


def _newton2_float(fun: FloatNewtonFun, x0: Sequence[float], *, maxit: int = 80, max_step: float = 0.05) -> tuple[float, float, bool]:
    """Damped float64 version of :func:`_newton2` (used to pre-converge before mpmath)."""
    x, y = float(x0[0]), float(x0[1])
    prev = math.inf
    for _ in range(maxit):
        f1, f2, a, b, c, d = (float(v) for v in fun(x, y))
        det = a * d - b * c
        if det == 0 or not math.isfinite(det):
            return x, y, False
        dx = (d * f1 - b * f2) / det
        dy = (a * f2 - c * f1) / det
        nrm = math.hypot(dx, dy)
        if nrm > max_step:
            dx, dy = dx * max_step / nrm, dy * max_step / nrm
        x, y = x - dx, y - dy
        if nrm < 1e-13 or (nrm < 1e-8 and nrm > prev / 4):
            return x, y, True
        prev = nrm
    return x, y, False


def _dedupe(items: list[Any], key: Callable[[Any], tuple[Any, Any]], tol: float) -> list[Any]:
    out: list[Any] = []
    for it in items:
        if all(torus_distance(key(it), key(o)) > tol for o in out):
            out.append(it)
    return out


# --------------------------------------------------------------------------
# Singular contours
# --------------------------------------------------------------------------


def singular_contours(design: Design, sa: Any, n: int = 1024, pad_cells: int = 0) -> list[np.ndarray]:
    """Polylines of ``{detJ = 0}`` on the pose torus from an ``n x n`` grid.

    Parameters
    ----------
    design : Design
    sa : real
    n : int
        Grid cells per period (spacing ``2 pi / n``).
    pad_cells : int
        Extend the square ``[-pi, pi]^2`` by this many cells on every side
        (periodically), so that features on the seams appear whole at least
        once.  With ``pad_cells=0`` lines are cut at the seams: a line leaving
        through ``theta = pi`` continues from ``theta = -pi`` (same point on the
        torus).

    Returns
    -------
    list of ndarray, shape (N, 2)
        Columns ``(theta, alpha)`` in radians.  Closed loops repeat their
        first vertex at the end.
    """
    h = 2 * math.pi / n
    x = -math.pi + h * np.arange(-pad_cells, n + pad_cells + 1)
    th, al = np.meshgrid(x, x, indexing="xy")  # z[j, i] at (x[i], x[j])
    z = det_j_np(design, sa, th, al)
    gen = contourpy.contour_generator(x, x, z, line_type=contourpy.LineType.Separate)
    return [np.asarray(line, dtype=float) for line in gen.lines(0.0) if len(line) >= 2]


def _sign_change_candidates(lines: list[np.ndarray], values: Callable[[np.ndarray], np.ndarray]) -> list[tuple[float, float]]:
    """Points on the polylines where ``values`` changes sign (linear interpolation)."""
    cands: list[tuple[float, float]] = []
    for line in lines:
        v = values(line)
        s = np.sign(v)
        idx = np.nonzero(s[:-1] * s[1:] < 0)[0]
        for i in idx:
            t = v[i] / (v[i] - v[i + 1])
            p = line[i] + t * (line[i + 1] - line[i])
            cands.append((float(p[0]), float(p[1])))
        for i in np.nonzero(s == 0)[0]:
            cands.append((float(line[i][0]), float(line[i][1])))
    return cands


# --------------------------------------------------------------------------
# Cusps
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Cusp:
    """A real cusp of the leg map at fixed ``s_a``.

    Attributes
    ----------
    theta, alpha : mpf
        Pose in radians (``theta = theta_a``), wrapped to (-pi, pi].
    theta_deg, alpha_deg : mpf
        The same in degrees in (-180, 180].
    theta_b, theta_c : mpf
        Directions of legs ``b`` and ``c`` in degrees.
    s_b, s_c : mpf
        Leg lengths at the cusp (the cusp point in leg space).
    residual : mpf
        ``max(|detJ| / (|row1||row2|), |K| / (|grad detJ| |row|))``, scale free.
    whitney : mpf
        ``|det d(detJ, K)/d(theta, alpha)| / (|grad detJ| |grad K|)``; the cusp
        is non-degenerate when this is clearly non-zero.
    nondegenerate : bool
        ``whitney > 1e-12``.
    """

    theta: mpf
    alpha: mpf
    theta_deg: mpf
    alpha_deg: mpf
    theta_b: mpf
    theta_c: mpf
    s_b: mpf
    s_c: mpf
    residual: mpf
    whitney: mpf
    nondegenerate: bool

    @property
    def pose(self) -> tuple[mpf, mpf]:
        return self.theta, self.alpha

    @property
    def legs(self) -> tuple[mpf, mpf]:
        return self.s_b, self.s_c


def _cusp_newton_fun(design: Design, sa: Any, row: int) -> NewtonFun:
    def fun(x: mpf, y: mpf) -> tuple[mpf, mpf, mpf, mpf, mpf, mpf]:
        bj, cj = _jets_mp(design, sa, x, y, 3)
        dj = _det_jet(bj, cj)
        kj = _k_jet(dj, bj if row == 1 else cj)
        return dj[(0, 0)], kj[(0, 0)], dj[(1, 0)], dj[(0, 1)], kj[(1, 0)], kj[(0, 1)]

    return fun


def _cusp_newton_fun_float(design: Design, sa: Any, row: int) -> FloatNewtonFun:
    def fun(x: float, y: float) -> tuple[float, float, float, float, float, float]:
        bj, cj = _jets_np(design, sa, x, y, 3)
        dj = _det_jet(bj, cj)
        kj = _k_jet(dj, bj if row == 1 else cj)
        return dj[(0, 0)], kj[(0, 0)], dj[(1, 0)], dj[(0, 1)], kj[(1, 0)], kj[(0, 1)]

    return fun


def _cusp_record(design: Design, sa: Any, x: mpf, y: mpf) -> Cusp | None:
    """Validate a converged zero of ``(detJ, K_row)`` and build the record, or None if spurious."""
    bj, cj = _jets_mp(design, sa, x, y, 3)
    dj = _det_jet(bj, cj)
    n1 = mpmath.hypot(bj[(1, 0)], bj[(0, 1)])
    n2 = mpmath.hypot(cj[(1, 0)], cj[(0, 1)])
    nmax = max(n1, n2)
    # a vanishing row makes K of that row vanish trivially (critical point of u_k): spurious
    row, uj, nrow = (1, bj, n1) if n1 >= n2 else (2, cj, n2)
    if min(n1, n2) < mpf(10) ** (-mp.dps // 3) * nmax:
        return None
    kj = _k_jet(dj, uj)
    kother = _k_jet(dj, cj if row == 1 else bj)
    gd = mpmath.hypot(dj[(1, 0)], dj[(0, 1)])
    gk = mpmath.hypot(kj[(1, 0)], kj[(0, 1)])
    if gd == 0 or gk == 0:
        return None
    res = max(abs(dj[(0, 0)]) / (n1 * n2), abs(kj[(0, 0)]) / (gd * nrow), abs(kother[(0, 0)]) / (gd * min(n1, n2)))
    if res > mpf(10) ** (-mp.dps // 2):
        return None
    whit = abs(dj[(1, 0)] * kj[(0, 1)] - dj[(0, 1)] * kj[(1, 0)]) / (gd * gk)
    xw, yw = _wrap(x), _wrap(y)
    ta, tb, tc, ad = leg_angles(design, sa, xw, yw)
    return Cusp(
        theta=xw,
        alpha=yw,
        theta_deg=ta,
        alpha_deg=ad,
        theta_b=tb,
        theta_c=tc,
        s_b=mpmath.sqrt(bj[(0, 0)]),
        s_c=mpmath.sqrt(cj[(0, 0)]),
        residual=res,
        whitney=whit,
        nondegenerate=bool(whit > mpf("1e-12")),
    )


def pose_cusps(design: Design, sa: Any, *, n: int = 1024, dps: int = DEFAULT_DPS) -> list[Cusp]:
    """All real cusps of the leg map at fixed ``s_a``.

    Sign changes of ``K1`` and ``K2`` along the contours of ``detJ`` (grid of
    ``n`` cells per period, padded across the seams) are refined by Newton on
    ``(detJ, K)`` at ``dps`` digits; zeros where the corresponding row of
    ``J`` vanishes are rejected, the rest deduplicated on the torus.

    Returns
    -------
    list of Cusp
        Sorted by ``(alpha, theta)``.
    """
    lines = singular_contours(design, sa, n=n, pad_cells=4)
    cands: list[tuple[int, tuple[float, float]]] = []
    for row in (1, 2):

        def k_on_line(ln: np.ndarray, r: int = row) -> np.ndarray:
            return cusp_function_np(design, sa, ln[:, 0], ln[:, 1], row=r)

        cands.extend((row, p) for p in _sign_change_candidates(lines, k_on_line))
    found: list[Cusp] = []
    with mp.workdps(dps):
        for row, p in cands:
            if any(torus_distance(p, (float(c.theta), float(c.alpha))) < 1e-6 for c in found):
                continue
            xf, yf, ok = _newton2_float(_cusp_newton_fun_float(design, sa, row), p)
            if not ok:
                continue
            x, y, ok = _newton2(_cusp_newton_fun(design, sa, row), (xf, yf), max_step=0.05, maxit=30)
            if not ok:
                continue
            rec = _cusp_record(design, sa, x, y)
            if rec is not None and all(_torus_distance_mp(rec.pose, c.pose) > mpf(10) ** (-dps // 3) for c in found):
                found.append(rec)
    found.sort(key=lambda c: (float(c.alpha), float(c.theta)))
    return found


@dataclass(frozen=True)
class NearbyCheck:
    """Result of :func:`three_postures_nearby`.

    Attributes
    ----------
    inside : list of (mpf, mpf)
        Postures within ``radius`` of the cusp pose for legs displaced into the
        wedge (three expected).
    outside : list of (mpf, mpf)
        The same for the opposite displacement (one expected).
    legs_inside, legs_outside : (mpf, mpf)
        The displaced leg points ``(s_b, s_c)``.
    wedge_direction : (float, float)
        Unit vector in ``(s_b, s_c)`` space pointing into the cusp's wedge.
    radius : float
        Neighbourhood radius (radians, on the torus).
    """

    inside: list[tuple[mpf, mpf]]
    outside: list[tuple[mpf, mpf]]
    legs_inside: tuple[mpf, mpf]
    legs_outside: tuple[mpf, mpf]
    wedge_direction: tuple[float, float]
    radius: float

    @property
    def ok(self) -> bool:
        """Three postures inside the wedge, one outside."""
        return len(self.inside) == 3 and len(self.outside) == 1


def _project_to_singular(design: Design, sa: Any, x: mpf, y: mpf) -> tuple[mpf, mpf]:
    """Move a point onto ``detJ = 0`` along the gradient of ``detJ`` (Newton)."""
    for _ in range(60):
        bj, cj = _jets_mp(design, sa, x, y, 2)
        dj = _det_jet(bj, cj)
        g2 = dj[(1, 0)] ** 2 + dj[(0, 1)] ** 2
        t = dj[(0, 0)] / g2
        x, y = x - t * dj[(1, 0)], y - t * dj[(0, 1)]
        if abs(t) * mpmath.sqrt(g2) < mpf(10) ** (5 - mp.dps):
            break
    return x, y


def _leg_newton_fun(design: Design, sa: Any, ub: mpf, uc: mpf) -> NewtonFun:
    def fun(x: mpf, y: mpf) -> tuple[mpf, mpf, mpf, mpf, mpf, mpf]:
        bj, cj = _jets_mp(design, sa, x, y, 1)
        return bj[(0, 0)] - ub, cj[(0, 0)] - uc, bj[(1, 0)], bj[(0, 1)], cj[(1, 0)], cj[(0, 1)]

    return fun


def _newton_float(
    cb: _LegCoef, cc: _LegCoef, ub: float, uc: float, x: float, y: float, *, max_step: float, maxit: int = 80
) -> tuple[float, float, bool]:
    """Damped float64 Newton on ``F(theta, alpha) = (ub, uc)``."""
    for _ in range(maxit):
        fb, fc, j11, j12, j21, j22 = _f_and_j_float(cb, cc, x, y)
        det = j11 * j22 - j12 * j21
        if det == 0 or not math.isfinite(det):
            return x, y, False
        fb, fc = fb - ub, fc - uc
        ex = (j22 * fb - j12 * fc) / det
        ey = (j11 * fc - j21 * fb) / det
        n = math.hypot(ex, ey)
        if n > max_step:
            ex, ey = ex * max_step / n, ey * max_step / n
        x, y = x - ex, y - ey
        if n < 1e-10:
            return x, y, True
    return x, y, False


def _local_solutions(
    design: Design, sa: Any, ub: mpf, uc: mpf, center: tuple[mpf, mpf], starts: Iterable[tuple[float, float]], radius: float, step: float
) -> list[tuple[mpf, mpf]]:
    """Distinct solutions of ``F = (ub, uc)`` within ``radius`` of ``center``.

    Damped float64 Newton from every start, then Newton polish at the current
    precision; solutions are deduplicated at ``10**(-dps/3)``.
    """
    cb, cc = _coefs_np(design, sa)
    fub, fuc = float(ub), float(uc)
    sols: list[tuple[mpf, mpf]] = []
    seen: list[tuple[float, float]] = []
    for s0 in starts:
        x, y, ok = _newton_float(cb, cc, fub, fuc, s0[0], s0[1], max_step=step)
        if not ok or torus_distance((x, y), center) > radius:
            continue
        if any(torus_distance((x, y), q) < 1e-9 for q in seen):
            continue
        seen.append((x, y))
        xm, ym, okm = _newton2(_leg_newton_fun(design, sa, ub, uc), (x, y), maxit=40)
        if not okm or _torus_distance_mp((xm, ym), center) > radius:
            continue
        if all(_torus_distance_mp((xm, ym), q) > mpf(10) ** (-mp.dps // 3) for q in sols):
            sols.append((xm, ym))
    return sols


def three_postures_nearby(design: Design, sa: Any, cusp: Cusp, *, h: float = 1e-3, dps: int = DEFAULT_DPS) -> NearbyCheck:
    """Self-check of a cusp: three postures nearby inside the wedge, one outside.

    Two points ``p+-`` on the singular curve at arclength ``+-h`` from the cusp
    are mapped to leg space; their midpoint lies inside the cusp's wedge
    (the image curve is ``~ gamma'' t^2/2 +- gamma''' t^3/6``).  Newton on
    ``F = legs`` from a pattern of starts within a few ``h`` of the cusp pose
    collects the distinct postures within ``radius = 6 h``.  The mirrored leg
    point (outside the wedge) must have exactly one.
    """
    with mp.workdps(dps):
        x0, y0 = cusp.theta, cusp.alpha
        bj, cj = _jets_mp(design, sa, x0, y0, 2)
        dj = _det_jet(bj, cj)
        tx, ty = -dj[(0, 1)], dj[(1, 0)]
        tn = mpmath.hypot(tx, ty)
        tx, ty = tx / tn, ty / tn
        hh = mpf(h)
        pp = _project_to_singular(design, sa, x0 + hh * tx, y0 + hh * ty)
        pm = _project_to_singular(design, sa, x0 - hh * tx, y0 - hh * ty)
        u0 = leg_map(design, sa, x0, y0)
        up, um = leg_map(design, sa, *pp), leg_map(design, sa, *pm)
        u_in = ((up[0] + um[0]) / 2, (up[1] + um[1]) / 2)
        u_out = (2 * u0[0] - u_in[0], 2 * u0[1] - u_in[1])
        # kernel direction = tangent at a cusp; normal = gradient of detJ
        fx, fy, ftx, fty = float(x0), float(y0), float(tx), float(ty)
        starts: list[tuple[float, float]] = [(float(pp[0]), float(pp[1])), (float(pm[0]), float(pm[1]))]
        for k in np.linspace(-3.0, 3.0, 25):
            for off in np.linspace(-1.0, 1.0, 9):
                starts.append((fx + h * (k * ftx - off * fty), fy + h * (k * fty + off * ftx)))
        radius = 6 * h
        inside = _local_solutions(design, sa, *u_in, (x0, y0), starts, radius, step=h)
        outside = _local_solutions(design, sa, *u_out, (x0, y0), starts, radius, step=h)
        legs_in = (mpmath.sqrt(u_in[0]), mpmath.sqrt(u_in[1]))
        legs_out = (mpmath.sqrt(u_out[0]), mpmath.sqrt(u_out[1]))
        wx, wy = float(legs_in[0] - cusp.s_b), float(legs_in[1] - cusp.s_c)
        wn = math.hypot(wx, wy)
        return NearbyCheck(inside, outside, legs_in, legs_out, (wx / wn, wy / wn), radius)


# --------------------------------------------------------------------------
# Shared-orientation fold points
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class SharedOrientationPoint:
    """A singular posture with a different twin posture of the same legs and orientation.

    Attributes
    ----------
    alpha, theta, theta_twin : mpf
        Radians: the common orientation, the singular (fold) posture's
        ``theta_a`` and the twin's ``theta_a``.
    alpha_deg, theta_deg, theta_twin_deg : mpf
        The same in degrees in (-180, 180].
    s_b, s_c : mpf
        The common legs.
    det_j_twin : mpf
        ``det J`` at the twin (non-zero for a simple fold point).
    residual : mpf
        ``max(|detJ| / (|row1||row2|), |e| / s_c^2)`` at the fold posture.
    """

    alpha: mpf
    theta: mpf
    theta_twin: mpf
    alpha_deg: mpf
    theta_deg: mpf
    theta_twin_deg: mpf
    s_b: mpf
    s_c: mpf
    det_j_twin: mpf
    residual: mpf


def _twin_theta(cb: _LegCoef, theta: Any, alpha: Any, lib: Any) -> Any:
    """The second root ``theta'`` of ``u_b(theta', alpha) = u_b(theta, alpha)``.

    ``u_b = const(alpha) + Re(W e^{i theta})`` with ``W = P_b + R_b e^{-i alpha}``,
    so ``cos(theta' + arg W) = cos(theta + arg W)``: ``theta' = -theta - 2 arg W``.
    """
    if lib is np:
        w = cb.P + cb.R * np.exp(-1j * np.asarray(alpha))
        return -np.asarray(theta) - 2 * np.angle(w)
    w = cb.P + cb.R * mpmath.expj(-alpha)
    return -theta - 2 * mpmath.arg(w)


def _shared_e_np(design: Design, sa: Any, line: np.ndarray) -> np.ndarray:
    cb, _ = _coefs_np(design, sa)
    th, al = line[:, 0], line[:, 1]
    tw = _twin_theta(cb, th, al, np)
    _, uc_tw = leg_map_np(design, sa, tw, al)
    _, uc = leg_map_np(design, sa, th, al)
    return uc_tw - uc


def _shared_newton_fun(design: Design, sa: Any) -> NewtonFun:
    cb, _ = _coefs_mp(design, sa)

    def fun(x: mpf, y: mpf) -> tuple[mpf, mpf, mpf, mpf, mpf, mpf]:
        bj, cj = _jets_mp(design, sa, x, y, 2)
        dj = _det_jet(bj, cj)
        w = cb.P + cb.R * mpmath.expj(-y)
        dw = -1j * cb.R * mpmath.expj(-y)
        dphi = (dw / w).imag
        xt = -x - 2 * mpmath.arg(w)
        _, cjt = _jets_mp(design, sa, xt, y, 1)
        e = cjt[(0, 0)] - cj[(0, 0)]
        e_th = -cjt[(1, 0)] - cj[(1, 0)]
        e_al = cjt[(1, 0)] * (-2 * dphi) + cjt[(0, 1)] - cj[(0, 1)]
        return dj[(0, 0)], e, dj[(1, 0)], dj[(0, 1)], e_th, e_al

    return fun


def shared_orientation_points(design: Design, sa: Any, *, n: int = 1024, dps: int = DEFAULT_DPS) -> list[SharedOrientationPoint]:
    """Shared-orientation fold points at fixed ``s_a``, found from the definition.

    Along the contours of ``detJ`` the twin ``theta'`` is computed in closed
    form and ``e = u_c(theta', alpha) - u_c(theta, alpha)`` is scanned for sign
    changes; each is refined by Newton on ``(detJ, e)`` at ``dps`` digits and
    kept when ``theta' != theta`` (``e`` also vanishes trivially where
    ``theta' = theta``).

    Returns
    -------
    list of SharedOrientationPoint
        Sorted by ``(alpha, theta)``.
    """
    lines = singular_contours(design, sa, n=n, pad_cells=4)
    cands = _sign_change_candidates(lines, lambda ln: _shared_e_np(design, sa, ln))
    out: list[SharedOrientationPoint] = []
    with mp.workdps(dps):
        cb, _ = _coefs_mp(design, sa)
        for p in cands:
            x, y, ok = _newton2(_shared_newton_fun(design, sa), p, max_step=0.05)
            if not ok:
                continue
            x, y = _wrap(x), _wrap(y)
            xt = _wrap(_twin_theta(cb, x, y, mpmath))
            if abs(mpmath.sin((xt - x) / 2)) < mpf("1e-8"):
                continue  # trivial zero: theta' = theta
            bj, cj = _jets_mp(design, sa, x, y, 1)
            ubt, uct = leg_map(design, sa, xt, y)
            n1 = mpmath.hypot(bj[(1, 0)], bj[(0, 1)])
            n2 = mpmath.hypot(cj[(1, 0)], cj[(0, 1)])
            detv = bj[(1, 0)] * cj[(0, 1)] - bj[(0, 1)] * cj[(1, 0)]
            res = max(abs(detv) / (n1 * n2), abs(uct - cj[(0, 0)]) / cj[(0, 0)], abs(ubt - bj[(0, 0)]) / bj[(0, 0)])
            if res > mpf(10) ** (-dps // 2):
                continue
            if any(_torus_distance_mp((x, y), (o.theta, o.alpha)) < mpf(10) ** (-dps // 3) for o in out):
                continue
            out.append(
                SharedOrientationPoint(
                    alpha=y,
                    theta=x,
                    theta_twin=xt,
                    alpha_deg=_deg(y),
                    theta_deg=_deg(x),
                    theta_twin_deg=_deg(xt),
                    s_b=mpmath.sqrt(bj[(0, 0)]),
                    s_c=mpmath.sqrt(cj[(0, 0)]),
                    det_j_twin=det_j(design, sa, xt, y),
                    residual=res,
                )
            )
    out.sort(key=lambda o: (float(o.alpha), float(o.theta)))
    return out


# --------------------------------------------------------------------------
# Forward problem: loop equations solved directly
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Posture:
    """One real posture (assembly mode) for given legs.

    Attributes
    ----------
    theta, alpha : mpf
        Pose in radians (``theta = theta_a``), wrapped to (-pi, pi].
    theta_a, theta_b, theta_c, alpha_deg : mpf
        Leg directions ``arg(O_k - K)`` and orientation, degrees in (-180, 180].
    det_j : mpf
        ``det J`` at the posture.
    residual : mpf
        ``max_k |s_k(pose) - s_k|`` (absolute, legs ``b`` and ``c``).
    degenerate_orientation : bool
        True when found at an orientation where the linear system of the loop
        equations is singular (line-circle branch).
    """

    theta: mpf
    alpha: mpf
    theta_a: mpf
    theta_b: mpf
    theta_c: mpf
    alpha_deg: mpf
    det_j: mpf
    residual: mpf
    degenerate_orientation: bool = field(default=False)

    @property
    def pose(self) -> tuple[mpf, mpf]:
        return self.theta, self.alpha


def _lin_system(design: Design, sa: mpf, sb: mpf, sc: mpf, alpha: mpf) -> tuple[mpc, mpc, mpf, mpf]:
    """``w_b, w_c`` and right-hand sides ``r_b, r_c`` of ``Re(conj(w_k) q) = r_k``."""
    cb, cc = _coefs_mp(design, sa)
    e = mpmath.expj(alpha)
    wb, wc = cb.m * e + cb.d, cc.m * e + cc.d
    rb = (sb * sb - sa * sa - abs(wb) ** 2) / 2
    rc = (sc * sc - sa * sa - abs(wc) ** 2) / 2
    return wb, wc, rb, rc


def _scaled_residual_mp(design: Design, sa: mpf, sb: mpf, sc: mpf, alpha: mpf) -> mpf:
    """``(|q(alpha)|^2 - s_a^2) det(M)^2`` (same sign as the residual, no poles)."""
    wb, wc, rb, rc = _lin_system(design, sa, sb, sc, alpha)
    det = wb.real * wc.imag - wb.imag * wc.real
    xd = rb * wc.imag - rc * wb.imag
    yd = wb.real * rc - wc.real * rb
    return xd * xd + yd * yd - sa * sa * det * det


def _scaled_residual_np(design: Design, sa: float, sb: float, sc: float, alpha: np.ndarray) -> np.ndarray:
    cb, cc = _coefs_np(design, sa)
    e = np.exp(1j * alpha)
    wb, wc = cb.m * e + cb.d, cc.m * e + cc.d
    rb = (sb * sb - sa * sa - np.abs(wb) ** 2) / 2
    rc = (sc * sc - sa * sa - np.abs(wc) ** 2) / 2
    det = wb.real * wc.imag - wb.imag * wc.real
    xd = rb * wc.imag - rc * wb.imag
    yd = wb.real * rc - wc.real * rb
    return xd * xd + yd * yd - sa * sa * det * det


def _bracket_root(f: Callable[[mpf], mpf], a: mpf, b: mpf, fa: mpf, fb: mpf) -> mpf:
    """Illinois (modified regula falsi) with bisection safeguard, to full precision."""
    tol = mpf(10) ** (3 - mp.dps) * (1 + abs(a) + abs(b))
    side = 0
    for it in range(400):
        if it % 4 == 3:
            c = (a + b) / 2
        else:
            c = (a * fb - b * fa) / (fb - fa)
            if not (min(a, b) < c < max(a, b)):
                c = (a + b) / 2
        fc = f(c)
        if fc == 0:
            return c
        if fc * fb < 0:
            a, fa = b, fb
            b, fb = c, fc
            side = 0
        else:
            b, fb = c, fc
            if side == -1:
                fa /= 2
            side = -1
        if abs(b - a) < tol:
            break
    return b


def _singular_orientations(design: Design) -> list[mpf]:
    """Orientations where ``det M(alpha) = Im(conj(w_b) w_c)`` vanishes (closed form).

    ``det M = X0 + Im(U e^{i alpha})`` with ``X0 = Im(conj(m_b) m_c) + Im(conj(d_b) d_c)``
    and ``U = conj(d_b) m_c - m_b conj(d_c)``.
    """
    mb, mc = (design.b - design.a).to_mpc(), (design.c - design.a).to_mpc()
    db, dc = (design.A - design.B).to_mpc(), (design.A - design.C).to_mpc()
    x0 = (mpmath.conj(mb) * mc).imag + (mpmath.conj(db) * dc).imag
    u = mpmath.conj(db) * mc - mb * mpmath.conj(dc)
    if abs(u) == 0:
        if abs(x0) == 0:
            raise ValueError("degenerate design: the loop equations are never independent")
        return []
    r = -x0 / abs(u)
    if abs(r) > 1:
        return []
    phi = mpmath.arg(u)
    s = mpmath.asin(r)
    roots = [_wrap(s - phi), _wrap(mp.pi - s - phi)]
    if abs(_wrap(roots[0] - roots[1])) < mpf(10) ** (-mp.dps // 2):
        roots = roots[:1]
    return roots


def _make_posture(design: Design, sa: mpf, sb: mpf, sc: mpf, x: mpf, y: mpf, degenerate: bool) -> Posture:
    x, y = _wrap(x), _wrap(y)
    ta, tb, tc, ad = leg_angles(design, sa, x, y)
    ub, uc = leg_map(design, sa, x, y)
    res = max(abs(mpmath.sqrt(ub) - sb), abs(mpmath.sqrt(uc) - sc))
    return Posture(x, y, ta, tb, tc, ad, det_j(design, sa, x, y), res, degenerate)


def _polish(design: Design, sa: mpf, sb: mpf, sc: mpf, x: mpf, y: mpf) -> tuple[mpf, mpf]:
    """A few Newton steps on the loop equations, kept only if they reduce the residual."""
    fun = _leg_newton_fun(design, sa, sb * sb, sc * sc)

    def r(px: mpf, py: mpf) -> mpf:
        f1, f2, *_ = fun(px, py)
        return max(abs(f1), abs(f2))

    best = (x, y, r(x, y))
    for _ in range(6):
        f1, f2, a, b, c, d = fun(best[0], best[1])
        det = a * d - b * c
        if det == 0:
            break
        nx = best[0] - (d * f1 - b * f2) / det
        ny = best[1] - (a * f2 - c * f1) / det
        rn = r(nx, ny)
        if rn >= best[2]:
            break
        best = (nx, ny, rn)
    return best[0], best[1]


def solve_legs(design: Design, legs: Sequence[Any], *, n_alpha: int = 8192, dps: int = DEFAULT_DPS) -> list[Posture]:
    """All real postures for legs ``(s_a, s_b, s_c)``, from the loop equations directly.

    Parameters
    ----------
    design : Design
    legs : (s_a, s_b, s_c)
        Exact (int, Fraction, str) or mpf.
    n_alpha : int
        Number of orientation samples on ``[-pi, pi)``.
    dps : int
        Working precision of the refinement.

    Returns
    -------
    list of Posture
        Sorted by ``(alpha, theta)``.
    """
    with mp.workdps(dps):
        sa, sb, sc = (_to_mpf(v) for v in legs)
        if sa <= 0:
            raise ValueError("s_a must be positive")
        sing = _singular_orientations(design)
        cands: list[mpf] = []

        def f(al: mpf) -> mpf:
            return _scaled_residual_mp(design, sa, sb, sc, al)

        # ---- regular orientations: sign changes of the residual on the grid
        # the grid is offset by an irrational fraction of a step so that "nice"
        # orientations (0, +-pi/2, ...) are never sample points
        offset = 0.3819660112501051
        step = 2 * math.pi / n_alpha
        grid = -math.pi + step * (np.arange(n_alpha) + offset)
        vals = _scaled_residual_np(design, float(sa), float(sb), float(sc), grid)
        vmax = mpf(float(np.max(np.abs(vals))))
        mstep = 2 * mp.pi / n_alpha
        tiny = mpf(10) ** (-dps // 2) * vmax
        cells: list[int] = []
        for i in range(n_alpha):
            vk, vi, vj = vals[i - 1], vals[i], vals[(i + 1) % n_alpha]
            if vi * vj <= 0:
                cells.append(i)
            elif vk * vi > 0 and abs(vi) <= min(abs(vk), abs(vj)):
                cells.append(i)  # local minimum of |f|: a close pair of roots (or a double root) may hide here
        for i in cells:
            # every decision is re-taken in mpmath (float signs near a root on a sample
            # or near a double root are noise), on the samples i-1 .. i+2
            pts = [-mp.pi + mstep * (i + k + mpf(offset)) for k in (-1, 0, 1, 2)]  # f is 2 pi periodic
            fv = [f(t) for t in pts]
            found = False
            for k in range(3):
                if fv[k] == 0:
                    cands.append(pts[k])
                    found = True
                elif fv[k] * fv[k + 1] < 0:
                    cands.append(_bracket_root(f, pts[k], pts[k + 1], fv[k], fv[k + 1]))
                    found = True
            if found:
                continue
            a0, a1 = pts[0], pts[2]
            try:
                am = mpmath.findroot(lambda t: mpmath.diff(f, t), pts[1], tol=mpf(10) ** (-2 * dps // 3))
            except (ValueError, ZeroDivisionError):
                continue
            if not (a0 < am < a1):
                continue
            fm = f(am)
            if fm * fv[0] < 0:
                cands.append(_bracket_root(f, a0, am, fv[0], fm))
                cands.append(_bracket_root(f, am, a1, fm, fv[2]))
            elif abs(fm) < tiny:
                cands.append(am)  # double root: a singular posture
        postures: list[Posture] = []
        for al in cands:
            if any(abs(_wrap(al - s)) < mpf(10) ** (-dps // 3) for s in sing):
                continue  # handled by the degenerate branch below
            wb, wc, rb, rc = _lin_system(design, sa, sb, sc, al)
            det = wb.real * wc.imag - wb.imag * wc.real
            qx = (rb * wc.imag - rc * wb.imag) / det
            qy = (wb.real * rc - wc.real * rb) / det
            th = mpmath.atan2(qy, qx)
            th, al2 = _polish(design, sa, sb, sc, th, al)
            post = _make_posture(design, sa, sb, sc, th, al2, False)
            if post.residual < mpf(10) ** (-dps // 4) * (1 + sb + sc):
                postures.append(post)
        # ---- degenerate orientations: parallel lines, solve line-circle directly
        for al in sing:
            wb, wc, rb, rc = _lin_system(design, sa, sb, sc, al)
            w, r = (wb, rb) if abs(wb) >= abs(wc) else (wc, rc)
            w2, r2 = (wc, rc) if abs(wb) >= abs(wc) else (wb, rb)
            lam = (w2.real * w.real + w2.imag * w.imag) / abs(w) ** 2  # w2 = lam * w
            incons = abs(r2 - lam * r) / (abs(r) + abs(r2) + sa * sa)
            if incons > mpf(10) ** (-2 * dps // 3):
                continue  # parallel, distinct lines: no posture at this orientation
            nrm2 = abs(w) ** 2
            foot = mpc(w.real, w.imag) * (r / nrm2)
            disc = sa * sa - r * r / nrm2
            if disc < -mpf(10) ** (-2 * dps // 3) * sa * sa:
                continue
            tau = mpmath.sqrt(max(disc, mpf(0)) / nrm2)
            perp = mpc(-w.imag, w.real)
            for sgn in (1, -1):
                q = foot + sgn * tau * perp
                postures.append(_make_posture(design, sa, sb, sc, mpmath.atan2(q.imag, q.real), al, True))
        postures = _dedupe(postures, lambda p: (float(p.theta), float(p.alpha)), 1e-12)
        postures.sort(key=lambda p: (float(p.alpha), float(p.theta)))
        return postures


# --------------------------------------------------------------------------
# Continuation and matching
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class ContinuationResult:
    """Result of :func:`continue_posture`.

    Attributes
    ----------
    end : (mpf, mpf)
        Final pose (radians; polished at ``dps`` when the path was completed,
        else the last accepted pose).
    min_abs_det_j : float
        Minimum ``|det J|`` over the accepted steps.
    min_sigma : float
        Minimum scale-free ``|det J| / (|row1||row2|)``.
    det_sign_changed : bool
        Whether ``det J`` changed sign between accepted steps.
    lost : bool
        True when the continuation stopped at a fold (``det J`` too close to
        zero or step size underflow).
    lost_at : (float, float) or None
        Leg point ``(s_b, s_c)`` where it stopped.
    steps : int
        Number of accepted steps.
    """

    end: tuple[mpf, mpf]
    min_abs_det_j: float
    min_sigma: float
    det_sign_changed: bool
    lost: bool
    lost_at: tuple[float, float] | None
    steps: int


def _f_and_j_float(cb: _LegCoef, cc: _LegCoef, th: float, al: float) -> tuple[float, float, float, float, float, float]:
    eth, eal = cmath.exp(1j * th), cmath.exp(1j * al)
    ethal = eth / eal
    out = []
    for co in (cb, cc):
        r = co.R * ethal
        p = co.P * eth
        q = co.Q * eal
        out.append(((p + q + r).real + co.c0, (1j * (p + r)).real, (1j * (q - r)).real))
    (ub, bth, bal), (uc, cth, cal) = out
    return ub, uc, bth, bal, cth, cal


def continue_posture(
    design: Design,
    sa: Any,
    legs_path: Sequence[Sequence[Any]],
    start: Any,
    *,
    h_max: float | None = None,
    h_min: float | None = None,
    sigma_min: float = 1e-7,
    max_pose_step: float = 0.02,
    dps: int = DEFAULT_DPS,
) -> ContinuationResult:
    """Track one posture along a polyline of leg points at fixed ``s_a``.

    Predictor-corrector in float64: the predictor is one Newton step from the
    current pose towards the next leg point, the corrector at most six Newton
    steps; a step is accepted when the corrector converges, the pose moves
    by less than ``max_pose_step`` and the correction is small compared with
    the predicted move.  Otherwise the leg step is halved.  The tracking is
    *lost* (a fold was reached) when ``|detJ| / (|row1||row2|) < sigma_min``
    or the step underflows ``h_min``.

    Parameters
    ----------
    design : Design
    sa : real
    legs_path : sequence of (s_b, s_c)
        Polyline in leg space; ``start`` must be a posture at its first point.
    start : (theta, alpha) or Posture
        Starting pose (radians).
    h_max, h_min : float, optional
        Largest / smallest step in leg space (defaults: path length / 100 and
        ``1e-13`` times the leg scale).
    sigma_min : float
        Singularity threshold for "lost".
    max_pose_step : float
        Largest accepted pose move per step (radians).
    dps : int
        Precision of the final polish.

    Returns
    -------
    ContinuationResult
    """
    pts = [(float(_to_mpf(p[0])), float(_to_mpf(p[1]))) for p in legs_path]
    if len(pts) < 2:
        raise ValueError("legs_path needs at least two points")
    th, al = (float(start.theta), float(start.alpha)) if hasattr(start, "theta") else (float(start[0]), float(start[1]))
    cb, cc = _coefs_np(design, sa)
    seglen = [math.dist(pts[i], pts[i + 1]) for i in range(len(pts) - 1)]
    total = sum(seglen)
    scale = max(abs(v) for p in pts for v in p)
    if h_max is None:
        h_max = total / 100 if total > 0 else 1.0
    if h_min is None:
        h_min = 1e-13 * max(scale, 1.0)
    h = h_max / 8
    ub, uc, bth, bal, cth, cal = _f_and_j_float(cb, cc, th, al)
    d0 = bth * cal - bal * cth
    sign0 = math.copysign(1.0, d0)
    min_det = abs(d0)
    min_sig = abs(d0) / (math.hypot(bth, bal) * math.hypot(cth, cal))
    changed = False
    steps = 0
    lost_at: tuple[float, float] | None = None
    for i, ell in enumerate(seglen):
        if ell == 0:
            continue
        p0, p1 = pts[i], pts[i + 1]
        t = 0.0
        cur = p0
        while t < ell and lost_at is None:
            tn = min(t + h, ell)
            tgt = (p0[0] + (p1[0] - p0[0]) * tn / ell, p0[1] + (p1[1] - p0[1]) * tn / ell)
            vb, vc = tgt[0] ** 2, tgt[1] ** 2
            ok = False
            ub, uc, bth, bal, cth, cal = _f_and_j_float(cb, cc, th, al)
            det = bth * cal - bal * cth
            if det != 0:
                fb, fc = ub - vb, uc - vc
                dx = -(cal * fb - bal * fc) / det
                dy = -(bth * fc - cth * fb) / det
                pred = math.hypot(dx, dy)
                if pred <= max_pose_step:
                    x, y = th + dx, al + dy
                    corr = 0.0
                    for _ in range(6):
                        ub2, uc2, b1, b2, c1, c2 = _f_and_j_float(cb, cc, x, y)
                        d2 = b1 * c2 - b2 * c1
                        if d2 == 0:
                            break
                        fb, fc = ub2 - vb, uc2 - vc
                        ex = (c2 * fb - b2 * fc) / d2
                        ey = (b1 * fc - c1 * fb) / d2
                        x, y = x - ex, y - ey
                        corr += math.hypot(ex, ey)
                        # converged: tiny step, or residual at the rounding level of F
                        if math.hypot(ex, ey) < 1e-13 or max(abs(fb), abs(fc)) < 64 * _EPS * max(ub2, uc2):
                            ok = corr <= 0.25 * pred + 1e-10
                            break
            if ok:
                th, al, t, cur = x, y, tn, tgt
                steps += 1
                ub, uc, bth, bal, cth, cal = _f_and_j_float(cb, cc, th, al)
                d = bth * cal - bal * cth
                sig = abs(d) / (math.hypot(bth, bal) * math.hypot(cth, cal))
                min_det = min(min_det, abs(d))
                min_sig = min(min_sig, sig)
                if math.copysign(1.0, d) != sign0:
                    changed = True
                if sig < sigma_min:
                    lost_at = cur
                h = min(h * 1.5, h_max)
            else:
                h /= 2
                if h < h_min:
                    lost_at = cur
        if lost_at is not None:
            break
    lost = lost_at is not None
    with mp.workdps(dps):
        x, y = mpf(th), mpf(al)
        if not lost:
            sb, sc = _to_mpf(legs_path[-1][0]), _to_mpf(legs_path[-1][1])
            x, y = _polish(design, sa, sb, sc, x, y)
        end = (_wrap(x), _wrap(y))
    return ContinuationResult(end, min_det, min_sig, changed, lost, lost_at, steps)


def match_posture(postures: Sequence[Any], pose: Any) -> int:
    """Index of the posture nearest (on the torus) to ``pose``.

    ``postures`` are :class:`Posture` objects or ``(theta, alpha)`` pairs;
    ``pose`` likewise (radians).
    """

    def key(p: Any) -> tuple[float, float]:
        return (float(p.theta), float(p.alpha)) if hasattr(p, "theta") else (float(p[0]), float(p[1]))

    if not postures:
        raise ValueError("no postures to match")
    target = key(pose)
    dists = [torus_distance(key(p), target) for p in postures]
    return int(np.argmin(dists))
