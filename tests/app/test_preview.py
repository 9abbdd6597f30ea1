"""The text preview: HarfBuzz shaping in the font being edited, updating as the glyphs change."""

from __future__ import annotations

from app.document import FontDocument
from app.preview import PreviewPanel, kerning_fea
from core.model import Font, Glyph


def kerned_font(every_kind) -> Font:
    font = every_kind
    font.add_glyph(Glyph("V", [0x56], 700.0, [c.copy() for c in font.glyphs["A"].contours]))
    font.groups["public.kern1.A"] = ["A"]
    font.kerning[("public.kern1.A", "V")] = -120
    return font


def test_typed_text_is_shaped_with_kerning_and_drawn(qtbot, every_kind):
    doc = FontDocument(kerned_font(every_kind))
    panel = PreviewPanel(doc)
    qtbot.addWidget(panel)
    panel.show()
    panel.field.clear()
    qtbot.keyClicks(panel.field, "AVx")
    assert panel.line.text == "AVx"
    shaped = doc.shaper.shape(panel.line.text)
    assert [g[0] for g in shaped] == ["A", "V", ".notdef"]
    assert [g[3] for g in shaped][:2] == [800 - 120, 700]
    image = panel.line.grab().toImage()
    dark = sum(image.pixelColor(x, image.height() // 2).lightness() < 100 for x in range(image.width()))
    assert dark > 10


def test_preview_follows_edits(qtbot, glyph_window, ui):
    doc = glyph_window.doc
    line = glyph_window.preview.line
    assert line.text.count("A") == 2  # the glyph in context
    glyph_window.inspector.width_box.setValue(900)
    assert doc.shaper.shape("A")[0][3] == 900
    before = line.grab().toImage()
    ui.drag(glyph_window.canvas, (100, 400), (100, 700))
    qtbot.waitUntil(lambda: line.grab().toImage() != before, timeout=2000)


def test_kerning_groups_become_feature_classes(every_kind):
    fea = kerning_fea(kerned_font(every_kind))
    assert "@public.kern1.A = [A];" in fea and "pos @public.kern1.A V -120;" in fea
