# The claims ledger input: every checkable published number or statement of both papers, as
# printed, with where it is and how it is checked (`kind`, see subdiv.repro.claims).  The
# `tables` section holds whole published tables that the table jobs print beside the recomputed ones.
tables:
  pitolli2014_table1:
    location: "Pitolli Table 1"
    rows:
      - {mask: b3, printed: ["1/9", "1/3", "2/3", "7/9", "2/3", "1/3", "1/9"]}
      - {mask: a_tilde, printed: ["1/81", "3/16", "9/16", "3/4", "9/16", "3/16", "3/8"]}
  alshammari2025_table1:
    location: "Alshammari Table 1 (entries as c + s psi0, index -5..5)"
    general_constant: ["-4/81", "-5/81", "0", "30/81", "60/81", "81/81", "60/81", "30/81", "0", "-5/81", "-4/81"]
    general_psi: ["7/81", "14/81", "21/81", "0", "-21/81", "-42/81", "-21/81", "0", "21/81", "14/81", "7/81"]
    psi0: ["-4/81", "-5/81", "0", "30/81", "60/81", "1", "60/81", "30/81", "0", "-5/81", "-4/81"]
    psi1: ["1/27", "1/9", "7/27", "10/27", "13/27", "13/27", "10/27", "7/27", "1/9", "1/27"]
  alshammari2025_table2:
    location: "Alshammari Table 2"
    g1: ["9.5e-5", "1.17e-6", "1.4e-8", "1.79e-10", "2.21e-12", "2.72e-14", "3.36e-16"]
    g2: ["9.4e-5", "1.2e-6", "1.4e-8", "1.8e-10", "2.2e-12", "2.7e-14", "3.34e-16"]
  alshammari2025_theorem4:
    location: "Alshammari Theorem 4 proof"
    ranges:
      - {k: 0, printed: ["-25/14", "53/14"]}
      - {k: 1, printed: ["-1/14", "13/7"]}
      - {k: 2, printed: ["1/7", "10/7"]}
      - {k: 3, printed: ["4/7", "1"]}
  alshammari2025_examples:
    location: "Alshammari Examples 5 and 6"
    examples:
      - name: example5_first_differences
        order: 1
        candidate: logistic
        x: [-5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5]
        y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
        printed_differences: ["0.0113", "0.030", "0.072", "0.15", "0.23", "0.21", "0.20", "0.09", "0", "0", "0"]
      - name: example6_second_differences
        order: 2
        candidate: exp_sq
        x: [0, "0.5", 1, "1.5", 2, "2.5", 3, "3.5", 4]
        y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
        printed_differences: ["29.34", "5.33", "1.44", "0.72", "0", "0.72", "1.44", "5.33", "29.34"]

