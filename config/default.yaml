# crass built-in default configuration (embedded in the `crass` binary at build time;
# `crass fill` uses it when no -c CONFIG is given). Every length is a number in cloud
# units or "<x> amd"; every angle is radians, "<x> pi" or "<x> deg".
# The keys and their meaning: config/README.md; `crass stages` lists them too.

amd:
  sample_size: 5000      # points sampled to estimate the AMD (paper Sec. 4.2)
  seed: 5489             # the same seed gives the same AMD, hence the same output

pipeline:
  - stage: normals       # only runs when the input file has no normals
    when: missing
    radius: 2.5 amd
    orientation: outward # closed scans; use viewpoint for a single 2.5D view

  - stage: boundary_selection   # robust test; method: paper for Sec. 3.5 as published
    method: robust
    neighbours: 24              # k nearest neighbours in the tangent plane
    spacing_neighbours: 6       # averaged into the local spacing h
    strong_gap_angle: 0.5 pi    # strong: gap angle and empty circle (in h) both large
    strong_empty_circle: 1.25
    weak_gap_angle: 0.4 pi     # weak: kept when linked to a strong point (hysteresis)
    weak_empty_circle: 0.9
    hysteresis_radius: 2.0      # in h
    # the paper's test (method: paper), Table 6:
    distance_radius: 1.5 amd    # r_dist
    distance_threshold: 0.3 amd # eps_dist
    angle_radius: 1.5 amd       # r_ang
    wedge_angle_threshold: 0.48 pi  # eps_bangle
    all_wedge_angles: false     # alpha_max of every point, for the viewer's map

  - stage: fill                 # paper Sec. 3.6-3.7, Table 6
    method: robust              # loops as classified components (paper: polyline growth)
    fit: band                   # height field fitted to the rim band (paper: Sec. 3.7's fit)
    link_radius: 4.0            # in h: boundary points this close join one loop
    max_void_turn: 0.6 pi       # ... when their void directions agree
    min_loop_points: 6
    max_centroid_gap: 0.35 pi   # a loop around its centre is closed even if the walk broke
    max_void_gap: 0.5 pi
    sampling_gap_diameter: 4    # in h: smaller holes are reported as sampling gaps
    min_facing_away: 0.2        # spread rim normals facing away from the rim: no opening
    max_wrap_gap: 0.5 pi        # ... all round their axis: a tube's open end, else a wrapped hole
    fill_openings: false        # openings (mouths) are reported, not filled
    min_sample_clearance: 0.5   # in spacings; samples surrounded by measured points are dropped too
    max_fit_residual: 1.5 amd   # patches that miss their rim by more are not filled
    # the paper's polyline growth (method: paper):
    max_extension_distance: 10 amd     # d_maxExtnd
    forbidden_direction_angle: 0.048 pi  # phi_forbidDir
    absorb_distance: 2 amd
    min_cavity_points: 10
    max_closure_gap: 0.25 pi           # a rim band around its centre is closed
    max_cavity_diameter: 150 amd       # gate: the rim of a partial scan is wider
    max_boundary_normal_angle: 80 deg  # gate: height field over the cavity plane
    min_empty_fraction: 0.1            # gate: the outline must enclose a hole
    max_rim_tilt: 30 deg               # gate (band fit): median rim normal to the cavity plane's normal
    max_height_field_tilt: 45 deg      # gate (band fit), no cylinder: 90 % of the rim normals within this of one axis
    small_cavity_diameter: 40 amd      # band fit: cavities this small may have steeper rims (a fold, a ridge)
    max_small_cavity_tilt: 65 deg      # band fit: ... up to this
    degree: auto                       # N, M, e.g. [2, 2]; auto: per cavity by cross-validation
    max_degree: 6                      # auto: highest degree tried
    boundary_weight: 1.5               # mu_b
    rim_band: 4 amd                    # band fit: measured points round the rim it is fitted to
    normal_weight: 1.0                 # band fit: the band's normals, in h^2 (tangent continuity)
    robust_iterations: 4               # band fit: Huber reweighting rounds (0: plain least squares)
    sampling_spacing: 1.0              # band fit: sample spacing in local spacings h
    # the paper's fit (fit: paper):
    surrounding_weight: 1.0            # mu_r
    uv_margin: 0.1
    sampling_step: 1 amd

cavities: []   # per-cavity overrides, e.g. - {id: 3, degree: [4, 4]}

outputs:
  cloud: "{stem}_filled.ply"
  report: "{stem}_report.json"
  maps: ""     # e.g. "{stem}_maps.ply" for the viewer
