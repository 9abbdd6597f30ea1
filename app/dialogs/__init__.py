"""Dialogs: font info, export, batch image import."""
