"""Tamaas' elastic-plastic volume solver as the project calls it (runin.epic), the peer of the
rough indentation (Appendix B): on a smooth elastic half-space it meets Hertz."""
import math

import numpy as np
import pytest
from runin import analytic, epic


def test_an_elastic_sphere_on_a_smooth_cell_meets_hertz():
    """A rigid sphere R = 5 mm at 1 N on aluminium (E 75.2 GPa, nu 0.34) with a yield stress
    that is never reached, on a periodic cell of 64^2 cells 5 um wide (the contact radius is
    seven of them): the contact radius sqrt(A / pi) within 2 % and the largest pressure
    within 1 % of Hertz (Johnson 1985, eq. 4.22-4.23), the force met to 1e-4."""
    result = epic.indent(np.zeros((64, 64)), 0.005, 5.0, 1.0, 75200.0, 0.34, 1e9, 0.0, 4, 0.05, 1, 1)
    step = result["steps"].iloc[0]
    hertz = analytic.hertz_point(1.0, 5.0, analytic.contact_modulus(75200.0, 0.34))
    assert math.sqrt(step["real_contact_area_mm2"] / math.pi) == pytest.approx(hertz.radius, rel=0.02)
    assert step["max_pressure_MPa"] == pytest.approx(hertz.max_pressure, rel=0.01)
    assert step["normal_force_N"] == pytest.approx(1.0, rel=1e-4)
    assert result["residual"]["sinking_um"].abs().max() < 1e-9
