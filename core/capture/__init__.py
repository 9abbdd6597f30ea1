"""Bitmap outline capture: boundary tracing, corner detection, polygonal approximation and curve fitting."""
