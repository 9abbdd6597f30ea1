"""Bitmap outline capture: image -> level field -> sub-pixel boundaries -> corners -> fitted outline -> Glyph.

One module per stage (load, binarize, boundary, corners, smooth, fit, structure, place); the options live in
``CaptureOptions``. ``trace.trace_image`` gives a Glyph in font units, ``trace.trace_contours`` contours in
pixels. ``corners`` holds the corner detectors (Sarfraz ch.11) and ``polygon`` polygonal approximation.
"""
