"""The static contact pipeline against closed forms and the thesis (chapter 3)."""

from dataclasses import replace

import meshio
import numpy as np
import pandas as pd
import pytest
import yaml
from runin import analytic, histories, validation
from runin.resolve import load_resolved, resolve

CONTRACT_HISTORY = {"step", "pass", "interference_um", "max_pressure_MPa", "mean_pressure_MPa",
                    "max_von_mises_MPa", "max_equivalent_plastic_strain", "residual_depth_um"}


def _exact_contact(metrics):
    assert metrics["max_penetration_ratio"] < 1e-3
    assert metrics["max_force_balance_error"] < 1e-6


# ------------------------------------------------------------------ default mesh (full)

def test_hertz_line_at_default_mesh_meets_its_published_tolerances(full_results):
    full_results.assert_rows_pass("ch3_hertz_line", 2)
    m = full_results.metrics("ch3_hertz_line")
    assert m["hertz_max_pressure_MPa"] == pytest.approx(375.2, rel=1e-3)
    _exact_contact(m)


def test_mesh_study_covers_thesis_sizes_and_converges(full_results):
    table = pd.read_csv(full_results.path("ch3_hertz_line", "mesh_study.csv"))
    assert {"0.5 R", "0.1 R", "0.05 R", "0.01 R", "0.005 R", "b/40"} <= set(table["label"])
    by_label = table.set_index("label")
    assert abs(by_label.loc["0.5 R", "max_pressure_error"]) > 0.05  # the thesis: above 5 %
    for label in ("b/10", "b/20", "b/40"):
        assert abs(by_label.loc[label, "max_pressure_error"]) < 0.01
        assert abs(by_label.loc[label, "contact_size_error"]) < 0.01
    assert full_results.path("ch3_hertz_line", "mesh_study.png").stat().st_size > 10_000


@pytest.mark.parametrize("name", ["val_sphere_on_flat", "val_pin_on_flat"])
def test_axisymmetric_hertz_meets_its_published_tolerances(full_results, name):
    full_results.assert_rows_pass(name, 2)
    _exact_contact(full_results.metrics(name))


def test_3d_hertz_meets_its_published_tolerances(full_results):
    """The 3D solver (a quarter block of P1 tetrahedra): p0 and a of a Hertz fit of its nodal
    pressures, and the contact edge on the x axis (the table's rows); the raw nodal maximum,
    which no row claims, scatters more."""
    full_results.assert_rows_pass("val_sphere_on_flat_3d", 3)
    m = full_results.metrics("val_sphere_on_flat_3d")
    assert abs(m["max_pressure_error"]) < 0.06
    _exact_contact(m)
    mesh = meshio.read(sorted(full_results.path("val_sphere_on_flat_3d", "fields").glob("*.vtu"))[0])
    assert "tetra" in mesh.cells_dict and mesh.point_data["displacement"].shape[1] == 3
    assert np.abs(mesh.point_data["displacement"][:, 2]).max() > 0


def test_first_yield_of_the_line_contact_matches_green(full_results):
    full_results.assert_rows_pass("ch3_critical_line", 2)
    m = full_results.metrics("ch3_critical_line")
    assert m["critical_interference_um"] == pytest.approx(1.985, rel=2e-3)
    assert m["interference_um"] > 0  # the FE approach of this block, reported beside eq. 3.1
    _exact_contact(m)


def test_force_and_displacement_control_leave_the_same_residual_depth(full_results):
    full_results.assert_rows_pass("ch3_repeated_static", 1)


def test_elastic_plastic_sphere_follows_kogut_etsion(full_results):
    table = pd.read_csv(full_results.path("val_kogut_etsion", "sweep_validation.csv"))
    assert sorted(table["interference_ratio"].round(6)) == [1, 2, 5, 10, 20, 50]
    assert table["force_error"].abs().max() < validation.KOGUT_ETSION_TOLERANCE, table[["interference_ratio",
                                                                                       "force_error"]]
    full_results.assert_rows_pass("val_kogut_etsion", 6)


