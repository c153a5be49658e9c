"""Tabulated shapes: a counterface and a body top given as x-z tables solve like their
analytic originals; bad tables are named in the error."""
import copy

import numpy as np
import pandas as pd
import pytest
from conftest import MINIMAL_SCENARIO
from runin import checks, histories
from runin import scenario as scn
from runin.resolve import resolve


def solve(raw, workdir):
    return histories.peak_rows(checks.solved_history("profile_case", raw, workdir)[2]).iloc[-1]


def write_profile(path, x, z):
    pd.DataFrame({"x_mm": x, "z_mm": z}).to_csv(path, index=False)
    return str(path)


def test_tabulated_pin_top_equals_the_spherical_cap(tmp_path):
    R = 0.794
    raw = {"model": "static_contact", "dimension": "axisymmetric",
           "geometry": {"kind": "pin_on_flat", "radius": f"{R} mm"},
           "material": {"E": "304 GPa", "nu": 0.24}, "load": {"normal_force": "200 mN"}}
    analytic = solve(raw, tmp_path / "analytic")
    x = np.linspace(0.0, 0.4, 4001)
    raw["geometry"]["body_profile"] = write_profile(tmp_path / "body.csv", x, -(R - np.sqrt(R**2 - x**2)))
    tabulated = solve(raw, tmp_path / "table")
    assert tabulated["max_pressure_MPa"] == pytest.approx(analytic["max_pressure_MPa"], rel=2e-3)
    assert tabulated["contact_radius_mm"] == pytest.approx(analytic["contact_radius_mm"], rel=5e-3)


@pytest.mark.parametrize("content, expected", [
    (None, "readable CSV"),
    ("", "readable CSV"),
    ("x,z\n0,0\n1,1\n", "x_mm, z_mm"),
    ("x_mm,z_mm\n0,0\n", "two rows"),
    ("x_mm,z_mm\n0,0\n0,1\n", "increasing"),
    ("x_mm,z_mm\n0,a\n1,b\n", "numbers"),
])
def test_bad_profile_file_names_the_key(tmp_path, content, expected):
    path = tmp_path / "profile.csv"
    if content is not None:
        path.write_text(content)
    raw = copy.deepcopy(MINIMAL_SCENARIO)
    raw["geometry"]["counterface_profile"] = str(path)
    with pytest.raises(scn.ScenarioError) as error:
        resolve("profile_case", raw)
    assert "geometry.counterface_profile" in str(error.value) and expected in str(error.value)
