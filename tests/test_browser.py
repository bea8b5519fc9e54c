"""Open every page of the built book in headless Chromium and check it.

The book must work with no network at all. For each page in ``_build/html``
(served on 127.0.0.1 by a thread in this process) the test checks that

* no request goes to a host other than 127.0.0.1 / localhost (``data:`` and
  ``blob:`` are fine); such requests are also aborted, so none leaves;
* no local request fails (HTTP status >= 400 or a network error);
* no uncaught JavaScript error happens;
* MathJax has typeset every formula: each ``.math`` element holds an
  ``mjx-container``, shows no raw ``\\(``/``\\[``/``$$`` and no ``mjx-merror``;
* every ``<img>`` has loaded with a non-zero natural size, every ``<object>``
  has a non-empty box, and every ``<svg>`` inside a figure or cell output has
  a non-empty box.

At 1280 px nothing in a page's main column scrolls sideways (code, tables,
display math, cell outputs). At 390 px (a phone) the page itself does not
scroll sideways and every figure spans the column. Full-page screenshots of
every page at both widths go to ``_build/screenshots/`` (``NAME-1280.png``,
``NAME-390.png``).

Needs ``make book`` first (the test fails, not skips, without the build) and
Debian's ``chromium`` at /usr/bin/chromium (missing: fail when ``CI`` is set,
skip otherwise).
"""

from __future__ import annotations

import functools
import http.server
import os
import re
import threading
from pathlib import Path
from urllib.parse import urlsplit

import pytest

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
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


def _pages() -> list[str]:
    """Built pages, relative to _build/html (theme templates excluded)."""
    if not HTML.is_dir():
        return []
    return sorted(
        p.relative_to(HTML).as_posix()
        for p in HTML.rglob("*.html")
        if not p.relative_to(HTML).parts[0].startswith("_")
    )


PAGES = _pages()
NO_BUILD = "no built book in _build/html: run `make book` first"


def _shot(page, page_path: str, width: int) -> None:
    SHOTS.mkdir(parents=True, exist_ok=True)
    name = page_path.replace("/", "_").removesuffix(".html") + f"-{width}.png"
    page.screenshot(path=str(SHOTS / name), full_page=True)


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

# At phone width: the page does not scroll sideways, and each figure image is
# as wide as the column it sits in (to 2 px).
_CHECK_PHONE = """
() => {
  const bad = [];
  const doc = document.documentElement;
  if (doc.scrollWidth > window.innerWidth + 1)
    bad.push(`page scrolls sideways: ${doc.scrollWidth} > ${window.innerWidth} px`);
  for (const img of document.querySelectorAll('main figure img')) {
    const fig = img.closest('figure'), style = getComputedStyle(fig);
    const column = fig.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
    const w = img.getBoundingClientRect().width;
    if (w < column - 2) bad.push(`figure narrower than the column (${w} < ${column} px): ${img.getAttribute('src')}`);
  }
  return bad;
}
"""


@pytest.mark.parametrize("page_path", PAGES or [pytest.param(None, id="no-built-book")])
def test_page_is_offline_and_renders(page_path, server, browser):
    if page_path is None:
        pytest.fail(NO_BUILD)

    context = browser.new_context(viewport={"width": WIDE, "height": 900})
    page = context.new_page()
    page.set_default_timeout(TIMEOUT_MS)
    external: list[str] = []
    failed: list[str] = []
    js_errors: list[str] = []

    def route(r):
        if _is_local(r.request.url):
            r.continue_()
        else:
            external.append(r.request.url)
            r.abort()

    def on_response(resp):
        if resp.status >= 400 and _is_local(resp.url) and not resp.url.endswith("/favicon.ico"):
            failed.append(f"{resp.status} {resp.url}")

    def on_failed(req):
        if _is_local(req.url):
            failed.append(f"{req.failure} {req.url}")

    context.route("**/*", route)
    page.on("request", lambda req: None if _is_local(req.url) else external.append(req.url))
    page.on("response", on_response)
    page.on("requestfailed", on_failed)
    page.on("pageerror", lambda exc: js_errors.append(str(exc)))

    try:
        page.goto(f"{server}/{page_path}", wait_until="load")
        raw = (HTML / page_path).read_text(encoding="utf-8", errors="replace")
        redirect = re.search(r'http-equiv="refresh"[^>]*url=([^"\s>]+)', raw, re.I)
        if redirect:
            # index.html: a meta refresh to the root page; check where it lands.
            page.wait_for_url(f"**/{redirect.group(1)}")
            page.wait_for_load_state("load")

        math = {"count": 0, "typeset": 0, "bad": []}
        if page.locator(".math").count() or "mathjax" in raw:
            state = page.evaluate(_WAIT_MATHJAX, EVENT_LIMIT_MS)
            math = page.evaluate(_CHECK_MATH)
            if math["count"] and state != "ok":
                math["bad"].insert(0, f"page has math but MathJax did not finish: {state}")
        media = page.evaluate(_CHECK_MEDIA, EVENT_LIMIT_MS)
        overflow = page.evaluate(_CHECK_OVERFLOW)
        _shot(page, page_path, WIDE)
    finally:
        context.close()

    problems = []
    problems += [f"request leaves the machine: {u}" for u in sorted(set(external))]
    problems += [f"local request failed: {f}" for f in failed]
    problems += [f"JavaScript error: {e}" for e in js_errors]
    problems += math["bad"] + media["bad"] + overflow
    assert not problems, f"{page_path}:\n  " + "\n  ".join(problems)
    if math["count"]:
        assert math["typeset"] >= 1, f"{page_path}: no mjx-container on a page with math"


