"""Bundled knot files (package data)."""
