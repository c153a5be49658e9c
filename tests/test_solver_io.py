"""The options records of runin.solver_io mirror the getARGV options of the FreeFEM scripts
one to one, their command line carries every value exactly, and the table writers write the
formats the scripts read."""
import re
import subprocess
from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest
from conftest import ROOT
from runin import freefem
from runin import solver_io as sio

GETARGV = re.compile(r'getARGV\(\s*"-(\w+)"\s*,\s*([^)]*?)\s*\)')

#: Each record and the files of freefem/ whose options it mirrors.
RECORDS = {"contact": (sio.ContactOptions, ["include/params.idp"]),
           "compliance": (sio.ComplianceOptions, ["include/params.idp", "include/compliance.idp"]),
           "ehl": (sio.EhlOptions, ["ehl_line.edp"]),
           "mesh_check": (sio.MeshCheckOptions, ["mesh_check.edp"])}


def literal(text: str):
    """A getARGV default as FreeFEM types it: a string, an int or a real."""
    if text.startswith('"'):
        return text.strip('"')
    return float(text) if re.search(r"[.eE]", text) else int(text)


def script_options(files: list[str]) -> dict[str, str]:
    """name -> the default's text, of every getARGV of `files` (under freefem/); each once."""
    found = [pair for file in files for pair in GETARGV.findall((ROOT / "freefem" / file).read_text())]
    assert len(dict(found)) == len(found), "an option read twice"
    return dict(found)


@pytest.mark.parametrize("record, files", RECORDS.values(), ids=RECORDS.keys())
def test_a_record_has_exactly_the_options_of_its_scripts(record, files):
    options, names = script_options(files), {field.name for field in fields(record)}
    unknown, unread = sorted(set(options) - names), sorted(names - set(options))
    assert not unknown, f"options of {files} unknown to {record.__name__}: {unknown}"
    assert not unread, f"fields of {record.__name__} that {files} do not read: {unread}"


@pytest.mark.parametrize("record, files", RECORDS.values(), ids=RECORDS.keys())
def test_a_record_has_the_defaults_of_its_scripts(record, files):
    """Same value and kind (to_argv writes an option by its default's type); a path option
    defaults to None, which leaves the script its own."""
    options = script_options(files)
    for field in fields(record):
        default = literal(options[field.name])
        message = f"{field.name}: {field.default!r}, in the script {options[field.name]}"
        if field.default is None:
            assert isinstance(default, str), message
        elif isinstance(default, float):
            assert type(field.default) is float and field.default == default, message
        else:
            assert isinstance(field.default, type(default)) and field.default == default, message


def parsed(record, argv: list[str]) -> dict:
    """The values of a command line, by the types of the record's defaults."""
    assert len(set(argv[::2])) == len(argv) // 2, "an option written twice"
    kinds = {field.name: field.default for field in fields(record)}
    read = {}
    for key, text in zip(argv[::2], argv[1::2]):
        default = kinds[key[1:]]
        read[key[1:]] = (Path(text) if default is None else text if isinstance(default, str)
                         else float(text) if isinstance(default, float) else int(text))
    return read


def test_to_argv_writes_what_differs_from_the_defaults_and_round_trips(tmp_path, monkeypatch):
    """Each value as FreeFEM is to read it: a path absolute (the name of FreeFEM's default
    too), a real as its repr (numpy's too; -0.0 is no 0.), codes and flags as numbers; the
    options left out are at their defaults."""
    monkeypatch.chdir(tmp_path)
    options = sio.ComplianceOptions(
        mesh=Path("mesh.msh"), out=tmp_path, E=np.float64(0.1 + 0.2), nu=0.3, cf=sio.Counterface.PARABOLOID,
        cfX=-0.0, shiftGap=False, body=sio.Body.HEIGHT_MAP, maxit=np.int64(12), checkForces=True, vtk=False,
        zoneY=1e30 * (1 + 1e-9), directSolver="umfpack", compliance=False)
    read = parsed(sio.ComplianceOptions, sio.to_argv(options))
    assert read == {"mesh": (tmp_path / "mesh.msh").resolve(), "out": tmp_path.resolve(), "E": 0.30000000000000004,
                    "cf": 3, "cfX": -0.0, "shiftGap": 0, "body": 4, "maxit": 12, "checkForces": 1, "vtk": 0,
                    "zoneY": 1e30 * (1 + 1e-9), "directSolver": "umfpack", "compliance": 0}
    assert np.signbit(read["cfX"]), "-0.0 is no default 0."
    assert all(getattr(options, field.name) == field.default for field in fields(options) if field.name not in read)
    assert sio.to_argv(sio.ContactOptions()) == sio.to_argv(sio.EhlOptions()) == []


