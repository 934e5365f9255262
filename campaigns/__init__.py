"""Campaigns: sweeps and Monte Carlo over scenarios (docs/campaigns.md)."""
