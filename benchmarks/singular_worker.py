"""Singular ``std`` for ``benchmarks/bench.py``, run by a Python with ``passagemath-singular``.

A separate process, so that the package's own environment need not hold
Sage.  The ring is over the Gaussian rationals themselves: Q(i) as a number
field, which Singular holds as ``ring (0,I),(vars),lp; minpoly = I^2+1``, so
that the timing is of the same computation as the package's (not of a basis
in nine variables with ``I**2 + 1`` adjoined).  It reads JSON lines on stdin
and answers one JSON line each:

- ``{"op": "load", "name": ..., "gens": [[[exponents, [re, im]], ...], ...]}``:
  polynomials in the eight variables over Q(i), coefficients as rational strings;
- ``{"op": "time", "name": ..., "inner": k}``: seconds per ``std`` over ``k`` runs;
- ``{"op": "basis", "name": ...}``: the reduced basis in the same form;
- ``{"op": "version"}``.
"""
from __future__ import annotations

import json
import sys
import time

from sage.all__sagemath_singular import QQ, PolynomialRing
from sage.libs.singular.function import singular_function
from sage.libs.singular.option import opt
from sage.rings.number_field.number_field import NumberField

NAMES = ("cis_a", "cis_b", "cis_c", "cis_alpha", "cisbar_a", "cisbar_b", "cisbar_c", "cisbar_alpha")
_X = PolynomialRing(QQ, "x").gen()
FIELD = NumberField(_X**2 + 1, "I")              # Q(i)
UNIT = FIELD.gen()                               # i
RING = PolynomialRing(FIELD, NAMES, order="lex")  # Singular: ring (0,I),(...),lp; minpoly = I^2+1
STD = singular_function("std")
opt["redSB"] = True     # a reduced basis: minimal, with reduced tails
opt["redTail"] = True


def main() -> None:
    ideals = {}
    for line in sys.stdin:
        msg = json.loads(line)
        op = msg["op"]
        if op == "load":
            gens = [RING({tuple(e): QQ(re) + QQ(im) * UNIT for e, (re, im) in g}) for g in msg["gens"]]
            ideals[msg["name"]] = RING.ideal(gens)
            out: object = "ok"
        elif op == "time":
            ideal, inner = ideals[msg["name"]], msg["inner"]
            start = time.perf_counter()
            for _ in range(inner):
                STD(ideal)
            out = (time.perf_counter() - start) / inner
        elif op == "basis":
            basis = STD(ideals[msg["name"]])
            out = [[[list(e), [str(c.list()[0]), str(c.list()[1])]] for e, c in p.dict().items()] for p in basis]
        elif op == "version":
            import sage.version

            out = f"passagemath {sage.version.version}, over the number field Q(i)"
        else:
            raise ValueError(op)
        print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
