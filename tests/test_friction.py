"""Coulomb friction with stick and slip (freefem/include/friction.idp) on Cattaneo's partial
slip of a cylinder (runin.solver_checks.cattaneo): the stick zone against the closed form,
full sliding at Q = mu P, and no sticking node beyond the friction cone."""
import math

import pandas as pd
from runin import solver_checks


def test_cattaneo_stick_zone_within_a_node_of_the_closed_form(tmp_path):
    """At 20 elements per half width (the model check runs 40): c/a within one P2 node
    spacing, 1/40, of sqrt(1 - Q/(mu P)) at Q/(mu P) of about 0.3 and 0.7."""
    rows = solver_checks.cattaneo(tmp_path, elements_per_a=20)
    partial = [row for row in rows if row["quantity"].startswith("stick half width")]
    assert len(partial) == 2
    for row in partial:
        assert abs(row["pipeline"] - row["reference"]) <= 1.0 / 40, row
    ratios = [float(row["quantity"].split("= ")[1]) for row in partial]
    assert abs(ratios[0] - 0.3) < 0.03 and abs(ratios[1] - 0.7) < 0.03
    steps = pd.read_csv(tmp_path / "steps.tsv", sep="\t")
    loaded = steps.iloc[5:]  # the tangential steps, at the full normal force
    assert ((loaded["force"] - solver_checks.CATTANEO_P).abs() <= 1e-8 * solver_checks.CATTANEO_P).all()
    assert loaded["tangential_force"].is_monotonic_increasing
    assert loaded["stick_dofs"].is_monotonic_decreasing and loaded["stick_dofs"].iloc[-1] == 0
    full = loaded["tangential_force"].iloc[-1] / (solver_checks.CATTANEO_MU * solver_checks.CATTANEO_P)
    assert math.isclose(full, 1.0, rel_tol=1e-9)
    assert (steps["friction_violation"] <= 1e-9).all()
