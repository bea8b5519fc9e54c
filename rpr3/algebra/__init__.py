"""Exact algebra over Q(i): Gaussian polynomials, the closed-form eliminant, Groebner bases, inversion."""
