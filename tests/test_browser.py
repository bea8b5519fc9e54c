"""Open every page of the built book in headless Chromium and check it.

The book must work with no network at all. Every page in ``_build/html``
(served on 127.0.0.1 by a thread in this process) is loaded once, in one
browser context, measured at 1280 px and then at 390 px (a phone), and the
tests read the measurements:

* no request goes to a host other than 127.0.0.1 / localhost (``data:`` and
  ``blob:`` are fine); such requests are also aborted, so none leaves;
* no local request fails (HTTP status >= 400 or a network error);
* no uncaught JavaScript error happens;
* MathJax has typeset every formula: each ``.math`` element holds an
  ``mjx-container``, shows no raw ``\\(``/``\\[``/``$$`` and no ``mjx-merror``;
* every ``<img>`` has loaded with a non-zero natural size, every ``<object>``
  has a non-empty box, and every ``<svg>`` inside a figure or cell output has
  a non-empty box; no character of the text lacks a glyph in its font;
* at 1280 px nothing in a page's main column scrolls sideways; at 390 px the
  page does not, every figure spans the column (a figure's phone variant
  replaces it there), and a table, equation or code block that scrolls in its
  box shows a hint, while stacked tables (the concordance) do not scroll;
* the smallest label of every figure is at least 9 px high at 1280 px and 7 px
  at 390 px, measured on the rendered glyph boxes (``_build/figure-labels.json``
  has every figure's smallest label at both widths);
* every figure has alt text that describes it.

The static checks of the HTML and the PDF are in ``test_built_book.py``. The
explorer is driven through ``window.rpr3Explorer.solve`` and its inputs and
compared with ``rpr3.certify.postures.solve`` (``_build/explorer-comparison.json``).
Screenshots of every page at both widths go to ``_build/screenshots/``
(``NAME-1280.png``, ``NAME-390.png``): the first screen of each, or the whole
page (up to 20,000 px) with ``RPR3_SCREENSHOTS=full`` (a third of the
survey's time, for pictures no test reads).

Needs ``make book`` first (the test fails, not skips, without the build) and
Debian's ``chromium`` at /usr/bin/chromium (missing: fail when ``CI`` is set,
skip otherwise).
"""

from __future__ import annotations

import functools
import http.server
import json
import os
import re
import threading
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from built_book import HTML, NO_BUILD, PAGES, ROOT

pytestmark = pytest.mark.browser

SHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    # Every request but this machine's goes to a proxy that is not there, so it fails at once in
    # the browser (the survey still records it), instead of each request going through a Python
    # route: that doubled the survey's page loads. Chromium never proxies loopback addresses.
    "--proxy-server=http://127.0.0.1:9",
]
LOCAL_HOSTS = {"127.0.0.1", "localhost"}
HARMLESS_SCHEMES = {"data", "blob", "about"}
SCREENSHOT_FIRST = "book/intro.html"
WIDE, PHONE = 1280, 390
# Limits for waits on concrete events (page load, MathJax's startup promise,
# each image's load/error event). Generous: the test shares two cores with
# other jobs, and a limit only matters when something is really stuck.
TIMEOUT_MS = 90_000
EVENT_LIMIT_MS = 60_000


#: Whole pages are shot only when asked: the shots are for a reader of the build, not for a test.
FULL_SHOTS = os.environ.get("RPR3_SCREENSHOTS") == "full"
#: Pages taller than this (the API reference) are shot one screen high even then: a full
#: shot of them takes longer than the rest of the survey.
FULL_SHOT_MAX_PX = 20_000


def _shot(page, page_path: str, width: int) -> None:
    SHOTS.mkdir(parents=True, exist_ok=True)
    name = page_path.replace("/", "_").removesuffix(".html") + f"-{width}.png"
    full = FULL_SHOTS and page.evaluate("() => document.documentElement.scrollHeight") <= FULL_SHOT_MAX_PX
    page.screenshot(path=str(SHOTS / name), full_page=full, timeout=TIMEOUT_MS)


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args):
        pass


@pytest.fixture(scope="module")
def server():
    if not (HTML / "index.html").is_file():
        pytest.fail(NO_BUILD)
    handler = functools.partial(_QuietHandler, directory=str(HTML))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()
        thread.join(timeout=5)


