"""Snakemake job: seconds per rolling step with Coulomb friction against the same rolling
without it, on the same mesh (the friction issue's cost target: within 1.5 times).

At each Hertz peak pressure p0 / k of `load_ratios` a rigid cylinder rolls `passes` times over
an elastic-perfectly plastic block (runin.studies.line_rolling_case: the shakedown study's
cylinder, block and mesh keys), once frictionless and once with Coulomb `friction` holding the
tangential force Q = `traction_ratio` x P on every rolling step (tractive rolling,
docs/method.md). Per run: DOFs, rolling steps (the counterface moved), FreeFEM seconds per
rolling step (mean and median over them, from steps.tsv), Newton iterations per step, the
factorisations and compliance seconds of the solver's profile, the largest plastic strain;
per tractive run the ratio of its mean step time to the frictionless one's. Writes
friction_steps.csv. Units: seconds, N/mm.
"""
import pandas as pd

from runin.studies import line_rolling_case, rolled_steps


def measure(settings: dict, ratio: float, tractive: dict | None) -> dict:
    """Roll the case at p0 = ratio k (tractive: friction and traction_ratio, or None): its row."""
    case, derived, hertz = line_rolling_case(settings, ratio, tractive)
    steps, profile, info, _ = rolled_steps(case, derived)
    moved = steps[steps["counterface_x_mm"].diff().abs() > 0]
    return {"p0_to_k": ratio, "friction": (tractive or {}).get("friction", 0.0),
            "traction_ratio": (tractive or {}).get("traction_ratio", 0.0), "force_N_per_mm": hertz["force_N_per_mm"],
            "dofs": info["ndof"], "rolling_steps": len(moved), "seconds_per_step": moved["seconds"].mean(),
            "median_seconds_per_step": moved["seconds"].median(),
            "newton_iterations_per_step": moved["iterations"].mean(), "factorisations": profile["factorisations"],
            "compliance_seconds": profile["compliance_seconds"],
            "max_eq_plastic_strain": steps["max_eq_plastic_strain"].max()}


def study(settings: dict) -> pd.DataFrame:
    """Both runs at every load ratio, with each tractive run's step time over the frictionless one's."""
    tractive = {"friction": settings["friction"], "traction_ratio": settings["traction_ratio"]}
    rows = []
    for ratio in settings["load_ratios"]:
        plain, held = measure(settings, ratio, None), measure(settings, ratio, tractive)
        held["to_frictionless"] = held["seconds_per_step"] / plain["seconds_per_step"]
        rows += [plain, held]
    return pd.DataFrame(rows)


if __name__ == "__main__":  # the Snakemake job
    study(snakemake.params.study).to_csv(snakemake.output.table, index=False)
