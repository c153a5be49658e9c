"""The plastic depth of a plane-strain track (runin.models.rolling.plastic_depth), and the
normal plastic strain FreeFEM writes for it. Consistency checks: they check that the code
evaluates its stated equation, not that the equation is right."""
import meshio
import numpy as np
import pytest
from runin.models.rolling.plastic_depth import element_strains, plastic_depths


def layer_field(path, strain: float, thickness: float, nx: int = 20, ny: int = 10):
    """A 2 x 1 mm block (x 0..2, y -1..0) of right triangles whose top layer, `thickness`
    [mm] deep (a whole number of rows), carries the normal plastic strain `strain`."""
    xs, ys = np.linspace(0.0, 2.0, nx + 1), np.linspace(-1.0, 0.0, ny + 1)
    points = np.array([[x, y, 0.0] for y in ys for x in xs])
    node = lambda i, j: j * (nx + 1) + i  # noqa: E731
    triangles = [tri for j in range(ny) for i in range(nx)
                 for tri in ([node(i, j), node(i + 1, j), node(i + 1, j + 1)],
                             [node(i, j), node(i + 1, j + 1), node(i, j + 1)])]
    triangles = np.array(triangles)
    centroid_y = points[triangles][:, :, 1].mean(axis=1)
    values = np.where(centroid_y > -thickness, strain, 0.0)
    meshio.write(path, meshio.Mesh(points, [("triangle", triangles)],
                                   cell_data={"normal_plastic_strain": [values]}))


def test_a_uniform_plastic_layer_gives_its_steady_sinking_in_every_window(tmp_path):
    """eps_yy^p = -1 % over 0.1 mm with nu = 0.3: d = (1 - 2 nu)/(1 - nu) 1e-3 mm = 0.571 um."""
    field = tmp_path / "layer.vtu"
    layer_field(field, -0.01, 0.1)
    x, area, _ = element_strains(field)
    assert area.sum() == pytest.approx(2.0, rel=1e-12) and x.min() > 0.0
    depths = plastic_depths(field, 0.3, {"left": (0.0, 1.0), "shifted": (0.5, 1.5), "all": (0.0, 2.0)})
    for depth in depths.values():
        assert depth == pytest.approx(1e3 * 0.4 / 0.7 * 0.01 * 0.1, rel=1e-9)


def test_freefem_writes_the_normal_plastic_strain_of_a_rolled_pass(tmp_path):
    """A short rolled pass at omega* = 9 (rolling.solve): its lift-off field carries the cell
    field, compressive under the track, and the pass's plastic depth is that of its field."""
    import yaml
    from runin import scenario as scn
    from runin.models.rolling import solve as rolling
    from runin.resolve import resolve
    raw = yaml.safe_load((scn.ROOT / "config" / "scenarios" / "ch3_rolling_smooth.yaml").read_text())
    raw.pop("sweep")
    raw.pop("quick")
    raw["load"].update(interference_ratio=9, passes=1)
    raw["motion"] = {"rolling_half_widths": 4, "lead_in_half_widths": 2}
    raw["mesh"] = {"elements_per_contact": 2}
    raw["solver"] = {"rolling_step_fraction": 1.0}
    case, derived = resolve("plastic_depth", raw, "quick")
    rolling.solve(case, derived, tmp_path, tmp_path / "freefem.log")
    record = rolling.collect(case, derived, tmp_path)[2]["passes"][0]
    vtu = sorted(tmp_path.glob("field_*.vtu"))[-1]
    _, _, strain = element_strains(vtu)
    assert strain.min() < -1e-3 and record["plastic_depth_um"] > 0.0
    x0, x1, _ = rolling.track(case, derived)
    middle = plastic_depths(vtu, case["material"]["nu"], {"m": (x0 + 0.25 * (x1 - x0), x1 - 0.25 * (x1 - x0))})
    assert record["plastic_depth_um"] == pytest.approx(middle["m"], rel=1e-12)
