"""Deprecated: ``rpr3.exact`` was split into :mod:`rpr3.algebra`, :mod:`rpr3.certify` and :mod:`rpr3.singular`.

Its modules still import, for one release, and warn (see :mod:`rpr3._moved`).
"""
