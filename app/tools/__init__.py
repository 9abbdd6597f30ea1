"""Editing tools, one class per tool, receiving canvas events."""
