# Parameter sweeps (documented in README.md, section "Parameter sweeps").
# sweep_scale: small (default, laptop) or large (cluster): `large` divides every step by large_factor.
sweep_scale: small
large_factor: 8
chunk_size: 40               # points per chunk job at sweep_scale=large or with --config sweep_chunk_size (one job per sweep otherwise; chunks are grouped, see the slurm profile)
test_data:
  monotone: {order: 1, steps: 3, values: [0, 1, 3, 4, 8, 9, 15, 16, 16, 20]}
  convex: {order: 2, steps: 3, values: [20, 12, 6, 3, 1, 0, 1, 3, 6, 12, 20]}
sweeps:
  a_gamma_n:
    family: a_gamma_n
    grid:
      gamma: {from: "0", to: "3/2", step: "1/8"}
      N: {values: [2, 3, 4, 5, 6, 7], scale: false}
    compute: [sum_rules, bell_shaped, factor_power, smoothness, upper_bound, shape_order, reproduction_degree,
              {keeps: [monotone, convex]}]
    max_L: 3
    plot: {x: gamma, group: N}
    claims: [{k: 1, range: ["0", "3/2"], label: "Pitolli: C^(N-1) for 0 <= gamma <= 3/2 (N = 2)"}]
  alshammari_psi:
    family: alshammari
    grid:
      psi0: {from: "-2", to: "4", step: "1/8"}
    compute: [sum_rules, factor_power, smoothness, upper_bound, shape_order, reproduction_degree,
              {keeps: [monotone, convex]}]
    max_L: 4
    plot: {x: psi0}
    claims:
      - {k: 0, range: ["-25/14", "53/14"], label: "Thm 4: C^0"}
      - {k: 1, range: ["-1/14", "13/7"], label: "Thm 4: C^1"}
      - {k: 2, range: ["1/7", "10/7"], label: "Thm 4: C^2"}
      - {k: 3, range: ["4/7", "1"], label: "Thm 4: C^3"}
  four_point_mu:
    family: four_point_ternary
    grid:
      mu: {from: "-1/6", to: "1/3", step: "1/72"}
    compute: [sum_rules, factor_power, smoothness, upper_bound, reproduction_degree, {keeps: [convex]}]
    max_L: 4
    plot: {x: mu}
    claims: [{k: 2, range: ["1/15", "1/9"], label: "Hassan et al.: C^2 for 1/15 < mu < 1/9"}]
  abc_bell_region:
    family: pitolli_abc
    fixed: {zeta: "1/8"}
    grid:
      gamma: {from: "1/128", to: "15/128", step: "1/128"}
      eta: {from: "9/64", to: "31/64", step: "1/64"}
    region: bell_shaped
    compute: [sum_rules, bell_shaped, factor_power, smoothness, upper_bound, shape_order, {keeps: [monotone, convex]}]
    max_L: 3
    plot: {kind: scatter2d, x: gamma, y: eta}
