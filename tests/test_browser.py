# test_browser.py - the built book as a reader sees it, in headless Chromium
"""Render every page of the built book in headless Chromium (Selenium).

The pages are served from a loopback HTTP server, as a reader's would be.

For each HTML page of ``_build/html`` (the book's chapters, not Sphinx's
search and index pages): every image has loaded, MathJax has typeset the
math where the page has any, and the browser console shows no error; a
screenshot goes to ``_build/screenshots/``.  Layout, as the eye catches it:
no element is wider than the content column unless a scroll container holds
it, and no figure image is shown larger than its own pixels.

Outside CI, without Chromium or without a built book, the test skips and
says why; in CI (``CI=true``) those are failures, since ``.ci/run``
installs Chromium and builds the book first.
"""

import functools
import http.server
import os
import shutil
import threading
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"
IN_CI = os.environ.get("CI", "").lower() == "true"
# the machine notes: without these flags Chromium stalls on the closed network
FLAGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-dev-shm-usage", "--window-size=1280,1600"]


def pages():
    if not HTML.is_dir():
        return []
    skip = {"search.html", "genindex.html", "py-modindex.html"}
    return sorted(p for p in HTML.rglob("*.html") if p.name not in skip and "_static" not in p.parts
                  and "_sources" not in p.parts)


def unavailable():
    chromium = shutil.which("chromium")
    driver = shutil.which("chromedriver")
    if not pages():
        return "the book is not built (run `make book` first)"
    if not (chromium and driver):
        return "Chromium and ChromeDriver are not installed (Debian: chromium, chromium-driver)"
    return None


@pytest.fixture(scope="module")
def server():
    """Serve the built book on a loopback port, as a reader's web server would."""
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(HTML))
    handler.log_message = lambda *args: None
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    reason = unavailable()
    if reason:
        if IN_CI:
            pytest.fail(f"browser test must run in CI: {reason}")
        pytest.skip(reason)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium")
    for flag in FLAGS + [f"--user-data-dir={tmp_path_factory.mktemp('chromium')}"]:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    driver.set_page_load_timeout(60)
    SHOTS.mkdir(parents=True, exist_ok=True)
    yield driver
    driver.quit()


