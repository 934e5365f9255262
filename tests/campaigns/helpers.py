"""Worker functions for the campaign tests (importable by worker processes)."""
import time

from neuroadapt.campaigns.execute import run_sample


def raising_for_sample_2(sample: dict) -> dict:
    """The real unit of work, except that sample 2 raises inside it (its record must say so)."""
    if sample["index"] == 2:
        raise RuntimeError("boom in sample 2")
    return run_sample(sample)


def slow_run_sample(sample: dict) -> dict:
    """The real unit of work, half a second slower (so that a test can kill a campaign mid-way)."""
    time.sleep(0.5)
    return run_sample(sample)
