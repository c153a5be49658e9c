$schema: "https://json-schema.org/draft/2020-12/schema"
title: runin studies (config/studies.yaml)
type: object
required: [studies, studies_quick]
additionalProperties: false
properties:
  studies: {$ref: "#/$defs/set"}
  studies_quick: {$ref: "#/$defs/set"}
$defs:
  ratios:
    type: array
    minItems: 1
    items: {type: number, exclusiveMinimum: 0}
    description: interference ratios omega*
  set:
    type: object
    additionalProperties: false
    properties:
      solve_scaling:
        type: object
        minProperties: 1
        description: label -> a scenario solved at several element sizes
        additionalProperties:
          type: object
          required: [scenario, elements]
          additionalProperties: false
          properties:
            scenario: {type: string}
            overrides: {type: object, description: dotted keys of the scenario file -> values}
            elements:
              type: array
              minItems: 1
              items: {type: integer, minimum: 1}
              description: elements per contact half width (radius), one solve each
      rolling_steps:
        type: object
        required: [ratios, half_widths]
        additionalProperties: false
        properties:
          ratios: {$ref: "#/$defs/ratios"}
          half_widths: {type: number, exclusiveMinimum: 0, description: track length in contact half widths}
      rolling_step_study:
        type: object
        minProperties: 1
        description: table name -> its scenario and runs
        propertyNames: {pattern: "^rolling_step_study[a-z0-9_]*$"}
        additionalProperties:
          type: object
          required: [scenario, runs]
          additionalProperties: false
          properties:
            scenario: {enum: [ch3_rolling_smooth, ch3_rolling_rough2d, ch3_ball_rough3d, ch3_jamari_mild_steel]}
            runs:
              type: array
              minItems: 1
              items:
                type: object
                required: [fractions]
                additionalProperties: false
                properties:
                  ratio: {type: number, exclusiveMinimum: 0, description: "2D: interference ratio omega*"}
                  elements: {type: integer, minimum: 1, description: "2D: elements per contact half width"}
                  mesh: {type: object, description: "2D: further settings of the mesh block"}
                  solver: {type: object, description: "2D: further settings of the solver block"}
                  force: {type: number, exclusiveMinimum: 0, description: "3D: normal force [N]"}
                  profile: {enum: [full, quick], description: "3D: the profile whose mesh rolls"}
                  fractions:
                    type: array
                    minItems: 1
                    items: {type: number, exclusiveMinimum: 0}
                    description: rolling steps, fractions of the contact half width (3D radius)
      rolling_track_study:
        type: object
        required: [ratios, half_widths, thesis_track_mm]
        additionalProperties: false
        properties:
          ratios: {$ref: "#/$defs/ratios"}
          half_widths: {type: number, exclusiveMinimum: 0, description: "the short track [contact half widths]"}
          thesis_track_mm: {type: number, exclusiveMinimum: 0, description: "the thesis' track [mm]"}
      rolling_steadiness:
        type: object
        required: [ratio, elements, step_fraction, bin_mm, runs]
        additionalProperties: false
        properties:
          ratio: {type: number, exclusiveMinimum: 0, description: "interference ratio omega*"}
          elements: {type: number, exclusiveMinimum: 0, description: "elements per contact half width b"}
          step_fraction: {type: number, exclusiveMinimum: 0, description: "rolling step [b]"}
          track_mm: {type: number, exclusiveMinimum: 0, description: "the track [mm] (default: the scenario's)"}
          bin_mm: {type: number, exclusiveMinimum: 0, description: "bins of the plastic depth along x [mm]"}
          runs:
            type: object
            minProperties: 1
            propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
            additionalProperties:
              type: object
              required: [width]
              additionalProperties: false
              properties:
                width: {type: string, description: the block's length (a length with its unit)}
                lead_in_half_widths: {type: number, minimum: 0}
                force_of: {type: string, description: the run whose force at the track middle this run rolls at}
                track_mm: {type: number, exclusiveMinimum: 0, description: "this run's track [mm]"}
      friction_steps:
        type: object
        required: [scenario, material, friction, traction_ratio, load_ratios, passes, elements, step_fraction,
                   lead_in_half_widths, track_half_widths]
        additionalProperties: false
        properties:
          scenario: {type: string, description: the rolling scenario whose cylinder and block depth the runs take}
          material: {type: object, description: the scenario's material block replaced (no hardening)}
          friction: {type: number, exclusiveMinimum: 0, description: the Coulomb coefficient of the tractive runs}
          traction_ratio: {type: number, exclusiveMinimum: 0, description: "the tangential force held, Q / P"}
          load_ratios:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0}
            description: "Hertz peak pressures p0 / k, k = sigma_Y / sqrt(3)"
          passes: {type: integer, minimum: 1}
          elements: {type: number, exclusiveMinimum: 0, description: "elements per Hertz half width a"}
          step_fraction: {type: number, exclusiveMinimum: 0, description: "rolling step [a]"}
          lead_in_half_widths: {type: number, minimum: 0, description: "the lead-in before the track [a]"}
          track_half_widths: {type: number, exclusiveMinimum: 0, description: "the track [a]"}
      rolling_shakedown:
        type: object
        required: [scenario, material, load_ratios, passes, elements, step_fraction, lead_in_half_widths,
                   track_half_widths, bin_fraction]
        additionalProperties: false
        properties:
          scenario: {type: string, description: the rolling scenario whose cylinder and block depth the runs take}
          material: {type: object, description: the scenario's material block replaced (no hardening)}
          load_ratios:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0}
            description: "Hertz peak pressures p0 / k, k = sigma_Y / sqrt(3)"
          passes: {type: integer, minimum: 2}
          elements: {type: number, exclusiveMinimum: 0, description: "elements per Hertz half width a"}
          step_fraction: {type: number, exclusiveMinimum: 0, description: "rolling step [a]"}
          lead_in_half_widths: {type: number, minimum: 0, description: "the lead-in before the track [a]"}
          track_half_widths: {type: number, exclusiveMinimum: 0, description: "the track [a]"}
          bin_fraction: {type: number, exclusiveMinimum: 0, description: "depth bins of the profiles [a]"}
          traction:
            type: object
            description: "tractive runs beside the frictionless ones, each key as above for them"
            required: [friction, traction_ratio, load_ratios, passes, elements, step_fraction, lead_in_half_widths,
                       track_half_widths]
            additionalProperties: false
            properties:
              friction: {type: number, exclusiveMinimum: 0, description: the Coulomb coefficient}
              traction_ratio: {type: number, exclusiveMinimum: 0, description: "the tangential force held, Q / P"}
              load_ratios: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
              passes: {type: integer, minimum: 2}
              elements: {type: number, exclusiveMinimum: 0}
              step_fraction: {type: number, exclusiveMinimum: 0}
              lead_in_half_widths: {type: number, minimum: 0}
              track_half_widths: {type: number, exclusiveMinimum: 0}
      rough_grid_study:
        type: object
        required: [scenario, points_per_pitch]
        additionalProperties: false
        properties:
          scenario: {type: string}
          points_per_pitch:
            type: array
            minItems: 1
            items: {type: integer, minimum: 1}
            description: grid points per asperity pitch, one whole wear loop each (the last the finest)
      rolling_3d_steps:
        type: object
        required: [force, element_um, track_um, steps]
        additionalProperties: false
        properties:
          force: {type: number, exclusiveMinimum: 0, description: "normal force [N]"}
          element_um: {type: number, exclusiveMinimum: 0, description: "element size of the fine zone [um]"}
          track_um: {type: number, exclusiveMinimum: 0, description: "track length [um]"}
          steps: {type: integer, minimum: 1, description: rolling steps over the track}
      lubrication_sensitivity:
        type: object
        required: [scenarios, profile]
        additionalProperties: false
        properties:
          scenarios:
            type: array
            items: {type: string}
            minItems: 2
            maxItems: 2
            description: the two lubricated_running_in cases of Table 5.3 (case 1, case 2)
          profile: {enum: [full, quick], description: the resolution profile of the histories}
      ehl_check:
        type: object
        required: [scenario, points]
        additionalProperties: false
        properties:
          scenario: {type: string, description: a lubricated_running_in scenario whose contact is scaled}
          stages: {type: integer, minimum: 1, description: pressure-viscosity continuation stages of the Barus solves}
          points:
            type: object
            minProperties: 1
            description: label -> an operating point, solved with Barus/incompressible and Roelands/Dowson-Higginson
            additionalProperties:
              type: object
              required: [load, viscosity, inlet, outlet, nodes]
              additionalProperties: false
              properties:
                load: {type: number, exclusiveMinimum: 0, description: the scenario's load times this}
                viscosity: {type: number, exclusiveMinimum: 0, description: its inlet viscosity times this}
                inlet: {type: number, exclusiveMaximum: -1, description: "the grid's inlet end [Hertz half widths]"}
                outlet: {type: number, exclusiveMinimum: 1, description: "its outlet end [Hertz half widths]"}
                nodes: {type: integer, minimum: 11, description: grid nodes}
