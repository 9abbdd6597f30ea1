"""Binary font export: OTF (CFF), TTF (glyf) and WOFF2 built with fontTools, and outline checks."""

from core.io.export.build import DEFAULT_MAX_ERROR, FORMATS, BuildReport, build_font, compile_font, format_for

__all__ = ["DEFAULT_MAX_ERROR", "FORMATS", "BuildReport", "build_font", "compile_font", "format_for"]
