"""Polygonal approximation of boundaries (Sarfraz ch.12) and the chain codes of its published test shapes."""
