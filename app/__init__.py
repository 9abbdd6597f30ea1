"""Glyphsmith desktop editor (PyQt6). Imports core; core never imports this package."""
