"""Shared by the module's tests: the paper scenario, as a file and as a dict."""
import copy
import json

import pytest

PAPER = "scenarios/paper-fig4.json"


def masked(summary):
    """summary.json without its wall-clock fields (names ending in _ms)."""
    if isinstance(summary, dict):
        return {k: masked(v) for k, v in summary.items() if not k.endswith("_ms")}
    if isinstance(summary, list):
        return [masked(v) for v in summary]
    return summary


@pytest.fixture(scope="session")
def _paper_dict():
    with open(PAPER) as f:
        return json.load(f)


@pytest.fixture
def paper_dict(_paper_dict):
    """A fresh copy of scenarios/paper-fig4.json as a dict, to change."""
    return copy.deepcopy(_paper_dict)
