"""Static checks of the built book: its HTML loads nothing external, cross-references and tables are whole, the PDF.

No browser: these read the files in ``_build/html`` (``make book`` first; the
test fails, not skips, without the build): no tag or stylesheet loads from
another host, cross-references print their numbers, the index of results
shows titles, every table has a caption, and the PDF of the book has every
chapter in order, in embedded fonts, with no character lost.
"""

from __future__ import annotations

import html
import re
import sys

import pytest
from built_book import HTML, NO_BUILD, PAGES, ROOT

pytestmark = pytest.mark.browser


_LOADING_TAG = re.compile(
    r"<(?:script|link|img|iframe|source|video|audio|embed|object|track|input)\b[^>]*>", re.I
)
_EXTERNAL_ATTR = re.compile(r"""\b(?:src|href|data|srcset|poster)\s*=\s*["']?\s*(?:https?:)?//""", re.I)
_INLINE_SCRIPT = re.compile(r"<script\b[^>]*>(.*?)</script>", re.I | re.S)
_CSS_EXTERNAL = re.compile(r"""(?:@import\s+(?:url\()?|url\()\s*["']?\s*(?:https?:)?//""", re.I)


def test_built_files_reference_nothing_external():
    """Static scan of _build/html, for what a page might load only later.

    Catches references a page load does not trigger (lazy scripts, print
    styles, thebe-like loaders): in HTML, any tag that loads a resource from
    ``http(s)://`` or ``//``, and any URL inside an inline ``<script>``; in CSS,
    ``@import`` or ``url()`` of such a URL. Plain ``<a href>`` links are not
    loads and are allowed. JavaScript files are not scanned: the bundled
    MathJax holds many URL strings (XML namespaces, a CDN fallback it is
    configured not to use); the browser test covers what they actually load.
    """
    if not (HTML / "index.html").is_file():
        pytest.fail(NO_BUILD)
    problems = []
    for path in sorted(HTML.rglob("*.html")):
        text = path.read_text(encoding="utf-8", errors="replace")
        rel = path.relative_to(HTML).as_posix()
        for tag in _LOADING_TAG.findall(text):
            if _EXTERNAL_ATTR.search(tag):
                problems.append(f"{rel}: {tag[:160]}")
        for body in _INLINE_SCRIPT.findall(text):
            for url in re.findall(r"https?://[^\s\"'<>]+", body):
                problems.append(f"{rel}: inline script mentions {url}")
    for path in sorted(HTML.rglob("*.css")):
        text = path.read_text(encoding="utf-8", errors="replace")
        for m in _CSS_EXTERNAL.finditer(text):
            problems.append(f"{path.relative_to(HTML).as_posix()}: {text[m.start():m.start() + 120]}")
    assert not problems, "external references in the built book:\n  " + "\n  ".join(problems)


_BOOK_PAGES = [p for p in PAGES if p.startswith("book/")]
# a word of its own: "SweepTable" (an API name) is not "Table" with its number missing
_KINDS = r"\b(?:Theorem|Proposition|Corollary|Definition|Lemma|Remark|Fig\.|Figure|Table|Equation|Eq\.)"
_LINK = re.compile(r'<a class="reference internal"[^>]*>(.*?)</a>', re.S)
_TAG = re.compile(r"<[^>]+>")


def _text(fragment: str) -> str:
    return html.unescape(_TAG.sub("", fragment)).strip()


@pytest.mark.parametrize("page_path", _BOOK_PAGES or [pytest.param(None, id="no-built-book")])
def test_cross_references_print_their_numbers(page_path):
    """No link reads "Theorem " (or Proposition, Fig., Table, ...) without the number or name after it."""
    if page_path is None:
        pytest.fail(NO_BUILD)
    text = (HTML / page_path).read_text(encoding="utf-8")
    bad = []
    for m in _LINK.finditer(text):
        label = _text(m.group(1))
        if re.fullmatch(_KINDS, label) or re.search(_KINDS + r"\s*$", label) or re.search(_KINDS + r"\s+(?![A-Z]?\d)", label):
            bad.append(label or m.group(0)[:80])
    assert not bad, f"{page_path}: cross-references without a number: {bad}"


def test_proof_index_shows_titles_not_labels():
    path = HTML / "prf-prf.html"
    if not path.is_file():
        pytest.fail(NO_BUILD)
    text = path.read_text(encoding="utf-8")
    main = text[text.index("<main"):text.index("</main>")]
    visible = _text(main)
    labels = sorted(set(re.findall(r'href="[^"#]*#((?:thm|prop|cor|def|lem)-[a-z0-9-]+)"', main)))
    assert labels, "the index links to no result"
    raw = [label for label in labels if re.search(rf"(?<![\w-]){re.escape(label)}(?![\w-])", visible)]
    assert not raw, f"raw labels shown in the index: {raw}"
    assert "Theorem" in visible and "no. 1 of the paper: inversion in a circle" in visible


@pytest.mark.parametrize("page_path", _BOOK_PAGES or [pytest.param(None, id="no-built-book")])
def test_tables_have_captions(page_path):
    if page_path is None:
        pytest.fail(NO_BUILD)
    text = (HTML / page_path).read_text(encoding="utf-8")
    bare = [_text(t)[:60] for t in re.findall(r"<table\b.*?</table>", text, re.S) if "<caption" not in t]
    assert not bare, f"{page_path}: {len(bare)} tables without a caption, e.g. {bare[:3]}"


PDF = HTML / "rpr3-gauss-book.pdf"


def test_pdf_of_the_whole_book():
    """The PDF holds every chapter in the order of the table of contents, in embedded fonts, with no lost character."""
    if not PDF.is_file():
        pytest.fail(f"{PDF} missing: `make book` prints it (book/_ext/pdf.py)")
    from pypdf import PdfReader

    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    try:
        from pdf import toc_pages
    finally:
        sys.path.pop(0)
    reader = PdfReader(PDF)
    pages = toc_pages(ROOT / "_toc.yml")
    titles = []
    for name in pages:
        head = re.search(r"<h1[^>]*>(.*?)</h1>", (HTML / f"{name}.html").read_text(encoding="utf-8"), re.S)
        titles.append(_text(head.group(1)).replace("#", "").strip())
    assert [o.title for o in reader.outline] == titles
    # a chapter starts on a new sheet: at least one page each, and the long API reference many
    assert len(reader.pages) >= len(pages) + 20
    problems = []
    for k, sheet in enumerate(reader.pages, start=1):
        text = sheet.extract_text() or ""
        if "\ufffd" in text:
            problems.append(f"page {k}: a character with no Unicode mapping")
        fonts = (sheet.get("/Resources") or {}).get("/Font") or {}
        for ref in fonts.values():
            font = ref.get_object()
            if font.get("/Subtype") == "/Type3":
                continue  # glyphs drawn by procedures inside the file
            descendants = font.get("/DescendantFonts")
            desc = (descendants[0].get_object() if descendants else font).get("/FontDescriptor")
            desc = desc.get_object() if desc is not None else None
            if desc is None or not any(key in desc for key in ("/FontFile", "/FontFile2", "/FontFile3")):
                problems.append(f"page {k}: font {font.get('/BaseFont')} not embedded")
    first = reader.pages[0].extract_text()
    assert "Gauss" in first and "rpr3" in first
    assert not problems, "\n".join(sorted(set(problems))[:20])
