"""Dock panels: the inspector, tracing parameters, text preview."""
