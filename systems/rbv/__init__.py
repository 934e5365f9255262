"""Blocks of the rbv design."""
