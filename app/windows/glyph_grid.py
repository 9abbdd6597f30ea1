"""The font overview: one cell per glyph with its outline, name and unicode, in glyph order.

A QListView in icon mode over a list model of glyph names; the delegate paints each visible cell
from a per-glyph path cache, so a font of hundreds of glyphs shows at once and an edit redraws one cell.
"""

from __future__ import annotations

from PyQt6.QtCore import QAbstractListModel, QModelIndex, QRect, QSize, Qt, pyqtSignal
from PyQt6.QtGui import QColor, QPainter, QPalette
from PyQt6.QtWidgets import QAbstractItemView, QListView, QStyle, QStyledItemDelegate, QStyleOptionViewItem

from app.document import FontDocument

CELL = QSize(80, 96)
LABEL_HEIGHT = 28


class GlyphListModel(QAbstractListModel):
    """Glyph names in glyph order; refreshed when the document's glyph list changes."""

    def __init__(self, doc: FontDocument) -> None:
        super().__init__()
        self.doc = doc
        self.names = doc.glyph_names()
        doc.glyphListChanged.connect(self.refresh)
        doc.glyphChanged.connect(self._glyph_changed)

    def refresh(self) -> None:
        self.beginResetModel()
        self.names = self.doc.glyph_names()
        self.endResetModel()

    def _glyph_changed(self, name: str) -> None:
        if name in self.doc.font.glyphs and name in self.names:
            index = self.index(self.names.index(name))
            self.dataChanged.emit(index, index)

    def rowCount(self, parent: QModelIndex = QModelIndex()) -> int:  # noqa: B008 (Qt signature)
        return 0 if parent.isValid() else len(self.names)

    def data(self, index: QModelIndex, role: int = Qt.ItemDataRole.DisplayRole):
        if not index.isValid():
            return None
        name = self.names[index.row()]
        if role in (Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.ToolTipRole):
            return name
        return None


def unicode_label(codes: list[int]) -> str:
    return f"U+{codes[0]:04X}" if codes else ""


class GlyphCellDelegate(QStyledItemDelegate):
    """Paints a glyph cell: the outline scaled to the font's em box over a name and unicode label."""

    def __init__(self, doc: FontDocument, outlines, parent=None) -> None:
        super().__init__(parent)
        self.doc = doc
        self.outlines = outlines

    def sizeHint(self, option: QStyleOptionViewItem, index: QModelIndex) -> QSize:
        return CELL

    def paint(self, painter: QPainter, option: QStyleOptionViewItem, index: QModelIndex) -> None:
        name = index.data()
        glyph = self.doc.font.glyphs.get(name)
        if glyph is None:
            return
        rect: QRect = option.rect.adjusted(1, 1, -1, -1)
        palette = option.palette
        selected = bool(option.state & QStyle.StateFlag.State_Selected)
        painter.save()
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        painter.fillRect(rect, palette.color(QPalette.ColorRole.Base))
        painter.setPen(palette.color(QPalette.ColorRole.Mid))
        painter.drawRect(rect)
        label = QRect(rect.left(), rect.bottom() - LABEL_HEIGHT, rect.width(), LABEL_HEIGHT)
        painter.fillRect(
            label, palette.color(QPalette.ColorRole.Highlight) if selected else QColor(0, 0, 0, 18)
        )
        self._paint_outline(
            painter, QRect(rect.left(), rect.top(), rect.width(), rect.height() - LABEL_HEIGHT), name
        )
        text_color = palette.color(
            QPalette.ColorRole.HighlightedText if selected else QPalette.ColorRole.Text
        )
        painter.setPen(text_color)
        font = painter.font()
        font.setPointSizeF(7.5)
        painter.setFont(font)
        metrics = painter.fontMetrics()
        top = QRect(label.left() + 2, label.top() + 1, label.width() - 4, LABEL_HEIGHT // 2)
        bottom = top.translated(0, LABEL_HEIGHT // 2 - 2)
        painter.drawText(
            top,
            Qt.AlignmentFlag.AlignCenter,
            metrics.elidedText(name, Qt.TextElideMode.ElideMiddle, top.width()),
        )
        painter.drawText(bottom, Qt.AlignmentFlag.AlignCenter, unicode_label(glyph.unicodes))
        painter.restore()

    def _paint_outline(self, painter: QPainter, box: QRect, name: str) -> None:
        """Scale the font's em (descender to ascender) into the box, centred on the advance width."""
        info = self.doc.font.info
        glyph = self.doc.font.glyphs[name]
        path = self.outlines.path(name)
        if path.isEmpty():
            return
        em = max(info.ascender - info.descender, 1.0)
        scale = (box.height() - 6) / em
        width = glyph.width if glyph.width > 0 else path.boundingRect().right()
        painter.save()
        painter.translate(box.center().x() - width * scale / 2, box.top() + 3 + info.ascender * scale)
        painter.scale(scale, -scale)
        painter.setPen(Qt.PenStyle.NoPen)
        painter.setBrush(QColor(20, 20, 20))
        painter.drawPath(path)
        painter.restore()


class GlyphGrid(QListView):
    """The grid of glyph cells. Emits glyphActivated(name) on double-click or Return."""

    glyphActivated = pyqtSignal(str)

    def __init__(self, doc: FontDocument, outlines, parent=None) -> None:
        super().__init__(parent)
        self.doc = doc
        self.setViewMode(QListView.ViewMode.IconMode)
        self.setResizeMode(QListView.ResizeMode.Adjust)
        self.setMovement(QListView.Movement.Static)
        self.setUniformItemSizes(True)
        self.setSpacing(0)
        self.setGridSize(CELL)
        self.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.setModel(GlyphListModel(doc))
        self.setItemDelegate(GlyphCellDelegate(doc, outlines, self))
        self.doubleClicked.connect(lambda index: self.glyphActivated.emit(index.data()))

    def keyPressEvent(self, event) -> None:
        if event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter) and self.currentIndex().isValid():
            self.glyphActivated.emit(self.currentIndex().data())
            return
        super().keyPressEvent(event)

    def selected_names(self) -> list[str]:
        rows = sorted(i.row() for i in self.selectionModel().selectedIndexes())
        return [self.model().names[r] for r in rows]

    def select_name(self, name: str) -> None:
        names = self.model().names
        if name in names:
            self.setCurrentIndex(self.model().index(names.index(name)))
