"""Blocks of the helicopter design."""
