"""The peer libraries the tests use when they are on the path: Gymnasium and Stable-Baselines3
(scripts/test.sh puts ../shared/peers/python there when that folder exists)."""

import importlib
import os

import pytest


def import_peer(name):
    """The module `name`, or a skip saying why it cannot be imported. With
    SINAV_REQUIRE_PEERS=1 (scripts/test.sh sets it when it puts the peers on the path) a missing
    peer fails the test instead, so CI cannot skip the real libraries silently."""
    try:
        return importlib.import_module(name)
    except ImportError as e:
        why = f"{name} cannot be imported ({e})"
        if os.environ.get("SINAV_REQUIRE_PEERS") == "1":
            pytest.fail(f"{why}, and SINAV_REQUIRE_PEERS=1")
        pytest.skip(why)