@pytest.fixture(scope="module")
def browser():
    reason = None
    if not CHROMIUM.exists():
        reason = f"{CHROMIUM} not found (apt-get install chromium; .ci/run does it)"
    else:
        try:
            import playwright.sync_api  # noqa: F401
        except ImportError as exc:  # pragma: no cover - in requirements.txt
            reason = f"playwright not importable: {exc}"
    if reason:
        if os.environ.get("CI"):
            pytest.fail(f"browser test cannot run in CI: {reason}")
        pytest.skip(f"!!! BROWSER TEST SKIPPED: {reason} !!!")

    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(
            executable_path=str(CHROMIUM), headless=True, args=CHROMIUM_ARGS
        )
        try:
            yield b
        finally:
            b.close()


def _is_local(url: str) -> bool:
    parts = urlsplit(url)
    if parts.scheme in HARMLESS_SCHEMES:
        return True
    return parts.scheme in {"http", "https", "ws", "wss"} and parts.hostname in LOCAL_HOSTS


_WAIT_MATHJAX = """
async (limit) => {
  if (!window.MathJax || !window.MathJax.startup) return 'no-mathjax';
  const late = new Promise(res => setTimeout(() => res('timeout'), limit));
  return Promise.race([window.MathJax.startup.promise.then(() => 'ok'), late]);
}
"""

_CHECK_MATH = r"""
() => {
  const bad = [];
  const maths = Array.from(document.querySelectorAll('.math'));
  for (const el of maths) {
    const text = el.innerText || '';
    if (!el.querySelector('mjx-container'))
      bad.push('not typeset: ' + text.slice(0, 80));
    else if (/\\\(|\\\[|\$\$/.test(text))
      bad.push('raw TeX visible: ' + text.slice(0, 80));
  }
  for (const el of document.querySelectorAll('mjx-merror'))
    bad.push('MathJax error: ' + (el.getAttribute('data-mjx-error') || el.textContent));
  return {count: maths.length, typeset: document.querySelectorAll('mjx-container').length, bad};
}
"""

_CHECK_MEDIA = """
async (limit) => {
  const imgs = Array.from(document.images);
  for (const img of imgs) img.loading = 'eager';
  await Promise.all(imgs.map(img => img.complete ? null : new Promise(res => {
    img.addEventListener('load', res, {once: true});
    img.addEventListener('error', res, {once: true});
    setTimeout(res, limit);
  })));
  const bad = [];
  for (const img of imgs)
    if (!(img.naturalWidth > 0 && img.naturalHeight > 0))
      bad.push('img not loaded: ' + img.getAttribute('src'));
  for (const obj of document.querySelectorAll('object')) {
    const r = obj.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) bad.push('empty object: ' + obj.getAttribute('data'));
  }
  const svgs = document.querySelectorAll('figure svg, .cell_output svg, .output svg');
  for (const svg of svgs) {
    if (svg.closest('mjx-container')) continue;
    const r = svg.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) bad.push('empty inline svg in ' + location.pathname);
  }
  return {images: imgs.length, bad};
}
"""

# Elements of the main column that would scroll sideways (1 px of slack for
# sub-pixel rounding).
_CHECK_OVERFLOW = """
() => {
  const sel = 'main pre, main table, main .pst-scrollable-table-container, main div.math, '
            + 'main mjx-container[display="true"], main .cell_output, main .output, main figure';
  const bad = [];
  for (const el of document.querySelectorAll(sel)) {
    if (el.scrollWidth > el.clientWidth + 1) {
      const what = (el.innerText || el.tagName).trim().replace(/\\s+/g, ' ').slice(0, 60);
      bad.push(`scrolls sideways (${el.scrollWidth} > ${el.clientWidth} px): ${el.tagName.toLowerCase()} "${what}"`);
    }
  }
  return bad;
}
"""

# At phone width: the page does not scroll sideways, and each figure image
# that is shown is as wide as the column it sits in (to 2 px). A figure may
# carry a variant drawn for a narrow column (class rpr3-phone): at each width
# exactly one of the two is shown.
_CHECK_PHONE = """
() => {
  const bad = [];
  const doc = document.documentElement;
  if (doc.scrollWidth > window.innerWidth + 1)
    bad.push(`page scrolls sideways: ${doc.scrollWidth} > ${window.innerWidth} px`);
  for (const img of document.querySelectorAll('main figure img')) {
    if (!img.checkVisibility()) continue;
    const fig = img.closest('figure'), style = getComputedStyle(fig);
    const column = fig.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
    const w = img.getBoundingClientRect().width;
    if (w < column - 2) bad.push(`figure narrower than the column (${w} < ${column} px): ${img.getAttribute('src')}`);
  }
  for (const fig of document.querySelectorAll('main figure')) {
    const shown = Array.from(fig.querySelectorAll('img')).filter((i) => i.checkVisibility());
    if (fig.querySelector('img') && shown.length !== 1)
      bad.push(`figure ${fig.id} shows ${shown.length} images`);
  }
  return bad;
}
"""

