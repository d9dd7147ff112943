# page_fixes.py - work-arounds for known upstream issues in the built pages
"""Sphinx extension: two fixes for console errors of the pinned theme stack.

* sphinx-thebe registers its inline configuration script (``const
  THEBE_JS_URL = ...``) in a way that Sphinx 7 emits twice, and the second
  ``const`` declaration is a SyntaxError in the browser console.  Inline
  scripts with identical bodies are dropped after their first occurrence.
* pydata-sphinx-theme logs "Got invalid theme mode" on a first visit when
  the template variable ``default_mode`` is empty, as jupyter-book leaves
  it; it is set to ``"auto"`` (follow the reader's system setting).
"""


def _dedupe(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, kept = set(), []
    for script in scripts:
        filename = getattr(script, "filename", script) or None  # inline: None or ""
        body = getattr(script, "attributes", {}).get("body")
        key = (filename, body)
        if key in seen:
            continue
        seen.add(key)
        kept.append(script)
    context["script_files"] = kept


def _theme_mode(app, config):
    config.html_context.setdefault("default_mode", "auto")


def setup(app):
    app.connect("config-inited", _theme_mode)
    app.connect("html-page-context", _dedupe, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
