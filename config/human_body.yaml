# Human body scans: the robust boundary test and loops (real scans are sampled
# irregularly, so the paper's test fires everywhere), with the paper's Table 6 patch
# values and post-processing (an 8-directional SLI scan at about 1 mm spacing).
# Set method: paper in both stages to reproduce Table 6 exactly. Lengths in AMD or
# local spacings, so the file also fits scans in metres.
# Run: crass run config/human_body.yaml scans/*.ply

amd:
  sample_size: 5000            # the paper estimates the AMD on 5000 random points
  seed: 5489

pipeline:
  - stage: normals             # only for files without normals
    when: missing
    radius: 2.5 amd
    orientation: outward       # full body scans are closed surfaces

  - stage: boundary_selection
    method: robust             # k = 24 neighbours in the tangent plane, local spacing h
    neighbours: 24
    strong_gap_angle: 0.5 pi   # reference 0.45-0.6 pi
    strong_empty_circle: 1.25   # in h; reference 1.1-1.6
    weak_gap_angle: 0.4 pi
    weak_empty_circle: 0.9
    hysteresis_radius: 2.0     # in h: closes the breaks of ragged rims
    distance_radius: 1.5 amd   # r_dist (Table 6: 1.5 AMD; reference 1.25-1.75)
    distance_threshold: 0.3 amd  # eps_dist (Table 6 leaves it blank; reference 0.2-0.6;
                                 # 0.3 keeps rims complete, see docs/parameters.md)
    angle_radius: 1.5 amd      # r_ang (Table 6: 1.5 AMD; reference 1.25-1.75)
    wedge_angle_threshold: 0.48 pi  # eps_bangle (Table 6: 0.48 pi; reference 0.4-0.9 pi)

  - stage: fill
    method: robust                     # loops as classified components
    fit: band                          # height field fitted to the rim band (bending energy,
                                       # Huber weights, rim normals, degree by cross-validation)
    link_radius: 4.0                   # in h
    fill_openings: false               # mouths and similar openings are reported only
    max_extension_distance: 10 amd     # d_maxExtnd (Table 6: 10 AMD; reference > 2.95)
    forbidden_direction_angle: 0.048 pi  # phi_forbidDir (Table 6: 0.048 pi; reference 0-0.17 pi)
    absorb_distance: 2 amd             # crass: rim strip points joining their cavity
    min_cavity_points: 10              # crass: smaller boundary groups are noise
    max_closure_gap: 0.25 pi           # crass: a rim band around its centre is closed
    max_cavity_diameter: 150 amd       # crass gate: 15 cm at 1 mm, larger than any armpit
    max_boundary_normal_angle: 80 deg  # crass gate: the rim must be a height field
    min_empty_fraction: 0.1            # crass gate: the outline must enclose a hole
    degree: auto                       # per cavity by cross-validation on the rim band (Table 6:
                                       # 2 or 3 set by hand; 3 follows muscles better but
                                       # overshoots more with the paper's fit, Sec. 5.2.3)
    max_degree: 6
    boundary_weight: 1.5               # mu_b (Table 6)
    rim_band: 4 amd                    # the measured band round the rim the patch follows
    normal_weight: 1.0                 # tangent continuity with the scan at the rim
    robust_iterations: 4               # noisy rims: Huber reweighting
    sampling_spacing: 1.0              # patch samples at the rim's own local spacing
    surrounding_weight: 1.0            # fit: paper only: mu_r (Table 6)
    uv_margin: 0.1                     # fit: paper only: rectangle enlarged by 10 % (Sec. 3.7)
    sampling_step: 1 amd               # fit: paper only: sample spacing

  # Post-processing (paper Sec. 3.8), as the paper used it for the figures: blend the
  # patches into the scan and even out the density near them. It moves measured
  # points near the patches; remove these two stages for measurement work.
  - stage: smoothing
    radius: 1.5 amd            # r_postSmooth
    near_patches: 3 amd        # only the patches and the scan within 3 AMD of them
  - stage: simplification
    min_distance: 0.5 amd      # d_postSimpl, below 1 AMD so no measured point is lost
    patches_only: true

cavities: []                   # per-cavity overrides, e.g. - {id: 12, degree: [3, 3]}

outputs:
  cloud: "{stem}_filled.ply"
  report: "{stem}_report.json"
  maps: ""
