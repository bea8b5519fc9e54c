"""Counting points of a zero-dimensional position ideal through its quotient algebra.

This is the exact count used when ``cisbar_alpha`` does not separate the
solutions, so that roots of the eliminant and postures are not in
one-to-one correspondence.  ``A = Q(i)[x]/I`` has the standard monomials of
the reduced basis as a basis; multiplication by a polynomial ``h`` is a
matrix ``M_h`` whose eigenvalues are the values of ``h`` at the points of
``V(I)`` (Stickelberger).  Two classical facts finish the job:

* the trace form ``(g, h) -> tr(M_{g h})`` has rank ``|V(I)|``, the number
  of distinct complex solutions;
* a linear form ``l`` with ``l(sigma(p)) = conj(l(p))`` -- for instance
  ``cis_k + cisbar_k`` or ``i (cis_k - cisbar_k)``, where ``sigma`` swaps each
  variable with the conjugate of its barred partner -- has a characteristic
  polynomial with rational coefficients.  If ``l`` takes ``|V(I)|`` distinct
  values, a real value can only come from a point fixed by ``sigma``, a real
  posture, so the distinct real roots of that polynomial count the real
  postures (Sturm).
"""

from __future__ import annotations

from functools import reduce
from typing import Any

import sympy
from sympy import QQ, QQ_I, Poly
from sympy.polys.matrices import DomainMatrix

from ..core.ideal import VARIABLES
from ..errors import InputError, InvariantError
from .circle import sturm_count

__all__ = ["standard_monomials", "multiplication_matrices", "point_count", "real_point_count"]

#: Weights ``(lambda_k, mu_k)`` of ``l = sum lambda_k (cis_k + cisbar_k) + mu_k i (cis_k - cisbar_k)``
#: tried in turn until one separates the points (a generic one does).
_REAL_FORMS: tuple[tuple[int, ...], ...] = (
    (0, 0, 0, 1, 0, 0, 0, 0),
    (1, 0, 0, 0, 0, 0, 0, 0),
    (1, 2, 3, 5, 0, 0, 0, 0),
    (0, 0, 0, 0, 1, 2, 3, 5),
    (1, -2, 3, 1, 2, 1, -1, 3),
    (3, 1, -2, 7, -1, 4, 2, 1),
)


def standard_monomials(basis: sympy.GroebnerBasis) -> list[tuple[int, ...]]:
    """Exponent vectors not divisible by any leading monomial (``basis`` zero-dimensional).

    Examples
    --------
    >>> x, y = sympy.symbols("x y")
    >>> standard_monomials(sympy.groebner([x**2 - y, y**2 - 1], x, y, order="lex"))
    [(0, 0), (0, 1), (1, 0), (1, 1)]
    """
    if not basis.is_zero_dimensional:
        raise InputError("the ideal is not zero-dimensional")
    leads = [p.LM(order=basis.order).exponents for p in basis.polys]
    n = len(basis.gens)

    def standard(m: tuple[int, ...]) -> bool:
        return not any(all(a >= b for a, b in zip(m, lead)) for lead in leads)

    found, frontier = {(0,) * n}, [(0,) * n]
    while frontier:
        m = frontier.pop()
        for k in range(n):
            nxt = m[:k] + (m[k] + 1,) + m[k + 1 :]
            if nxt not in found and standard(nxt):
                found.add(nxt)
                frontier.append(nxt)
    return sorted(found)


def multiplication_matrices(basis: sympy.GroebnerBasis) -> tuple[list[tuple[int, ...]], list[DomainMatrix]]:
    """The standard monomials and ``M_x`` for every generator ``x`` (columns: images).

    Examples
    --------
    >>> x, y = sympy.symbols("x y")
    >>> mons, (Mx, My) = multiplication_matrices(sympy.groebner([x**2 - 2, y - x], x, y, order="lex"))
    >>> mons, Mx.to_Matrix()
    ([(0, 0), (0, 1)], Matrix([
    [0, 2],
    [1, 0]]))
    """
    mons = standard_monomials(basis)
    index = {m: j for j, m in enumerate(mons)}
    gens, dom = basis.gens, basis.domain
    mats = []
    for x in gens:
        cols = []
        for m in mons:
            image = Poly(x * Poly.from_dict({m: 1}, *gens).as_expr(), *gens, domain=dom)
            rem = Poly(basis.reduce(image.as_expr())[1], *gens, domain=dom)
            col = [dom.zero] * len(mons)
            for mono, c in rem.terms():
                col[index[mono]] = dom.convert(c)
            cols.append(col)
        mats.append(DomainMatrix([list(r) for r in zip(*cols)], (len(mons), len(mons)), dom))
    return mons, mats


def _monomial_matrix(mats: list[DomainMatrix], m: tuple[int, ...], size: int, dom: Any) -> DomainMatrix:
    factors = [mats[k] ** e for k, e in enumerate(m) if e]
    return reduce(lambda a, b: a * b, factors, DomainMatrix.eye(size, dom))


def _trace_rank(mons: list[tuple[int, ...]], mats: list[DomainMatrix], dom: Any) -> int:
    size = len(mons)
    mono_mats = [_monomial_matrix(mats, m, size, dom) for m in mons]
    trace = [[sum((a * b).diagonal(), dom.zero) for b in mono_mats] for a in mono_mats]
    return DomainMatrix(trace, (size, size), dom).rank()


def point_count(basis: sympy.GroebnerBasis) -> int:
    """``|V(I)|``, distinct complex solutions: the rank of the trace form.

    Examples
    --------
    >>> x = sympy.Symbol("x")
    >>> point_count(sympy.groebner([x**3 - x**2], x, order="lex"))
    2
    """
    mons, mats = multiplication_matrices(basis)
    return _trace_rank(mons, mats, basis.domain)


def real_point_count(basis: sympy.GroebnerBasis) -> int | None:
    """Number of real postures of a zero-dimensional position ideal, or ``None``.

    ``basis`` must be in :data:`rpr3.core.ideal.VARIABLES`.  ``None`` means that
    none of the real linear forms tried separated the points (never seen:
    a generic form does).

    Examples
    --------
    >>> from rpr3.core.ideal import position_ideal
    >>> from rpr3.algebra.groebner import reduced_basis
    >>> real_point_count(reduced_basis(position_ideal([2, "7/2", "5/2"])))
    2
    """
    if tuple(basis.gens) != VARIABLES:
        raise InputError("expected a basis in rpr3.core.ideal.VARIABLES")
    mons, mats = multiplication_matrices(basis)
    dom, size = basis.domain, len(mons)
    points = _trace_rank(mons, mats, dom)
    cis, cisbar = mats[:4], mats[4:]
    i = QQ_I.from_sympy(sympy.I)
    for weights in _REAL_FORMS:
        form = DomainMatrix.zeros((size, size), dom)
        for k in range(4):
            if weights[k]:
                form += (cis[k] + cisbar[k]) * dom.convert(weights[k])
            if weights[4 + k]:
                form += (cis[k] - cisbar[k]) * (i * dom.convert(weights[4 + k]))
        coeffs = form.charpoly()
        real = []
        for c in coeffs:
            re, im = QQ_I.to_sympy(c).as_real_imag()
            if im != 0:  # impossible for a real form; never round it away
                raise InvariantError("the characteristic polynomial of a real form is not real")
            real.append(re)
        chi = Poly(real, sympy.Symbol("T"), domain=QQ)
        if chi.sqf_part().degree() == points:
            return sturm_count(chi)
    return None
