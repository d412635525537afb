"""A check cannot be poisoned (issue 31, item 3): a function that writes into its input z,
even after making it writable again, is told so, and changes nothing for later checks."""

from __future__ import annotations

import numpy as np
import pytest

from vdlab.exercises import check


def right_pendulum_eom(t, z, g, L, b, m):
    return np.array([z[1], -(g / L) * np.sin(z[0]) - b / (m * L**2) * z[1]])


def writes_into_z(t, z, g, L, b, m):
    """Right values, then numpy's "read-only" error worked around and z overwritten."""
    out = right_pendulum_eom(t, z, g, L, b, m)
    z.setflags(write=True)
    z[0] = 99.0
    return out


def clamps_speed(t, z, m, J, R, B, C, D, T):  # noqa: ARG001 (only the write matters here)
    z.setflags(write=True)
    if z[1] < 0:
        z[1] = 0.0
    return np.zeros(3)


@pytest.mark.timeout(120)
def test_a_write_into_z_is_named_and_a_right_function_still_passes_afterwards():
    first = check("pendulum_eom", writes_into_z)
    assert not first.passed
    assert "wrote into its input z" in first.message and "setflags" in first.message, \
        first.message
    for _ in range(2):  # the samples are as they were: the right function passes, twice
        assert check("pendulum_eom", right_pendulum_eom).passed
    # a right function that passed, then one that writes: still named, still no harm
    assert not check("pendulum_eom", writes_into_z).passed
    assert check("pendulum_eom", right_pendulum_eom).passed


@pytest.mark.timeout(120)
def test_a_write_into_the_tyre_state_is_named_as_a_write():
    result = check("tyre_forces_eom", clamps_speed)
    assert not result.passed
    assert "wrote into its input z" in result.message, result.message
