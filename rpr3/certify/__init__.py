"""Certified answers: real roots isolated exactly, roots on the unit circle proven, counts, the solve."""
