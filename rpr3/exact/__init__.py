"""Exact and certified computation.

Groebner bases, the self-inversive eliminant, certified roots, exact counts and the certified solve.
"""
