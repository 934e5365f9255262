"""Blocks of the manipulator design."""
