# JSON Schema (draft 2020-12) of a runin scenario: the structure and the names.
# Quantities are strings with units or plain numbers in SI base units; their kind
# (length, stress, ...) is checked by scripts/runin/scenario.py after this schema.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: runin scenario
type: object
additionalProperties: false
required: [model]
$defs:
  quantity:
    type: [string, number]
  # Surface roughness (CONTRACT): none, or a mapping with its kind. Synthetic surfaces give
  # Ra and a seed; the statistical (Greenwood-Williamson) models also their summit radius
  # and areal density.
  roughness:
    oneOf:
      - const: none
      - type: object
        additionalProperties: false
        required: [kind]
        properties:
          kind: {enum: [artificial, synthetic, file]}
          # artificial rows of asperities: their shape, radius, height and pitch
          shape: {enum: [cylindrical, spherical]}
          radius: {$ref: "#/$defs/quantity"}
          height: {$ref: "#/$defs/quantity"}
          pitch: {$ref: "#/$defs/quantity"}
          # or, for spherical caps, the clear distance between neighbouring cap bases and
          # the Ra the caps give (height and pitch follow: roughness.caps_from_ra)
          edge_spacing: {$ref: "#/$defs/quantity"}
          # synthetic: Ra or Rq; Gaussian (correlation_length) or self-affine (hurst,
          # long_cutoff); the seed of the random generator (same seed, same surface)
          Ra: {$ref: "#/$defs/quantity"}
          Rq: {$ref: "#/$defs/quantity"}
          correlation_length: {$ref: "#/$defs/quantity"}
          hurst: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          long_cutoff: {$ref: "#/$defs/quantity"}
          seed: {type: integer, minimum: 0}
          summit_radius: {$ref: "#/$defs/quantity"}
          summit_density: {$ref: "#/$defs/quantity"}
          # lubricated model: summit heights = surface heights (none, y_s = 0) or McCool's
          # offset y_s and summit deviation sigma_s (eq. 2.20)
          summit_offset: {enum: [none, mccool]}
          # file: a height map, plain text grid (with its spacing and height unit) or an
          # instrument format read by SurfaceTopography
          path: {type: string, minLength: 1}
          spacing: {$ref: "#/$defs/quantity"}
          height_unit: {enum: [m, mm, um, nm]}
  elastic:
    type: object
    additionalProperties: false
    required: [E, nu]
    properties:
      E: {$ref: "#/$defs/quantity"}
      nu: {type: number}
