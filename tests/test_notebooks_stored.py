"""The chapter notebooks as stored: executed, titled, free of errors and of run-dependent text.

nbval re-executes each notebook and compares text outputs with the stored ones; that
only checks something if the notebook was stored executed. These checks make a
notebook committed without outputs, or with an error, fail `make test`.
"""

import json
import pathlib
import re

import pytest

NOTEBOOKS = sorted(p for p in (pathlib.Path(__file__).parents[1] / "notebooks").glob("*.ipynb"))


def _cells(path):
    return json.loads(path.read_text())["cells"]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_is_stored_executed_and_clean(path):
    cells = _cells(path)
    first = next(c for c in cells if c["cell_type"] == "markdown")
    assert "".join(first["source"]).lstrip().startswith("# "), "first markdown cell must start with '# Title'"
    code = [c for c in cells if c["cell_type"] == "code" and "".join(c["source"]).strip()]
    assert code, "a chapter notebook runs the library"
    unrun = [i for i, c in enumerate(code) if c.get("execution_count") is None]
    assert not unrun, f"code cells stored without running: {unrun}"
    counts = [c["execution_count"] for c in code]
    assert counts == sorted(counts), "cells were stored run out of order"
    for c in code:
        for out in c.get("outputs", []):
            assert out.get("output_type") != "error", "an error output is stored"
            text = json.dumps(out)
            assert not re.search(r" at 0x[0-9a-f]{6,}", text), "a memory address is stored (end plot cells with ';')"
        source = "".join(c["source"])
        assert not re.search(r"sys\.path\.(insert|append)", source), "import the installed package, not sys.path"
