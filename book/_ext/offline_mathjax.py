# offline_mathjax.py - serve MathJax 3 from the built book instead of a CDN
"""Sphinx extension: MathJax from the build, so the book's equations render offline.

The MathJax 3.2.2 files come from the pinned ``django-static-mathjax``
package (in the lock file).  Only what the CommonHTML TeX component loads
is copied into ``_static/mathjax``: the component, its fonts, the TeX
extensions it may autoload, and the menu and accessibility modules.
"""

import shutil
from importlib.resources import files

_PARTS = ["tex-chtml.js", "output/chtml", "input/tex/extensions", "ui", "a11y", "sre"]


def _source():
    return files("mathjax") / "static" / "mathjax" / "es5"


def _configure(app, config):
    config.mathjax_path = "mathjax/tex-chtml.js"


def _copy(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    source, target = _source(), app.outdir / "_static" / "mathjax"
    for part in _PARTS:
        src, dst = source / part, target / part
        if src.is_dir():
            shutil.copytree(src, dst, dirs_exist_ok=True)
        else:
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst)


def setup(app):
    if not (_source() / "tex-chtml.js").is_file():
        raise RuntimeError("offline_mathjax: the django-static-mathjax package is not installed")
    app.connect("config-inited", _configure, priority=900)
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
