"""A-splines: Bajaj-Xu regular algebraic splines (seed: Bajaj & Xu, "Regular algebraic curve segments
(III)", CAGD 18 (2001); digest 03 with its corrections).

Why a package of its own rather than ``core/splines/aspline``: the scheme is implicit (a net of
Bernstein coefficients in a cell per edge), not a parametric spline of the Sarfraz kind, and the
contour builder in ``core.splines`` dispatches to it like any other segment kind
(``assembly.EXTERNAL_KINDS``); keeping it apart keeps the imports one way (splines -> aspline -> geometry).

Modules:
- ``bernstein`` tensor BB nets; ``cell`` cells and edge data (3.1)-(3.2);
- ``parallelogram`` Thms 4.1-4.4, ``rectangle`` Thms 5.1-5.2, ``families`` the table of the six;
- ``rational`` exact rational Bezier form when min(m, n) = 1; ``implicit`` (2,2) evaluation and the
  subdivision display; ``curve`` the curve protocol (RationalBezier or ImplicitArc);
- ``segment`` SegmentKind.ASPLINE data in the model; ``handles`` the drag handles (the editor's knob,
  app/canvas/shape_handles.py, calls ``handle_position`` / ``set_handle``);
- ``chain`` and ``fit`` error-bounded fitting of polygonal chains (§2), used by core.capture.aspline_fit.
"""

from core.aspline.handles import reversed_segment
from core.model.contour import SegmentKind, register_reverser

# Contour.reversed (core.model) reverses A-spline segments with this: the same curve as a member of the
# reversed edge's family (the model cannot know the families, and must not import this package).
register_reverser(SegmentKind.ASPLINE, reversed_segment)
