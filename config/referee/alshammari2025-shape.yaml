# Referee file of Alshammari et al. (2025), Section 5 (shape preservation: (15)-(26), Definitions 4-5,
# Lemmas 2-5, Theorems 6-7 and their proofs) and Examples 2-6 (Figures 2-6, Tables 3-5): distinct errata,
# a note for every mismatch row of this half, and the coverage of every displayed line (format: config/README.md).
paper: alshammari2025
errata:
- id: condition-m-not-sufficient
  class: 'false'
  severity: statement
  title: 'Lemma 2 and Theorem 6: with $c$ unrestricted (Definition 4: any $c > 0$), Condition-M neither propagates nor
    gives monotonicity for the $\psi_0$ of (5) below $4/7$'
  locations:
  - 'Lemma 2, (20)'
  - 'Theorem 6'
  - 'proof of Theorem 6'
  - 'Definition 4 ($\psi_0$ ''provided in (5)'', ''where $c > 0$'')'
  statement: Assume that ψ_0 be provided in (5) … where $c > 0$ … If g^{i_0} satisfies the *condition-M*, then for each $i \geq i_0$, $$(Dg^i)_n \geq 3^{-2i} \frac{(1-\psi_0)}{c}
    |(D^3g^i)_n|, \quad \forall n \in \mathbb{Z}. \quad (20)$$ … If g^{i_0} assure the *condition-M*, then we have $(Dg^i)_n
    \geq 0$
  correction: 'Either restrict $\psi_0$ to $[4/7, 1]$ (then $R_A$ preserves monotonicity of every data set,
    `thm6:unconditional_range`, and Condition-M is not needed) or bound the constant $c$ of Definition 4, which the
    paper leaves free. The verdict depends on that quantifier: it is false when $c$ is any $c > 0$ (as printed, and
    the proof''s (21) is written for every $c$) and also when Condition-M is read as ''(19) for some $c > 0$'' (the
    rows'' data fail $Dg \ge 0$ at level 1, so (20) fails there for every $c$); it is not refuted when $c$ is a fixed
    small constant, a hypothesis the paper neither states nor computes: with $D^3 = D(D^2)$ and (4)''s indices a
    numerical LP (floating point, not a proof) finds (20) kept by one step for $c$ up to about 3.55 at $\psi_0 =
    1/20$, 3.99 at $3/20$, 14.8 at $1/2$ and 3.38 at $\psi_0 = 0$, see evidence.'
  evidence: 'Definition 4 takes $\psi_0$ from (5) (any $\tau > 0$) and any $c > 0$. Seeded exact random increasing
    data meeting Condition-M with their smallest $c$ lose (20) and monotonicity after one step at $\psi_0 = 3/20$
    (`thm6:monotone`, `lemma2:eq20`; $c = 289/10$ with $D^3 = D(D^2)$) and $\psi_0 = 1/20$ (`lemma2:induction_step`,
    $c = 1729/20$: one induction step from (20) at level $i$, every natural reading of the undefined $D^3$ -- $D(D^2)
    = D^2(D)$ (they coincide), forward ($g_{n-1}, \dots, g_{n+2}$), centred ($g_{n-2}, \dots, g_{n+2}$) -- in both
    labellings of $g^{i+1}$: that of (4) and that of (17)-(18) (one index later)). The threshold $4/7$ is sharp for
    ''any $c > 0$'' (or ''some $c > 0$''): below it the tap $(7\psi_0-4)/27$ of $m^{[1]}$ (Theorem 4 proof) is
    negative, so a spike ($Dg = \varepsilon$ except one 1, strictly increasing, Condition-M with $c$ large enough)
    loses monotonicity after one step for small $\varepsilon$ (checked exactly at $\psi_0 = 1/2$ and $393/700$ in the
    referee''s scratch). (5) also admits $\tau > 1$ ($\psi_0 > 1$ at $i_0 = 0$); there (19) allows negative $Dg$ (e.g.
    $\psi_0 = 2$, $c = 1$, one unit downward step) and the conclusion already fails at $i = i_0$. The rebuttal
    ''$\psi_0 \le 3^{-2i_0}$'' (Theorem 5''s proof) does not save it: $3/20$ and $1/20$ obey it. On (16) no
    counterexample (`lemma2:induction_step_range16`; also a 2,400-case adversarial search in the scratch; for $n = 3j$
    the step is provable by hand in the labelling of (18) with $D^3 = D(D^2)$: on (16) the rule $3j$ of (18) is a
    nonnegative combination of $Dg_{j-1}, Dg_j, Dg_{j+1}$ with centre weight $\ge 5/9$ and $(D^3 g^{i+1})_{3j} = (D^3
    g^i)_j$, so (20) at $j$ gives (20) at $3j$). Third referee: every counterexample needs a large $c$, and the
    failure is one of the unrestricted constant, not of the idea: with $D^3 = D(D^2)$, (20) reads $\nabla g_n \ge
    \frac{1-\psi_0}{c} |\nabla g_{n+1} - 2 \nabla g_n + \nabla g_{n-1}|$ at every level (the powers of 3 cancel), a
    cone of first differences; a linear program over 15 consecutive differences (scipy, maximising the violation of
    (20) after one step of $m^{[1]}/3$) finds none for $c \le 3.5$ ($\psi_0 = 1/20$), 5.2 ($3/10$), 14.8 ($1/2$), and
    one step keeps $Dg \ge 0$ for every Condition-M sequence for $c \le 4.8$ even at $\psi_0 = 0$. Fourth referee, an
    independent LP (scipy HiGHS, windows of 15 and 25 first differences, Condition-M on the interior of the window
    only, so a relaxation; bisection on $c$): the largest $c$ without a violation of (20) after one step is 3.547
    ($\psi_0 = 1/20$), 3.998 ($3/20$; at $c = 4$ a violation of $1.2 \cdot 10^{-5}$ of the normalised data, so the
    third referee''s ''4.0'' is just too large), 5.254 ($3/10$), 14.801 ($1/2$), 3.377 ($\psi_0 = 0$), the same for
    both windows. Floating-point LPs at five $\psi_0$: numerical evidence, not a proof, and not a ledger row. So the
    authors'' reply ''$c$ is a suitable (small) constant'' names a repair but not a hypothesis the paper states: as
    printed ($c > 0$ free, $\psi_0$ from (5)) both statements are false, and under ''some $c > 0$'' too.'
  claims:
  - alshammari2025:thm6:monotone
  - alshammari2025:lemma2:eq20
  - alshammari2025:lemma2:induction_step
- id: eq17-eq18-index-labels
  class: inconsistent
  severity: notation
  title: (17) and (18) are labelled one index off the rules (4) (and off (22)-(23))
  locations:
  - eq. (17)
  - eq. (18)
  - proof of Lemma 2 (uses (18))
  statement: (DR_B g^i)_{3n} = \frac{2}{9}(Dg^i)_{n-1} + \frac{5}{9}(Dg^i)_n + \frac{2}{9}(Dg^i)_{n+1}
  correction: 'With $g^{i+1}$ indexed as in (4) ($R_B$ tied to (4) by (15)) the printed rules $3n$, $3n+1$, $3n+2$ of
    (17) and (18) hold at $3n-1$, $3n$, $3n+1$: $(DR_B g^i)_{3n} = \frac{1}{9} Dg_{n-1} + \frac{4}{9} Dg_n +
    \frac{4}{9} Dg_{n+1}$, $(DR_B g^i)_{3n+1} = \frac{4}{9} Dg_n + \frac{4}{9} Dg_{n+1} + \frac{1}{9} Dg_{n+2}$,
    $(DR_B g^i)_{3n+2} = \frac{2}{9} Dg_n + \frac{5}{9} Dg_{n+1} + \frac{2}{9} Dg_{n+2}$, and (18) adds $-3^{-2i}
    \frac{1-\psi_0}{81} 21 (D^3 g^i)_{n}$, $(D^3 g^i)_{n+1}$, $(D^3 g^i)_{n+1}$.'
  evidence: 'Exact `proof_step` rows at levels 0..2: every printed rule fails with (4)''s indices (`eq17:rule_*`,
    `eq18:rule_*` under $D(D^2)$, $D^2(D)$, forward, centred) and holds on every sampled exact data set (81 for (17),
    405 for (18); checked, not proven) when $g^{i+1}$ is indexed one place later (`eq17:rule_*_labels18`,
    `eq18:rule_*_labels18`, $D^3 = D(D^2)$); (22) and (23) hold with (4)''s indices (`lemma3:eq22`,
    `lemma4:second_difference_psi`). So (18)''s $D^3$ indices $n$, $n$, $n+1$ are right in (18)''s own labelling (the
    withdrawn row `eq18:d3_term` read them in (4)''s).'
  claims:
  - alshammari2025:eq17:rule_3n
  - alshammari2025:eq17:rule_3n1
  - alshammari2025:eq17:rule_3n2
  - alshammari2025:eq18:rule_3n
  - alshammari2025:eq18:rule_3n1
  - alshammari2025:eq18:rule_3n2
- id: lemma2-d3-refinement
  class: 'false'
  severity: proof
  title: 'Lemma 2 proof: the refinement relations of $D^3$ (factor 7, the $3j+1$ line, the $49/3$ and $-28/3$ bound)
    are wrong or do not follow from (18)'
  locations:
  - 'proof of Lemma 2, case $3j$, first and second line'
  - 'proof of Lemma 2, case $3j+1$, first line and bound'
  - 'proof of Lemma 2, case $3j+2$, bound'
  statement: (D^3g^{i+1})_{3j} = 7 \cdot 3^{2(i+1)} ((Dg^{i+1})_{3j-1} - 2(Dg^{i+1})_{3j} + (Dg^{i+1})_{3j+1}) …
    = 7(D^3 g^i)_j … |(D^3 g^{i+1})_{3j+1}| \leq 7|(D^3 g^i)_j| … |(D^3 g^{i+1})_{3j+2}| \leq \frac{49}{3} |(D^3
    g^i)_j| + \frac{-28}{3} |(D^3 g^i)_{j+1}|
  correction: 'In (18)''s labelling with $D^3 = D(D^2)$: $(D^3 g^{i+1})_{3j} = 3^{2(i+1)} ((Dg^{i+1})_{3j-1} -
    2(Dg^{i+1})_{3j} + (Dg^{i+1})_{3j+1}) = (D^3 g^i)_j$; $(D^3 g^{i+1})_{3j+1} = \frac{7-7\psi_0}{3} (D^3 g^i)_j +
    \frac{7\psi_0-4}{3} (D^3 g^i)_{j+1}$; $(D^3 g^{i+1})_{3j+2} = \frac{7\psi_0-4}{3} (D^3 g^i)_j +
    \frac{7-7\psi_0}{3} (D^3 g^i)_{j+1}$ (the taps of $m^{[3]}$).'
  evidence: '`proof_step` rows under every natural reading of the undefined $D^3$ -- $D(D^2) = D^2(D)$ (they
    coincide), forward ($g_{n-1}, \dots, g_{n+2}$), centred ($g_{n-2}, \dots, g_{n+2}$) -- in both labellings of
    $g^{i+1}$: that of (4) and that of (17)-(18) (one index later): the factor-7 identity and its expansion fail under
    all eight (`lemma2:proof_3j_identity`, `lemma2:proof_3j_expansion`); the $49/3$, $-28/3$ bound has a right side
    that is negative for $|D^3_{j+1}| > \frac{7}{4} |D^3_j|$ and fails under all eight (`lemma2:proof_3j2_bound`). The
    case-$3j+1$ line and its bound hold only under readings in which (18) -- which the proof says they follow from --
    fails (forward with (4)''s indices, centred in (18)''s labelling: the match rows `lemma2:proof_3j1_expansion`,
    `_bound`); under every reading in which (18) holds ($D(D^2) = D^2(D)$ in (18)''s labelling) both are false
    (`lemma2:proof_3j1_expansion_from18`, `_bound_from18`: (18) as an assumption). So no single reading makes (18),
    the case-$3j$ bound (`eq21:lemma2_3j_bound`: $D(D^2)$ in (18)''s labelling, or centred) and the case-$3j+1$ lines
    hold together: the derivation is invalid under every reading, not only loose.'
  claims:
  - alshammari2025:lemma2:proof_3j_identity
  - alshammari2025:lemma2:proof_3j_expansion
  - alshammari2025:lemma2:proof_3j1_expansion_from18
  - alshammari2025:lemma2:proof_3j1_bound_from18
  - alshammari2025:lemma2:proof_3j2_bound