# The smallest label of every figure that is shown, in CSS px: the height of
# each text's rendered glyph box across its baseline (its width for a text
# turned by 90 degrees). The SVG is laid out again, inline and hidden, at the
# size the <img> has; matplotlib writes each text as a group "text_N" of glyphs.
_MEASURE_LABELS = """
async () => {
  const out = [];
  for (const img of document.querySelectorAll('main img')) {
    if (!/\\.svg$/.test(img.getAttribute('src') || '') || !img.checkVisibility()) continue;
    const r = img.getBoundingClientRect();
    const text = await (await fetch(img.src)).text();
    const svg = new DOMParser().parseFromString(text, 'image/svg+xml').documentElement;
    const box = document.createElement('div');
    box.style.cssText = `position:absolute;left:0;top:0;width:${r.width}px;height:${r.height}px;visibility:hidden`;
    svg.setAttribute('width', r.width);
    svg.setAttribute('height', r.height);
    box.appendChild(document.importNode(svg, true));
    document.body.appendChild(box);
    let smallest = Infinity, which = '', count = 0;
    for (const g of box.querySelectorAll('g[id^="text_"]')) {
      if (g.parentElement.closest('g[id^="text_"]')) continue;
      const b = g.getBoundingClientRect();
      if (!(b.width > 0 && b.height > 0)) continue;
      const inner = g.querySelector('g[transform]');
      const turned = inner && /rotate\\(\\s*-?90\\b/.test(inner.getAttribute('transform') || '');
      const size = turned ? b.width : b.height;
      count += 1;
      if (size < smallest) {
        smallest = size;
        const note = Array.from(g.childNodes).find((n) => n.nodeType === 8);
        which = note ? note.textContent.trim() : g.id;
      }
    }
    box.remove();
    if (count) out.push({figure: img.getAttribute('src').split('/').pop(), width: r.width, smallest, which, count});
  }
  return out;
}
"""

# Characters the page's fonts cannot draw: each distinct character of the
# text is drawn in the font of the element that holds it and compared with a
# character no font has (a private-use code point), which every browser draws
# as the same empty box.
_MISSING_GLYPHS = """
() => {
  const canvas = document.createElement('canvas');
  canvas.width = 48; canvas.height = 48;
  const ctx = canvas.getContext('2d', {willReadFrequently: true});
  const draw = (font, ch) => {
    ctx.clearRect(0, 0, 48, 48);
    ctx.font = font;
    ctx.fillText(ch, 4, 36);
    return ctx.getImageData(0, 0, 48, 48).data.join(',');
  };
  const seen = new Map();
  const walker = document.createTreeWalker(document.querySelector('main') || document.body, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const el = node.parentElement;
    if (!el || el.closest('mjx-container, script, style') || !el.checkVisibility()) continue;
    const family = getComputedStyle(el).fontFamily;
    for (const ch of node.textContent) {
      if (/\\s/.test(ch) || ch.codePointAt(0) < 33) continue;
      const key = family + '\\u0000' + ch;
      if (!seen.has(key)) seen.set(key, [family, ch]);
    }
  }
  const missing = [];
  const boxes = new Map();
  for (const [family, ch] of seen.values()) {
    const font = `32px ${family}`;
    if (!boxes.has(font)) boxes.set(font, draw(font, '\\u{10FFFD}'));
    if (draw(font, ch) === boxes.get(font)) missing.push(`U+${ch.codePointAt(0).toString(16).toUpperCase()} '${ch}' in ${family}`);
  }
  return missing;
}
"""

# Images without a description: every figure image needs alt text that says
# what it shows (a few words, not its file name).
_CHECK_ALT = """
() => Array.from(document.querySelectorAll('main figure img, main .cell_output img')).map((img) => {
  const alt = (img.getAttribute('alt') || '').trim();
  const src = img.getAttribute('src') || '';
  const name = src.split('/').pop();
  if (alt.split(/\\s+/).length < 4 || /\\.(svg|png|jpe?g)\\b/i.test(alt) || alt.includes('/') || alt === name)
    return `${name}: alt text ${JSON.stringify(alt)}`;
  return null;
}).filter(Boolean)
"""

