"""The model is plain data: its data modules import nothing from Glyphsmith's geometry, spline or A-spline
packages, not even lazily inside a function; kinds defined elsewhere plug in through registries."""

import ast
from pathlib import Path

import pytest

import core.aspline  # noqa: F401  (registers the A-spline reverser)
from core.model import Contour, Node, Segment, SegmentKind
from core.model.contour import SEGMENT_REVERSERS

MODEL = Path(__file__).resolve().parents[2] / "core" / "model"
# pens.py is the model's bridge to fontTools pens and, by contract, draws spline kinds through core.splines.
DATA_MODULES = ["__init__.py", "contour.py", "font.py", "glyph.py"]


def imported_modules(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


@pytest.mark.parametrize("module", DATA_MODULES)
def test_model_data_modules_import_only_the_model(module):
    outside = {
        m for m in imported_modules(MODEL / module) if m.startswith("core") and not m.startswith("core.model")
    }
    assert not outside


def test_a_kind_without_a_reverser_is_an_error_not_a_wrong_curve(monkeypatch):
    contour = Contour(
        [Node(0, 0), Node(100, 0)], [Segment(SegmentKind.ASPLINE, [(30, 20), (70, 20)])], closed=False
    )
    monkeypatch.delitem(SEGMENT_REVERSERS, SegmentKind.ASPLINE)
    with pytest.raises(ValueError, match="no reverser registered for aspline"):
        contour.reversed()
