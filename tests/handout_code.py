"""The handout's own code, transcribed literally, as a reference for the tests.

Shared by test_tyre.py (slip_ratio must agree with it on every branch) and
test_exercises.py (a student who types the handout's chain must pass the check).
"""


def handout_slip(Vx, omega, R):
    """Literal transcription of the handout's tyre_forces_eom if/elseif chain (same order)."""
    if Vx > 0 and omega > 0 and abs(Vx) > abs(omega * R):
        sx = (Vx - omega * R) / abs(Vx)
    elif Vx > 0 and omega > 0 and abs(Vx) < abs(omega * R):
        sx = (Vx - omega * R) / abs(omega * R)
    elif Vx < 0 and omega < 0 and abs(Vx) > abs(omega * R):
        sx = (Vx - omega * R) / abs(Vx)
    elif Vx < 0 and omega < 0 and abs(Vx) < abs(omega * R):
        sx = (Vx - omega * R) / abs(omega * R)
    elif Vx > 0 and omega < 0:
        sx = (Vx - omega * R) / abs(Vx)
    elif Vx < 0 and omega > 0:
        sx = (Vx - omega * R) / abs(Vx)
    elif Vx == 0 and omega == 0:
        sx = 0
    elif Vx == omega * R:
        sx = 0
    elif Vx == 0 and omega > 0:
        sx = (Vx - omega * R) / abs(omega * R)
    elif Vx == 0 and omega < 0:
        sx = (Vx - omega * R) / abs(omega * R)
    elif Vx > 0 and omega == 0:
        sx = (Vx - omega * R) / abs(Vx)
    elif Vx < 0 and omega == 0:
        sx = (Vx - omega * R) / abs(Vx)
    else:  # MATLAB would leave sx undefined here
        raise AssertionError(f"no branch for Vx={Vx!r}, omega={omega!r}, R={R!r}")
    return sx
