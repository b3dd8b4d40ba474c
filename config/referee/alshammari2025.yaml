# Referee file of Alshammari et al. (2025): the distinct errata (one defect, one entry; `claims` are the
# ledger rows it rests on), a referee note for every mismatch and unverifiable row, and the
# coverage of the paper, section by section (format: config/README.md, subdiv.repro.referee).
paper: alshammari2025
errata:
- id: psi0-scaling
  class: inconsistent
  severity: statement
  title: 'Lemma 1, Theorem 5 and Example 1 take $\psi_0 = \tau 3^{-i_0}$; eq. (5), (13) and the proof of Theorem 5 take
    $\psi_0 = \tau 3^{-2i_0}$ -- only the latter gives the stated orders'
  locations:
  - eq. (5)
  - Lemma 1 (statement)
  - Lemma 1 proof, (13)
  - Lemma 1 proof, (14)
  - 'Theorem 5 (statement, ''$0 \leq \psi_0 \leq \tau 3^{-i_0}$'')'
  - 'Theorem 5 proof (''by assumption $0 \leq \psi_0 \leq 3^{-2i_0}$ for some $\tau > 0$'', $\tau$ also dropped)'
  - 'Example 1 (''$\psi_0 = 3^{-i_0}$ which correspond to $\tau = 1$ in (5)'')'
  - Table 2 (computed under this setup)
  statement: Suppose R_A be the proposed refinement algorithm with parameter $\psi_0 = \tau 3^{-i_0}$ [...] and $0 \leq \psi_0
    \leq \tau 3^{-i_0}$ with constant $\tau > 0$ [...] The parameter ψ_0 is set as $\psi_0 = 3^{-i_0}$ which correspond to
    $\tau = 1$ in (5)
  correction: '$\psi_0 = \tau 3^{-2i_0}$ throughout, as in (5), (13) and the proof of Theorem 5: Lemma 1 with $\psi_0 =
    \tau 3^{-2i_0}$; Theorem 5 with $0 \le \psi_0 \le \tau 3^{-2i_0}$; Example 1 with $\psi_0 = 3^{-2i_0}$ ($\tau = 1$).
    With $\psi_0 = \tau 3^{-i_0}$ as stated, Lemma 1 holds only with $3^{-(2i+i_0)}$ and Theorem 5 only with order 3
    ($R_A^\infty g^0 - g = (7\psi_0/24) 3^{-2i_0} g'''' + O(3^{-4i_0})$)'
  evidence: 'Exact, $g = x^2$ ($R_D$ is exact, so the whole error is the $\psi_0$ term): with $\psi_0 = 3^{-i_0}$ the
    one-step ratio $\|R_A g^{i_0} - g^{i_0+1}\| / 3^{-4i_0}$ is 14/9, 14/3, 14, 42 for $i_0 = 1, \dots, 4$ (Lemma 1,
    (14): grows like $3^{i_0}$), and the limit error $/\, 3^{-4i_0}$ is 7/4, 21/4, 63/4, 189/4 (Theorem 5); with $\psi_0
    = 3^{-2i_0}$ both ratios are constant (rows `thm5:limit_bound_eq5`). Example 1: $\psi_0 = 3^{-i_0}$ is $\tau =
    3^{i_0}$ in (5), not $\tau = 1$'
  claims:
  - alshammari2025:lemma1:one_step_bound
  - alshammari2025:lemma1:psi_rule_vs_eq13
  - alshammari2025:eq14:perturbation_order
  - alshammari2025:thm5:limit_bound
  - alshammari2025:thm5:hypothesis_vs_proof
  - alshammari2025:ex1:psi0_rule
- id: thm1-constant
  class: typo
  severity: statement
  title: 'Theorem 1: the generation constant is $7\psi_0/24$, not $\psi_0/81$ (the proof drops the factor 21 of
    $\mathbb{D}_2$ and the sum 9/8 of (10))'
  locations:
  - Theorem 1
  - 'Theorem 1 proof, last display ($q^{(2),i+1}_{3n+v} = q''''(n3^{-i}) + O(3^{-i})$)'
  - 'Theorem 1 proof, (10) summed to $i \to \infty$'
  statement: 'For each $q \in \Pi_3$, the algorithm satisfies the following generation property: $$R_A^\infty q^0 = q
    + \frac{\psi_0}{81} q''''.$$'
  correction: '$R_A^\infty q^0 = q + \frac{7\psi_0}{24} q''''$ (that is $q + \frac{\psi_0}{81} \cdot 21 \cdot \frac{9}{8} q''''$) for $q \in \Pi_3$ sampled on $\mathbb{Z}$ (on $3^{-i_0}\mathbb{Z}$ the term is $\frac{7\psi_0}{24} 3^{-2i_0} q''''$); the last display of the proof reads $q^{(2),i+1}_{3n+v} = 21 q''''(n3^{-i}) + O(3^{-i})$'
  evidence: 'Class typo, not false: the paper''s own (10) (exact, row `eq10:induction`) with $\mathbb{D}_2$ of (7) gives
    $7\psi_0/24$ once summed; Theorem 1 is read off from it with two factors lost (21 in the last display, 9/8 of the
    sum) -- one passage, one defect. Second referee, independently (rules (4), fractions): at every level $k = 1, \dots,
    4$ and every point, $g^k = q + c_k q''''$ with $c_k = (7\psi_0/24)(1 - 9^{-k})$ for $q = x^2$ and $q = x^3$ ($\psi_0
    = 2/7, \dots, 6/7, 1, 1/9$), so $R_A^\infty x^2 - x^2 = 7\psi_0/12$ and $R_A^\infty x^3 - x^3 = (7\psi_0/4) x$.
    Exact limits of $x^2$ samples: $C = 1/12, 1/8, 1/6, 5/24, 1/4, 7/24$ at $\psi_0 = 2/7, 3/7, 4/7, 5/7, 6/7, 1$, i.e.
    $7\psi_0/24$ each time; (10) itself holds exactly (row `eq10:induction`, $i = 0, 1, 2$) with $q^{(2),i+1} =
    \mathbb{D}_2(q^i)$, whose factor in front of $q''''$ is 21 (row `thm1:proof_last_display`)'
  claims:
  - alshammari2025:thm1:constant_psi_2o7
  - alshammari2025:thm1:constant_psi_3o7
  - alshammari2025:thm1:constant_psi_4o7
  - alshammari2025:thm1:constant_psi_5o7
  - alshammari2025:thm1:constant_psi_6o7
  - alshammari2025:thm1:constant_psi_1
  - alshammari2025:thm1:proof_last_display
- id: c3-with-fourth-order
  class: inconsistent
  severity: statement
  title: '$C^3$ (Theorem 4: $4/7 < \psi_0 < 1$) and fourth order (Theorem 5 with (5): $\psi_0 = \tau 3^{-2i_0} \to 0$)
    are never obtained together'
  locations:
  - Abstract
  - Sect. 1, contributions
  - 'Sect. 2, end (''still achieves fourth-order accuracy with improved smoothness, i.e., $C^3$'')'
  - 'Theorem 4 (''let the parameter $\psi_0$ be specified as in the same equation'')'
  - Sect. 3.1, after (7) ('achieve fourth-order accuracy and improved smoothness without extending its support length')
  - Sect. 7, Conclusion
  statement: The algorithm achieves improved smoothness, reaching C^3 and fourth-order accuracy
  correction: 'For a fixed $\psi_0$ in $(4/7, 1)$ $R_A$ is $C^3$ but reproduces only $\Pi_1$ (order 2); fourth order
    needs $\psi_0 = O(3^{-2i_0})$ (Theorem 5 with (5)), i.e. $\psi_0 < 4/7$ for all but finitely many $i_0$, where $R_A$
    is $C^1$ ($C^2$ only for $\psi_0 > 1/7$). $C^3$ and fourth order are properties of different choices of $\psi_0$'
  evidence: '$\psi_0 = \tau 3^{-2i_0}$ with $\tau = 1$: $\psi_0 = 1/9, 1/81, 1/729, 1/6561$ are certified $C^1$ and
    excluded from $C^2$ (spectral bound); for any fixed $\tau$, $\psi_0$ leaves $(4/7, 1)$ as soon as $9^{i_0} >
    7\tau/4$. Second referee: the local $7 \times 7$ subdivision matrix of $R_A$ has an eigenvalue 0.1166 ($\psi_0 =
    1/9$), 0.1337 (1/81), 0.1358 (0) above 1/9, equal to 1/9 at $\psi_0 = 1/7$, so for every $\psi_0 < 1/7$ -- every
    $\psi_0 = 3^{-2i_0}$ of (5) with $\tau = 1$ -- $R_A$ is not $C^2$: no ''improved smoothness'' over $R_D$ at all
    (Sect. 3.1). Separate from `psi0-scaling`: it holds under either $\psi_0$ rule (both tend to 0)'
  claims:
  - alshammari2025:abstract:c3_with_fourth_order
- id: rb-not-cubic-bspline
  class: inconsistent
  severity: statement
  title: 'The paper''s $R_B$ ($= R_A(1)$: Table 1, Remark 1, mask B of (15)) is not the cubic B-spline it is called'
  locations:
  - 'Sect. 1 (''the cubic B-spline ($R_B$ -algorithm)''; ''optimal smoothness with minimal support length'')'
  - Remark 1
  - 'Table 1, row $\psi_0 = 1$'
  - 'Sect. 5, after (15) (''$R_B$ denotes the cubic B-spline'')'
  - 'Abstract and Sect. 1 (''same support length as both parent algorithms'': true only for the paper''s $R_B$)'
  statement: R_B denotes the cubic B-spline associated with the mask
  correction: '$R_A(1)$ has the symbol $(1+z+z^2)^3 (1+z^2+z^4)/(27 z^5)$: an 11-coefficient $C^2$ scheme with support
    $[-5/2, 5/2]$ that reproduces $\Pi_1$ -- not the ternary cubic B-spline $(1+z+z^2)^4/(27 z^4)$ (9 coefficients,
    support $[-2, 2]$, minimal for $C^2$). The cubic B-spline is in the family, at $\psi_0 = 4/7$: $R_A(4/7) =
    (1+z+z^2)^4/(27 z^4)$ exactly (end taps $-4+7\psi_0 = 0$). Either Remark 1 reads ''when $\psi_0 = 4/7$ it becomes
    the cubic B-spline'' (and then $R_B$ has support $[-2, 2]$, not the $[-2.5, 2.5]$ of Sect. 1), or $R_A(1)$ is not
    called the cubic B-spline and ''minimal support length'' is dropped'
  evidence: '`masks_equal(ra_1, b3, up to shift) = false`; support lengths `ra_1`: 5, `b3`: 4 (the support-length claim,
    decided with the paper''s own $R_B = R_A(1)$, matches: row `abstract:support_length`). Second referee: $R_A(1) =
    \mathbf{b}_3 (1 - z + z^2)/z$ (since $1 + z^2 + z^4 = (1+z+z^2)(1-z+z^2)$); $R_A(4/7) = \mathbf{b}_3$ coefficient by
    coefficient (0, 1/27, 4/27, 10/27, 16/27, 19/27, ...), so under the paper''s own mask the authors'' rebuttal
    (''$R_B$ is the mask we print'') saves the support claim but not the name: the paper describes one $R_B$ two ways
    (cubic B-spline with minimal support, Sect. 1 and 5; $R_A(1)$, Remark 1, Table 1, B), and they are different
    schemes'
  claims:
  - alshammari2025:table1:psi1_is_cubic_bspline
- id: rb-mask-dropped-entry
  class: inconsistent
  severity: value
  title: 'The $R_B$ mask of Remark 1 and Table 1 (row $\psi_0 = 1$) has 10 entries, the mask B of Sect. 5 and Table 1''s
    general row at $\psi_0 = 1$ have 11 (one 13/27 dropped)'
  locations:
  - Remark 1
  - 'Table 1, row $\psi_0 = 1$'
  - 'vs Table 1, general row at $\psi_0 = 1$, and Sect. 5, mask B after (15)'
  statement: $\{\frac{1}{27}, \frac{1}{9}, \frac{7}{27}, \frac{10}{27}, \frac{13}{27}, \frac{13}{27}, \frac{10}{27}, \frac{7}{27},
    \frac{1}{9}, \frac{1}{27}\}$
  correction: '{1/27, 1/9, 7/27, 10/27, 13/27, 13/27, 13/27, 10/27, 7/27, 1/9, 1/27} (the general row of Table 1 at
    $\psi_0 = 1$, and the mask B of Sect. 5)'
  evidence: 'the printed 10 entries sum to 68/27, not 3 (residue sums 22/27, 23/27, 23/27: the sum rules fail); $R_A(1)$
    from (4) has three central entries 13/27, as the paper''s own B of Sect. 5 prints (3/27 = 1/9). Two places of the
    paper print the same mask differently and one (B) is right: inconsistent (procedure step 2 before typo)'
  claims:
  - alshammari2025:table1:psi1_row
  - alshammari2025:remark1:rb_mask_sum_rules
- id: smoothing-factor-degree
  class: inconsistent
  severity: statement
  title: 'Sect. 3.2: the factor $(1+a+a^2)^\delta$ gives generation of degree $\delta - 1$, not $\delta$ (Sect. 3.1 and
    Sect. 2 say factor $4 \leftrightarrow \Pi_3$)'
  locations:
  - Sect. 3.2, first paragraph
  - vs Sect. 3.1 before (8) and Sect. 2, end
  statement: The presence of smoothing factor $(1+a+a^2)^\delta$, $\delta \in \mathbb{N}$, in the symbol of a refinement
    algorithm is equal to ξ of R_A -algorithm satisfying the Strang-Fix condition of order δ . This condition ensures
    that the proposed refinement algorithm is capable of generating all polynomials of degree at most δ
  correction: '... capable of generating all polynomials of degree at most $\delta - 1$ (Strang-Fix condition of order
    $\delta$); $R_A$, with $\delta = 4$, generates $\Pi_3$, as Sect. 3.1 says'
  evidence: '`ra_3o7`, `ra_0`, `b3`: $\delta = 4$, generation degree 3. Under the paper''s own Definition 3 ($R_A^\infty
    q^0 \in \Pi_c$) the sentence fails directly: $R_A(3/7)$ and $R_A(4/7)$ (= the cubic B-spline) have the factor
    exactly 4, and their level-3 values of $x^4$ data have nonzero fifth differences (max 400/59049 and 8/6561), so
    their limits of $x^4$ are not quartics; $R_A(5/7) = \mathbf{b}_4$ (factor 5) does generate $\Pi_4$ -- degree =
    exponent - 1 in all three. The two places: Sect. 3.1 designs the factor 4 for cubic generation (exponent = degree +
    1) and Sect. 2 ends ''generating polynomials up to degree $\Pi_3$''; Sect. 3.2 makes the same exponent 4 give
    $\Pi_4$'
  claims:
  - alshammari2025:sect3:smoothing_factor_degree
- id: thm4-symbol-exponents
  class: typo
  severity: proof
  title: 'Theorem 4 proof: each printed $L_\beta$ has one factor $(1+a+a^2)/3$ too many ($L_1$ is printed equal to $L$
    of (8))'
  locations:
  - 'Theorem 4 proof, $L_1(a)$'
  - 'Theorem 4 proof, $L_2(a)$'
  - 'Theorem 4 proof, $L_3(a)$'
  - 'Theorem 4 proof, $L_4(a)$'
  statement: $$L_1(a) = \frac{(1+a+a^2)^4}{3^4} \left(\frac{1}{a^3}(7\psi_0 - 4) + \frac{1}{a^4}(11 - 14\psi_0) + \frac{1}{a^5}(7\psi_0
    - 4) \right).$$
  correction: '$L_\beta(a) = \frac{(1+a+a^2)^{4-\beta}}{3^{4-\beta}} (\dots)$ (up to a power of $a$), $\beta = 1, \dots, 4$, with the bracket of (8); $L_4$ is the bracket itself. The printed masks $m^{[1]}, \dots, m^{[4]}$ are those of the corrected symbols'
  evidence: '$m^{[\beta]} = 3^\beta L/(1+a+a^2)^\beta$ computed exactly at $\psi_0 = 3/7$ is
    $(1+a+a^2)^{4-\beta}/3^{4-\beta}$ times the (8) bracket; the printed $m^{[\beta]}$ match (rows `thm4:m1..m4`)'
  claims:
  - alshammari2025:thm4:L1_symbol
  - alshammari2025:thm4:L2_symbol
  - alshammari2025:thm4:L3_symbol
  - alshammari2025:thm4:L4_symbol
- id: lemma1-proof-scaling
  class: inconsistent
  severity: proof
  title: 'Lemma 1 proof: (13) and ''$\mathbb{D}_2(g^i) = O(3^{-2i})$'' use $\mathbb{D}_2$ built from the unscaled second
    difference of (1), (6)-(7) define it with the scaled $D^2$ of (2) -- one change of convention, under which both
    lines hold ($3^{-2i}$ dropped from (13) and put into $\mathbb{D}_2$)'
  locations:
  - Lemma 1 proof, (13)
  - 'Lemma 1 proof, ''Clearly $\mathbb{D}_2(\hat{g}^i)_{3n+1} = O(3^{-2i})$'''
  - vs (2), (6), (7)
  statement: $$(R_A \hat{g}^i)_{3n+1} = (R_D \hat{g}^i)_{3n+1} + \frac{\tau}{81} 3^{-2i_0} \mathbb{D}_2(\hat{g}^i)_{3n+1}.
    \quad (13)$$ … Clearly $\mathbb{D}_2(\hat{g}^i)_{3n+1} = O(3^{-2i})$
  correction: '$(R_A \hat{g}^i)_{3n+1} = (R_D \hat{g}^i)_{3n+1} + \frac{\tau}{81} 3^{-2i_0} 3^{-2i} \mathbb{D}_2(\hat{g}^i)_{3n+1}$, with $\mathbb{D}_2(\hat{g}^i)_{3n+1} = 21 g''''(n3^{-i}) + O(3^{-i}) = O(1)$; the product is $O(3^{-2(i+i_0)})$, the term of (14), so Lemma 1 (with (5)) survives'
  evidence: '$g = x^2$, $\psi_0 = 3^{-2}$ ($i_0 = 1$): $(R_A - R_D)_{3n+1} / (\frac{\tau}{81} 3^{-2i_0}
    \mathbb{D}_2(g^i)_{3n+1}) = 1, 1/9, 1/81, 1/729$ for $i = 0, \dots, 3$; $\max_n |\mathbb{D}_2(g^i)_{3n+1}| = 42$ at
    every level'
  claims:
  - alshammari2025:lemma1:eq13_level_factor
  - alshammari2025:lemma1:d2_order
- id: table2-errors
  class: 'false'
  severity: value
  title: 'Table 2: neither the printed maximum errors ($\approx 0.0077 \cdot 81^{-i_0}$) nor the orders 4.0 computed
    from them follow from Example 1''s stated setup (under $\psi_0 = 3^{-i_0}$ the order is 3; under $\tau = 1$ in (5)
    the errors are 22-75 times larger and the first orders 3.4 ($g_1$), 3.0 ($g_2$))'
  locations:
  - 'Table 2, columns ''Max. error $g_1$'' and ''Max. error $g_2$'''
  - 'Table 2, columns ''Order $g_1$'' and ''Order $g_2$'''
  - Example 1 ('achieve the optimal approximation order of four')
  statement: '| 3^{-1} | 9.5×10^{-5} | — | 9.4×10^{-5} | — | … | 3^{-2} | 1.17×10^{-6} | 4.0 | 1.2×10^{-6} | 4.0 |'
  correction: 'Under the stated setup ($h = 3^{-i_0}$, error on $[0, 1/10]$) with $\psi_0 = 3^{-i_0}$: $g_1$ 1.76e-3,
    4.87e-5, 1.02e-6, 6.44e-8, 2.38e-9, 8.99e-11, 3.33e-12, orders 3.3, 3.5, 2.5, 3.0, 3.0, 3.0 (third order, as the
    corrected Theorem 5 predicts); with $\tau = 1$ in (5): $g_1$ 3.35e-3, 8.14e-5, 1.05e-6, 1.31e-8, 1.61e-10, 1.99e-12,
    2.46e-14, orders 3.4, 4.0, 4.0, 4.0, 4.0, 4.0 ($g_2$: 3.0, 3.9, 4.0, 4.0, 4.0, 4.0); $g_2$ alike
    (`results/alshammari2025/table2.csv`)'
  evidence: 'One defect, not two: the printed orders are exactly $\log_3$ of the ratios of the printed errors (81.2,
    83.6, 78.2, 81.0, 81.3, 81.0 for $g_1$ $\to$ 4.0 each), so they stand or fall with the error columns (merged from
    `table2-orders`). Example 1 contradicts itself ($\psi_0 = 3^{-i_0}$ is $\tau = 3^{i_0}$ in (5), not $\tau = 1$); the
    verdict is taken under both halves with the stated density $h = 3^{-i_0}$ (samples of $g$ on the whole grid
    $3^{-i_0}\mathbb{Z}$: the interval $[0, 1/10]$ alone holds only the sample $x = 0$ for $i_0 = 1, 2$) and fails under
    both. Proven suprema (adaptive search, 4-5 digits); recomputed independently by the second referee from (4)
    (float64, limit values by the left 1-eigenvector of the local subdivision matrix, level $i_0 + 5$): 1.758e-3 ...
    3.326e-12 ($\psi_0 = 3^{-i_0}$), 3.31e-3, 8.137e-5, 1.052e-6, 1.306e-8 ... 2.458e-14 ($\tau = 1$ in (5)), the same
    digits up to grid-vs-supremum in the first row. Only $h = 3^{-i_0}/10$ (the interval cut into $3^{i_0}$ pieces,
    which the text does not say) with (5) gives orders 4.0 throughout, with errors 21-23 times smaller than printed: a
    finding (`table2:closest_reading_g1`, `_g2`), not the verdict; the printed columns are $C \cdot 81^{-i_0}$ within
    2.8 %'
  claims:
  - alshammari2025:table2:values_g1
  - alshammari2025:table2:values_g2
  - alshammari2025:table2:orders_g1
  - alshammari2025:table2:orders_g2
