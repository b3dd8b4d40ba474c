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
  pitolli2014_a_gamma_range:
    location: "Pitolli Sect. 5, after (5.3): 'where 0 <= gamma <= 3/2 is a shape parameter'; a_{gamma,N} is C^(N-1) for any admissible gamma"
    gamma: ["0", "3/2"]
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
  # ====================================== Pitolli (2014) ======================================
  # ---- Sect. 2 ----
  - id: pitolli2014:eq2.8:factor_d1
    location: "Sect. 2, after (2.9)"
    quote: 'can be factorized as  $a(z) = (1 + z + z^2) d(z)$ , where the *difference symbol*'
    quantity: 'masks with the sum rules (2.8) have $a(z) = (1+z+z^2) d(z)$ with $d(1) = 1$ (random bell-shaped masks)'
    published: true
    kind: random_bell
    property: d_at_1_is_1
  - id: pitolli2014:eq2.11:difference_scheme
    location: "eq. (2.11)"
    quote: '$$S_{\mathbf{d}} \Delta \lambda = \Delta (S_{\mathbf{a}} \lambda), \tag{2.11}$$'
    quantity: '$\Delta(S_a \lambda) = S_d \Delta \lambda$ with $d = a/(1+z+z^2)$: factor 1'
    published: "1"
    kind: difference_factor
    order: 1
    masks: [b3, a_tilde, a_g025_n3]
  - id: pitolli2014:eq2.13:derivative
    location: "eq. (2.13)"
    quote: '$$\varphi_{\mathbf{a}}^{(\ell)} = S_{\mathbf{d}}^\ell \delta, \quad 1 \leq \ell \leq m, \tag{2.13}$$ … where  $S_{\mathbf{d}}^\ell$  is the subdivision operator associated with the  $\ell$ -order *divided difference symbol*'
    quantity: '$\varphi_a^{(\ell)}$ equals the basic limit function of $d^\ell$ ($\ell = 1$, $b_2$ and $b_3$)'
    published: true
    kind: derivative_identity
    order: 1
    masks: [b2, b3]
    corrected: false
    explain: '$\varphi_a''$ is the backward difference of $\varphi_{d^1}$ ($\varphi_{b_2}'' = B_1 - B_1(\cdot-1)$); as printed the derivative would have integral 1 instead of 0. Correct: $\varphi_a^{(\ell)} = \nabla^\ell S_{d^\ell}^\infty \delta$.'
  - id: pitolli2014:eq2.14:divided_difference_factor
    location: "eq. (2.14)"
    quote: '$$d^\ell(z) = (1 + z + z^2)^{-\ell} 3^\ell a(z), \quad 1 \leq \ell \leq m. \tag{2.14}$$'
    quantity: 'divided second differences $3^{2k} \Delta^2 \lambda^k$ are refined by $3^2 a/(1+z+z^2)^2$'
    published: "9"
    kind: difference_factor
    order: 2
    divided: true
    masks: [b3, a_g025_n3]
  - id: pitolli2014:eq2.17:equals_eq2.16
    location: "eq. (2.17) vs (2.16)"
    quote: '$$b_{\alpha,N} = \frac{1}{3^N} \sum_{\beta=\lceil(\alpha+1)/2\rceil}^{\alpha} \binom{N+1}{\beta} \binom{\beta}{\alpha-\beta}, \quad 0 \leq \alpha \leq 2(N+1). \tag{2.17}$$'
    quantity: 'explicit B-spline coefficients (2.17), as printed, equal (2.16) for $N = 1, \dots, 8$'
    published: true
    corrected: false
    explain: 'As printed, the sum starts at $\lceil(\alpha+1)/2\rceil$ and drops the $\beta = \alpha/2$ term for even $\alpha$ ($b_{0,N}$ comes out 0); with $\lceil\alpha/2\rceil$ it equals (2.16).'
    kind: formulas_equal
    max_N: 8
    evidence: pitolli2014/table_bspline_formulas.csv
  - id: pitolli2014:sect2:b0_sum_rules_not_bell
    location: "Sect. 2, after (2.17)"
    quote: 'is the unique mask of support  $[0, 2]$  satisfying the basic sum rules, so that there are no bell-shaped masks with support  $[0, 2]$  satisfying (2.8)'
    quantity: '$b_0 = \{1,1,1\}$ is the only mask on $[0,2]$ with (2.8) and it is not bell-shaped'
    published: true
    kind: b0_unique
  - id: pitolli2014:sect2:bN_bell_shaped
    location: "Sect. 2, after (2.17)"
    quote: 'For any  $N \geq 1$ ,  $\mathbf{b}_N$  is bell-shaped and the symbol  $b_N(z)$  satisfies the basic sum rules.'
    quantity: '$b_N$ bell-shaped for $N = 1, \dots, 8$'
    published: true
    kind: family_property
    family: bspline
    property: bell_shaped
    grid: {N: [1, 2, 3, 4, 5, 6, 7, 8]}
  - id: pitolli2014:sect2:bN_sum_rules
    location: "Sect. 2, after (2.17)"
    quote: 'For any  $N \geq 1$ ,  $\mathbf{b}_N$  is bell-shaped and the symbol  $b_N(z)$  satisfies the basic sum rules.'
    quantity: '$b_N$ satisfies (2.8) for $N = 1, \dots, 8$'
    published: true
    kind: family_property
    family: bspline
    property: sum_rules
    grid: {N: [1, 2, 3, 4, 5, 6, 7, 8]}
  - id: pitolli2014:sect2:masks11_convexity
    location: "Sect. 2, end"
    quote: 'the masks in [11] generate not only monotonicity preserving but also convexity preserving approximations'
    quantity: '$a_{\gamma,N}$ ($N = 2, \dots, 6$, $\gamma \in [0, 3/2]$) preserve the sign of $\Delta$ and $\Delta^2$ for all data'
    published: 2
    kind: shape_order_at_least
    family: a_gamma_n
    grid: {N: [2, 3, 4, 5, 6], gamma: ["0", "1/4", "3/4", "1", "3/2"]}
    note: '$N \ge 2$: (5.3) also defines $N = 1$ (from $b_0$), where $a_{\gamma,1}$ has one factor $(1+z+z^2)$ and is not convexity preserving for $\gamma \ne 1$; the Sect. 2 sentence is generic (the masks of [11] can generate convexity preserving approximations) and the paper uses $N \ge 2$ in Sect. 5'
  - id: pitolli2014:sect2:limit_functions_positive
    location: "Sect. 2, after (2.15)"
    quote: 'so that refinable functions associated with bell-shaped masks are always positive'
    quantity: "basic limit functions of the named bell-shaped masks are positive inside their support"
    published: true
    kind: basic_limit_positive
    masks: [b1, b2, b3, a_tilde, a_tilde_2, a_g075_n2, a_g025_n3]
  - id: pitolli2014:sect5:optimal_order
    location: "Sect. 5, after (5.4)"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. … The subdivision scheme  $S_{a_{\gamma,N}}$  has *optimal shape-preserving properties* in the sense that it preserves the highest – w.r.t. to the mask support – possible order differences'
    quantity: '$a_{\gamma,N}$ reaches the largest order of sign-preserved differences its support allows ($N+1$, as $b_N$), $\gamma \in (0, 3/2]$, $N = 2, 3$'
    published: true
    kind: optimal_shape_order
    family: a_gamma_n
    grid: {N: [2, 3], gamma: ["1/4", "1/2", "3/4", "1", "3/2"]}
    corrected: false
    explain: 'With the support $[0, 2(N+1)]$ the B-spline $b_N = a_{1,N}$ preserves differences up to order $N+1$; $a_{\gamma,N}$ with $\gamma \ne 1$ reaches $N$ (and Pitolli''s sentence claims $N-1$), so only $\gamma = 1$ is optimal in this sense.'
  # ---- Sect. 3 ----
  - id: pitolli2014:sect3:abc_sum_rules
    location: 'Sect. 3, $a(\gamma, \zeta, \eta)$'
    quote: 'whose coefficients satisfy the basic sum rules (2.8)'
    quantity: '$a(\gamma, \zeta, \eta)$ satisfies (2.8) (random exact parameters)'
    published: true
    kind: random_family
    property: sum_rules
  - id: pitolli2014:sect3:abc_bell_region
    location: 'Sect. 3, $a(\gamma, \zeta, \eta)$'
    quote: 'in order  $\mathbf{a}(\gamma, \zeta, \eta)$  be bell-shaped'
    quantity: '$0 < \gamma < \zeta < \eta < 1-\gamma-\eta < 1-2\zeta$ makes $a(\gamma, \zeta, \eta)$ bell-shaped (random exact parameters)'
    published: true
    kind: random_family
    property: bell_if_inequalities
  - id: pitolli2014:sect3:abc_b3_member
    location: "Sect. 3"
    quote: 'is the ternary mask of the cardinal B-spline of degree 3'
    quantity: '$a(1/27, 4/27, 10/27) = b_3$'
    published: true
    kind: masks_equal
    a: b3
    b: abc_b3
  - id: pitolli2014:sect3:b3_printed
    location: "Sect. 3"
    quote: '\left\{ \frac{1}{27}, \frac{4}{27}, \frac{10}{27}, \frac{16}{27}, \frac{19}{27}, \frac{16}{27}, \frac{10}{27}, \frac{4}{27}, \frac{1}{27} \right\} \equiv \mathbf{b}_3'
    quantity: 'printed coefficients of $b_3$ against (2.16)'
    published: ["1/27", "4/27", "10/27", "16/27", "19/27", "16/27", "10/27", "4/27", "1/27"]
    kind: coefficients
    mask: b3
  - id: pitolli2014:sect3:a_tilde_printed
    location: "Sect. 3"
    quote: '\left\{ \frac{1}{8}, \frac{3}{16}, \frac{3}{8}, \frac{1}{2}, \frac{5}{8}, \frac{1}{2}, \frac{3}{8}, \frac{3}{16}, \frac{1}{8} \right\} \equiv \tilde{\mathbf{a}}'
    quantity: 'printed $\tilde{a}$ equals $a(1/8, 3/16, 3/8)$'
    published: ["1/8", "3/16", "3/8", "1/2", "5/8", "1/2", "3/8", "3/16", "1/8"]
    kind: coefficients
    mask: abc_a_tilde
  - id: pitolli2014:sect3:a_tilde_bell_sum_rules
    location: "Sect. 3"
    quote: 'in order  $\mathbf{a}(\gamma, \zeta, \eta)$  be bell-shaped'
    quantity: '$\tilde{a} = a(1/8, 3/16, 3/8)$ is bell-shaped'
    published: true
    kind: property
    property: bell_shaped
    masks: [a_tilde]
  - id: pitolli2014:thm1:random
    location: "Theorem 1"
    quote: 'Any subdivision scheme associated with a bell-shaped mask satisfying the basic sum rules is monotonicity preserving.'
    quantity: 'bell-shaped + sum rules $\Rightarrow$ monotonicity preserving (random exact test)'
    published: true
    kind: random_theorem
    theorem: 1
  - id: pitolli2014:thm1:d_support
    location: "Theorem 1, proof"
    quote: 'with  $\text{supp } \mathbf{d} = [0, 2N]$'
    quantity: '$\mathrm{supp}\, d = [0, 2N]$ (random bell-shaped masks)'
    published: true
    kind: random_bell
    property: d_support_0_2N
  - id: pitolli2014:eq3.4:identity
    location: "eq. (3.4)"
    quote: '$$a_\alpha = d_\alpha + d_{\alpha-1} + d_{\alpha-2}, \quad 0 \leq \alpha \leq 2(N + 1), \tag{3.4}$$'
    quantity: '$a_\alpha = d_\alpha + d_{\alpha-1} + d_{\alpha-2}$ (random bell-shaped masks)'
    published: true
    kind: random_bell
    property: eq3_4
  - id: pitolli2014:eq3.5:identity
    location: "eq. (3.5)"
    quote: '$$d_{3\alpha+r} = \sum_{\beta=0}^{\alpha} \Delta a_{3\beta+r}, \quad r = 0, 1, 2. \tag{3.5}$$'
    quantity: '$d_{3\alpha + r} = \sum_{\beta \le \alpha} \Delta a_{3\beta + r}$ (random bell-shaped masks)'
    published: true
    kind: random_bell
    property: eq3_5
  - id: pitolli2014:thm1:d_positive
    location: "Theorem 1, proof"
    quote: 'so that  $d_\alpha > 0$  for  $0 \leq \alpha \leq N$'
    quantity: "d positive (random bell-shaped masks)"
    published: true
    kind: random_bell
    property: d_positive
  - id: pitolli2014:thm1:d_symmetric
    location: "Theorem 1, proof"
    quote: '$d_{2N-\alpha} = d_\alpha$  and the claim follows'
    quantity: "d symmetric (random bell-shaped masks)"
    published: true
    kind: random_bell
    property: d_symmetric
  - id: pitolli2014:eq3.2:difference_scheme
    location: "eq. (3.2)-(3.3)"
    quote: '$$\Delta\lambda^{k+1} = \Delta(S_{\mathbf{a}}\lambda^k) = S_{\mathbf{d}}(\Delta\lambda^k), \tag{3.2}$$'
    quantity: '$\Delta \lambda^{k+1} = S_d \Delta \lambda^k$ with $d = (1+z+z^2)^{-1} a(z)$: factor 1'
    published: "1"
    kind: difference_factor
    order: 1
    masks: [a_tilde, a_g075_n2]
  - id: pitolli2014:fig1:data_convex
    location: "Fig. 1 caption / Sect. 3"
    quote: 'when applied to the convex starting sequence  $\lambda = \{0, 5, 8, 9, 8, 5, 0\}$'
    quantity: '$\lambda = \{0,5,8,9,8,5,0\}$ is convex ($\Delta^2 \ge 0$)'
    published: true
    kind: data_property
    property: convex
    y: [0, 5, 8, 9, 8, 5, 0]
    corrected: false
    explain: '$\Delta^2 \lambda = -2$ throughout: the sequence is concave; Fig. 1 shows the preservation of concavity (''resp. negative'' in Definition 2).'
  # ---- Sect. 4 ----
  - id: pitolli2014:fig1:b3_convexity
    location: "Fig. 1 / Sect. 4"
    quote: 'Now, Fig. 1 shows that the B-spline subdivision scheme  $\mathcal{S}_{\mathbf{b}_3}$  preserves the convexity'
    quantity: '$S_{b_3}$ keeps the sign of $\Delta^2$ of $\{0,5,8,9,8,5,0\}$ (4 steps)'
    published: true
    kind: shape_kept
    mask: b3
    data: [0, 5, 8, 9, 8, 5, 0]
    order: 2
    steps: 4
  - id: pitolli2014:fig1:a_tilde_convexity
    location: "Fig. 1 / Sect. 4"
    quote: 'while the scheme  $\mathcal{S}_{\tilde{\mathbf{a}}}$  does not'
    quantity: '$S_{\tilde{a}}$ keeps the sign of $\Delta^2$ of $\{0,5,8,9,8,5,0\}$ (4 steps)'
    published: false
    kind: shape_kept
    mask: a_tilde
    data: [0, 5, 8, 9, 8, 5, 0]
    order: 2
    steps: 4
  - id: pitolli2014:eq4.4:factor
    location: "eq. (4.3)-(4.4)"
    quote: '$$\Delta^2 \lambda^{k+1} = \Delta^2(\mathcal{S}_{\mathbf{a}} \lambda^k) = \mathcal{S}_{\mathbf{c}}(\Delta^2 \lambda^k), \tag{4.3}$$ … $$c(z) = (1 + z + z^2)^{-2} 3a(z). \tag{4.4}$$'
    quantity: '$\Delta^2(S_a \lambda) = S_c \Delta^2 \lambda$ (plain $\Delta^2$ of (4.2)) with $c = \kappa a/(1+z+z^2)^2$: printed $\kappa = 3$'
    published: "3"
    kind: difference_factor
    order: 2
    masks: [b3, a_g025_n3]
    corrected: "1"
    explain: '(4.3) holds with $c = a(z)/(1+z+z^2)^2$ (no factor); for divided differences (2.14) gives $3^2$. Neither reading gives 3; positivity of $c$, the point of Sect. 4, is unaffected.'
  - id: pitolli2014:sect4:d1_bell_if_factor2
    location: "Sect. 4, before (4.5)"
    quote: 'when  $a(z)$  is bell-shaped and has a factor  $(1 + z + z^2)^2$ , then  $d^1(z)$  is bell-shaped'
    quantity: 'bell-shaped + factor $(1+z+z^2)^2$ $\Rightarrow$ $d^1$ bell-shaped (random exact masks)'
    published: true
    kind: random_bell
    property: d1_bell
    factor: 2
    corrected: false
    explain: 'A bell-shaped mask with the factor $(1+z+z^2)^2$ can have a $d^1$ that is not bell-shaped (counterexample in the computed column); this is why Theorem 2 fails.'
  - id: pitolli2014:sect4:d1_sum_rules_if_factor2
    location: "Sect. 4, before (4.5)"
    quote: 'then  $d^1(z)$  is bell-shaped and satisfies the basic sum rules'
    quantity: 'factor $(1+z+z^2)^2$ $\Rightarrow$ $d^1$ satisfies (2.8) (random exact masks)'
    published: true
    kind: random_bell
    property: d1_sum_rules
    factor: 2
  - id: pitolli2014:eq4.5:factor
    location: "eq. (4.5) vs (4.4) and (2.14)"
    quote: '$$c(z) = (1 + z + z^2)^{-1} d^1(z) \tag{4.5}$$'
    quantity: '$(1+z+z^2)^{-1} d^1(z)$ with $d^1 = 3a/(1+z+z^2)$ of (2.14) equals $\kappa a/(1+z+z^2)^2$ with the $\kappa = 3$ printed in (4.4)'
    published: "3"
    kind: quotient_factor
    order: 1
    box_power: 1
    masks: [b3, a_g025_n3, a_tilde_2]
    note: "(4.5) restates (4.4) under (2.14); the factor 3 that breaks (4.3) is the erratum of `eq4.4:factor`, not a second defect"
  - id: pitolli2014:eq4.5:degree
    location: "after (4.5)"
    quote: 'is a Laurent polynomial of degree  $2(N - 1)$'
    quantity: '$c$ has degree $2(N-1)$ (random bell-shaped masks with factor $(1+z+z^2)^2$)'
    published: true
    kind: random_bell
    property: c_degree_2N_minus_2
    factor: 2
  - id: pitolli2014:eq4.6:identity
    location: "eq. (4.6)"
    quote: '$$d_\alpha^1 = c_\alpha + c_{\alpha-1} + c_{\alpha-2}, \quad 0 \leq \alpha \leq 2N, \tag{4.6}$$'
    quantity: '$d^1_\alpha = c_\alpha + c_{\alpha-1} + c_{\alpha-2}$ (random masks)'
    published: true
    kind: random_bell
    property: eq4_6
    factor: 2
  - id: pitolli2014:eq4.7:identity
    location: "eq. (4.7)"
    quote: '$$c_{3\alpha+r} = \sum_{\beta=0}^{\alpha} \Delta d_{3\beta+r}^1, \quad r = 0, 1, 2. \tag{4.7}$$'
    quantity: '$c_{3\alpha + r} = \sum \Delta d^1_{3\beta + r}$ (random masks)'
    published: true
    kind: random_bell
    property: eq4_7
    factor: 2
  - id: pitolli2014:sect4:c_positive_if_d1_bell
    location: "after (4.7)"
    quote: 'Due to the bell-shape property of  $\mathbf{d}^1$ , the mask  $\mathbf{c}$  is symmetric and positive'
    quantity: '$d^1$ bell-shaped $\Rightarrow$ $c$ positive (random masks)'
    published: true
    kind: random_bell
    property: c_positive_if_d1_bell
    factor: 2
  - id: pitolli2014:thm2:random
    location: "Theorem 2"
    quote: 'Any subdivision scheme associated with a bell-shaped mask  $\mathbf{a}$  such that its symbol  $a(z)$  has a factor  $(1 + z + z^2)^2$  is convexity preserving.'
    quantity: 'bell-shaped + factor $(1+z+z^2)^2$ $\Rightarrow$ convexity preserving (random exact test)'
    published: true
    corrected: false
    explain: 'Bell shape and the factor $(1+z+z^2)^2$ do not make $a/(1+z+z^2)^2$ positive; the proof needs $d^1$ bell-shaped, which the counterexample lacks.'
    kind: random_theorem
    theorem: 2
  - id: pitolli2014:thm2:c2
    location: "after Theorem 2"
    quote: 'Any subdivision scheme associated with a bell-shaped mask  $\mathbf{a}$  such that its symbol  $a(z)$  has a factor  $(1 + z + z^2)^2$  is convexity preserving. … We notice that in this case the limit curve is at least  $C^2$  (see (2.13)).'
    quantity: 'bell-shaped + factor $(1+z+z^2)^2$ $\Rightarrow$ $C^2$ (random exact masks; $C^2$ excluded if the factor power is 2)'
    published: true
    kind: random_bell
    property: c2
    factor: 2
    corrected: false
    explain: 'With exactly two factors $(1+z+z^2)$ the limit is at most $C^1$ ((2.13) with $m = 1$); $C^2$ needs $(1+z+z^2)^3$.'
  - id: pitolli2014:sect4:b3_convexity_theorem2
    location: "after Theorem 2"
    quote: 'Theorem 2 allows us to conclude that the subdivision scheme  $S_{\mathbf{b}_3}$  is convexity preserving'
    quantity: '$S_{b_3}$ preserves the sign of $\Delta^2$ for all data (nonnegative second difference mask)'
    published: 2
    perturbed: 5
    kind: shape_order_at_least
    masks: [b3]
  - id: pitolli2014:table1:d1_b3
    location: "Table 1, first row"
    quote: '$d_\alpha^1$ for $\mathbf{b}_3$	$\frac{1}{9}$	$\frac{1}{3}$	$\frac{2}{3}$	$\frac{7}{9}$	$\frac{2}{3}$	$\frac{1}{3}$	$\frac{1}{9}$'
    quantity: 'first divided-difference mask $3 b_3/(1+z+z^2)$'
    published: ["1/9", "1/3", "2/3", "7/9", "2/3", "1/3", "1/9"]
    kind: coefficients
    mask: b3
    divided_difference: 1
    evidence: pitolli2014/table1.csv
  - id: pitolli2014:table1:d1_a_tilde
    location: "Table 1, second row"
    quote: 'The coefficients of the first divided difference masks corresponding to  $\mathbf{b}_3$  (first row) and  $\tilde{\mathbf{a}}$  (second row). … $d_\alpha^1$ for $\tilde{\mathbf{a}}$	$\frac{1}{81}$	$\frac{3}{16}$	$\frac{9}{16}$	$\frac{3}{4}$	$\frac{9}{16}$	$\frac{3}{16}$	$\frac{3}{8}$'
    quantity: 'first divided-difference mask $3 \tilde{a}/(1+z+z^2)$'
    published: ["1/81", "3/16", "9/16", "3/4", "9/16", "3/16", "3/8"]
    corrected: ["3/8", "3/16", "9/16", "3/4", "9/16", "3/16", "3/8"]
    explain: 'The first entry of $3 \tilde{a}/(1+z+z^2)$ is $3 \tilde{a}_0 = 3/8$; the printed 1/81 is a typo (the rest of the row is right).'
    kind: coefficients
    mask: a_tilde
    divided_difference: 1
    evidence: pitolli2014/table1.csv
  - id: pitolli2014:sect4:d1_b3_bell
    location: "Sect. 4, after Theorem 2"
    quote: 'has bell-shaped coefficients (cf. (2.16))'
    quantity: 'first divided-difference mask of $b_3$ is bell-shaped'
    published: true
    kind: property
    property: d1_bell_shaped
    masks: [b3]
  - id: pitolli2014:sect4:d1_a_tilde_not_bell
    location: "Sect. 4, after Theorem 2"
    quote: 'neither is bell-shaped nor satisfies (2.8)'
    quantity: 'first divided-difference mask of $\tilde{a}$ is bell-shaped'
    published: false
    kind: property
    property: d1_bell_shaped
    masks: [a_tilde]
  - id: pitolli2014:sect4:d1_a_tilde_no_sum_rules
    location: "Sect. 4, after Theorem 2"
    quote: 'neither is bell-shaped nor satisfies (2.8)'
    quantity: 'first divided-difference mask of $\tilde{a}$ satisfies (2.8)'
    published: false
    kind: property
    property: d1_satisfies_sum_rules
    masks: [a_tilde]
  # ---- Sect. 5 ----
  - id: pitolli2014:eq5.1:c2
    location: "Sect. 5, (5.1)"
    quote: 'The scheme in [20] generates  $C^2$  limit functions'
    quantity: '$S_{\tilde{a}_2}$ is $C^2$'
    published: 2
    kind: smoothness
    mask: a_tilde_2
  - id: pitolli2014:eq5.2:c4
    location: "Sect. 5, (5.2)"
    quote: 'The scheme in [19] generates  $C^4$  limit functions'
    quantity: '$S_{\tilde{a}_4}$ is $C^4$'
    published: 4
    kind: smoothness
    mask: a_tilde_4
  - id: pitolli2014:sect5:a_tildes_bell
    location: "Sect. 5, after (5.2)"
    quote: 'Both masks are bell-shaped'
    quantity: "(5.1) and (5.2) are bell-shaped"
    published: true
    kind: property
    property: bell_shaped
    masks: [a_tilde_2, a_tilde_4]
  - id: pitolli2014:eq5.1:bell_dd_1_2
    location: "Sect. 5, after (5.2)"
    quote: 'has just bell-shaped first and second order divided difference masks'
    quantity: '$\tilde{a}_2$ has bell-shaped divided-difference masks of orders 1-2'
    published: true
    kind: bell_difference_masks
    mask: a_tilde_2
    orders: [1, 2]
  - id: pitolli2014:eq5.2:bell_dd_1_4
    location: "Sect. 5, after (5.2)"
    quote: 'has bell-shaped difference masks till order forth'
    quantity: '$\tilde{a}_4$ has bell-shaped divided-difference masks of orders 1-4'
    published: true
    kind: bell_difference_masks
    mask: a_tilde_4
    orders: [1, 2, 3, 4]
  - id: pitolli2014:sect5:a_tilde_2_order
    location: "Sect. 5, after (5.2)"
    quote: 'but  $\tilde{\mathbf{a}}_2$  has just bell-shaped first and second order divided difference masks, while  $\tilde{\mathbf{a}}_4$  has bell-shaped difference masks till order forth. As a consequence,  $S_{\tilde{\mathbf{a}}_2}$  is monotonicity and convexity preserving'
    quantity: 'highest order $\ell$ with $\Delta^\ell$ sign-preserving for all data (nonnegative difference masks): 2'
    published: 2
    kind: shape_order
    masks: [a_tilde_2]
    corrected: 3
    explain: '$\tilde{a}_2 = a_{3/8,3}$ has a nonnegative third difference mask $a/(1+z+z^2)^3 = (3/8, 9/4, 3/8)/27$: it also preserves the sign of $\Delta^3$.'
  - id: pitolli2014:sect5:a_tilde_4_order
    location: "Sect. 5, after (5.2)"
    quote: 'while  $S_{\tilde{\mathbf{a}}_4}$  preserves differences till order forth'
    quantity: 'highest order $\ell$ with $\Delta^\ell$ sign-preserving for all data: 4'
    published: 4
    kind: shape_order
    masks: [a_tilde_4]
    corrected: 5
    explain: 'The fifth difference mask of (5.2) is nonnegative too: $S_{\tilde{a}_4}$ preserves the sign of differences up to order 5.'
  - id: pitolli2014:eq5.3:equals_eq5.4
    location: "eq. (5.3) vs (5.4)"
    quote: '$$a_{\gamma,N}(z) = \frac{1}{3^N} (1 + z + z^2)^N (\gamma z^2 + (3 - 2\gamma)z + \gamma), \tag{5.4}$$'
    quantity: 'coefficients (5.3) equal the symbol (5.4), $\gamma \in \{0, 1/4, 1/2, 3/4, 1, 5/4, 3/2\}$, $N = 1, \dots, 6$'
    published: true
    kind: families_equal
    a: {family: a_gamma_n_coefficients}
    b: {family: a_gamma_n}
    grid: {gamma: ["0", "1/4", "1/2", "3/4", "1", "5/4", "3/2"], N: [1, 2, 3, 4, 5, 6]}
  - id: pitolli2014:eq5.3:bell_shaped
    location: 'Sect. 5, (5.3), endpoint $\gamma = 3/2$'
    quote: 'They are bell-shaped compactly supported masks whose coefficients are given by … where  $0 \leq \gamma \leq 3/2$  is a shape parameter.'
    quantity: '$a_{3/2,N}$ bell-shaped (2.15), $N = 1, \dots, 6$ (the admissible endpoint $\gamma = 3/2$)'
    published: true
    kind: family_property
    family: a_gamma_n
    property: bell_shaped
    grid: {N: [1, 2, 3, 4, 5, 6], gamma: ["3/2"]}
    corrected: false
    explain: 'At $\gamma = 3/2$ the quadratic factor of (5.4) is $(3/2)(1+z^2)$: $a_{3/2,1} = (1,1,2,1,1)/2$ and $a_{3/2,2} = (1,2,4,4,4,2,1)/6$ are not strictly increasing up to the centre ((2.15), last line); $N \ge 3$ are bell-shaped.'
  - id: pitolli2014:eq5.3:bell_shaped_gamma0
    location: 'Sect. 5, (5.3), endpoint $\gamma = 0$'
    quote: 'They are bell-shaped compactly supported masks whose coefficients are given by … where  $0 \leq \gamma \leq 3/2$  is a shape parameter.'
    quantity: '$a_{0,N} = \{a_{\alpha,0,N}\}_{0 \le \alpha \le 2(N+1)}$ bell-shaped in the sense of (2.15) ($\mathrm{supp}\, [0, 2(N+1)]$, $a_\alpha > 0$), $N = 1, \dots, 6$'
    published: true
    kind: bell_shaped_literal
    family: a_gamma_n
    grid: {N: [1, 2, 3, 4, 5, 6], gamma: ["0"]}
    corrected: false
    explain: 'At $\gamma = 0$, (5.3) gives $a_{0,0,N} = a_{2(N+1),0,N} = 0$: $a_{0,N} = z b_{N-1}$ violates $a_\alpha > 0$ on $[0, 2(N+1)]$ of (2.15) (it is $b_{N-1}$ shifted, support $[1, 2N+1]$).'
  - id: pitolli2014:eq5.3:bell_shaped_interior
    location: 'Sect. 5, (5.3), $0 < \gamma < 3/2$'
    quote: 'They are bell-shaped compactly supported masks whose coefficients are given by … where  $0 \leq \gamma \leq 3/2$  is a shape parameter.'
    quantity: '$a_{\gamma,N}$ bell-shaped in the sense of (2.15) with $\mathrm{supp}\, [0, 2(N+1)]$ for the grid points inside $(0, 3/2)$, $N = 1, \dots, 6$'
    published: true
    kind: bell_shaped_literal
    family: a_gamma_n
    grid: {N: [1, 2, 3, 4, 5, 6], gamma: ["1/4", "1/2", "3/4", "1", "5/4"]}
  - id: pitolli2014:sect5:a_gamma_converges
    location: "Sect. 5, after (5.3)"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. For any admissible  $\gamma$  the subdivision scheme  $S_{\mathbf{a}_{\gamma,N}}$  converges'
    quantity: '$S_{a_{\gamma,N}}$ converges (certified $C^0$) for $\gamma \in [0, 3/2]$, $N = 2, \dots, 6$'
    note: '$N = 1$ ($\gamma = 0$: $z b_0$, not convergent) is the row `sect5:a_gamma_N1_smoothness`'
    published: true
    kind: family_property
    family: a_gamma_n
    property: converges
    grid: {N: [2, 3, 4, 5, 6], gamma: ["0", "1/4", "1/2", "3/4", "1", "5/4", "3/2"]}
  - id: pitolli2014:sect5:a_gamma_N1_smoothness
    location: "Sect. 5, after (5.3)"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. For any admissible  $\gamma$  the subdivision scheme  $S_{\mathbf{a}_{\gamma,N}}$  converges and generates  $C^{N-1}$  limit function'
    quantity: '$a_{\gamma,1}$ (built by (5.3) from $b_0$) converges ($C^0$) for every $\gamma$ of the grid 0, 1/4, ..., 3/2 (endpoints included)'
    published: 0
    kind: smoothness_grid
    family: a_gamma_n
    fixed: {N: 1}
    grid: {gamma: ["0", "1/4", "1/2", "3/4", "1", "5/4", "3/2"]}
    corrected: -1
    explain: 'At $\gamma = 0$, $a_{0,1} = z b_0 = z(1+z+z^2)$: the scheme of the characteristic function of $[1, 2]$, which does not converge (its difference scheme $z$ has spectral radius 1); every other grid value converges.'
  - id: pitolli2014:sect5:a_gamma_N2_smoothness
    location: "Sect. 5, after (5.3)"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. For any admissible  $\gamma$  the subdivision scheme  $S_{\mathbf{a}_{\gamma,N}}$  converges and generates  $C^{N-1}$  limit function'
    quantity: '$a_{\gamma,2}$ is $C^1$ for every $\gamma$ of the grid 0, 1/4, ..., 3/2 (endpoints included)'
    published: 1
    kind: smoothness_grid
    family: a_gamma_n
    fixed: {N: 2}
    grid: {gamma: ["0", "1/4", "1/2", "3/4", "1", "5/4", "3/2"]}
    corrected: 0
    explain: 'At the endpoint $\gamma = 0$, $a_{0,N}(z) = z b_{N-1}(z)$ is only $C^0$ (excluded: the $C^1$ difference scheme is $z$, spectral radius 1); certified $C^1$ for every other grid value including $\gamma = 3/2$.'
  - id: pitolli2014:sect5:a_gamma_N3_smoothness
    location: "Sect. 5, after (5.3)"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. For any admissible  $\gamma$  the subdivision scheme  $S_{\mathbf{a}_{\gamma,N}}$  converges and generates  $C^{N-1}$  limit function'
    quantity: '$a_{\gamma,3}$ is $C^2$ for every $\gamma$ of the grid 0, 1/4, ..., 3/2 (endpoints included)'
    published: 2
    kind: smoothness_grid
    family: a_gamma_n
    fixed: {N: 3}
    grid: {gamma: ["0", "1/4", "1/2", "3/4", "1", "5/4", "3/2"]}
    corrected: 1
    explain: 'At the endpoint $\gamma = 0$, $a_{0,N}(z) = z b_{N-1}(z)$ is only $C^1$ (excluded: the $C^2$ difference scheme is $z$, spectral radius 1); certified $C^2$ for every other grid value including $\gamma = 3/2$.'
  - id: pitolli2014:sect5:a_gamma_N4_smoothness
    location: "Sect. 5, after (5.3)"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. For any admissible  $\gamma$  the subdivision scheme  $S_{\mathbf{a}_{\gamma,N}}$  converges and generates  $C^{N-1}$  limit function'
    quantity: '$a_{\gamma,4}$ is $C^3$ for every $\gamma$ of the grid 0, 1/4, ..., 3/2 (endpoints included)'
    published: 3
    kind: smoothness_grid
    family: a_gamma_n
    fixed: {N: 4}
    grid: {gamma: ["0", "1/4", "1/2", "3/4", "1", "5/4", "3/2"]}
    corrected: 2
    explain: 'At the endpoint $\gamma = 0$, $a_{0,N}(z) = z b_{N-1}(z)$ is only $C^2$ (excluded: the $C^3$ difference scheme is $z$, spectral radius 1); certified $C^3$ for every other grid value including $\gamma = 3/2$.'
  - id: pitolli2014:sect5:a_gamma_N5_smoothness
    location: "Sect. 5, after (5.3)"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. For any admissible  $\gamma$  the subdivision scheme  $S_{\mathbf{a}_{\gamma,N}}$  converges and generates  $C^{N-1}$  limit function'
    quantity: '$a_{\gamma,5}$ is $C^4$ for every $\gamma$ of the grid 0, 1/4, ..., 3/2 (endpoints included)'
    published: 4
    kind: smoothness_grid
    family: a_gamma_n
    fixed: {N: 5}
    grid: {gamma: ["0", "1/4", "1/2", "3/4", "1", "5/4", "3/2"]}
    corrected: 3
    explain: 'At the endpoint $\gamma = 0$, $a_{0,N}(z) = z b_{N-1}(z)$ is only $C^3$ (excluded: the $C^4$ difference scheme is $z$, spectral radius 1); certified $C^4$ for every other grid value including $\gamma = 3/2$.'
  - id: pitolli2014:sect5:a_gamma_N6_smoothness
    location: "Sect. 5, after (5.3)"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. For any admissible  $\gamma$  the subdivision scheme  $S_{\mathbf{a}_{\gamma,N}}$  converges and generates  $C^{N-1}$  limit function'
    quantity: '$a_{\gamma,6}$ is $C^5$ for every $\gamma$ of the grid 0, 1/4, ..., 3/2 (endpoints included)'
    published: 5
    kind: smoothness_grid
    family: a_gamma_n
    fixed: {N: 6}
    grid: {gamma: ["0", "1/4", "1/2", "3/4", "1", "5/4", "3/2"]}
    corrected: 4
    explain: 'At the endpoint $\gamma = 0$, $a_{0,N}(z) = z b_{N-1}(z)$ is only $C^4$ (excluded: the $C^5$ difference scheme is $z$, spectral radius 1); certified $C^5$ for every other grid value including $\gamma = 3/2$.'
  - id: pitolli2014:sect5:a_gamma_dd_bell
    location: 'Sect. 5, after (5.4), endpoint $\gamma = 3/2$'
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. … the divided difference masks having symbol  $d_{\gamma,N}^\ell(z) = (1+z+z^2)^{-\ell} 3^\ell a_{\gamma,N}(z)$ ,  $1 \leq \ell \leq N-1$ , are all bell-shaped'
    quantity: '$d^\ell_{3/2,N}$ bell-shaped for $1 \le \ell \le N-1$, $N = 2, \dots, 6$ (the admissible endpoint $\gamma = 3/2$)'
    published: true
    kind: family_property
    family: a_gamma_n
    property: d_bell_1_to_N_minus_1
    grid: {N: [2, 3, 4, 5, 6], gamma: ["3/2"]}
    corrected: false
    explain: '$d^{N-1}_{3/2,N} = (1+z+z^2)(1+z^2)/2 = (1,1,2,1,1)/2$ has equal neighbours: not bell-shaped (2.15) for any $N$.'
  - id: pitolli2014:sect5:a_gamma_dd_bell_gamma0
    location: 'Sect. 5, after (5.4), endpoint $\gamma = 0$'
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. … the divided difference masks having symbol  $d_{\gamma,N}^\ell(z) = (1+z+z^2)^{-\ell} 3^\ell a_{\gamma,N}(z)$ ,  $1 \leq \ell \leq N-1$ , are all bell-shaped'
    quantity: '$d^\ell_{0,N}$ bell-shaped for $1 \le \ell \le N-1$, $N = 2, \dots, 6$ (the admissible endpoint $\gamma = 0$)'
    published: true
    kind: family_property
    family: a_gamma_n
    property: d_bell_1_to_N_minus_1
    grid: {N: [2, 3, 4, 5, 6], gamma: ["0"]}
    corrected: false
    explain: '$d^{N-1}_{0,N} = 3^{N-1} z b_{N-1}/(1+z+z^2)^{N-1} = z(1+z+z^2)$: the plateau (1,1,1) (and, read on $[0, 2N-\dots]$ of (2.15), zero end entries) is not bell-shaped.'
  - id: pitolli2014:sect5:a_gamma_dd_bell_interior
    location: 'Sect. 5, after (5.4), $0 < \gamma < 3/2$'
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. … the divided difference masks having symbol  $d_{\gamma,N}^\ell(z) = (1+z+z^2)^{-\ell} 3^\ell a_{\gamma,N}(z)$ ,  $1 \leq \ell \leq N-1$ , are all bell-shaped'
    quantity: '$d^\ell_{\gamma,N}$ bell-shaped for $1 \le \ell \le N-1$, grid points inside $(0, 3/2)$, $N = 2, \dots, 6$'
    published: true
    kind: family_property
    family: a_gamma_n
    property: d_bell_1_to_N_minus_1
    grid: {N: [2, 3, 4, 5, 6], gamma: ["1/4", "1/2", "3/4", "1", "5/4"]}
  - id: pitolli2014:eq5.4:bell_dd_gamma025_n3
    location: "Sect. 5, after (5.4)"
    quote: 'are all bell-shaped'
    quantity: '$a_{1/4,3}$ has bell-shaped divided-difference masks for $\ell \le N-1 = 2$'
    published: true
    kind: bell_difference_masks
    mask: a_g025_n3
    orders: [1, 2]
  - id: pitolli2014:sect5:a_gamma_order
    location: "Sect. 5, after (5.4)"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. … has shape-preserving properties of order  $N-1$ , i.e.  $S_{a_{\gamma,N}}$  preserves the sign of the  $\ell$ -order difference  $\Delta^\ell \lambda$  for  $1 \leq \ell \leq N-1$'
    quantity: 'highest order of sign-preserved differences is $N-1$ (published: offset 0 from $N-1$), $\gamma \in [0, 3/2]$, $N = 2, \dots, 6$'
    published: 0
    kind: shape_order
    family: a_gamma_n
    per_point_N_minus_1: true
    grid: {N: [2, 3, 4, 5, 6], gamma: ["0", "1/4", "1/2", "3/4", "1", "5/4", "3/2"]}
    corrected: 1
    perturbed: -1
    explain: '$a_{\gamma,N}/(1+z+z^2)^N = (\gamma z^2 + (3-2\gamma) z + \gamma)/3^N$ is nonnegative for $0 \le \gamma \le 3/2$, so the sign of $\Delta^N$ is preserved too (order $N$; $N+1$ for $\gamma = 1$, the B-spline). Per grid point the computed column lists the order.'
  - id: pitolli2014:sect5:bN_is_a1N
    location: "Sect. 5"
    quote: 'it is easy to show that for any  $N$   $b_N \equiv a_{1,N}$'
    quantity: '$b_N = a_{1,N}$, $N = 1, \dots, 8$'
    published: true
    kind: families_equal
    a: {family: bspline}
    b: {family: a_gamma_n, fixed: {gamma: "1"}}
    grid: {N: [1, 2, 3, 4, 5, 6, 7, 8]}
  - id: pitolli2014:eq5.1:is_a_gamma3
    location: "Sect. 5, (5.1)"
    quote: 'the mask (5.1) coincides with  $a_{\gamma,3}$  when  $\gamma = 3/2^3$'
    quantity: '(5.1) $= a_{\gamma,3}$ at $\gamma = 3/2^3$'
    published: true
    kind: masks_equal
    a: a_tilde_2
    b: a_g3o8_n3
  - id: pitolli2014:eq5.2:is_a_gamma6
    location: "Sect. 5, (5.2)"
    quote: 'the mask (5.2) has approximately the same values of  $a_{\gamma,6}$  when  $\gamma = 3/2^7$ , being the difference in the order of 3%'
    quantity: '$\max |(5.2) - a_{3/128,6}| / \max (5.2)$, in whole percent'
    published: "3/100"
    kind: relative_difference
    a: a_tilde_4
    b: a_g3o128_n6
    perturbed: "30/100"
    evidence: pitolli2014/table_a_tilde_4_vs_a_gamma_6.csv
    note: 'the paper names no norm; every norm reading gives about 3% ($\max|\mathrm{diff}|/\max$ 3.29%, $\ell^1$ 3.28%, $\ell^2$ 3.05%, relative to $\max a_{3/128,6}$ 3.40%); only the entrywise relative difference (up to 63% at the small end entries) does not: the verdict holds under every norm reading'
  - id: pitolli2014:sect5:a_gamma6_c5
    location: "Sect. 5"
    quote: 'since the corresponding subdivision scheme is  $C^5$'
    quantity: '$S_{a_{3/128,6}}$ is $C^5$'
    published: 5
    kind: smoothness
    mask: a_g3o128_n6
  - id: pitolli2014:sect5:a_gamma6_order
    location: "Sect. 5"
    quote: 'However, the mask  $a_{\gamma,6}$  generates smoother curves, since the corresponding subdivision scheme is  $C^5$ , and preserves the sign of the differences till order fifth'
    quantity: 'highest order of sign-preserved differences of $a_{3/128,6}$: 5'
    published: 5
    kind: shape_order
    masks: [a_g3o128_n6]
    corrected: 6
    explain: 'All six difference masks of $a_{3/128,6}$ are nonnegative: the sign of $\Delta^6$ is preserved too.'
  - id: pitolli2014:fig2:c1_n2
    location: "Fig. 2 caption"
    quote: 'Fig. 2. The  $C^1$  limit curves obtained by  $S_{a_{\gamma,2}}$  (left)'
    quantity: '$S_{a_{\gamma,2}}$ for $\gamma = 0.75, 0.5, 0.25$ is exactly $C^1$ (certified, and not $C^2$)'
    published: 1
    kind: smoothness_grid
    mode: exact
    masks: [a_g075_n2, a_g050_n2, a_g025_n2]
  - id: pitolli2014:fig2:c2_n3
    location: "Fig. 2 caption"
    quote: 'the  $C^2$  limit curves obtained by  $S_{a_{\gamma,3}}$  (right) for  $\gamma=0.75$  (blue dashed line),  $\gamma=0.5$  (cyan dash-dotted line) and  $\gamma=0.25$  (black solid line). The B-spline curves'
    quantity: '$S_{a_{\gamma,3}}$ for $\gamma = 0.75, 0.5, 0.25$ is exactly $C^2$ (certified, and not $C^3$)'
    published: 2
    kind: smoothness_grid
    mode: exact
    masks: [a_g075_n3, a_g050_n3, a_g025_n3]
  - id: pitolli2014:fig3:c1_n2
    location: "Fig. 3 caption"
    quote: 'Fig. 3. The  $C^1$  limit curves obtained by  $S_{a_{\gamma,2}}$  (left)'
    quantity: '$S_{a_{\gamma,2}}$ for $\gamma = 0.75, 0.5, 0.25$ is exactly $C^1$ (certified, and not $C^2$)'
    published: 1
    kind: smoothness_grid
    mode: exact
    masks: [a_g075_n2, a_g050_n2, a_g025_n2]
  - id: pitolli2014:fig3:c2_n3
    location: "Fig. 3 caption"
    quote: 'the  $C^2$  limit curves obtained by  $S_{a_{\gamma,3}}$  (right) for  $\gamma=0.75$  (blue dashed line),  $\gamma=0.5$  (cyan dash-dotted line) and  $\gamma=0.25$  (black solid line). The B-spline curve generated'
    quantity: '$S_{a_{\gamma,3}}$ for $\gamma = 0.75, 0.5, 0.25$ is exactly $C^2$ (certified, and not $C^3$)'
    published: 2
    kind: smoothness_grid
    mode: exact
    masks: [a_g075_n3, a_g050_n3, a_g025_n3]
  - id: pitolli2014:fig4:c1_n2
    location: "Fig. 4 caption"
    quote: 'Fig. 4. Details of Fig. 3: the  $C^1$  limit curves obtained by  $\mathcal{S}_{a,\gamma,2}$  (left)'
    quantity: '$S_{a_{\gamma,2}}$ for $\gamma = 0.75, 0.5, 0.25$ is exactly $C^1$ (certified, and not $C^2$)'
    published: 1
    kind: smoothness_grid
    mode: exact
    masks: [a_g075_n2, a_g050_n2, a_g025_n2]
  - id: pitolli2014:fig4:c2_n3
    location: "Fig. 4 caption"
    quote: 'the  $C^2$  limit curves obtained by  $\mathcal{S}_{a,\gamma,3}$  (right)'
    quantity: '$S_{a_{\gamma,3}}$ for $\gamma = 0.75, 0.5, 0.25$ is exactly $C^2$ (certified, and not $C^3$)'
    published: 2
    kind: smoothness_grid
    mode: exact
    masks: [a_g075_n3, a_g050_n3, a_g025_n3]
  - id: pitolli2014:fig5:c2_n3
    location: "Fig. 5 caption"
    quote: 'Fig. 5. The  $C^2$  limit curve obtained by  $\mathcal{S}_{a_{\gamma,3}}$  (black solid line)'
    quantity: '$S_{a_{0.25,3}}$ is exactly $C^2$'
    published: 2
    kind: smoothness_grid
    mode: exact
    masks: [a_g025_n3]
  - id: pitolli2014:fig5:c1_n2
    location: "Fig. 5 caption"
    quote: 'the  $C^1$  limit curve obtained by  $\mathcal{S}_{a_{\gamma,2}}$  (blue dashed line) for  $\gamma = 0.25$'
    quantity: '$S_{a_{0.25,2}}$ is exactly $C^1$'
    published: 1
    kind: smoothness_grid
    mode: exact
    masks: [a_g025_n2]
  - id: pitolli2014:eq5.5:c2
    location: "Sect. 5, (5.5)"
    quote: 'The linear 4-point scheme is  $C^2$  and convexity preserving for suitable values of the parameter  $\mu$  [4]'
    quantity: 'some $\mu$ makes the 4-point scheme (5.5) $C^2$ (the sentence''s ''for suitable values of the parameter $\mu$'', an existence claim; no range printed): witness $\mu = 7/81$, the value of Fig. 5. The exact $C^2$ range $(1/15, 1/9)$ is our finding `regularity:four_point_c2_range`, not the paper''s'
    published: 2
    kind: smoothness
    mask: four_point_7o81
  - id: pitolli2014:eq5.5:convexity
    location: "Sect. 5, after (5.5)"
    quote: 'This means that at any iteration  $k \geq 0$  the difference sequence  $\Delta^2 \lambda^k$  is positive (resp. negative) whenever the sequence  $\Delta^2 \lambda^0$  is positive (resp. negative). … The linear 4-point scheme is  $C^2$  and convexity preserving for suitable values of the parameter  $\mu$  [4]'
    quantity: 'some $\mu$ makes (5.5) convexity preserving in the sense of Definition 2 (every starting sequence), i.e. $a/(1+z+z^2)^2 \ge 0$ (4.3)'
    published: true
    kind: parameter_exists_shape
    family: four_point_ternary
    var: mu
    order: 2
    corrected: false
    explain: 'The second difference mask of (5.5) is affine in $\mu$ with end entries $(-1+3\mu)/18$ ($\ge 0$ iff $\mu \ge 1/3$) and $(1-9\mu)/18$ ($\ge 0$ iff $\mu \le 1/9$): no $\mu$ gives $c \ge 0$, so no $\mu$ preserves convexity of every starting sequence (Definition 2). [4] (like Dyn-Kuijt-Levin-van Damme for the binary 4-point scheme) proves preservation of strictly convex data under conditions on the data, a notion the paper does not state.'
  - id: pitolli2014:fig5:closer_than_4pt
    location: "Fig. 5 / Sect. 5"
    quote: 'it generates limit curve closer to the control polygon than the limit curve generates by the 4-point interpolatory scheme'
    quantity: '$S_{a_{0.25,2}}$ curve closer to the control polygon of Fig. 5 than the 4-point curve'
    published: true
    kind: unverifiable
    reason: "the control polygon of Fig. 5 is not printed (nor any distance measure); the statement is about that picture. On our own polygon (`results/pitolli2014/fig5.json`, mean distance 0.0250 vs 0.1493) it holds, which checks our choice of polygon, not the paper"
  - id: pitolli2014:fig6:binary_c2
    location: "Fig. 6 / Sect. 6"
    quote: 'a binary 3-point approximating scheme generating  $C^2$  limit functions (cf. [10] for details)'
    quantity: 'the binary analogue of Fig. 6 is $C^2$'
    published: true
    kind: unverifiable
    reason: 'the mask of [10] is not printed; our reading of the binary analogue is $C^2$ (see findings), which checks our choice, not the paper'
  # ---- Sect. 6 ----
  - id: pitolli2014:sect6:convexity_needs_d1_bell
    location: "Sect. 6"
    quote: 'We showed that bell-shaped masks always preserve the monotonicity of the starting sequence while to preserve convexity the first order divided difference mask have to be bell-shaped, too'
    quantity: 'every convexity-preserving bell-shaped mask has a bell-shaped $d^1$ (tested on named masks incl. $a_{3/2,3}$)'
    published: true
    kind: convexity_needs_d1_bell
    masks: [b3, a_tilde_2, a_g025_n3, a_g3o2_n3]
    corrected: false
    explain: '$a_{3/2,3}$ is bell-shaped and its second difference mask is nonnegative (so it preserves convexity for all data), but its $d^1$ is not bell-shaped: bell-shaped $d^1$ is sufficient (Sect. 4), not necessary.'
  - id: pitolli2014:sect6:same_smoothness_as_bsplines
    location: "Sect. 6"
    quote: 'where  $0 \leq \gamma \leq 3/2$  is a shape parameter. … Instead, the ternary schemes  $\mathcal{S}_{a_{\gamma,N}}$  have the same smoothness as the B-spline schemes'
    quantity: '$a_{\gamma,N}$ and $b_N$ have the same smoothness, $\gamma \in [0, 3/2]$ (grid), $N = 2, \dots, 5$'
    published: true
    kind: same_smoothness_as_bspline
    family: a_gamma_n
    grid: {N: [2, 3, 4, 5], gamma: ["0", "1/4", "3/4", "1", "3/2"]}
    corrected: false
    explain: 'Same smoothness $C^{N-1}$ for $0 < \gamma \le 3/2$; at the admissible endpoint $\gamma = 0$ the scheme is one order less smooth.'
  - id: pitolli2014:sect6:ternary_4pt_c2
    location: "Sect. 6"
    quote: 'the ternary 4-point scheme (5.5) is  $C^2$  while the well-known binary 4-point scheme is  $C^1$'
    quantity: 'ternary 4-point scheme (5.5), $\mu = 7/81$, is exactly $C^2$ (the Sect. 6 sentence drops the ''for suitable values of the parameter $\mu$'' of Sect. 5; read with it, $\mu = 7/81$ of Fig. 5 is the witness: $C^2$ fails outside $1/15 < \mu < 1/9$, finding `regularity:four_point_c2_range`)'
    published: 2
    kind: smoothness_grid
    mode: exact
    masks: [four_point_7o81]
  - id: pitolli2014:sect6:binary_4pt_c1
    location: "Sect. 6"
    quote: 'while the well-known binary 4-point scheme is  $C^1$  (cf. [7])'
    quantity: 'binary 4-point scheme ($w = 1/16$) is exactly $C^1$'
    published: 1
    kind: smoothness_grid
    mode: exact
    masks: [dd4_binary]
  # ---- all sections: proof lines, conventions, labels, counts ----
  - id: pitolli2014:sect2:positive_mask_converges
    location: "Sect. 2, after (2.15)"
    quote: 'Since a subdivision scheme associated with a positive mask satisfying the basic sum rules converges [8,14] … For  $N=0$  the mask  $\mathbf{b}_0 = \{1, 1, 1\}$ , corresponding to the characteristic function of the interval  $[0, 1]$'
    quantity: 'every positive mask with the sum rules (2.8) gives a convergent scheme ($C^0$, (2.3)); tested on $b_0 = \{1,1,1\}$ and positive bell-shaped masks'
    published: 0
    kind: smoothness_grid
    masks: [b0, b1, b2, a_tilde]
    corrected: null
    explain: '$b_0 = \{1,1,1\}$ is positive and satisfies (2.8) but its limit is the characteristic function of $[0, 1]$ (the paper''s own words): not continuous, so (2.3) fails (difference scheme $d = 1$, spectral radius 1). [8,14] need more than positivity (e.g. positive entries on an interval longer than the dilation); the consequence for bell-shaped masks ($N \ge 1$) holds (row `sect2:bell_masks_converge`).'
  - id: pitolli2014:sect2:bell_masks_converge
    location: "Sect. 2, after (2.15)"
    quote: 'subdivision schemes associated with bell-shaped masks satisfying (2.8) are always convergent'
    quantity: 'the named bell-shaped masks with (2.8) give convergent schemes (certified $C^0$)'
    published: 0
    kind: smoothness_grid
    masks: [b1, b2, b3, a_tilde, a_tilde_2, a_tilde_4, a_g3o2_n3, a_g025_n2]
  - id: pitolli2014:sect2:b0_characteristic
    location: "Sect. 2, after (2.17)"
    quote: 'For  $N=0$  the mask  $\mathbf{b}_0 = \{1, 1, 1\}$ , corresponding to the characteristic function of the interval  $[0, 1]$'
    quantity: 'support of the basic limit function of $b_0$'
    published: ["0", "1"]
    kind: support
    mask: b0
  - id: pitolli2014:thm1:delta_a_positive
    location: "Theorem 1, proof"
    quote: 'Now, since  $\mathbf{a}$  is bell-shaped,  $(\Delta a)_\alpha = a_\alpha - a_{\alpha-1} > 0$  for  $0 \leq \alpha \leq N$'
    quantity: '$(\Delta a)_\alpha > 0$ for $0 \le \alpha \le N$ (random bell-shaped masks on $[0, 2(N+1)]$)'
    published: true
    kind: random_bell_step
    step: delta_a_positive_0_N
  - id: pitolli2014:thm1:d_positive_0_N
    location: "Theorem 1, proof"
    quote: 'so that  $d_\alpha > 0$  for  $0 \leq \alpha \leq N$'
    quantity: '$d_\alpha > 0$ for $0 \le \alpha \le N$, from (3.5) (random bell-shaped masks)'
    published: true
    kind: random_bell_step
    step: d_positive_0_N
  - id: pitolli2014:thm1:symmetry_display
    location: "Theorem 1, proof, first unnumbered display"
    quote: '$$a_\alpha = a_{2(N+1)-\alpha} = d_{2N-\alpha+2} + d_{2N-\alpha+1} + d_{2N-\alpha}, \quad 0 \leq \alpha \leq 2(N + 1),$$'
    quantity: '$a_\alpha = a_{2(N+1)-\alpha} = d_{2N-\alpha+2} + d_{2N-\alpha+1} + d_{2N-\alpha}$ on $[0, 2(N+1)]$ (random bell-shaped masks)'
    published: true
    kind: random_bell_step
    step: symmetry_display
  - id: pitolli2014:thm1:recursion_display
    location: "Theorem 1, proof, second unnumbered display and its recursion"
    quote: '$$d_{2N-\alpha} = a_\alpha - d_{2N-\alpha+2} - d_{2N-\alpha+1}, \quad 0 \leq \alpha \leq 2N.$$ … Applying the relation above recursively, we find that for  $\alpha = 0, 1, \dots, N$   $d_{2N-\alpha} = d_\alpha$'
    quantity: '$d_{2N-\alpha} = a_\alpha - d_{2N-\alpha+2} - d_{2N-\alpha+1}$ ($0 \le \alpha \le 2N$) and $d_{2N-\alpha} = d_\alpha$ ($0 \le \alpha \le N$) (random bell-shaped masks)'
    published: true
    kind: random_bell_step
    step: recursion_display
  - id: pitolli2014:sect4:c_symmetric
    location: "Sect. 4, after (4.7)"
    quote: 'Due to the bell-shape property of  $\mathbf{d}^1$ , the mask  $\mathbf{c}$  is symmetric and positive'
    quantity: '$c = d^1/(1+z+z^2)$ symmetric (random bell-shaped masks with the factor $(1+z+z^2)^2$)'
    published: true
    kind: random_bell_step
    step: c_symmetric
    factor: 2
  - id: pitolli2014:sect4:d1_support
    location: "Sect. 4, (4.6)"
    quote: '$$d_\alpha^1 = c_\alpha + c_{\alpha-1} + c_{\alpha-2}, \quad 0 \leq \alpha \leq 2N, \tag{4.6}$$'
    quantity: '$\mathrm{supp}\, d^1 = [0, 2N]$, the range of (4.6) (random bell-shaped masks with the factor $(1+z+z^2)^2$)'
    published: true
    kind: random_bell_step
    step: d1_support_0_2N
    factor: 2
  - id: pitolli2014:sect3:param_name_b3
    location: 'Sect. 3, before the mask $b_3$'
    quote: '$$\mathbf{a}(\gamma, \zeta, \eta) = \{\gamma, \zeta, \eta, 1 - \gamma - \eta, 1 - 2\zeta, 1 - \gamma - \eta, \eta, \zeta, \gamma\},$$ … When  $\gamma = 1/27, \beta = 4/27, \eta = 10/27$'
    quantity: 'name of the second parameter of $a(\gamma, \zeta, \eta)$ (defined in the Sect. 3 display) as printed with the value 4/27'
    published: '\beta'
    kind: printed_label
    labels: ['\zeta']
    corrected: '\zeta'
  - id: pitolli2014:sect3:param_name_a_tilde
    location: 'Sect. 3, before the mask $\tilde{a}$'
    quote: '$$\mathbf{a}(\gamma, \zeta, \eta) = \{\gamma, \zeta, \eta, 1 - \gamma - \eta, 1 - 2\zeta, 1 - \gamma - \eta, \eta, \zeta, \gamma\},$$ … When  $\gamma = 1/8, \beta = 3/16, \eta = 3/8$'
    quantity: 'name of the second parameter of $a(\gamma, \zeta, \eta)$ as printed with the value 3/16'
    published: '\beta'
    kind: printed_label
    labels: ['\zeta']
    corrected: '\zeta'
  - id: pitolli2014:eq5.3:index_order
    location: "Sect. 5, (5.3), second line"
    quote: '\mathbf{a}_{\gamma,N} &= \{a_{\alpha,\gamma,N}\}_{0 \leq \alpha \leq 2(N+1)}, \\ a_{\alpha,N,\gamma} &='
    quantity: 'index order of the coefficient defined by (5.3), first line ($a_{\alpha,\gamma,N}$), as printed in its formula'
    published: 'a_{\alpha,N,\gamma}'
    kind: printed_label
    labels: ['a_{\alpha,\gamma,N}']
    corrected: 'a_{\alpha,\gamma,N}'
  - id: pitolli2014:eq5.4:index_order
    location: "Sect. 5, before (5.4)"
    quote: 'Since the symbol  $a_{\gamma,N}(z) = \sum_{\alpha=0}^{2(N+1)} a_{\alpha,N,\gamma} z^\alpha$  is given by'
    quantity: 'index order of the coefficient of (5.3), first line ($a_{\alpha,\gamma,N}$), as printed in the symbol'
    published: 'a_{\alpha,N,\gamma}'
    kind: printed_label
    labels: ['a_{\alpha,\gamma,N}']
    corrected: 'a_{\alpha,\gamma,N}'
  - id: pitolli2014:fig4:scheme_symbol
    location: "Fig. 4 caption"
    quote: 'the  $C^1$  limit curves obtained by  $\mathcal{S}_{a,\gamma,2}$  (left) and the  $C^2$  limit curves obtained by  $\mathcal{S}_{a,\gamma,3}$  (right)'
    quantity: 'scheme symbol of Fig. 4 against the symbol of Figs. 2, 3 and (5.3) ($S_{a_{\gamma,N}}$)'
    published: '\mathcal{S}_{a,\gamma,2}'
    kind: printed_label
    labels: ['S_{\mathbf{a}_{\gamma,2}}', 'S_{a_{\gamma,2}}']
    corrected: 'S_{a_{\gamma,2}}'
  - id: pitolli2014:sect5:scheme_symbol_fig5_text
    location: "Sect. 5, text on Fig. 5"
    quote: 'we compare the behavior of the  $C^1$  scheme  $\mathcal{S}_{a,\gamma,2}$  with  $\gamma=0.25$ , the  $C^2$  scheme  $\mathcal{S}_{a,\gamma,3}$'
    quantity: 'scheme symbol in the Fig. 5 text against the symbol of (5.3) and the Fig. 5 caption ($S_{a_{\gamma,N}}$)'
    published: '\mathcal{S}_{a,\gamma,2}'
    kind: printed_label
    labels: ['S_{\mathbf{a}_{\gamma,2}}', 'S_{a_{\gamma,2}}']
    corrected: 'S_{a_{\gamma,2}}'
  - id: pitolli2014:sect5:ref19_c4
    location: "Sect. 5, before (5.2); reference list"
    quote: 'The scheme in [19] generates  $C^4$  limit functions … [19] S.S. Siddiqi, K. Rehan, A stationary ternary  $C^4$  scheme for curve sketching'
    quantity: 'reference cited for the ternary $C^4$ scheme (5.2): the reference-list entries whose title is a ternary $C^4$ scheme'
    published: '[19]'
    kind: printed_label
    labels: ['[19]']
  - id: pitolli2014:sect5:ref20_three_point
    location: "Sect. 5, before (5.1); reference list"
    quote: 'The scheme in [20] generates  $C^2$  limit functions and is associated with the mask … [20] S.S. Siddiqi, K. Rehan, A ternary three-point scheme for curve designing'
    quantity: "reference cited for the 9-coefficient (3 rules x 3 points) ternary mask (5.1): the entries whose title is a ternary three-point scheme"
    published: '[20]'
    kind: printed_label
    labels: ['[20]']
  - id: pitolli2014:eq5.5:ref13_four_point
    location: "Sect. 5, before (5.5); reference list"
    quote: 'Finally, we consider the ternary 4-point interpolatory schemes introduced in [13] … [13] M.F. Hassan, I.P. Ivriissimitzis, N.A. Dodgson, M.A. Sabin, An interpolating 4-point  $C^2$  ternary stationary subdivision scheme'
    quantity: "reference cited for the ternary interpolatory 4-point scheme (5.5): the entries whose title is that scheme"
    published: '[13]'
    kind: printed_label
    labels: ['[13]']
  - id: pitolli2014:eq5.5:ref4_convexity
    location: "Sect. 5, after (5.5); reference list"
    quote: 'convexity preserving for suitable values of the parameter  $\mu$  [4] … [4] Z. Cai, Convexity preservation of the interpolating four-point  $C^2$  ternary stationary subdivision scheme'
    quantity: "reference cited for the convexity of (5.5): the entries about convexity of the ternary 4-point scheme"
    published: '[4]'
    kind: printed_label
    labels: ['[4]']
  - id: pitolli2014:sect2:ref11_ternary
    location: "Sect. 2 and Sect. 5; reference list"
    quote: 'A wide family of ternary bell-shaped masks was introduced in [11] … [11] L. Gori, F. Pitolli, E. Santi, Refinable ripplets with dilation 3'
    quantity: "reference cited for the ternary family (5.3): the entries about dilation 3"
    published: '[11]'
    kind: printed_label
    labels: ['[11]']
  - id: pitolli2014:sect4:theorem_refs
    location: "Sect. 4, after Theorem 2"
    quote: 'Theorem 2 allows us to conclude that the subdivision scheme  $S_{\mathbf{b}_3}$  is convexity preserving'
    quantity: "a theorem the text refers to, among the theorems the paper states (Theorems 1 and 2)"
    published: 'Theorem 2'
    kind: printed_label
    labels: ['Theorem 1', 'Theorem 2']
  - id: pitolli2014:fig1:iterations_caption_text
    location: "Fig. 1 caption vs Sect. 3 text"
    quote: 'On the left, the sequence  $\lambda^k$  after 4 iterations of  $\mathcal{S}_{\mathbf{b}_3}$ … In Fig. 1 the sequences  $\lambda^k$  obtained after 4 iterations'
    quantity: "number of iterations of Fig. 1: caption vs text"
    published: {first: "4", second: "4"}
    perturbed: {first: "4", second: "5"}
    kind: printed_pair
  - id: pitolli2014:fig1:data_caption_text
    location: "Fig. 1 caption vs Sect. 3 text"
    quote: 'The starting sequence is  $\lambda = \{0, 5, 8, 9, 8, 5, 0\}$ … when applied to the convex starting sequence  $\lambda = \{0, 5, 8, 9, 8, 5, 0\}$'
    quantity: "starting sequence of Fig. 1: caption vs text"
    published: {first: [0, 5, 8, 9, 8, 5, 0], second: [0, 5, 8, 9, 8, 5, 0]}
    perturbed: {first: [0, 5, 8, 9, 8, 5, 0], second: [0, 5, 8, 9, 8, 5, 1]}
    kind: printed_pair
  - id: pitolli2014:fig6:iterations_caption_text
    location: "Fig. 6 caption vs Sect. 6"
    quote: 'obtained after two iterations of the ternary scheme … The effect of the ternary process can be seen in Fig. 6 where two iterations of the subdivision scheme'
    quantity: "number of iterations of Fig. 6: caption (two) vs Sect. 6 (two)"
    published: {first: "2", second: "2"}
    perturbed: {first: "2", second: "3"}
    kind: printed_pair
  - id: pitolli2014:fig6:gamma_caption_text
    location: "Fig. 6 caption vs Sect. 6"
    quote: 'two iterations of the ternary scheme  $\mathcal{S}_{a_{\gamma,3}}$  with  $\gamma = 0.25$ … two iterations of the subdivision scheme  $\mathcal{S}_{a_{\gamma,3}}$  for  $\gamma = 0.25$'
    quantity: '$\gamma$ of Fig. 6: caption vs Sect. 6'
    published: {first: "0.25", second: "0.25"}
    perturbed: {first: "0.25", second: "0.5"}
    kind: printed_pair
  - id: pitolli2014:fig5:gamma_caption_text
    location: "Fig. 5 caption vs Sect. 5 text"
    quote: 'obtained by  $\mathcal{S}_{a_{\gamma,2}}$  (blue dashed line) for  $\gamma = 0.25$ … the  $C^1$  scheme  $\mathcal{S}_{a,\gamma,2}$  with  $\gamma=0.25$'
    quantity: '$\gamma$ of Fig. 5: caption vs text'
    published: {first: "0.25", second: "0.25"}
    perturbed: {first: "0.25", second: "0.75"}
    kind: printed_pair
  - id: pitolli2014:eq5.1:printed
    location: "Sect. 5, (5.1)"
    quote: '\left\{ \frac{1}{72}, \frac{1}{8}, \frac{25}{72}, \frac{23}{36}, \frac{3}{4}, \frac{23}{36}, \frac{25}{72}, \frac{1}{8}, \frac{1}{72} \right\}. \tag{5.1}$$ … the mask (5.1) coincides with  $a_{\gamma,3}$  when  $\gamma = 3/2^3$'
    quantity: 'the printed coefficients (5.1) against $a_{3/8,3}$ of (5.4)'
    published: ["1/72", "1/8", "25/72", "23/36", "3/4", "23/36", "25/72", "1/8", "1/72"]
    kind: coefficients
    mask: a_g3o8_n3
  - id: pitolli2014:eq5.2:printed
    location: "Sect. 5, (5.2)"
    quote: '\left\{ \frac{1}{31104}, \frac{1}{384}, \frac{625}{31104}, \frac{599}{7776}, \frac{19}{96}, \frac{2879}{7776}, \frac{2761}{5184}, \frac{115}{192}, \frac{2761}{5184}, \frac{2879}{7776}, \frac{19}{96}, \frac{599}{7776}, \frac{625}{31104}, \frac{1}{384}, \frac{1}{31104} \right\}. \tag{5.2}$$'
    quantity: 'the printed coefficients (5.2) against the mask used for $\tilde{a}_4$ (transcription; 15 entries for $0 \le \alpha \le 14$)'
    published: ["1/31104", "1/384", "625/31104", "599/7776", "19/96", "2879/7776", "2761/5184", "115/192", "2761/5184", "2879/7776", "19/96", "599/7776", "625/31104", "1/384", "1/31104"]
    kind: coefficients
    mask: a_tilde_4
  # ==================================== Alshammari (2025) =====================================
  # ---- abstract, Sects. 1-2 ----
  - id: alshammari2025:abstract:c3_with_fourth_order
    location: 'Abstract; Sect. 2, end; Sect. 3.1, after (7); Sect. 7; eq. (5) with Example 1 ($\tau = 1$)'
    quote: 'The algorithm achieves improved smoothness, reaching C^3 and fourth-order accuracy … and still achieves fourth-order accuracy with improved smoothness, i.e., C^3 … we advise choosing ψ_0 as … \psi_0 = \tau 3^{-2i_0}, \tau > 0. … This allows the proposed refinement algorithm to achieve fourth-order accuracy and improved smoothness without extending its support length … successfully achieves fourth-order accuracy, while enhancing smoothness to the level of C^3 continuity'
    quantity: '$R_A$ is $C^3$ for the $\psi_0 = \tau 3^{-2i_0}$ of (5) that gives fourth order ($\tau = 1$, $i_0 = 1, \dots, 4$)'
    published: 3
    kind: smoothness_grid
    family: alshammari
    grid: {psi0: ["1/9", "1/81", "1/729", "1/6561"]}
    corrected: 1
    explain: 'Fourth order needs $\psi_0 = \tau 3^{-2i_0} \to 0$ (eq. (5), Theorem 5), $C^3$ needs $4/7 < \psi_0 < 1$ (Theorem 4): at $\psi_0 = 1/9, 1/81, \dots$ $R_A$ is $C^1$, not $C^2$; the two properties are never obtained together with $\tau = 1$.'
  - id: alshammari2025:abstract:support_length
    location: "Abstract; Sect. 1"
    quote: 'while maintaining the same support length as both parent algorithms'
    quantity: '$R_A(3/7)$, $R_D$ and the paper''s $R_B$ ($= R_A(1)$: Table 1, Remark 1, mask B of Sect. 5) have basic limit functions with the same support length'
    published: true
    kind: support_length
    masks: [ra_3o7, rd_4pt, ra_1]
    note: 'the paper''s $R_B$ is $R_A(1)$ (support $[-5/2, 5/2]$); the true cubic B-spline `b3` has length 4 -- that misnaming is the erratum `alshammari2025:rb-not-cubic-bspline` (row `table1:psi1_is_cubic_bspline`)'
  - id: alshammari2025:sect1:support_interval
    location: "Sect. 1, contributions"
    quote: 'while keeping the support length the same as R_B -algorithm and R_D -algorithm, that is, $[-2.5, 2.5]$'
    quantity: 'support of the basic limit functions of $R_A(3/7)$, $R_D$, $R_B = R_A(1)$'
    published: ["-5/2", "5/2"]
    kind: support_within
    equal: true
    masks: [ra_3o7, rd_4pt, ra_1]
  - id: alshammari2025:sect1:rb_shape
    location: "Sect. 1"
    quote: 'It effectively retains the convexity and monotonicity of the input data'
    quantity: '$R_B = R_A(1)$ preserves the sign of $\Delta$ and $\Delta^2$ for all data'
    published: 2
    perturbed: 4
    kind: shape_order_at_least
    masks: [ra_1]
  - id: alshammari2025:ex4:deviation_grows
    location: "Example 4 / Figure 4"
    quote: 'As ψ_0 increases towards C^3 continuity, the curve becomes smoother and moves further from the control polygon'
    quantity: 'gap $1 - \xi(0)$ increases along the $\psi_0$ of Fig. 4 in increasing order ($-1/5, 0, 5/7, 1$)'
    published: true
    kind: vertex_deviation
    psi0: ["-1/5", "0", "5/7", "1"]
  - id: alshammari2025:sect1:rd_c1
    location: "Sect. 1"
    quote: 'only C^1 smoothness is provided by the R_D -algorithm, which achieves fourth-order accuracy'
    quantity: '$R_D$ (4-point ternary Deslauriers-Dubuc) is exactly $C^1$'
    published: 1
    kind: smoothness_grid
    mode: exact
    masks: [rd_4pt]
  - id: alshammari2025:sect1:rd_fourth_order
    location: "Sect. 1"
    quote: 'only C^1 smoothness is provided by the R_D -algorithm, which achieves fourth-order accuracy'
    quantity: '$R_D$ reproduces cubics (approximation order 4)'
    published: 3
    kind: reproduction_degree
    masks: [rd_4pt]
  - id: alshammari2025:sect1:rb_reproduces_linear
    location: "Sect. 1"
    quote: 'its ability to reproduce linear polynomials indicates that it achieves a second-order accuracy'
    quantity: '$R_B = R_A(1)$ and the cubic B-spline reproduce exactly $\Pi_1$'
    published: 1
    kind: reproduction_degree
    masks: [ra_1, b3]
  - id: alshammari2025:sect3:rb_c2
    location: "Sect. 3.1"
    quote: 'while the R_B -algorithm is C^2 smooth and shape-preserving but offers only second-order accuracy'
    quantity: '$R_B = R_A(1)$ is exactly $C^2$'
    published: 2
    kind: smoothness_grid
    mode: exact
    masks: [ra_1]
  - id: alshammari2025:sect2:bspline_generates
    location: "Sect. 2, after Definition 3"
    quote: 'R_B -algorithm of degree $c \in \mathbb{N}$ is known to generate Π_c , but only reproduce Π_1'
    quantity: 'cubic B-spline `b3` generates $\Pi_3$'
    published: 3
    kind: generation_degree
    masks: [b3]
  - id: alshammari2025:sect2:bspline_reproduces
    location: "Sect. 2, after Definition 3"
    quote: 'R_B -algorithm of degree $c \in \mathbb{N}$ is known to generate Π_c , but only reproduce Π_1'
    quantity: 'B-splines `b2`, `b3`, `b4` reproduce exactly $\Pi_1$'
    published: 1
    kind: reproduction_degree
    masks: [b2, b3, b4]
  # ---- Sect. 3 ----
  - id: alshammari2025:eq6:rd_plus_d2
    location: "eq. (6)-(7)"
    quote: '$$R_A g^i = R_D g^i + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2(g^i), \quad (6)$$'
    quantity: 'mask of $R_A(\psi_0) = R_D$ (as printed) $+ \frac{\psi_0}{81} \mathbb{D}_2$ (7), $\psi_0$ in $\{-1/5, 0, 3/7, 5/7, 1, 2\}$'
    published: true
    kind: alshammari_identity
    equation: eq6
    # R_D as printed before (6): "R_D -algorithm with the mask {-4/81, -5/81, 0, 30/81, ..., -4/81}"
    rd_printed: {coefficients: "-4/81 -5/81 0 30/81 60/81 1 60/81 30/81 0 -5/81 -4/81", offset: -5}
    grid: {psi0: ["-1/5", "0", "3/7", "5/7", "1", "2"]}
  - id: alshammari2025:eq7:d2_operator
    location: "eq. (7)"
    quote: '\mathbb{D}_2(g^i)_{3n} = 21(D^2g^i)_n'
    quantity: 'the $\psi_0$-part of the rules (4) is $\mathbb{D}_2/81$ with $\mathbb{D}_2$ of (7)'
    published: true
    kind: alshammari_identity
    equation: eq7
    grid: {psi0: ["-1/5", "3/7", "6/7", "1"]}
  - id: alshammari2025:eq8:symbol_equals_rules
    location: "eq. (8) vs rules (4)"
    quote: '$$L(a) = \frac{(1+a+a^2)^4}{3^4} \left(\frac{1}{a^3} (7\psi_0 - 4) + \frac{1}{a^4} (11 - 14\psi_0) + \frac{1}{a^5} (7\psi_0 - 4) \right). \quad (8)$$'
    quantity: 'symbol (8) equals the mask of rules (4), $\psi_0$ in $\{-1/5, 0, 2/7, 3/7, 5/7, 1\}$'
    published: true
    kind: families_equal
    a: {family: alshammari}
    b: {family: alshammari_symbol}
    grid: {psi0: ["-1/5", "0", "2/7", "3/7", "5/7", "1"]}
  - id: alshammari2025:eq8:factor_four
    location: "Sect. 3.1, before (8)"
    quote: 'The generation of cubic polynomials by the proposed algorithm implies the inclusion of the factor $(1+a+a^2)^4$ in its symbol'
    quantity: '$(1+a+a^2)^4$ divides the symbol, $\psi_0$ in $\{-1/5, 0, 2/7, \dots, 1\}$'
    published: 4
    kind: factor_power
    at_least: true
    family: alshammari
    grid: {psi0: ["-1/5", "0", "2/7", "3/7", "4/7", "5/7", "6/7", "1"]}
  - id: alshammari2025:eq9:rb_minus_d2
    location: "eq. (9)"
    quote: '$$R_A g^i := R_B g^i - 3^{-2i} \frac{(1-\psi_0)}{81} \mathbb{D}_2(g^i), \quad (9)$$'
    quantity: 'mask of $R_A(\psi_0) = R_B - \frac{1-\psi_0}{81} \mathbb{D}_2$ with $R_B$ = mask B of Sect. 5'
    published: true
    kind: alshammari_identity
    equation: eq9
    grid: {psi0: ["-1/5", "0", "3/7", "5/7", "1"]}
  - id: alshammari2025:eq15:rb_minus_d2
    location: "eq. (15)"
    quote: '$$R_A g^i := R_B g^i - 3^{-2i-4}(1 - \psi_0)\mathbb{D}_2(g^i), \quad (15)$$'
    quantity: '$R_A(\psi_0) = R_B - 3^{-4} (1-\psi_0) \mathbb{D}_2$ with the mask B printed after (15)'
    published: true
    kind: alshammari_identity
    equation: eq15
    grid: {psi0: ["0", "2/7", "4/7", "6/7"]}
  - id: alshammari2025:table1:psi0_is_rd
    location: "Table 1 / Remark 1"
    quote: 'If $\psi_0 = 0$ , the algorithm is R_D -algorithm.'
    quantity: '$\psi_0 = 0$ gives $R_D$ (4-point Deslauriers-Dubuc, from Lagrange interpolation)'
    published: true
    kind: masks_equal
    a: ra_0
    b: rd_4pt
  - id: alshammari2025:table1:psi0_row
    location: 'Table 1, row $\psi_0 = 0$'
    quote: '| 0 | $\{\frac{-4}{81}, \frac{-5}{81}, 0, \frac{30}{81}, \frac{60}{81}, 1, \frac{60}{81}, \frac{30}{81}, 0, \frac{-5}{81}, \frac{-4}{81}\}$ | R_D -Algorithm |'
    quantity: 'printed $R_D$ row against $R_A(0)$'
    published: ["-4/81", "-5/81", "0", "30/81", "60/81", "1", "60/81", "30/81", "0", "-5/81", "-4/81"]
    kind: coefficients
    mask: ra_0
    evidence: alshammari2025/table1.csv
  - id: alshammari2025:table1:general_row
    location: 'Table 1, row $\psi_0$'
    quote: '$\{\frac{-4+7\psi_0}{81}, \frac{-5+14\psi_0}{81}, \frac{21\psi_0}{81}, \frac{30}{81}, \frac{60-21\psi_0}{81}, \frac{81-42\psi_0}{81}, \frac{60-21\psi_0}{81}, \frac{30}{81}, \frac{21\psi_0}{81}, \frac{-5+14\psi_0}{81}, \frac{-4+7\psi_0}{81}\}$'
    quantity: 'printed general row evaluated at $\psi_0 = 3/7$ against the rules (4)'
    published: ["-1/81", "1/81", "1/9", "10/27", "17/27", "7/9", "17/27", "10/27", "1/9", "1/81", "-1/81"]
    kind: coefficients
    mask: ra_3o7
    evidence: alshammari2025/table1.csv
    note: 'printed row evaluated at $\psi_0 = 3/7$'
  - id: alshammari2025:table1:psi1_row
    location: 'Table 1, row $\psi_0 = 1$; Remark 1'
    quote: '| 1 | $\{\frac{1}{27}, \frac{1}{9}, \frac{7}{27}, \frac{10}{27}, \frac{13}{27}, \frac{13}{27}, \frac{10}{27}, \frac{7}{27}, \frac{1}{9}, \frac{1}{27}\}$ | R_B -Algorithm |'
    quantity: 'printed $R_B$ row against $R_A(1)$'
    published: ["1/27", "1/9", "7/27", "10/27", "13/27", "13/27", "10/27", "7/27", "1/9", "1/27"]
    kind: coefficients
    mask: ra_1
    corrected: ["1/27", "1/9", "7/27", "10/27", "13/27", "13/27", "13/27", "10/27", "7/27", "1/9", "1/27"]
    explain: '$R_A(1)$ has 11 entries with three central 13/27; the printed row drops one 13/27.'
    evidence: alshammari2025/table1.csv
  - id: alshammari2025:table1:psi1_is_cubic_bspline
    location: "Table 1 / Remark 1 / Sect. 5"
    quote: 'the cubic B-spline (R_B -algorithm) are the most practical methods … when $\psi_0 = 1$ it becomes the R_B -algorithm … R_B denotes the cubic B-spline associated with the mask'
    quantity: '$\psi_0 = 1$ gives the cubic B-spline (as coefficients, up to shift)'
    published: true
    corrected: false
    explain: '$R_A(1) = (1+z+z^2)^3 (1+z^2+z^4)/27$ (shifted), an 11-entry mask; the cubic B-spline `b3` has 9 entries. The paper calls $R_A(1)$ ''the cubic B-spline'' and prints its 11-entry mask B.'
    kind: masks_equal
    a: ra_1
    b: b3
    up_to_shift: true
  - id: alshammari2025:remark1:rb_mask_sum_rules
    location: "Remark 1"
    quote: 'when $\psi_0 = 1$ it becomes the R_B -algorithm with the mask $\{\frac{1}{27}, \frac{1}{9}, \frac{7}{27}, \frac{10}{27}, \frac{13}{27}, \frac{13}{27}, \frac{10}{27}, \frac{7}{27}, \frac{1}{9}, \frac{1}{27}\}$'
    quantity: '$R_B$ mask printed in Remark 1 (10 entries) satisfies the sum rules'
    published: true
    corrected: false
    explain: 'The $R_B$ mask of Remark 1 and Table 1 lists 10 entries (one 13/27 is missing) and sums to 68/27 instead of 3.'
    kind: property
    property: satisfies_sum_rules
    masks: [rb_remark1]
  - id: alshammari2025:sect5:b_mask_is_psi1
    location: "Sect. 5, eq. (15)"
    quote: '$B = \{\frac{1}{27}, \frac{3}{27}, \frac{7}{27}, \frac{10}{27}, \frac{13}{27}, \frac{13}{27}, \frac{13}{27}, \frac{10}{27}, \frac{7}{27}, \frac{3}{27}, \frac{1}{27}\}$'
    quantity: 'mask B of Sect. 5 equals $R_A(1)$'
    published: true
    kind: masks_equal
    a: rb_sect5
    b: ra_1
  - id: alshammari2025:sect3:smoothing_factor_degree
    location: "Sect. 3.2"
    quote: 'The presence of smoothing factor $(1+a+a^2)^\delta$ , $\delta \in \mathbb{N}$ , in the symbol of a refinement algorithm … This condition ensures that the proposed refinement algorithm is capable of generating all polynomials of degree at most δ'
    quantity: '$(1+a+a^2)^\delta$ in the symbol $\Rightarrow$ generation of degree $\delta$ (published: degree $- \delta = 0$)'
    published: 0
    kind: generation_from_factor
    masks: [ra_3o7, ra_0, b3]
    corrected: -1
    explain: 'The factor $(1+a+a^2)^\delta$ gives generation of degree $\delta - 1$ ($R_A$: factor 4, $\Pi_3$, as the paper says elsewhere).'
  - id: alshammari2025:sect2:generates_pi3_psi_0
    location: "Sect. 2, end"
    quote: 'it is capable of generating polynomials up to degree Π_3'
    quantity: 'generation degree of $R_A(0)$ (factor power $- 1$)'
    published: 3
    kind: generation_degree
    family: alshammari
    grid: {psi0: ["0"]}

  - id: alshammari2025:sect2:generates_pi3_psi_2o7
    location: "Sect. 2, end"
    quote: 'it is capable of generating polynomials up to degree Π_3'
    quantity: 'generation degree of $R_A(2/7)$ (factor power $- 1$)'
    published: 3
    kind: generation_degree
    family: alshammari
    grid: {psi0: ["2/7"]}

  - id: alshammari2025:sect2:generates_pi3_psi_3o7
    location: "Sect. 2, end"
    quote: 'it is capable of generating polynomials up to degree Π_3'
    quantity: 'generation degree of $R_A(3/7)$ (factor power $- 1$)'
    published: 3
    kind: generation_degree
    family: alshammari
    grid: {psi0: ["3/7"]}

  - id: alshammari2025:sect2:generates_pi3_psi_4o7
    location: "Sect. 2, end"
    quote: 'it is capable of generating polynomials up to degree Π_3'
    quantity: 'generation degree of $R_A(4/7)$ (factor power $- 1$)'
    published: 3
    kind: generation_degree
    family: alshammari
    grid: {psi0: ["4/7"]}

  - id: alshammari2025:sect2:generates_pi3_psi_5o7
    location: "Sect. 2, end"
    quote: 'it is capable of generating polynomials up to degree Π_3'
    quantity: '$R_A(5/7)$ is $\Pi_3$-generating in the sense of Definition 3: $(1+a+a^2)^4$ divides its symbol (published: the power 4, at least)'
    published: 4
    perturbed: 6
    kind: factor_power
    at_least: true
    family: alshammari
    grid: {psi0: ["5/7"]}
    note: 'Definition 3: $\Pi_c$-generating means $R_A^\infty q^0 \in \Pi_c$ for $q \in \Pi_c$, which $R_A(5/7) =$ `b4` (factor power 5, $\Pi_4$-generating) satisfies for $c = 3$; the extra degree is the finding `relation:ra_5o7_is_b4`'
  - id: alshammari2025:sect2:generates_pi3_psi_6o7
    location: "Sect. 2, end"
    quote: 'it is capable of generating polynomials up to degree Π_3'
    quantity: 'generation degree of $R_A(6/7)$ (factor power $- 1$)'
    published: 3
    kind: generation_degree
    family: alshammari
    grid: {psi0: ["6/7"]}

  - id: alshammari2025:sect2:generates_pi3_psi_1
    location: "Sect. 2, end"
    quote: 'it is capable of generating polynomials up to degree Π_3'
    quantity: 'generation degree of $R_A(1)$ (factor power $- 1$)'
    published: 3
    kind: generation_degree
    family: alshammari
    grid: {psi0: ["1"]}

  - id: alshammari2025:sect3:reproduces_linear_psi_2o7
    location: "Sect. 3.2"
    quote: 'even though R_A -algorithm in (6) reproduce polynomial in Π_1'
    quantity: '$R_A(2/7)$ reproduces exactly $\Pi_1$ (and not $\Pi_2$)'
    published: 1
    kind: reproduction_degree
    masks: [ra_2o7]
  - id: alshammari2025:sect3:reproduces_linear_psi_3o7
    location: "Sect. 3.2"
    quote: 'even though R_A -algorithm in (6) reproduce polynomial in Π_1'
    quantity: '$R_A(3/7)$ reproduces exactly $\Pi_1$ (and not $\Pi_2$)'
    published: 1
    kind: reproduction_degree
    masks: [ra_3o7]
  - id: alshammari2025:sect3:reproduces_linear_psi_4o7
    location: "Sect. 3.2"
    quote: 'even though R_A -algorithm in (6) reproduce polynomial in Π_1'
    quantity: '$R_A(4/7)$ reproduces exactly $\Pi_1$ (and not $\Pi_2$)'
    published: 1
    kind: reproduction_degree
    masks: [ra_4o7]
  - id: alshammari2025:sect3:reproduces_linear_psi_5o7
    location: "Sect. 3.2"
    quote: 'even though R_A -algorithm in (6) reproduce polynomial in Π_1'
    quantity: '$R_A(5/7)$ reproduces exactly $\Pi_1$ (and not $\Pi_2$)'
    published: 1
    kind: reproduction_degree
    masks: [ra_5o7]
  - id: alshammari2025:sect3:reproduces_linear_psi_6o7
    location: "Sect. 3.2"
    quote: 'even though R_A -algorithm in (6) reproduce polynomial in Π_1'
    quantity: '$R_A(6/7)$ reproduces exactly $\Pi_1$ (and not $\Pi_2$)'
    published: 1
    kind: reproduction_degree
    masks: [ra_6o7]
  - id: alshammari2025:sect3:reproduces_linear_psi_1
    location: "Sect. 3.2"
    quote: 'even though R_A -algorithm in (6) reproduce polynomial in Π_1'
    quantity: '$R_A(1)$ reproduces exactly $\Pi_1$ (and not $\Pi_2$)'
    published: 1
    kind: reproduction_degree
    masks: [ra_1]
  - id: alshammari2025:thm1:constant_psi_2o7
    location: "Theorem 1"
    quote: 'For each $q \in \Pi_3$ , the algorithm satisfies the following generation property: … $$R_A^\infty q^0 = q + \frac{\psi_0}{81} q''''.$$'
    quantity: '$C$ in $R_A^\infty q^0 = q + C q''''$ at $\psi_0 = 2/7$ (exact limit of $x^2$ samples)'
    published: "psi0/81"
    perturbed: "psi0/80"
    kind: theorem1_psi
    psi0: "2/7"
    corrected: "7psi0/24"
    explain: 'Exact limits of sampled quadratics give $R_A^\infty q^0 = q + (7 \psi_0/24) q'''' = q + \psi_0/81 \cdot 21 \cdot 9/8\, q''''$: the $\psi$-terms of all levels add up (see (10)), Theorem 1 keeps only 1/81.'
  - id: alshammari2025:thm1:constant_psi_3o7
    location: "Theorem 1"
    quote: 'For each $q \in \Pi_3$ , the algorithm satisfies the following generation property: … $$R_A^\infty q^0 = q + \frac{\psi_0}{81} q''''.$$'
    quantity: '$C$ in $R_A^\infty q^0 = q + C q''''$ at $\psi_0 = 3/7$ (exact limit of $x^2$ samples)'
    published: "psi0/81"
    perturbed: "psi0/80"
    kind: theorem1_psi
    psi0: "3/7"
    corrected: "7psi0/24"
    explain: 'Exact limits of sampled quadratics give $R_A^\infty q^0 = q + (7 \psi_0/24) q'''' = q + \psi_0/81 \cdot 21 \cdot 9/8\, q''''$: the $\psi$-terms of all levels add up (see (10)), Theorem 1 keeps only 1/81.'
  - id: alshammari2025:thm1:constant_psi_4o7
    location: "Theorem 1"
    quote: 'For each $q \in \Pi_3$ , the algorithm satisfies the following generation property: … $$R_A^\infty q^0 = q + \frac{\psi_0}{81} q''''.$$'
    quantity: '$C$ in $R_A^\infty q^0 = q + C q''''$ at $\psi_0 = 4/7$ (exact limit of $x^2$ samples)'
    published: "psi0/81"
    perturbed: "psi0/80"
    kind: theorem1_psi
    psi0: "4/7"
    corrected: "7psi0/24"
    explain: 'Exact limits of sampled quadratics give $R_A^\infty q^0 = q + (7 \psi_0/24) q'''' = q + \psi_0/81 \cdot 21 \cdot 9/8\, q''''$: the $\psi$-terms of all levels add up (see (10)), Theorem 1 keeps only 1/81.'
  - id: alshammari2025:thm1:constant_psi_5o7
    location: "Theorem 1"
    quote: 'For each $q \in \Pi_3$ , the algorithm satisfies the following generation property: … $$R_A^\infty q^0 = q + \frac{\psi_0}{81} q''''.$$'
    quantity: '$C$ in $R_A^\infty q^0 = q + C q''''$ at $\psi_0 = 5/7$ (exact limit of $x^2$ samples)'
    published: "psi0/81"
    perturbed: "psi0/80"
    kind: theorem1_psi
    psi0: "5/7"
    corrected: "7psi0/24"
    explain: 'Exact limits of sampled quadratics give $R_A^\infty q^0 = q + (7 \psi_0/24) q'''' = q + \psi_0/81 \cdot 21 \cdot 9/8\, q''''$: the $\psi$-terms of all levels add up (see (10)), Theorem 1 keeps only 1/81.'
  - id: alshammari2025:thm1:constant_psi_6o7
    location: "Theorem 1"
    quote: 'For each $q \in \Pi_3$ , the algorithm satisfies the following generation property: … $$R_A^\infty q^0 = q + \frac{\psi_0}{81} q''''.$$'
    quantity: '$C$ in $R_A^\infty q^0 = q + C q''''$ at $\psi_0 = 6/7$ (exact limit of $x^2$ samples)'
    published: "psi0/81"
    perturbed: "psi0/80"
    kind: theorem1_psi
    psi0: "6/7"
    corrected: "7psi0/24"
    explain: 'Exact limits of sampled quadratics give $R_A^\infty q^0 = q + (7 \psi_0/24) q'''' = q + \psi_0/81 \cdot 21 \cdot 9/8\, q''''$: the $\psi$-terms of all levels add up (see (10)), Theorem 1 keeps only 1/81.'
  - id: alshammari2025:thm1:constant_psi_1
    location: "Theorem 1"
    quote: 'For each $q \in \Pi_3$ , the algorithm satisfies the following generation property: … $$R_A^\infty q^0 = q + \frac{\psi_0}{81} q''''.$$'
    quantity: '$C$ in $R_A^\infty q^0 = q + C q''''$ at $\psi_0 = 1$ (exact limit of $x^2$ samples)'
    published: "psi0/81"
    perturbed: "psi0/80"
    kind: theorem1_psi
    psi0: "1"
    corrected: "7psi0/24"
    explain: 'Exact limits of sampled quadratics give $R_A^\infty q^0 = q + (7 \psi_0/24) q'''' = q + \psi_0/81 \cdot 21 \cdot 9/8\, q''''$: the $\psi$-terms of all levels add up (see (10)), Theorem 1 keeps only 1/81.'
  - id: alshammari2025:eq10:induction
    location: "Theorem 1 proof, eq. (10)"
    quote: '$$R_A^{i+1} q^0 = q^{i+1} + \frac{\psi_0}{81} q^{(2), i+1} \sum_{n=0}^i 3^{-2n}. \quad (10)$$'
    quantity: '(10) for $q = x^2$ and a cubic, $\psi_0 = 3/7, 5/7$, $i = 0, \dots, 2$ (exact)'
    published: true
    kind: eq10
    psi0: ["3/7", "5/7"]
    q: [[0, 0, 1], [1, 2, 3, 4]]
    note: '(10) is right; summed to $i \to \infty$ it gives $21 \cdot 9/8 / 81 = 7/24$, not Theorem 1''s 1/81'
  # ---- Sect. 4.1, Theorem 4 ----
  - id: alshammari2025:eq11:symbol_definition
    location: "eq. (11)"
    quote: '$$L_\beta(a) = \sum_{n \in \mathbb{Z}} m_n^{[\beta]}. \quad (11)$$'
    quantity: '$L_1(a)$ equals $\sum_n m_n^{[1]}$ (as printed, without $a^n$)'
    published: true
    kind: eq11
    beta: 1
    mask: ra_3o7
    corrected: false
    explain: 'As printed (11) is a number (3); the symbol is $\sum_n m_n^{[\beta]} a^n$.'
  - id: alshammari2025:thm4:L1_symbol
    location: 'Theorem 4 proof, $L_1(a)$'
    quote: '$$L_1(a) = \frac{(1+a+a^2)^4}{3^4} \left(\frac{1}{a^3}(7\psi_0 - 4)'
    quantity: 'printed $L_1 = (1+a+a^2)^p/3^e$ (8-bracket): $[p, e]$ against $m^{[1]}$ ($\psi_0 = 3/7$)'
    published: [4, 4]
    perturbed: [3, 4]
    kind: divided_symbol
    beta: 1
    mask: ra_3o7
    corrected: [3, 3]
    explain: 'Each printed $L_\beta$ carries one factor $(1+a+a^2)/3$ too many: $L_1 = 3^1 L/(1+a+a^2)^1 = (1+a+a^2)^3/3^3 (\dots)$; the printed masks $m^{[\beta]}$ are those of the correct symbols.'
  - id: alshammari2025:thm4:L2_symbol
    location: 'Theorem 4 proof, $L_2(a)$'
    quote: '$$L_2(a) := \frac{(1+a+a^2)^3}{3^3}'
    quantity: 'printed $L_2 = (1+a+a^2)^p/3^e$ (8-bracket): $[p, e]$ against $m^{[2]}$ ($\psi_0 = 3/7$)'
    published: [3, 3]
    perturbed: [2, 3]
    kind: divided_symbol
    beta: 2
    mask: ra_3o7
    corrected: [2, 2]
    explain: 'Each printed $L_\beta$ carries one factor $(1+a+a^2)/3$ too many: $L_2 = 3^2 L/(1+a+a^2)^2 = (1+a+a^2)^2/3^2 (\dots)$; the printed masks $m^{[\beta]}$ are those of the correct symbols.'
  - id: alshammari2025:thm4:L3_symbol
    location: 'Theorem 4 proof, $L_3(a)$'
    quote: '$$L_3(a) := \frac{(1+a+a^2)^2}{3^2}'
    quantity: 'printed $L_3 = (1+a+a^2)^p/3^e$ (8-bracket): $[p, e]$ against $m^{[3]}$ ($\psi_0 = 3/7$)'
    published: [2, 2]
    perturbed: [1, 2]
    kind: divided_symbol
    beta: 3
    mask: ra_3o7
    corrected: [1, 1]
    explain: 'Each printed $L_\beta$ carries one factor $(1+a+a^2)/3$ too many: $L_3 = 3^3 L/(1+a+a^2)^3 = (1+a+a^2)^1/3^1 (\dots)$; the printed masks $m^{[\beta]}$ are those of the correct symbols.'
  - id: alshammari2025:thm4:L4_symbol
    location: 'Theorem 4 proof, $L_4(a)$'
    quote: '$$L_4(a) := \frac{(1+a+a^2)}{3}'
    quantity: 'printed $L_4 = (1+a+a^2)^p/3^e$ (8-bracket): $[p, e]$ against $m^{[4]}$ ($\psi_0 = 3/7$)'
    published: [1, 1]
    perturbed: [0, 1]
    kind: divided_symbol
    beta: 4
    mask: ra_3o7
    corrected: [0, 0]
    explain: 'Each printed $L_\beta$ carries one factor $(1+a+a^2)/3$ too many: $L_4 = 3^4 L/(1+a+a^2)^4 = (1+a+a^2)^0/3^0 (\dots)$; the printed masks $m^{[\beta]}$ are those of the correct symbols.'
  - id: alshammari2025:thm4:m1
    location: 'Theorem 4 proof, $m^{[1]}$'
    quote: '\frac{-4+7\psi_0}{27}, \frac{-1+7\psi_0}{27}, \frac{5+7\psi_0}{27}, \frac{26-14\psi_0}{27}, \frac{29-14\psi_0}{27}'
    quantity: 'first divided-difference mask at $\psi_0 = 3/7$'
    published: ["-1/27", "2/27", "8/27", "20/27", "23/27", "20/27", "8/27", "2/27", "-1/27"]
    kind: coefficients
    mask: ra_3o7
    divided_difference: 1
    note: 'printed $m^{[1]}$ evaluated at $\psi_0 = 3/7$'
  - id: alshammari2025:thm4:m1_sum_rules
    location: "Theorem 4 proof"
    quote: 'It is clear that, $\sum_{n \in \mathbb{Z}} m_{l+3n}^{[1]} = 1$ for $l = 0, 1, 2$ .'
    quantity: '$m^{[1]}$ satisfies the sum rules ($\psi_0 = 3/7, 5/7$)'
    published: true
    kind: property
    property: d1_satisfies_sum_rules
    masks: [ra_3o7, ra_5o7]
  - id: alshammari2025:thm4:m2
    location: 'Theorem 4 proof, $m^{[2]}$'
    quote: '\frac{-4+7\psi_0}{9}, \frac{1}{3}, \frac{2}{3}, \frac{17-14\psi_0}{9}, \frac{2}{3}, \frac{1}{3}, \frac{-4+7\psi_0}{9}'
    quantity: 'second divided-difference mask at $\psi_0 = 3/7$'
    published: ["-1/9", "1/3", "2/3", "11/9", "2/3", "1/3", "-1/9"]
    kind: coefficients
    mask: ra_3o7
    divided_difference: 2
    note: 'printed $m^{[2]}$ evaluated at $\psi_0 = 3/7$'
  - id: alshammari2025:thm4:m3
    location: 'Theorem 4 proof, $m^{[3]}$'
    quote: '\frac{-4+7\psi_0}{3}, \frac{7-7\psi_0}{3}, 1, \frac{7-7\psi_0}{3}, \frac{-4+7\psi_0}{3}'
    quantity: 'third divided-difference mask at $\psi_0 = 3/7$'
    published: ["-1/3", "4/3", "1", "4/3", "-1/3"]
    kind: coefficients
    mask: ra_3o7
    divided_difference: 3
    note: 'printed $m^{[3]}$ evaluated at $\psi_0 = 3/7$'
  - id: alshammari2025:thm4:m4
    location: 'Theorem 4 proof, $m^{[4]}$'
    quote: '$$m^{[4]} := (-4+7\psi_0, 11-14\psi_0, -4+7\psi_0),$$'
    quantity: 'fourth divided-difference mask at $\psi_0 = 3/7$'
    published: ["-1", "5", "-1"]
    kind: coefficients
    mask: ra_3o7
    divided_difference: 4
    note: 'printed $m^{[4]}$ evaluated at $\psi_0 = 3/7$'
  - id: alshammari2025:thm4:c0_range
    location: "Theorem 4 proof"
    quote: 'Therefore, R_A -algorithm is uniformly convergent for the given range $-\frac{25}{14} < \psi_0 < \frac{53}{14}$ .'
    quantity: '$C^0$ ($L = 1$) range of $\psi_0$: $\|\frac{1}{3} R_{A,1}\| < 1$'
    published: ["-25/14", "53/14"]
    kind: interval_l1
    family: alshammari
    k: 0
    evidence: alshammari2025/table_theorem4.csv
  - id: alshammari2025:thm4:c1_range
    location: "Theorem 4 proof"
    quote: 'indicating that R_A -algorithm is C^1 for $-\frac{1}{14} < \psi_0 < \frac{13}{7}$ .'
    quantity: '$C^1$ ($L = 1$) range of $\psi_0$: $\|\frac{1}{3} R_{A,2}\| < 1$'
    published: ["-1/14", "13/7"]
    kind: interval_l1
    family: alshammari
    k: 1
    evidence: alshammari2025/table_theorem4.csv
  - id: alshammari2025:thm4:c2_range
    location: "Theorem 4 proof"
    quote: 'implying that R_A -algorithm is C^2 for $\frac{1}{7} < \psi_0 < \frac{10}{7}$ .'
    quantity: '$C^2$ ($L = 1$) range of $\psi_0$: $\|\frac{1}{3} R_{A,3}\| < 1$'
    published: ["1/7", "10/7"]
    kind: interval_l1
    family: alshammari
    k: 2
    evidence: alshammari2025/table_theorem4.csv
  - id: alshammari2025:thm4:c3_range
    location: "Theorem 4"
    quote: 'Then, the R_A -algorithm produces limit functions that are C^3 -smooth for $\frac{4}{7} < \psi_0 < 1$ .'
    quantity: '$C^3$ ($L = 1$) range of $\psi_0$: $\|\frac{1}{3} R_{A,4}\| < 1$'
    published: ["4/7", "1"]
    kind: interval_l1
    family: alshammari
    k: 3
    evidence: alshammari2025/table_theorem4.csv
  - id: alshammari2025:thm4:c3_step_scheme_index
    location: 'Theorem 4 proof, $C^3$ step'
    quote: 'also $\|\frac{1}{3}R_{A,3}\|_\infty < 1$ for $\frac{4}{7} < \psi_0 < 1$ .'
    quantity: 'range where $\|\frac{1}{3} R_{A,3}\| < 1$, as printed in the $C^3$ step'
    published: ["4/7", "1"]
    kind: interval_l1
    family: alshammari
    k: 2
    corrected: ["1/7", "10/7"]
    explain: '$\|\frac{1}{3} R_{A,3}\| < 1$ holds on $(1/7, 10/7)$ (the $C^2$ step); $(4/7, 1)$ is the range of $\|\frac{1}{3} R_{A,4}\|$: $R_{A,3}$ is printed where $R_{A,4}$ is meant.'
    evidence: alshammari2025/table_theorem4.csv
  - id: alshammari2025:thm4:c3_grid
    location: "Theorem 4"
    quote: 'Then, the R_A -algorithm produces limit functions that are C^3 -smooth for $\frac{4}{7} < \psi_0 < 1$ .'
    quantity: '$R_A(\psi_0)$ certified $C^3$ on a grid inside $(4/7, 1)$'
    published: 3
    kind: smoothness_grid
    family: alshammari
    grid: {psi0: ["3/5", "2/3", "5/7", "3/4", "6/7", "99/100"]}
  - id: alshammari2025:thm4:c3_psi_5o7
    location: "Theorem 4"
    quote: 'Then, the R_A -algorithm produces limit functions that are C^3 -smooth'
    quantity: '$R_A(5/7)$ is $C^3$'
    published: 3
    kind: smoothness
    mask: ra_5o7
  - id: alshammari2025:sect4:psi0_zero_c1
    location: "Sect. 4.1, before Theorem 4"
    quote: 'If $\psi_0 = 0$ , the mask given in (4) corresponds to the four-point algorithm which is C^1 -continuous.'
    quantity: '$R_A(0)$ is exactly $C^1$'
    published: 1
    kind: smoothness_grid
    mode: exact
    masks: [ra_0]
  - id: alshammari2025:eq16:best_smoothness
    location: "eq. (16)"
    quote: 'provide the best smoothness as given in theorem 4.3'
    quantity: 'on (16) the smoothness is $C^3$ and not more (grid)'
    published: 3
    kind: smoothness_grid
    mode: exact
    family: alshammari
    grid: {psi0: ["3/5", "5/7", "6/7", "99/100"]}
  - id: alshammari2025:sect4:support_psi_2o7
    location: "Sect. 4.1, Basic limit function; Figure 1"
    quote: 'is confined to the interval $[-2.5, 2.5]$'
    quantity: 'support of the basic limit function of $R_A(2/7)$ lies in $[-2.5, 2.5]$'
    published: ["-5/2", "5/2"]
    perturbed: ["-5/2", "3/2"]
    kind: support_within
    masks: [ra_2o7]
  - id: alshammari2025:sect4:support_psi_3o7
    location: "Sect. 4.1, Basic limit function; Figure 1"
    quote: 'is confined to the interval $[-2.5, 2.5]$'
    quantity: 'support of the basic limit function of $R_A(3/7)$ lies in $[-2.5, 2.5]$'
    published: ["-5/2", "5/2"]
    perturbed: ["-5/2", "3/2"]
    kind: support_within
    masks: [ra_3o7]
  - id: alshammari2025:sect4:support_psi_4o7
    location: "Sect. 4.1, Basic limit function; Figure 1"
    quote: 'is confined to the interval $[-2.5, 2.5]$'
    quantity: 'support of the basic limit function of $R_A(4/7)$ lies in $[-2.5, 2.5]$'
    published: ["-5/2", "5/2"]
    perturbed: ["-5/2", "3/2"]
    kind: support_within
    masks: [ra_4o7]
  - id: alshammari2025:sect4:support_psi_5o7
    location: "Sect. 4.1, Basic limit function; Figure 1"
    quote: 'is confined to the interval $[-2.5, 2.5]$'
    quantity: 'support of the basic limit function of $R_A(5/7)$ lies in $[-2.5, 2.5]$'
    published: ["-5/2", "5/2"]
    perturbed: ["-5/2", "3/2"]
    kind: support_within
    masks: [ra_5o7]
  - id: alshammari2025:sect4:support_psi_6o7
    location: "Sect. 4.1, Basic limit function; Figure 1"
    quote: 'is confined to the interval $[-2.5, 2.5]$'
    quantity: 'support of the basic limit function of $R_A(6/7)$ lies in $[-2.5, 2.5]$'
    published: ["-5/2", "5/2"]
    perturbed: ["-5/2", "3/2"]
    kind: support_within
    masks: [ra_6o7]
  # ---- Sect. 4.2 ----
  - id: alshammari2025:lemma1:one_step_bound
    location: "Lemma 1"
    quote: 'Suppose R_A be the proposed refinement algorithm with parameter $\psi_0 = \tau 3^{-i_0}$ . Let $\hat{g}^i, i \geq i_0$ , be a sequence of data sampled from a function $g \in W_\infty^4(\mathbb{R})$ … $$\|R_A \hat{g}^i - \hat{g}^{i+1}\|_\infty \leq c_g 3^{-2(i+i_0)},$$ … for some constant $c_g > 0$ depending on g .'
    quantity: '$\|R_A g^i - g^{i+1}\| / 3^{-2(i+i_0)}$ at $i = i_0$ stays bounded for $\psi_0 = \tau 3^{-i_0}$ (Lemma 1), $g = x^2$, $\tau = 1$'
    published: true
    kind: one_step_error
    psi_rule: lemma1
    i0: [1, 2, 3, 4]
    corrected: false
    explain: 'With $\psi_0 = \tau 3^{-i_0}$ the perturbation term is $(7 \tau/27) g'''' 3^{-(i_0+2i)}$, so the ratio grows like $3^{i_0}$ and no $c_g$ independent of $i_0$ exists; with (5), $\psi_0 = \tau 3^{-2i_0}$, the ratio is constant (14/27).'
  - id: alshammari2025:lemma1:psi_rule_vs_eq13
    location: "Lemma 1 vs eq. (13)"
    quote: 'Suppose R_A be the proposed refinement algorithm with parameter $\psi_0 = \tau 3^{-i_0}$ [...] \frac{\tau}{81} 3^{-2i_0} \mathbb{D}_2(\hat{g}^i)_{3n+1}. \quad (13)'
    quantity: 'the power of $3^{-i_0}$ in $\psi_0$: Lemma 1 (first) vs (13) (second)'
    published: {first: "1", second: "2"}
    corrected: {first: "2", second: "2"}
    perturbed: {first: "2", second: "2"}
    kind: printed_pair
    explain: 'Lemma 1 assumes $\psi_0 = \tau 3^{-i_0}$, its proof (13) uses $\psi_0 = \tau 3^{-2i_0}$ of (5); only the latter gives the bound of Lemma 1 (see the Lemma 1 row).'
  - id: alshammari2025:eq14:perturbation_order
    location: "eq. (14)"
    quote: 'with parameter $\psi_0 = \tau 3^{-i_0}$ … $$|(R_A \hat{g}^i)_{3n+1} - \hat{g}_{3n+1}^{i+1}| \leq |(R_D \hat{g}^i)_{3n+1} - \hat{g}_{3n+1}^{i+1}| + O(3^{-2(i+i_0)}). \quad (14)$$'
    quantity: 'the $R_A - R_D$ term is $O(3^{-2(i+i_0)})$ under Lemma 1''s $\psi_0 = \tau 3^{-i_0}$ ($g = x^2$, where $R_D$ is exact)'
    published: true
    kind: one_step_error
    psi_rule: lemma1
    i0: [1, 2, 3]
    corrected: false
    explain: 'Under (5) the term is $O(3^{-2(i+i_0)})$ (constant ratio 14/27); under the $\psi_0 = \tau 3^{-i_0}$ of Lemma 1 it is only $O(3^{-(2i+i_0)})$.'
  - id: alshammari2025:thm5:limit_bound
    location: "Theorem 5"
    quote: 'sampled from a function $g \in W_\infty^4(\mathbb{R})$ , i.e., $g^0: = \hat{g}^{i_0}$ . Let R_A be the proposed refinement algorithm with the refinement rule in (4), and $0 \leq \psi_0 \leq \tau 3^{-i_0}$ with constant $\tau > 0$ . Then we have … $$\|R_A^\infty g^0 - g\|_\infty \leq c_g \tau 3^{-4i_0},$$ … where $c_g, \tau > 0$ is a constant depending on g and τ but independent of i_0 .'
    quantity: '$\|R_A^\infty g^0 - g\| / 3^{-4i_0}$ bounded for $\psi_0 = \tau 3^{-i_0}$ (the hypothesis of Theorem 5), $g = x^2$, $\tau = 1$'
    published: true
    kind: limit_error
    psi_rule: theorem5
    i0: [1, 2, 3, 4]
    corrected: false
    explain: 'Exactly, $R_A^\infty g^0 - g = (7 \psi_0/24) h^2 g''''$ for $g = x^2$; with $\psi_0 = 3^{-i_0}$ this is $(7/12) 3^{-3i_0}$: third order, as Table 2''s `example1` reading shows. With $\psi_0 = \tau 3^{-2i_0}$ ((5)) the bound holds.'
  - id: alshammari2025:thm5:limit_bound_eq5
    location: "Theorem 5 proof"
    quote: 'by assumption $0 \leq \psi_0 \leq 3^{-2i_0}$ for some $\tau > 0$'
    quantity: '$\|R_A^\infty g^0 - g\| / 3^{-4i_0}$ bounded for $\psi_0 = 3^{-2i_0}$ (the proof''s assumption), $g = x^2$'
    published: true
    kind: limit_error
    psi_rule: eq5
    i0: [1, 2, 3, 4]
  - id: alshammari2025:thm5:hypothesis_vs_proof
    location: "Theorem 5 vs its proof"
    quote: 'and $0 \leq \psi_0 \leq \tau 3^{-i_0}$ with constant $\tau > 0$ [...] by assumption $0 \leq \psi_0 \leq 3^{-2i_0}$ for some $\tau > 0$'
    quantity: 'the power of $3^{-i_0}$ bounding $\psi_0$: statement (first) vs proof (second)'
    published: {first: "1", second: "2"}
    corrected: {first: "2", second: "2"}
    perturbed: {first: "2", second: "2"}
    kind: printed_pair
    explain: 'The theorem assumes $\psi_0 \le \tau 3^{-i_0}$, the proof uses $\psi_0 \le 3^{-2i_0}$; only the latter gives $3^{-4i_0}$.'
  # ---- Sect. 5 ----
  - id: alshammari2025:eq17:rb_difference_rules
    location: "eq. (17)"
    quote: '(DR_B g^i)_{3n} = \frac{2}{9}(Dg^i)_{n-1} + \frac{5}{9}(Dg^i)_n + \frac{2}{9}(Dg^i)_{n+1}'
    quantity: 'first divided-difference rules of $R_B$ (as a mask, index -4..4)'
    published: ["1/9", "2/9", "4/9", "4/9", "5/9", "4/9", "4/9", "2/9", "1/9"]
    kind: coefficients
    mask: ra_1
    divided_difference: 1
    note: 'mask assembled from the three rules of (17); $R_B = R_A(1)$, the mask B of Sect. 5'
  - id: alshammari2025:lemma2:eq20
    location: "Lemma 2, eq. (20)"
    quote: '\psi_0 = \tau 3^{-2i_0}, \tau > 0. … Assume that ψ_0 be provided in (5) … where $c > 0$ … If g^{i_0} satisfies the *condition-M*, then for each $i \geq i_0$, … $$(Dg^i)_n \geq 3^{-2i} \frac{(1-\psi_0)}{c} |(D^3g^i)_n|, \quad \forall n \in \mathbb{Z}. \quad (20)$$'
    quantity: 'Condition-M at level $i_0 = 0$ ($\psi_0$ of (5), i.e. any $\tau > 0$; $c > 0$) implies (20) at levels 1..3 (random exact data, $\psi_0$ in $(0, 1)$, $D^3 = D(D^2)$ as in (18))'
    published: true
    kind: random_alshammari
    statement: lemma2
    psi_range: ["0", "1"]
    corrected: false
    explain: 'A random strictly increasing data set satisfying Condition-M with its smallest $c$ breaks (20) after one step (computed column).'
  - id: alshammari2025:eq21:lemma2_3j_bound
    location: "Lemma 2 proof, before (21)"
    quote: '$$|(D^3 g^{i+1})_{3j}| \leq 7|(D^3 g^i)_j|.$$'
    quantity: '$|(D^3 g^{i+1})_{3j}| \le 7 |(D^3 g^i)_j|$, every reading of $D^3$ ($D(D^2)$, $D^2(D)$, forward, centred) in both labellings ((4), (18))'
    published: true
    kind: proof_step
    relation: "abs(D3G(3*j)) <= 7*abs(D3g(j))"
    readings: ["D(D2)", "D2(D)", "forward", "centred", "D(D2)|(18)", "D2(D)|(18)", "forward|(18)", "centred|(18)"]
    psi0: ["1/20", "2/7", "4/7", "5/7", "6/7"]
    count: 3
    note: 'holds under $D(D^2)$ in the labelling of (18) (there $(D^3 g^{i+1})_{3j} = (D^3 g^i)_j$ exactly, so the 7 is loose) and under the centred reading; fails under $D(D^2)$ with the indices of (4)'
  - id: alshammari2025:thm6:monotone
    location: "Theorem 6"
    quote: '\psi_0 = \tau 3^{-2i_0}, \tau > 0. … Assume that ψ_0 be provided in (5) … where $c > 0$ … $g^{i+1} = R_A g^i$ , $i \geq i_0$ , with R_A -algorithm in (4). If g^{i_0} assure the *condition-M*, then we have $(Dg^i)_n \geq 0$ with $i \geq i_0$ and $n \in \mathbb{Z}$ . Thus R_A -algorithm maintains monotonicity.'
    quantity: 'Condition-M ($\psi_0$ of (5): any $\tau > 0$; $c > 0$) $\Rightarrow$ monotone at levels 1..3 (random exact data, $\psi_0$ in $(0, 1)$, $i_0 = 0$)'
    published: true
    kind: random_alshammari
    statement: theorem6
    psi_range: ["0", "1"]
    corrected: false
    explain: 'For $\psi_0 < 4/7$ the first difference mask has negative entries; strictly increasing data satisfying Condition-M (with the smallest $c$) lose monotonicity (computed column). For $4/7 \le \psi_0 \le 1$ monotonicity holds for all data.'
  - id: alshammari2025:thm6:unconditional_range
    location: "Theorem 6 (range (16))"
    quote: 'Thus R_A -algorithm maintains monotonicity.'
    quantity: 'on (16) the first difference mask is nonnegative (monotone for all data), $\psi_0$ grid in $[4/7, 1]$'
    published: true
    kind: shape_unconditional
    order: 1
    family: alshammari
    grid: {psi0: ["4/7", "3/5", "5/7", "6/7", "1"]}
  - id: alshammari2025:lemma3:eq22
    location: "Lemma 3, eq. (22)"
    quote: '(D^2R_B g^{i+1})_{3n+1} = \frac{2}{3}(D^2g^i)_n + \frac{1}{3}(D^2g^i)_{n+1}'
    quantity: 'second divided-difference rules of $R_B$ (as a mask, index -3..3)'
    published: ["1/3", "1/3", "2/3", "1/3", "2/3", "1/3", "1/3"]
    kind: coefficients
    mask: ra_1
    divided_difference: 2
    note: "mask assembled from the three rules of (22)"
  - id: alshammari2025:lemma4:second_difference_psi
    location: "Lemma 4, eq. (23)"
    quote: '(D^2g^{i+1})_{3n+1} = \frac{2}{3}(D^2g^i)_n + \frac{1}{3}(D^2g^i)_{n+1}, \\ (D^2g^{i+1})_{3n+2} = \frac{1}{3}(D^2g^i)_n + \frac{2}{3}(D^2g^i)_{n+1}.'
    quantity: 'second divided-difference mask of $R_A(5/7)$ (rules $3n+1$, $3n+2$ free of $\psi_0$)'
    published: ["1/9", "1/3", "2/3", "7/9", "2/3", "1/3", "1/9"]
    kind: coefficients
    mask: ra_5o7
    divided_difference: 2
    note: '(23) evaluated at $\psi_0 = 5/7$ with $D^3 g_n = 3^i (D^2 g_n - D^2 g_{n-1})$; consistent with $m^{[2]}$'
  - id: alshammari2025:lemma5:zeros
    location: "Lemma 5, eq. (24)"
    quote: 'Lemma 5 Suppose R_A -algorithm denote the refinement algorithm given in (4) … \nabla(D^3 g^{i+1})_{3n+1} = 0, \\ \nabla(D^3 g^{i+1})_{3n+2} = 0.'
    quantity: '$\nabla(D^3 g^{i+1})$ vanishes at positions $3n+1$ and $3n+2$ ($\psi_0 = 5/7$; Lemma 5 restricts $\psi_0$ by nothing but (4))'
    published: true
    kind: lemma5_zeros
    mask: ra_5o7
    corrected: false
    explain: 'Lemma 5 is false: one step of $R_A$ multiplies the fourth differences of each residue class by a nonzero tap of $m^{[4]}$.'
  - id: alshammari2025:thm7:convex
    location: "Theorem 7"
    quote: 'Then, for any $i > i_0$ , $(\Delta g^i)_n \geq 0$ for $n \in \mathbb{Z}$ , which indicates convexity preservation property of R_A -algorithm.'
    quantity: 'Condition-A and $\psi_0$ in (16) $\Rightarrow$ convex at levels 1..3 (random exact data)'
    published: true
    kind: random_alshammari
    statement: theorem7
    psi_range: ["4/7", "1"]
  - id: alshammari2025:thm7:needs_condition_a
    location: "Theorem 7 hypotheses"
    quote: 'Let R_A be the refinement rule in (4) with ψ_0 in (16). Assume that the initial sequence, denoted by g^{i_0} be attached to $3^{-i_0}\mathbb{Z}$ , and satisfies the given *Condition-A*.'
    quantity: "convexity on (16) needs Condition-A (published true: the condition is needed)"
    published: false
    perturbed: true
    kind: shape_unconditional
    order: 2
    family: alshammari
    grid: {psi0: ["4/7", "3/5", "5/7", "6/7", "99/100"]}
    corrected: true
    explain: 'For $4/7 \le \psi_0 \le 1$ the second difference mask $m^{[2]}/9 = ((7\psi_0-4), 3, 6, (17-14\psi_0), 6, 3, (7\psi_0-4))/81$ is nonnegative, so $R_A$ preserves convexity of all convex data; Condition-A is not needed.'
    note: "published false encodes 'not for all convex data' (the theorem assumes Condition-A)"
  - id: alshammari2025:eq26:induction
    location: "Theorem 7 proof, eq. (26)"
    quote: '$$(D^2 g^i)_n \geq \frac{1-\psi_0}{c} 3^{-i} |\nabla(D^3 g^i)_{n+1}|, \quad \forall n \in \mathbb{Z}. \quad (26)$$'
    quantity: 'Condition-A at $i_0 = 0$ implies (26) at levels 1..3 (random exact convex data, $\psi_0$ in (16))'
    published: true
    kind: random_alshammari
    statement: eq26
    psi_range: ["4/7", "1"]
  # ---- Sect. 5, proof steps and labels (kind proof_step: subdiv.repro.checks_proofs) ----
  - id: alshammari2025:eq17:rule_3n
    location: 'eq. (17), rule $3n$'
    quote: (DR_B g^i)_{3n} = \frac{2}{9}(Dg^i)_{n-1} + \frac{5}{9}(Dg^i)_n + \frac{2}{9}(Dg^i)_{n+1}
    quantity: '(17) rule $3n$ with the indices of (4) ($R_B$ = the mask B of (15) $= R_A(1)$, $D$ of (2)), levels 0..2'
    published: true
    kind: proof_step
    relation: DB(3*n) == 2*Dg(n-1)/9 + 5*Dg(n)/9 + 2*Dg(n+1)/9
    var: n
    readings: [D(D2)]
    psi0: [1/2]
    count: 3
    corrected: false
    explain: 'With $g^{i+1}$ indexed as in (4) (and $R_B$ tied to (4) by (15)), the printed rule $3n$ holds at the index one lower, $3n-1$.'
  - id: alshammari2025:eq17:rule_3n_labels18
    location: 'eq. (17), rule $3n$'
    quote: (DR_B g^i)_{3n} = \frac{2}{9}(Dg^i)_{n-1} + \frac{5}{9}(Dg^i)_n + \frac{2}{9}(Dg^i)_{n+1}
    quantity: '(17) rule $3n$ with the level-$(i+1)$ data indexed one place later than (4) (the labelling of (17)-(18))'
    published: true
    kind: proof_step
    relation: DB(3*n) == 2*Dg(n-1)/9 + 5*Dg(n)/9 + 2*Dg(n+1)/9
    var: n
    readings: [D(D2)|(18)]
    psi0: [1/2]
    count: 3
  - id: alshammari2025:eq18:rule_3n
    location: 'eq. (18), rule $3n$'
    quote: (Dg^{i+1})_{3n} = \frac{2}{9}(Dg^i)_{n-1} + \frac{5}{9}(Dg^i)_n + \frac{2}{9}(Dg^i)_{n+1} \\ \qquad \qquad \qquad - 3^{-2i} \frac{(1-\psi_0)}{81} [21(D^3g^i)_n]
    quantity: '(18) rule $3n$ with the indices of (4), every reading of $D^3$ ($D(D^2)$, $D^2(D)$, forward, centred), levels 0..2'
    published: true
    kind: proof_step
    relation: DG(3*n) == 2*Dg(n-1)/9 + 5*Dg(n)/9 + 2*Dg(n+1)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(n)
    var: n
    readings: [D(D2), D2(D), forward, centred]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'With the indices of (4) no reading of $D^3$ gives the printed rule $3n$; it holds at index $3n-1$ with $D^3 = D(D^2)$.'
  - id: alshammari2025:eq18:rule_3n_labels18
    location: 'eq. (18), rule $3n$'
    quote: (Dg^{i+1})_{3n} = \frac{2}{9}(Dg^i)_{n-1} + \frac{5}{9}(Dg^i)_n + \frac{2}{9}(Dg^i)_{n+1} \\ \qquad \qquad \qquad - 3^{-2i} \frac{(1-\psi_0)}{81} [21(D^3g^i)_n]
    quantity: '(18) rule $3n$ in the labelling of (17)-(18) with $D^3 = D(D^2) = D^2(D)$'
    published: true
    kind: proof_step
    relation: DG(3*n) == 2*Dg(n-1)/9 + 5*Dg(n)/9 + 2*Dg(n+1)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(n)
    var: n
    readings: [D(D2)|(18), D2(D)|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
  - id: alshammari2025:eq17:rule_3n1
    location: 'eq. (17), rule $3n+1$'
    quote: (DR_B g^i)_{3n+1} = \frac{1}{9}(Dg^i)_{n-1} + \frac{4}{9}(Dg^i)_n + \frac{4}{9}(Dg^i)_{n+1}
    quantity: '(17) rule $3n+1$ with the indices of (4) ($R_B$ = the mask B of (15) $= R_A(1)$, $D$ of (2)), levels 0..2'
    published: true
    kind: proof_step
    relation: DB(3*n+1) == Dg(n-1)/9 + 4*Dg(n)/9 + 4*Dg(n+1)/9
    var: n
    readings: [D(D2)]
    psi0: [1/2]
    count: 3
    corrected: false
    explain: 'With $g^{i+1}$ indexed as in (4) (and $R_B$ tied to (4) by (15)), the printed rule $3n+1$ holds at the index one lower, $3n$.'
  - id: alshammari2025:eq17:rule_3n1_labels18
    location: 'eq. (17), rule $3n+1$'
    quote: (DR_B g^i)_{3n+1} = \frac{1}{9}(Dg^i)_{n-1} + \frac{4}{9}(Dg^i)_n + \frac{4}{9}(Dg^i)_{n+1}
    quantity: '(17) rule $3n+1$ with the level-$(i+1)$ data indexed one place later than (4) (the labelling of (17)-(18))'
    published: true
    kind: proof_step
    relation: DB(3*n+1) == Dg(n-1)/9 + 4*Dg(n)/9 + 4*Dg(n+1)/9
    var: n
    readings: [D(D2)|(18)]
    psi0: [1/2]
    count: 3
  - id: alshammari2025:eq18:rule_3n1
    location: 'eq. (18), rule $3n+1$'
    quote: (Dg^{i+1})_{3n+1} = \frac{1}{9}(Dg^i)_{n-1} + \frac{4}{9}(Dg^i)_n + \frac{4}{9}(Dg^i)_{n+1} \\ \qquad \qquad \qquad - 3^{-2i} \frac{(1-\psi_0)}{81} [21(D^3g^i)_n]
    quantity: '(18) rule $3n+1$ with the indices of (4), every reading of $D^3$ ($D(D^2)$, $D^2(D)$, forward, centred), levels 0..2'
    published: true
    kind: proof_step
    relation: DG(3*n+1) == Dg(n-1)/9 + 4*Dg(n)/9 + 4*Dg(n+1)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(n)
    var: n
    readings: [D(D2), D2(D), forward, centred]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'With the indices of (4) no reading of $D^3$ gives the printed rule $3n+1$; it holds at index $3n$ with $D^3 = D(D^2)$.'
  - id: alshammari2025:eq18:rule_3n1_labels18
    location: 'eq. (18), rule $3n+1$'
    quote: (Dg^{i+1})_{3n+1} = \frac{1}{9}(Dg^i)_{n-1} + \frac{4}{9}(Dg^i)_n + \frac{4}{9}(Dg^i)_{n+1} \\ \qquad \qquad \qquad - 3^{-2i} \frac{(1-\psi_0)}{81} [21(D^3g^i)_n]
    quantity: '(18) rule $3n+1$ in the labelling of (17)-(18) with $D^3 = D(D^2) = D^2(D)$'
    published: true
    kind: proof_step
    relation: DG(3*n+1) == Dg(n-1)/9 + 4*Dg(n)/9 + 4*Dg(n+1)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(n)
    var: n
    readings: [D(D2)|(18), D2(D)|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
  - id: alshammari2025:eq17:rule_3n2
    location: 'eq. (17), rule $3n+2$'
    quote: (DR_B g^i)_{3n+2} = \frac{4}{9}(Dg^i)_n + \frac{4}{9}(Dg^i)_{n+1} + \frac{1}{9}(Dg^i)_{n+2}
    quantity: '(17) rule $3n+2$ with the indices of (4) ($R_B$ = the mask B of (15) $= R_A(1)$, $D$ of (2)), levels 0..2'
    published: true
    kind: proof_step
    relation: DB(3*n+2) == 4*Dg(n)/9 + 4*Dg(n+1)/9 + Dg(n+2)/9
    var: n
    readings: [D(D2)]
    psi0: [1/2]
    count: 3
    corrected: false
    explain: 'With $g^{i+1}$ indexed as in (4) (and $R_B$ tied to (4) by (15)), the printed rule $3n+2$ holds at the index one lower, $3n+1$.'
  - id: alshammari2025:eq17:rule_3n2_labels18
    location: 'eq. (17), rule $3n+2$'
    quote: (DR_B g^i)_{3n+2} = \frac{4}{9}(Dg^i)_n + \frac{4}{9}(Dg^i)_{n+1} + \frac{1}{9}(Dg^i)_{n+2}
    quantity: '(17) rule $3n+2$ with the level-$(i+1)$ data indexed one place later than (4) (the labelling of (17)-(18))'
    published: true
    kind: proof_step
    relation: DB(3*n+2) == 4*Dg(n)/9 + 4*Dg(n+1)/9 + Dg(n+2)/9
    var: n
    readings: [D(D2)|(18)]
    psi0: [1/2]
    count: 3
  - id: alshammari2025:eq18:rule_3n2
    location: 'eq. (18), rule $3n+2$'
    quote: (Dg^{i+1})_{3n+2} = \frac{4}{9}(Dg^i)_n + \frac{4}{9}(Dg^i)_{n+1} + \frac{1}{9}(Dg^i)_{n+2} \\ \qquad \qquad \qquad - 3^{-2i} \frac{(1-\psi_0)}{81} [21(D^3g^i)_{n+1}]
    quantity: '(18) rule $3n+2$ with the indices of (4), every reading of $D^3$ ($D(D^2)$, $D^2(D)$, forward, centred), levels 0..2'
    published: true
    kind: proof_step
    relation: DG(3*n+2) == 4*Dg(n)/9 + 4*Dg(n+1)/9 + Dg(n+2)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(n+1)
    var: n
    readings: [D(D2), D2(D), forward, centred]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'With the indices of (4) no reading of $D^3$ gives the printed rule $3n+2$; it holds at index $3n+1$ with $D^3 = D(D^2)$.'
  - id: alshammari2025:eq18:rule_3n2_labels18
    location: 'eq. (18), rule $3n+2$'
    quote: (Dg^{i+1})_{3n+2} = \frac{4}{9}(Dg^i)_n + \frac{4}{9}(Dg^i)_{n+1} + \frac{1}{9}(Dg^i)_{n+2} \\ \qquad \qquad \qquad - 3^{-2i} \frac{(1-\psi_0)}{81} [21(D^3g^i)_{n+1}]
    quantity: '(18) rule $3n+2$ in the labelling of (17)-(18) with $D^3 = D(D^2) = D^2(D)$'
    published: true
    kind: proof_step
    relation: DG(3*n+2) == 4*Dg(n)/9 + 4*Dg(n+1)/9 + Dg(n+2)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(n+1)
    var: n
    readings: [D(D2)|(18), D2(D)|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
  - id: alshammari2025:lemma2:proof_3j_identity
    location: 'Lemma 2 proof, case $n = 3j$, first line'
    quote: (D^3g^{i+1})_{3j} = 7 \cdot 3^{2(i+1)} ((Dg^{i+1})_{3j-1} - 2(Dg^{i+1})_{3j} + (Dg^{i+1})_{3j+1})
    quantity: 'the first displayed line of the case $3j$, every reading of $D^3$ and both labellings'
    published: true
    kind: proof_step
    relation: D3G(3*j) == 7*3**(2*(i+1))*(DG(3*j-1)-2*DG(3*j)+DG(3*j+1))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'Under $D^3 = D^2(D)$ the right side is $7 (D^3 g^{i+1})_{3j}$: the factor 7 is spurious; no reading gives it.'
  - id: alshammari2025:lemma2:proof_3j_expansion
    location: 'Lemma 2 proof, case $n = 3j$, second line'
    quote: = 7(D^3 g^i)_j - \frac{1 - \psi_0}{9} \cdot 7(21(D^3 g^i)_j - 42(D^3 g^i)_j + 21(D^3 g^i)_j).
    quantity: '$(D^3 g^{i+1})_{3j} = 7 (D^3 g^i)_j - \frac{1-\psi_0}{9} 7 (21 - 42 + 21)(D^3 g^i)_j$, every reading and labelling'
    published: true
    kind: proof_step
    relation: D3G(3*j) == 7*D3g(j) - (1-psi)/9*7*(21*D3g(j)-42*D3g(j)+21*D3g(j))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'The bracket vanishes; the true relation (labelling of (18), $D^3 = D(D^2)$) is $(D^3 g^{i+1})_{3j} = (D^3 g^i)_j$ (the middle tap 1 of $m^{[3]}$).'
  - id: alshammari2025:lemma2:proof_3j1_expansion
    location: 'Lemma 2 proof, case $n = 3j + 1$, first line'
    quote: (D^3 g^{i+1})_{3j+1} = (D^3 g^i)_j - \frac{1 - \psi_0}{9} \cdot 7(21(D^3 g^i)_j - 42(D^3 g^i)_j + 21(D^3 g^i)_j)
    quantity: '$(D^3 g^{i+1})_{3j+1} = (D^3 g^i)_j$ (the bracket vanishes), every reading and labelling'
    published: true
    kind: proof_step
    relation: D3G(3*j+1) == D3g(j) - (1-psi)/9*7*(21*D3g(j)-42*D3g(j)+21*D3g(j))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    note: 'holds only under readings in which (18) fails (forward with (4)''s indices, centred in (18)''s labelling); as derived from (18) it fails (row `lemma2:proof_3j1_expansion_from18`, erratum `lemma2-d3-refinement`)'
  - id: alshammari2025:lemma2:proof_3j1_bound
    location: 'Lemma 2 proof, case $n = 3j + 1$, bound'
    quote: '|(D^3 g^{i+1})_{3j+1}| \leq 7|(D^3 g^i)_j|.'
    quantity: '$|(D^3 g^{i+1})_{3j+1}| \le 7 |(D^3 g^i)_j|$, every reading and labelling'
    published: true
    kind: proof_step
    relation: abs(D3G(3*j+1)) <= 7*abs(D3g(j))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    note: 'holds only under readings in which (18) fails (forward with (4)''s indices, centred in (18)''s labelling); as derived from (18) it fails (row `lemma2:proof_3j1_bound_from18`, erratum `lemma2-d3-refinement`)'
  - id: alshammari2025:lemma2:proof_3j1_expansion_from18
    location: 'Lemma 2 proof, case $n = 3j + 1$, first line (derived from (18))'
    quote: From the discussion above and the identities in (18), it follows that … (D^3 g^{i+1})_{3j+1} = (D^3 g^i)_j - \frac{1 - \psi_0}{9} \cdot 7(21(D^3 g^i)_j - 42(D^3 g^i)_j + 21(D^3 g^i)_j)
    quantity: 'the line under every reading and labelling of $D^3$ in which the three rules of (18) it is derived from hold (assumed; a reading where (18) fails tests 0 samples)'
    published: true
    kind: proof_step
    relation: D3G(3*j+1) == D3g(j) - (1-psi)/9*7*(21*D3g(j)-42*D3g(j)+21*D3g(j))
    assume:
    - DG(3*j) == 2*Dg(j-1)/9 + 5*Dg(j)/9 + 2*Dg(j+1)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(j)
    - DG(3*j+1) == Dg(j-1)/9 + 4*Dg(j)/9 + 4*Dg(j+1)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(j)
    - DG(3*j+2) == 4*Dg(j)/9 + 4*Dg(j+1)/9 + Dg(j+2)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(j+1)
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'The line holds only under readings in which (18) fails (forward with (4)''s indices, centred in (18)''s labelling: `lemma2:proof_3j1_expansion`); where (18) holds ($D^3 = D(D^2) = D^2(D)$, (18)''s labelling) $(D^3 g^{i+1})_{3j+1} = (D^3 g^i)_j$ is false: the true relation is $(7-7\psi_0)/3\, (D^3 g^i)_j + (7\psi_0-4)/3\, (D^3 g^i)_{j+1}$.'
  - id: alshammari2025:lemma2:proof_3j1_bound_from18
    location: 'Lemma 2 proof, case $n = 3j + 1$, bound (derived from (18))'
    quote: From the discussion above and the identities in (18), it follows that … |(D^3 g^{i+1})_{3j+1}| \leq 7|(D^3 g^i)_j|.
    quantity: 'the bound under every reading and labelling of $D^3$ in which the three rules of (18) it is derived from hold (assumed; a reading where (18) fails tests 0 samples)'
    published: true
    kind: proof_step
    relation: abs(D3G(3*j+1)) <= 7*abs(D3g(j))
    assume:
    - DG(3*j) == 2*Dg(j-1)/9 + 5*Dg(j)/9 + 2*Dg(j+1)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(j)
    - DG(3*j+1) == Dg(j-1)/9 + 4*Dg(j)/9 + 4*Dg(j+1)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(j)
    - DG(3*j+2) == 4*Dg(j)/9 + 4*Dg(j+1)/9 + Dg(j+2)/9 - 3**(-2*i)*(1-psi)/81*21*D3g(j+1)
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'Where (18) holds, $(D^3 g^{i+1})_{3j+1}$ involves $(D^3 g^i)_{j+1}$, which $7 |(D^3 g^i)_j|$ does not bound; the bound holds only under readings in which (18) fails (`lemma2:proof_3j1_bound`).'
  - id: alshammari2025:eq21:inequality_3j
    location: Lemma 2 proof, (21)
    quote: where $c > 0$ … (Dg^{i+1})_{3j} - 3^{-2(i+1)} \frac{1 - \psi_0}{c} |(D^3 g^{i+1})_{3j}| &\geq \frac{2}{9} ((Dg^i)_{j-1} - 3^{-2i} \frac{1 - \psi_0}{c} |(D^3 g^i)_{j-1}|) \\ &+ \frac{5}{9} ((Dg^i)_j - 3^{-2i} \frac{1 - \psi_0}{c} |(D^3 g^i)_j|)
    quantity: '(21) for all data and every $c > 0$ of Definition 4 ($c$ in 1/10, 1, 10, 1000), every reading and labelling'
    published: true
    kind: proof_step
    relation: DG(3*j) - 3**(-2*(i+1))*(1-psi)/c*abs(D3G(3*j)) >= 2/9*(Dg(j-1)-3**(-2*i)*(1-psi)/c*abs(D3g(j-1))) + 5/9*(Dg(j+0)-3**(-2*i)*(1-psi)/c*abs(D3g(j+0))) + 2/9*(Dg(j+1)-3**(-2*i)*(1-psi)/c*abs(D3g(j+1)))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    c: [1/10, '1', '10', '1000']
    count: 3
    corrected: false
    explain: '(18) leaves the term $-3^{-2i} (1-\psi_0) 21/81 (D^3 g^i)_j$, which is not multiplied by $1/c$: for large $c$ it dominates and (21) fails.'
  - id: alshammari2025:lemma2:proof_3j1_inequality
    location: 'Lemma 2 proof, case $n = 3j + 1$, inequality'
    quote: where $c > 0$ … (Dg^{i+1})_{3j+1} - 3^{-2(i+1)} \frac{1 - \psi_0}{c} |(D^3 g^{i+1})_{3j+1}| \geq \frac{1}{9} ((Dg^i)_{j-1} - 3^{-2i} \frac{1 - \psi_0}{c} |(D^3 g^i)_{j-1}|)
    quantity: 'the $3j+1$ analogue of (21) for all data and $c$ in 1/10, 1, 10, 1000, every reading and labelling'
    published: true
    kind: proof_step
    relation: DG(3*j+1) - 3**(-2*(i+1))*(1-psi)/c*abs(D3G(3*j+1)) >= 1/9*(Dg(j-1)-3**(-2*i)*(1-psi)/c*abs(D3g(j-1))) + 4/9*(Dg(j+0)-3**(-2*i)*(1-psi)/c*abs(D3g(j+0))) + 4/9*(Dg(j+1)-3**(-2*i)*(1-psi)/c*abs(D3g(j+1)))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    c: [1/10, '1', '10', '1000']
    count: 3
    corrected: false
    explain: 'As for (21): the $D^3$ term of (18) is not multiplied by $1/c$.'
  - id: alshammari2025:lemma2:proof_3j2_bound
    location: 'Lemma 2 proof, case $n = 3j + 2$, bound'
    quote: '|(D^3 g^{i+1})_{3j+2}| \leq \frac{49}{3} |(D^3 g^i)_j| + \frac{-28}{3} |(D^3 g^i)_{j+1}|.'
    quantity: '$|(D^3 g^{i+1})_{3j+2}| \le 49/3 |(D^3 g^i)_j| - 28/3 |(D^3 g^i)_{j+1}|$, every reading and labelling'
    published: true
    kind: proof_step
    relation: abs(D3G(3*j+2)) <= 49*abs(D3g(j))/3 - 28*abs(D3g(j+1))/3
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'The right side is negative whenever $28|D^3 g_{j+1}| > 49|D^3 g_j|$; the true relation (labelling of (18), $D^3 = D(D^2)$) is $(D^3 g^{i+1})_{3j+2} = (7\psi_0-4)/3\, (D^3 g^i)_j + (7-7\psi_0)/3\, (D^3 g^i)_{j+1}$.'
  - id: alshammari2025:lemma2:proof_last_line
    location: 'Lemma 2 proof, case $n = 3j + 2$, last line'
    quote: (Dg^{i+1})_{3j+2} - 3^{-2(i+1)} \frac{1-\psi_0}{c} |(D^3g^{i+1})_{3j+1}| \geq 0.
    quantity: 'the last line (as printed, index $3j+1$ in the $D^3$ term) under the induction hypothesis (20) at level $i$, $c$ the smallest constant for it, increasing data'
    published: true
    kind: proof_step
    relation: DG(3*j+2) - 3**(-2*(i+1))*(1-psi)/c*abs(D3G(3*j+1)) >= 0
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 2
    assume: [Dg(j) >= 3**(-2*i)*(1-psi)/c*abs(D3g(j))]
    c_min: 3**(-2*i)*(1-psi)*abs(D3g(j))/Dg(j)
    sample: increasing
  - id: alshammari2025:lemma2:induction_step
    location: 'Lemma 2, induction step (20) at $i$ $\Rightarrow$ (20) at $i+1$'
    quote: Definition 4 (*Condition-M*). Assume that ψ_0 be provided in (5) … where $c > 0$ … If g^{i_0} satisfies the *condition-M*, then for each $i \geq i_0$, … $$(Dg^{i+1})_n \geq 3^{-2(i+1)} \frac{1-\psi_0}{c} |(D^3g^{i+1})_n|.$$
    quantity: 'one step: (20) at level $i$ ($c$ the smallest constant) implies (20) at level $i+1$, $\psi_0$ of (5) ($\tau > 0$: 1/20, 2/7, ...), every reading and labelling'
    published: true
    kind: proof_step
    relation: DG(j) >= 3**(-2*(i+1))*(1-psi)/c*abs(D3G(j))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 3/20, 2/7, 5/7]
    count: 10
    assume: [Dg(j) >= 3**(-2*i)*(1-psi)/c*abs(D3g(j))]
    c_min: 3**(-2*i)*(1-psi)*abs(D3g(j))/Dg(j)
    sample: increasing
    corrected: false
    explain: 'For $\psi_0 = 1/20$ ($\tau = 1/20$ in (5)) increasing data satisfying (20) with their smallest $c$ lose (20) -- and monotonicity -- after one step; on (16) no counterexample (`lemma2:induction_step_range16`).'
  - id: alshammari2025:lemma2:induction_step_range16
    location: Lemma 2, induction step on the range (16)
    quote: $$(Dg^{i+1})_n \geq 3^{-2(i+1)} \frac{1-\psi_0}{c} |(D^3g^{i+1})_n|.$$
    quantity: 'the same step for $\psi_0$ in (16) (3/5, 5/7, 6/7), every reading and labelling (evidence: on (16) the step survives)'
    published: true
    kind: proof_step
    relation: DG(j) >= 3**(-2*(i+1))*(1-psi)/c*abs(D3G(j))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [3/5, 5/7, 6/7]
    count: 3
    assume: [Dg(j) >= 3**(-2*i)*(1-psi)/c*abs(D3g(j))]
    c_min: 3**(-2*i)*(1-psi)*abs(D3g(j))/Dg(j)
    sample: increasing
  - id: alshammari2025:lemma5:eq24_first
    location: Lemma 5, eq. (24), first relation
    quote: \nabla(D^3 g^{i+1})_{3n} = -\frac{161}{27} \nabla(D^3 g^i)_{n+1}
    quantity: '$\nabla(D^3 g^{i+1})_{3n} = -161/27 \nabla(D^3 g^i)_{n+1}$, every reading and labelling'
    published: true
    kind: proof_step
    relation: nD3G(3*n) == -161*nD3g(n+1)/27
    var: n
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'One step multiplies $\nabla D^3$ by a tap of $m^{[4]}/3$: $(7\psi_0-4)/3$, $(11-14\psi_0)/3$, $(7\psi_0-4)/3$ per residue; never $-161/27$ for $\psi_0$ in (16).'
  - id: alshammari2025:lemma5:proof_line1
    location: Lemma 5 proof, first line
    quote: 3^{-(i+1)} \nabla(D^3 g^{i+1})_{3n} &= \frac{7}{3} ((D^2 g^{i+1})_{3n-1} - 2(D^2 g^{i+1})_{3n} + (D^2 g^{i+1})_{3n+1})
    quantity: '$3^{-(i+1)} \nabla(D^3 g^{i+1})_{3n} = 7/3\, \Delta(D^2 g^{i+1})_{3n}$, every reading and labelling'
    published: true
    kind: proof_step
    relation: 3**(-(i+1))*nD3G(3*n) == 7*(D2G(3*n-1)-2*D2G(3*n)+D2G(3*n+1))/3
    var: n
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'With $D^3 = D(D^2)$ and the $\nabla$ of (1), $3^{-(i+1)} \nabla(D^3 g^{i+1})_n = \Delta(D^2 g^{i+1})_{n-1}$: no factor 7/3, and the index is shifted.'
  - id: alshammari2025:lemma5:proof_line2
    location: Lemma 5 proof, second line
    quote: '&= \frac{-7}{9} 3^{-i} \nabla(D^3 g^i)_{n+1} - 3^{-i} \frac{(1-\psi_0)}{81} (98 \nabla(D^3 g^i)_{n+1})'
    quantity: '$3^{-(i+1)} \nabla(D^3 g^{i+1})_{3n} = -7/9\, 3^{-i} \nabla(D^3 g^i)_{n+1} - 3^{-i} \frac{1-\psi_0}{81} 98 \nabla(D^3 g^i)_{n+1}$'
    published: true
    kind: proof_step
    relation: 3**(-(i+1))*nD3G(3*n) == -7*3**(-i)*nD3g(n+1)/9 - 3**(-i)*(1-psi)/81*98*nD3g(n+1)
    var: n
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [1/20, 2/7, 4/7, 5/7, 6/7]
    count: 3
    corrected: false
    explain: 'No reading gives it (see `lemma5:eq24_first` for the true factors).'
  - id: alshammari2025:lemma5:proof_arithmetic
    location: Lemma 5 proof, second to third line
    quote: '&= -\frac{161}{27} \nabla(D^3 g^i)_{n+1},'
    quantity: 'the arithmetic of the last step: $-7/9\, 3^{-i} - 3^{-i} (1-\psi_0) 98/81 = -161/27$ (independent of the data)'
    published: true
    kind: proof_step
    relation: -7*3**(-i)/9 - 3**(-i)*(1-psi)*98/81 == -161/27
    readings: [D(D2)]
    psi0: ['0', 3/5, 5/7, 6/7]
    count: 1
    corrected: false
    explain: 'At $\psi_0 = 0$, $i = 0$ the left side is $-161/81$, not $-161/27$; for $\psi_0 > 0$ and $i > 0$ it also depends on $\psi_0$ and $i$.'
  - id: alshammari2025:thm7:eq25_implies_eq26
    location: 'Theorem 7 proof, start of the induction ((25) $\Rightarrow$ (26) at $i_0$)'
    quote: (D^2 g^{i_0})_n \geq 3^{-2i_0} \frac{1-\psi_0}{c} |\nabla(D^3 g^{i_0})_{n+1}|, \quad \forall n \in \mathbb{Z}, \quad (25) … As assumed, the initial sequence g^{i_0} clearly meets (26).
    quantity: 'data meeting Condition-A (25) at level $i_0 = i$ ($c$ the smallest constant) meet (26) at $i_0$ (factor $3^{-i_0}$ instead of $3^{-2i_0}$), $i_0 = 0, 1, 2$'
    published: true
    kind: proof_step
    relation: D2g(j) >= (1-psi)/c*3**(-i)*abs(nD3g(j+1))
    readings: [D(D2)]
    psi0: [3/5, 5/7, 6/7]
    count: 3
    assume: [D2g(j) >= 3**(-2*i)*(1-psi)/c*abs(nD3g(j+1))]
    c_min: 3**(-2*i)*(1-psi)*abs(nD3g(j+1))/D2g(j)
    sample: convex
    corrected: false
    explain: '(25) carries $3^{-2i_0}$, (26) $3^{-i}$: for $i_0 \ge 1$ (25) is the weaker condition, so (26) does not follow at $i_0$ (equal only for $i_0 = 0$).'
  - id: alshammari2025:eq26:induction_step
    location: 'Theorem 7 proof, induction step (26) at $i$ $\Rightarrow$ (26) at $i+1$'
    quote: $$(D^2 g^i)_n \geq \frac{1-\psi_0}{c} 3^{-i} |\nabla(D^3 g^i)_{n+1}|, \quad \forall n \in \mathbb{Z}. \quad (26)$$
    quantity: 'one step: (26) at level $i$ ($c$ the smallest constant) implies (26) at level $i+1$, $\psi_0$ in (16), convex data, every reading and labelling'
    published: true
    kind: proof_step
    relation: D2G(j) >= (1-psi)/c*3**(-(i+1))*abs(nD3G(j+1))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [3/5, 5/7, 6/7]
    count: 2
    assume: [D2g(j) >= (1-psi)/c*3**(-i)*abs(nD3g(j+1))]
    c_min: (1-psi)*3**(-i)*abs(nD3g(j+1))/D2g(j)
    sample: convex
  - id: alshammari2025:thm7:proof_case_3n_minus_1_a
    location: 'Theorem 7 proof, case $3n-1$, first inequality'
    quote: (D^2 g^{i+1})_{3n-1} - \frac{1-\psi_0}{c} 3^{-(i+1)} |\nabla(D^3 g^{i+1})_{3n}| &\geq \frac{1}{3} (D^2 g^i)_{n-1} + \frac{2}{3} (D^2 g^i)_n \\ &\quad - 3^{-(i+1)} \frac{1-\psi_0}{c} \frac{161}{27} |\nabla(D^3 g^i)_{n+1}|.
    quantity: 'the first inequality of the case $3n-1$ for all data, $\psi_0$ in (16), $c$ in 1/10, 1, 10, 1000, every reading and labelling'
    published: true
    kind: proof_step
    relation: D2G(3*j-1) - (1-psi)/c*3**(-(i+1))*abs(nD3G(3*j)) >= D2g(j-1)/3 + 2*D2g(j)/3 - 3**(-(i+1))*(1-psi)/c*161/27*abs(nD3g(j+1))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [3/5, 5/7, 6/7]
    c: [1/10, '1', '10', '1000']
    count: 3
  - id: alshammari2025:thm7:proof_case_3n_minus_1_b
    location: 'Theorem 7 proof, case $3n-1$, second inequality'
    quote: (D^2 g^{i+1})_{3n-1} - \frac{1-\psi_0}{c} 3^{-(i+1)} |\nabla(D^3 g^{i+1})_{3n}| &\geq \frac{1}{3} ((D^2 g^i)_{n-1} - 3^{-i} \frac{1-\psi_0}{c} |\nabla(D^3 g^i)_n|) \\ &\quad + \frac{2}{3} ((D^2 g^i)_n - 3^{-i} \frac{1-\psi_0}{c} |\nabla(D^3 g^i)_{n+1}|).
    quantity: 'the second inequality of the case $3n-1$ for all data, $\psi_0$ in (16), $c$ in 1/10, 1, 10, 1000, every reading and labelling'
    published: true
    kind: proof_step
    relation: D2G(3*j-1) - (1-psi)/c*3**(-(i+1))*abs(nD3G(3*j)) >= 1/3*(D2g(j-1) - 3**(-i)*(1-psi)/c*abs(nD3g(j+0))) + 2/3*(D2g(j+0) - 3**(-i)*(1-psi)/c*abs(nD3g(j+1)))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [3/5, 5/7, 6/7]
    c: [1/10, '1', '10', '1000']
    count: 3
  - id: alshammari2025:thm7:proof_case_3n_a
    location: 'Theorem 7 proof, case $3n$, first inequality'
    quote: Let R_A be the refinement rule in (4) with ψ_0 in (16). … where $c > 0$ … (D^2 g^{i+1})_{3n} - \frac{1-\psi_0}{c} 3^{-(i+1)} |\nabla(D^3 g^{i+1})_{3n+1}| &\geq \frac{1}{3} (D^2 g^i)_{n-1} + \frac{1}{3} (D^2 g^i)_n + \frac{1}{3} (D^2 g^i)_{n+1} \\ &\quad - 3^{-i} \frac{1-\psi_0}{27} |21 \nabla(D^3 g^i)_n| \\ &\quad - 3^{-(i+1)} \frac{1-\psi_0}{c} |\nabla(D^3 g^i)_n - 2 \nabla(D^3 g^i)_{n+1}| \\ &\quad + \nabla(D^3 g^i)_{n+2}|.
    quantity: 'the first inequality of the case $3n$ (the bars read as $|\nabla D^3_n - 2 \nabla D^3_{n+1} + \nabla D^3_{n+2}|$) for all data, $\psi_0$ in (16), $c$ in 1/10 .. 1000'
    published: true
    kind: proof_step
    relation: D2G(3*j) - (1-psi)/c*3**(-(i+1))*abs(nD3G(3*j+1)) >= (D2g(j-1)+D2g(j)+D2g(j+1))/3 - 3**(-i)*(1-psi)/27*abs(21*nD3g(j)) - 3**(-(i+1))*(1-psi)/c*abs(nD3g(j)-2*nD3g(j+1)+nD3g(j+2))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [3/5, 5/7, 6/7]
    c: [1/10, '1', '10', '1000']
    count: 3
    corrected: false
    explain: 'The $\psi_0$-term of (23) is not multiplied by $1/c$: fails for some data and $c$ (computed column).'
  - id: alshammari2025:thm7:proof_case_3n_b
    location: 'Theorem 7 proof, case $3n$, second inequality'
    quote: Let R_A be the refinement rule in (4) with ψ_0 in (16). … where $c > 0$ … (D^2 g^{i+1})_{3n} - \frac{1-\psi_0}{c} |\nabla(D^3 g^{i+1})_{3n+1}| &\geq \frac{1}{3} ((D^2 g^i)_{n-1} - 3^{-i} \frac{1-\psi_0}{c} |\nabla(D^3 g^i)_n|) \\ &\quad + \frac{1}{3} ((D^2 g^i)_n - 3^{-i} \frac{1-\psi_0}{c} |\nabla(D^3 g^i)_{n+1}|)
    quantity: 'the second inequality of the case $3n$ as printed (no $3^{-(i+1)}$ on the left) for all data, $\psi_0$ in (16), $c$ in 1/10 .. 1000'
    published: true
    kind: proof_step
    relation: D2G(3*j) - (1-psi)/c*abs(nD3G(3*j+1)) >= 1/3*(D2g(j-1) - 3**(-i)*(1-psi)/c*abs(nD3g(j+0))) + 1/3*(D2g(j+0) - 3**(-i)*(1-psi)/c*abs(nD3g(j+1))) + 1/3*(D2g(j+1) - 3**(-i)*(1-psi)/c*abs(nD3g(j+2)))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [3/5, 5/7, 6/7]
    c: [1/10, '1', '10', '1000']
    count: 3
    corrected: false
    explain: 'Fails for some data and $c$ (computed column).'
  - id: alshammari2025:thm7:proof_case_3n_plus_1_a
    location: 'Theorem 7 proof, case $3n+1$, first inequality'
    quote: Let R_A be the refinement rule in (4) with ψ_0 in (16). … where $c > 0$ … (D^2 g^{i+1})_{3n+1} - \frac{1-\psi_0}{c} |\nabla(D^3 g^{i+1})_{3n+2}| &\geq \frac{2}{3} (D^2 g^i)_n + \frac{1}{3} (D^2 g^i)_{n+1} \\ &\quad - 3^{-(i+1)} \frac{1-\psi_0}{c} |\nabla(D^3 g^i)_{n+2} - \nabla(D^3 g^i)_{n+1}|.
    quantity: 'the first inequality of the case $3n+1$ for all data, $\psi_0$ in (16), $c$ in 1/10 .. 1000, every reading and labelling'
    published: true
    kind: proof_step
    relation: D2G(3*j+1) - (1-psi)/c*abs(nD3G(3*j+2)) >= 2*D2g(j)/3 + D2g(j+1)/3 - 3**(-(i+1))*(1-psi)/c*abs(nD3g(j+2)-nD3g(j+1))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [3/5, 5/7, 6/7]
    c: [1/10, '1', '10', '1000']
    count: 3
    corrected: false
    explain: 'Fails for some data and $c$ (computed column).'
  - id: alshammari2025:thm7:proof_case_3n_plus_1_b
    location: 'Theorem 7 proof, case $3n+1$, second inequality'
    quote: Let R_A be the refinement rule in (4) with ψ_0 in (16). … where $c > 0$ … (D^2 g^{i+1})_{3n+1} - \frac{1-\psi_0}{c} |\nabla(D^3 g^{i+1})_{3n+2}| \geq \frac{2}{3} ((D^2 g^i)_n - 3^{-i} \frac{1-\psi_0}{c} |\nabla(D^3 g^i)_{n+1}|) + \frac{1}{3} ((D^2 g^i)_{n+1} - 3^{-i} \frac{1-\psi_0}{c} |\nabla(D^3 g^i)_{n+2}|).
    quantity: 'the second inequality of the case $3n+1$ for all data, $\psi_0$ in (16), $c$ in 1/10 .. 1000, every reading and labelling'
    published: true
    kind: proof_step
    relation: D2G(3*j+1) - (1-psi)/c*abs(nD3G(3*j+2)) >= 2/3*(D2g(j+0) - 3**(-i)*(1-psi)/c*abs(nD3g(j+1))) + 1/3*(D2g(j+1) - 3**(-i)*(1-psi)/c*abs(nD3g(j+2)))
    readings: [D(D2), D2(D), forward, centred, D(D2)|(18), D2(D)|(18), forward|(18), centred|(18)]
    psi0: [3/5, 5/7, 6/7]
    c: [1/10, '1', '10', '1000']
    count: 3
    corrected: false
    explain: 'Fails for some data and $c$ (computed column).'
  - id: alshammari2025:lemma3:index_level
    location: Lemma 3, eq. (22)
    quote: (D^2R_B g^{i+1})_{3n} = \frac{1}{3}(D^2g^i)_{n-1}
    quantity: 'the data $R_B$ acts on in (22) ($R_B g^i$ is the level-$(i+1)$ sequence; its right side is in $g^i$)'
    published: D^2R_B g^{i+1}
    kind: printed_label
    labels: [D^2R_B g^i]
    perturbed: D^2R_B g^i
    corrected: D^2R_B g^i
    explain: '$R_B$ applied to $g^{i+1}$ would be level $i+2$; the right sides are level-$i$ differences, so (22) is about $R_B g^i$.'
  - id: alshammari2025:lemma2:proof_last_line_index
    location: 'Lemma 2 proof, case $n = 3j + 2$, last line'
    quote: (Dg^{i+1})_{3j+2} - 3^{-2(i+1)} \frac{1-\psi_0}{c} |(D^3g^{i+1})_{3j+1}| \geq 0.
    quantity: 'the index of the $D^3$ term in the conclusion of the case $n = 3j+2$'
    published: 3j+1
    kind: printed_label
    labels: [3j+2]
    perturbed: 3j+2
    corrected: 3j+2
    explain: 'The case proves (20) at $n = 3j+2$, whose $D^3$ term is $(D^3 g^{i+1})_{3j+2}$.'
  - id: alshammari2025:thm7:proof_case_labels
    location: Theorem 7 proof, case labels
    quote: To begin with, we consider the case of $3i - 1$ . … Next consider the case $3i$ . … Next consider the case $3i + 1$ .
    quantity: 'the case labels of the proof (indices of $g^{i+1}$) against the indices the displayed lines use'
    published: 3i-1, 3i, 3i+1
    kind: printed_label
    labels: ['3n-1, 3n, 3n+1']
    perturbed: 3n-1, 3n, 3n+1
    corrected: 3n-1, 3n, 3n+1
    explain: '$i$ is the level; the cases are the indices $3n-1$, $3n$, $3n+1$ of $g^{i+1}$.'
  - id: alshammari2025:lemma2:induction_range
    location: Lemma 2 proof, induction hypothesis
    quote: then for each $i \geq i_0$, … Under the assumption that (20) is satisfied for $i > i_0$ , we proceed to prove that
    quantity: 'the range of levels of the induction hypothesis, against the range $i \ge i_0$ the base case $i_0$ and (20) (''for each $i \ge i_0$'') need'
    published: i > i_0
    kind: printed_label
    labels: [i \geq i_0]
    perturbed: i \geq i_0
    corrected: i \geq i_0
    explain: 'With the hypothesis only for $i > i_0$ the step from the base case $i_0$ to $i_0+1$ is not covered; $i \ge i_0$ is meant.'
  - id: alshammari2025:thm7:induction_range
    location: Theorem 7 proof, induction hypothesis
    quote: beginning with a verification for all $i \geq i_0$, … Hence, supposing the inequality (26) holds for the case $i > i_0$ , we will check it for the case $i + 1$
    quantity: 'the range of levels of the induction hypothesis, against the range $i \ge i_0$ the base case $i_0$ and (26) (''for all $i \ge i_0$'') need'
    published: i > i_0
    kind: printed_label
    labels: [i \geq i_0]
    perturbed: i \geq i_0
    corrected: i \geq i_0
    explain: 'With the hypothesis only for $i > i_0$ the step from the base case $i_0$ to $i_0+1$ is not covered; $i \ge i_0$ is meant.'
  - id: alshammari2025:fig6:psi0_caption_vs_text
    location: Example 6 text vs Figure 6 caption
    quote: 'with the choice of tension parameter as $\psi_0 = \frac{3}{7}, \frac{4}{7}, \frac{5}{7}, \frac{6}{7}$ … Figure 6. Convexity preservation: Limit functions for $\psi_0 = \frac{6}{7}, \frac{5}{7}, \frac{4}{7}, \frac{3}{7}, \frac{2}{7}$'
    quantity: 'the $\psi_0$ values of the Figure 6 caption (first, 5 values) and of the Example 6 text (second, 4 values, in the caption''s order)'
    published:
      first: [6/7, 5/7, 4/7, 3/7, 2/7]
      second: [6/7, 5/7, 4/7, 3/7]
    corrected:
      first: [6/7, 5/7, 4/7, 3/7]
      second: [6/7, 5/7, 4/7, 3/7]
    kind: printed_pair
    explain: 'The caption lists 2/7 as well (a fifth curve, outside (16), where the limit is not convex: `ex6:convex_psi_2o7`); the text names four values.'
  - id: alshammari2025:fig5:psi0_caption_vs_text
    location: Example 5 text vs Figure 5 caption
    quote: The tension parameter $\psi_0 = \frac{3}{7}, \frac{4}{7}, \frac{5}{7}, \frac{6}{7}$ … Limit functions for $\psi_0 = \frac{6}{7}$ (blue), $\psi_0 = \frac{5}{7}$ (red), $\psi_0 = \frac{4}{7}$ (green), $\psi_0 = \frac{3}{7}$ (gray)
    quantity: 'the $\psi_0$ values of the Figure 5 caption (first) and of the Example 5 text (second, in the caption''s order)'
    published:
      first: [6/7, 5/7, 4/7, 3/7]
      second: [6/7, 5/7, 4/7, 3/7]
    perturbed:
      first: [6/7, 5/7, 4/7, 3/7]
      second: [6/7, 5/7, 4/7, 2/7]
    kind: printed_pair
  # ---- Sect. 6, examples ----
  - id: alshammari2025:ex1:psi0_rule
    location: "Example 1 vs eq. (5)"
    quote: 'The parameter ψ_0 is set as $\psi_0 = 3^{-i_0}$ which correspond to $\tau = 1$ in (5)'
    quantity: '$\tau$ of (5) for $\psi_0 = 3^{-i_0}$, $i_0 = 1, \dots, 7$'
    published: "1"
    kind: eq5_tau
    i0: [1, 2, 3, 4, 5, 6, 7]
    corrected: "3^i0"
    perturbed: "3"
    explain: '(5) is $\psi_0 = \tau 3^{-2i_0}$, so $\psi_0 = 3^{-i_0}$ is $\tau = 3^{i_0}$, not 1; Table 2 is computed for both readings and only (5) with $\tau = 1$ gives the printed orders.'
  - id: alshammari2025:ex2:deviation_grows
    location: "Example 2"
    quote: 'when ψ_0 increases toward 1 it becomes R_B -algorithm the curves deviate more significantly from the control polygon'
    quantity: 'gap $1 - \xi(0)$ between a control point and the limit increases with $\psi_0 = 0, 1/7, \dots, 1$'
    published: true
    kind: vertex_deviation
    psi0: ["0", "1/7", "2/7", "3/7", "4/7", "5/7", "6/7", "1"]
  - id: alshammari2025:ex2:psi0_zero_rd
    location: "Example 2"
    quote: 'when ψ_0 is set to 0, it corresponds the R_D -algorithm'
    quantity: '$R_A(0)$ is $R_D$'
    published: true
    kind: masks_equal
    a: ra_0
    b: rd_4pt
  - id: alshammari2025:ex3:no_oscillation_psi_5o7
    location: "Example 3"
    quote: 'The results show that R_A -algorithm effectively handles discontinuities without introducing unwanted oscillations'
    quantity: '$R_A(5/7)$ keeps the nine increasing samples of the step function increasing (4 steps, exact)'
    published: true
    kind: shape_kept
    mask: ra_5o7
    data: [0, "1/4", "1/2", "3/4", 2, "9/4", "5/2", "11/4", 3]
    order: 1
    steps: 4
  - id: alshammari2025:ex3:no_oscillation_psi_6o7
    location: "Example 3 / Figure 3"
    quote: 'The results show that R_A -algorithm effectively handles discontinuities without introducing unwanted oscillations'
    quantity: '$R_A(6/7)$ keeps the step-function samples increasing (4 steps, exact)'
    published: true
    kind: shape_kept
    mask: ra_6o7
    data: [0, "1/4", "1/2", "3/4", 2, "9/4", "5/2", "11/4", 3]
    order: 1
    steps: 4
  - id: alshammari2025:fig3:psi0_text_vs_caption
    location: "Example 3 text vs Figure 3 caption"
    quote: 'the algorithm is applied using fixed parameter value $\psi_0 = \frac{5}{7}$ [...] Figure 3. Discontinuous function with R_A -algorithm at $\psi_0 = 6/7$'
    quantity: '$\psi_0$ of Example 3 (first) and of the caption of Figure 3 (second)'
    published: {first: "5/7", second: "6/7"}
    corrected: {first: "5/7", second: "5/7"}
    perturbed: {first: "5/7", second: "5/7"}
    kind: printed_pair
    data: [0, "1/4", "1/2", "3/4", 2, "9/4", "5/2", "11/4", 3]
    explain: 'Example 3 says $\psi_0 = 5/7$, the caption of Figure 3 says 6/7; `fig3` draws both.'
    evidence: alshammari2025/fig3.json
  - id: alshammari2025:fig4:label_psi_m1o5
    location: 'Figure 4 caption, panel (a) $C^0$ continuity'
    quote: 'Comparison of curves for different smoothness levels C^0 , C^1 , C^2 , C^3 corresponding to $\psi_0 = -\frac{1}{5}, 0, 1, \frac{5}{7}$'
    quantity: 'smoothness level of $R_A$ at the $\psi_0$ of panel (a) $C^0$ continuity: exactly $C^0$'
    published: 0
    kind: smoothness_grid
    mode: exact
    masks: [ra_m1o5]
    evidence: alshammari2025/fig4.json
    corrected: 1
    explain: '$R_A(-1/5)$ is certified $C^1$ (exact contractivity test with $L \le$ `max_L`) and not $C^2$: the panel labelled $C^0$ shows a $C^1$ curve.'
    note: 'the figure labels it $C^0$; exactly $C^1$ is computed'
  - id: alshammari2025:fig4:label_psi_0
    location: 'Figure 4 caption, panel (b) $C^1$ continuity'
    quote: 'Comparison of curves for different smoothness levels C^0 , C^1 , C^2 , C^3 corresponding to $\psi_0 = -\frac{1}{5}, 0, 1, \frac{5}{7}$'
    quantity: 'smoothness level of $R_A$ at the $\psi_0$ of panel (b) $C^1$ continuity: exactly $C^1$'
    published: 1
    kind: smoothness_grid
    mode: exact
    masks: [ra_0]
    evidence: alshammari2025/fig4.json

  - id: alshammari2025:fig4:label_psi_1
    location: 'Figure 4 caption, panel (c) $C^2$ continuity'
    quote: 'Comparison of curves for different smoothness levels C^0 , C^1 , C^2 , C^3 corresponding to $\psi_0 = -\frac{1}{5}, 0, 1, \frac{5}{7}$'
    quantity: 'smoothness level of $R_A$ at the $\psi_0$ of panel (c) $C^2$ continuity: exactly $C^2$'
    published: 2
    kind: smoothness_grid
    mode: exact
    masks: [ra_1]
    evidence: alshammari2025/fig4.json

  - id: alshammari2025:fig4:label_psi_5o7
    location: 'Figure 4 caption, panel (d) $C^3$ continuity'
    quote: 'Comparison of curves for different smoothness levels C^0 , C^1 , C^2 , C^3 corresponding to $\psi_0 = -\frac{1}{5}, 0, 1, \frac{5}{7}$'
    quantity: 'smoothness level of $R_A$ at the $\psi_0$ of panel (d) $C^3$ continuity: exactly $C^3$'
    published: 3
    kind: smoothness_grid
    mode: exact
    masks: [ra_5o7]
    evidence: alshammari2025/fig4.json

  - id: alshammari2025:ex5:difference_1
    location: "Example 5, printed differences, entry 1"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 1 of order 1 of the printed data, to the printed digits"
    published: "0.0113"
    kind: printed_difference
    order: 1
    index: 0
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_2
    location: "Example 5, printed differences, entry 2"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 2 of order 1 of the printed data, to the printed digits"
    published: "0.030"
    kind: printed_difference
    order: 1
    index: 1
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_3
    location: "Example 5, printed differences, entry 3"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 3 of order 1 of the printed data, to the printed digits"
    published: "0.072"
    kind: printed_difference
    order: 1
    index: 2
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_4
    location: "Example 5, printed differences, entry 4"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 4 of order 1 of the printed data, to the printed digits"
    published: "0.15"
    kind: printed_difference
    order: 1
    index: 3
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_5
    location: "Example 5, printed differences, entry 5"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 5 of order 1 of the printed data, to the printed digits"
    published: "0.23"
    kind: printed_difference
    order: 1
    index: 4
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_6
    location: "Example 5, printed differences, entry 6"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 6 of order 1 of the printed data, to the printed digits"
    published: "0.21"
    kind: printed_difference
    order: 1
    index: 5
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_7
    location: "Example 5, printed differences, entry 7"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 7 of order 1 of the printed data, to the printed digits"
    published: "0.20"
    kind: printed_difference
    order: 1
    index: 6
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_8
    location: "Example 5, printed differences, entry 8"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 8 of order 1 of the printed data, to the printed digits"
    published: "0.09"
    kind: printed_difference
    order: 1
    index: 7
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_9
    location: "Example 5, printed differences, entry 9"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 9 of order 1 of the printed data, to the printed digits"
    published: "0"
    kind: printed_difference
    order: 1
    index: 8
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_10
    location: "Example 5, printed differences, entry 10"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 10 of order 1 of the printed data, to the printed digits"
    published: "0"
    kind: printed_difference
    order: 1
    index: 9
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex5:difference_11
    location: "Example 5, printed differences, entry 11"
    quote: 'The first order differences of the data are, $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$'
    quantity: "difference 11 of order 1 of the printed data, to the printed digits"
    published: "0"
    kind: printed_difference
    order: 1
    index: 10
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    evidence: alshammari2025/table_examples.csv
    corrected: null
    explain: "11 data have 10 differences of order 1; the printed list has 11 entries (entry 11 has no counterpart)."
  - id: alshammari2025:ex6:difference_1
    location: "Example 6, printed differences, entry 1"
    quote: 'The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44, 5.33, 29.34\}$'
    quantity: "difference 1 of order 2 of the printed data, to the printed digits"
    published: "29.34"
    kind: printed_difference
    order: 2
    index: 0
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    evidence: alshammari2025/table_examples.csv
    corrected: "38.34"
    explain: "The second difference 1 of the printed data is 38.34, printed 29.34."
  - id: alshammari2025:ex6:difference_2
    location: "Example 6, printed differences, entry 2"
    quote: 'The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44, 5.33, 29.34\}$'
    quantity: "difference 2 of order 2 of the printed data, to the printed digits"
    published: "5.33"
    kind: printed_difference
    order: 2
    index: 1
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    evidence: alshammari2025/table_examples.csv
  - id: alshammari2025:ex6:difference_3
    location: "Example 6, printed differences, entry 3"
    quote: 'The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44, 5.33, 29.34\}$'
    quantity: "difference 3 of order 2 of the printed data, to the printed digits"
    published: "1.44"
    kind: printed_difference
    order: 2
    index: 2
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    evidence: alshammari2025/table_examples.csv
    corrected: "1.16"
    explain: "The second difference 3 of the printed data is 1.16, printed 1.44."
  - id: alshammari2025:ex6:difference_4
    location: "Example 6, printed differences, entry 4"
    quote: 'The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44, 5.33, 29.34\}$'
    quantity: "difference 4 of order 2 of the printed data, to the printed digits"
    published: "0.72"
    kind: printed_difference
    order: 2
    index: 3
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    evidence: alshammari2025/table_examples.csv
    corrected: "0.56"
    explain: "The second difference 4 of the printed data is 0.56, printed 0.72."
  - id: alshammari2025:ex6:difference_5
    location: "Example 6, printed differences, entry 5"
    quote: 'The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44, 5.33, 29.34\}$'
    quantity: "difference 5 of order 2 of the printed data, to the printed digits"
    published: "0"
    kind: printed_difference
    order: 2
    index: 4
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    evidence: alshammari2025/table_examples.csv
    corrected: "1"
    explain: "The second difference 5 of the printed data is 1.16, printed 0."
  - id: alshammari2025:ex6:difference_6
    location: "Example 6, printed differences, entry 6"
    quote: 'The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44, 5.33, 29.34\}$'
    quantity: "difference 6 of order 2 of the printed data, to the printed digits"
    published: "0.72"
    kind: printed_difference
    order: 2
    index: 5
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    evidence: alshammari2025/table_examples.csv
    corrected: "5.33"
    explain: "The second difference 6 of the printed data is 5.33, printed 0.72."
  - id: alshammari2025:ex6:difference_7
    location: "Example 6, printed differences, entry 7"
    quote: 'The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44, 5.33, 29.34\}$'
    quantity: "difference 7 of order 2 of the printed data, to the printed digits"
    published: "1.44"
    kind: printed_difference
    order: 2
    index: 6
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    evidence: alshammari2025/table_examples.csv
    corrected: "38.34"
    explain: "The second difference 7 of the printed data is 38.34, printed 1.44."
  - id: alshammari2025:ex6:difference_8
    location: "Example 6, printed differences, entry 8"
    quote: 'The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44, 5.33, 29.34\}$'
    quantity: "difference 8 of order 2 of the printed data, to the printed digits"
    published: "5.33"
    kind: printed_difference
    order: 2
    index: 7
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    evidence: alshammari2025/table_examples.csv
    corrected: null
    explain: "9 data have 7 differences of order 2; the printed list has 9 entries (entry 8 has no counterpart)."
  - id: alshammari2025:ex6:difference_9
    location: "Example 6, printed differences, entry 9"
    quote: 'The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44, 5.33, 29.34\}$'
    quantity: "difference 9 of order 2 of the printed data, to the printed digits"
    published: "29.34"
    kind: printed_difference
    order: 2
    index: 8
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    evidence: alshammari2025/table_examples.csv
    corrected: null
    explain: "9 data have 7 differences of order 2; the printed list has 9 entries (entry 9 has no counterpart)."
  - id: alshammari2025:ex5:strictly_monotone
    location: "Example 5"
    quote: 'Based on the monotone data set given in Table 3, the initial data is strictly monotone'
    quantity: "the data of Table 3 are strictly increasing"
    published: true
    kind: data_property
    property: strictly_increasing
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    corrected: false
    explain: "The last three values are 1.0: the data are monotone (nondecreasing) but not strictly."
  - id: alshammari2025:ex5:differences_nonnegative
    location: "Example 5"
    quote: 'all of which are non-negative. This confirms that the data set satisfies the monotonicity condition'
    quantity: "the first differences of the data are nonnegative"
    published: true
    kind: data_property
    property: nondecreasing
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
  - id: alshammari2025:ex5:text_equals_table3
    location: "Example 5 text vs Table 3"
    quote: '$g_n^{i_0} = \{0.0067, 0.018, 0.048, 0.12, 0.27, 0.50, 0.71, 0.91, 1.0, 1.0, 1.0\}$ [...] | y | 0.0067 | 0.018 | 0.048 | 0.12 | 0.27 | 0.50 | 0.71 | 0.91 | 1.0 | 1.0 | 1.0 |'
    quantity: "the data printed in Example 5 (first) and in Table 3 (second)"
    published:
      first: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
      second: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    perturbed:
      first: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
      second: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.73", "0.91", "1.0", "1.0", "1.0"]
    kind: printed_pair
  - id: alshammari2025:ex5:condition_m
    location: "Example 5"
    quote: '$$(Dg^{i_0})_n \geq 3^{-2i_0} \frac{(1-\psi_0)}{c} |(D^3g^{i_0})_n|, \quad \forall n \in \mathbb{Z}, \quad (19)$$ … where $c > 0$ … and therefore fulfills Condition M for the refinement process'
    quantity: 'Table 3 data fulfil Condition-M (19) for some $c > 0$ ($\psi_0 = 5/7$; any $\psi_0 < 1$ of Example 5 gives the same), $D^3 = D(D^2)$ as in (18)'
    published: true
    kind: condition_m
    psi0: "5/7"
    y: ["0.0067", "0.018", "0.048", "0.12", "0.27", "0.50", "0.71", "0.91", "1.0", "1.0", "1.0"]
    corrected: false
    explain: 'Condition-M needs $Dg_n \ge (1-\psi_0)/c\, |D^3 g_n|$; at the flat end $Dg_n = 0$ while $D^3 g_n \ne 0$, so no $c > 0$ works.'
  - id: alshammari2025:ex5:table4
    location: "Table 4"
    quote: 'Table 4. First derivative of given monotonic function'
    quantity: 'Table 4 samples, to its printed digits, the first derivative $e^{-x}/(1+e^{-x})^2$ of the logistic function (the monotone function the paper leaves unnamed)'
    published: true
    kind: samples_function
    candidate: logistic_derivative
    x: [-5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5]
    y: ["0.007", "0.018", "0.045", "0.105", "0.197", "0.250", "0.197", "0.105", "0.045", "0.018", "0.007"]
    note: 'all 11 printed values agree; Table 3 is not the logistic function to its digits (finding `data:table3_not_logistic`), so the two tables are not samples of one named function -- the paper names none'
  - id: alshammari2025:ex5:monotone_psi_3o7
    location: "Example 5 / Figure 5"
    quote: 'these results confirm the monotone preservation of our R_A -algorithm'
    quantity: 'the exact limit of the Table 3 data is nondecreasing with a nonnegative first derivative, $\psi_0 = 3/7$'
    published: true
    kind: result_value
    result: alshammari2025_fig5
    compare: equal
    path: [verdicts, "psi0 = 3/7", kept]
  - id: alshammari2025:ex5:monotone_psi_4o7
    location: "Example 5 / Figure 5"
    quote: 'these results confirm the monotone preservation of our R_A -algorithm'
    quantity: 'the exact limit of the Table 3 data is nondecreasing with a nonnegative first derivative, $\psi_0 = 4/7$'
    published: true
    kind: result_value
    result: alshammari2025_fig5
    compare: equal
    path: [verdicts, "psi0 = 4/7", kept]
  - id: alshammari2025:ex5:monotone_psi_5o7
    location: "Example 5 / Figure 5"
    quote: 'these results confirm the monotone preservation of our R_A -algorithm'
    quantity: 'the exact limit of the Table 3 data is nondecreasing with a nonnegative first derivative, $\psi_0 = 5/7$'
    published: true
    kind: result_value
    result: alshammari2025_fig5
    compare: equal
    path: [verdicts, "psi0 = 5/7", kept]
  - id: alshammari2025:ex5:monotone_psi_6o7
    location: "Example 5 / Figure 5"
    quote: 'these results confirm the monotone preservation of our R_A -algorithm'
    quantity: 'the exact limit of the Table 3 data is nondecreasing with a nonnegative first derivative, $\psi_0 = 6/7$'
    published: true
    kind: result_value
    result: alshammari2025_fig5
    compare: equal
    path: [verdicts, "psi0 = 6/7", kept]
  - id: alshammari2025:ex6:strictly_convex
    location: "Example 6"
    quote: 'is strictly convex'
    quantity: "the data of Table 5 have positive second differences"
    published: true
    kind: data_property
    property: strictly_convex
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
  - id: alshammari2025:ex6:symmetric
    location: "Example 6"
    quote: 'The sequence is symmetric and strictly positive except at the central point where it reaches its minimum.'
    quantity: "the data of Table 5 are symmetric"
    published: true
    kind: data_property
    property: symmetric
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
  - id: alshammari2025:ex6:text_equals_table5
    location: "Example 6 text vs Table 5"
    quote: 'The data $g_n^{i_0} = \{54.60, 9.49, 2.72, 1.28, 1, 1.28, 2.72, 9.49, 54.60\}$ [...] | y | 54.60 | 9.49 | 2.72 | 1.28 | 1 | 1.28 | 2.72 | 9.49 | 54.60 |'
    quantity: "the data printed in Example 6 (first) and in Table 5 (second)"
    published:
      first: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
      second: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
    perturbed:
      first: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
      second: ["54.60", "9.49", "2.72", "1.28", "0", "1.28", "2.72", "9.49", "54.60"]
    kind: printed_pair
  - id: alshammari2025:ex6:condition_a
    location: "Example 6"
    quote: 'and therefore fulfills Condition-A for the refinement process'
    quantity: 'Table 5 data fulfil Condition-A ($\psi_0 = 5/7$)'
    published: true
    kind: condition_a
    psi0: "5/7"
    h: "1/2"
    y: ["54.60", "9.49", "2.72", "1.28", "1", "1.28", "2.72", "9.49", "54.60"]
  - id: alshammari2025:ex6:convex_psi_2o7
    location: "Example 6 / Figure 6"
    quote: 'Figure 6. Convexity preservation: Limit functions for $\psi_0 = \frac{6}{7}, \frac{5}{7}, \frac{4}{7}, \frac{3}{7}, \frac{2}{7}$ (a) and their 2nd derivative (b)'
    quantity: 'the exact limit of the Table 5 data has a nonnegative second derivative, $\psi_0 = 2/7$'
    published: true
    kind: result_value
    result: alshammari2025_fig6
    compare: equal
    path: [verdicts, "psi0 = 2/7", kept]
    corrected: false
    explain: 'For $\psi_0 = 2/7$ the exact second derivative of the limit of the Table 5 data is negative somewhere, so that limit is not convex (2/7 lies outside the recommended range (16)).'
  - id: alshammari2025:ex6:convex_psi_3o7
    location: "Example 6 / Figure 6"
    quote: 'with the choice of tension parameter as $\psi_0 = \frac{3}{7}, \frac{4}{7}, \frac{5}{7}, \frac{6}{7}$, then This result shows that the proposed refinement algorithm R_A maintain the convexity of initial data.'
    quantity: 'the exact limit of the Table 5 data has a nonnegative second derivative, $\psi_0 = 3/7$'
    published: true
    kind: result_value
    result: alshammari2025_fig6
    compare: equal
    path: [verdicts, "psi0 = 3/7", kept]
    corrected: false
    explain: 'For $\psi_0 = 3/7$, one of the four values the text names, the exact second derivative of the limit of the Table 5 data is negative somewhere (minimum -188/25), so the limit is not convex; 3/7 lies outside (16).'

  - id: alshammari2025:ex6:convex_psi_4o7
    location: "Example 6 / Figure 6"
    quote: 'with the choice of tension parameter as $\psi_0 = \frac{3}{7}, \frac{4}{7}, \frac{5}{7}, \frac{6}{7}$, then This result shows that the proposed refinement algorithm R_A maintain the convexity of initial data.'
    quantity: 'the exact limit of the Table 5 data has a nonnegative second derivative, $\psi_0 = 4/7$'
    published: true
    kind: result_value
    result: alshammari2025_fig6
    compare: equal
    path: [verdicts, "psi0 = 4/7", kept]

  - id: alshammari2025:ex6:convex_psi_5o7
    location: "Example 6 / Figure 6"
    quote: 'with the choice of tension parameter as $\psi_0 = \frac{3}{7}, \frac{4}{7}, \frac{5}{7}, \frac{6}{7}$, then This result shows that the proposed refinement algorithm R_A maintain the convexity of initial data.'
    quantity: 'the exact limit of the Table 5 data has a nonnegative second derivative, $\psi_0 = 5/7$'
    published: true
    kind: result_value
    result: alshammari2025_fig6
    compare: equal
    path: [verdicts, "psi0 = 5/7", kept]

  - id: alshammari2025:ex6:convex_psi_6o7
    location: "Example 6 / Figure 6"
    quote: 'with the choice of tension parameter as $\psi_0 = \frac{3}{7}, \frac{4}{7}, \frac{5}{7}, \frac{6}{7}$, then This result shows that the proposed refinement algorithm R_A maintain the convexity of initial data.'
    quantity: 'the exact limit of the Table 5 data has a nonnegative second derivative, $\psi_0 = 6/7$'
    published: true
    kind: result_value
    result: alshammari2025_fig6
    compare: equal
    path: [verdicts, "psi0 = 6/7", kept]

  # ---- Table 2 (read from the table2 jobs; see subdiv.repro.table2) ----
  - id: alshammari2025:table2:orders_g1
    location: 'Table 2, order $g_1$'
    quote: 'sampling these functions over the interval $[0, \frac{1}{10}]$ with density 3^{-i_0} for $i = 0, 1, 2, \dots, 7$ . The parameter ψ_0 is set as $\psi_0 = 3^{-i_0}$ which correspond to $\tau = 1$ in (5) for each level of sampling … | 3^{-2} | 1.17×10^{-6} | 4.0 | 1.2×10^{-6} | 4.0 |'
    quantity: 'approximation order $\log_3(e_i/e_{i+1})$ for $g_1 = x^4$, $i_0 = 2, \dots, 7$, under the setup Example 1 states ($h = 3^{-i_0}$ on $[0, 1/10]$; $\psi_0 = 3^{-i_0}$, or $\tau = 1$ in (5))'
    published: ["4.0", "4.0", "4.0", "4.0", "4.0", "4.0"]
    kind: table2_stated
    measure: orders
    readings: [example1_absolute, eq5_absolute]
    function: g1
    corrected: ["3.4", "4.0", "4.0", "4.0", "4.0", "4.0"]
    explain: 'Example 1 contradicts itself ($\psi_0 = 3^{-i_0}$ is $\tau = 3^{i_0}$ in (5), not $\tau = 1$); under neither half, with the stated density $h = 3^{-i_0}$, are the orders 4.0 throughout: $\psi_0 = 3^{-i_0}$ gives order 3 (Theorem 5 erratum), $\tau = 1$ in (5) gives 4.0 only from $i_0 = 3$ on. Only the unstated grid $h = 3^{-i_0}/10$ with (5) reproduces the column (finding `table2:closest_reading_g1`).'
    evidence: alshammari2025/table2_fit.json
  - id: alshammari2025:table2:orders_g2
    location: 'Table 2, order $g_2$'
    quote: 'sampling these functions over the interval $[0, \frac{1}{10}]$ with density 3^{-i_0} for $i = 0, 1, 2, \dots, 7$ . The parameter ψ_0 is set as $\psi_0 = 3^{-i_0}$ which correspond to $\tau = 1$ in (5) for each level of sampling … | 3^{-2} | 1.17×10^{-6} | 4.0 | 1.2×10^{-6} | 4.0 |'
    quantity: 'approximation order $\log_3(e_i/e_{i+1})$ for $g_2 = x^4 \cos x$, $i_0 = 2, \dots, 7$, under the setup Example 1 states ($h = 3^{-i_0}$ on $[0, 1/10]$; $\psi_0 = 3^{-i_0}$, or $\tau = 1$ in (5))'
    published: ["4.0", "4.0", "4.0", "4.0", "4.0", "4.0"]
    kind: table2_stated
    measure: orders
    readings: [example1_absolute, eq5_absolute]
    function: g2
    corrected: ["3.0", "3.9", "4.0", "4.0", "4.0", "4.0"]
    explain: 'Example 1 contradicts itself ($\psi_0 = 3^{-i_0}$ is $\tau = 3^{i_0}$ in (5), not $\tau = 1$); under neither half, with the stated density $h = 3^{-i_0}$, are the orders 4.0 throughout: $\psi_0 = 3^{-i_0}$ gives order 3 (Theorem 5 erratum), $\tau = 1$ in (5) gives 4.0 only from $i_0 = 3$ on. Only the unstated grid $h = 3^{-i_0}/10$ with (5) reproduces the column (finding `table2:closest_reading_g2`).'
    evidence: alshammari2025/table2_fit.json
  - id: alshammari2025:table2:values_g1
    location: 'Table 2, max error $g_1$'
    quote: 'sampling these functions over the interval $[0, \frac{1}{10}]$ with density 3^{-i_0} for $i = 0, 1, 2, \dots, 7$ . The parameter ψ_0 is set as $\psi_0 = 3^{-i_0}$ which correspond to $\tau = 1$ in (5) for each level of sampling … | 3^{-1} | 9.5×10^{-5} | — | 9.4×10^{-5} | — |'
    quantity: 'maximum errors $\sup_{[0, 1/10]} |R_A^\infty g^0 - g|$ for $g_1$, $i_0 = 1, \dots, 7$, under the setup Example 1 states ($h = 3^{-i_0}$; $\psi_0 = 3^{-i_0}$, or $\tau = 1$ in (5))'
    published: ["9.5e-5", "1.17e-6", "1.4e-8", "1.79e-10", "2.21e-12", "2.72e-14", "3.36e-16"]
    corrected: ["3.4e-3", "8.14e-5", "1.1e-6", "1.31e-8", "1.61e-10", "1.99e-12", "2.46e-14"]
    explain: 'No reading of the setup (and no other computed reading) reproduces the printed errors; the printed column is almost exactly $C\, 81^{-i_0}$.'
    kind: table2_stated
    measure: values
    readings: [example1_absolute, eq5_absolute]
    function: g1
    evidence: alshammari2025/table2_fit.json
  - id: alshammari2025:table2:values_g2
    location: 'Table 2, max error $g_2$'
    quote: 'sampling these functions over the interval $[0, \frac{1}{10}]$ with density 3^{-i_0} for $i = 0, 1, 2, \dots, 7$ . The parameter ψ_0 is set as $\psi_0 = 3^{-i_0}$ which correspond to $\tau = 1$ in (5) for each level of sampling … | 3^{-1} | 9.5×10^{-5} | — | 9.4×10^{-5} | — |'
    quantity: 'maximum errors $\sup_{[0, 1/10]} |R_A^\infty g^0 - g|$ for $g_2$, $i_0 = 1, \dots, 7$, under the setup Example 1 states ($h = 3^{-i_0}$; $\psi_0 = 3^{-i_0}$, or $\tau = 1$ in (5))'
    published: ["9.4e-5", "1.2e-6", "1.4e-8", "1.8e-10", "2.2e-12", "2.7e-14", "3.34e-16"]
    corrected: ["2.1e-3", "7.8e-5", "1.0e-6", "1.3e-8", "1.6e-10", "2.0e-12", "2.46e-14"]
    explain: 'As for $g_1$.'
    kind: table2_stated
    measure: values
    readings: [example1_absolute, eq5_absolute]
    function: g2
    evidence: alshammari2025/table2_fit.json
  # ---- Sects. 1-4 and Example 1: proof steps, counts, cross-references ----
  - id: alshammari2025:sect2:partition_of_unity
    location: "Sect. 2, necessary condition for convergence"
    quote: '$$\sum_{n \in \mathbb{Z}} m_{l-3n} = 1, \quad l = 0, 1, 2.$$'
    quantity: 'the masks of $R_A(0)$, $R_A(3/7)$, $R_A(5/7)$, $R_A(1)$ satisfy the three sum rules'
    published: true
    kind: property
    property: satisfies_sum_rules
    masks: [ra_0, ra_3o7, ra_5o7, ra_1]
  - id: alshammari2025:sect2:sum_rule_classes
    location: "Sect. 2, necessary condition for convergence"
    quote: 'both the even-indexed and odd-indexed coefficients must separately satisfy the partition of unity. In other words, … $$\sum_{n \in \mathbb{Z}} m_{l-3n} = 1, \quad l = 0, 1, 2.$$'
    quantity: 'number of coefficient classes that must each sum to 1: the words ''even-indexed and odd-indexed'' (first) vs the formula $l = 0, 1, 2$ (second)'
    published: {first: "2", second: "3"}
    corrected: {first: "3", second: "3"}
    kind: printed_pair
    explain: 'A ternary mask has three residue classes mod 3 (the formula, $l = 0, 1, 2$); ''even-indexed and odd-indexed'' is the binary wording.'
  - id: alshammari2025:sect3:q2_definition_symbol
    location: "Sect. 3.2, notation before Theorem 1"
    quote: 'We use the following notation: for $q \in \Pi_3$ and $i \in \mathbb{N}_0$, … $$Q_n^i := q(n3^{-i}) \text{ and } q^{(2), i+1} := \mathbb{D}_2(q^2)$$'
    quantity: 'the sequence $\mathbb{D}_2$ acts on in the definition of $q^{(2),i+1}$ (the level-$i$ samples $q^i = Q^i$ of the same display; the proof of Theorem 1 applies (6) to $q^i$ and $\mathbb{D}_2$ to $q^{(2),i}$)'
    published: '\mathbb{D}_2(q^2)'
    kind: printed_label
    labels: ['\mathbb{D}_2(q^i)', '\mathbb{D}_2(Q^i)']
    perturbed: '\mathbb{D}_2(q^i)'
    corrected: '\mathbb{D}_2(q^i)'
    explain: '$q^2$ is not a level ($q^i$, $Q^i$ are the level-$i$ samples) and read as the square of $q$ it is a polynomial of degree 6, outside $\Pi_3$ where $\mathbb{D}_2$ of it would not vanish as the proof needs; (10) holds exactly with $\mathbb{D}_2(q^i)$.'
  - id: alshammari2025:eq2:operator_subscript
    location: "Sect. 2, eq. (2) and the sentence after it"
    quote: '$$\begin{cases} (D_k g^i)_n := 3^i(g_n^i - g_{n-1}^i), \\ (D_k^2 g^i)_n := 3^{2i}(g_{n-1}^i - 2g_n^i + g_{n+1}^i). \end{cases} \quad (2)$$ … That is, $Dg_n^i := D_i g_n^i$'
    quantity: 'the subscript of the divided-difference operators defined in (2): the level index $i$ of the factor $3^i$ (the next sentence writes $D_i$; $k$ is defined nowhere in the paper)'
    published: 'D_k'
    kind: printed_label
    labels: ['D_i']
    perturbed: 'D_i'
    corrected: 'D_i'
    explain: 'The factor $3^i$ of (2) is the level of $g^i$, and the next sentence abbreviates $D_i$; the printed subscript $k$ is never defined.'
  - id: alshammari2025:def1:limit_symbol
    location: "Sect. 2, Definition 1"
    quote: 'Definition 1 A technique for ternary refinement algorithm when a limit function $R_A^\infty f^0 \in C(\mathbb{R})$ exists and $R_A^\infty g^0$ displays complex behavior for some initial non-zero values'
    quantity: 'the initial data of the limit function in Definition 1 (the definition is about $R_A$ applied to $g^0$; $f^0$ is defined nowhere in the paper)'
    published: 'R_A^\infty f^0'
    kind: printed_label
    labels: ['R_A^\infty g^0']
    perturbed: 'R_A^\infty g^0'
    corrected: 'R_A^\infty g^0'
    explain: 'Definition 1 defines uniform convergence of $R_A$ applied to $g^0$ (its (3) and the same sentence use $g^0$); $f^0$ occurs nowhere else.'
  - id: alshammari2025:thm1:proof_last_display
    location: "Theorem 1 proof, last display"
    quote: 'Here, the mathematical induction is done, so we can easily find that … $$q_{3n+v}^{(2), i+1} = q''''(n3^{-i}) + O(3^{-i}) \text{ for } v = 0, 1, 2.$$'
    quantity: 'factor $C$ in $q^{(2),i+1}_{3n+v} = C q''''(n 3^{-i}) + O(3^{-i})$, $q^{(2),i+1} := \mathbb{D}_2(q^i)$ with $\mathbb{D}_2$ of (7), $D^2$ of (2) (cubic $q = 1 + 2x + 3x^2 + 4x^3$)'
    published: "1"
    kind: d2_cubic_factor
    q: [1, 2, 3, 4]
    corrected: "21"
    explain: '$\mathbb{D}_2(q^i)_{3n} = 21 (D^2 q^i)_n = 21 q''''(n 3^{-i})$ by (7) (weights 21, 14 + 7, 7 + 14): the factor is 21, not 1; with it and the sum 9/8 of (10), Theorem 1''s constant is $21 \cdot 9/8 / 81 = 7/24$.'
  - id: alshammari2025:lemma1:eq13_level_factor
    location: "Lemma 1 proof, eq. (13)"
    quote: '$$(R_A \hat{g}^i)_{3n+1} = (R_D \hat{g}^i)_{3n+1} + \frac{\tau}{81} 3^{-2i_0} \mathbb{D}_2(\hat{g}^i)_{3n+1}. \quad (13)$$'
    quantity: 'power $p$ of the level factor $3^{-pi}$ in (13) (printed: none, $p = 0$), against (6) with $\psi_0 = \tau 3^{-2i_0}$ ($g = x^2$, $i_0 = 1$, $i = 0, \dots, 3$)'
    published: 0
    kind: lemma1_scaling
    variant: eq13
    i0: [1]
    corrected: 2
    explain: '(6) has $R_A = R_D + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2$ with $\mathbb{D}_2$ of (7) built from the scaled $D^2$ of (2); (13) drops the level factor $3^{-2i}$.'
  - id: alshammari2025:lemma1:d2_order
    location: "Lemma 1 proof, after (13)"
    quote: 'Clearly $\mathbb{D}_2(\hat{g}^i)_{3n+1} = O(3^{-2i})$ for $n \in \mathbb{Z}$ because g is C^3 and g'''' is bounded'
    quantity: 'order $p$ of $\mathbb{D}_2(g^i)_{3n+1} = O(3^{-pi})$ with $\mathbb{D}_2$ of (7), $D^2$ of (2), $g = x^2$ (printed $p = 2$)'
    published: 2
    kind: lemma1_scaling
    variant: d2_order
    corrected: 0
    explain: 'With the scaled $D^2$ of (2), $\mathbb{D}_2(g^i)_{3n+1} \to 21 g''''$: $O(1)$, not $O(3^{-2i})$; the claim holds for the unscaled second difference of (1), which is what compensates the factor $3^{-2i}$ that (13) drops.'
  - id: alshammari2025:thm4:c3_step_order_word
    location: 'Theorem 4 proof, $C^3$ step'
    quote: 'Let us assume that the third order difference $R_{A,4}$ with the symbol'
    quantity: 'order of the difference scheme of the $C^3$ step: the word ''third order'' (first) vs the index of $R_{A,4}$ (second)'
    published: {first: "3", second: "4"}
    corrected: {first: "4", second: "4"}
    kind: printed_pair
    explain: '$R_{A,4}$ (symbol $L_4$, mask $m^{[4]}$) is the fourth-order divided-difference scheme; the $C^2$ step already used the third-order one, $R_{A,3}$.'
  - id: alshammari2025:ex1:level_count
    location: "Example 1 vs Table 2"
    quote: 'with density 3^{-i_0} for $i = 0, 1, 2, \dots, 7$ … | 3^{-1} | 9.5×10^{-5} | — | 9.4×10^{-5} | — | … | 3^{-7} | 3.36×10^{-16} | 4.0 | 3.34×10^{-16} | 4.0 |'
    quantity: 'the sampling levels: Example 1 text, $i = 0, \dots, 7$ (first) vs the densities of Table 2, $3^{-1}, \dots, 3^{-7}$ (second)'
    published: {first: ["0", "1", "2", "3", "4", "5", "6", "7"], second: ["1", "2", "3", "4", "5", "6", "7"]}
    corrected: {first: ["1", "2", "3", "4", "5", "6", "7"], second: ["1", "2", "3", "4", "5", "6", "7"]}
    kind: printed_pair
    explain: 'The text names eight levels $i = 0, \dots, 7$ (and the index $i$, not $i_0$); Table 2 has seven rows, densities $3^{-1}, \dots, 3^{-7}$ ($i_0 = 1, \dots, 7$).'
  - id: alshammari2025:ex1:theorem_reference
    location: "Example 1"
    quote: 'we evaluate the approximation orders predicted by Theorem 4.4 using the following two functions … These numerical results are consistent with the theoretical results in Theorem 5.'
    quantity: "number of the accuracy theorem Example 1 cites: first 'Theorem 4.4', then 'Theorem 5' (the paper numbers theorems 1-7 consecutively; Theorem 5 is the accuracy theorem)"
    published: {first: "4.4", second: "5"}
    corrected: {first: "5", second: "5"}
    kind: printed_pair
    explain: "There is no Theorem 4.4; the approximation order is Theorem 5 (Sect. 4.2). Sect. 5 cites the smoothness theorem as 'theorem 4.3' (it is Theorem 4)."
