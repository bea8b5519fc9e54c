"""Singularities: the singular curve, cusps, and postures carried along loops of legs."""
