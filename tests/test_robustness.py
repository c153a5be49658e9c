"""Reproducible, resumable runs; malformed scenarios stop with the key named."""
import copy
import filecmp
import os
import signal
import subprocess
import sys
import time

import hypothesis.strategies as st
import pandas as pd
import pytest
import yaml
from conftest import BITWISE, MINIMAL_SCENARIO, QUICK_RUN, ROOT, run_workflow
from hypothesis import assume, given, settings
from runin import scenario as scn
from runin.resolve import resolve

CSVS = ("history.csv", "profiles.csv", "pressure.csv", "stress_depth.csv")
WALL_TIMES = {"freefem_s", "meshing_s"}  # columns of wall-clock seconds
#: The quick fixture's scenarios that a killed-run test runs again and compares byte for byte.
REDONE_ELSEWHERE = {"resumable_pin", "ch3_repeated_static", "user_rolling"}


def test_two_clean_runs_give_identical_csvs(quick_results, tmp_path):
    """The quick fixture's run list again, into a clean folder: every CSV of every scenario
    and the validation table equal to the last bit. Left out here: the wear loop
    (resumable_pin), ch3_repeated_static and the rolling cylinder (user_rolling), the longest
    chains of the list, which test_killed_wear_loop_resumes_to_the_same_numbers,
    test_killed_run_resumes_to_the_same_numbers and test_killed_rolling_run_resumes_to_the_same_numbers
    run again into clean folders and compare byte for byte."""
    rerun = [name for name in QUICK_RUN if name not in REDONE_ELSEWHERE]
    done = run_workflow(tmp_path, rerun, configfile=quick_results.folder / "extra.yaml")
    assert done.returncode == 0, done.stderr[-3000:]
    first = sorted(p.relative_to(quick_results.folder) for p in quick_results.folder.rglob("*.csv")
                   if "work" not in p.parts and p.parts[len(quick_results.folder.parts)] not in REDONE_ELSEWHERE)
    second = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*.csv") if "work" not in p.parts)
    assert first == second and len(first) > 40
    different = [p for p in first if not filecmp.cmp(quick_results.folder / p, tmp_path / p, shallow=False)]
    for path in different:  # only the wall times of a run may differ (the mesh study records them),
        one, two = pd.read_csv(quick_results.folder / path), pd.read_csv(tmp_path / path)
        if len(path.parts) == 1 and "scenario" in one:  # and a run's tables hold the rows of its scenarios
            one = one[~one["scenario"].str.split("__").str[0].isin(REDONE_ELSEWHERE)].reset_index(drop=True)
            pd.testing.assert_frame_equal(one, two, check_exact=True)
            continue
        assert set(one.columns) & WALL_TIMES, f"{path} differs"
        pd.testing.assert_frame_equal(one.drop(columns=list(WALL_TIMES & set(one.columns))),
                                      two.drop(columns=list(WALL_TIMES & set(two.columns))), check_exact=True)


def test_killed_run_resumes_to_the_same_numbers(quick_results, tmp_path):
    """SIGKILL the workflow's process group while the second solve of ch3_repeated_static
    runs, start it again, and compare with the uninterrupted run."""
    command = [sys.executable, "-m", "snakemake", "--cores", "1", "--nolock", "--config", "profile=quick", BITWISE,
               f"results={tmp_path}", "run=[ch3_repeated_static]"]
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               stdin=subprocess.DEVNULL, start_new_session=True)
    secondary = tmp_path / "ch3_repeated_static" / "work" / "secondary"
    deadline = time.time() + 300
    while not secondary.exists() and time.time() < deadline and process.poll() is None:
        time.sleep(0.2)
    assert process.poll() is None, "the run ended before it could be killed"
    time.sleep(1.0)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    assert not (tmp_path / "ch3_repeated_static" / "summary.json").exists()
    primary_log = (tmp_path / "ch3_repeated_static" / "work" / "primary" / "steps.tsv").read_bytes()
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True,
                          stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr[-3000:]
    # The completed solve was kept, the killed one redone.
    assert (tmp_path / "ch3_repeated_static" / "work" / "primary" / "steps.tsv").read_bytes() == primary_log
    for csv in CSVS:
        assert filecmp.cmp(tmp_path / "ch3_repeated_static" / csv,
                           quick_results.path("ch3_repeated_static", csv), shallow=False)


def test_killed_wear_loop_resumes_to_the_same_numbers(quick_results, tmp_path):
    """SIGKILL the workflow in the middle of a pin's wear loop (after block 1 of 3), start it
    again: the completed block is kept, and the CSVs equal those of the uninterrupted run of
    the quick fixture (resumable_pin)."""
    name = "resumable_pin"
    command = [sys.executable, "-m", "snakemake", "--cores", "1", "--nolock", "--configfile",
               str(quick_results.folder / "extra.yaml"), "--config", "profile=quick", BITWISE,
               f"results={tmp_path}", f"run=[{name}]"]
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               stdin=subprocess.DEVNULL, start_new_session=True)
    wear = tmp_path / name / "work" / "wear"
    deadline = time.time() + 300
    while not (wear / "block_01" / "state.json").exists() and time.time() < deadline and process.poll() is None:
        time.sleep(0.1)
    assert process.poll() is None, "the run ended before it could be killed"
    time.sleep(0.3)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    assert not (tmp_path / name / "summary.json").exists()
    assert not (wear / "block_03" / "state.json").exists(), "the last block ended before the kill"
    kept = (wear / "block_01" / "rows.csv").read_bytes()
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr[-3000:]
    assert (wear / "block_01" / "rows.csv").read_bytes() == kept
    for csv in ("history.csv", "pressure.csv", "profiles.csv"):
        assert filecmp.cmp(tmp_path / name / csv, quick_results.path(name, csv), shallow=False), csv