@pytest.mark.parametrize("page_path", PAGES or [pytest.param(None, id="no-built-book")])
def test_page_fits_a_phone(page_path, server, browser):
    if page_path is None:
        pytest.fail(NO_BUILD)
    context = browser.new_context(viewport={"width": PHONE, "height": 844}, device_scale_factor=1)
    context.route("**/*", lambda r: r.continue_() if _is_local(r.request.url) else r.abort())
    page = context.new_page()
    page.set_default_timeout(TIMEOUT_MS)
    try:
        page.goto(f"{server}/{page_path}", wait_until="load")
        raw = (HTML / page_path).read_text(encoding="utf-8", errors="replace")
        redirect = re.search(r'http-equiv="refresh"[^>]*url=([^"\s>]+)', raw, re.I)
        if redirect:
            page.wait_for_url(f"**/{redirect.group(1)}")
            page.wait_for_load_state("load")
        if page.locator(".math").count():
            page.evaluate(_WAIT_MATHJAX, EVENT_LIMIT_MS)
        page.evaluate(_CHECK_MEDIA, EVENT_LIMIT_MS)
        bad = page.evaluate(_CHECK_PHONE)
        _shot(page, page_path, PHONE)
    finally:
        context.close()
    assert not bad, f"{page_path} at {PHONE} px:\n  " + "\n  ".join(bad)


def test_intro_math_is_typeset(server, browser):
    """The intro carries a formula: MathJax must really run on it."""
    if not (HTML / SCREENSHOT_FIRST).is_file():
        pytest.fail(f"{SCREENSHOT_FIRST} missing: run `make book` first")
    context = browser.new_context()
    context.route("**/*", lambda r: r.continue_() if _is_local(r.request.url) else r.abort())
    page = context.new_page()
    try:
        page.goto(f"{server}/{SCREENSHOT_FIRST}", wait_until="load")
        assert page.evaluate(_WAIT_MATHJAX, EVENT_LIMIT_MS) == "ok"
        assert page.locator(".math mjx-container").count() >= 1
    finally:
        context.close()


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


# Leg triples the explorer is checked on: (design, legs). They avoid singular
# configurations, and give 2 and 4 (paper's design) and 2, 4, 6 (six-mode).
EXPLORER_CASES = [
    ("paper", (2.0, 3.5, 2.5)),
    ("paper", (3.5, 6.0, 7.5)),
    ("paper", (4.0, 5.0, 6.0)),
    ("six-mode", (15.0, 16.0, 17.0)),
    ("six-mode", (12.0, 20.0, 25.0)),
    ("six-mode", (10.0, 14.5, 18.0)),
]

_SET_EXPLORER = """
([design, legs]) => {
  const select = document.getElementById('rpr3-design');
  if (select.value !== design) {
    select.value = design;
    select.dispatchEvent(new Event('change'));
  }
  ['a', 'b', 'c'].forEach((k, i) => {
    const s = document.getElementById('rpr3-leg-' + k);
    s.value = String(legs[i]);
    s.dispatchEvent(new Event('input'));
  });
  return window.rpr3Explorer.state;
}
"""


def test_explorer_matches_rpr3(server, browser):
    """The explorer page, driven through its sliders, agrees with rpr3.solve."""
    page_path = "book/explorer.html"
    if not (HTML / page_path).is_file():
        pytest.fail(f"{page_path} missing: run `make book` first")
    import rpr3
    from rpr3.display.explorer import EXPLORER_DESIGNS

    context = browser.new_context(viewport={"width": WIDE, "height": 900})
    context.route("**/*", lambda r: r.continue_() if _is_local(r.request.url) else r.abort())
    page = context.new_page()
    page.set_default_timeout(TIMEOUT_MS)
    problems = []
    try:
        page.goto(f"{server}/{page_path}", wait_until="load")
        page.wait_for_function("() => window.rpr3Explorer && window.rpr3Explorer.state")
        for design, legs in EXPLORER_CASES:
            state = page.evaluate(_SET_EXPLORER, [design, list(legs)])
            assert state["design"] == design and state["legs"] == list(legs)
            solution = rpr3.solve([str(s) for s in legs], EXPLORER_DESIGNS[design][1])
            want = [complex(r) for r in solution.roots if abs(abs(complex(r)) - 1) < 1e-7]
            got = [complex(*t) for t in state["circleRoots"]]
            # pair each of rpr3's roots with the page's nearest one
            got = [min(got, key=lambda z, w=w: abs(z - w)) for w in want] if len(got) == len(want) else got
            if state["count"] != len(solution.postures):
                problems.append(f"{design} {legs}: {state['count']} postures, rpr3 {len(solution.postures)}")
            if len(got) != len(want) or any(abs(a - b) > 1e-9 for a, b in zip(got, want)):
                problems.append(f"{design} {legs}: circle roots {got} != rpr3 {want}")
            alphas = sorted(p.alpha for p in solution.postures)
            if len(alphas) == len(state["alphas"]) and any(
                    abs(a - b) > 1e-7 for a, b in zip(sorted(state["alphas"]), alphas)):
                problems.append(f"{design} {legs}: alpha {state['alphas']} != rpr3 {alphas}")
            if (design, legs) == EXPLORER_CASES[-3]:
                _shot(page, page_path.replace(".html", "-six-modes.html"), WIDE)
    finally:
        context.close()
    assert not problems, "\n".join(problems)