- id: lemma2-eq21-c-scaling
  class: 'false'
  severity: proof
  title: '(21) and its $3j+1$ analogue: the $D^3$ term of (18) is not multiplied by $1/c$, so the inequalities fail
    for large $c$'
  locations:
  - 'proof of Lemma 2, (21)'
  - 'proof of Lemma 2, case $3j+1$, inequality'
  statement: (Dg^{i+1})_{3j} - 3^{-2(i+1)} \frac{1 - \psi_0}{c} |(D^3 g^{i+1})_{3j}| &\geq \frac{2}{9} ((Dg^i)_{j-1}
    - 3^{-2i} \frac{1 - \psi_0}{c} |(D^3 g^i)_{j-1}|)
  correction: 'From (18): $(Dg^{i+1})_{3j} - 3^{-2(i+1)} \frac{1-\psi_0}{c} |D^3 g^{i+1}_{3j}| = \sum_k w_k
    (Dg^i)_{j+k} - 3^{-2i} (1-\psi_0) [\frac{21}{81} (D^3 g^i)_j + \frac{1}{9c} |D^3 g^{i+1}_{3j}|]$; the first
    bracket term does not scale with $1/c$, so (21) holds only if $\frac{21}{81} (D^3 g^i)_j \le \frac{1}{c} (\sum_k
    w_k |D^3 g^i_{j+k}| - |D^3 g^{i+1}_{3j}|/9)$, a condition on $c$ the proof does not impose.'
  evidence: '`eq21:inequality_3j` and `lemma2:proof_3j1_inequality` fail for $c = 10$ (and $1/10$ under the centred
    reading) under every natural reading of the undefined $D^3$ -- $D(D^2) = D^2(D)$ (they coincide), forward
    ($g_{n-1}, \dots, g_{n+2}$), centred ($g_{n-2}, \dots, g_{n+2}$) -- in both labellings of $g^{i+1}$: that of (4)
    and that of (17)-(18) (one index later) (exact random data, $\psi_0$ in (5)).'
  claims:
  - alshammari2025:eq21:inequality_3j
  - alshammari2025:lemma2:proof_3j1_inequality
- id: lemma2-last-line-index
  class: typo
  severity: notation
  title: 'Lemma 2 proof, case $3j+2$: the conclusion carries the index $3j+1$'
  locations:
  - proof of Lemma 2, last line
  statement: (Dg^{i+1})_{3j+2} - 3^{-2(i+1)} \frac{1-\psi_0}{c} |(D^3g^{i+1})_{3j+1}| \geq 0.
  correction: '$(Dg^{i+1})_{3j+2} - 3^{-2(i+1)} \frac{1-\psi_0}{c} |(D^3 g^{i+1})_{3j+2}| \ge 0$'
  evidence: 'The case is $n = 3j+2$ of (20); the row `lemma2:proof_last_line_index` (`printed_label`) records it. The
    printed line itself holds under the induction hypothesis on every sampled exact data set in every reading
    (`lemma2:proof_last_line`, 270 samples per reading; checked, not proven).'
  claims:
  - alshammari2025:lemma2:proof_last_line_index
- id: induction-hypothesis-range
  class: typo
  severity: notation
  title: 'Lemma 2 and Theorem 7 proofs: the induction hypothesis is assumed for $i > i_0$ instead of $i \ge i_0$'
  locations:
  - proof of Lemma 2, induction set-up
  - proof of Theorem 7, induction set-up
  statement: Under the assumption that (20) is satisfied for $i > i_0$ … supposing the inequality (26) holds for the
    case $i > i_0$
  correction: 'for $i \ge i_0$ (in both proofs)'
  evidence: 'Both proofs verify the base case $i_0$ and claim (20) / (26) for every $i \ge i_0$; a step assumed only
    for $i > i_0$ never reaches $i_0+1$. Rows `lemma2:induction_range`, `thm7:induction_range` (`printed_label`). The
    same slip in the two parallel proofs is listed as one erratum (as `thm7-case-labels` lists three headings).'
  claims:
  - alshammari2025:lemma2:induction_range
  - alshammari2025:thm7:induction_range
- id: lemma3-level-index
  class: typo
  severity: notation
  title: 'Lemma 3 (22): $R_B$ acts on $g^{i+1}$ instead of $g^i$'
  locations:
  - Lemma 3, (22), all three rules
  statement: (D^2R_B g^{i+1})_{3n} = \frac{1}{3}(D^2g^i)_{n-1}
  correction: '$(D^2 R_B g^i)_{3n} = \frac{1}{3} (D^2 g^i)_{n-1} + \dots$ ($R_B g^i$ is the level-$(i+1)$ sequence)'
  evidence: 'The right sides are level-$i$ differences; with $g^i$ in place of $g^{i+1}$ the three rules hold exactly
    with (4)''s indices (`lemma3:eq22`). Row `lemma3:index_level`.'
  claims:
  - alshammari2025:lemma3:index_level
- id: lemma5-false
  class: 'false'
  severity: statement
  title: 'Lemma 5 (24) is false: one step multiplies $\nabla D^3$ by the taps of $m^{[4]}/3$, none of them 0 or
    $-161/27$ on (16)'
  locations:
  - Lemma 5, (24)
  - proof of Lemma 5, last display
  - Theorem 7 proof (uses it)
  statement: \nabla(D^3 g^{i+1})_{3n} = -\frac{161}{27} \nabla(D^3 g^i)_{n+1}, \\ \nabla(D^3 g^{i+1})_{3n+1} = 0,
    \\ \nabla(D^3 g^{i+1})_{3n+2} = 0.
  correction: '$\nabla(D^3 g^{i+1}) = 3^{-(i+1)} D^4 g^{i+1}$ is refined by $m^{[4]}/3$: on the three residues it is
    $(7\psi_0-4)/3$, $(11-14\psi_0)/3$, $(7\psi_0-4)/3$ times $\nabla(D^3 g^i)$ (with $D^3 = D(D^2)$ and (4)''s
    indices e.g. $\nabla(D^3 g^{i+1})_{3n+2} = \frac{7\psi_0-4}{3} \nabla(D^3 g^i)_{n+1}$). Two residues vanish only
    at $\psi_0 = 4/7$ ($R_A(4/7)$ is the cubic B-spline), the end of (16) it excludes.'
  evidence: '`lemma5:zeros` (exact fourth differences of a refined random sequence, $\psi_0 = 5/7$: no residue
    vanishes) and `lemma5:eq24_first` (`proof_step`, every natural reading of the undefined $D^3$ -- $D(D^2) = D^2(D)$
    (they coincide), forward ($g_{n-1}, \dots, g_{n+2}$), centred ($g_{n-2}, \dots, g_{n+2}$) -- in both labellings of
    $g^{i+1}$: that of (4) and that of (17)-(18) (one index later): $-161/27$ fails in all eight).'
  claims:
  - alshammari2025:lemma5:zeros
  - alshammari2025:lemma5:eq24_first
- id: lemma5-proof-lines
  class: 'false'
  severity: proof
  title: 'Lemma 5 proof: the first two displayed lines do not hold'
  locations:
  - proof of Lemma 5, first and second line
  statement: 3^{-(i+1)} \nabla(D^3 g^{i+1})_{3n} &= \frac{7}{3} ((D^2 g^{i+1})_{3n-1} - 2(D^2 g^{i+1})_{3n} + (D^2
    g^{i+1})_{3n+1}) \\ &= \frac{-7}{9} 3^{-i} \nabla(D^3 g^i)_{n+1} - 3^{-i} \frac{(1-\psi_0)}{81} (98 \nabla(D^3
    g^i)_{n+1})
  correction: '$3^{-(i+1)} \nabla(D^3 g^{i+1})_n = \Delta(D^2 g^{i+1})_{n-1}$ ($D^3 = D(D^2)$, $\nabla$ of (1)); with
    (23) this is a tap of $m^{[4]}/3$ times $3^{-(i+1)} \nabla(D^3 g^i)$, see `lemma5-false`.'
  evidence: '`lemma5:proof_line1` and `lemma5:proof_line2` fail under every natural reading of the undefined $D^3$ --
    $D(D^2) = D^2(D)$ (they coincide), forward ($g_{n-1}, \dots, g_{n+2}$), centred ($g_{n-2}, \dots, g_{n+2}$) -- in
    both labellings of $g^{i+1}$: that of (4) and that of (17)-(18) (one index later).'
  claims:
  - alshammari2025:lemma5:proof_line1
  - alshammari2025:lemma5:proof_line2
- id: lemma5-proof-arithmetic
  class: typo
  severity: proof
  title: 'Lemma 5 proof: $-7/9 - 98/81$ is $-161/81$, not $-161/27$ (and the $3^{-i}$ and $\psi_0$ are dropped)'
  locations:
  - proof of Lemma 5, last step
  statement: '&= -\frac{161}{27} \nabla(D^3 g^i)_{n+1},'
  correction: 'At $\psi_0 = 0$ the middle line gives $-\frac{161}{81} 3^{-i} \nabla(D^3 g^i)_{n+1}$; in general
    $-\frac{63 + 98(1-\psi_0)}{81} 3^{-i}$.'
  evidence: '`lemma5:proof_arithmetic`: exact, $i = 0$, $\psi_0 = 0$: $-161/81 \ne -161/27$.'
  claims:
  - alshammari2025:lemma5:proof_arithmetic