def test_full_hemisphere_follows_jackson_green_into_the_fully_plastic_regime(full_results):
    table = pd.read_csv(full_results.path("val_jackson_green", "sweep_validation.csv"))
    assert sorted(table["interference_ratio"].round(6)) == [10, 50, 150]
    assert table["jackson_green_force_error"].abs().max() < validation.JACKSON_GREEN_TOLERANCE
    fitted = table[table["interference_ratio"] <= 110]  # Kogut & Etsion's fit, the other reference
    assert len(fitted) == 2 and fitted["force_error"].abs().max() < validation.KOGUT_ETSION_TOLERANCE
    m = full_results.metrics("val_jackson_green__load.interference_ratio-150")
    assert 2.5 < m["mean_pressure_MPa"] / m["yield_stress_MPa"] < 3.0  # fully plastic: about 2.8 (Kogut & Etsion)
    assert m["jackson_green_interference_ratio"] == pytest.approx(150.0, rel=2e-3)
    _exact_contact(m)
    full_results.assert_rows_pass("val_jackson_green", 5)


# ------------------------------------------------------------------ quick profile

def test_repeated_static_contact_piles_up_and_settles(quick_results):
    m = quick_results.metrics("ch3_repeated_static")
    assert m["cycles"] == 5
    assert m["pile_up_um"] > 0.02 * m["residual_depth_um"] > 0
    assert abs(m["residual_depth_change_cycle_3_to_5"]) < 0.01
    assert m["running_in_end"] is not None and m["running_in_end"] <= 3
    assert m["interference_ratio"] == pytest.approx(9.0, rel=1e-9)
    _exact_contact(m)


def test_plastic_stress_never_exceeds_the_yield_curve(quick_results):
    history = pd.read_csv(quick_results.path("ch3_repeated_static", "history.csv"))
    strains, stresses = [0.0, 0.01, 0.05, 0.2], [270.0, 290.0, 310.0, 330.0]
    bound = np.interp(history["max_equivalent_plastic_strain"], strains, stresses)
    assert (history["max_von_mises_MPa"] <= bound * (1 + 1e-6)).all()
    assert (history["max_equivalent_plastic_strain"].diff().dropna() >= 0).all()


def test_outputs_follow_the_contract(quick_results):
    for name in ("ch3_hertz_line", "ch3_repeated_static", "user_minimal"):
        history = pd.read_csv(quick_results.path(name, "history.csv"))
        assert CONTRACT_HISTORY | {"normal_force_N_per_mm", "contact_half_width_mm"} <= set(history.columns)
        assert history.iloc[0]["step"] == 0 and history.iloc[0]["normal_force_N_per_mm"] == 0
        profiles = pd.read_csv(quick_results.path(name, "profiles.csv"))
        assert {"step", "pass", "x_mm", "z_um"} <= set(profiles.columns) and 0 in set(profiles["step"])
        pressure = pd.read_csv(quick_results.path(name, "pressure.csv"))
        assert {"step", "x_mm", "p_MPa"} <= set(pressure.columns)
        summary = quick_results.summary(name)
        assert {"total", "freefem", "meshing", "solves"} <= set(summary["runtime_s"])
        assert summary["runtime_s"]["freefem"] > 0 and summary["runtime_s"]["solves"] >= 1
        for plot in ("pressure", "history", "profiles", "stress_depth"):
            assert quick_results.path(name, f"{plot}.png").stat().st_size > 10_000
        vtu = sorted(quick_results.path(name, "fields").glob("*.vtu"))
        assert vtu
        mesh = meshio.read(vtu[0])
        assert {"displacement", "contact_pressure"} <= set(mesh.point_data)
        assert {"von_mises", "equivalent_plastic_strain"} <= set(mesh.cell_data)


def test_minimal_user_scenario_runs_on_derived_defaults(quick_results):
    resolved = yaml.safe_load(quick_results.path("user_minimal", "resolved.yaml").read_text())
    assert resolved["profile"] == "quick"
    assert {"contact_size", "far_size", "zone_half_width"} <= set(resolved["scenario"]["mesh"])
    assert {"width", "depth"} <= set(resolved["scenario"]["geometry"])
    assert resolved["versions"]["freefem"] != "unknown"
    m = quick_results.metrics("user_minimal")
    E_star = analytic.contact_modulus(210e3, 0.3)
    assert m["max_pressure_MPa"] == pytest.approx(analytic.hertz_line(50.0, 2.0, E_star, 0.3).max_pressure, rel=0.01)


