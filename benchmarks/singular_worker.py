"""Singular ``std`` for ``benchmarks/bench.py``, run by a Python with ``passagemath-singular``.

A separate process, so that the package's own environment need not hold
Sage.  It reads JSON lines on stdin and answers one JSON line each:

- ``{"op": "load", "name": ..., "gens": [[[exponents, coefficient], ...], ...]}``:
  integer polynomials in the eight variables and ``I`` (``ring (0),(..., I),lp``);
- ``{"op": "time", "name": ..., "inner": k}``: seconds per ``std`` over ``k`` runs;
- ``{"op": "basis", "name": ...}``: the reduced basis in the same dict form;
- ``{"op": "version"}``.
"""
from __future__ import annotations

import json
import sys
import time

from sage.all__sagemath_singular import QQ, PolynomialRing
from sage.libs.singular.function import singular_function
from sage.libs.singular.option import opt

NAMES = ("cis_a", "cis_b", "cis_c", "cis_alpha", "cisbar_a", "cisbar_b", "cisbar_c", "cisbar_alpha", "I")
RING = PolynomialRing(QQ, NAMES, order="lex")   # Singular's lp
STD = singular_function("std")
opt["redSB"] = True     # a reduced basis: minimal, with reduced tails
opt["redTail"] = True


def main() -> None:
    ideals = {}
    for line in sys.stdin:
        msg = json.loads(line)
        op = msg["op"]
        if op == "load":
            gens = [RING({tuple(e): QQ(c) for e, c in g}) for g in msg["gens"]]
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
            out = [[[list(e), [int(c.numerator()), int(c.denominator())]] for e, c in p.dict().items()]
                   for p in basis]
        elif op == "version":
            import sage.version

            out = f"passagemath {sage.version.version}"
        else:
            raise ValueError(op)
        print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
