"""The version of rpr3, in one place (read by pyproject.toml and ``rpr3 --version``)."""

__version__ = "0.2.0"