# At phone width: a table, display equation or code block that scrolls sideways
# must show the scroll hint (class rpr3-scrolls, whose ::before says so), and a
# stacked table (rpr3-stack) must not scroll at all.
_CHECK_PHONE_BOXES = """
() => {
  if (window.rpr3Layout) window.rpr3Layout.markScrolling();
  const bad = [];
  const sel = 'main .pst-scrollable-table-container, main div.math, main mjx-container[display="true"], main div.highlight';
  for (const box of document.querySelectorAll(sel)) {
    if (!box.checkVisibility() || box.parentElement.closest(sel)) continue;
    if (box.scrollWidth <= box.clientWidth + 1) continue;
    const what = (box.innerText || box.tagName).trim().replace(/\\s+/g, ' ').slice(0, 50);
    if (box.querySelector('table.rpr3-stack')) bad.push(`stacked table scrolls: "${what}"`);
    const hint = getComputedStyle(box, '::before').content;
    if (!box.classList.contains('rpr3-scrolls') || !hint || hint === 'none')
      bad.push(`scrolls sideways without a hint (${box.scrollWidth} > ${box.clientWidth} px): "${what}"`);
  }
  for (const cell of document.querySelectorAll('main table.rpr3-stack td')) {
    const r = cell.getBoundingClientRect();
    if (r.right > window.innerWidth + 1 || r.left < -1) bad.push(`stacked cell off-screen: "${cell.innerText.slice(0, 40)}"`);
  }
  return bad;
}
"""


def _open(page, server, page_path: str) -> str:
    """Go to ``page_path``, follow a meta refresh, let MathJax finish; returns MathJax's state."""
    page.goto(f"{server}/{page_path}", wait_until="load")
    raw = (HTML / page_path).read_text(encoding="utf-8", errors="replace")
    redirect = re.search(r'http-equiv="refresh"[^>]*url=([^"\s>]+)', raw, re.I)
    if redirect:
        # index.html: a meta refresh to the root page; check where it lands.
        page.wait_for_url(f"**/{redirect.group(1)}")
        page.wait_for_load_state("load")
    state = "none"
    if page.locator(".math").count() or "mathjax" in raw:
        state = page.evaluate(_WAIT_MATHJAX, EVENT_LIMIT_MS)
    return state


@pytest.fixture(scope="module")
def survey(server, browser) -> dict[str, dict]:
    """Every page loaded once, in one context, and measured at 1280 px and at 390 px."""
    context = browser.new_context(viewport={"width": WIDE, "height": 900}, device_scale_factor=1)
    page = context.new_page()
    page.set_default_timeout(TIMEOUT_MS)
    seen: dict[str, list[str]] = {"external": [], "failed": [], "js": []}

    def on_response(resp):
        if resp.status >= 400 and _is_local(resp.url) and not resp.url.endswith("/favicon.ico"):
            seen["failed"].append(f"{resp.status} {resp.url}")

    def on_failed(req):
        if _is_local(req.url):
            seen["failed"].append(f"{req.failure} {req.url}")

    page.on("request", lambda req: None if _is_local(req.url) else seen["external"].append(req.url))
    page.on("response", on_response)
    page.on("requestfailed", on_failed)
    page.on("pageerror", lambda exc: seen["js"].append(str(exc)))
    results = {}
    try:
        for page_path in PAGES:
            for v in seen.values():
                v.clear()
            page.set_viewport_size({"width": WIDE, "height": 900})
            r: dict = {"mathjax": _open(page, server, page_path)}
            r["math"] = page.evaluate(_CHECK_MATH) if r["mathjax"] != "none" else {"count": 0, "typeset": 0, "bad": []}
            r["media"] = page.evaluate(_CHECK_MEDIA, EVENT_LIMIT_MS)
            r["overflow"] = page.evaluate(_CHECK_OVERFLOW)
            r["labels_wide"] = page.evaluate(_MEASURE_LABELS)
            r["glyphs"] = page.evaluate(_MISSING_GLYPHS)
            r["alt"] = page.evaluate(_CHECK_ALT)
            _shot(page, page_path, WIDE)
            page.set_viewport_size({"width": PHONE, "height": 844})
            page.evaluate("() => new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)))")
            page.evaluate(_CHECK_MEDIA, EVENT_LIMIT_MS)
            r["phone"] = page.evaluate(_CHECK_PHONE)
            r["phone_boxes"] = page.evaluate(_CHECK_PHONE_BOXES)
            r["labels_phone"] = page.evaluate(_MEASURE_LABELS)
            _shot(page, page_path, PHONE)
            r.update({k: list(v) for k, v in seen.items()})
            results[page_path] = r
    finally:
        context.close()
    LABELS.parent.mkdir(parents=True, exist_ok=True)
    LABELS.write_text(json.dumps({p: {"1280": r["labels_wide"], "390": r["labels_phone"]} for p, r in results.items()
                                  if r["labels_wide"] or r["labels_phone"]}, indent=1), encoding="utf-8")
    return results