- id: thm7-condition-a-superfluous
  class: understated
  severity: statement
  title: 'Theorem 7: on (16) $R_A$ preserves convexity of all convex data; Condition-A is not needed'
  locations:
  - Theorem 7
  - Sect. 5.2 ('under a moderate restriction')
  - Definition 5
  statement: Let R_A be the refinement rule in (4) with ψ_0 in (16). Assume that the initial sequence, denoted by g^{i_0}
    be attached to $3^{-i_0}\mathbb{Z}$, and satisfies the given *Condition-A*.
  correction: 'For $4/7 \le \psi_0 \le 1$, $R_A$ preserves the convexity of every convex data set (no Condition-A).'
  evidence: 'The second divided-difference mask $m^{[2]}/9 = (7\psi_0-4, 3, 6, 17-14\psi_0, 6, 3, 7\psi_0-4)/81$ is
    nonnegative for $4/7 \le \psi_0 \le 17/14$ (`thm7:needs_condition_a` on a grid of $[4/7, 1)$); the theorem itself
    holds (`thm7:convex`).'
  claims:
  - alshammari2025:thm7:needs_condition_a
- id: thm7-eq25-eq26-scaling
  class: inconsistent
  severity: proof
  title: 'Condition-A (25) carries $3^{-2i_0}$, the induction hypothesis (26) $3^{-i}$: (25) does not give (26) at
    $i_0 \ge 1$'
  locations:
  - 'Definition 5, (25)'
  - 'proof of Theorem 7, (26) and ''As assumed, the initial sequence $g^{i_0}$ clearly meets (26)'''
  statement: (D^2 g^{i_0})_n \geq 3^{-2i_0} \frac{1-\psi_0}{c} |\nabla(D^3 g^{i_0})_{n+1}| … (D^2 g^i)_n \geq \frac{1-\psi_0}{c}
    3^{-i} |\nabla(D^3 g^i)_{n+1}|
  correction: 'Either (25) with $3^{-i_0}$ or (26) with $3^{-2i}$ (one scaling in both); as printed they agree only
    for $i_0 = 0$.'
  evidence: '`thm7:eq25_implies_eq26`: convex data meeting (25) with their smallest $c$ violate (26) at the same level
    for $i_0 = 2$ (exact).'
  claims:
  - alshammari2025:thm7:eq25_implies_eq26
- id: thm7-case-inequalities
  class: 'false'
  severity: proof
  title: 'Theorem 7 proof: the case inequalities for 3n and 3n+1 do not hold'
  locations:
  - 'proof of Theorem 7, case $3i$ (both displays)'
  - 'proof of Theorem 7, case $3i+1$ (both displays)'
  statement: (D^2 g^{i+1})_{3n} - \frac{1-\psi_0}{c} 3^{-(i+1)} |\nabla(D^3 g^{i+1})_{3n+1}| &\geq \frac{1}{3} (D^2
    g^i)_{n-1} + \frac{1}{3} (D^2 g^i)_n + \frac{1}{3} (D^2 g^i)_{n+1}
  correction: 'The $\psi_0$-term of (23), $-3^{-i} \frac{1-\psi_0}{27} 21 \nabla(D^3 g^i)_{n+1}$, is not multiplied by
    $1/c$ and cannot be absorbed by the induction hypothesis for every $c$; the second displays of the cases $3n$ and
    $3n+1$ also drop the $3^{-(i+1)}$ on the left. The case-$3n-1$ lines hold on all 972 sampled exact data sets under
    $D(D^2) = D^2(D)$ with (4)''s indices (`thm7:proof_case_3n_minus_1_a`/`_b`, checked on samples, not proven; both
    fail in the labelling of (18), and the first also under the forward reading).'
  evidence: '`proof_step` rows, $\psi_0$ in (16), $c$ in 1/10 .. 1000, exact random data, every natural reading of the
    undefined $D^3$ -- $D(D^2) = D^2(D)$ (they coincide), forward ($g_{n-1}, \dots, g_{n+2}$), centred ($g_{n-2},
    \dots, g_{n+2}$) -- in both labellings of $g^{i+1}$: that of (4) and that of (17)-(18) (one index later):
    `thm7:proof_case_3n_a`, `thm7:proof_case_3n_b`, `thm7:proof_case_3n_plus_1_a`, `thm7:proof_case_3n_plus_1_b` fail
    under all eight.'
  claims:
  - alshammari2025:thm7:proof_case_3n_a
  - alshammari2025:thm7:proof_case_3n_b
  - alshammari2025:thm7:proof_case_3n_plus_1_a
  - alshammari2025:thm7:proof_case_3n_plus_1_b
- id: thm7-case-labels
  class: typo
  severity: notation
  title: 'Theorem 7 proof: the cases are called $3i-1$, $3i$, $3i+1$ ($i$ is the level) for the indices $3n-1$, $3n$,
    $3n+1$'
  locations:
  - proof of Theorem 7, three case headings
  statement: we consider the case of $3i - 1$ … Next consider the case $3i$ … Next consider the case $3i + 1$
  correction: 'the cases $3n-1$, $3n$, $3n+1$'
  evidence: 'Row `thm7:proof_case_labels` (`printed_label` against the indices of the displayed lines).'
  claims:
  - alshammari2025:thm7:proof_case_labels
- id: fig3-psi0
  class: inconsistent
  severity: value
  title: 'Example 3 says $\psi_0 = 5/7$, the caption of Figure 3 says $6/7$'
  locations:
  - Example 3
  - Figure 3 caption
  statement: fixed parameter value $\psi_0 = \frac{5}{7}$ … Figure 3. Discontinuous function with R_A -algorithm
    at $\psi_0 = 6/7$
  correction: 'one value in both places (the figure cannot be re-read; both values keep the data monotone:
    `ex3:no_oscillation_psi_5o7`, `_6o7`)'
  evidence: '`fig3:psi0_text_vs_caption`; the curves for $5/7$ and $6/7$ differ (`fig3.json`).'
  claims:
  - alshammari2025:fig3:psi0_text_vs_caption
- id: fig4-c0-label
  class: understated
  severity: value
  title: 'Figure 4 labels $\psi_0 = -1/5$ ''$C^0$''; $R_A(-1/5)$ is $C^1$'
  locations:
  - 'Figure 4 caption, panel (a)'
  - 'Example 4 (''When $\psi_0$ is set from $C^0$ continuity'')'
  statement: Comparison of curves for different smoothness levels C^0 , C^1 , C^2 , C^3 corresponding to $\psi_0
    = -\frac{1}{5}, 0, 1, \frac{5}{7}$
  correction: '$R_A(-1/5)$ is exactly $C^1$ (certified $C^1$ by the exact norm test, not $C^2$): panel (a) shows the
    same level as panel (b)'
  evidence: '`fig4:label_psi_m1o5` (exact smoothness). $-1/5$ lies outside the $C^1$ range $-1/14 < \psi_0 < 13/7$ of
    Theorem 4''s proof, but that range is only a sufficient condition; the caption presents the levels as exact
    (panels (b)-(d) are exact: `fig4:label_psi_0`, `_1`, `_5o7`).'
  claims:
  - alshammari2025:fig4:label_psi_m1o5
- id: fig6-psi0-count
  class: inconsistent
  severity: notation
  title: 'Figure 6''s caption lists five $\psi_0$ values (with $2/7$), the text four'
  locations:
  - Example 6
  - Figure 6 caption
  statement: $\psi_0 = \frac{3}{7}, \frac{4}{7}, \frac{5}{7}, \frac{6}{7}$ … Limit functions for $\psi_0 = \frac{6}{7},
    \frac{5}{7}, \frac{4}{7}, \frac{3}{7}, \frac{2}{7}$
  correction: 'the same list in both (Figure 5 and Example 5 agree: `fig5:psi0_caption_vs_text`)'
  evidence: '`fig6:psi0_caption_vs_text`.'
  claims:
  - alshammari2025:fig6:psi0_caption_vs_text
- id: ex5-difference-count
  class: typo
  severity: notation
  title: Example 5 prints 11 first differences of 11 data (there are 10)
  locations:
  - 'Example 5, list of $Dg$'
  statement: $Dg_n^{i_0} = \{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0, 0\}$
  correction: '$\{0.0113, 0.030, 0.072, 0.15, 0.23, 0.21, 0.20, 0.09, 0, 0\}$'
  evidence: 'Entries 1-10 agree to their digits (`ex5:difference_1` .. `_10`); entry 11 has no counterpart
    (`ex5:difference_11`).'
  claims:
  - alshammari2025:ex5:difference_11
- id: ex5-not-strictly-monotone
  class: 'false'
  severity: value
  title: 'Example 5: the data of Table 3 are not strictly monotone (1.0, 1.0, 1.0)'
  locations:
  - Example 5
  - Table 3
  statement: Based on the monotone data set given in Table 3, the initial data is strictly monotone
  correction: 'the data are monotone (nondecreasing), not strictly: the last three values are equal'
  evidence: '`ex5:strictly_monotone`: the first differences end 0, 0.'
  claims:
  - alshammari2025:ex5:strictly_monotone
- id: ex5-condition-m
  class: 'false'
  severity: value
  title: 'Example 5: the data of Table 3 do not fulfil Condition-M for any $c > 0$'
  locations:
  - Example 5
  statement: and therefore fulfills Condition M for the refinement process
  correction: 'Condition-M fails: at $n = 9$ ($x = 4$, between the equal values 1.0, 1.0) $Dg_n = 0$ while $D^3 g_n =
    g_{10} - 3g_9 + 3g_8 - g_7 = 0.09 \ne 0$, so no $c > 0$ gives (19) for $\psi_0 < 1$ (every $\psi_0$ of Example 5).
    Monotonicity of the limits still holds (`ex5:monotone_psi_*`).'
  evidence: '`ex5:condition_m`, exact, with $D^3 = D(D^2)$ -- the reading under which (18), where $D^3$ first appears,
    holds. Under the forward or centred reading the flat indices need $g_{11}$, $g_{12}$ beyond Table 3; with a
    constant extension Condition-M then fails at the left end instead ($Dg_0 = 0$, forward $D^3 g_0 = 0.0074$); only
    an extension chosen to fit (e.g. the unrounded logistic tail) would rescue it -- not the printed data.'
  claims:
  - alshammari2025:ex5:condition_m
- id: ex6-second-differences
  class: typo
  severity: value
  title: 'Example 6: the printed list of second differences is not that of the data (9 entries for 7 differences;
    only entry 2 agrees)'
  locations:
  - 'Example 6, list of $D^2 g$'
  - 'Example 6, ''strictly positive except at the central point'''
  statement: The second order differences of the data are $D^2g_n^{i_0} = \{29.34, 5.33, 1.44, 0.72, 0, 0.72, 1.44,
    5.33, 29.34\}$
  correction: '$\Delta g$ (1) of Table 5: $\{38.34, 5.33, 1.16, 0.56, 1.16, 5.33, 38.34\}$ (7 values, all positive;
    the centre is 0.56, not 0)'
  evidence: 'One defect, not eight: no whole-list reading gives the printed list -- not a shift (5.33 sits at
    positions 2 and 8 of the printed list, 2 and 6 of the true one), not a scaling (printed/true = 0.77, 1, 1.24, 1.29
    for entries 1-4; $h^{-2} = 4$ with $h = 1/2$ gives 153.36, 21.32, 4.64, 2.24), not the first differences (45.11,
    6.77, 1.44, 0.28: only entry 3 agrees). The list has one entry per node (9) with a central 0; no difference of the
    data reproduces it. The count (9 for 7) is part of this defect, not a second one: unlike Example 5 (entries 1-10
    right, one extra entry: `ex5-difference-count`) only entry 2 agrees, so the printed list is one wrong list. The
    sentence ''strictly positive except at the central point'' only restates that list (true centre $0.56 > 0$). Rows
    `ex6:difference_1` .. `_9` (entry 2 matches).'
  claims:
  - alshammari2025:ex6:difference_1
  - alshammari2025:ex6:difference_3
  - alshammari2025:ex6:difference_4
  - alshammari2025:ex6:difference_5
  - alshammari2025:ex6:difference_6
  - alshammari2025:ex6:difference_7
  - alshammari2025:ex6:difference_8
  - alshammari2025:ex6:difference_9
