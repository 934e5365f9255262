"""Blocks of the landing design."""