- id: thm4-c3-step-index
  class: typo
  severity: notation
  title: 'Theorem 4 proof, $C^3$ step: $R_{A,4}$ is called ''the third order difference'', and the norm bound is printed
    for $R_{A,3}$'
  locations:
  - 'Theorem 4 proof, $C^3$ step (''the third order difference $R_{A,4}$'')'
  - 'Theorem 4 proof, $C^3$ step (''$\|\frac{1}{3}R_{A,3}\|_\infty < 1$ for $\frac{4}{7} < \psi_0 < 1$'')'
  statement: Let us assume that the third order difference $R_{A,4}$ with the symbol … also $\|\frac{1}{3}R_{A,3}\|_\infty
    < 1$ for $\frac{4}{7} < \psi_0 < 1$.
  correction: 'the fourth order difference $R_{A,4}$ ... also $\|\frac{1}{3}R_{A,4}\|_\infty < 1$ for $\frac{4}{7} < \psi_0 < 1$'
  evidence: '$\|\frac{1}{3} R_{A,3}\| < 1$ exactly on $(1/7, 10/7)$ (the $C^2$ step), $\|\frac{1}{3} R_{A,4}\| < 1$
    exactly on $(4/7, 1)$ (`results/alshammari2025/table_theorem4.csv`)'
  claims:
  - alshammari2025:thm4:c3_step_scheme_index
  - alshammari2025:thm4:c3_step_order_word
