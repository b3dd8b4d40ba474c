"""Check the HTML report in a real headless browser (Chromium/Chrome), with the standard library only.

- :func:`find_browser` -- path of a Chromium/Chrome executable, or ``None``.
- :func:`check_report` -- load a copy of the report with a small injected script and return what
  it measured: internal links without a target, images that do not decode, duplicate ids, what
  the filter hides, rendered formulas and TeX left as source, mismatches without evidence,
  tables cut off in print, script/console errors.
- :func:`screenshot` -- a PNG of the report's first screen(s).
- :data:`CANDIDATES` -- the executable names looked up on ``PATH``, in order.

The checks run inside the page; the result is written as JSON into ``<pre id="report-check">``
and read back from ``chromium --headless --dump-dom``.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

__all__ = ["find_browser", "check_report", "screenshot", "CANDIDATES"]

CANDIDATES = [
    "chromium",
    "chromium-browser",
    "google-chrome",
    "google-chrome-stable",
    "chrome",
    "headless_shell",
]

# collects errors from the very start of the page
_HEAD = """<script>
window.__errors = [];
window.addEventListener('error', function (e) {
  var t = e.target || {};
  window.__errors.push(t.tagName ? ('resource failed: ' + t.tagName + ' ' + (t.src || t.href || '').slice(0, 60))
                                 : ('error: ' + e.message));
}, true);
(function () { var orig = console.error; console.error = function () {
  window.__errors.push('console.error: ' + Array.prototype.join.call(arguments, ' ')); orig.apply(console, arguments); }; })();