#: Smallest label of a figure, in CSS px, at 1280 px and at 390 px.
MIN_LABEL_WIDE, MIN_LABEL_PHONE = 9.0, 7.0
LABELS = ROOT / "_build" / "figure-labels.json"
def _per_page(xfail: dict[str, str] | None = None):
    """PAGES as parameters, with the pages of ``xfail`` marked xfail(strict=True, reason)."""
    if not PAGES:
        return [pytest.param(None, id="no-built-book")]
    xfail = xfail or {}
    return [pytest.param(p, marks=pytest.mark.xfail(strict=True, reason=xfail[p])) if p in xfail else p for p in PAGES]


@pytest.mark.parametrize("page_path", _per_page())
def test_page_is_offline_and_renders(page_path, survey):
    if page_path is None:
        pytest.fail(NO_BUILD)
    r = survey[page_path]
    problems = []
    problems += [f"request leaves the machine: {u}" for u in sorted(set(r["external"]))]
    problems += [f"local request failed: {f}" for f in r["failed"]]
    problems += [f"JavaScript error: {e}" for e in r["js"]]
    if r["math"]["count"] and r["mathjax"] != "ok":
        problems.append(f"page has math but MathJax did not finish: {r['mathjax']}")
    problems += r["math"]["bad"] + r["media"]["bad"]
    problems += [f"missing glyph: {g}" for g in r["glyphs"]]
    assert not problems, f"{page_path}:\n  " + "\n  ".join(problems)
    if r["math"]["count"]:
        assert r["math"]["typeset"] >= 1, f"{page_path}: no mjx-container on a page with math"


@pytest.mark.parametrize("page_path", _per_page())
def test_nothing_scrolls_sideways_at_1280(page_path, survey):
    """At 1280 px no code, table, display equation, cell output or figure is wider than the main column."""
    if page_path is None:
        pytest.fail(NO_BUILD)
    bad = survey[page_path]["overflow"]
    assert not bad, f"{page_path} at {WIDE} px:\n  " + "\n  ".join(bad)


@pytest.mark.parametrize("page_path", _per_page())
def test_page_fits_a_phone(page_path, survey):
    if page_path is None:
        pytest.fail(NO_BUILD)
    bad = survey[page_path]["phone"] + survey[page_path]["phone_boxes"]
    assert not bad, f"{page_path} at {PHONE} px:\n  " + "\n  ".join(bad)


@pytest.mark.parametrize("page_path", _per_page())
def test_figure_labels_are_legible(page_path, survey):
    """The smallest label of every figure shown is at least 9 px high at 1280 px and 7 px at 390 px."""
    if page_path is None:
        pytest.fail(NO_BUILD)
    r = survey[page_path]
    small = [f"{f['figure']} at {WIDE} px: {f['smallest']:.1f} px ({f['which']})" for f in r["labels_wide"]
             if f["smallest"] < MIN_LABEL_WIDE]
    small += [f"{f['figure']} at {PHONE} px: {f['smallest']:.1f} px ({f['which']})" for f in r["labels_phone"]
              if f["smallest"] < MIN_LABEL_PHONE]
    assert not small, f"{page_path}: labels too small:\n  " + "\n  ".join(small)


@pytest.mark.parametrize("page_path", _per_page())
def test_figures_have_alt_text(page_path, survey):
    if page_path is None:
        pytest.fail(NO_BUILD)
    assert not survey[page_path]["alt"], f"{page_path}:\n  " + "\n  ".join(survey[page_path]["alt"])


def test_intro_math_is_typeset(survey):
    """The intro carries a formula: MathJax must really run on it (read from the one load of the survey)."""
    if SCREENSHOT_FIRST not in survey:
        pytest.fail(f"{SCREENSHOT_FIRST} missing: run `make book` first")
    r = survey[SCREENSHOT_FIRST]
    assert r["mathjax"] == "ok" and r["math"]["count"] >= 1 and not r["math"]["bad"], r["math"]
    assert r["math"]["typeset"] >= 1