- id: eq11-missing-an
  class: typo
  severity: notation
  title: '(11) omits $a^n$: the symbol is $L_\beta(a) = \sum_n m_n^{[\beta]} a^n$'
  locations:
  - eq. (11)
  statement: $$L_\beta(a) = \sum_{n \in \mathbb{Z}} m_n^{[\beta]}. \quad (11)$$
  correction: '$L_\beta(a) = \sum_{n \in \mathbb{Z}} m_n^{[\beta]} a^n$ (as $L(a)$ in Sect. 2)'
  evidence: 'as printed (11) is the number $\sum_n m_n^{[1]} = 3$ ($\psi_0 = 3/7$), not the 9-term symbol of $m^{[1]}$'
  claims:
  - alshammari2025:eq11:symbol_definition
- id: ex1-level-count
  class: inconsistent
  severity: notation
  title: 'Example 1 samples at ''$i = 0, 1, \dots, 7$'' (eight levels, index $i$) but Table 2 has seven densities
    $3^{-1}, \dots, 3^{-7}$ ($i_0$)'
  locations:
  - Example 1
  - 'Table 2, column ''Density ($h_0$)'''
  statement: with density 3^{-i_0} for $i = 0, 1, 2, \dots, 7$
  correction: 'with density $3^{-i_0}$ for $i_0 = 1, 2, \dots, 7$'
  evidence: eight values in the text, seven rows in the table
  claims:
  - alshammari2025:ex1:level_count
- id: theorem-cross-references
  class: typo
  severity: notation
  title: 'References to theorems that do not exist: ''Theorem 4.4'' (Example 1) for Theorem 5, ''theorem 4.3'' (Sect. 5, after
    (16)) for Theorem 4'
  locations:
  - Example 1 ('predicted by Theorem 4.4')
  - Sect. 5, after (16) ('as given in theorem 4.3')
  statement: we evaluate the approximation orders predicted by Theorem 4.4
  correction: 'predicted by Theorem 5 (and, after (16): as given in Theorem 4)'
  evidence: the paper numbers its theorems 1-7 consecutively; the same Example 1 ends with 'consistent with the theoretical
    results in Theorem 5'
  claims:
  - alshammari2025:ex1:theorem_reference
- id: sum-rule-classes
  class: typo
  severity: notation
  title: 'binary wording for a ternary scheme: ''even-indexed and odd-indexed'' coefficients (Sect. 2; three classes, $l
    = 0, 1, 2$) and ''odd rules'' (proof of Lemma 1; rules $3n$, $3n+1$, $3n+2$)'
  locations:
  - Sect. 2, necessary condition for convergence
  - 'proof of Lemma 1 (''the case of odd rule'' for $3n+1$, ''similarly done for odd rules'')'
  statement: both the even-indexed and odd-indexed coefficients must separately satisfy the partition of unity … Let
    us first estimate the case of odd rule … similarly done for odd rules
  correction: 'the three subsequences $\{m_{3n}\}$, $\{m_{3n+1}\}$, $\{m_{3n+2}\}$ must each sum to 1; in the proof of
    Lemma 1: ''the rule $3n+1$'' and ''similarly for the rules $3n$ and $3n+2$'''
  evidence: 'the formula that follows has $l = 0, 1, 2$; the $R_A$ masks satisfy the three sum rules (row
    `sect2:partition_of_unity`)'
  claims:
  - alshammari2025:sect2:sum_rule_classes
- id: q2-definition-symbol
  class: typo
  severity: notation
  title: 'Sect. 3.2: $q^{(2),i+1}$ is defined as $\mathbb{D}_2(q^2)$, for $\mathbb{D}_2(q^i)$'
  locations:
  - Sect. 3.2, notation before Theorem 1
  statement: 'We use the following notation: for $q \in \Pi_3$ and $i \in \mathbb{N}_0$, … $$Q_n^i := q(n3^{-i}) \text{
    and } q^{(2), i+1} := \mathbb{D}_2(q^2)$$'
  correction: $q^{(2), i+1} := \mathbb{D}_2(q^i)$ with $q^i = Q^i$ the level-$i$ samples $q(n3^{-i})$
  evidence: 'The display defines the level-$i$ samples $Q^i$ (written $q^i$ in (10)); $q^2$ is no level, and read as the
    square of $q$ it leaves $\Pi_3$, so the proof''s step ''$(D^2 q^{(2),i})_n = 0$ ... since $q \in \Pi_3$'' would
    fail. With $\mathbb{D}_2(q^i)$, (10) holds exactly (row `eq10:induction`, $i = 0, 1, 2$) and the last display of the
    proof carries the factor 21 (row `thm1:proof_last_display`). Third referee: listed like `lemma3-level-index` (a
    misprinted level in a definition the proof uses), not as a coverage remark.'
  claims:
  - alshammari2025:sect3:q2_definition_symbol
- id: eq2-operator-subscript
  class: typo
  severity: notation
  title: '(2) defines $D_k$, $D_k^2$ with an undefined subscript $k$; the next sentence and the factor $3^i$ make it
    $D_i$'
  locations:
  - eq. (2)
  - 'Sect. 2, after (2): ''That is, $Dg_n^i := D_i g_n^i$'''
  statement: '$$\begin{cases} (D_k g^i)_n := 3^i(g_n^i - g_{n-1}^i), \\ (D_k^2 g^i)_n := 3^{2i}(g_{n-1}^i - 2g_n^i +
    g_{n+1}^i). \end{cases} \quad (2)$$'
  correction: $(D_i g^i)_n := 3^i(g_n^i - g_{n-1}^i)$, $(D_i^2 g^i)_n := 3^{2i}(g_{n-1}^i - 2g_n^i + g_{n+1}^i)$
  evidence: '$k$ occurs nowhere else in the paper; the factors $3^i$, $3^{2i}$ are those of the level $i$ of $g^i$, and
    the next sentence abbreviates $D_i$ (row `eq2:operator_subscript`). No verdict depends on the subscript: every row
    uses $D$, $D^2$ of (2) with the level $i$. Third referee: a misprinted symbol in a definition is a notation erratum
    under `docs/errata.rst`, as `eq11-missing-an` is.'
  claims:
  - alshammari2025:eq2:operator_subscript
- id: def1-limit-symbol
  class: typo
  severity: notation
  title: 'Definition 1: the limit function is written $R_A^\infty f^0$ ($f^0$ undefined) for $R_A^\infty g^0$'
  locations:
  - Sect. 2, Definition 1
  statement: Definition 1 A technique for ternary refinement algorithm when a limit function $R_A^\infty f^0 \in C(\mathbb{R})$
    exists and $R_A^\infty g^0$ displays complex behavior for some initial non-zero values
  correction: a limit function $R_A^\infty g^0 \in C(\mathbb{R})$ exists
  evidence: '$f^0$ occurs nowhere else in the paper; the same sentence and (3) use $R_A^\infty g^0$ (row
    `def1:limit_symbol`). The definition itself (uniform convergence) is the standard one and is what the rows use. The
    same definition''s ''$G^i$ interpolating $g^i$ at $3^{-i}$'' (for the grid $3^{-i}\mathbb{Z}$) is read as shorthand,
    not listed (coverage, Sect. 2).'
  claims:
  - alshammari2025:def1:limit_symbol
