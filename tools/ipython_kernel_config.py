# ipython_kernel_config.py - the IPython kernel's configuration in the project's .venv
# The Makefile copies this file to .venv/etc/ipython/, where every kernel of the venv reads it
# (the book's build, nbval, `make lab`).
c = get_config()  # noqa: F821 (IPython's config loader provides get_config)

# Figures as PNG at twice their displayed size, the displayed size kept in the output's metadata:
# sharp on high-density screens, and the book's <img> gets the width and height of the 1x figure.
c.InlineBackend.figure_formats = {"retina"}