- id: ex6-convex-outside-16
  class: 'false'
  severity: value
  title: 'Example 6 / Figure 6: for $\psi_0 = 3/7$ (text) and $2/7$ (caption) the limit of the Table 5 data is not
    convex'
  locations:
  - Example 6
  - Figure 6 caption
  statement: 'with the choice of tension parameter as $\psi_0 = \frac{3}{7}, \frac{4}{7}, \frac{5}{7}, \frac{6}{7}$, then This result shows that the proposed refinement algorithm R_A maintain the convexity of initial data. … Figure 6. Convexity preservation: Limit functions for $\psi_0 = \frac{6}{7}, \frac{5}{7}, \frac{4}{7}, \frac{3}{7}, \frac{2}{7}$ (a)'
  correction: 'convexity is kept for $\psi_0 = 4/7$, $5/7$, $6/7$ (`ex6:convex_psi_4o7` .. `_6o7`), not for $3/7$ or
    $2/7$, which lie outside (16) where Theorem 7 applies'
  evidence: 'Exact second derivative of the limit (`fig6.json`): negative somewhere for $\psi_0 = 3/7$ (minimum
    $-188/25$) and $2/7$.'
  claims:
  - alshammari2025:ex6:convex_psi_2o7
  - alshammari2025:ex6:convex_psi_3o7
