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

  - stage: boundary_selection   # paper Sec. 3.5, Table 6
    distance_radius: 1.5 amd    # r_dist
    distance_threshold: 0.3 amd # eps_dist
    angle_radius: 1.5 amd       # r_ang
    wedge_angle_threshold: 0.48 pi  # eps_bangle

  - stage: fill                 # paper Sec. 3.6-3.7, Table 6
    max_extension_distance: 10 amd     # d_maxExtnd
    forbidden_direction_angle: 0.048 pi  # phi_forbidDir
    absorb_distance: 2 amd
    min_cavity_points: 10
    max_closure_gap: 0.25 pi           # a rim band around its centre is closed
    max_cavity_diameter: 150 amd       # gate: the rim of a partial scan is wider
    max_boundary_normal_angle: 80 deg  # gate: height field over the cavity plane
    min_empty_fraction: 0.1            # gate: the outline must enclose a hole
    degree: [2, 2]                     # N, M
    boundary_weight: 1.5               # mu_b
    surrounding_weight: 1.0            # mu_r
    uv_margin: 0.1
    sampling_step: 1 amd

cavities: []   # per-cavity overrides, e.g. - {id: 3, degree: [4, 4]}

outputs:
  cloud: "{stem}_filled.ply"
  report: "{stem}_report.json"
  maps: ""     # e.g. "{stem}_maps.ply" for the viewer