def test_the_defaults_left_out_reach_freefem_as_the_same_doubles(tmp_path):
    """An option at its default is not written: FreeFEM's parse of the default in the script
    and its parse of the default's repr on the command line agree to the bit."""
    texts = sorted({text for _, files in RECORDS.values() for text in script_options(files).values()
                    if isinstance(literal(text), float)})
    script = ['include "getARGV.idp"', "int differ = 0;"]
    script += [f'if ({text} != getARGV("-d{i}", 0.)) {{ differ++; cout << "{text}" << endl; }}'
               for i, text in enumerate(texts)]
    (tmp_path / "defaults.edp").write_text("\n".join(script + ['cout << "differ " << differ << endl;']) + "\n")
    argv = [token for i, text in enumerate(texts) for token in (f"-d{i}", repr(literal(text)))]
    done = subprocess.run([freefem.executable(), "-nw", "-v", "0", "defaults.edp", *argv], cwd=tmp_path,
                          env=freefem.environment(), capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert "differ 0" in done.stdout, done.stdout + done.stderr


def test_the_writers_write_the_documented_formats(tmp_path):
    sio.write_table(np.array([0.0, 0.5]), [0.0, -1e-3], tmp_path / "table.txt")
    assert (tmp_path / "table.txt").read_text() == "2\n0.0 0.0\n0.5 -0.001\n"
    sio.write_program([sio.Step(sio.Control.FORCE, 1.5, 1e-4, True, 1, -0.25),
                       sio.Step(sio.Control.LIFT_OFF, 0.0, 0.0, False, 2)], tmp_path / "program.txt")
    assert (tmp_path / "program.txt").read_text() == "2\n1 1.5 0.0001 1 1 -0.25 0.0\n2 0.0 0.0 0 2 0.0 0.0\n"
    sio.write_hardening([[0.0, 500.0], [0.5, 1500.0]], 2000.0, tmp_path / "hardening.txt")
    assert (tmp_path / "hardening.txt").read_text() == "2 2000.0\n0.0 500.0\n0.5 1500.0\n"
    heights = np.array([[0.0, 1.0, 2.0], [3.0, 4.0, 5.0]])  # heights[i, j] at (x0 + i s, y0 + j s)
    sio.write_height_map(heights, -1.0, -2, 0.5, tmp_path / "map.txt")
    assert (tmp_path / "map.txt").read_text() == "2 3 -1.0 -2.0 0.5 0.5\n" + "".join(
        f"{v}\n" for v in [0.0, 3.0, 1.0, 4.0, 2.0, 5.0])  # x fastest


def test_the_2d_mesh_reader_scales_back_by_the_writers_factor():
    """runin.meshing writes 2D mesh files in micrometres; freefem/include/mesh2d.idp, which
    every 2D driver reads them through, multiplies the coordinates by the inverse."""
    from runin.meshing import MSH_SCALE_2D
    text = (ROOT / "freefem" / "include" / "mesh2d.idp").read_text()
    factor = re.search(r"movemesh\(Th, \[x\*([0-9.e+-]+), y\*([0-9.e+-]+)\]\)", text)
    assert float(factor.group(1)) == float(factor.group(2)) == 1.0 / MSH_SCALE_2D
    for driver in ("contact2d.edp", "compliance2d.edp", "mesh_check.edp"):
        source = (ROOT / "freefem" / driver).read_text()
        assert "READMESH2D(Th, meshFile)" in source and "gmshload(" not in source, driver
