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


GLUE_RECORD = "application/papermill.record/text/plain"
# A number in a glue record's text: its mantissa's digits, then any exponent.
NUMBER = re.compile(r"(?<![\w.])[-+]?(\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?")


def significant_digits(mantissa):
    """How many significant digits a number's text carries: '270.2365' has 7, '0.0012'
    has 2, '1200' has 2 (an integer's trailing zeros carry no digits of the arithmetic)."""
    digits = mantissa.replace(".", "").lstrip("0")
    return len(digits if "." in mantissa else digits.rstrip("0"))


def fragile_glue_records(path):
    """(cell index, glue key, stored text) of each glue record of ``path`` that holds a
    number with more significant digits than cubesat_thermal.prose allows."""
    from cubesat_thermal.prose import MAX_DIGITS

    found = []
    for index, cell in enumerate(_cells(path)):
        for out in cell.get("outputs", []):
            text = "".join(out.get("data", {}).get(GLUE_RECORD, ""))
            if any(significant_digits(m.group(1)) > MAX_DIGITS for m in NUMBER.finditer(text)):
                found.append((index, out["metadata"]["scrapbook"]["name"], text))
    return found


def test_significant_digits_reads_a_number_as_stored():
    assert [significant_digits(s) for s in ("270.2365", "0.0012", "1200", "1.518174031", "7.")] == [7, 2, 2, 10, 1]


def test_fragile_glue_records_finds_a_long_number(tmp_path):
    """The check fails on a record like those that broke nbval on another CPU."""
    record = {"output_type": "display_data", "metadata": {"scrapbook": {"name": "ch99-t0"}},
              "data": {GLUE_RECORD: "270.2365017602743"}}
    short = {**record, "metadata": {"scrapbook": {"name": "ch99-q0"}}, "data": {GLUE_RECORD: "15.9162"}}
    notebook = {"cells": [{"cell_type": "markdown", "source": ["# T"]},
                          {"cell_type": "code", "source": ["x"], "outputs": [short, record]}]}
    path = tmp_path / "99-example.ipynb"
    path.write_text(json.dumps(notebook))
    assert fragile_glue_records(path) == [(1, "ch99-t0", "270.2365017602743")]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_glue_records_hold_at_most_seven_significant_digits(path):
    """A glued number with more digits than the model defends holds the last bits of this
    machine's arithmetic, and nbval fails on a machine whose kernels differ: glue through
    cubesat_thermal.prose.glue, and a rounding-level quantity through prose.below."""
    fragile = fragile_glue_records(path)
    assert not fragile, f"{path.name}: glue records with more than 7 significant digits: " + "; ".join(
        f"cell {i}, {key} = {text}" for i, key, text in fragile)