notes:
  alshammari2025:thm6:monotone:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)); Condition-M (19) with $\psi_0$ of (5) and $c > 0$'
    hypothesis: 'yes: the quotes now carry ''Assume that $\psi_0$ be provided in (5)'', ''where $c > 0$'' and ''with
      $R_A$ -algorithm in (4)'''
    rebuttal: 'Section 5 recommends (16) (''a reasonable range''), so $\psi_0$ in (16) was meant; on (16) the
      statements hold'
    outcome: 'fails as stated: Definition 4 and Theorem 6 take $\psi_0$ from (5) (any $\tau > 0$), and Theorem 7 --
      unlike Theorem 6 -- names (16) explicitly; the counterexample $\psi_0 = 3/20$ ($\tau = 3/20$, $i_0 = 0$) is
      admissible. Verdict stands (false, statement); the (16) case is recorded as holding (`thm6:unconditional_range`,
      `lemma2:induction_step_range16`). Third referee, the rebuttal ''$c$ is a suitable (small) constant'': it is
      supported numerically, not proven -- with $D^3 = D(D^2)$ the counterexamples need large $c$ ($289/10$ at $\psi_0
      = 3/20$, $1729/20$ at $1/20$), and a floating-point LP over 15 first differences finds no violation of (20)
      after one step for $c \le 3.5$ ($\psi_0 = 1/20$), 3.99 ($3/20$) -- but the paper states no bound on $c$
      (Definition 4: ''where $c > 0$''), so as printed the statement is false; the erratum now names both repairs
      (bound $c$, or $\psi_0$ in (16)). Fourth referee: read existentially (''(19) for some $c > 0$'') the statement
      is false too -- the rows'' data lose $Dg \ge 0$ at level 1, where (20) fails for every $c$ -- so only an
      unstated bound on $c$ saves it; the LP thresholds are recomputed in the erratum (3.998, not 4.0, at $\psi_0 =
      3/20$)'
  alshammari2025:lemma2:eq20:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)); Condition-M (19) with $\psi_0$ of (5) and $c > 0$'
    hypothesis: 'yes: the quotes now carry ''Assume that $\psi_0$ be provided in (5)'', ''where $c > 0$'' and ''with
      $R_A$ -algorithm in (4)'''
    rebuttal: 'Section 5 recommends (16) (''a reasonable range''), so $\psi_0$ in (16) was meant; on (16) the
      statements hold'
    outcome: 'fails as stated: Definition 4 and Theorem 6 take $\psi_0$ from (5) (any $\tau > 0$), and Theorem 7 --
      unlike Theorem 6 -- names (16) explicitly; the counterexample $\psi_0 = 3/20$ ($\tau = 3/20$, $i_0 = 0$) is
      admissible. Verdict stands (false, statement); the (16) case is recorded as holding (`thm6:unconditional_range`,
      `lemma2:induction_step_range16`). Third referee, the rebuttal ''$c$ is a suitable (small) constant'': it is
      supported numerically, not proven -- with $D^3 = D(D^2)$ the counterexamples need large $c$ ($289/10$ at $\psi_0
      = 3/20$, $1729/20$ at $1/20$), and a floating-point LP over 15 first differences finds no violation of (20)
      after one step for $c \le 3.5$ ($\psi_0 = 1/20$), 3.99 ($3/20$) -- but the paper states no bound on $c$
      (Definition 4: ''where $c > 0$''), so as printed the statement is false; the erratum now names both repairs
      (bound $c$, or $\psi_0$ in (16)). Fourth referee: read existentially (''(19) for some $c > 0$'') the statement
      is false too -- the rows'' data lose $Dg \ge 0$ at level 1, where (20) fails for every $c$ -- so only an
      unstated bound on $c$ saves it; the LP thresholds are recomputed in the erratum (3.998, not 4.0, at $\psi_0 =
      3/20$)'
  alshammari2025:lemma2:induction_step:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes: Definition 4''s ''$\psi_0$ be provided in (5)'' and ''$c > 0$'' are in the quote'
    rebuttal: the induction step is only needed on (16)
    outcome: 'fails: the lemma is stated for (5); at $\psi_0 = 1/20$ the step breaks under all eight readings; on (16)
      no sample breaks it (separate match row `lemma2:induction_step_range16`, 243 exact samples per reading; checked,
      not proven). Third referee, the rebuttal ''$c$ is a suitable (small) constant'': it is supported numerically,
      not proven -- with $D^3 = D(D^2)$ the counterexamples need large $c$ ($289/10$ at $\psi_0 = 3/20$, $1729/20$ at
      $1/20$), and a floating-point LP over 15 first differences finds no violation of (20) after one step for $c \le
      3.5$ ($\psi_0 = 1/20$), 3.99 ($3/20$) -- but the paper states no bound on $c$ (Definition 4: ''where $c > 0$''),
      so as printed the statement is false; the erratum now names both repairs (bound $c$, or $\psi_0$ in (16)).
      Fourth referee: read existentially (''(19) for some $c > 0$'') the statement is false too -- the rows'' data
      lose $Dg \ge 0$ at level 1, where (20) fails for every $c$ -- so only an unstated bound on $c$ saves it; the LP
      thresholds are recomputed in the erratum (3.998, not 4.0, at $\psi_0 = 3/20$)'
  alshammari2025:eq17:rule_3n:
    definition: '$D$ of (2); $g^{i+1}$ indexed by the rules (4); $R_B$ tied to (4) by (15) ($R_A = R_B - \dots$, $B =
      R_A(1)$)'
    hypothesis: the rows test the rules with (4)'s indices, which (15) fixes
    rebuttal: (17) is 'recalled' for the B-spline, whose indexing is a free choice
    outcome: 'partly succeeds: with $g^{i+1}$ indexed one place later every rule holds (rows `*_labels18`, match); but
      (15) and (18) use $R_B$ and $R_A$ with the indices of (4), and (22)-(23) hold only with (4)''s indices -- two
      conventions in one section: reclassified inconsistent (was typo for (18) only). Second referee: the index shift
      is confirmed independently (fractions; every printed rule holds one index lower in (4)''s labelling, whose point
      $3n$ is the one at $x = n 3^{-i}$ of Sect. 2, so the (18) labelling also contradicts the grid of Sect. 2);
      severity raised from proof to statement: (17) and (18) are relations asserted in the text (''$R_B$ -algorithm
      satisfies the following relations'', ''we can now find the following identities''), outside any proof. Third
      referee: severity lowered from statement to notation -- each printed rule of (17)-(18) holds in its own
      labelling on every sampled exact data set (rows `*_labels18`: 81 samples for (17), 405 for (18); checked, not
      proven), so no asserted relation is false; what disagrees is the index convention of two displays, a label
      defect of the kind of `lemma3-level-index`; the failures of the proof that uses (18) are errata of their own
      (`lemma2-d3-refinement`, `lemma2-eq21-c-scaling`)'
  alshammari2025:eq17:rule_3n1:
    definition: '$D$ of (2); $g^{i+1}$ indexed by the rules (4); $R_B$ tied to (4) by (15) ($R_A = R_B - \dots$, $B =
      R_A(1)$)'
    hypothesis: the rows test the rules with (4)'s indices, which (15) fixes
    rebuttal: (17) is 'recalled' for the B-spline, whose indexing is a free choice
    outcome: 'partly succeeds: with $g^{i+1}$ indexed one place later every rule holds (rows `*_labels18`, match); but
      (15) and (18) use $R_B$ and $R_A$ with the indices of (4), and (22)-(23) hold only with (4)''s indices -- two
      conventions in one section: reclassified inconsistent (was typo for (18) only). Second referee: the index shift
      is confirmed independently (fractions; every printed rule holds one index lower in (4)''s labelling, whose point
      $3n$ is the one at $x = n 3^{-i}$ of Sect. 2, so the (18) labelling also contradicts the grid of Sect. 2);
      severity raised from proof to statement: (17) and (18) are relations asserted in the text (''$R_B$ -algorithm
      satisfies the following relations'', ''we can now find the following identities''), outside any proof. Third
      referee: severity lowered from statement to notation -- each printed rule of (17)-(18) holds in its own
      labelling on every sampled exact data set (rows `*_labels18`: 81 samples for (17), 405 for (18); checked, not
      proven), so no asserted relation is false; what disagrees is the index convention of two displays, a label
      defect of the kind of `lemma3-level-index`; the failures of the proof that uses (18) are errata of their own
      (`lemma2-d3-refinement`, `lemma2-eq21-c-scaling`)'
  alshammari2025:eq17:rule_3n2:
    definition: '$D$ of (2); $g^{i+1}$ indexed by the rules (4); $R_B$ tied to (4) by (15) ($R_A = R_B - \dots$, $B =
      R_A(1)$)'
    hypothesis: the rows test the rules with (4)'s indices, which (15) fixes
    rebuttal: (17) is 'recalled' for the B-spline, whose indexing is a free choice
    outcome: 'partly succeeds: with $g^{i+1}$ indexed one place later every rule holds (rows `*_labels18`, match); but
      (15) and (18) use $R_B$ and $R_A$ with the indices of (4), and (22)-(23) hold only with (4)''s indices -- two
      conventions in one section: reclassified inconsistent (was typo for (18) only). Second referee: the index shift
      is confirmed independently (fractions; every printed rule holds one index lower in (4)''s labelling, whose point
      $3n$ is the one at $x = n 3^{-i}$ of Sect. 2, so the (18) labelling also contradicts the grid of Sect. 2);
      severity raised from proof to statement: (17) and (18) are relations asserted in the text (''$R_B$ -algorithm
      satisfies the following relations'', ''we can now find the following identities''), outside any proof. Third
      referee: severity lowered from statement to notation -- each printed rule of (17)-(18) holds in its own
      labelling on every sampled exact data set (rows `*_labels18`: 81 samples for (17), 405 for (18); checked, not
      proven), so no asserted relation is false; what disagrees is the index convention of two displays, a label
      defect of the kind of `lemma3-level-index`; the failures of the proof that uses (18) are errata of their own
      (`lemma2-d3-refinement`, `lemma2-eq21-c-scaling`)'
  alshammari2025:eq18:rule_3n:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes: the rule is quoted with its $D^3$ term'
    rebuttal: '(18) follows (17)''s labelling, and there its $D^3$ indices $n$, $n$, $n+1$ are right'
    outcome: 'succeeds against the withdrawn row `eq18:d3_term` (which read (18)''s $D^3$ index in (4)''s labelling:
      withdrawn); fails against (4): no reading of $D^3$ gives the printed rules with (4)''s indices. Merged with (17)
      into one inconsistent erratum (severity statement: (18) is asserted in the text, outside any proof). Third
      referee: severity lowered from statement to notation -- each printed rule of (17)-(18) holds in its own
      labelling on every sampled exact data set (rows `*_labels18`: 81 samples for (17), 405 for (18); checked, not
      proven), so no asserted relation is false; what disagrees is the index convention of two displays, a label
      defect of the kind of `lemma3-level-index`; the failures of the proof that uses (18) are errata of their own
      (`lemma2-d3-refinement`, `lemma2-eq21-c-scaling`)'
  alshammari2025:eq18:rule_3n1:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes: the rule is quoted with its $D^3$ term'
    rebuttal: '(18) follows (17)''s labelling, and there its $D^3$ indices $n$, $n$, $n+1$ are right'
    outcome: 'succeeds against the withdrawn row `eq18:d3_term` (which read (18)''s $D^3$ index in (4)''s labelling:
      withdrawn); fails against (4): no reading of $D^3$ gives the printed rules with (4)''s indices. Merged with (17)
      into one inconsistent erratum (severity statement: (18) is asserted in the text, outside any proof). Third
      referee: severity lowered from statement to notation -- each printed rule of (17)-(18) holds in its own
      labelling on every sampled exact data set (rows `*_labels18`: 81 samples for (17), 405 for (18); checked, not
      proven), so no asserted relation is false; what disagrees is the index convention of two displays, a label
      defect of the kind of `lemma3-level-index`; the failures of the proof that uses (18) are errata of their own
      (`lemma2-d3-refinement`, `lemma2-eq21-c-scaling`)'
  alshammari2025:eq18:rule_3n2:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes: the rule is quoted with its $D^3$ term'
    rebuttal: '(18) follows (17)''s labelling, and there its $D^3$ indices $n$, $n$, $n+1$ are right'
    outcome: 'succeeds against the withdrawn row `eq18:d3_term` (which read (18)''s $D^3$ index in (4)''s labelling:
      withdrawn); fails against (4): no reading of $D^3$ gives the printed rules with (4)''s indices. Merged with (17)
      into one inconsistent erratum (severity statement: (18) is asserted in the text, outside any proof). Third
      referee: severity lowered from statement to notation -- each printed rule of (17)-(18) holds in its own
      labelling on every sampled exact data set (rows `*_labels18`: 81 samples for (17), 405 for (18); checked, not
      proven), so no asserted relation is false; what disagrees is the index convention of two displays, a label
      defect of the kind of `lemma3-level-index`; the failures of the proof that uses (18) are errata of their own
      (`lemma2-d3-refinement`, `lemma2-eq21-c-scaling`)'
  alshammari2025:lemma2:proof_3j_identity:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes (proof lines, no further hypothesis; $\psi_0$ of (5) incl. (16))'
    rebuttal: '$D^3$ is ours to define; the 7 may be part of the definition of $D^3$ at level $i+1$'
    outcome: 'fails: a $D^3$ scaled by 7 at every level gives $(D^3 g^{i+1})_{3j} = (D^3 g^i)_j$ again, never 7 times
      it; the $49/3$, $-28/3$ bound has a right side that can be negative for any reading. Verdict stands'
  alshammari2025:lemma2:proof_3j_expansion:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes (proof lines, no further hypothesis; $\psi_0$ of (5) incl. (16))'
    rebuttal: '$D^3$ is ours to define; the 7 may be part of the definition of $D^3$ at level $i+1$'
    outcome: 'fails: a $D^3$ scaled by 7 at every level gives $(D^3 g^{i+1})_{3j} = (D^3 g^i)_j$ again, never 7 times
      it; the $49/3$, $-28/3$ bound has a right side that can be negative for any reading. Verdict stands'
  alshammari2025:lemma2:proof_3j2_bound:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes (proof lines, no further hypothesis; $\psi_0$ of (5) incl. (16))'
    rebuttal: '$D^3$ is ours to define; the 7 may be part of the definition of $D^3$ at level $i+1$'
    outcome: 'fails: a $D^3$ scaled by 7 at every level gives $(D^3 g^{i+1})_{3j} = (D^3 g^i)_j$ again, never 7 times
      it; the $49/3$, $-28/3$ bound has a right side that can be negative for any reading. Verdict stands'
  alshammari2025:lemma2:proof_3j1_expansion_from18:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)), each with the three rules of (18) as an assumption (the line is
      derived ''from ... the identities in (18)'')'
    hypothesis: 'yes: the quote carries ''From the discussion above and the identities in (18), it follows that'''
    rebuttal: '$D^3$ is undefined; the line holds under the forward reading with (4)''s indices (row
      `lemma2:proof_3j1_expansion`, match), so it is not false'
    outcome: 'fails: the reading is not fitted -- every reading is tried and (18) is only the premise the proof itself
      cites; under the readings where the line holds (18) fails, under the only readings where (18) holds ($D(D^2) =
      D^2(D)$, (18)''s labelling) the line fails. The step does not follow from (18) under any reading: false, proof;
      part of `lemma2-d3-refinement` (a $D^3$ refinement relation of the same proof)'
  alshammari2025:lemma2:proof_3j1_bound_from18:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)), each with the three rules of (18) as an assumption'
    hypothesis: 'yes: the quote carries ''From the discussion above and the identities in (18), it follows that'''
    rebuttal: 'the bound holds under the forward reading with (4)''s indices and the centred reading in (18)''s
      labelling (row `lemma2:proof_3j1_bound`, match)'
    outcome: 'fails: under those readings (18) fails; where (18) holds $(D^3 g^{i+1})_{3j+1} = \frac{7-7\psi_0}{3}
      (D^3 g^i)_j + \frac{7\psi_0-4}{3} (D^3 g^i)_{j+1}$ is not bounded by $7 |(D^3 g^i)_j|$. Same defect as the
      expansion row (one erratum)'
  alshammari2025:eq21:inequality_3j:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)); $c > 0$ of Definition 4'
    hypothesis: 'yes: $c$ ranges over 1/10 .. 1000 as Definition 4 allows any $c > 0$'
    rebuttal: '$c$ may be chosen small enough'
    outcome: 'fails: Lemma 2 and (21) are stated for the $c$ of Condition-M, any $c > 0$, and the proof imposes no
      bound on $c$; for $c = 10$ (and even $c = 1/10$ under one reading) the inequality fails. Verdict stands'
  alshammari2025:lemma2:proof_3j1_inequality:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)); $c > 0$ of Definition 4'
    hypothesis: 'yes: $c$ ranges over 1/10 .. 1000 as Definition 4 allows any $c > 0$'
    rebuttal: '$c$ may be chosen small enough'
    outcome: 'fails: Lemma 2 and (21) are stated for the $c$ of Condition-M, any $c > 0$, and the proof imposes no
      bound on $c$; for $c = 10$ (and even $c = 1/10$ under one reading) the inequality fails. Verdict stands'
  alshammari2025:lemma2:proof_last_line_index:
    definition: 'the case $n = 3j+2$ of (20)'
    hypothesis: not needed (a label)
    rebuttal: the printed line is still true
    outcome: 'true (`lemma2:proof_last_line` matches), but it is not the inequality the case must prove: index slip
      (typo, notation)'
  alshammari2025:lemma2:induction_range:
    definition: 'the induction of the proof (base case $i_0$, (20)/(26) claimed for $i \ge i_0$)'
    hypothesis: not needed (a label)
    rebuttal: '''$i > i_0$'' is read as ''some $i$ already reached'', a harmless slip'
    outcome: 'a slip, but as printed the step from $i_0$ to $i_0+1$ is not assumed: typo, notation (one erratum for
      both proofs)'
  alshammari2025:thm7:induction_range:
    definition: 'the induction of the proof (base case $i_0$, (20)/(26) claimed for $i \ge i_0$)'
    hypothesis: not needed (a label)
    rebuttal: '''$i > i_0$'' is read as ''some $i$ already reached'', a harmless slip'
    outcome: 'a slip, but as printed the step from $i_0$ to $i_0+1$ is not assumed: typo, notation (one erratum for
      both proofs)'
  alshammari2025:lemma3:index_level:
    definition: '$R_B g^i$ is the level-$(i+1)$ data ((15), (17))'
    hypothesis: not needed (a label)
    rebuttal: '$g^{i+1}$ may be read as the data on which $R_B$ acts at step $i+1$'
    outcome: 'fails: the right sides are $(D^2 g^i)$, so $R_B$ acts on $g^i$; a misprint (typo, notation)'
  alshammari2025:lemma5:zeros:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes: the quote names ''the refinement algorithm given in (4)''; no $\psi_0$ restriction is stated'
    rebuttal: 'Lemma 5 is meant on (16) with $\psi_0$ of (5)'
    outcome: 'fails on (16) too: the factors $(7\psi_0-4)/3$, $(11-14\psi_0)/3$ vanish only at $\psi_0 = 4/7$ and
      $11/14$, and $-161/27$ is never a factor for $\psi_0$ in (16); verdict stands (false, statement). Second
      referee, recomputed independently (fractions, (4)''s labelling, $D^3 = D(D^2)$): $\nabla(D^3 g^{i+1})_{3n+r} =
      t_r/3 \, \nabla(D^3 g^i)_{n+1}$ with $t = (7\psi_0-4, 11-14\psi_0, 7\psi_0-4)$ (all $1/3$ at $\psi_0 = 5/7$);
      zeros at both $3n+1$ and $3n+2$ would need $11-14\psi_0 = 7\psi_0-4 = 0$ (the same pair in (18)''s labelling),
      so (24) fails for every $\psi_0$; the first relation alone holds only at $\psi_0 = -125/63$, outside (5)'
  alshammari2025:lemma5:eq24_first:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes: the quote names ''the refinement algorithm given in (4)''; no $\psi_0$ restriction is stated'
    rebuttal: 'Lemma 5 is meant on (16) with $\psi_0$ of (5)'
    outcome: 'fails on (16) too: the factors $(7\psi_0-4)/3$, $(11-14\psi_0)/3$ vanish only at $\psi_0 = 4/7$ and
      $11/14$, and $-161/27$ is never a factor for $\psi_0$ in (16); verdict stands (false, statement). Second
      referee, recomputed independently (fractions, (4)''s labelling, $D^3 = D(D^2)$): $\nabla(D^3 g^{i+1})_{3n+r} =
      t_r/3 \, \nabla(D^3 g^i)_{n+1}$ with $t = (7\psi_0-4, 11-14\psi_0, 7\psi_0-4)$ (all $1/3$ at $\psi_0 = 5/7$);
      zeros at both $3n+1$ and $3n+2$ would need $11-14\psi_0 = 7\psi_0-4 = 0$ (the same pair in (18)''s labelling),
      so (24) fails for every $\psi_0$; the first relation alone holds only at $\psi_0 = -125/63$, outside (5)'
  alshammari2025:lemma5:proof_line1:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes: a proof line, no further hypothesis'
    rebuttal: 'the lines use the scaling of the paper''s own $D^3$'
    outcome: fails under all eight readings; verdict stands
  alshammari2025:lemma5:proof_line2:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18))'
    hypothesis: 'yes: a proof line, no further hypothesis'
    rebuttal: 'the lines use the scaling of the paper''s own $D^3$'
    outcome: fails under all eight readings; verdict stands
  alshammari2025:lemma5:proof_arithmetic:
    definition: plain arithmetic of the displayed line
    hypothesis: yes (no hypothesis)
    rebuttal: 'at $\psi_0 = 0$ the constants are meant'
    outcome: 'fails even at $\psi_0 = 0$: $-7/9 - 98/81 = -161/81$; typo (27 for 81) plus dropped factors'
  alshammari2025:thm7:needs_condition_a:
    definition: '$\Delta$ of (1), $D^2$ of (2); the second divided-difference mask $m^{[2]}$ (Theorem 4 proof)'
    hypothesis: 'yes: the quote carries ''with $\psi_0$ in (16)'' and Condition-A'
    rebuttal: Theorem 7 is true; a superfluous hypothesis is not an error
    outcome: 'succeeds in part: the theorem is true (`thm7:convex` match), so the class is understated, not false; the
      paper presents the restriction as needed (''under a moderate restriction''), so the understatement stands'
  alshammari2025:thm7:eq25_implies_eq26:
    definition: '(25) and (26) as printed; $D^3 = D(D^2)$ of (18), $\nabla$ of (1)'
    hypothesis: 'yes: Condition-A''s $3^{-2i_0}$ and (26)''s $3^{-i}$ are both quoted'
    rebuttal: 'at the start $i = i_0 = 0$ the two coincide'
    outcome: 'fails for $i_0 \ge 1$, which (25) allows (grid $3^{-i_0} \mathbb{Z}$); the two places disagree:
      inconsistent'
  alshammari2025:thm7:proof_case_3n_a:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)); $c > 0$ of Definition 5'
    hypothesis: 'yes: $\psi_0$ in (16) as Theorem 7 states, $c$ over 1/10 .. 1000'
    rebuttal: the lines hold under the induction hypothesis
    outcome: the first displays are claimed for all data (the hypothesis enters only in the next sentence) and fail
      for all eight readings; verdict stands
  alshammari2025:thm7:proof_case_3n_b:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)); $c > 0$ of Definition 5'
    hypothesis: 'yes: $\psi_0$ in (16) as Theorem 7 states, $c$ over 1/10 .. 1000'
    rebuttal: the lines hold under the induction hypothesis
    outcome: the first displays are claimed for all data (the hypothesis enters only in the next sentence) and fail
      for all eight readings; verdict stands
  alshammari2025:thm7:proof_case_3n_plus_1_a:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)); $c > 0$ of Definition 5'
    hypothesis: 'yes: $\psi_0$ in (16) as Theorem 7 states, $c$ over 1/10 .. 1000'
    rebuttal: the lines hold under the induction hypothesis
    outcome: the first displays are claimed for all data (the hypothesis enters only in the next sentence) and fail
      for all eight readings; verdict stands
  alshammari2025:thm7:proof_case_3n_plus_1_b:
    definition: '$D$, $D^2$ of (2), $\nabla$ of (1); $D^3$ undefined: every reading tried ($D(D^2) = D^2(D)$, forward,
      centred) in both labellings ((4) and (17)-(18)); $c > 0$ of Definition 5'
    hypothesis: 'yes: $\psi_0$ in (16) as Theorem 7 states, $c$ over 1/10 .. 1000'
    rebuttal: the lines hold under the induction hypothesis
    outcome: the first displays are claimed for all data (the hypothesis enters only in the next sentence) and fail
      for all eight readings; verdict stands
  alshammari2025:thm7:proof_case_labels:
    definition: '$i$ is the level (2); the displayed cases are $3n-1$, $3n$, $3n+1$'
    hypothesis: not needed (a label)
    rebuttal: a harmless slip
    outcome: a slip, recorded as typo/notation
  alshammari2025:fig3:psi0_text_vs_caption:
    definition: the text and caption of Example 3
    hypothesis: no hypothesis is involved here
    rebuttal: the figure was drawn for both
    outcome: 'the two places still name different values: inconsistent, value'
  alshammari2025:fig4:label_psi_m1o5:
    definition: '$C^m$ of Definition 2; exact smoothness by the exact norm test (certificate) and the spectral bound'
    hypothesis: 'the caption names the level ''$C^0$'' for $\psi_0 = -1/5$'
    rebuttal: '$C^0$ is true ($C^1$ implies $C^0$) and Theorem 4 gives $C^1$ only for $\psi_0 > -1/14$'
    outcome: 'the statement holds, but strictly more ($C^1$) holds and the caption presents the level as exact:
      understated (was mismatch by equality of levels)'
  alshammari2025:fig6:psi0_caption_vs_text:
    definition: the text and caption of Example 6
    hypothesis: not needed (a count)
    rebuttal: '$2/7$ is an extra illustration'
    outcome: 'the text names four values and claims convexity for them; the caption adds a fifth whose limit is
      not convex: inconsistent, notation'
  alshammari2025:ex5:difference_11:
    definition: '$\nabla g_n$ of (1) (unscaled: Table 3 is on the integers)'
    hypothesis: no hypothesis is involved here
    rebuttal: the list is padded to the length of the data
    outcome: '11 entries for 10 differences; entries 1-10 agree: a count misprint (typo, notation)'
  alshammari2025:ex5:strictly_monotone:
    definition: 'strictly monotone: $\nabla g_n > 0$ for all $n$'
    hypothesis: no hypothesis is involved here
    rebuttal: the underlying function is strictly monotone; the 1.0 are rounded
    outcome: the quote is about 'the initial data', the printed values, which repeat 1.0 three times; verdict stands
      (false, value)
  alshammari2025:ex5:condition_m:
    definition: '(19) with $D^3 = D(D^2)$, the reading under which (18) holds; $c > 0$'
    hypothesis: 'yes: the quote now carries (19) and ''where $c > 0$'''
    rebuttal: '$D^3$ undefined; under the forward reading the flat indices have no $D^3$ inside Table 3'
    outcome: 'fails: with the data of Table 3 alone the $D(D^2)$ reading gives $Dg_9 = 0$, $D^3 g_9 = 0.09$; the
      forward/centred readings need data beyond Table 3, and the constant extension fails at the left end; verdict
      stands'
  alshammari2025:ex6:difference_1:
    definition: '$\Delta g_n$ of (1) ($D^2$ of (2) needs a grid $3^{-i_0} \mathbb{Z}$; Table 5 is on $0.5
      \mathbb{Z}$)'
    hypothesis: 'no hypothesis: printed values of the data'
    rebuttal: 'the list is the whole list misaligned or scaled (e.g. by $h^{-2}$, $h = 1/2$)'
    outcome: 'fails: no shift, no common scale factor and not the first differences reproduce it; one erratum for
      the eight entries (counted once, not eight times)'
  alshammari2025:ex6:difference_3:
    definition: '$\Delta g_n$ of (1) ($D^2$ of (2) needs a grid $3^{-i_0} \mathbb{Z}$; Table 5 is on $0.5
      \mathbb{Z}$)'
    hypothesis: 'no hypothesis: printed values of the data'
    rebuttal: 'the list is the whole list misaligned or scaled (e.g. by $h^{-2}$, $h = 1/2$)'
    outcome: 'fails: no shift, no common scale factor and not the first differences reproduce it; one erratum for
      the eight entries (counted once, not eight times)'
  alshammari2025:ex6:difference_4:
    definition: '$\Delta g_n$ of (1) ($D^2$ of (2) needs a grid $3^{-i_0} \mathbb{Z}$; Table 5 is on $0.5
      \mathbb{Z}$)'
    hypothesis: 'no hypothesis: printed values of the data'
    rebuttal: 'the list is the whole list misaligned or scaled (e.g. by $h^{-2}$, $h = 1/2$)'
    outcome: 'fails: no shift, no common scale factor and not the first differences reproduce it; one erratum for
      the eight entries (counted once, not eight times)'
  alshammari2025:ex6:difference_5:
    definition: '$\Delta g_n$ of (1) ($D^2$ of (2) needs a grid $3^{-i_0} \mathbb{Z}$; Table 5 is on $0.5
      \mathbb{Z}$)'
    hypothesis: 'no hypothesis: printed values of the data'
    rebuttal: 'the list is the whole list misaligned or scaled (e.g. by $h^{-2}$, $h = 1/2$)'
    outcome: 'fails: no shift, no common scale factor and not the first differences reproduce it; one erratum for
      the eight entries (counted once, not eight times)'
  alshammari2025:ex6:difference_6:
    definition: '$\Delta g_n$ of (1) ($D^2$ of (2) needs a grid $3^{-i_0} \mathbb{Z}$; Table 5 is on $0.5
      \mathbb{Z}$)'
    hypothesis: 'no hypothesis: printed values of the data'
    rebuttal: 'the list is the whole list misaligned or scaled (e.g. by $h^{-2}$, $h = 1/2$)'
    outcome: 'fails: no shift, no common scale factor and not the first differences reproduce it; one erratum for
      the eight entries (counted once, not eight times)'
  alshammari2025:ex6:difference_7:
    definition: '$\Delta g_n$ of (1) ($D^2$ of (2) needs a grid $3^{-i_0} \mathbb{Z}$; Table 5 is on $0.5
      \mathbb{Z}$)'
    hypothesis: 'no hypothesis: printed values of the data'
    rebuttal: 'the list is the whole list misaligned or scaled (e.g. by $h^{-2}$, $h = 1/2$)'
    outcome: 'fails: no shift, no common scale factor and not the first differences reproduce it; one erratum for
      the eight entries (counted once, not eight times)'
  alshammari2025:ex6:difference_8:
    definition: '$\Delta g_n$ of (1) ($D^2$ of (2) needs a grid $3^{-i_0} \mathbb{Z}$; Table 5 is on $0.5
      \mathbb{Z}$)'
    hypothesis: 'no hypothesis: printed values of the data'
    rebuttal: 'the list is the whole list misaligned or scaled (e.g. by $h^{-2}$, $h = 1/2$)'
    outcome: 'fails: no shift, no common scale factor and not the first differences reproduce it; one erratum for
      the eight entries (counted once, not eight times)'
  alshammari2025:ex6:difference_9:
    definition: '$\Delta g_n$ of (1) ($D^2$ of (2) needs a grid $3^{-i_0} \mathbb{Z}$; Table 5 is on $0.5
      \mathbb{Z}$)'
    hypothesis: 'no hypothesis: printed values of the data'
    rebuttal: 'the list is the whole list misaligned or scaled (e.g. by $h^{-2}$, $h = 1/2$)'
    outcome: 'fails: no shift, no common scale factor and not the first differences reproduce it; one erratum for
      the eight entries (counted once, not eight times)'
  alshammari2025:ex6:convex_psi_2o7:
    definition: 'convexity of the limit: nonnegative exact second derivative (`fig6`)'
    hypothesis: 'the quote (text) names $3/7$; the caption names $2/7$'
    rebuttal: these values lie outside (16), where Theorem 7 is not claimed
    outcome: the example nevertheless claims convexity for them ('maintain the convexity') and shows them; verdict
      stands (false, value)
  alshammari2025:ex6:convex_psi_3o7:
    definition: 'convexity of the limit: nonnegative exact second derivative (`fig6`)'
    hypothesis: 'the quote (text) names $3/7$; the caption names $2/7$'
    rebuttal: these values lie outside (16), where Theorem 7 is not claimed
    outcome: the example nevertheless claims convexity for them ('maintain the convexity') and shows them; verdict
      stands (false, value)
