"""Bitmap outline capture: image -> level field -> sub-pixel boundaries -> corners -> fitted outline -> Glyph.

One module per stage (load, binarize, boundary, twoscale corners, smooth, fit, structure, place); the options
live in ``CaptureOptions``. ``trace_image`` gives a Glyph in font units, ``trace_contours``
contours in pixels.
"""