notes:
  alshammari2025:sect3:q2_definition_symbol:
    definition: 'Sect. 3.2: $Q_n^i := q(n3^{-i})$ (the level-$i$ samples, written $q^i$ in (10)); (6)-(7):
      $\mathbb{D}_2$ acts on level-$i$ data'
    hypothesis: 'not needed (a symbol of a definition); the quote carries the display and ''for $q \in \Pi_3$ and $i \in
      \mathbb{N}_0$'''
    rebuttal: '$q^2$ is an obvious slip for $q^i$ that misleads no reader'
    outcome: 'agreed that it is a slip, and that is the erratum: as printed $q^2$ is no level and, read as the square of
      $q$, leaves $\Pi_3$, where the proof''s step $\mathbb{D}_2(q^{(2),i}) = 0$ fails; a misprinted symbol in a
      definition the proof uses (like `lemma3-level-index`). Third referee: was a coverage remark (''notation slip''),
      now a notation erratum so that slips of the same kind are treated alike'
  alshammari2025:eq2:operator_subscript:
    definition: '(2) and the sentence after it: ''That is, $Dg_n^i := D_i g_n^i$'''
    hypothesis: not needed (a symbol of a definition)
    rebuttal: '$k$ is a slip for $i$, and every later use writes $D$ or $D_i$; no verdict depends on it'
    outcome: 'agreed on both, which makes it a notation typo, not a reason for no erratum: the operator is defined with
      a subscript that is defined nowhere (the same standard as `eq11-missing-an`, a definition missing a symbol). Third
      referee: was a coverage remark'
  alshammari2025:def1:limit_symbol:
    definition: 'Definition 1, (3): uniform convergence of $R_A$ applied to $g^0$'
    hypothesis: not needed (a symbol of a definition)
    rebuttal: '$f^0$ is a slip for $g^0$ and the definition is the standard one'
    outcome: 'agreed: a misprinted parameter name in a definition (notation typo), listed as `param-name-beta` is for
      Pitolli. Third referee: was a coverage remark'
  alshammari2025:lemma1:one_step_bound:
    definition: '(5): $\psi_0 = \tau 3^{-2i_0}$ (advised choice); Lemma 1 / Theorem 5 / Example 1 state $\psi_0 = \tau
      3^{-i_0}$ (resp. $\le$); (6): $R_A = R_D + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2$ with $\mathbb{D}_2$ of (7),
      $D^2$ of (2)'
    hypothesis: 'yes (re-quoted): the quote now carries ''with parameter $\psi_0 = \tau 3^{-i_0}$'' and ''$c_g > 0$
      depending on $g$'''
    rebuttal: '''$\psi_0 = \tau 3^{-i_0}$ is a slip for (5); with (5) the lemma is true'' -- or: ''$c_g$ may depend on
      $i_0$'''
    outcome: 'the first is exactly the inconsistency the erratum `psi0-scaling` records (class inconsistent, not false);
      the second fails, the lemma says $c_g$ depends on $g$ only. With $\psi_0 = 3^{-i_0}$ the ratio grows like
      $3^{i_0}$ (14/9, 14/3, 14, 42); verdict stands, under erratum `psi0-scaling`'
  alshammari2025:lemma1:psi_rule_vs_eq13:
    definition: '(5): $\psi_0 = \tau 3^{-2i_0}$ (advised choice); Lemma 1 / Theorem 5 / Example 1 state $\psi_0 = \tau
      3^{-i_0}$ (resp. $\le$); (6): $R_A = R_D + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2$ with $\mathbb{D}_2$ of (7),
      $D^2$ of (2)'
    hypothesis: the quote joins both places (Lemma 1 statement, (13))
    rebuttal: (13) is the intended reading, the statement is a misprint
    outcome: 'that is the correction of erratum `psi0-scaling`; the two places do disagree, verdict stands'
  alshammari2025:eq14:perturbation_order:
    definition: '(5): $\psi_0 = \tau 3^{-2i_0}$ (advised choice); Lemma 1 / Theorem 5 / Example 1 state $\psi_0 = \tau
      3^{-i_0}$ (resp. $\le$); (6): $R_A = R_D + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2$ with $\mathbb{D}_2$ of (7),
      $D^2$ of (2); (14) sits in the proof of Lemma 1, under its hypothesis'
    hypothesis: 'yes (re-quoted): the quote carries Lemma 1''s ''with parameter $\psi_0 = \tau 3^{-i_0}$'''
    rebuttal: '(14) follows from (13), which uses (5)''s $3^{-2i_0}$'
    outcome: 'true, and then (14) contradicts the lemma''s own hypothesis; under $\psi_0 = \tau 3^{-i_0}$ the term is
      $O(3^{-(2i+i_0)})$ (ratios 14/9, 14/3, 14). Same defect as `psi0-scaling`; verdict stands'
  alshammari2025:thm5:limit_bound:
    definition: '(5): $\psi_0 = \tau 3^{-2i_0}$ (advised choice); Lemma 1 / Theorem 5 / Example 1 state $\psi_0 = \tau
      3^{-i_0}$ (resp. $\le$); (6): $R_A = R_D + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2$ with $\mathbb{D}_2$ of (7),
      $D^2$ of (2); $g^0 = g(3^{-i_0} n)$, limit $R_A^\infty g^0$ (Sect. 2)'
    hypothesis: 'yes (re-quoted): the quote carries ''$0 \le \psi_0 \le \tau 3^{-i_0}$ with constant $\tau > 0$'' and
      ''independent of $i_0$'''
    rebuttal: 'the condition is a sufficient bound; take $\psi_0$ smaller'
    outcome: 'the theorem asserts the bound for every $\psi_0$ in $[0, \tau 3^{-i_0}]$; at the admissible endpoint
      $\psi_0 = 3^{-i_0}$ the error of $x^2$ samples is exactly $(7/24) 3^{-3i_0} g''''$ (ratio to $3^{-4i_0}$: 7/4,
      21/4, 63/4, 189/4), so no $c_g$ independent of $i_0$. With (5) the bound holds (row `thm5:limit_bound_eq5`).
      Verdict stands, under `psi0-scaling`'
  alshammari2025:thm5:hypothesis_vs_proof:
    definition: '(5): $\psi_0 = \tau 3^{-2i_0}$ (advised choice); Lemma 1 / Theorem 5 / Example 1 state $\psi_0 = \tau
      3^{-i_0}$ (resp. $\le$); (6): $R_A = R_D + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2$ with $\mathbb{D}_2$ of (7),
      $D^2$ of (2)'
    hypothesis: the quote joins the statement and the proof's assumption
    rebuttal: the proof shows the intended statement
    outcome: 'then the statement is misprinted: the two places disagree; verdict stands (`psi0-scaling`)'
  alshammari2025:ex1:psi0_rule:
    definition: '(5): $\psi_0 = \tau 3^{-2i_0}$'
    hypothesis: the quote is the whole sentence, both halves
    rebuttal: '''$\tau = 1$ in (5)'' names the intended rule; $\psi_0 = 3^{-i_0}$ is the slip (or: the sentence follows
      Lemma 1 / Theorem 5, whose rule is $\tau 3^{-i_0}$)'
    outcome: 'either way the sentence contradicts itself: $\psi_0 = 3^{-i_0}$ is $\tau = 3^{i_0}$ in (5). Recorded under
      `psi0-scaling`; Table 2 is decided under both halves (rows `table2:*`)'
  alshammari2025:thm1:constant_psi_2o7:
    definition: 'Theorem 1: $q \in \Pi_3$, $q^0 = Q^0 = \{q(n)\}$ (Sect. 3.2 notation), $R_A^\infty q^0$ the limit of
      (3); $\psi_0$ as in (5)'
    hypothesis: 'yes (re-quoted: ''For each $q \in \Pi_3$''); the verdict does not depend on the value of $\psi_0$ (any
      $\psi_0 \ne 0$ fails)'
    rebuttal: '$q''''$ and $q^{(2)}$ are normalised differently (divide $\mathbb{D}_2$ by 21), or the data live on
      $3^{-i_0}\mathbb{Z}$'
    outcome: 'neither gives $\psi_0/81$: with $\mathbb{D}_2/21$ the sum of (10) still gives $\frac{9}{8} \cdot
      \frac{\psi_0}{81} = \frac{\psi_0}{72}$; on $3^{-i_0}\mathbb{Z}$ the term is $(7\psi_0/24) 3^{-2i_0} q''''$. Exact
      limit: $C = 1/12 = 7\psi_0/24$; verdict stands (one defect: erratum `thm1-constant`). Second referee: the
      authors'' best rebuttal (''a misprinted constant; (10), the substance, is right'') succeeds only for the class:
      the paper''s own (10) with (7) gives $7\psi_0/24$, so typo (was false), severity statement'
  alshammari2025:thm1:constant_psi_3o7:
    definition: 'Theorem 1: $q \in \Pi_3$, $q^0 = Q^0 = \{q(n)\}$ (Sect. 3.2 notation), $R_A^\infty q^0$ the limit of
      (3); $\psi_0$ as in (5)'
    hypothesis: 'yes (re-quoted: ''For each $q \in \Pi_3$''); the verdict does not depend on the value of $\psi_0$ (any
      $\psi_0 \ne 0$ fails)'
    rebuttal: '$q''''$ and $q^{(2)}$ are normalised differently (divide $\mathbb{D}_2$ by 21), or the data live on
      $3^{-i_0}\mathbb{Z}$'
    outcome: 'neither gives $\psi_0/81$: with $\mathbb{D}_2/21$ the sum of (10) still gives $\frac{9}{8} \cdot
      \frac{\psi_0}{81} = \frac{\psi_0}{72}$; on $3^{-i_0}\mathbb{Z}$ the term is $(7\psi_0/24) 3^{-2i_0} q''''$. Exact
      limit: $C = 1/8 = 7\psi_0/24$; verdict stands (one defect: erratum `thm1-constant`). Second referee: the authors''
      best rebuttal (''a misprinted constant; (10), the substance, is right'') succeeds only for the class: the paper''s
      own (10) with (7) gives $7\psi_0/24$, so typo (was false), severity statement'
  alshammari2025:thm1:constant_psi_4o7:
    definition: 'Theorem 1: $q \in \Pi_3$, $q^0 = Q^0 = \{q(n)\}$ (Sect. 3.2 notation), $R_A^\infty q^0$ the limit of
      (3); $\psi_0$ as in (5)'
    hypothesis: 'yes (re-quoted: ''For each $q \in \Pi_3$''); the verdict does not depend on the value of $\psi_0$ (any
      $\psi_0 \ne 0$ fails)'
    rebuttal: '$q''''$ and $q^{(2)}$ are normalised differently (divide $\mathbb{D}_2$ by 21), or the data live on
      $3^{-i_0}\mathbb{Z}$'
    outcome: 'neither gives $\psi_0/81$: with $\mathbb{D}_2/21$ the sum of (10) still gives $\frac{9}{8} \cdot
      \frac{\psi_0}{81} = \frac{\psi_0}{72}$; on $3^{-i_0}\mathbb{Z}$ the term is $(7\psi_0/24) 3^{-2i_0} q''''$. Exact
      limit: $C = 1/6 = 7\psi_0/24$; verdict stands (one defect: erratum `thm1-constant`). Second referee: the authors''
      best rebuttal (''a misprinted constant; (10), the substance, is right'') succeeds only for the class: the paper''s
      own (10) with (7) gives $7\psi_0/24$, so typo (was false), severity statement'
  alshammari2025:thm1:constant_psi_5o7:
    definition: 'Theorem 1: $q \in \Pi_3$, $q^0 = Q^0 = \{q(n)\}$ (Sect. 3.2 notation), $R_A^\infty q^0$ the limit of
      (3); $\psi_0$ as in (5)'
    hypothesis: 'yes (re-quoted: ''For each $q \in \Pi_3$''); the verdict does not depend on the value of $\psi_0$ (any
      $\psi_0 \ne 0$ fails)'
    rebuttal: '$q''''$ and $q^{(2)}$ are normalised differently (divide $\mathbb{D}_2$ by 21), or the data live on
      $3^{-i_0}\mathbb{Z}$'
    outcome: 'neither gives $\psi_0/81$: with $\mathbb{D}_2/21$ the sum of (10) still gives $\frac{9}{8} \cdot
      \frac{\psi_0}{81} = \frac{\psi_0}{72}$; on $3^{-i_0}\mathbb{Z}$ the term is $(7\psi_0/24) 3^{-2i_0} q''''$. Exact
      limit: $C = 5/24 = 7\psi_0/24$; verdict stands (one defect: erratum `thm1-constant`). Second referee: the
      authors'' best rebuttal (''a misprinted constant; (10), the substance, is right'') succeeds only for the class:
      the paper''s own (10) with (7) gives $7\psi_0/24$, so typo (was false), severity statement'
  alshammari2025:thm1:constant_psi_6o7:
    definition: 'Theorem 1: $q \in \Pi_3$, $q^0 = Q^0 = \{q(n)\}$ (Sect. 3.2 notation), $R_A^\infty q^0$ the limit of
      (3); $\psi_0$ as in (5)'
    hypothesis: 'yes (re-quoted: ''For each $q \in \Pi_3$''); the verdict does not depend on the value of $\psi_0$ (any
      $\psi_0 \ne 0$ fails)'
    rebuttal: '$q''''$ and $q^{(2)}$ are normalised differently (divide $\mathbb{D}_2$ by 21), or the data live on
      $3^{-i_0}\mathbb{Z}$'
    outcome: 'neither gives $\psi_0/81$: with $\mathbb{D}_2/21$ the sum of (10) still gives $\frac{9}{8} \cdot
      \frac{\psi_0}{81} = \frac{\psi_0}{72}$; on $3^{-i_0}\mathbb{Z}$ the term is $(7\psi_0/24) 3^{-2i_0} q''''$. Exact
      limit: $C = 1/4 = 7\psi_0/24$; verdict stands (one defect: erratum `thm1-constant`). Second referee: the authors''
      best rebuttal (''a misprinted constant; (10), the substance, is right'') succeeds only for the class: the paper''s
      own (10) with (7) gives $7\psi_0/24$, so typo (was false), severity statement'
  alshammari2025:thm1:constant_psi_1:
    definition: 'Theorem 1: $q \in \Pi_3$, $q^0 = Q^0 = \{q(n)\}$ (Sect. 3.2 notation), $R_A^\infty q^0$ the limit of
      (3); $\psi_0$ as in (5)'
    hypothesis: 'yes (re-quoted: ''For each $q \in \Pi_3$''); the verdict does not depend on the value of $\psi_0$ (any
      $\psi_0 \ne 0$ fails)'
    rebuttal: '$q''''$ and $q^{(2)}$ are normalised differently (divide $\mathbb{D}_2$ by 21), or the data live on
      $3^{-i_0}\mathbb{Z}$'
    outcome: 'neither gives $\psi_0/81$: with $\mathbb{D}_2/21$ the sum of (10) still gives $\frac{9}{8} \cdot
      \frac{\psi_0}{81} = \frac{\psi_0}{72}$; on $3^{-i_0}\mathbb{Z}$ the term is $(7\psi_0/24) 3^{-2i_0} q''''$. Exact
      limit: $C = 7/24 = 7\psi_0/24$; verdict stands (one defect: erratum `thm1-constant`). Second referee: the
      authors'' best rebuttal (''a misprinted constant; (10), the substance, is right'') succeeds only for the class:
      the paper''s own (10) with (7) gives $7\psi_0/24$, so typo (was false), severity statement'
  alshammari2025:thm1:proof_last_display:
    definition: '$q^{(2),i+1} := \mathbb{D}_2(q^i)$ (Sect. 3.2, printed $\mathbb{D}_2(q^2)$); $\mathbb{D}_2$ of (7) with
      $D^2$ of (2)'
    hypothesis: 'yes: ''for $v = 0, 1, 2$'' and the induction it concludes'
    rebuttal: the display is only meant up to a constant
    outcome: 'the constant is what Theorem 1 reads off from it (21 lost); $\mathbb{D}_2(q^i)_{3n} = 21 q''''(n 3^{-i})$
      exactly for cubic $q$. Verdict stands (`thm1-constant`). Not split off, since the display is the step of the
      passage (10) $\to$ Theorem 1 that loses the 21; the same passage loses the 9/8; one correction (the constant
      $7\psi_0/24$ with the display $21 q''''$) fixes both'
  alshammari2025:abstract:c3_with_fourth_order:
    definition: 'Theorem 4: $C^3$ for $4/7 < \psi_0 < 1$; Theorem 5 / (5): fourth order for $\psi_0 = \tau 3^{-2i_0}$'
    hypothesis: 're-quoted: the quote now joins the abstract, Sect. 2 (''still achieves fourth-order accuracy with
      improved smoothness, i.e., $C^3$''), (5), Sect. 3.1 and the Conclusion (''while enhancing''): the conjunction and
      the rule the row tests ($\tau = 1$)'
    rebuttal: '$\tau > 0$ is free: choose $\tau$ so that $\psi_0$ lies in $(4/7, 1)$'
    outcome: 'for fixed $\tau$ that holds for at most the coarsest levels ($9^{i_0} < 7\tau/4$); the order is an
      asymptotic statement in $i_0$, and with $\psi_0$ fixed in $(4/7, 1)$ Theorem 5''s constant $c_g \tau = c_g \psi_0
      9^{i_0}$ leaves order 2. A second rebuttal, ''the abstract lists two properties of the family, not of one
      member'', fails on Sect. 2 and the Conclusion, which say ''with'' and ''while''. Verdict stands
      (`c3-with-fourth-order`)'
  alshammari2025:table1:psi1_is_cubic_bspline:
    definition: 'the paper''s $R_B$: Remark 1 / Table 1 ($\psi_0 = 1$), mask B of Sect. 5; ''cubic B-spline'' in Sect. 1
      and Sect. 5'
    hypothesis: 're-quoted: the quote joins Sect. 1, Remark 1 and Sect. 5'
    rebuttal: '''cubic B-spline'' loosely means the B-spline-like member $\psi_0 = 1$'
    outcome: '$R_A(1) = \mathbf{b}_3 \cdot (1+z^2+z^4)/(3z^2)$ is not a B-spline: 11 coefficients, support length 5, not
      minimal; the claims built on the name (minimal support, same support as $R_B$) hold for one object and not the
      other. Verdict stands (`rb-not-cubic-bspline`)'
  alshammari2025:table1:psi1_row:
    definition: '(4) at $\psi_0 = 1$ (the general row of Table 1)'
    hypothesis: the quote is the printed row
    rebuttal: a typesetting slip
    outcome: 'the list as printed is still wrong (sum 68/27). Reclassified inconsistent (was typo): the same mask is
      printed with 11 entries as B in Sect. 5 and follows from Table 1''s general row; two places disagree, one right
      (`rb-mask-dropped-entry`)'
  alshammari2025:remark1:rb_mask_sum_rules:
    definition: sum rules of Sect. 2
    hypothesis: re-quoted with the printed mask
    rebuttal: same list as Table 1
    outcome: 'one defect with `table1:psi1_row` (`rb-mask-dropped-entry`)'
  alshammari2025:sect3:smoothing_factor_degree:
    definition: 'Definition 3 ($\Pi_c$-generating); Sect. 3.1: factor $4 \leftrightarrow$ generation of cubics'
    hypothesis: 're-quoted with the premise ''$(1+a+a^2)^\delta$, $\delta \in \mathbb{N}$, in the symbol'''
    rebuttal: '''degree at most $\delta$'' counts from 1'
    outcome: 'fails under Definition 3 itself: $R_A(3/7)$ and $R_A(4/7)$ (the cubic B-spline) have the factor exactly 4
      and do not generate $\Pi_4$ (fifth differences of their level-3 values of $x^4$ data are nonzero; second referee,
      exact); $R_A(5/7)$ with factor 5 generates $\Pi_4$. Class inconsistent kept: Sect. 3.1 builds the factor 4 for
      cubic generation and Sect. 2 says ''up to degree $\Pi_3$'' for the same symbol, Sect. 3.2 gives exponent 4 degree
      4 (strictly, Sect. 3.1 states only the necessary direction; if one reads it so, the class falls to false, the
      verdict is the same)'
  alshammari2025:thm4:L1_symbol:
    definition: '(11) with $a^n$; $L_1 = 3a^2 L/(1+a+a^2)$ (Sect. 4.1)'
    hypothesis: n/a (a displayed formula)
    rebuttal: 'the printed masks $m^{[\beta]}$ are right, so only the display is off'
    outcome: 'agreed: typo in a proof step, the result survives; one defect for $L_1, \dots, L_4$
      (`thm4-symbol-exponents`)'
  alshammari2025:thm4:L2_symbol:
    definition: '(11) with $a^n$; $L_1 = 3a^2 L/(1+a+a^2)$ (Sect. 4.1)'
    hypothesis: n/a (a displayed formula)
    rebuttal: 'the printed masks $m^{[\beta]}$ are right, so only the display is off'
    outcome: 'agreed: typo in a proof step, the result survives; one defect for $L_1, \dots, L_4$
      (`thm4-symbol-exponents`)'
  alshammari2025:thm4:L3_symbol:
    definition: '(11) with $a^n$; $L_1 = 3a^2 L/(1+a+a^2)$ (Sect. 4.1)'
    hypothesis: n/a (a displayed formula)
    rebuttal: 'the printed masks $m^{[\beta]}$ are right, so only the display is off'
    outcome: 'agreed: typo in a proof step, the result survives; one defect for $L_1, \dots, L_4$
      (`thm4-symbol-exponents`)'
  alshammari2025:thm4:L4_symbol:
    definition: '(11) with $a^n$; $L_1 = 3a^2 L/(1+a+a^2)$ (Sect. 4.1)'
    hypothesis: n/a (a displayed formula)
    rebuttal: 'the printed masks $m^{[\beta]}$ are right, so only the display is off'
    outcome: 'agreed: typo in a proof step, the result survives; one defect for $L_1, \dots, L_4$
      (`thm4-symbol-exponents`)'
  alshammari2025:thm4:c3_step_scheme_index:
    definition: 'Theorem 2/3: the $C^3$ step needs $\|\frac{1}{3} R_{A,4}\| < 1$'
    hypothesis: the quote is the whole step
    rebuttal: '$R_{A,3}$ is a misprint for $R_{A,4}$'
    outcome: 'agreed: typo (`thm4-c3-step-index`), together with ''third order difference $R_{A,4}$'''
  alshammari2025:thm4:c3_step_order_word:
    definition: '$R_{A,\beta}$: the $\beta$-th order difference scheme (Sect. 4.1)'
    hypothesis: the quote names both
    rebuttal: an obvious misprint that misleads no reader
    outcome: 'agreed: notation typo (`thm4-c3-step-index`)'
  alshammari2025:eq11:symbol_definition:
    definition: '$L(a) = \sum m_n a^n$ (Sect. 2)'
    hypothesis: the quote is the whole of (11)
    rebuttal: 'the $a^n$ is understood'
    outcome: agreed it is a typo (notation); as printed (11) is a number
  alshammari2025:lemma1:eq13_level_factor:
    definition: '(6): $R_A = R_D + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2$; (7) with $D^2$ of (2)'
    hypothesis: the quote is (13) itself
    rebuttal: '$\mathbb{D}_2$ in (13) means the unscaled operator ($\Delta$ of (1))'
    outcome: 'the rebuttal names the defect: under the unscaled $\mathbb{D}_2$ both (13) and ''$\mathbb{D}_2 =
      O(3^{-2i})$'' hold, under (6)-(7) with $D^2$ of (2) neither does (ratio $1, 1/9, 1/81, 1/729 = 3^{-2i}$). One
      change of convention, hence one erratum with `lemma1:d2_order` (`lemma1-proof-scaling`, inconsistent, proof);
      separate from `psi0-scaling` (the $3^{-2i_0}$ of (13) is that erratum''s row `lemma1:psi_rule_vs_eq13`); Lemma 1
      survives with (5)'
  alshammari2025:lemma1:d2_order:
    definition: '(7) with $D^2$ of (2) (scaled by $3^{2i}$)'
    hypothesis: 'the quote carries ''because $g$ is $C^3$ and $g''''$ is bounded'''
    rebuttal: 'the unscaled second difference is $O(3^{-2i})$'
    outcome: 'true for $\Delta$ of (1), false for $D^2$ of (2) used by (7) ($\mathbb{D}_2 \to 21 g''''$); the same
      change of convention as in (13), which it compensates -- one erratum (`lemma1-proof-scaling`). Verdict stands'
  alshammari2025:table2:values_g1:
    definition: 'Example 1: $g$ sampled on $[0, 1/10]$ ''with density $3^{-i_0}$'', $\psi_0 = 3^{-i_0}$ ''which
      correspond to $\tau = 1$ in (5)''; maximum error of the limit'
    hypothesis: re-quoted with the whole setup sentence; the sentence contradicts itself, so both halves are stated readings
    rebuttal: the authors used another grid, error measure or level count
    outcome: 'no computed reading ($\psi_0$ rule $\times$ density, 4 readings, proven digits) reproduces the printed
      column; the closest, $\psi_0 = 3^{-2i_0}$ with $h = 3^{-i_0}/10$, is 21-23 times smaller (finding). Verdict
      stands, decided under the stated setup (kind `table2_stated`)'
  alshammari2025:table2:orders_g1:
    definition: 'as for the values; order $= \log_3(e_i/e_{i+1})$'
    hypothesis: 're-quoted with the setup; previously this row matched only under the one reading ($h = 3^{-i_0}/10$
      with (5)) that reproduces the printed orders'
    rebuttal: '''density $3^{-i_0}$'' means the interval $[0, 1/10]$ cut into $3^{i_0}$ pieces, and $\tau = 1$ in (5) is
      the rule'
    outcome: 'that grid is not what the text says, and the verdict may not be chosen by fit: under the stated density
      the orders are 3.3 3.5 2.5 3.0 3.0 3.0 ($\psi_0 = 3^{-i_0}$) or 3.4/3.0 then 4.0 ($\tau = 1$ in (5)), not 4.0
      throughout. Re-decided: mismatch (was match); the fitting reading is the finding `table2:closest_reading_g1`.
      Second referee: the printed orders are the $\log_3$ ratios of the printed errors, so this row is under the same
      erratum as the values (`table2-errors`; `table2-orders` merged into it)'
  alshammari2025:table2:values_g2:
    definition: 'Example 1: $g$ sampled on $[0, 1/10]$ ''with density $3^{-i_0}$'', $\psi_0 = 3^{-i_0}$ ''which
      correspond to $\tau = 1$ in (5)''; maximum error of the limit'
    hypothesis: re-quoted with the whole setup sentence; the sentence contradicts itself, so both halves are stated readings
    rebuttal: the authors used another grid, error measure or level count
    outcome: 'no computed reading ($\psi_0$ rule $\times$ density, 4 readings, proven digits) reproduces the printed
      column; the closest, $\psi_0 = 3^{-2i_0}$ with $h = 3^{-i_0}/10$, is 21-23 times smaller (finding). Verdict
      stands, decided under the stated setup (kind `table2_stated`)'
  alshammari2025:table2:orders_g2:
    definition: 'as for the values; order $= \log_3(e_i/e_{i+1})$'
    hypothesis: 're-quoted with the setup; previously this row matched only under the one reading ($h = 3^{-i_0}/10$
      with (5)) that reproduces the printed orders'
    rebuttal: '''density $3^{-i_0}$'' means the interval $[0, 1/10]$ cut into $3^{i_0}$ pieces, and $\tau = 1$ in (5) is
      the rule'
    outcome: 'that grid is not what the text says, and the verdict may not be chosen by fit: under the stated density
      the orders are 3.3 3.5 2.5 3.0 3.0 3.0 ($\psi_0 = 3^{-i_0}$) or 3.4/3.0 then 4.0 ($\tau = 1$ in (5)), not 4.0
      throughout. Re-decided: mismatch (was match); the fitting reading is the finding `table2:closest_reading_g2`.
      Second referee: the printed orders are the $\log_3$ ratios of the printed errors, so this row is under the same
      erratum as the values (`table2-errors`; `table2-orders` merged into it)'
  alshammari2025:ex1:level_count:
    definition: 'Table 2 rows: densities $3^{-1}, \dots, 3^{-7}$'
    hypothesis: the quote joins the text and the first and last rows
    rebuttal: '$i = 0$ was computed but not printed'
    outcome: possible, hence inconsistent (text vs table), not a claim about which is right
  alshammari2025:ex1:theorem_reference:
    definition: the paper numbers theorems 1-7 consecutively; Theorem 5 is the accuracy theorem
    hypothesis: the quote joins both references of Example 1
    rebuttal: '''Theorem 4.4'' is a draft numbering (Sect. 4, fourth result)'
    outcome: 'in the printed numbering no Theorem 4.4 exists; typo (`theorem-cross-references`, with ''theorem 4.3'' of
      Sect. 5)'
  alshammari2025:sect2:sum_rule_classes:
    definition: 'the formula $\sum_n m_{l-3n} = 1$, $l = 0, 1, 2$'
    hypothesis: the quote joins the words and the formula
    rebuttal: the words are loose, the formula is right
    outcome: 'agreed: notation typo (`sum-rule-classes`). Third referee: the proof of Lemma 1 carries the same binary
      wording (''the case of odd rule'' for $3n+1$, ''similarly done for odd rules''); it is the same slip and is now a
      location of this erratum, not a second one'
  alshammari2025:abstract:support_length:
    definition: 'the paper''s $R_B = R_A(1)$ (Remark 1, Table 1, mask B of Sect. 5)'
    hypothesis: 'the quote has no hypothesis; the old row measured the true cubic B-spline `b3`'
    rebuttal: 'our parent algorithm $R_B$ is the mask we print, $R_A(1)$, whose support is $[-2.5, 2.5]$ (Sect. 1)'
    outcome: 'succeeds: with the paper''s own $R_B$ the supports of $R_A$, $R_D$, $R_B$ all have length 5 $\to$ match
      (was mismatch). The misnaming of $R_A(1)$ as the cubic B-spline is the erratum `rb-not-cubic-bspline`'
  alshammari2025:sect2:generates_pi3_psi_5o7:
    definition: 'Definition 3: $R_A$ is $\Pi_c$-generating if $R_A^\infty q^0 \in \Pi_c$ for $q \in \Pi_c$'
    hypothesis: 'the quote is about the family $R_A$ (all $\psi_0$), not $\psi_0 = 5/7$'
    rebuttal: 'at 5/7 the scheme generates $\Pi_3$ (and more), so the sentence holds'
    outcome: 'succeeds: $\Pi_4$-generating implies $\Pi_3$-generating under Definition 3; the old verdict (understated)
      read ''up to'' as an exact degree for one parameter value. Re-decided as match with kind `factor_power` `at_least`
      4; $R_A(5/7) = \mathbf{b}_4$ is the finding `relation:ra_5o7_is_b4`'
