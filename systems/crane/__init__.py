"""Blocks of the crane design."""