# Leg triples the explorer is checked on: (design, legs, kind), legs as the
# exact strings typed. Generic triples of every named design; exactly singular
# ones (rational legs on the singular curve of the paper's design, found with
# rpr3.singular.curve.singular_polynomial, and the singular design's own);
# near-singular ones (a leg moved by 1e-6 off those); cusp-near ones (legs
# within 1e-6 of points of `rpr3 cusps --sa 15 --geometry six-mode`); and the
# non-separating design's legs, where two postures share one orientation.
EXPLORER_CASES = [
    ("paper", ("2", "7/2", "5/2"), "generic"),
    ("paper", ("7/2", "6", "15/2"), "generic"),
    ("paper", ("4", "5", "6"), "generic"),
    ("paper", ("3.3", "4.71", "2.05"), "generic"),
    ("gsr", ("14.98", "15.38", "12"), "generic"),
    ("gsr", ("13", "15", "14"), "generic"),
    ("six-mode", ("15", "16", "17"), "generic"),
    ("six-mode", ("12", "20", "25"), "generic"),
    ("six-mode", ("10", "14.5", "18"), "generic"),
    ("singular", ("5", "7", "6"), "generic"),
    ("non-separating", ("3", "5", "5.5"), "generic"),
    ("non-separating", ("4", "5", "6"), "generic"),
    ("general", ("5/2", "3", "7/2"), "generic"),
    ("general", ("3", "3", "3"), "generic"),
    ("paper", ("5", "4", "3"), "exactly singular"),
    ("paper", ("1.76", "1.4", "4.8"), "exactly singular"),
    ("paper", ("0.9", "2.1", "4.1"), "exactly singular"),
    ("paper", ("1.25", "3.25", "5.25"), "exactly singular"),
    ("paper", ("2.5", "2.5", "2.5"), "exactly singular"),
    ("paper", ("0.55", "3.05", "4.55"), "exactly singular"),
    ("paper", ("3", "6", "5"), "exactly singular"),
    ("paper", ("7/2", "11/2", "25/2"), "exactly singular"),
    ("paper", ("2.46", "5.34", "3.74"), "exactly singular"),
    ("paper", ("0.95", "9.05", "11.05"), "exactly singular"),
    ("singular", ("4", "7", "6"), "exactly singular"),
    ("paper", ("5", "4", "3.000001"), "near-singular"),
    ("paper", ("5", "4", "2.999999"), "near-singular"),
    ("paper", ("0.9", "2.1", "4.100001"), "near-singular"),
    ("paper", ("1.25", "3.250001", "5.25"), "near-singular"),
    ("paper", ("2.5", "2.5", "2.500001"), "near-singular"),
    ("paper", ("3", "6", "4.999999"), "near-singular"),
    ("singular", ("4", "7", "6.000001"), "near-singular"),
    ("singular", ("4", "7", "5.999999"), "near-singular"),
    ("six-mode", ("15", "0.921755", "4.014566"), "cusp-near"),
    ("six-mode", ("15", "0.972877", "4.024711"), "cusp-near"),
    ("six-mode", ("15", "14.002962", "6.195133"), "cusp-near"),
    ("six-mode", ("15", "14.003172", "6.488048"), "cusp-near"),
    ("six-mode", ("15", "15.914661", "29.348405"), "cusp-near"),
    ("six-mode", ("15", "15.934213", "27.771634"), "cusp-near"),
    ("six-mode", ("15", "18.021333", "26.39551"), "cusp-near"),
    ("six-mode", ("15", "25.080348", "22.507972"), "cusp-near"),
    ("six-mode", ("15", "30.368847", "26.409292"), "cusp-near"),
    ("six-mode", ("15", "31.402506", "15.931728"), "cusp-near"),
    ("non-separating", ("3", "5", "5"), "one orientation, two postures"),
]
#: What the explorer promises for every angle (degrees) and joint.
EXPLORER_TOLERANCE = 1e-9
COMPARISON = ROOT / "_build" / "explorer-comparison.json"


def _angle_gap(a: float, b: float) -> float:
    d = abs(a - b) % 360.0
    return min(d, 360.0 - d)


def _posture_gap(p: dict, q) -> float:
    angles = max(_angle_gap(p[k], getattr(q, k)) for k in ("alpha", "theta_a", "theta_b", "theta_c"))
    joints = max(abs(complex(*z) - w) for z, w in zip(p["platform"], q.platform))
    return max(angles, joints)