@pytest.mark.slow
def test_a_3d_pin_is_the_full_hemisphere_and_meets_hertz(tmp_path):
    """A 3D pin_on_flat meshes the quarter of the full hemisphere (runin.meshing.build_hemisphere_mesh):
    elastic on a rigid flat, its fitted p0 and contact radius within 3 % of Hertz on the quick
    profile's coarse mesh (val_sphere_on_flat_3d holds the full profile's 3D solve to its
    published tolerance)."""
    from conftest import _checked_run
    extra = tmp_path / "extra.yaml"
    extra.write_text(yaml.safe_dump({"scenarios": {"hemisphere_3d": {
        "model": "static_contact", "dimension": "3d", "geometry": {"kind": "pin_on_flat", "radius": "1 mm"},
        "material": {"E": "200 GPa", "nu": 0.3}, "load": {"normal_force": "10 N"}}}}))
    results = _checked_run(tmp_path, ["hemisphere_3d"], "quick", extra, bitwise=False)
    _, case, _ = load_resolved(results.path("hemisphere_3d", "resolved.yaml"))
    assert case["geometry"]["width"] == case["geometry"]["depth"] == case["geometry"]["radius"] == 1.0
    m = results.metrics("hemisphere_3d")
    assert m["fitted_max_pressure_MPa"] == pytest.approx(m["hertz_max_pressure_MPa"], rel=0.03)
    assert m["fitted_contact_radius_mm"] == pytest.approx(m["hertz_contact_radius_mm"], rel=0.03)
    _exact_contact(m)


def test_validation_table_lists_every_comparison_and_all_pass(full_results):
    table = pd.read_csv(full_results.folder / "validation.csv")
    assert {"scenario", "quantity", "pipeline", "reference", "source", "error", "tolerance", "pass"} <= set(table.columns)
    checks = pd.read_csv(full_results.folder / "model_checks.csv")
    # Hertz line, sphere (2D, 3D), pin, first yield, the two controls, Kogut-Etsion, the full
    # hemisphere (Jackson-Green, Kogut-Etsion), the model checks
    assert len(table) == 2 + 2 + 3 + 2 + 2 + 1 + 6 + 5 + len(checks)
    assert table["pass"].all(), table[~table["pass"]]
    assert (full_results.folder / "validation.html").stat().st_size > 1000


@pytest.mark.parametrize("dimension", ["axisymmetric", "plane_strain", pytest.param("3d", marks=pytest.mark.slow)])
def test_the_forces_and_the_tangent_from_the_strain_matrices_are_the_assembled_ones(tmp_path, dimension):
    """The solver takes its internal forces from the stresses at the quadrature points through
    the strain matrices (kinematics includes, STRESSFORCES), and its plastic tangent from the
    stiffness plus B' dD B at the yielding points (plugin plasticTangent); with -checkForces 1
    and -checkTangent 1 it also assembles both integrals, and they agree to round-off, on a
    sphere indented to 5 omega_c (hoop strains in axisymmetry, plane strain, P1 tetrahedra in 3D)."""
    from conftest import shipped
    from runin.freefem import run as run_freefem
    from runin.models.static_contact import solve as static_contact
    raw = shipped("val_kogut_etsion", **{"load.interference_ratio": 5, "dimension": dimension,
                                         "mesh.elements_per_contact": 3 if dimension == "3d" else 6})
    raw.pop("sweep")
    if dimension == "3d":
        raw["geometry"]["kind"] = "sphere_on_flat"
    case, derived = resolve("forces_check", raw, "quick")
    static_contact.build_mesh(case, derived, tmp_path / "mesh.msh")
    static_contact.write_program(static_contact.program(case, derived, "displacement", case["load"]["interference"]),
                                 tmp_path / "program.txt")
    options = replace(static_contact.solver_options(case, derived, tmp_path), checkForces=True, checkTangent=True,
                      vtk=False)
    run_freefem(static_contact.solver_script(case), options, tmp_path / "freefem.log")
    profile = histories.read_solver_profile(tmp_path)
    steps = pd.read_csv(tmp_path / "steps.tsv", sep="\t")
    assert steps["max_eq_plastic_strain"].max() > 1e-3
    assert float(profile["stress_forces_gap"]) < 1e-12
    assert int(profile["assemblies"]) > 1 and float(profile["tangent_gap"]) < 1e-12
