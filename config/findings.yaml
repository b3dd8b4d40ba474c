# Our own discoveries while checking the papers: not claims of the papers, so not in the ledger.
# Each is computed with a ledger checker; `expected` is what we found, and the build stops if the
# computation does not confirm it.  Written to results/findings.csv.
findings:
  - id: relation:ra_5o7_is_b4
    topic: 'Alshammari $R_A$ and Pitolli $a_{\gamma,N}$'
    statement: '$R_A(5/7)$ is the ternary quartic B-spline $b_4$ (shifted); in general $R_A(\psi_0) = z^{-5} a_{7\psi_0 - 4, 4}$ of Pitolli (5.4) (proved for all $\psi_0$ in `tests/test_families.py`)'
    kind: masks_equal
    a: ra_5o7
    b: b4
    up_to_shift: true
    expected: true
  - id: data:table3_not_logistic
    topic: "Alshammari Table 3"
    statement: 'Table 3 is not the logistic function $1/(1+e^{-x})$ to its printed digits (0.71 instead of 0.73 at $x = 1$, 0.91 instead of 0.88 at $x = 2$)'
    kind: samples_function
    candidate: logistic
    x: [-5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5]
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    expected: false
    evidence: alshammari2025/table_examples.json
  - id: data:table4_logistic_derivative
    topic: "Alshammari Table 4"
    statement: 'Table 4 samples the derivative of the logistic function, $e^{-x}/(1+e^{-x})^2$, to its printed digits'
    kind: samples_function
    candidate: logistic_derivative
    x: [-5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5]
    y: ["0.007", "0.018", "0.045", "0.105", "0.197", "0.250", "0.197", "0.105", "0.045", "0.018", "0.007"]
    expected: true
  - id: data:table5_exp_sq
    topic: "Alshammari Table 5"
    statement: 'Table 5 samples $\exp((x-2)^2)$ at $x = 0, 1/2, \dots, 4$ to its printed digits (the paper does not name the function)'
    kind: samples_function
    candidate: exp_sq
    x: [0, "1/2", 1, "3/2", 2, "5/2", 3, "7/2", 4]
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    expected: true
    evidence: alshammari2025/table_examples.json
  - id: shape:ra_convex_unconditional
    topic: "Alshammari Theorem 7"
    statement: 'For $4/7 \le \psi_0 \le 1$ the second difference mask of $R_A$ is nonnegative: $R_A$ preserves the convexity of all convex data, without Condition-A'
    kind: shape_unconditional
    order: 2
    family: alshammari
    grid: {psi0: ["4/7", "2/3", "5/7", "6/7", "1"]}
    expected: true
  - id: shape:four_point_7o81_convexity
    topic: "Pitolli (5.5)"
    statement: 'At $\mu = 7/81$ (Fig. 5) the ternary 4-point scheme (5.5) loses convexity on random strictly convex exact data (3 steps)'
    kind: random_shape
    masks: [four_point_7o81]
    order: 2
    expected: false
  - id: smoothness:binary_analogue_c2
    topic: "Pitolli Fig. 6"
    statement: 'Our binary analogue of $a_{1/4,3}$ (Fig. 6; [10] is not available) is exactly $C^2$'
    kind: smoothness_grid
    mode: exact
    masks: [binary_analogue_g025]
    expected: 2
  - id: shape:a_gamma_order_N
    topic: "Pitolli Sect. 5"
    statement: '$a_{\gamma,N}$ preserves the sign of the differences up to order $N$ ($N + 1$ for $\gamma = 1$) for $0 \le \gamma \le 3/2$, one more than printed'
    kind: shape_order
    family: a_gamma_n
    per_point_N_minus_1: true
    grid: {N: [2, 3, 4, 5, 6], gamma: ["0", "1/4", "1/2", "3/4", "5/4", "3/2"]}
    expected: 1
  - id: regularity:ra_c0_range
    topic: "Alshammari Theorem 4, exact smoothness"
    statement: 'the exact $C^0$ range of $R_A$ is (-5, 46/7) (joint spectral radius, ends exact and proven on both sides), well beyond the $C^0$ range (-25/14, 53/14) of the Theorem 4 proof'
    kind: exact_range
    curve: alshammari
    k: 0
    expected: wider
    evidence: regularity/exact_ranges.csv
  - id: regularity:ra_c1_range
    topic: "Alshammari Theorem 4, exact smoothness"
    statement: 'the exact $C^1$ range of $R_A$ is (-8/7, 19/7) (ends exact and proven on both sides by the joint spectral radius), wider than (-1/14, 13/7) of the Theorem 4 proof'
    kind: exact_range
    curve: alshammari
    k: 1
    expected: wider
    evidence: regularity/exact_ranges.csv
  - id: regularity:ra_c2_range
    topic: "Alshammari Theorem 4, exact smoothness"
    statement: 'the exact $C^2$ range of $R_A$ is (1/7, 10/7), the range of the Theorem 4 proof (one-step norms are sharp here)'
    kind: exact_range
    curve: alshammari
    k: 2
    expected: equal
    evidence: regularity/exact_ranges.csv
  - id: regularity:ra_c3_range
    topic: "Alshammari Theorem 4, exact smoothness"
    statement: 'the exact $C^3$ range of $R_A$ is (4/7, 1), Theorem 4''s range'
    kind: exact_range
    curve: alshammari
    k: 3
    expected: equal
    evidence: regularity/exact_ranges.csv
  - id: regularity:four_point_c0_range
    topic: "Pitolli (5.5), exact smoothness"
    statement: 'the ternary 4-point scheme (5.5) is $C^0$ for $-1 < \mu < 1$ at every point of the scan of [-1, 1] inside that range and at none outside it (`results/regularity/four_point.csv`: exact rational joint-spectral-radius bounds of its $2 \times 2$ difference matrices decide every scan point; checked at those points, not for every $\mu$); both ends exact: $C^0$ proven 1e-9 and 1e-12 inside, excluded at $\mu = -1$ and 1 themselves ($\alpha = 0$ there). Pitolli prints no $C^0$ range for (5.5)'
    kind: exact_range_ends
    curve: four_point
    k: 0
    expected: "(-1, 1)"
    evidence: regularity/exact_ranges.csv
  - id: regularity:four_point_c1_range
    topic: "Pitolli (5.5), exact smoothness"
    statement: 'the ternary 4-point scheme (5.5) is $C^1$ for $-1/5 < \mu < 1/3$ at every point of the same scan inside that range and at none outside it (exact rational joint-spectral-radius bounds at every scan point; checked at those points, not for every $\mu$); both ends exact: $C^1$ proven 1e-12 inside, excluded at $\mu = -1/5$ and 1/3 themselves ($\alpha = 1$ there). Pitolli prints no $C^1$ range for (5.5)'
    kind: exact_range_ends
    curve: four_point
    k: 1
    expected: "(-1/5, 1/3)"
    evidence: regularity/exact_ranges.csv
  - id: regularity:four_point_c2_range
    topic: "Pitolli (5.5), exact smoothness"
    statement: 'the ternary 4-point scheme (5.5) is $C^2$ for $1/15 < \mu < 1/9$ at every point of the same scan inside that range and at none outside it (exact rational joint-spectral-radius bounds at every scan point; checked at those points, not for every $\mu$); both ends exact: $C^2$ proven 1e-12 inside, excluded at $\mu = 1/15$ and 1/9 themselves ($\alpha = 2$ there). Our range, not the paper''s: Pitolli prints no range, only ''$C^2$ and convexity preserving for suitable values of the parameter $\mu$ [4]'' (Sect. 5; ledger rows `eq5.5:c2` at the $\mu = 7/81$ of Fig. 5, which lies inside, and `eq5.5:convexity`), and her ''suitable values'' also carry the convexity of [4], so this range is not a reading of them'
    kind: exact_range_ends
    curve: four_point
    k: 2
    expected: "(1/15, 1/9)"
    evidence: regularity/exact_ranges.csv
  - id: table2:closest_reading_g1
    topic: 'Alshammari Table 2 ($g_1 = x^4$)'
    statement: 'Of the computed readings of Example 1 ($\psi_0 = 3^{-i_0}$ or $3^{-2i_0}$, spacing $3^{-i_0}$ or $3^{-i_0}/10$), the closest to the printed errors (smallest worst-row $|\log_{10}(\mathrm{computed}/\mathrm{printed})|$ over $i_0 = 1, \dots, 7$) is $\psi_0 = 3^{-2i_0}$ with $h = 3^{-i_0}/10$ -- not the stated density: it reproduces the printed orders 4.0 but its errors are 21-22 times smaller than printed (by the mean instead of the worst row, $\psi_0 = 3^{-i_0}$ with $h = 3^{-i_0}/10$ is closer, but its orders are 3.0). Other error measures, data extents and level counts were not computed'
    kind: table2_closest
    function: g1
    errors_claim: alshammari2025:table2:values_g1
    orders_claim: alshammari2025:table2:orders_g1
    expected: eq5_relative
    evidence: alshammari2025/table2_fit.json
  - id: table2:closest_reading_g2
    topic: 'Alshammari Table 2 ($g_2 = x^4 \cos x$)'
    statement: 'As for $g_1$: the closest computed reading is $\psi_0 = 3^{-2i_0}$ with $h = 3^{-i_0}/10$ (orders 4.0; errors 21-23 times smaller than printed)'
    kind: table2_closest
    function: g2
    errors_claim: alshammari2025:table2:values_g2
    orders_claim: alshammari2025:table2:orders_g2
    expected: eq5_relative
    evidence: alshammari2025/table2_fit.json
