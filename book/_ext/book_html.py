"""HTML details of the book, so that every page loads offline and without console errors.

1. MathJax and the widget manager are served from the book's own _static folder.

`make book` installs them into _vendor (from js/package-lock.json) before the build;
Sphinx copies that folder into the built _static. (It is not itself called _static:
Jupyter Book adds every script under _static to every page.) Where it is missing (no npm on the machine), the book falls back to the
CDN defaults of Sphinx and myst-nb, so it still builds, and says so once.
2. Each inline script appears once per page: sphinx-thebe's configuration script is
   registered twice by the Jupyter Book stack, and the second `const` declaration is
   a console error.
3. The theme gets an explicit default colour mode ("auto"), without which
   pydata-sphinx-theme logs "invalid theme mode" on a first visit.
"""

from pathlib import Path

from sphinx.util import logging

LOGGER = logging.getLogger(__name__)
VENDOR = "_vendor"
LOCAL_MATHJAX = Path(VENDOR) / "mathjax" / "tex-chtml.js"


def _choose_assets(app, config):
    if (Path(app.confdir) / LOCAL_MATHJAX).exists():
        return
    LOGGER.info("offline_assets: _vendor is missing; MathJax and the widget manager come from CDNs")
    config.html_static_path = [p for p in config.html_static_path if p != VENDOR]
    config.mathjax_path = "https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-chtml.js"
    config.nb_ipywidgets_js = {
        "https://cdnjs.cloudflare.com/ajax/libs/require.js/2.3.4/require.min.js": {},
        "https://cdn.jsdelivr.net/npm/@jupyter-widgets/html-manager@1.0.15/dist/embed-amd.js": {},
    }


def _theme_mode(app, config):
    context = dict(config.html_context or {})
    context.setdefault("default_mode", "auto")
    config.html_context = context


def _one_copy_of_each_script(app, pagename, templatename, context, doctree):
    seen, unique = set(), []
    for script in context.get("script_files", []):
        filename = getattr(script, "filename", script) or ""        # None and "" both mean inline
        key = (str(filename), tuple(sorted((k, str(v)) for k, v in getattr(script, "attributes", {}).items())))
        if key not in seen:
            seen.add(key)
            unique.append(script)
    context["script_files"] = unique


def setup(app):
    app.connect("config-inited", _choose_assets, priority=100)
    app.connect("config-inited", _theme_mode, priority=900)
    app.connect("html-page-context", _one_copy_of_each_script, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
