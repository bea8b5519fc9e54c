"""Print the built book to one PDF, offline, with the Chromium the browser test uses.

Every page of ``_build/html`` listed in ``_toc.yml`` is opened in headless
Chromium (served from 127.0.0.1; requests that would leave the machine are
aborted), MathJax is let finish, and the page is printed with the book's
print style (``book/_static/rpr3-book.css``: no navigation, the text across
the sheet); the pages are joined in the order of the table of contents, each
chapter a bookmark, into ``_build/html/rpr3-gauss-book.pdf``, where the intro
links to it. ``make book`` and ``make test`` run it after the HTML build
(``python book/_ext/pdf.py``).

Examples
--------
>>> toc_pages(Path(__file__).resolve().parents[2] / "_toc.yml")[:2]
['book/intro', 'book/inversion']
"""

from __future__ import annotations

import argparse
import functools
import http.server
import io
import sys
import threading
from collections.abc import Sequence
from pathlib import Path
from urllib.parse import urlsplit

__all__ = ["CHROMIUM", "PDF_NAME", "toc_pages", "print_book", "main"]

ROOT = Path(__file__).resolve().parents[2]
CHROMIUM = Path("/usr/bin/chromium")
#: The file the intro links to, at the top of the built HTML.
PDF_NAME = "rpr3-gauss-book.pdf"
_ARGS = ["--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking", "--disable-sync"]
_WAIT_MATHJAX = """
async () => {
  if (!window.MathJax || !window.MathJax.startup) return 'no-mathjax';
  await window.MathJax.startup.promise;
  return 'ok';
}
"""


def toc_pages(toc: Path) -> list[str]:
    """The pages of the book in reading order: the root, then the chapters of ``_toc.yml``."""
    import yaml

    data = yaml.safe_load(toc.read_text(encoding="utf-8"))
    pages = [data["root"]]

    def walk(entries: Sequence[dict]) -> None:
        for entry in entries:
            if "file" in entry:
                pages.append(entry["file"])
            for key in ("sections", "chapters"):
                walk(entry.get(key, []))
            for part in entry.get("parts", []):
                walk(part.get("chapters", []))

    walk(data.get("chapters", []))
    for part in data.get("parts", []):
        walk(part.get("chapters", []))
    return pages


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format: str, *args: object) -> None:
        pass


def print_book(html: Path, toc: Path, out: Path) -> tuple[int, list[str]]:
    """Print the pages of ``toc`` from ``html`` into ``out``; return (page count, chapter titles)."""
    from playwright.sync_api import sync_playwright
    from pypdf import PdfReader, PdfWriter

    handler = functools.partial(_Quiet, directory=str(html))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{httpd.server_address[1]}"
    writer = PdfWriter()
    titles = []
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True, args=_ARGS)
            context = browser.new_context(viewport={"width": 1280, "height": 900})
            context.route(
                "**/*",
                lambda r: r.continue_() if urlsplit(r.request.url).hostname in ("127.0.0.1", None) else r.abort(),
            )
            page = context.new_page()
            page.set_default_timeout(120_000)
            for name in toc_pages(toc):
                page.goto(f"{base}/{name}.html", wait_until="load")
                page.evaluate(_WAIT_MATHJAX)
                page.evaluate("() => Promise.all(Array.from(document.images, i => i.decode().catch(() => null)))")
                title = page.evaluate("() => (document.querySelector('main h1') || {}).textContent || document.title")
                title = title.replace("#", "").strip()
                page.emulate_media(media="print")
                data = page.pdf(
                    format="A4",
                    print_background=True,
                    margin={"top": "16mm", "bottom": "16mm", "left": "14mm", "right": "14mm"},
                    display_header_footer=True,
                    header_template="<span></span>",
                    footer_template=(
                        '<div style="font-size:8px;width:100%;text-align:center;color:#555">'
                        f"{title} &middot; <span class='pageNumber'></span></div>"
                    ),
                )
                page.emulate_media(media="screen")
                start = len(writer.pages)
                writer.append(PdfReader(io.BytesIO(data)))
                writer.add_outline_item(title=title, page_number=start)
                titles.append(title)
            browser.close()
    finally:
        httpd.shutdown()
        httpd.server_close()
    writer.add_metadata(
        {"/Title": "The 3-RPR forward position problem in the Gauss plane", "/Author": "rpr3-gauss authors"}
    )
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".part")
    with tmp.open("wb") as f:
        writer.write(f)
    tmp.replace(out)
    return len(writer.pages), titles


def main(argv: Sequence[str] | None = None) -> int:
    """Command line: ``python book/_ext/pdf.py [--html DIR] [--out FILE]``."""
    parser = argparse.ArgumentParser(prog="python book/_ext/pdf.py", description=__doc__.splitlines()[0])
    parser.add_argument("--html", type=Path, default=ROOT / "_build" / "html", help="the built book")
    parser.add_argument("--toc", type=Path, default=ROOT / "_toc.yml")
    parser.add_argument("--out", type=Path, default=None, help=f"default: HTML/{PDF_NAME}")
    args = parser.parse_args(argv)
    if not (args.html / "index.html").is_file():
        print(f"error: no built book in {args.html} (run the HTML build first)", file=sys.stderr)
        return 2
    if not CHROMIUM.exists():
        print(f"error: {CHROMIUM} not found (apt-get install chromium)", file=sys.stderr)
        return 2
    out = args.out or args.html / PDF_NAME
    pages, titles = print_book(args.html, args.toc, out)
    print(f"wrote {out}: {pages} pages, {len(titles)} chapters", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
