"""Exact and certified computation: Groebner bases, the self-inversive eliminant, certified roots, counts, the certified solve."""
