"""Where the built book is, and its pages (shared by the tests that read it)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
NO_BUILD = "no built book in _build/html: run `make book` first"


def _pages() -> list[str]:
    """Built pages, relative to _build/html (theme templates excluded)."""
    if not HTML.is_dir():
        return []
    return sorted(
        p.relative_to(HTML).as_posix()
        for p in HTML.rglob("*.html")
        if not p.relative_to(HTML).parts[0].startswith("_")
    )


#: Built pages, relative to _build/html (empty without a build).
PAGES = _pages()