claims:
  # ------------------------------ Pitolli (2014) ------------------------------------
  - id: pitolli2014:table1:d1_b3
    location: "Table 1, first row"
    quantity: "first divided-difference mask 3 b3/(1+z+z^2)"
    published: ["1/9", "1/3", "2/3", "7/9", "2/3", "1/3", "1/9"]
    kind: coefficients
    mask: b3
    divided_difference: 1
  - id: pitolli2014:table1:d1_a_tilde
    location: "Table 1, second row"
    quantity: "first divided-difference mask 3 a~/(1+z+z^2)"
    published: ["1/81", "3/16", "9/16", "3/4", "9/16", "3/16", "3/8"]
    explain: "The first entry of 3 a~/(1+z+z^2) is 3 a~_0 = 3/8; the printed 1/81 is a typo (the rest of the row is right)."
    kind: coefficients
    mask: a_tilde
    divided_difference: 1
  - id: pitolli2014:eq2.17:equals_eq2.16
    location: "eq. (2.17) vs (2.16)"
    quantity: "explicit B-spline coefficients (2.17), as printed, equal (2.16) for N = 1..8"
    published: true
    explain: "As printed, the sum starts at ceil((alpha+1)/2) and drops the beta = alpha/2 term for even alpha (b_(0,N) comes out 0); with ceil(alpha/2) it equals (2.16)."
    kind: formulas_equal
    max_N: 8
  - id: pitolli2014:sect2:b0_sum_rules_not_bell
    location: "Sect. 2, after (2.17)"
    quantity: "b0 = {1,1,1} satisfies the sum rules"
    published: true
    kind: property
    property: satisfies_sum_rules
    masks: [b0]
  - id: pitolli2014:sect2:bN_bell_shaped
    location: "Sect. 2, after (2.17)"
    quantity: "b_N bell-shaped for N >= 1 (N = 1, 2, 3)"
    published: true
    kind: property
    property: bell_shaped
    masks: [b1, b2, b3]
  - id: pitolli2014:sect3:abc_b3_member
    location: "Sect. 3"
    quantity: "a(1/27, 4/27, 10/27) = b3"
    published: true
    kind: masks_equal
    a: b3
    b: abc_b3
  - id: pitolli2014:sect3:a_tilde_bell_sum_rules
    location: "Sect. 3"
    quantity: "a~ = a(1/8, 3/16, 3/8) is bell-shaped with the sum rules"
    published: true
    kind: property
    property: bell_shaped
    masks: [a_tilde]
  - id: pitolli2014:thm1:random
    location: "Theorem 1"
    quantity: "bell-shaped + sum rules => monotonicity preserving (random exact test)"
    published: true
    kind: random_theorem
    theorem: 1
  - id: pitolli2014:thm2:random
    location: "Theorem 2"
    quantity: "bell-shaped + factor (1+z+z^2)^2 => convexity preserving (random exact test)"
    published: true
    explain: "Bell shape and the factor (1+z+z^2)^2 do not make a/(1+z+z^2)^2 positive; the proof needs d^1 bell-shaped, which the counterexample lacks."
    kind: random_theorem
    theorem: 2
  - id: pitolli2014:fig1:b3_convexity
    location: "Fig. 1 / Sect. 4"
    quantity: "S_b3 keeps the convexity of {0,5,8,9,8,5,0} (4 steps)"
    published: true
    kind: shape_kept
    mask: b3
    data: [0, 5, 8, 9, 8, 5, 0]
    order: 2
    steps: 4
  - id: pitolli2014:fig1:a_tilde_convexity
    location: "Fig. 1 / Sect. 4"
    quantity: "S_a~ keeps the convexity of {0,5,8,9,8,5,0} (4 steps)"
    published: false
    kind: shape_kept
    mask: a_tilde
    data: [0, 5, 8, 9, 8, 5, 0]
    order: 2
    steps: 4
  - id: pitolli2014:sect4:d1_b3_bell
    location: "Sect. 4, after Theorem 2"
    quantity: "first divided-difference mask of b3 is bell-shaped"
    published: true
    kind: property
    property: d1_bell_shaped
    masks: [b3]
  - id: pitolli2014:sect4:d1_a_tilde_not_bell
    location: "Sect. 4, after Theorem 2"
    quantity: "first divided-difference mask of a~ is bell-shaped"
    published: false
    kind: property
    property: d1_bell_shaped
    masks: [a_tilde]
  - id: pitolli2014:sect4:d1_a_tilde_no_sum_rules
    location: "Sect. 4, after Theorem 2"
    quantity: "first divided-difference mask of a~ satisfies (2.8)"
    published: false
    kind: property
    property: d1_satisfies_sum_rules
    masks: [a_tilde]
  - id: pitolli2014:sect5:bN_is_a1N
    location: "Sect. 5"
    quantity: "b_3 = a_{1,3}"
    published: true
    kind: masks_equal
    a: b3
    b: a_g1_n3
  - id: pitolli2014:eq5.1:is_a_gamma3
    location: "Sect. 5, (5.1)"
    quantity: "(5.1) = a_{gamma,3} at gamma = 3/2^3"
    published: true
    kind: masks_equal
    a: a_tilde_2
    b: a_g3o8_n3
  - id: pitolli2014:eq5.2:is_a_gamma6
    location: "Sect. 5, (5.2)"
    quantity: "(5.2) equals a_{gamma,6} at gamma = 3/2^7 (paper: 'approximately', about 3%)"
    published: false
    kind: masks_equal
    a: a_tilde_4
    b: a_g3o128_n6
    note: "see table_a_tilde_4_vs_a_gamma_6 for the size of the difference in several norms"
  - id: pitolli2014:eq5.1:bell_dd_1_2
    location: "Sect. 5, after (5.2)"
    quantity: "a~2 has bell-shaped divided-difference masks of orders 1-2"
    published: true
    kind: bell_difference_masks
    mask: a_tilde_2
    orders: [1, 2]
  - id: pitolli2014:eq5.2:bell_dd_1_4
    location: "Sect. 5, after (5.2)"
    quantity: "a~4 has bell-shaped divided-difference masks of orders 1-4"
    published: true
    kind: bell_difference_masks
    mask: a_tilde_4
    orders: [1, 2, 3, 4]
  - id: pitolli2014:eq5.4:bell_dd_gamma025_n3
    location: "Sect. 5, after (5.4)"
    quantity: "a_{1/4,3} has bell-shaped divided-difference masks for l <= N-1 = 2"
    published: true
    kind: bell_difference_masks
    mask: a_g025_n3
    orders: [1, 2]
  - id: pitolli2014:eq5.1:c2
    location: "Sect. 5, (5.1)"
    quantity: "S_{a~2} is C^2"
    published: 2
    kind: smoothness
    mask: a_tilde_2
  - id: pitolli2014:eq5.2:c4
    location: "Sect. 5, (5.2)"
    quantity: "S_{a~4} is C^4"
    published: 4
    kind: smoothness
    mask: a_tilde_4
  - id: pitolli2014:sect5:a_gamma6_c5
    location: "Sect. 5"
    quantity: "S_{a_{3/128,6}} is C^5"
    published: 5
    kind: smoothness
    mask: a_g3o128_n6
  - id: pitolli2014:eq5.5:c2
    location: "Sect. 5, (5.5)"
    quantity: "4-point scheme (5.5) is C^2 (mu = 7/81)"
    published: 2
    kind: smoothness
    mask: four_point_7o81
  - id: pitolli2014:fig5:closer_than_4pt
    location: "Fig. 5 / Sect. 5"
    quantity: "S_{a_{0.25,2}} curve closer to the control polygon than the 4-point curve (mean distance)"
    published: true
    kind: result_value
    result: pitolli2014_fig5
    compare: less
    left: [distances, a_g025_n2, mean_distance]
    right: [distances, four_point_7o81, mean_distance]
    note: "on our chosen polygon (the paper's is not published)"
  # --------------------------- Alshammari (2025) -------------------------------------
  - id: alshammari2025:eq8:symbol_equals_rules
    location: "eq. (8) vs rules (4)"
    quantity: "symbol (8) equals the mask of rules (4) (psi0 = 3/7)"
    published: true
    kind: masks_equal
    a: ra_3o7
    b: ra_symbol_3o7
  - id: alshammari2025:table1:psi0_is_rd
    location: "Table 1 / Remark 1"
    quantity: "psi0 = 0 gives R_D (4-point Deslauriers-Dubuc)"
    published: true
    kind: masks_equal
    a: ra_0
    b: rd_4pt
  - id: alshammari2025:table1:psi1_is_cubic_bspline
    location: "Table 1 / Remark 1 / Sect. 5"
    quantity: "psi0 = 1 gives the cubic B-spline R_B"
    published: true
    explain: "R_A(1) = (1+z+z^2)^3 (1+z^2+z^4)/27 (shifted), an 11-entry mask; the cubic B-spline b3 has 9 entries."
    kind: masks_equal
    a: ra_1
    b: b3
    up_to_shift: true
  - id: alshammari2025:remark1:rb_mask_sum_rules
    location: "Remark 1"
    quantity: "R_B mask printed in Remark 1 (10 entries) satisfies the sum rules"
    published: true
    explain: "The R_B mask of Remark 1 and Table 1 lists 10 entries (one 13/27 is missing) and sums to 68/27 instead of 3."
    kind: property
    property: satisfies_sum_rules
    masks: [rb_remark1]
  - id: alshammari2025:sect5:b_mask_is_psi1
    location: "Sect. 5, eq. (15)"
    quantity: "mask B of Sect. 5 equals R_A(1)"
    published: true
    kind: masks_equal
    a: rb_sect5
    b: ra_1
  - id: alshammari2025:thm4:c0_range
    location: "Theorem 4 proof"
    quantity: "C^0 (L = 1) range of psi0"
    published: ["-25/14", "53/14"]
    kind: interval_l1
    family: alshammari
    k: 0
  - id: alshammari2025:thm4:c1_range
    location: "Theorem 4 proof"
    quantity: "C^1 (L = 1) range of psi0"
    published: ["-1/14", "13/7"]
    kind: interval_l1
    family: alshammari
    k: 1
  - id: alshammari2025:thm4:c2_range
    location: "Theorem 4 proof"
    quantity: "C^2 (L = 1) range of psi0"
    published: ["1/7", "10/7"]
    kind: interval_l1
    family: alshammari
    k: 2
  - id: alshammari2025:thm4:c3_range
    location: "Theorem 4"
    quantity: "C^3 range of psi0: 4/7 < psi0 < 1"
    published: ["4/7", "1"]
    kind: interval_l1
    family: alshammari
    k: 3
  - id: alshammari2025:thm4:m1
    location: "Theorem 4 proof, m^[1]"
    quantity: "first divided-difference mask at psi0 = 3/7"
    published: ["-1/27", "2/27", "8/27", "20/27", "23/27", "20/27", "8/27", "2/27", "-1/27"]
    kind: coefficients
    mask: ra_3o7
    divided_difference: 1
    note: "printed m^[1] evaluated at psi0 = 3/7"
  - id: alshammari2025:thm4:m2
    location: "Theorem 4 proof, m^[2]"
    quantity: "second divided-difference mask at psi0 = 3/7"
    published: ["-1/9", "1/3", "2/3", "11/9", "2/3", "1/3", "-1/9"]
    kind: coefficients
    mask: ra_3o7
    divided_difference: 2
    note: "printed m^[2] evaluated at psi0 = 3/7"
  - id: alshammari2025:thm4:m3
    location: "Theorem 4 proof, m^[3]"
    quantity: "third divided-difference mask at psi0 = 3/7"
    published: ["-1/3", "4/3", "1", "4/3", "-1/3"]
    kind: coefficients
    mask: ra_3o7
    divided_difference: 3
    note: "printed m^[3] evaluated at psi0 = 3/7"
  - id: alshammari2025:thm4:m4
    location: "Theorem 4 proof, m^[4]"
    quantity: "fourth divided-difference mask at psi0 = 3/7"
    published: ["-1", "5", "-1"]
    kind: coefficients
    mask: ra_3o7
    divided_difference: 4
    note: "printed m^[4] evaluated at psi0 = 3/7"
  - id: alshammari2025:thm4:c3_psi_5o7
    location: "Theorem 4"
    quantity: "R_A(5/7) is C^3"
    published: 3
    kind: smoothness
    mask: ra_5o7
  - id: alshammari2025:fig4:c0_label_psi_m1o5
    location: "Fig. 4 (a)"
    quantity: "psi0 = -1/5 gives only C^0 (label of panel (a)): smoothness claimed C^1 is checked"
    published: 1
    kind: smoothness
    mask: ra_m1o5
    note: "the figure labels it C^0; a match here means it is in fact at least C^1"
  - id: alshammari2025:thm1:constant
    location: "Theorem 1"
    quantity: "R_A^inf q^0 = q + (psi0/81) q'' for cubic q"
    published: "psi0/81"
    explain: "Exact limits of sampled quadratics and cubics give R_A^inf q^0 = q + (7 psi0/24) q''; the induction (10) drops the psi-terms created at every level."
    kind: theorem1_constant
    psi_values: ["1/3", "5/7", "1"]
  - id: alshammari2025:sect3:reproduces_linear
    location: "Sect. 3.2"
    quantity: "R_A reproduces exactly polynomials of degree 1 (psi0 = 3/7, 5/7)"
    published: 1
    kind: reproduction_degree
    masks: [ra_3o7, ra_5o7]
  - id: alshammari2025:sect4:support
    location: "Sect. 4.1"
    quantity: "support of the basic limit function"
    published: ["-5/2", "5/2"]
    kind: support
    mask: ra_3o7
  - id: alshammari2025:table2:orders_g1
    location: "Table 2, order g1"
    quantity: "approximation order log3(e_i/e_(i+1)) for g1 = x^4"
    published: ["4.0", "4.0", "4.0", "4.0", "4.0", "4.0"]
    kind: table2_orders
    function: g1
  - id: alshammari2025:table2:orders_g2
    location: "Table 2, order g2"
    quantity: "approximation order for g2 = x^4 cos x"
    published: ["4.0", "4.0", "4.0", "4.0", "4.0", "4.0"]
    kind: table2_orders
    function: g2
  - id: alshammari2025:table2:values_g1
    location: "Table 2, max error g1"
    quantity: "maximum errors for g1, i0 = 1..7"
    published: ["9.5e-5", "1.17e-6", "1.4e-8", "1.79e-10", "2.21e-12", "2.72e-14", "3.36e-16"]
    explain: "No reading of psi0 and of the grid reproduces the printed errors; the printed column is almost exactly C 81^-i0."
    kind: table2_values
    function: g1
  - id: alshammari2025:table2:values_g2
    location: "Table 2, max error g2"
    quantity: "maximum errors for g2, i0 = 1..7"
    published: ["9.4e-5", "1.2e-6", "1.4e-8", "1.8e-10", "2.2e-12", "2.7e-14", "3.34e-16"]
    explain: "As for g1."
    kind: table2_values
    function: g2
  - id: alshammari2025:ex5:monotone_psi_3o7
    location: "Example 5 / Fig. 5"
    quantity: "limit of Table 3 data is monotone for psi0 = 3/7"
    published: true
    kind: result_value
    result: alshammari2025_fig5
    compare: equal
    path: [verdicts, "psi0 = 3/7", kept]
  - id: alshammari2025:ex5:monotone_psi_6o7
    location: "Example 5 / Fig. 5"
    quantity: "limit of Table 3 data is monotone for psi0 = 6/7"
    published: true
    kind: result_value
    result: alshammari2025_fig5
    compare: equal
    path: [verdicts, "psi0 = 6/7", kept]
  - id: alshammari2025:ex6:convex_psi_2o7
    location: "Example 6 / Fig. 6"
    quantity: "limit of Table 5 data is convex for psi0 = 2/7"
    published: true
    explain: "For psi0 = 2/7 the exact second derivative of the limit of the Table 5 data is negative somewhere, so that limit is not convex (2/7 lies outside the recommended range (16))."
    kind: result_value
    result: alshammari2025_fig6
    compare: equal
    path: [verdicts, "psi0 = 2/7", kept]
  - id: alshammari2025:ex6:convex_psi_6o7
    location: "Example 6 / Fig. 6"
    quantity: "limit of Table 5 data is convex for psi0 = 6/7"
    published: true
    kind: result_value
    result: alshammari2025_fig6
    compare: equal
    path: [verdicts, "psi0 = 6/7", kept]
  - id: alshammari2025:relation:pitolli_a_gamma4
    location: "not stated in the paper (found by exact algebra)"
    quantity: "R_A(5/7) is the ternary quartic B-spline b_4 shifted; in general R_A(psi0) = z^-5 a_{7 psi0 - 4, 4} of Pitolli (5.4)"
    published: true
    kind: masks_equal
    a: ra_5o7
    b: b4
    up_to_shift: true
    note: "a finding, not a published claim: the relation is proved for all psi0 in tests/test_families.py"
  - id: alshammari2025:eq17:rb_difference_rules
    location: "eq. (17)"
    quantity: "first divided-difference rules of R_B (as a mask, index -4..4)"
    published: ["1/9", "2/9", "4/9", "4/9", "5/9", "4/9", "4/9", "2/9", "1/9"]
    kind: coefficients
    mask: ra_1
    divided_difference: 1
    note: "mask assembled from the three rules of (17); R_B = R_A(1), the mask B of Sect. 5"
  - id: alshammari2025:eq22:rb_second_difference_rules
    location: "Lemma 3, eq. (22)"
    quantity: "second divided-difference rules of R_B (as a mask, index -3..3)"
    published: ["1/3", "1/3", "2/3", "1/3", "2/3", "1/3", "1/3"]
    kind: coefficients
    mask: ra_1
    divided_difference: 2
    note: "mask assembled from the three rules of (22)"
  - id: alshammari2025:lemma4:second_difference_psi
    location: "Lemma 4, eq. (23)"
    quantity: "second divided-difference mask of R_A(5/7) (rules 3n+1, 3n+2 free of psi0)"
    published: ["1/9", "1/3", "2/3", "7/9", "2/3", "1/3", "1/9"]
    kind: coefficients
    mask: ra_5o7
    divided_difference: 2
    note: "(23) evaluated at psi0 = 5/7 with D^3 g_n = 3^i (D^2 g_n - D^2 g_(n-1)); consistent with m^[2]"
  - id: alshammari2025:lemma5:zeros
    location: "Lemma 5, eq. (24)"
    quantity: "nabla(D^3 g^(i+1)) vanishes at positions 3n+1 and 3n+2 (psi0 = 5/7)"
    published: true
    kind: lemma5_zeros
    mask: ra_5o7
    explain: "Lemma 5 is false: one step of R_A multiplies the fourth differences of each residue class by a nonzero tap of m^[4]."
  - id: alshammari2025:ex5:table3_is_logistic
    location: "Example 5, Tables 3 and 4"
    quantity: "Table 3 samples the monotone function whose derivative is Table 4 (the logistic function)"
    published: true
    kind: samples_function
    candidate: logistic
    x: [-5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5]
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    explain: "Table 4 is the derivative of the logistic function 1/(1+e^-x), but Table 3 departs from the logistic function for x >= -3 (0.71 instead of 0.73 at x = 1, 0.91 instead of 0.88 at x = 2)."
  - id: alshammari2025:ex5:table4_is_logistic_derivative
    location: "Example 5, Table 4"
    quantity: "Table 4 samples the derivative of the logistic function"
    published: true
    kind: samples_function
    candidate: logistic_derivative
    x: [-5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5]
    y: ["0.007", "0.018", "0.045", "0.105", "0.197", "0.250", "0.197", "0.105", "0.045", "0.018", "0.007"]
  - id: alshammari2025:ex6:table5_is_exp_sq
    location: "Example 6, Table 5"
    quantity: "Table 5 samples exp((x-2)^2)"
    published: true
    kind: samples_function
    candidate: exp_sq
    x: [0, "1/2", 1, "3/2", 2, "5/2", 3, "7/2", 4]
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    note: "the paper does not name the function; the match is found here"
  - id: alshammari2025:ex5:condition_m
    location: "Example 5"
    quantity: "Table 3 data fulfil Condition-M (psi0 = 5/7)"
    published: true
    kind: condition_m
    psi0: "5/7"
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    explain: "Condition-M needs Dg_n >= (1-psi0)/c |D^3 g_n|; at the flat end Dg_n = 0 while D^3 g_n != 0, so no c > 0 works."
  - id: alshammari2025:ex6:condition_a
    location: "Example 6"
    quantity: "Table 5 data fulfil Condition-A (psi0 = 5/7)"
    published: true
    kind: condition_a
    psi0: "5/7"
    h: "1/2"
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
  - id: alshammari2025:fig3:psi0_text_vs_caption
    location: "Example 3 text vs Figure 3 caption"
    quantity: "psi0 used for Figure 3"
    published: true
    kind: printed_consistency
    values: {example3_text: "5/7", figure3_caption: "6/7"}
    explain: "Example 3 says psi0 = 5/7, the caption of Figure 3 says 6/7; fig3 draws both."
  - id: alshammari2025:ex1:psi0_rule
    location: "Example 1 vs eq. (5)"
    quantity: "the choice of psi0 for data at density 3^-i0"
    published: true
    kind: printed_consistency
    values: {example1: "psi0 = 3^-i0 (tau = 1)", eq5: "psi0 = tau 3^-2i0"}
    explain: "Example 1 says psi0 = 3^-i0 'which corresponds to tau = 1 in (5)', but (5) is psi0 = tau 3^-2i0; Table 2 is computed for both readings and only (5) gives the printed orders."