coverage:
- section: Sect. 5
  statement: '(15) $R_A g^i := R_B g^i - 3^{-2i-4}(1 - \psi_0) D_2(g^i)$'
  claims:
  - alshammari2025:eq15:rb_minus_d2
- section: Sect. 5
  statement: '(15) printed mask $B$ (11 entries, three $13/27$) equals $R_A(1)$; Remark 1 / Table 1 print 10 entries'
  claims:
  - alshammari2025:sect5:b_mask_is_psi1
  - alshammari2025:table1:psi1_row
- section: Sect. 5
  statement: '''$R_B$ denotes the cubic B-spline associated with the mask'' $B$'
  claims:
  - alshammari2025:table1:psi1_is_cubic_bspline
- section: Sect. 5
  statement: '''If $\psi_0 = 0$, the proposed algorithm becomes the four-point refinement algorithm'''
  claims:
  - alshammari2025:table1:psi0_is_rd
  - alshammari2025:ex2:psi0_zero_rd
- section: Sect. 5
  statement: '''The interpolatory nature ... artifacts (such as self-intersection)'''
  reason: 'not checkable: informal remark on interpolatory schemes'
- section: Sect. 5
  statement: '(16) $4/7 < \psi_0 < 1$ ''provide the best smoothness'''
  claims:
  - alshammari2025:eq16:best_smoothness
  - alshammari2025:thm4:c3_range
