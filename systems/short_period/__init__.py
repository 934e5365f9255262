"""Blocks of the short_period design."""
