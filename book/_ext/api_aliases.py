# api_aliases.py - resolve optaccel's top-level re-exports in cross-references
"""Sphinx extension: ``optaccel.plan`` refers to ``optaccel.planner.plan``.

The API page documents each object in the module that defines it; users
(and the docstrings) name the top-level re-exports.  On a missing Python
reference to a name in ``optaccel.__all__`` -- written ``optaccel.plan`` or,
inside optaccel's docstrings, plain ``plan`` -- this retries the reference
with the defining module's path.
"""

import importlib


def _resolve(app, env, node, contnode):
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "")
    name = target.removeprefix("optaccel.")
    if "." in name:
        return None
    package = importlib.import_module("optaccel")
    if name not in getattr(package, "__all__", ()):
        return None
    qualified = f"{getattr(package, name).__module__}.{name}"
    if qualified == target:
        return None
    domain = env.get_domain("py")
    return domain.resolve_xref(env, node.get("refdoc"), app.builder, node.get("reftype"),
                               qualified, node, contnode)


def setup(app):
    app.connect("missing-reference", _resolve)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