properties:
  description: {type: string}
  model:
    enum: [static_contact, rolling_contact, sliding_wear, rolling_sliding_wear, giwm_sliding,
           giwm_rolling_sliding, lubricated_running_in]
  dimension:
    enum: [plane_strain, axisymmetric, 3d]
  geometry:
    type: object
    additionalProperties: false
    required: [kind]
    properties:
      kind:
        enum: [cylinder_on_flat, sphere_on_flat, pin_on_flat, ball_on_cylinder,
               ellipsoid_on_cylinder, two_rollers]
      radius: {$ref: "#/$defs/quantity"}
      radius_y: {$ref: "#/$defs/quantity"}
      counter_radius: {$ref: "#/$defs/quantity"}
      width: {$ref: "#/$defs/quantity"}
      depth: {$ref: "#/$defs/quantity"}
      length: {$ref: "#/$defs/quantity"}
      # CSV files with columns x_mm, z_mm (x increasing), relative to the repository root:
      # the lower surface of a rigid counterface of tabulated shape (x from its centre),
      # and the undeformed top surface of the body (x from the contact centre).
      counterface_profile: {type: string, minLength: 1}
      body_profile: {type: string, minLength: 1}
  material:
    type: object
    additionalProperties: false
    required: [E, nu]
    properties:
      E: {$ref: "#/$defs/quantity"}
      nu: {type: number}
      yield_stress: {$ref: "#/$defs/quantity"}
      hardness: {$ref: "#/$defs/quantity"}
      hardening:
        oneOf:
          - const: none
          - type: object
            additionalProperties: false
            required: [modulus]
            properties:
              modulus: {$ref: "#/$defs/quantity"}
          - type: object
            additionalProperties: false
            required: [table]
            properties:
              table:
                type: array
                minItems: 1
                items:
                  type: array
                  minItems: 2
                  maxItems: 2
                  items: [{type: number}, {$ref: "#/$defs/quantity"}]
                  prefixItems: [{type: number}, {$ref: "#/$defs/quantity"}]
  counterface:
    oneOf:
      - const: rigid
      - $ref: "#/$defs/elastic"
  load:
    type: object
    additionalProperties: false
    properties:
      normal_force: {$ref: "#/$defs/quantity"}
      interference: {$ref: "#/$defs/quantity"}
      interference_ratio: {type: number}
      # static contact or rolling cylinder with friction (plane strain): the tangential force Q
      # applied after the normal load (and held while rolling), or Q / normal force
      tangential_force: {$ref: "#/$defs/quantity"}
      traction_ratio: {type: number, minimum: 0}
      passes: {type: integer, minimum: 1}
  motion:
    type: object
    additionalProperties: false
    properties:
      rolling_distance: {$ref: "#/$defs/quantity"}
      rolling_half_widths: {type: number, exclusiveMinimum: 0}
      # rolled before the track each pass, so that the track rolls past the entry transient
      lead_in_distance: {$ref: "#/$defs/quantity"}
      lead_in_half_widths: {type: number, minimum: 0}
      # tractive rolling with friction at a prescribed creep ratio instead of a tangential force:
      # the cylinder's surface moves by creep_ratio x the rolled distance relative to the body
      creep_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
      sliding_distance: {$ref: "#/$defs/quantity"}
      revolutions: {type: number}
      velocity_1: {$ref: "#/$defs/quantity"}
      velocity_2: {$ref: "#/$defs/quantity"}
      slip: {type: number}
      duration: {$ref: "#/$defs/quantity"}
      # GIWM rolling-sliding: the time step of one "rotation" of eq. 5.2 read literally.
      rotation_time: {$ref: "#/$defs/quantity"}
  friction: {type: number, minimum: 0}
  # small strain (the default) or finite strain (updated Lagrangian; static_contact in 2D)
  kinematics: {enum: [small_strain, finite_strain]}
  # lubricated model: one rough surface (Zhao-Maietta-Chang laws) or two (Greenwood-Tripp)
  asperity_model: {enum: [greenwood_williamson, greenwood_tripp]}
  wear:
    type: object
    additionalProperties: false
    properties:
      specific_wear_rate: {$ref: "#/$defs/quantity"}
      # The value the thesis prints, where the run takes another (stated in the scenario file).
      printed_specific_wear_rate: {$ref: "#/$defs/quantity"}
      coefficient: {type: number}
      # lubricated model: Archard with the dry k_D, or scaled by Rowe's fractional film
      # defect of the four quantities below
      law: {enum: [archard, film_defect]}
      molecule_size: {$ref: "#/$defs/quantity"}
      vibration_time: {$ref: "#/$defs/quantity"}
      adsorption_heat: {$ref: "#/$defs/quantity"}
      surface_temperature: {$ref: "#/$defs/quantity"}
  roughness: {$ref: "#/$defs/roughness"}
  counter_roughness: {$ref: "#/$defs/roughness"}
  lubricant:
    type: object
    additionalProperties: false
    properties:
      viscosity: {$ref: "#/$defs/quantity"}
      pressure_viscosity_index: {type: number, exclusiveMinimum: 0}
      # Roelands law eta = eta0 exp(ln(eta0/eta_inf) ((1 + p/p_R)^Z - 1)): p_R and eta_inf.
      roelands_reference_pressure: {$ref: "#/$defs/quantity"}
      roelands_limit_viscosity: {$ref: "#/$defs/quantity"}
      # central film thickness formula of the load-sharing model
      film_formula: {enum: [pan_hamrock, moes, dowson_toyoda]}
  sweep:
    type: object
    additionalProperties:
      type: array
      minItems: 1
  mesh:
    type: object
    additionalProperties: false
    properties:
      contact_size: {$ref: "#/$defs/quantity"}
      far_size: {$ref: "#/$defs/quantity"}
      zone_half_width: {$ref: "#/$defs/quantity"}
      zone_depth: {$ref: "#/$defs/quantity"}
      grading: {type: number, exclusiveMinimum: 0}
      elements_per_contact: {type: number, exclusiveMinimum: 0}
      # Rough rolling-sliding wear loop: grid spacings per asperity pitch (a whole number).
      elements_per_pitch: {type: integer, minimum: 2}
      # Wear loop: the fine zone (and compliance zone) of a block, in current contact radii.
      wear_zone_factor: {type: number, exclusiveMinimum: 1}
      # Rolling-sliding wear loop: the gridded fine zone, in Hertz semi-axes along x and in
      # the current lateral semi-axis across.
      zone_factor_x: {type: number, exclusiveMinimum: 1}
      zone_factor_y: {type: number, exclusiveMinimum: 1}
      study:
        type: object
        additionalProperties: false
        properties:
          radius_fractions: {type: array, items: {type: number, exclusiveMinimum: 0}}
          width_fractions: {type: array, items: {type: number, exclusiveMinimum: 0}}
  solver:
    type: object
    additionalProperties: false
    properties:
      controls:
        type: array
        minItems: 1
        items: {enum: [displacement, force]}
      load_steps: {type: integer, minimum: 1}
      unload_steps: {type: integer, minimum: 0}
      tolerance: {type: number, exclusiveMinimum: 0}
      max_iterations: {type: integer, minimum: 2}
      # Wear models: the largest wear of an increment, as a fraction of the current approach.
      wear_step_fraction: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      # GIWM rolling-sliding: at least this many steps of whole revolutions over the run.
      wear_min_steps: {type: integer, minimum: 1}
      # Wear loops: blocks (sliding: s_k = S 2^(k - n); rolling-sliding: equal blocks of
      # revolutions) and the stability factor c of the increment bound.
      wear_blocks: {type: integer, minimum: 1}
      stability_factor: {type: number, exclusiveMinimum: 0}
      # Rolling-sliding wear loops: the longest increment, as a fraction of the revolutions
      # (the rough pin: of the sliding distance).
      increment_fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
      # Rolling: the counterface advances by this fraction of the contact half width per step.
      rolling_step_fraction: {type: number, exclusiveMinimum: 0}
      # 3D rolling: the step is at least this many fine-zone elements (default 1; 0: none).
      rolling_step_min_elements: {type: number, minimum: 0}
      # Statistical surfaces: number of height classes of the Gaussian over +-6 Rq.
      height_classes: {type: integer, minimum: 50}
      # EHL line-contact reference solve: grid nodes, inlet and outlet in Hertz half widths.
      ehl_nodes: {type: integer, minimum: 31}
      ehl_inlet: {type: number, exclusiveMaximum: -1}
      ehl_outlet: {type: number, exclusiveMinimum: 1}
  output:
    type: object
    additionalProperties: false
    properties:
      depth_line: {$ref: "#/$defs/quantity"}
      vtk: {type: boolean}
      # Rolling-sliding wear loop: revolutions whose state is saved; each ends a wear block.
      saved_revolutions: {type: array, minItems: 1, items: {type: integer, minimum: 1}}
  # Values the thesis prints for this case, for plots and tables (free form).
  reference: {type: object}
  # Overrides (dotted key -> value) applied in the quick profile.
  quick: {type: object}