def wait_for(driver, script, timeout=20.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if driver.execute_script(script):
            return True
        time.sleep(0.2)
    return False


@pytest.mark.parametrize("page", pages() or [None], ids=lambda p: str(p.relative_to(HTML)) if p else "none")
def test_page_renders(browser, server, page):
    """Check images loaded, math typeset and a clean console; save a screenshot."""
    browser.get(server + page.relative_to(HTML).as_posix())
    assert wait_for(browser, "return document.readyState === 'complete'"), page
    broken = browser.execute_script(
        "return Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
        ".map(i => i.src)")
    assert not broken, f"{page}: images that did not load: {broken}"
    has_math = browser.execute_script("return document.querySelectorAll('.math').length > 0")
    if has_math:
        typeset = wait_for(browser, "return window.MathJax && MathJax.startup && "
                                    "document.querySelectorAll('mjx-container').length > 0")
        assert typeset, f"{page}: MathJax produced no output"
    errors = [entry for entry in browser.get_log("browser") if entry["level"] == "SEVERE"]
    assert not errors, f"{page}: console errors: {errors}"
    name = str(page.relative_to(HTML)).replace("/", "__").removesuffix(".html")
    browser.save_screenshot(str(SHOTS / f"{name}.png"))


# Elements of the article that stick out of their box: of the nearest ancestor that clips
# them (overflow-x hidden or clip: cut off), or of the article's column when none does
# (spilling over the margin); an ancestor that scrolls (overflow-x auto or scroll) holds them.
# Only the outermost such element is reported; MathJax's inner boxes count through their
# container, and its screen-reader copy (mjx-assistive-mml, clipped by design) is skipped.
OVERFLOW_SCRIPT = """
const column = document.querySelector('article.bd-article') || document.querySelector('main');
if (!column) { return ['no content column (article.bd-article or main) on the page']; }
const found = [];
for (const el of column.querySelectorAll('*')) {
  const rect = el.getBoundingClientRect();
  if (rect.width === 0 || getComputedStyle(el).position === 'fixed') { continue; }
  if (el.closest('mjx-assistive-mml') || getComputedStyle(el).visibility === 'hidden') { continue; }
  let box = column;
  for (let up = el.parentElement; up && up !== column; up = up.parentElement) {
    if (getComputedStyle(up).overflowX !== 'visible') { box = up; break; }
  }
  if (['auto', 'scroll'].includes(getComputedStyle(box).overflowX) && box !== column) { continue; }
  const limit = box.getBoundingClientRect();
  if (rect.right <= limit.right + 1 && rect.left >= limit.left - 1) { continue; }
  if (found.some(outer => outer.el.contains(el))) { continue; }
  const classes = typeof el.className === 'string' && el.className.trim() ?
                  '.' + el.className.trim().split(/\\s+/).join('.') : '';
  const what = el.tagName.toLowerCase() + (el.id ? '#' + el.id : '') + classes;
  const how = box === column ? 'spills over the column' : 'cut off by ' + box.tagName.toLowerCase() +
              '.' + String(box.className).trim().split(/\\s+/).join('.');
  found.push({el: el, text: what + ' ' + Math.round(rect.width) + ' px wide, ' + how + ' (' +
              Math.round(limit.width) + ' px): ' + (el.textContent || '').trim().slice(0, 60)});
}
return found.map(item => item.text);
"""

# Raster figure images shown wider than their natural pixel width (blurred); SVG is exempt.
IMAGE_SCRIPT = """
const column = document.querySelector('article.bd-article') || document.querySelector('main');
return Array.from((column || document).querySelectorAll('img'))
  .filter(i => i.complete && i.naturalWidth > 0 && !/\\.svg(\\?|$)/i.test(i.currentSrc || i.src))
  .map(i => ({src: (i.currentSrc || i.src).split('/').pop(), natural: i.naturalWidth,
              shown: i.getBoundingClientRect().width, figure: i.closest('div.cell_output') !== null}));
"""

#: Pixels per displayed pixel of every notebook figure (retina PNG, tools/ipython_kernel_config.py).
FIGURE_DENSITY = 2.0


# Pages known to fail the layout check.  Strict: once a page is fixed its entry must go.  (The
# errata cards cut off their wide formulas until they became scrolling div.math blocks.)
KNOWN_LAYOUT_FAILURES = set()


def layout_params():
    return [pytest.param(page, marks=pytest.mark.xfail(strict=True, reason="known cut-off equations"))
            if page.relative_to(HTML).as_posix() in KNOWN_LAYOUT_FAILURES else page
            for page in pages()] or [None]


@pytest.mark.parametrize("page", layout_params(), ids=lambda p: str(p.relative_to(HTML)) if p else "none")
def test_page_layout(browser, server, page):
    """Check nothing sticks out of the column or is cut off, no image is upscaled, figures are 2x."""
    browser.get(server + page.relative_to(HTML).as_posix())
    assert wait_for(browser, "return document.readyState === 'complete'"), page
    if browser.execute_script("return document.querySelectorAll('.math').length > 0"):
        wait_for(browser, "return window.MathJax && MathJax.startup && MathJax.startup.promise && "
                          "document.querySelectorAll('mjx-container').length > 0")
        browser.execute_async_script("const done = arguments[arguments.length - 1];"
                                     "MathJax.startup.promise.then(() => done(true));")
    overflowing = browser.execute_script(OVERFLOW_SCRIPT)
    images = browser.execute_script(IMAGE_SCRIPT)
    upscaled = [image for image in images if image["natural"] < image["shown"] - 0.5]
    # a figure must stay sharp on a screen of FIGURE_DENSITY device pixels per CSS pixel
    blurred = [image for image in images
               if image["figure"] and image["natural"] < FIGURE_DENSITY * image["shown"] - 1.0]
    problems = [f"not in a scroll container: {item}" for item in overflowing]
    problems += [f"image shown at {image['shown']:.0f} px from {image['natural']} px: {image['src']}"
                 for image in upscaled]
    problems += [f"figure shown at {image['shown']:.0f} px from only {image['natural']} px "
                 f"(< {FIGURE_DENSITY:g}x): {image['src']}" for image in blurred]
    assert not problems, f"{page.relative_to(HTML)}:\n  " + "\n  ".join(problems)