coverage:
- section: Abstract
  statement: '$C^3$ and fourth-order accuracy (together)'
  claims:
  - alshammari2025:abstract:c3_with_fourth_order
- section: Abstract
  statement: same support length as both parent algorithms
  claims:
  - alshammari2025:abstract:support_length
- section: Abstract
  statement: conditions on the tension parameter for monotonicity and convexity
  reason: 'Sect. 5 (shape referee, `config/referee/alshammari2025-shape.yaml`)'
- section: Abstract
  statement: simple, efficient, well suited for discontinuous data
  reason: 'not checkable: informal (Example 3 is the shape referee''s)'
- section: Sect. 1
  statement: 'definition of $R_A$ by convolution, interpolating vs approximating, finite support, locality'
  reason: definitions / informal background
- section: Sect. 1
  statement: 'history (de Rham $C^0$, Chaikin $C^1$, Dubuc, Dyn et al., DD, Weissman $C^2$, Tang et al. $C^1$, Hassan et
    al. $C^2$, ...)'
  reason: statements about cited works [2]-[22]; not checkable from this paper
- section: Sect. 1
  statement: '''the cubic B-spline ($R_B$-algorithm)''; $R_B$ has optimal smoothness with minimal support length [16]'
  claims:
  - alshammari2025:table1:psi1_is_cubic_bspline
- section: Sect. 1
  statement: '$R_B$ retains convexity and monotonicity'
  claims:
  - alshammari2025:sect1:rb_shape
- section: Sect. 1
  statement: '$R_B$ reproduces linear polynomials, second-order accuracy'
  claims:
  - alshammari2025:sect1:rb_reproduces_linear
- section: Sect. 1
  statement: '$R_D$ only $C^1$, fourth-order accuracy'
  claims:
  - alshammari2025:sect1:rd_c1
  - alshammari2025:sect1:rd_fourth_order
- section: Sect. 1
  statement: 'contributions: $C^3$, support the same as $R_B$ and $R_D$, that is $[-2.5, 2.5]$'
  claims:
  - alshammari2025:sect1:support_interval
  - alshammari2025:abstract:c3_with_fourth_order
- section: Sect. 1
  statement: 'contributions: fourth-order accuracy while reproducing up to linear polynomials'
  claims:
  - alshammari2025:thm5:limit_bound_eq5
  - alshammari2025:sect3:reproduces_linear_psi_3o7
- section: Sect. 1
  statement: shape preservation although linear and stationary; stochastic-gradient analogy; section plan
  reason: 'informal (shape claims: Sect. 5, other referee)'
- section: Sect. 2
  statement: '(1) $\nabla$, $\Delta$ and (2) $D$, $D^2$ (printed with subscript $k$: ''$(D_k g^i)_n := 3^i(\dots)$'' vs
    ''$Dg_n^i := D_i g_n^i$'')'
  claims:
  - alshammari2025:eq2:operator_subscript
- section: Sect. 2
  statement: 'Definition 1: ''$R_A^\infty f^0 \in C(\mathbb{R})$'' ($f^0$ undefined, for $g^0$)'
  claims:
  - alshammari2025:def1:limit_symbol
- section: Sect. 2
  statement: 'Definition 1: ''$G^i$ interpolating $g^i$ at $3^{-i}$'' (for $3^{-i}\mathbb{Z}$)'
  reason: 'shorthand, not a misprint: ''at $3^{-i}$'' names the grid of the level (as ''connected to grid points
    $3^{-i}\mathbb{Z}$'' in Sect. 2); the intended definition (uniform convergence, (3)) is standard and used so in the
    rows'
- section: Sect. 2
  statement: 'Definition 2 ($C^m$-convergent), basic limit function $\xi = R_A^\infty \delta$, $R_A^\infty g^0 = \sum
    g_n^0 \xi(\cdot - n)$'
  reason: definitions / linearity (used by the support and limit rows)
- section: Sect. 2
  statement: 'necessary condition: ''both the even-indexed and odd-indexed coefficients'' ...'
  claims:
  - alshammari2025:sect2:sum_rule_classes
- section: Sect. 2
  statement: 'sum rules $\sum_n m_{l-3n} = 1$, $l = 0, 1, 2$'
  claims:
  - alshammari2025:sect2:partition_of_unity
- section: Sect. 2
  statement: 'symbol $L(a) = \sum m_n a^n$; $\|R_A\|_\infty$ (max over the three residue sums)'
  reason: definitions (the symbol is used by eq8 rows; the norm by thm4 rows)
- section: Sect. 2
  statement: 'Definition 3 (reproduction, $\Pi_c$-generating)'
  reason: definition; used by the generation and reproduction rows
- section: Sect. 2
  statement: 'reproduction of degree $c$ gives approximation order $c + 1$ [23]; generation does not'
  reason: cited standard result; not specific to this paper
- section: Sect. 2
  statement: '$R_B$ of degree $c$ generates $\Pi_c$, reproduces only $\Pi_1$ (order 2)'
  claims:
  - alshammari2025:sect2:bspline_generates
  - alshammari2025:sect2:bspline_reproduces
- section: Sect. 2
  statement: Levin [24] preprocessing
  reason: statement about a cited work
- section: Sect. 2
  statement: '$R_A$ reproduces linear polynomials and generates up to $\Pi_3$ (grid $\psi_0 = 0, 2/7, \dots, 1$)'
  claims:
  - alshammari2025:sect2:generates_pi3_psi_0
  - alshammari2025:sect2:generates_pi3_psi_2o7
  - alshammari2025:sect2:generates_pi3_psi_3o7
  - alshammari2025:sect2:generates_pi3_psi_4o7
  - alshammari2025:sect2:generates_pi3_psi_5o7
  - alshammari2025:sect2:generates_pi3_psi_6o7
  - alshammari2025:sect2:generates_pi3_psi_1
- section: Sect. 2
  statement: '''still achieves fourth-order accuracy with improved smoothness, i.e., $C^3$'''
  claims:
  - alshammari2025:abstract:c3_with_fourth_order
- section: Sect. 3.1
  statement: '$R_D$ fourth order, $C^1$; $R_B$ $C^2$, shape preserving, second order'
  claims:
  - alshammari2025:sect3:rb_c2
  - alshammari2025:sect1:rd_c1
  - alshammari2025:sect1:rd_fourth_order
- section: Sect. 3.1
  statement: rules (4)
  claims:
  - alshammari2025:table1:general_row
  - alshammari2025:eq8:symbol_equals_rules
- section: Sect. 3.1
  statement: '(5) $\psi_0 = \tau 3^{-2i_0}$'
  claims:
  - alshammari2025:ex1:psi0_rule
  - alshammari2025:lemma1:psi_rule_vs_eq13
- section: Sect. 3.1
  statement: '$R_D$ mask printed before (6)'
  claims:
  - alshammari2025:table1:psi0_row
  - alshammari2025:table1:psi0_is_rd
- section: Sect. 3.1
  statement: '(6) $R_A = R_D + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2$'
  claims:
  - alshammari2025:eq6:rd_plus_d2
- section: Sect. 3.1
  statement: '(7) the operator $\mathbb{D}_2$'
  claims:
  - alshammari2025:eq7:d2_operator
- section: Sect. 3.1
  statement: '''The generation of cubic polynomials ... implies the inclusion of the factor $(1+a+a^2)^4$'''
  claims:
  - alshammari2025:eq8:factor_four
- section: Sect. 3.1
  statement: (8) the symbol
  claims:
  - alshammari2025:eq8:symbol_equals_rules
- section: Sect. 3.1
  statement: 'Remark 1: $\psi_0 = 0$ is $R_D$, $\psi_0 = 1$ is $R_B$ with the printed mask'
  claims:
  - alshammari2025:table1:psi0_is_rd
  - alshammari2025:table1:psi1_row
  - alshammari2025:remark1:rb_mask_sum_rules
  - alshammari2025:table1:psi1_is_cubic_bspline
- section: Sect. 3.1
  statement: '(9) $R_A = R_B - 3^{-2i} \frac{1-\psi_0}{81} \mathbb{D}_2$'
  claims:
  - alshammari2025:eq9:rb_minus_d2
- section: Sect. 3.1
  statement: Table 1, three rows
  claims:
  - alshammari2025:table1:general_row
  - alshammari2025:table1:psi0_row
  - alshammari2025:table1:psi1_row
- section: Sect. 3.2
  statement: 'smoothing factor $(1+a+a^2)^\delta$ $\leftrightarrow$ Strang-Fix of order $\delta$ $\leftrightarrow$
    generation of degree at most $\delta$'
  claims:
  - alshammari2025:sect3:smoothing_factor_degree
- section: Sect. 3.2
  statement: '$R_A$ (6) reproduces $\Pi_1$ ($\psi_0 = 2/7, \dots, 1$) yet order four'
  claims:
  - alshammari2025:sect3:reproduces_linear_psi_2o7
  - alshammari2025:sect3:reproduces_linear_psi_3o7
  - alshammari2025:sect3:reproduces_linear_psi_4o7
  - alshammari2025:sect3:reproduces_linear_psi_5o7
  - alshammari2025:sect3:reproduces_linear_psi_6o7
  - alshammari2025:sect3:reproduces_linear_psi_1
- section: Sect. 3.2
  statement: 'notation $Q_n^i := q(n3^{-i})$ and ''$q^{(2),i+1} := \mathbb{D}_2(q^2)$'''
  claims:
  - alshammari2025:sect3:q2_definition_symbol
