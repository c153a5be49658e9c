"""What the generated pages show: a caption for each measurement file of benchmarks/ (the
performance page, by section) and each figure of docs/figures/ (the validation page)."""

#: What produced a study's table: its rule of rules/studies.smk, run by the studies targets.
STUDIES = "rule `{}` of `snakemake --cores 2 studies` (`config/studies.yaml`; `publish_studies` copies it here)"
# name -> (section, title, what it measures, what produced it)
BENCHMARKS = {
    "workflow_runs.csv": ("Run times", "Whole workflow runs",
                          "the default scenarios from scratch on 2 cores against the targets (full under 30 min, quick "
                          "under 2 min, under 15 % of the job time outside FreeFEM and the Tamaas cross-checks)",
                          "`benchmarks/workflow_runs.py quick full`"),
    "scenario_timings_full.csv": ("Run times", "Scenarios of the default run, full profile",
                                  "job time per scenario in that run, two jobs at a time (sweep members and the "
                                  "friction solves summed into their scenario)",
                                  "`benchmarks/workflow_runs.py full` (through rule `scenario_timings`)"),
    "scenario_timings_quick.csv": ("Run times", "Scenarios of the default run, quick profile",
                                   "as above, at the quick profile (no model checks)",
                                   "`benchmarks/workflow_runs.py quick`"),
    "scenario_timings.csv": ("Run times", "Scenarios of an earlier default run, full profile",
                             "as above, from an earlier results folder",
                             "`snakemake --cores 2 scenario_timings` after that run"),
    "rolling_smooth_full_timings.csv": ("Run times", "`ch3_rolling_smooth`, full profile",
                                        "the thesis' 15 mm track, three passes at each interference, 2 cores",
                                        "`snakemake --cores 2 --config \"run=[ch3_rolling_smooth]\" "
                                        "scenario_timings` (`results/scenario_timings.csv`)"),
    "rolling_smooth_quick_timings.csv": ("Run times", "`ch3_rolling_smooth`, quick profile",
                                         "as above, at the quick profile", "the same with `profile=quick`"),
    "rolling_3d_full_timings.csv": ("Run times", "`ch3_ball_rough3d`, full profile",
                                    "three loads, three passes each, 2 cores",
                                    "`snakemake --cores 2 --config \"run=[ch3_ball_rough3d]\" "
                                    "scenario_timings` (`results/scenario_timings.csv`)"),
    "rolling_3d_quick_timings.csv": ("Run times", "`ch3_ball_rough3d`, quick profile",
                                     "as above, at the quick profile", "the same with `profile=quick`"),
    "solve_scaling.csv": ("Solver cost", "FreeFEM time against DOFs",
                          "one solve of the 2D and 3D solvers at several element sizes, elastic and plastic, "
                          "with the fitted exponent of t ~ DOFs^n", STUDIES.format("solve_scaling")),
    "friction_steps.csv": ("Solver cost", "A rolling step with Coulomb friction",
                           "a rigid cylinder rolled twice over an elastic-perfectly plastic aluminium block "
                           "(8 elements per a, steps of a/8) at p0 = 1.5 k (elastic) and 4.6 k (plastic), "
                           "frictionless and holding Q = 0.3 P under friction 0.6: seconds per rolling step and "
                           "the tractive run's over the frictionless one's (target: 1.5)",
                           STUDIES.format("friction_steps")),
    "rolling_steps.csv": ("Solver cost", "A rolling step of `ch3_rolling_smooth`",
                          "seconds per rolling step and where they go (the solver's own profile)",
                          STUDIES.format("rolling_steps")),
    "rolling_step_study.csv": ("Convergence studies", "Rolling step, smooth track",
                               "`ch3_rolling_smooth` at omega* = 9, one pass over 40 b: residual depth against "
                               "the rolling step and mesh, with the change when the step is halved",
                               STUDIES.format("rolling_step_study")),
    "rolling_step_study_rough2d.csv": ("Convergence studies", "Rolling step, asperity row",
                                       "`ch3_rolling_rough2d`, one pass over one pitch",
                                       STUDIES.format("rolling_step_study")),
    "rolling_step_study_rough3d.csv": ("Convergence studies", "Rolling step, 3D rough strip",
                                       "`ch3_ball_rough3d` at 5 N, one pass, full resolution",
                                       STUDIES.format("rolling_step_study")),
    "rolling_step_study_jamari.csv": ("Convergence studies", "Rolling step, Jamari's mild steel",
                                      "`ch3_jamari_mild_steel` at 2.5 N, one pass, full resolution",
                                      STUDIES.format("rolling_step_study")),
    "rolling_track_study.csv": ("Convergence studies", "Track length of `ch3_rolling_smooth`",
                                "one pass on a 30 b track and on the thesis' 15 mm (quick profile, the thesis' "
                                "10 x 20 mm block): residual depth of the middle and along it",
                                STUDIES.format("rolling_track_study")),
    "rolling_track_profiles.csv": ("Convergence studies", "Residual sinking along the tracks",
                                   "the profiles of the track length study, summarised per track",
                                   STUDIES.format("rolling_track_study")),
    "rolling_steadiness.csv": ("Convergence studies", "Steady rolling of `ch3_rolling_smooth`",
                               "one pass at omega* = 9 on a common mesh (4 elements per b, steps of b/4), one change "
                               "per run: the thesis' 20 mm block or a 60 mm one, constant interference or the force "
                               "the interference run carried at the track middle, a lead-in of 0, 20 or 40 b: the "
                               "force along the track, and the residual depth and the plastic depth of the first and "
                               "last quarter of its middle half",
                               STUDIES.format("rolling_steadiness")),
    "rolling_steadiness_profiles.csv": ("Convergence studies", "Residual sinking, plastic depth and force along the rolled path",
                                        "the profiles of the steadiness study (x from the track middle)",
                                        STUDIES.format("rolling_steadiness")),
    "rolling_smooth_full_passes.csv": ("Convergence studies", "Steady rolling of `ch3_rolling_smooth`, full profile",
                                       "per interference and pass: the residual depth and the plastic depth of the "
                                       "track middle's first and last quarters and their change (steady: within 3 %)",
                                       "`snakemake --cores 2 --config \"run=[ch3_rolling_smooth]\" rolling_passes` "
                                       "(`results/rolling_passes.csv`)"),
    "halving.csv": ("Convergence studies", "Halving studies of the scenarios' headline metrics",
                    "each scenario with a `headline:` metric (`config/config.yaml`) at its resolution, and its "
                    "relative change when the element size and when the increment or step is halved "
                    "(`runin.halving`; converged: both changes under 3 %)",
                    "`snakemake --cores 2 --config halving=true \"run=[...]\"` with the table's scenarios as "
                    "the run, then `publish_halving` with the same --config"),
    "rough_grid_study.csv": ("Convergence studies", "Grid of the rough ball",
                             "`ch5_rough_artificial` on Tamaas at 6, 12 and 24 points per pitch, the whole "
                             "2500-revolution loop, with the change against the finest",
                             STUDIES.format("rough_grid_study")),
    "ehl_check.csv": ("Lubrication", "EHL line-contact solve against the published film formulas",
                      "`freefem/ehl_line.edp` at the `ch5_lubricated_case1` contact (Table 5.3, M = 1.1, L = 9.8), "
                      "its load times 0.089, 0.27 and 2.7 (M = 0.1, 0.3, 3), 10 and 30 and at 10x load its "
                      "viscosity /3, with Barus viscosity and an "
                      "incompressible lubricant (the formulas' assumptions) and with the scenario's Roelands and "
                      "Dowson-Higginson laws: central and minimum film against Moes (all regimes), Pan & Hamrock "
                      "and Dowson & Higginson (elastic-piezoviscous fits; `regime` says which apply), the "
                      "pressure spike's position X = x/b", STUDIES.format("ehl_check")),
    "lubrication_sensitivity.csv": ("Lubrication", "What the thesis' 10 % and 20 % asperity shares depend on",
                                    "`ch5_lubricated_case1` and `_case2` at the full profile with one unprinted "
                                    "assumption changed per row (`runin.models.lubrication.sensitivity`): each "
                                    "case's initial asperity share and running-in end, their ratio (thesis: about "
                                    "2) and the distance of the two shares from the thesis' (0.10, 0.20), with the "
                                    "figure of case 2's share against case 1's",
                                    STUDIES.format("lubrication_sensitivity")),
    "rolling_shakedown.csv": ("Validation studies", "Shakedown and ratcheting of line rolling",
                              "a rigid cylinder rolls five times under force control over an elastic-perfectly "
                              "plastic block at Hertz p0 = 3.5, 4.0, 4.35 and 5.0 k (k = sigma_Y / sqrt(3); 8 "
                              "elements per a, steps of a/8): per pass the rms change of the plastic shear profile "
                              "2 eps_xy^p of the track middle over its depth (against pass 1 and the pass before), "
                              "the surface's shift along x (forward flow), the residual sigma_xx at z = 0.5 a beside "
                              "Melan's best, and the verdict (shakedown: the last pass under 10 % of pass 1; "
                              "ratchet: at least 30 % of the pass before) beside the literature's (Johnson's limit "
                              "4 k; Bhargava, Hahn & Rubin 1985; docs/method.md: Shakedown); and three passes of "
                              "tractive rolling at Q/P = 0.5 (friction 0.6, 4 elements per a, steps of a/2) at 1.8 "
                              "and 2.4 k against Johnson's surface limit k/mu = 2.0 k",
                              STUDIES.format("rolling_shakedown")),
    "rolling_shakedown_profiles.csv": ("Validation studies", "Plastic shear strain and residual sigma_xx against depth",
                                       "the depth profiles of the shakedown study per load and pass, summarised: the "
                                       "depth of the largest |2 eps_xy^p| and its value (the figure draws them)",
                                       STUDIES.format("rolling_shakedown")),
    "rough_cross_check.csv": ("Validation studies", "Rough indentation (Appendix B) against Tamaas EPIC",
                              "`appB_rough_indentation` at the full and the quick profile beside Tamaas' elastic-plastic "
                              "volume-integral solver on the same heights, grid, material and load steps "
                              "(`runin.epic`): the real contact area at 1 N and the largest permanent sinking of "
                              "both, their relative difference (EPIC / FE - 1), and both solvers' wall times "
                              "(docs/method.md: A rough static contact)",
                              "`snakemake --cores 2 --config \"run=[appB_rough_indentation]\" rough_cross_check` "
                              "(`results/rough_cross_check.csv`), once with `profile=full` and once with "
                              "`profile=quick`, the rows in that order"),
}
FIGURES = {
    "ch3_hertz_line_mesh_study.png": "mesh study of `ch3_hertz_line`",
    "val_kogut_etsion_force.png": "force against interference, `val_kogut_etsion` and Kogut & Etsion",
    "val_jackson_green_force.png": "force against interference of the full hemisphere, `val_jackson_green`, "
                                   "Jackson & Green and Kogut & Etsion",
    "ch3_repeated_static_profiles.png": "residual profiles per cycle, `ch3_repeated_static`",
    "ch3_repeated_static_stress_depth.png": "von Mises stress against depth, `ch3_repeated_static`",
    "ch3_rolling_smooth_omega9_rolling.png": "`ch3_rolling_smooth` at omega* = 9, full profile, three passes",
    "ch4_pin_aisi52100_wear.png": "FE wear loop of `ch4_pin_aisi52100`",
    "ch4_pin_hegadekatte_pressure.png": "pressure distributions of the worn `ch4_pin_hegadekatte`",
    "ch5_fe_table51_wear.png": "3D FE rolling-sliding wear, `ch5_fe_table51`",
    "ch5_fe_table51_pressure_maps.png": "pressure maps, `ch5_fe_table51`",
    "ch5_rough_artificial_asperities.png": "asperity loads and wear, `ch5_rough_artificial`",
    "ch5_rough_artificial_pressure_maps.png": "pressure maps of the rough ball, `ch5_rough_artificial`",
    "ch5_lubricated_case2_load_sharing.png": "load sharing, `ch5_lubricated_case2`",
    "ch5_lubricated_case1_ehl_film.png": "EHL film check, `ch5_lubricated_case1`",
}