@pytest.fixture(scope="module")
def explorer(server, browser):
    """``(page, errors)``: the explorer, loaded once for the tests that drive it; each test clears ``errors``
    and sets the state it reads."""
    page_path = "book/explorer.html"
    if not (HTML / page_path).is_file():
        pytest.fail(f"{page_path} missing: run `make book` first")
    context = browser.new_context(viewport={"width": WIDE, "height": 900})
    context.route("**/*", lambda r: r.continue_() if _is_local(r.request.url) else r.abort())
    page = context.new_page()
    page.set_default_timeout(TIMEOUT_MS)
    errors: list[str] = []
    page.on("pageerror", lambda exc: errors.append(str(exc)))
    try:
        page.goto(f"{server}/{page_path}", wait_until="load")
        page.wait_for_function("() => window.rpr3Explorer && window.rpr3Explorer.state")
        yield page, errors
    finally:
        context.close()


def test_explorer_matches_rpr3(explorer):
    """window.rpr3Explorer.solve agrees with rpr3.certify.postures.solve on every case.

    Counts, multiplicities and singular flags exactly; angles and platform
    joints to EXPLORER_TOLERANCE. The worst difference and the number of
    mismatches are written to _build/explorer-comparison.json.
    """
    from rpr3.certify.postures import solve
    from rpr3.display.explorer import EXPLORER_DESIGNS

    assert len(EXPLORER_CASES) >= 40
    assert {d for d, _, _ in EXPLORER_CASES} == set(EXPLORER_DESIGNS)
    page, errors = explorer
    errors.clear()
    problems, worst, rows = [], 0.0, []
    for design, legs, kind in EXPLORER_CASES:
        got = page.evaluate("([d, legs]) => window.rpr3Explorer.solve(d, legs)", [design, list(legs)])
        want = solve(list(legs), geometry=EXPLORER_DESIGNS[design][1])
        tag = f"{design} {legs} ({kind})"
        # The page decides in exact arithmetic, or, where the orientation does not
        # separate two real postures, takes the table rpr3 wrote for the design's legs.
        in_table = [list(legs)] == [e["legs"] for e in page.evaluate(
            "(d) => window.RPR3_DESIGNS.designs[d].table", design)]
        if got["source"] != ("table" if in_table else "exact"):
            problems.append(f"{tag}: answer from {got['source']}")
        if kind.startswith("one orientation") and got["source"] != "table":
            problems.append(f"{tag}: two postures share one orientation, yet the page decided in the closed form")
        if got["count"] != len(want.postures):
            problems.append(f"{tag}: {got['count']} postures, rpr3 {len(want.postures)}")
            rows.append({"design": design, "legs": legs, "kind": kind, "count_mismatch": True})
            continue
        if got["singular"] != want.singular:
            problems.append(f"{tag}: singular {got['singular']}, rpr3 {want.singular}")
        if got["source"] == "exact" and got["complex_solutions"] != len(want.variety):
            problems.append(f"{tag}: {got['complex_solutions']} complex solutions, rpr3 {len(want.variety)}")
        left = list(got["postures"])
        gap = 0.0
        for q in want.postures:
            best = min(left, key=lambda p: _posture_gap(p, q))
            left.remove(best)
            g = _posture_gap(best, q)
            gap = max(gap, g)
            if best["multiplicity"] != q.multiplicity or best["singular"] != q.singular:
                problems.append(f"{tag}: multiplicity {best['multiplicity']}, rpr3 {q.multiplicity}")
        if gap > EXPLORER_TOLERANCE:
            problems.append(f"{tag}: postures differ by {gap:.3g}")
        if got["source"] == "exact" and not got["accuracy"] <= 1e-11:
            problems.append(f"{tag}: claimed accuracy {got['accuracy']}")
        worst = max(worst, gap)
        rows.append({"design": design, "legs": legs, "kind": kind, "count": got["count"],
                     "worst_difference": gap, "near": got["near"], "source": got["source"]})
    COMPARISON.parent.mkdir(parents=True, exist_ok=True)
    COMPARISON.write_text(json.dumps({"triples": len(EXPLORER_CASES), "worst_difference": worst,
                                      "count_mismatches": sum(r.get("count_mismatch", False) for r in rows),
                                      "cases": rows}, indent=1), encoding="utf-8")
    problems += [f"JavaScript error: {e}" for e in errors]
    assert not problems, "\n".join(problems)


_TYPE_LEG = """
([id, text]) => {
  const box = document.getElementById(id);
  box.value = text;
  box.dispatchEvent(new Event('input'));
  return new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(() => res({
    invalid: box.getAttribute('aria-invalid'),
    message: document.getElementById('rpr3-message').hidden ? '' : document.getElementById('rpr3-message').textContent,
    legs: window.rpr3Explorer.state.legs,
    count: window.rpr3Explorer.state.result.count,
    summary: document.getElementById('rpr3-summary').textContent,
  }))));
}
"""