- section: Sect. 3.2
  statement: 'Theorem 1: ''$\mathbb{R}_A$ be the refinement algorithm'' (blackboard R for $R_A$)'
  reason: 'a font slip only (blackboard R for $R_A$): the letter and the subscript are those of $R_A$, and no other
    object of the paper is written with a blackboard R and a subscript (the blackboard R alone is the real line), so no
    reader can take it for another symbol, unlike $f^0$ (`def1-limit-symbol`) or $D_k$ (`eq2-operator-subscript`), which
    name symbols the paper never defines; no verdict depends on it'
- section: Sect. 3.2
  statement: 'Theorem 1: $R_A^\infty q^0 = q + \frac{\psi_0}{81} q''''$'
  claims:
  - alshammari2025:thm1:constant_psi_2o7
  - alshammari2025:thm1:constant_psi_3o7
  - alshammari2025:thm1:constant_psi_4o7
  - alshammari2025:thm1:constant_psi_5o7
  - alshammari2025:thm1:constant_psi_6o7
  - alshammari2025:thm1:constant_psi_1
- section: Sect. 3.2, proof of Theorem 1
  statement: '(10) $R_A^{i+1} q^0 = q^{i+1} + \frac{\psi_0}{81} q^{(2),i+1} \sum_{n \le i} 3^{-2n}$'
  claims:
  - alshammari2025:eq10:induction
- section: Sect. 3.2, proof of Theorem 1
  statement: 'case $i = 0$ from (6), $R_D$ reproduces $\Pi_3$'
  claims:
  - alshammari2025:sect1:rd_fourth_order
  - alshammari2025:eq6:rd_plus_d2
- section: Sect. 3.2, proof of Theorem 1
  statement: '$(D^2 q^{(2),i})_n = 0$, hence $\mathbb{D}_2(q^{(2),i}) = 0$ for $q \in \Pi_3$'
  reason: 'holds: $q^{(2),i}$ samples $21 q''''$ (linear) up to $O(3^{-i})$ shifts that are linear too, and the second
    difference of linear data is 0; used inside `eq10:induction`, which is exact'