def test_killed_rolling_run_resumes_to_the_same_numbers(quick_results, tmp_path):
    """SIGKILL the workflow while user_rolling's passes are being rolled (its only FreeFEM job,
    after ten steps), start it again: the killed job's output is not taken as complete, it
    is redone, and the CSVs equal those of the uninterrupted run to the last bit."""
    name = "user_rolling"
    command = [sys.executable, "-m", "snakemake", "--cores", "1", "--nolock", "--configfile",
               str(quick_results.folder / "extra.yaml"), "--config", "profile=quick", BITWISE, f"results={tmp_path}",
               f"run=[{name}]"]
    process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                               stdin=subprocess.DEVNULL, start_new_session=True)
    run = tmp_path / name / "work" / "rolling"
    deadline = time.time() + 300
    while not (run / "surface_0010.txt").exists() and time.time() < deadline and process.poll() is None:
        time.sleep(0.1)
    assert process.poll() is None, "the run ended before it could be killed"
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    assert not (tmp_path / name / "summary.json").exists()
    assert not (tmp_path / name / "work" / "timing_rolling.json").exists()
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stderr[-3000:]
    for csv in ("history.csv", "profiles.csv"):
        assert filecmp.cmp(tmp_path / name / csv, quick_results.path(name, csv), shallow=False), csv


BAD_VALUES = st.sampled_from(["", "abc", "12 kg", "-3 GPa", "0 mm", "1e999 MPa", "nan MPa", "5 s",
                              None, True, [], {}, -1, 0])
KEYS = st.sampled_from(["material.E", "material.nu", "geometry.radius", "geometry.width", "geometry.depth",
                        "load.normal_force", "material.yield_stress", "mesh.contact_size", "model",
                        "dimension", "geometry.kind", "counterface", "load.passes"])
SCHEMA = yaml.safe_load(scn.SCHEMA_PATH.read_text())


@settings(max_examples=150, deadline=None)
@given(key=KEYS, value=BAD_VALUES)
def test_malformed_values_are_refused_with_scenario_and_key(key, value):
    assume(not (key == "material.nu" and value == 0))  # nu = 0 is a valid material
    raw = copy.deepcopy(MINIMAL_SCENARIO)
    scn.put(raw, key, value)
    with pytest.raises(scn.ScenarioError) as error:
        resolve("fuzzed_case", raw)
    assert "fuzzed_case" in str(error.value)
    assert error.value.key == key or key.startswith(error.value.key + "."), (key, error.value.key)


@settings(max_examples=100, deadline=None)
@given(name=st.text(alphabet="abcdefghijklmnopqrstuvwxyz_", min_size=1, max_size=12),
       section=st.sampled_from(["", "geometry", "material", "load", "mesh", "solver", "output"]))
def test_unknown_keys_are_refused_with_their_name(name, section):
    known = SCHEMA["properties"] if not section else SCHEMA["properties"][section]["properties"]
    assume(name not in known)
    raw = copy.deepcopy(MINIMAL_SCENARIO)
    scn.put(raw, f"{section}.{name}" if section else name, 1.0)
    with pytest.raises(scn.ScenarioError, match="unknown key") as error:
        resolve("fuzzed_case", raw)
    assert "fuzzed_case" in str(error.value) and name in str(error.value)


@settings(max_examples=60, deadline=None)
@given(content=st.one_of(st.sampled_from(["", "\n", "   \n\t", "# only a comment\n", "1 2 3\n4 5\n", "nan 1\n2 3\n"]),
                         st.text(alphabet="abcxyz,;# \n\t-+.eE", max_size=40)),
       suffix=st.sampled_from([".csv", ".txt", ".x3p", ".sur"]))
def test_empty_or_malformed_roughness_files_are_refused_with_scenario_and_key(tmp_path_factory, content, suffix):
    """Plain text grids and instrument files that hold no height map stop the scenario at
    roughness.path (no letter-only text is a table of numbers)."""
    path = tmp_path_factory.mktemp("rough") / f"map{suffix}"
    path.write_text(content)
    raw = dict(copy.deepcopy(MINIMAL_SCENARIO), roughness={"kind": "file", "path": str(path), "spacing": "1 um"})
    with pytest.raises(scn.ScenarioError) as error:
        resolve("fuzzed_case", raw)
    assert "fuzzed_case" in str(error.value) and error.value.key == "roughness.path"