def test_explorer_inputs_are_validated(explorer):
    """Typed legs are read exactly or refused with a visible message, never replaced."""
    page, errors = explorer
    errors.clear()
    page.select_option("#rpr3-design", "paper")
    start = page.evaluate("() => window.rpr3Explorer.state.legs")
    for text, reason in [("", "empty"), ("abc", "not a rational"), ("-3", "must be positive"),
                         ("0", "must be positive"), ("1/0", "zero denominator"), ("1e99", "exponent")]:
        out = page.evaluate(_TYPE_LEG, ["rpr3-leg-a-text", text])
        assert out["invalid"] == "true", (text, out)
        assert reason in out["message"], (text, out)
        assert out["legs"] == start, (text, out)
    out = page.evaluate(_TYPE_LEG, ["rpr3-leg-a-text", "5"])
    out = page.evaluate(_TYPE_LEG, ["rpr3-leg-b-text", "4"])
    out = page.evaluate(_TYPE_LEG, ["rpr3-leg-c-text", "3"])
    assert out["message"] == "" and out["legs"] == ["5", "4", "3"], out
    assert out["count"] == 1 and "multiplicity 4" in out["summary"], out
    out = page.evaluate(_TYPE_LEG, ["rpr3-leg-a-text", "1e9"])
    assert out["legs"][0] == "1000000000" and out["count"] == 0, out
    assert float(page.get_attribute("#rpr3-leg-a", "max")) >= 1e9
    with pytest.raises(Exception, match="must be positive"):
        page.evaluate("() => window.rpr3Explorer.solve('paper', ['-1', '2', '3'])")
    with pytest.raises(Exception, match="unknown design"):
        page.evaluate("() => window.rpr3Explorer.solve('nope', ['1', '2', '3'])")
    names = page.evaluate("() => Array.from(document.querySelectorAll('#rpr3-design option'), o => o.value)")
    from rpr3.core.designs import DESIGNS
    from rpr3.core.geometry import GEOMETRIES

    assert sorted(names) == sorted([*GEOMETRIES, *DESIGNS])
    assert not errors, errors


def _luminance(rgb: str) -> float:
    parts = [float(v) for v in re.findall(r"[\d.]+", rgb)[:3]]

    def channel(c: float) -> float:
        c /= 255
        return c / 12.92 if c <= 0.03928 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (channel(c) for c in parts)
    return 0.2126 * r + 0.7152 * g + 0.0722 * b


def _contrast(a: str, b: str) -> float:
    la, lb = sorted((_luminance(a), _luminance(b)), reverse=True)
    return (la + 0.05) / (lb + 0.05)


_EXPLORER_COLOURS = """
() => {
  const svg = document.querySelector('#rpr3-circle svg');
  const bg = getComputedStyle(document.body).backgroundColor;
  const colour = (sel, prop) => { const e = document.querySelector(sel); return e ? getComputedStyle(e)[prop] : null; };
  return {
    background: bg,
    circle: colour('#rpr3-circle .rpr3-unit-circle', 'stroke'),
    root: colour('#rpr3-circle .rpr3-root-real', 'fill'),
    joint: colour('#rpr3-postures .rpr3-base-joint', 'fill'),
    leg: colour('#rpr3-postures .rpr3-leg', 'stroke'),
  };
}
"""


@pytest.mark.parametrize("theme", ["light", "dark"])
def test_explorer_drawings_contrast(explorer, theme):
    """The unit circle, the roots, the legs and the base joints stand out in both themes (contrast >= 3)."""
    page, _ = explorer
    page.select_option("#rpr3-design", "paper")
    for box, leg in zip(("a", "b", "c"), ("2", "7/2", "5/2")):   # two real postures: every drawing is there
        page.evaluate(_TYPE_LEG, [f"rpr3-leg-{box}-text", leg])
    before = page.evaluate("() => document.documentElement.getAttribute('data-theme')")
    try:
        page.evaluate("(t) => document.documentElement.setAttribute('data-theme', t)", theme)
        colours = page.evaluate(_EXPLORER_COLOURS)
    finally:
        page.evaluate("(t) => t === null ? document.documentElement.removeAttribute('data-theme')"
                      " : document.documentElement.setAttribute('data-theme', t)", before)
    bg = colours.pop("background")
    low = {k: round(_contrast(v, bg), 2) for k, v in colours.items() if v and _contrast(v, bg) < 3}
    assert all(colours.values()), colours
    assert not low, f"{theme} theme, contrast against {bg}: {low}"