- section: Sect. 3.2, proof of Theorem 1
  statement: 'the induction step, three displayed lines ($R_A(\dots) = (R_D + 3^{-2i} \frac{\psi_0}{81}
    \mathbb{D}_2)(\dots) = \dots$)'
  claims:
  - alshammari2025:eq10:induction
- section: Sect. 3.2, proof of Theorem 1
  statement: 'last display $q^{(2),i+1}_{3n+v} = q''''(n3^{-i}) + O(3^{-i})$, $v = 0, 1, 2$'
  claims:
  - alshammari2025:thm1:proof_last_display
- section: Sect. 3.2, proof of Theorem 1
  statement: 'the step from (10) to Theorem 1 ($\sum_n 3^{-2n} \to 9/8$ is dropped)'
  claims:
  - alshammari2025:thm1:constant_psi_1
- section: Sect. 4.1
  statement: '$R_{A,1}$ with $Dg^{i+1} = R_{A,1} Dg^i$; $L_1(a) = 3a^2/(1+a+a^2) L(a)$'
  claims:
  - alshammari2025:thm4:m1
  - alshammari2025:thm4:m1_sum_rules
- section: Sect. 4.1
  statement: '(11) $L_\beta(a) = \sum m_n^{[\beta]}$ (missing $a^n$)'
  claims:
  - alshammari2025:eq11:symbol_definition
- section: Sect. 4.1
  statement: 'Theorem 2 ([16]): uniformly convergent iff $\|(\frac{1}{3} R_{A,1})^s\| < 1$ for some $s$'
  reason: 'cited result (Dyn 1992), correctly stated for the ternary difference scheme $\frac{1}{3} R_{A,1}$; the rows
    use its sufficient direction with $s = 1$ (`interval_l1`)'
- section: Sect. 4.1
  statement: 'Theorem 3 ([16]): $L = (1+a+a^2) e(a)/(3a^2)$, $R_e\ C^a \Rightarrow R_A\ C^{a+1}$'
  reason: 'cited result, correctly stated: $e = L_1$, the divided-difference symbol ($e(1) = 3$); used by the thm4 range
    rows'
- section: Sect. 4.1
  statement: '''If $\psi_0 = 0$, the mask ... is $C^1$-continuous'''
  claims:
  - alshammari2025:sect4:psi0_zero_c1
- section: Sect. 4.1
  statement: 'Theorem 4: $C^3$ for $4/7 < \psi_0 < 1$ (''$\psi_0$ specified as in the same equation'')'
  claims:
  - alshammari2025:thm4:c3_range
  - alshammari2025:thm4:c3_grid
  - alshammari2025:thm4:c3_psi_5o7
  - alshammari2025:abstract:c3_with_fourth_order
- section: Sect. 4.1, proof of Theorem 4
  statement: '$L_1(a)$ as printed'
  claims:
  - alshammari2025:thm4:L1_symbol
- section: Sect. 4.1, proof of Theorem 4
  statement: '$m^{[1]}$'
  claims:
  - alshammari2025:thm4:m1
- section: Sect. 4.1, proof of Theorem 4
  statement: '$\sum_n m^{[1]}_{l+3n} = 1$, $l = 0, 1, 2$'
  claims:
  - alshammari2025:thm4:m1_sum_rules
- section: Sect. 4.1, proof of Theorem 4
  statement: '$\|\frac{1}{3} R_{A,1}\| < 1$; uniformly convergent for $-25/14 < \psi_0 < 53/14$'
  claims:
  - alshammari2025:thm4:c0_range
- section: Sect. 4.1, proof of Theorem 4
  statement: '$L_2(a)$ as printed'
  claims:
  - alshammari2025:thm4:L2_symbol
- section: Sect. 4.1, proof of Theorem 4
  statement: '$m^{[2]}$'
  claims:
  - alshammari2025:thm4:m2
- section: Sect. 4.1, proof of Theorem 4
  statement: '$\|\frac{1}{3} R_{A,2}\| < 1$, $C^1$ for $-1/14 < \psi_0 < 13/7$'
  claims:
  - alshammari2025:thm4:c1_range
- section: Sect. 4.1, proof of Theorem 4
  statement: '$L_3(a)$ as printed'
  claims:
  - alshammari2025:thm4:L3_symbol
- section: Sect. 4.1, proof of Theorem 4
  statement: '$m^{[3]}$'
  claims:
  - alshammari2025:thm4:m3
- section: Sect. 4.1, proof of Theorem 4
  statement: '$\|\frac{1}{3} R_{A,3}\| < 1$, $C^2$ for $1/7 < \psi_0 < 10/7$'
  claims:
  - alshammari2025:thm4:c2_range
- section: Sect. 4.1, proof of Theorem 4
  statement: '''the third order difference $R_{A,4}$'''
  claims:
  - alshammari2025:thm4:c3_step_order_word
- section: Sect. 4.1, proof of Theorem 4
  statement: '$L_4(a)$ as printed'
  claims:
  - alshammari2025:thm4:L4_symbol
- section: Sect. 4.1, proof of Theorem 4
  statement: '$m^{[4]} = (-4+7\psi_0, 11-14\psi_0, -4+7\psi_0)$'
  claims:
  - alshammari2025:thm4:m4
- section: Sect. 4.1, proof of Theorem 4
  statement: '''also $\|\frac{1}{3} R_{A,3}\| < 1$ for $4/7 < \psi_0 < 1$'' (the $C^3$ step)'
  claims:
  - alshammari2025:thm4:c3_step_scheme_index
