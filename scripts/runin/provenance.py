"""Versions and job timing recorded with the results."""
from __future__ import annotations

import importlib.metadata
import os
import platform
import subprocess
from pathlib import Path

PACKAGES = ("numpy", "pandas", "scipy", "gmsh", "meshio", "pint", "snakemake", "matplotlib", "pyvista", "jsonschema",
            "SurfaceTopography")


def versions() -> dict:
    out = {"python": platform.python_version(), "freefem": freefem_version(), "direct_solver": direct_solver()}
    for package in PACKAGES:
        try:
            out[package] = importlib.metadata.version(package)
        except importlib.metadata.PackageNotFoundError:
            out[package] = None
    return out


def process_age() -> float:
    """Seconds since this process started (Python start-up and imports included): the
    uptime less the process's start time after boot, both from /proc (Linux) to 10 ms. The
    wall-clock start that psutil gives adds the boot time, which /proc/stat rounds to whole
    seconds: every job came out up to 1 s too long (0.89 s on this machine's clock)."""
    fields = Path("/proc/self/stat").read_text().rsplit(")", 1)[1].split()
    start = int(fields[19]) / os.sysconf("SC_CLK_TCK")  # field 22 of proc(5), starttime
    return float(Path("/proc/uptime").read_text().split()[0]) - start


#: The sparse direct solver of the contact solves: 'mumps' (default, fast; repeats to
#: round-off) or 'umfpack' (repeats to the last bit); set by the workflow's `direct_solver`.
DIRECT_SOLVERS = ("mumps", "umfpack")


def direct_solver() -> str:
    """The direct solver this process's FreeFEM runs use (RUNIN_DIRECT_SOLVER, default mumps)."""
    solver = os.environ.get("RUNIN_DIRECT_SOLVER", "mumps")
    if solver not in DIRECT_SOLVERS:
        raise ValueError(f"RUNIN_DIRECT_SOLVER = {solver!r}: expected one of {DIRECT_SOLVERS}")
    return solver


def freefem_version() -> str:
    """Version of the installed FreeFEM package (Debian), or 'unknown'."""
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "freefem++"], capture_output=True,
                             text=True, stdin=subprocess.DEVNULL, timeout=30)
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"