- section: Sect. 5
  statement: 'after (16): ''as given in theorem 4.3'' (no Theorem 4.3; Theorem 4 meant)'
  reason: 'recorded under the accuracy referee''s erratum `alshammari2025:theorem-cross-references`, which lists this
    location (row `ex1:theorem_reference`); no second row so that one defect stays one erratum'
- section: Sect. 5.1
  statement: '''we prove that if ... $(Dg^i)_n \ge 0$ ... then $(Dg^{i+1})_n \ge 0$'' under a mild assumption'
  claims:
  - alshammari2025:thm6:monotone
  - alshammari2025:thm6:unconditional_range
- section: Sect. 5.1, (17)
  statement: '$(DR_B g^i)_{3n}$ rule'
  claims:
  - alshammari2025:eq17:rule_3n
  - alshammari2025:eq17:rule_3n_labels18
- section: Sect. 5.1, (17)
  statement: '$(DR_B g^i)_{3n+1}$ rule'
  claims:
  - alshammari2025:eq17:rule_3n1
  - alshammari2025:eq17:rule_3n1_labels18
- section: Sect. 5.1, (17)
  statement: '$(DR_B g^i)_{3n+2}$ rule'
  claims:
  - alshammari2025:eq17:rule_3n2
  - alshammari2025:eq17:rule_3n2_labels18
- section: Sect. 5.1, (17)
  statement: 'the three rules as one mask; ''$R_B$-algorithm preserves monotonicity'''
  claims:
  - alshammari2025:eq17:rb_difference_rules
  - alshammari2025:sect1:rb_shape
- section: Sect. 5.1, (18)
  statement: '$(Dg^{i+1})_{3n}$ rule with its $D^3$ term'
  claims:
  - alshammari2025:eq18:rule_3n
  - alshammari2025:eq18:rule_3n_labels18
- section: Sect. 5.1, (18)
  statement: '$(Dg^{i+1})_{3n+1}$ rule with its $D^3$ term'
  claims:
  - alshammari2025:eq18:rule_3n1
  - alshammari2025:eq18:rule_3n1_labels18
- section: Sect. 5.1, (18)
  statement: '$(Dg^{i+1})_{3n+2}$ rule with its $D^3$ term'
  claims:
  - alshammari2025:eq18:rule_3n2
  - alshammari2025:eq18:rule_3n2_labels18
- section: Sect. 5.1, (18)
  statement: 'factor and index of the $D^3$ term (former row `eq18:d3_term`)'
  reason: 'withdrawn: it read (18)''s $D^3$ index in the labelling of (4) while (18)''s own labelling is that of (17),
    where the printed indices $n$, $n$, $n+1$ are right; replaced by `eq18:rule_*` (with (4)''s indices) and
    `eq18:rule_*_labels18` (with (18)''s)'
- section: Definition 4
  statement: 'Condition-M (19) with $\psi_0$ of (5) and $c > 0$'
  claims:
  - alshammari2025:lemma2:eq20
  - alshammari2025:ex5:condition_m
- section: Lemma 2
  statement: '(20) for each $i \ge i_0$ under Condition-M'
  claims:
  - alshammari2025:lemma2:eq20
  - alshammari2025:lemma2:induction_step
  - alshammari2025:lemma2:induction_step_range16
- section: Lemma 2 proof
  statement: '''(20) is accurate for $i_0$'' (the hypothesis) and the induction set-up'
  reason: 'not checkable beyond (20): restates the hypothesis'
- section: Lemma 2 proof
  statement: '''Under the assumption that (20) is satisfied for $i > i_0$'' (range of the induction hypothesis)'
  claims:
  - alshammari2025:lemma2:induction_range
- section: Theorem 7 proof
  statement: '''supposing the inequality (26) holds for the case $i > i_0$'' (range of the induction hypothesis)'
  claims:
  - alshammari2025:thm7:induction_range
- section: Lemma 2 proof
  statement: 'target line $(Dg^{i+1})_n \ge 3^{-2(i+1)} \frac{1-\psi_0}{c} |(D^3 g^{i+1})_n|$'
  claims:
  - alshammari2025:lemma2:induction_step
  - alshammari2025:lemma2:induction_step_range16
- section: Lemma 2 proof
  statement: '$(D^3 g^{i+1})_{3j} = 7 \cdot 3^{2(i+1)}((Dg^{i+1})_{3j-1} - 2(Dg^{i+1})_{3j} + (Dg^{i+1})_{3j+1})$'
  claims:
  - alshammari2025:lemma2:proof_3j_identity
- section: Lemma 2 proof
  statement: '$= 7(D^3 g^i)_j - \frac{1-\psi_0}{9} \cdot 7(21 - 42 + 21)(D^3 g^i)_j$'
  claims:
  - alshammari2025:lemma2:proof_3j_expansion
- section: Lemma 2 proof
  statement: '$|(D^3 g^{i+1})_{3j}| \le 7|(D^3 g^i)_j|$'
  claims:
  - alshammari2025:eq21:lemma2_3j_bound
- section: Lemma 2 proof
  statement: '(21) the case $3j$ inequality'
  claims:
  - alshammari2025:eq21:inequality_3j
- section: Lemma 2 proof
  statement: '''The induction hypothesis for $i$ ensures that the last term does not take negative values'''
  reason: 'follows from (20) at level $i$ once (21) holds; (21) is the failing step (`eq21:inequality_3j`)'
- section: Lemma 2 proof
  statement: '$(D^3 g^{i+1})_{3j+1} = (D^3 g^i)_j - \frac{1-\psi_0}{9} \cdot 7(21 - 42 + 21)(D^3 g^i)_j$'
  claims:
  - alshammari2025:lemma2:proof_3j1_expansion
  - alshammari2025:lemma2:proof_3j1_expansion_from18
- section: Lemma 2 proof
  statement: '$|(D^3 g^{i+1})_{3j+1}| \le 7|(D^3 g^i)_j|$'
  claims:
  - alshammari2025:lemma2:proof_3j1_bound
  - alshammari2025:lemma2:proof_3j1_bound_from18
- section: Lemma 2 proof
  statement: 'the case $3j+1$ inequality ($1/9$, $4/9$, $4/9$)'
  claims:
  - alshammari2025:lemma2:proof_3j1_inequality
- section: Lemma 2 proof
  statement: '$|(D^3 g^{i+1})_{3j+2}| \le \frac{49}{3} |(D^3 g^i)_j| + \frac{-28}{3} |(D^3 g^i)_{j+1}|$'
  claims:
  - alshammari2025:lemma2:proof_3j2_bound
- section: Lemma 2 proof
  statement: 'last line $(Dg^{i+1})_{3j+2} - 3^{-2(i+1)} \frac{1-\psi_0}{c} |(D^3g^{i+1})_{3j+1}| \ge 0$'
  claims:
  - alshammari2025:lemma2:proof_last_line
- section: Lemma 2 proof
  statement: 'index $3j+1$ in the last line where $3j+2$ is meant'
  claims:
  - alshammari2025:lemma2:proof_last_line_index
- section: Theorem 6
  statement: 'Condition-M $\Rightarrow (Dg^i)_n \ge 0$ for $i \ge i_0$; ''$R_A$ maintains monotonicity'''
  claims:
  - alshammari2025:thm6:monotone
  - alshammari2025:thm6:unconditional_range
- section: Theorem 6 proof
  statement: '$(Dg^{i+1})_n \ge 3^{-2(i+1)} \frac{1-\psi_0}{c} |(D^3 g^{i+1})_n|$ by Lemma 2, hence $\ge 0$'
  claims:
  - alshammari2025:lemma2:induction_step