</script>"""

_CHECK = """<script>
window.addEventListener('load', function () {
  function visible(el) { return el.getClientRects().length > 0 && getComputedStyle(el).visibility !== 'hidden'; }
  function count(sel) { return Array.prototype.filter.call(document.querySelectorAll(sel), visible).length; }
  var r = {links: 0, broken_links: [], images: 0, broken_images: [], ids: 0, duplicate_ids: [], filter: {}};
  var seen = {};
  document.querySelectorAll('[id]').forEach(function (el) { r.ids++; if (seen[el.id]) r.duplicate_ids.push(el.id); seen[el.id] = 1; });
  document.querySelectorAll('a[href]').forEach(function (a) {
    var h = a.getAttribute('href');
    if (h.charAt(0) !== '#') { r.broken_links.push('not internal: ' + h.slice(0, 80)); return; }
    r.links++;
    if (!document.getElementById(decodeURIComponent(h.slice(1)))) r.broken_links.push(h);
  });
  document.querySelectorAll('img').forEach(function (img) {
    r.images++; if (!(img.complete && img.naturalWidth > 0)) r.broken_images.push(img.alt || img.src.slice(0, 40));
  });
  r.external = Array.prototype.filter.call(document.querySelectorAll('[src],link[href]'), function (el) {
    var u = el.getAttribute('src') || el.getAttribute('href'); return !/^data:/.test(u) && !/^#/.test(u); }).length;
  var radios = document.querySelectorAll('input[name=filter]');
  var papers = [];
  radios.forEach(function (inp) { if (/^f-(?!all$|mismatch$|unverifiable$|class-)/.test(inp.id)) papers.push(inp.id.slice(2)); });
  function state(label) {
    r.filter[label] = {claims: count('tr.claim'), mismatch: count('tr.claim.v-mismatch'),
                       nonmismatch: count('tr.claim:not(.v-mismatch)'), figures: count('section.figure'),
                       unverifiable: count('tr.claim.v-unverifiable'), errata: count('article.erratum')};
    papers.forEach(function (p) { r.filter[label]['paper:' + p] = count('.paper-scoped.p-' + p); });
  }
  state('all');
  var m = document.getElementById('f-mismatch');
  if (m) { m.click(); state('mismatch'); }
  var u = document.getElementById('f-unverifiable');
  if (u) { u.click(); state('unverifiable'); }
  radios.forEach(function (inp) { if (/^f-class-/.test(inp.id)) { inp.click(); state(inp.id.slice(2)); } });
  papers.forEach(function (p) { document.getElementById('f-' + p).click(); state(p); });
  var a = document.getElementById('f-all'); if (a) { a.click(); state('all_again'); }
  r.papers = papers;
  // typeset mathematics: rendered <math> boxes, and quotes still showing TeX source
  r.math = Array.prototype.filter.call(document.querySelectorAll('math'), function (el) {
    var b = el.getBoundingClientRect(); return b.width > 0 && b.height > 0; }).length;
  r.raw_tex = [];
  // every place prose is shown (not the verbatim <pre> files): a '$' or a TeX command outside <math>
  var prose = function (el) { return Array.prototype.map.call(el.childNodes, function (n) {
    return n.nodeType === 3 ? n.textContent : (n.tagName === 'MATH' ? '' : prose(n)); }).join(''); };
  document.querySelectorAll('.quote, p, h1, h2, h3, h4, h5, li, dd, td, th').forEach(function (el) {
    if (el.closest('pre')) return;
    var t = prose(el), id = (el.closest('[id]') || el).id;
    if ((t.indexOf('$') >= 0 || /\\\\[A-Za-z]+/.test(t)) && r.raw_tex.indexOf(id) < 0) r.raw_tex.push(id);
  });
  // every mismatch has its evidence on the page: a link to a figure, table, file or its erratum
  r.mismatch_without_evidence = [];
  document.querySelectorAll('tr.claim.v-mismatch').forEach(function (tr) {
    if (!tr.querySelector('a.evidence')) r.mismatch_without_evidence.push(tr.id); });
  // printed (A4, the print stylesheet): no table wider than the page
  var rules = [];
  Array.prototype.forEach.call(document.styleSheets, function (sh) {
    Array.prototype.forEach.call(sh.cssRules, function (rule) {
      if (rule.media && /print/.test(rule.media.mediaText)) {
        Array.prototype.forEach.call(rule.cssRules, function (x) { rules.push(x.cssText); }); } }); });
  var st = document.createElement('style'); st.textContent = rules.join('\\n'); document.head.appendChild(st);
  document.body.style.width = '690px'; document.body.style.maxWidth = '690px'; document.body.style.padding = '0';
  var right = document.body.getBoundingClientRect().right + 1;
  r.print_cut_tables = [];
  document.querySelectorAll('table').forEach(function (t) {
    if (visible(t) && t.getBoundingClientRect().right > right) r.print_cut_tables.push(t.id || (t.closest('[id]') || {}).id || 'table');
  });
  r.errors = window.__errors;
  var pre = document.createElement('pre'); pre.id = 'report-check'; pre.textContent = JSON.stringify(r);
  document.body.appendChild(pre);
});
</script>"""


def find_browser() -> str | None:
    """A Chromium or Chrome executable.

    Returns
    -------
    str or None
        ``$CHROMIUM`` or ``$CHROME_BIN`` if set and found, else the first of :data:`CANDIDATES`
        on ``PATH``; None if there is none.
    """
    for var in ("CHROMIUM", "CHROME_BIN"):
        if os.environ.get(var) and shutil.which(os.environ[var]):
            return shutil.which(os.environ[var])
    for name in CANDIDATES:
        path = shutil.which(name)
        if path:
            return path
    return None


def _flags(profile: str) -> list[str]:
    flags = [
        "--headless",
        "--disable-gpu",
        "--no-first-run",
        "--no-default-browser-check",
        "--disable-extensions",
        "--disable-dev-shm-usage",
        "--hide-scrollbars",
        "--mute-audio",
        f"--user-data-dir={profile}",
        "--disable-background-networking",
        "--disable-sync",
        "--metrics-recording-only",
        "--font-render-hinting=none",
    ]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        flags.append("--no-sandbox")  # Chromium refuses to run as root with its sandbox
    return flags


def _run(browser: str, args: list[str], timeout: int) -> subprocess.CompletedProcess:
    with tempfile.TemporaryDirectory(prefix="report-browser-") as profile:
        env = {**os.environ, "HOME": profile}
        return subprocess.run(
            [browser] + _flags(profile) + args, capture_output=True, text=True, timeout=timeout, env=env
        )


def check_report(html_path: str | Path, browser: str | None = None, timeout: int = 60) -> dict:
    """Load an instrumented copy of the report in a headless browser and return what it measured.

    Parameters
    ----------
    html_path : str or Path
        The report (``results/report.html``); it is not modified.
    browser : str, optional
        The executable; default :func:`find_browser`.
    timeout : int, optional
        Seconds the browser may take.

    Returns
    -------
    dict
        ``links``, ``broken_links``, ``images``, ``broken_images``, ``ids``, ``duplicate_ids``,
        ``external`` (resources not embedded), ``filter`` (visible claims, mismatches, figures and
        per-paper sections after each filter button), ``papers``, ``math`` (rendered MathML
        formulas), ``raw_tex`` (ids of the sections whose prose -- quotes, captions, headings, list items and
        table cells, not ``<pre>`` -- still shows a ``$`` or a TeX command outside MathML),
        ``mismatch_without_evidence`` (mismatch rows with no evidence link),
        ``print_cut_tables`` (tables wider than an A4 page under the print stylesheet), ``errors``
        (script errors seen by the page) and ``console`` (lines the browser logged as page errors).

    Raises
    ------
    FileNotFoundError
        If no browser is found.
    RuntimeError
        If the browser did not run the injected checks.
    subprocess.TimeoutExpired
        If the browser takes longer than ``timeout``.
    """
    browser = browser or find_browser()
    if browser is None:
        raise FileNotFoundError("no Chromium/Chrome executable found")
    text = Path(html_path).read_text(encoding="utf-8")
    text = text.replace("<head>", "<head>\n" + _HEAD, 1).replace("</body>", _CHECK + "\n</body>", 1)
    with tempfile.TemporaryDirectory(prefix="report-check-") as tmp:
        page = Path(tmp) / "report-check.html"
        page.write_text(text, encoding="utf-8")
        res = _run(
            browser,
            ["--enable-logging=stderr", "--v=0", "--virtual-time-budget=10000", "--dump-dom", page.as_uri()],
            timeout,
        )
    m = re.search(r'<pre id="report-check">(.*?)</pre>', res.stdout, re.S)
    if not m:
        raise RuntimeError(
            f"the browser did not run the checks (exit {res.returncode}): {res.stderr[-2000:]}"
        )
    import html as _html

    result = json.loads(_html.unescape(m.group(1)))
    result["console"] = [
        line
        for line in res.stderr.splitlines()
        if "CONSOLE" in line and ("Uncaught" in line or "ERROR" in line.upper().split("CONSOLE")[0])
    ]
    return result


def screenshot(
    html_path: str | Path,
    png_path: str | Path,
    browser: str | None = None,
    width: int = 1280,
    height: int = 1600,
    timeout: int = 60,
) -> Path:
    """A PNG screenshot of the top ``width`` x ``height`` pixels of the report.

    Parameters
    ----------
    html_path : str or Path
        The report.
    png_path : str or Path
        The PNG to write (parent folders are created).
    browser, timeout
        As for :func:`check_report`.
    width, height : int, optional
        The window size in pixels.

    Returns
    -------
    Path
        The absolute path of the PNG.

    Raises
    ------
    RuntimeError
        If no (or an empty) PNG was written.
    FileNotFoundError, subprocess.TimeoutExpired
        As for :func:`check_report`.
    """
    browser = browser or find_browser()
    if browser is None:
        raise FileNotFoundError("no Chromium/Chrome executable found")
    png_path = Path(png_path).resolve()
    png_path.parent.mkdir(parents=True, exist_ok=True)
    res = _run(
        browser,
        [
            f"--window-size={width},{height}",
            f"--screenshot={png_path}",
            "--virtual-time-budget=5000",
            Path(html_path).resolve().as_uri(),
        ],
        timeout,
    )
    if not png_path.is_file() or png_path.stat().st_size == 0:
        raise RuntimeError(f"no screenshot written (exit {res.returncode}): {res.stderr[-2000:]}")
    return png_path
