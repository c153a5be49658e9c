$schema: "https://json-schema.org/draft/2020-12/schema"
title: runin workflow configuration
type: object
required: [run, profile, results]
properties:
  run:
    oneOf:
      - type: string
      - type: array
        items: {type: string}
    description: >-
      the name of a set of run_sets, or the scenario names to run (a scenario with a sweep
      runs all its members)
  run_sets:
    type: object
    additionalProperties:
      type: array
      items: {type: string}
    description: named lists of scenarios (default, thesis), chosen by run
  profile:
    enum: [full, quick]
    description: full resolution or the coarse test resolution
  results:
    type: string
    description: output folder
  direct_solver:
    enum: [mumps, umfpack]
    description: >-
      sparse direct solver of the contact solves: mumps (fast; two runs agree to round-off,
      about 1e-12) or umfpack (two runs agree to the last bit; linear solves about twice as slow)
  scenarios:
    type: object
    description: extra scenario definitions (name -> scenario), merged over config/scenarios/
  halving:
    enum: [true, false, "true", "false"]
    description: >-
      also run each scenario of the run with a headline metric with its element size and with
      its step halved, and write the halving table (runin.halving)
  headline:
    type: object
    additionalProperties: {type: string}
    description: scenario -> its headline metric (a key of summary.json metrics), for the halving study