- section: Sect. 4.1, proof of Theorem 4
  statement: '''It demonstrates that $R_A$-algorithm is $C^3$'''
  claims:
  - alshammari2025:thm4:c3_range
  - alshammari2025:thm4:c3_grid
- section: Sect. 4.1
  statement: 'basic limit function: support confined to $[-2.5, 2.5]$, like $R_D$ and $R_B$'
  claims:
  - alshammari2025:sect4:support_psi_2o7
  - alshammari2025:sect4:support_psi_3o7
  - alshammari2025:sect4:support_psi_4o7
  - alshammari2025:sect4:support_psi_5o7
  - alshammari2025:sect4:support_psi_6o7
  - alshammari2025:sect1:support_interval
- section: Sect. 4.1
  statement: 'Figure 1: basic limit functions for the five values $\psi_0 = 2/7, 3/7, 4/7, 5/7, 6/7$'
  claims:
  - alshammari2025:sect4:support_psi_2o7
  - alshammari2025:sect4:support_psi_3o7
  - alshammari2025:sect4:support_psi_4o7
  - alshammari2025:sect4:support_psi_5o7
  - alshammari2025:sect4:support_psi_6o7
- section: Sect. 4.1
  statement: Figure 1 'discuss the smoothness' (no smoothness level is stated per curve)
  reason: 'no checkable statement: the caption names five $\psi_0$ values (five rows above) and no smoothness claim; 2/7
    and 3/7 lie outside Theorem 4''s $C^3$ range (they are $C^2$: `thm4:c2_range`)'
- section: Sect. 4.2
  statement: 'aim: $\|g - R_A^\infty g^0\| \le c_g 3^{-4i_0}$ for an appropriate $\psi_0$'
  claims:
  - alshammari2025:thm5:limit_bound_eq5
- section: Sect. 4.2
  statement: '(12) $\hat{g}^i := \{g(n3^{-i})\}$, ''$i \in \mathbb{Z}_+$'''
  reason: definition
- section: Sect. 4.2
  statement: 'Lemma 1 ($\psi_0 = \tau 3^{-i_0}$; ''density $3^{-i}$, as given (4)'')'
  claims:
  - alshammari2025:lemma1:one_step_bound
  - alshammari2025:lemma1:psi_rule_vs_eq13
- section: Sect. 4.2
  statement: 'Lemma 1: ''as given (4)'' (the sampling is (12), not (4))'
  reason: 'not listed: the garbled sentence lets ''as given (4)'' name the rules (4) by which the sampled data are
    refined (the lemma opens with ''$R_A$ ... the proposed refinement algorithm''), a reading the authors can defend;
    read as the sampling it would be (12). Third referee: was recorded as a cross-reference slip without an erratum,
    which the rules do not allow for an unrebuttable slip'
- section: Sect. 4.2, proof of Lemma 1
  statement: '''the case of odd rule'' $3n+1$ and ''similarly done for odd rules'' (a ternary scheme has rules $3n$,
    $3n+1$, $3n+2$)'
  reason: 'the binary wording ''odd'' for a ternary rule: recorded as a location of erratum `sum-rule-classes` (the same
    carried-over binary wording, no second erratum); the one-step rows check the maximum over all three rules
    (`one_step_error` takes the max over every new point)'
- section: Sect. 4.2, proof of Lemma 1
  statement: '(13) $(R_A g)_{3n+1} = (R_D g)_{3n+1} + \frac{\tau}{81} 3^{-2i_0} \mathbb{D}_2(g)_{3n+1}$'
  claims:
  - alshammari2025:lemma1:eq13_level_factor
  - alshammari2025:lemma1:psi_rule_vs_eq13
- section: Sect. 4.2, proof of Lemma 1
  statement: '''Clearly $\mathbb{D}_2(\hat{g}^i)_{3n+1} = O(3^{-2i})$ ... because $g$ is $C^3$ and $g''''$ is bounded'''
  claims:
  - alshammari2025:lemma1:d2_order
- section: Sect. 4.2, proof of Lemma 1
  statement: (14)
  claims:
  - alshammari2025:eq14:perturbation_order
- section: Sect. 4.2, proof of Lemma 1
  statement: '''$|(R_D \hat{g}^i)_{3n+1} - \hat{g}^{i+1}_{3n+1}| = O(3^{-4i})$'' ($R_D$ fourth order, $g \in W^4$)'
  reason: 'holds: $R_D$ reproduces $\Pi_3$ (row `sect1:rd_fourth_order`), so by Taylor''s theorem its one-step error is
    $O(3^{-4i}) \|g^{(4)}\|$'
- section: Sect. 4.2, proof of Lemma 1
  statement: '''Combining this with (6) verifies the claim'''
  reason: 'not a slip: (6) is the decomposition $R_A = R_D + 3^{-2i} \frac{\psi_0}{81} \mathbb{D}_2$ on which (13)-(14)
    rest, so the $R_D$ estimate combined with (6) does give the claim; the conclusion is checked by
    `lemma1:one_step_bound`'
- section: Sect. 4.2
  statement: 'Theorem 5 ($0 \le \psi_0 \le \tau 3^{-i_0}$; $\|R_A^\infty g^0 - g\| \le c_g \tau 3^{-4i_0}$)'
  claims:
  - alshammari2025:thm5:limit_bound
  - alshammari2025:thm5:hypothesis_vs_proof
- section: Sect. 4.2, proof of Theorem 5
  statement: 'telescoping sum $g^i = R_A \hat{g}^{i-1} + \sum_{l=i_0}^{i-2} R_A^{i-l-1}(R_A \hat{g}^l - \hat{g}^{l+1})$'
  reason: 'holds: an algebraic identity (the sum telescopes to $R_A^{i-i_0} \hat{g}^{i_0} - R_A \hat{g}^{i-1}$); no
    computation needed'
- section: Sect. 4.2, proof of Theorem 5
  statement: 'stability $\|R_A^i\|_\infty \le c$ for all $i$'
  reason: 'holds for $\psi_0$ in a compact part of the $C^0$ range $(-25/14, 53/14)$ (`thm4:c0_range`): a convergent
    scheme has bounded powers; uniform in $\psi_0$ near 0 is assumed, not shown, but true by continuity of the
    contraction bound'
- section: Sect. 4.2, proof of Theorem 5
  statement: '$|g_n^i - g(n3^{-i})| \le \dots \le c \sum_{l=i_0}^{i-1} \|R_A \hat{g}^l - \hat{g}^{l+1}\|$'
  reason: 'holds from the telescoping sum and stability (with $c \ge 1$)'
- section: Sect. 4.2, proof of Theorem 5
  statement: '''by assumption $0 \le \psi_0 \le 3^{-2i_0}$ for some $\tau > 0$'''
  claims:
  - alshammari2025:thm5:hypothesis_vs_proof
  - alshammari2025:thm5:limit_bound_eq5
- section: Sect. 4.2, proof of Theorem 5
  statement: '''By the previous lemma ... $\le c_g \tau 3^{-2(i_0+l)}$'''
  claims:
  - alshammari2025:lemma1:one_step_bound
- section: Sect. 4.2, proof of Theorem 5
  statement: 'final sums $\sum_{l=i_0}^{i-1} \dots \le c_g \sum 3^{-2(i_0+l)} \le c_g 3^{-4i_0}$'
  reason: 'holds with generic constants (the geometric sum is $(9/8) 3^{-4i_0}$; $\tau$ and $c$ are absorbed into
    $c_g$), which the paper''s ''$c_g$ ... a constant depending on $g$ and $\tau$'' allows; the passage from grid values
    to the limit function is left implicit (standard); checked end to end by `thm5:limit_bound_eq5`'
- section: Example 1 (Sect. 6)
  statement: '''predicted by Theorem 4.4'' vs ''in Theorem 5'''
  claims:
  - alshammari2025:ex1:theorem_reference
- section: Example 1 (Sect. 6)
  statement: '''theorem 4.3'' (Sect. 5, after (16)), listed with the same erratum'
  reason: 'in Sect. 5 (the shape referee''s half; row `eq16:best_smoothness` quotes it); it is a location of erratum
    `theorem-cross-references`, whose row is `ex1:theorem_reference`'
- section: Example 1 (Sect. 6)
  statement: '$g_1 = x^4$, $g_2 = x^4 \cos x$ sampled on $[0, 1/10]$ with density $3^{-i_0}$ ''for $i = 0, 1, 2, \dots,
    7$'''
  claims:
  - alshammari2025:ex1:level_count
- section: Example 1 (Sect. 6)
  statement: '''$\psi_0 = 3^{-i_0}$ which correspond to $\tau = 1$ in (5)'''
  claims:
  - alshammari2025:ex1:psi0_rule
- section: Example 1 (Sect. 6)
  statement: '''$g_1$ and $g_2$ ... achieve the optimal approximation order of four''; ''consistent with ... Theorem
    5'''
  claims:
  - alshammari2025:table2:orders_g1
  - alshammari2025:table2:orders_g2
- section: Table 2
  statement: 'maximum errors $g_1$, $g_2$ (seven rows)'
  claims:
  - alshammari2025:table2:values_g1
  - alshammari2025:table2:values_g2
- section: Table 2
  statement: 'orders $g_1$, $g_2$ (six entries each)'
  claims:
  - alshammari2025:table2:orders_g1
  - alshammari2025:table2:orders_g2
- section: Sect. 7, Conclusion
  statement: 'fourth-order accuracy with $C^3$ continuity'
  claims:
  - alshammari2025:abstract:c3_with_fourth_order
- section: Sect. 7, Conclusion
  statement: constraints on the tension parameter; shape conditions; numerical scenarios
  reason: summary of Sects. 4-6; shape and Examples 2-6 are the shape referee's
- section: Sect. 4.2, proof of Theorem 5
  statement: '''For any point, $R := \{n3^{-i}: n \in \mathbb{Z}, i \in \mathbb{Z}_+\}$'' (a set named and never used;
    $R$ also names the schemes)'
  reason: 'notation only: the set of triadic points is not used in the proof; no verdict depends on it (second referee)'
- section: Sect. 4.2
  statement: 'Theorem 5: ''where $c_g, \tau > 0$ is a constant depending on $g$ and $\tau$'' ($\tau$ is the hypothesis''
    parameter, not a constant of the bound)'
  reason: 'parameter-name slip: $\tau$ is given, $c_g$ is the constant; the reading used by `thm5:limit_bound` ($c_g$
    independent of $i_0$) is the one the sentence ends with (''independent of $i_0$''); second referee'
