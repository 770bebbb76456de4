# Paper Sec. 4.4: the values that gave good results on the generated sphere
# (radius 100, 500k points). Its sampling is homogeneous, so the angle parameters
# can be wide. Lengths are in the sphere's units (the paper's d_maxExtend = 20 mm)
# or in AMD.
# Try: crass-demo -o sphere_in.ply && crass fill sphere_in.ply -o out.ply -c config/sphere.yaml

amd:
  sample_size: 5000
  seed: 5489

pipeline:
  - stage: boundary_selection
    method: paper                  # the paper's test, as in its Sec. 4.4
    distance_radius: 1.5 amd       # r_dist (Table 6)
    distance_threshold: 0.5 amd    # eps_dist = 0.5 x AMD (Sec. 4.4)
    angle_radius: 1.5 amd          # r_ang (Table 6)
    wedge_angle_threshold: 1.5     # eps_bangle = 1.5 rad (Sec. 4.4)

  - stage: fill
    method: paper                  # the paper's polyline growth
    fit: paper                     # the paper's fit (boundary + surrounding points)
    max_extension_distance: 20     # d_maxExtend = 20 (sphere units, Sec. 4.4)
    forbidden_direction_angle: 0.7 # phi_forbidDir = 0.7 rad (Sec. 4.4)
    absorb_distance: 2 amd
    min_cavity_points: 10
    max_closure_gap: 0.25 pi           # a rim band around its centre is closed
    max_cavity_diameter: 150 amd
    max_boundary_normal_angle: 80 deg
    min_empty_fraction: 0.1
    degree: [2, 2]                 # Figs. 21-24 use (2,2); (4,4) reproduces a cap better
    max_degree: 5                  # only used with degree: auto
    boundary_weight: 1.5
    surrounding_weight: 1.0
    uv_margin: 0.1
    sampling_step: 1 amd

outputs:
  cloud: "{stem}_filled.ply"
  report: "{stem}_report.json"
