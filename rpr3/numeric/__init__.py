"""Floating-point work on many leg triples at once (a compiled kernel), with exact re-solves where it is unsure."""