- section: Sect. 5.2
  statement: 'notation $\nabla g_n^i$, $\Delta g_n^i$ (repeats (1))'
  reason: a definition (used by every row of Sect. 5.2)
- section: Sect. 5.2
  statement: '''convexity preservation property under a moderate restriction'''
  claims:
  - alshammari2025:thm7:needs_condition_a
- section: Lemma 3
  statement: '(22) the three rules of $D^2 R_B$'
  claims:
  - alshammari2025:lemma3:eq22
- section: Lemma 3
  statement: '''$D^2R_B g^{i+1}$'' where $R_B$ acts on $g^i$'
  claims:
  - alshammari2025:lemma3:index_level
- section: Lemma 4
  statement: '(23) rules $3n$ (with the $\psi_0$ term $3^{-i} \frac{1-\psi_0}{27} 21 \nabla(D^3 g^i)_{n+1}$), $3n+1$,
    $3n+2$'
  claims:
  - alshammari2025:lemma4:second_difference_psi
- section: Lemma 5
  statement: '(24) first relation $\nabla(D^3 g^{i+1})_{3n} = -\frac{161}{27} \nabla(D^3 g^i)_{n+1}$'
  claims:
  - alshammari2025:lemma5:eq24_first
- section: Lemma 5
  statement: '(24) zeros at $3n+1$ and $3n+2$'
  claims:
  - alshammari2025:lemma5:zeros
- section: Lemma 5 proof
  statement: '$3^{-(i+1)} \nabla(D^3 g^{i+1})_{3n} = \frac{7}{3} (\Delta D^2 g^{i+1})_{3n}$'
  claims:
  - alshammari2025:lemma5:proof_line1
- section: Lemma 5 proof
  statement: '$= -\frac{7}{9} 3^{-i} \nabla(D^3 g^i)_{n+1} - 3^{-i} \frac{1-\psi_0}{81} (98 \nabla(D^3 g^i)_{n+1})$'
  claims:
  - alshammari2025:lemma5:proof_line2
- section: Lemma 5 proof
  statement: '$= -\frac{161}{27} \nabla(D^3 g^i)_{n+1}$'
  claims:
  - alshammari2025:lemma5:proof_arithmetic
- section: Lemma 5 proof
  statement: '$3^{-(i+1)} \nabla(D^3 g^{i+1})_{3n+1} = 0$ and $3^{-(i+1)} \nabla(D^3 g^{i+1})_{3n+2} = 0$ (''derived
    analogously'')'
  claims:
  - alshammari2025:lemma5:zeros
- section: Definition 5
  statement: 'Condition-A (25) with $3^{-2i_0}$'
  claims:
  - alshammari2025:ex6:condition_a
  - alshammari2025:thm7:eq25_implies_eq26
- section: Theorem 7
  statement: '$\psi_0$ in (16), Condition-A $\Rightarrow (\Delta g^i)_n \ge 0$ for $i > i_0$'
  claims:
  - alshammari2025:thm7:convex
  - alshammari2025:thm7:needs_condition_a
- section: Theorem 7 proof
  statement: '(26) for all $i \ge i_0$ (scaling $3^{-i}$ against (25)''s $3^{-2i_0}$)'
  claims:
  - alshammari2025:eq26:induction
  - alshammari2025:eq26:induction_step
  - alshammari2025:thm7:eq25_implies_eq26
- section: Theorem 7 proof
  statement: '''As assumed, the initial sequence $g^{i_0}$ clearly meets (26)'''
  claims:
  - alshammari2025:thm7:eq25_implies_eq26
- section: Theorem 7 proof
  statement: 'case labels $3i-1$, $3i$, $3i+1$ (for $3n-1$, $3n$, $3n+1$)'
  claims:
  - alshammari2025:thm7:proof_case_labels
- section: Theorem 7 proof
  statement: 'case $3n-1$, first display (with the factor $161/27$ of Lemma 5)'
  claims:
  - alshammari2025:thm7:proof_case_3n_minus_1_a
- section: Theorem 7 proof
  statement: 'case $3n-1$, second display'
  claims:
  - alshammari2025:thm7:proof_case_3n_minus_1_b
- section: Theorem 7 proof
  statement: 'case $3n$, first display'
  claims:
  - alshammari2025:thm7:proof_case_3n_a
- section: Theorem 7 proof
  statement: 'case $3n$, second display (no $3^{-(i+1)}$ on the left)'
  claims:
  - alshammari2025:thm7:proof_case_3n_b
- section: Theorem 7 proof
  statement: 'case $3n+1$, first display'
  claims:
  - alshammari2025:thm7:proof_case_3n_plus_1_a
- section: Theorem 7 proof
  statement: 'case $3n+1$, second display'
  claims:
  - alshammari2025:thm7:proof_case_3n_plus_1_b
- section: Theorem 7 proof
  statement: '''the final term is non-negative ... induction hypothesis for $i$'' (three times)'
  reason: 'follows from (26) at level $i$ once the displayed inequalities hold; those are the rows above'
- section: Sect. 6
  statement: 'intro: dotted initial curve, ''□'' control points, solid refined curves'
  reason: 'not checkable: figure conventions'
- section: Example 2
  statement: '$\psi_0 = 0$ gives $R_D$'
  claims:
  - alshammari2025:ex2:psi0_zero_rd
- section: Example 2
  statement: '''when $\psi_0$ increases toward 1 it becomes $R_B$ ... the curves deviate more significantly from the
    control polygon'''
  claims:
  - alshammari2025:ex2:deviation_grows
- section: Example 2
  statement: '''the same support size as both parent algorithms, its computational complexity remains unchanged'''
  claims:
  - alshammari2025:sect1:support_interval
  - alshammari2025:abstract:support_length
- section: Example 2
  statement: 'Figure 2 caption (a) vs $R_B$, (b) vs $R_D$, ''refinement step size = 3'''
  reason: 'not checkable: the figure''s data are not given (''step size = 3'' is read as the arity)'
- section: Example 3
  statement: 'data: $g(x) = x$ on $[0,1)$, $x+1$ on $[1,2]$, nine uniform samples'
  claims:
  - alshammari2025:ex3:no_oscillation_psi_5o7
- section: Example 3
  statement: '''without introducing unwanted oscillations'' ($\psi_0 = 5/7$ and $6/7$)'
  claims:
  - alshammari2025:ex3:no_oscillation_psi_5o7
  - alshammari2025:ex3:no_oscillation_psi_6o7
- section: Example 3
  statement: '''preserving local features near the jumps'', ''robustness'''
  reason: 'not checkable: informal'
- section: Figure 3
  statement: 'caption $\psi_0 = 6/7$ vs text $\psi_0 = 5/7$'
  claims:
  - alshammari2025:fig3:psi0_text_vs_caption
- section: Figure 4
  statement: 'caption levels $C^0$, $C^1$, $C^2$, $C^3$ for $\psi_0 = -1/5, 0, 1, 5/7$'
  claims:
  - alshammari2025:fig4:label_psi_m1o5
  - alshammari2025:fig4:label_psi_0
  - alshammari2025:fig4:label_psi_1
  - alshammari2025:fig4:label_psi_5o7
- section: Example 4
  statement: '''By Theorem 4, the limiting curve is three times continuously differentiable'''
  claims:
  - alshammari2025:fig4:label_psi_5o7
  - alshammari2025:thm4:c3_psi_5o7
- section: Example 4
  statement: '''When $\psi_0$ is set from $C^0$ continuity this results a non-smooth deformation'''
  claims:
  - alshammari2025:fig4:label_psi_m1o5
- section: Example 4
  statement: '''As $\psi_0$ increases towards $C^3$ ... moves further from the control polygon'''
  claims:
  - alshammari2025:ex4:deviation_grows
- section: Example 5
  statement: data of Table 3 = data in the text
  claims:
  - alshammari2025:ex5:text_equals_table3
- section: Example 5
  statement: '''the initial data is strictly monotone'''
  claims:
  - alshammari2025:ex5:strictly_monotone
- section: Example 5
  statement: printed first differences, entries 1-11 (count 11 for 10 differences)
  claims:
  - alshammari2025:ex5:difference_1
  - alshammari2025:ex5:difference_2
  - alshammari2025:ex5:difference_3
  - alshammari2025:ex5:difference_4
  - alshammari2025:ex5:difference_5
  - alshammari2025:ex5:difference_6
  - alshammari2025:ex5:difference_7
  - alshammari2025:ex5:difference_8
  - alshammari2025:ex5:difference_9
  - alshammari2025:ex5:difference_10
  - alshammari2025:ex5:difference_11
- section: Example 5
  statement: '''all of which are non-negative'''
  claims:
  - alshammari2025:ex5:differences_nonnegative
- section: Example 5
  statement: '''fulfills Condition M'''
  claims:
  - alshammari2025:ex5:condition_m
- section: Example 5
  statement: 'monotone limits for $\psi_0 = 3/7, 4/7, 5/7, 6/7$ (Figure 5)'
  claims:
  - alshammari2025:ex5:monotone_psi_3o7
  - alshammari2025:ex5:monotone_psi_4o7
  - alshammari2025:ex5:monotone_psi_5o7
  - alshammari2025:ex5:monotone_psi_6o7
- section: Figure 5
  statement: 'caption $\psi_0$ list vs text (4 values each)'
  claims:
  - alshammari2025:fig5:psi0_caption_vs_text
- section: Table 4
  statement: '''First derivative of given monotonic function'''
  claims:
  - alshammari2025:ex5:table4
- section: Example 6
  statement: data of Table 5 = data in the text
  claims:
  - alshammari2025:ex6:text_equals_table5
- section: Example 6
  statement: '''is strictly convex'''
  claims:
  - alshammari2025:ex6:strictly_convex
- section: Example 6
  statement: printed second differences, entries 1-9 (count 9 for 7 differences)
  claims:
  - alshammari2025:ex6:difference_1
  - alshammari2025:ex6:difference_2
  - alshammari2025:ex6:difference_3
  - alshammari2025:ex6:difference_4
  - alshammari2025:ex6:difference_5
  - alshammari2025:ex6:difference_6
  - alshammari2025:ex6:difference_7
  - alshammari2025:ex6:difference_8
  - alshammari2025:ex6:difference_9
- section: Example 6
  statement: '''fulfills Condition-A'''
  claims:
  - alshammari2025:ex6:condition_a
- section: Example 6
  statement: '''symmetric and strictly positive except at the central point'''
  claims:
  - alshammari2025:ex6:symmetric
  - alshammari2025:ex6:difference_5
- section: Example 6
  statement: 'convexity kept for $\psi_0 = 3/7, 4/7, 5/7, 6/7$ (text) and $2/7$ (caption)'
  claims:
  - alshammari2025:ex6:convex_psi_2o7
  - alshammari2025:ex6:convex_psi_3o7
  - alshammari2025:ex6:convex_psi_4o7
  - alshammari2025:ex6:convex_psi_5o7
  - alshammari2025:ex6:convex_psi_6o7
- section: Figure 6
  statement: 'caption lists 5 $\psi_0$ values, text 4'
  claims:
  - alshammari2025:fig6:psi0_caption_vs_text
