# Referee file of Pitolli (2014): the distinct errata (one defect, one entry; `claims` are the
# ledger rows it rests on), a referee note for every mismatch and unverifiable row, and the
# coverage of the paper, section by section (format: config/README.md, subdiv.repro.referee).
paper: pitolli2014
errata:
- id: thm2-hypotheses-insufficient
  class: 'false'
  severity: statement
  title: 'Theorem 2: bell shape and the factor $(1+z+z^2)^2$ do not give convexity preservation ($d^1$ need not be
    bell-shaped)'
  locations:
  - Theorem 2
  - 'Sect. 4, before (4.5): ''when $a(z)$ is bell-shaped and has a factor $(1+z+z^2)^2$, then $d^1(z)$ is
    bell-shaped'''
  statement: Any subdivision scheme associated with a bell-shaped mask  $\mathbf{a}$  such that its symbol  $a(z)$  has
    a factor  $(1 + z + z^2)^2$  is convexity preserving. … when  $a(z)$  is bell-shaped and has a factor  $(1 +
    z + z^2)^2$ , then  $d^1(z)$  is bell-shaped
  correction: 'Add the hypothesis of the preceding paragraph: if $a$ is bell-shaped, $a(z)$ has the factor
    $(1+z+z^2)^2$ AND $d^1 = 3a/(1+z+z^2)$ is bell-shaped, then $S_a$ is convexity preserving. The step ''then
    $d^1(z)$ is bell-shaped'' must be deleted (only ''$d^1$ satisfies the basic sum rules'' follows).'
  evidence: 'Bell-shaped $a = \{11/138, 5/23, 19/46, 35/69, 13/23, 35/69, 19/46, 5/23, 11/138\}$ with the factor
    $(1+z+z^2)^2$ has $d^1 = \{11/46, 19/46, 27/46, 12/23, 27/46, 19/46, 11/46\}$, not bell-shaped ($27/46 > 12/23$);
    the random test of Theorem 2 (seed 2014) finds bell-shaped masks with the factor whose schemes lose convexity,
    e.g. $a = \{4/111, 2/37, 20/111, 35/111, 22/37, 71/111, 22/37, 35/111, 20/111, 2/37, 4/111\}$ on convex data $\{2,
    4, 8, 25/2, 18, 57/2, 79/2, 101/2, 123/2, 145/2\}$ (violation at step 1) (these data have $\Delta^2 = (2, 1/2, 1,
    5, 1/2, 0, 0, 0)$, convex but not strictly). Third referee, for the reading of ''positive'' in Definition 2 as
    strict: the same mask loses the convexity of the strictly convex data $\{0, 0, 1/10, 3/10, 3/5, 19/10, 33/10,
    24/5, 32/5, 81/10\}$ ($\Delta^2 = 1$ at one node, $1/10$ elsewhere) at step 1 ($\Delta^2 = -4/555$ at two
    determined points; exact, fractions), since $c = a/(1+z+z^2)^2 = (4, -2, 12, 9, 12, -2, 4)/111$ has a negative
    entry whose residue class sums to $10/111$.'
  claims:
  - pitolli2014:thm2:random
  - pitolli2014:sect4:d1_bell_if_factor2
- id: gamma-closed-range
  class: 'false'
  severity: statement
  title: 'the closed range $0 \le \gamma \le 3/2$ of (5.3): at $\gamma = 0$, $a_{0,N} = z b_{N-1}$ (only $C^{N-2}$,
    not bell-shaped), at $\gamma = 3/2$ equal neighbours ($a_{3/2,1}$, $a_{3/2,2}$ and every $d^{N-1}_{3/2,N}$ not
    bell-shaped)'
  locations:
  - 'Sect. 5, (5.3): ''They are bell-shaped compactly supported masks ... where $0 \le \gamma \le 3/2$ is a shape
    parameter'''
  - 'Sect. 5, after (5.3): ''For any admissible $\gamma$ ... converges and generates $C^{N-1}$'''
  - 'Sect. 5, after (5.4): $d^\ell_{\gamma,N}$, $1 \le \ell \le N-1$, ''are all bell-shaped'''
  - 'Sect. 6: ''the ternary schemes $S_{a_{\gamma,N}}$ have the same smoothness as the B-spline schemes'''
  statement: They are bell-shaped compactly supported masks whose coefficients are given by … where  $0 \leq \gamma
    \leq 3/2$  is a shape parameter. For any admissible  $\gamma$  the subdivision scheme  $S_{\mathbf{a}_{\gamma,N}}$  converges
    and generates  $C^{N-1}$  limit function … the divided difference masks having symbol  $d_{\gamma,N}^\ell(z) =
    (1+z+z^2)^{-\ell} 3^\ell a_{\gamma,N}(z)$ ,  $1 \leq \ell \leq N-1$ , are all bell-shaped
  correction: 'Read $0 < \gamma < 3/2$ in (5.3): this one corrigendum makes every statement of the family true
    (convergence, $C^{N-1}$ and the B-spline smoothness even hold on $0 < \gamma \le 3/2$). At $\gamma = 0$, (5.4)
    gives $a_{0,N}(z) = z(1+z+z^2)^N/3^{N-1} = z b_{N-1}(z)$: the B-spline of degree $N-1$ shifted, $C^{N-2}$ only ($N
    = 1$: not convergent), with $a_{0,0,N} = 0$ against (2.15). At $\gamma = 3/2$ the quadratic factor of (5.4) is
    $(3/2)(1+z^2)$ and the strict inequalities of (2.15) fail for $a_{3/2,N}$, $N \le 2$, and for $d^{N-1}_{3/2,N}$,
    every $N$.'
  evidence: 'Exact: $a_{0,N} = z b_{N-1}$; certified $C^{N-2}$ and $C^{N-1}$ excluded (the $C^{N-1}$ difference scheme
    is $z$, spectral radius 1) for $N = 2, \dots, 6$; $N = 1$: $z b_0$, not convergent; (2.15) literally: $a_0 = 0$ on
    $[0, 2(N+1)]$ for $N = 1, \dots, 6$; $d^{N-1}_{0,N} = z(1+z+z^2)$. $a_{3/2,1} = (1, 1, 2, 1, 1)/2$, $a_{3/2,2} =
    (1, 2, 4, 4, 4, 2, 1)/6$, $d^{N-1}_{3/2,N} = (1+z+z^2)(1+z^2)/2 = (1, 1, 2, 1, 1)/2$ for $N = 2, \dots, 6$ (exact,
    recomputed independently). Every grid value $1/4, \dots, 3/2$ is certified $C^{N-1}$; the interior grid points are
    bell-shaped with bell-shaped $d^\ell$ (rows `eq5.3:bell_shaped_interior`, `sect5:a_gamma_dd_bell_interior`,
    matches).'
  claims:
  - pitolli2014:sect5:a_gamma_N1_smoothness
  - pitolli2014:sect5:a_gamma_N2_smoothness
  - pitolli2014:sect5:a_gamma_N3_smoothness
  - pitolli2014:sect5:a_gamma_N4_smoothness
  - pitolli2014:sect5:a_gamma_N5_smoothness
  - pitolli2014:sect5:a_gamma_N6_smoothness
  - pitolli2014:sect6:same_smoothness_as_bsplines
  - pitolli2014:eq5.3:bell_shaped_gamma0
  - pitolli2014:sect5:a_gamma_dd_bell_gamma0
  - pitolli2014:eq5.3:bell_shaped
  - pitolli2014:sect5:a_gamma_dd_bell
- id: shape-order-off-by-one
  class: understated
  severity: statement
  title: 'bell-shaped $d^\ell$ for $\ell \le L$ gives sign preservation up to order $L+1$ (the paper''s own Theorem 1
    argument), not $L$'
  locations:
  - 'Sect. 5, after (5.4): ''shape-preserving properties of order $N-1$ ... $1 \le \ell \le N-1$'''
  - 'Sect. 5, after (5.2): ''$S_{\tilde{a}_2}$ is monotonicity and convexity preserving'''
  - 'Sect. 5, after (5.2): ''$S_{\tilde{a}_4}$ preserves differences till order forth'''
  - 'Sect. 5: $a_{\gamma,6}$ ''preserves the sign of the differences till order fifth'''
  statement: has shape-preserving properties of order  $N-1$ , i.e.  $S_{a_{\gamma,N}}$  preserves the sign of the  $\ell$
    -order difference  $\Delta^\ell \lambda$  for  $1 \leq \ell \leq N-1$
  correction: '$S_{a_{\gamma,N}}$ preserves the sign of $\Delta^\ell$ for $1 \le \ell \le N$ ($N+1$ for $\gamma = 1$,
    with the paper''s nonnegative reading of ''positive''): $a_{\gamma,N}/(1+z+z^2)^N = (\gamma z^2 + (3-2\gamma) z +
    \gamma)/3^N \ge 0$ for $0 \le \gamma \le 3/2$. Hence $S_{\tilde{a}_2} = S_{a_{3/8,3}}$ preserves orders 1-3,
    $S_{\tilde{a}_4}$ orders 1-5, $S_{a_{3/128,6}}$ orders 1-6.'
  evidence: 'Nonnegative difference masks $a/(1+z+z^2)^j$ for $j \le N$ on the whole grid $0, \dots, 3/2$, $N = 2,
    \dots, 6$ (exact); $\tilde{a}_2$: $a/(1+z+z^2)^3 = (3/8, 9/4, 3/8)/27$; $\tilde{a}_4$: fifth difference mask
    nonnegative; $a_{3/128,6}$: sixth nonnegative. The paper''s own step (Sect. 4: bell-shaped $d^1 \Rightarrow c \ge
    0 \Rightarrow \Delta^2$) applied to $d^{N-1}$ gives order $N$.'
  claims:
  - pitolli2014:sect5:a_gamma_order
  - pitolli2014:sect5:a_gamma6_order
  - pitolli2014:sect5:a_tilde_2_order
  - pitolli2014:sect5:a_tilde_4_order
- id: optimal-shape-order
  class: 'false'
  severity: statement
  title: '$a_{\gamma,N}$, $\gamma \ne 1$, does not reach the highest order its support allows ($b_N = a_{1,N}$, same
    support, reaches $N+1$)'
  locations:
  - Sect. 5, after (5.4)
  - 'Sect. 6: ''have optimal shape-preserving properties'''
  statement: The subdivision scheme  $S_{a_{\gamma,N}}$  has *optimal shape-preserving properties* in the sense
    that it preserves the highest – w.r.t. to the mask support – possible order differences.
  correction: 'Only $\gamma = 1$ (the B-spline $b_N$) is optimal w.r.t. the support $[0, 2(N+1)]$ (order $N+1$); for
    $\gamma \ne 1$ the scheme preserves orders up to $N$ (not $N-1$ as printed), one less than the support allows.'
  evidence: 'Exact orders: $N = 2$: 2 of 3 ($\gamma = 1/4, 1/2, 3/4, 3/2$), 3 for $\gamma = 1$; $N = 3$: 3 of 4, 4 for
    $\gamma = 1$. A mask on $[0, 2(N+1)]$ can carry $(1+z+z^2)^{N+1}$ at most, which $b_N$ attains. The verdict reads
    ''positive'' in Definitions 1-2 as nonnegative, as the paper does for compactly supported sequences (''the mask
    sequence $d = \{d_\alpha\}_{\alpha \in \mathbb{Z}}$ is positive'', Sect. 3); under a strict reading no mask on
    $[0, 2(N+1)]$ preserves strict positivity of $\Delta^{N+1}$ (the only candidate $b_N$ has the one-entry
    order-$(N+1)$ mask $3^{-N}$) and order $N$, which $a_{\gamma,N}$, $0 < \gamma < 3/2$, reaches, would be optimal:
    the erratum stands under the paper''s reading only (note of `sect5:optimal_order`).'
  claims:
  - pitolli2014:sect5:optimal_order
- id: convexity-necessity
  class: 'false'
  severity: statement
  title: 'bell-shaped $d^1$ is sufficient for convexity preservation (Sect. 4), not necessary as the abstract, Sect. 4
    and Sect. 6 state'
  locations:
  - 'Abstract: ''to reach convexity preservation the first order divided difference scheme needs to be bell-shaped,
    too'''
  - 'Sect. 4: ''Theorem 2 allows us to conclude that ... $S_{\tilde{a}}$ is not'' (a sufficient condition used as
    necessary; the conclusion for $\tilde{a}$ itself holds, Fig. 1)'
  - 'Sect. 6: ''to preserve convexity the first order divided difference mask have to be bell-shaped, too'''
  statement: We show that to reach convexity preservation the first order divided difference scheme needs to be bell-shaped,
    too. … We showed that bell-shaped masks always preserve the monotonicity of the starting sequence while to preserve
    convexity the first order divided difference mask have to be bell-shaped, too.
  correction: '''convexity preservation is ensured if, in addition, the first divided difference mask is bell-shaped''
    (sufficient condition); convexity preservation for all data is equivalent to $c = a/(1+z+z^2)^2 \ge 0$.'
  evidence: '$a_{3/2,3} = (1,3,7,10,12,10,7,3,1)/18$ is bell-shaped with $c = (1+z+z^2)(1+z^2)/18 \ge 0$, $d^1 =
    (1,2,4,4,4,2,1)/6$ not bell-shaped; an interior example: $\{11/138, 5/23, 19/46, 35/69, 13/23, \dots\}$
    (bell-shaped, order 2 preserved, $d^1 = \{11/46, 19/46, 27/46, 12/23, \dots\}$); also
    $(2,5,12,16,20,16,12,5,2)/30$ with $c = (2,1,4,1,2)/30 > 0$ and $d^1 = (2,3,7,6,7,3,2)/10$.'
  claims:
  - pitolli2014:sect6:convexity_needs_d1_bell
- id: thm2-at-least-c2
  class: 'false'
  severity: statement
  title: '''at least $C^2$ (see (2.13))'' under the hypotheses of Theorem 2: $C^2$ is impossible with the factor
    $(1+z+z^2)^2$, and even $C^1$ fails ($b_1$)'
  locations:
  - Sect. 4, after Theorem 2
  statement: We notice that in this case the limit curve is at least  $C^2$  (see (2.13)).
  correction: 'At most $C^1$ (a ternary $C^2$ scheme needs the factor $(1+z+z^2)^3$). Not a misprint of $C^1$: (2.13)
    with $m + 1 = 2$ gives $C^1$ only if $S_d$, $d = 3a/(1+z+z^2)^2$, is contractive, which bell shape and the factor
    do not give: $b_1 = (1+z+z^2)^2/3$ satisfies Theorem 2 (and is convexity preserving) but is only $C^0$. True
    statement: the limit is at most $C^1$, and $C^1$ when $S_{d^1}$ converges (e.g. $d^1$ bell-shaped, Sect. 2).'
  evidence: 'A ternary $C^k$ scheme needs $(1+z+z^2)^{k+1}$; the bell-shaped mask $\{11/138, 5/23, 19/46, 35/69,
    13/23, \dots\}$ has factor power exactly 2 (exact division), so $C^2$ is excluded (spectral bound, row `thm2:c2`).
    $b_1 = (1, 2, 3, 2, 1)/3$ is bell-shaped ((2.15) with $N = 1$), has the factor $(1+z+z^2)^2$, $c =
    3b_1/(1+z+z^2)^2 = 1 \ge 0$, and its limit is the hat function: certified $C^0$, not $C^1$ (row
    `sect2:bell_masks_converge`, $b_1$); its $d^1 = b_0 = \{1, 1, 1\}$ does not converge (paper, after (2.17)). Third
    referee, under the authors'' reading ''in this case = $d^1$ bell-shaped'': $a_{1/4,2}$ of (5.3) is bell-shaped,
    has the factor $(1+z+z^2)^2$ exactly and a bell-shaped $d^1 = (1, 11, 12, 11, 1)/12$ (exact), and the paper itself
    calls $S_{a_{\gamma,2}}$ $C^1$ (Figs. 2-5): $C^1$, not $C^2$, so the sentence fails under that reading too (as a
    misprint of $C^1$ it would hold only under that reading, which ''in this case'' after Theorem 2 does not give).'
  claims:
  - pitolli2014:thm2:c2
- id: eq5-5-convexity-convention
  class: 'false'
  severity: statement
  title: '(5.5) ''convexity preserving for suitable $\mu$ [4]'': no $\mu$ makes (5.5) convexity preserving in the
    sense of Definition 2 (true only in the data-dependent sense of [4], which the paper does not state)'
  locations:
  - Sect. 5, after (5.5)
  - Definition 2 (Sect. 4), the notion the sentence uses
  statement: The linear 4-point scheme is  $C^2$  and convexity preserving for suitable values of the parameter  $\mu$  [4]
  correction: 'State the notion: for suitable $\mu$, (5.5) preserves the convexity of strictly convex data satisfying
    the conditions of [4]; no $\mu$ makes it convexity preserving in the sense of Definition 2.'
  evidence: '$c(\mu) = a_\mu/(1+z+z^2)^2$ is affine in $\mu$; its first two entries $(-1+3\mu)/18$ and $(1-9\mu)/18$
    need $\mu \ge 1/3$ and $\mu \le 1/9$: no $\mu$ gives $c \ge 0$ (exact, recomputed independently), so for every
    $\mu$ the convex starting sequence with $\Delta^2 \lambda^0 = \delta$ (a ramp) loses convexity at step 1
    (Definition 2 with (4.3)); at $\mu = 7/81$ (Fig. 5) $c = (-10/243, 1/81, 8/81, 47/243, 8/81, 1/81, -10/243)$.'
  claims:
  - pitolli2014:eq5.5:convexity
- id: positive-mask-convergence
  class: 'false'
  severity: proof
  title: '''a positive mask satisfying the basic sum rules converges [8,14]'': $b_0 = \{1,1,1\}$ (the paper''s own
    example) does not'
  locations:
  - Sect. 2, after (2.15)
  statement: Since a subdivision scheme associated with a positive mask satisfying the basic sum rules converges
    [8,14], subdivision schemes associated with bell-shaped masks satisfying (2.8) are always convergent
  correction: '[8,14] need more than positivity (e.g. positive entries on a support longer than the dilation, which
    holds for bell-shaped masks since $N \ge 1$); the conclusion for bell-shaped masks stands.'
  evidence: '$b_0$ is positive with (2.8); its limit is the characteristic function of $[0, 1]$ (paper, after (2.17)),
    not continuous: (2.3) fails (difference scheme $d = 1$, spectral radius 1). The named bell-shaped masks are
    certified $C^0$ (row `sect2:bell_masks_converge`).'
  claims:
  - pitolli2014:sect2:positive_mask_converges
- id: eq2-13-derivative
  class: typo
  severity: statement
  title: '(2.13) drops the backward differences: $\varphi_a^{(\ell)} = \nabla^\ell \varphi_{d^\ell}$, not the basic
    limit function of $d^\ell$'
  locations:
  - eq. (2.13)
  statement: $$\varphi_{\mathbf{a}}^{(\ell)} = S_{\mathbf{d}}^\ell \delta, \quad 1 \leq \ell \leq m, \tag{2.13}$$
  correction: '$\varphi_a^{(\ell)} = S_{d^\ell}^\infty (\Delta^\ell \delta) = \nabla^\ell \varphi_{d^\ell}$ (the
    $\ell$-th backward difference of the basic limit function of $d^\ell$), as iterating (2.11) with (2.14) gives.'
  evidence: '$b_2$: $\varphi''$ at the integers $= [1, -1]$ while $\varphi_{d^1} = [1, 0]$; $b_3$: $[1/2, 0, -1/2]$ vs
    $[1/2, 1/2, 0]$; $\nabla^\ell \varphi_{d^\ell}$ matches exactly. As printed the derivative of a compactly
    supported function would have integral 1.'
  claims:
  - pitolli2014:eq2.13:derivative
- id: eq4-4-factor
  class: inconsistent
  severity: proof
  title: 'the factor 3 of $c$ in (4.4)-(4.5) does not fit (4.3): the plain $\Delta^2$ scheme is $a/(1+z+z^2)^2$'
  locations:
  - eq. (4.3)-(4.4)
  - 'eq. (4.5) ($c = d^1/(1+z+z^2) = 3a/(1+z+z^2)^2$ with (2.14))'
  statement: $$\Delta^2 \lambda^{k+1} = \Delta^2(\mathcal{S}_{\mathbf{a}} \lambda^k) = \mathcal{S}_{\mathbf{c}}(\Delta^2
    \lambda^k), \tag{4.3}$$ … $$c(z) = (1 + z + z^2)^{-2} 3a(z). \tag{4.4}$$
  correction: 'With the plain differences of (4.2) and (3.2) ($\Delta$ applied to (3.2), as the text says): $c(z) =
    (1+z+z^2)^{-2} a(z) = d(z)/(1+z+z^2)$. The printed $c = 3a/(1+z+z^2)^2 = d^1/(1+z+z^2)$ is the scheme of
    $\Delta(3^k \Delta \lambda^k)$ ($\Delta$ of the divided first differences); for divided second differences (2.14)
    gives $9a/(1+z+z^2)^2$. Positivity of $c$, the point of Sect. 4, is unaffected.'
  evidence: 'Exact refinement of random data: factor 1 satisfies (4.3), factor 3 does not ($b_3$, $a_{1/4,3}$); (4.5)
    with (2.14) reproduces the 3 of (4.4) exactly (row `eq4.5:factor`, a match); (2.14) with $\ell = 2$ gives 9 (row
    `eq2.14:divided_difference_factor`).'
  claims:
  - pitolli2014:eq4.4:factor
- id: eq2-17-lower-limit
  class: typo
  severity: value
  title: '(2.17): lower summation limit $\lceil(\alpha+1)/2\rceil$ should be $\lfloor(\alpha+1)/2\rfloor =
    \lceil\alpha/2\rceil$'
  locations:
  - eq. (2.17)
  statement: $$b_{\alpha,N} = \frac{1}{3^N} \sum_{\beta=\lceil(\alpha+1)/2\rceil}^{\alpha} \binom{N+1}{\beta} \binom{\beta}{\alpha-\beta},
    \quad 0 \leq \alpha \leq 2(N+1). \tag{2.17}$$
  correction: 'sum from $\beta = \lfloor(\alpha+1)/2\rfloor$ ($= \lceil\alpha/2\rceil$); then (2.17) equals (2.16) for
    every $N$.'
  evidence: 'As printed the $\beta = \alpha/2$ term is lost for even $\alpha$ ($b_{0,N} = 0$); with
    $\lceil\alpha/2\rceil$ (2.17) = (2.16) for $N = 1, \dots, 8$ (exact). The coefficient of $z^\alpha$ in $(1 +
    z(1+z))^{N+1}$ is $\sum_\beta \binom{N+1}{\beta} \binom{\beta}{\alpha-\beta}$, $\beta \ge \alpha/2$.'
  claims:
  - pitolli2014:eq2.17:equals_eq2.16
- id: table1-first-entry
  class: typo
  severity: value
  title: 'Table 1, second row: $d^1_0$ for $\tilde{a}$ is $3/8$, printed $1/81$ (one entry; the row is not shifted)'
  locations:
  - 'Table 1, second row, $\alpha = 0$'
  statement: "$d_\\alpha^1$ for $\\tilde{\\mathbf{a}}$\t$\\frac{1}{81}$\t$\\frac{3}{16}$\t$\\frac{9}{16}$\t$\\frac{3}{4}$\t\
    $\\frac{9}{16}$\t$\\frac{3}{16}$\t$\\frac{3}{8}$"
  correction: '$3/8$ ($= 3 \tilde{a}_0$); the row is $[3/8, 3/16, 9/16, 3/4, 9/16, 3/16, 3/8]$.'
  evidence: '$3\tilde{a}/(1+z+z^2) = [3/8, 3/16, 9/16, 3/4, 9/16, 3/16, 3/8]$; the printed entries $\alpha = 1, \dots,
    6$ equal it exactly (no shift of the row), and the symmetry $d^1_0 = d^1_6 = 3/8$ proved in Theorem 1 gives the
    same value. The conclusions of Sect. 4 (not bell-shaped, no (2.8)) hold for both.'
  claims:
  - pitolli2014:table1:d1_a_tilde
- id: fig1-data-concave
  class: typo
  severity: value
  title: 'the starting sequence of Fig. 1 $\{0,5,8,9,8,5,0\}$ is concave ($\Delta^2 = -2$), not convex'
  locations:
  - Sect. 3, text on Fig. 1
  statement: when applied to the convex starting sequence  $\lambda = \{0, 5, 8, 9, 8, 5, 0\}$
  correction: '''concave starting sequence'' ($\Delta^2 \lambda = -2 < 0$); Fig. 1 then shows the preservation of the
    negative sign of $\Delta^2$ (''resp. negative'', Definition 2).'
  evidence: '$\Delta^2 \lambda = (-2, -2, -2, -2, -2)$ exactly (4.2).'
  claims:
  - pitolli2014:fig1:data_convex
- id: param-name-beta
  class: typo
  severity: notation
  title: 'the second parameter of $a(\gamma, \zeta, \eta)$ is printed as $\beta$'
  locations:
  - 'Sect. 3, ''When $\gamma = 1/27, \beta = 4/27, \eta = 10/27$'''
  - 'Sect. 3, ''When $\gamma = 1/8, \beta = 3/16, \eta = 3/8$'''
  statement: When  $\gamma = 1/27, \beta = 4/27, \eta = 10/27$ … When  $\gamma = 1/8, \beta = 3/16, \eta = 3/8$
  correction: '$\zeta = 4/27$ and $\zeta = 3/16$ (the family is $a(\gamma, \zeta, \eta)$).'
  evidence: 'The family display defines the parameters $\gamma$, $\zeta$, $\eta$; the masks $a(1/27, 4/27, 10/27) =
    b_3$ and $a(1/8, 3/16, 3/8) = \tilde{a}$ check with $\zeta$ in the second place.'
  claims:
  - pitolli2014:sect3:param_name_b3
  - pitolli2014:sect3:param_name_a_tilde
- id: index-order-a-alpha
  class: typo
  severity: notation
  title: '(5.3) defines $a_{\alpha,\gamma,N}$ and then writes $a_{\alpha,N,\gamma}$'
  locations:
  - (5.3), second line
  - Sect. 5, the symbol before (5.4)
  statement: \mathbf{a}_{\gamma,N} &= \{a_{\alpha,\gamma,N}\}_{0 \leq \alpha \leq 2(N+1)}, \\ a_{\alpha,N,\gamma}
    &=
  correction: '$a_{\alpha,\gamma,N}$ throughout (meaning unambiguous).'
  evidence: 'The first line of (5.3) names the coefficients $a_{\alpha,\gamma,N}$; its formula and the symbol sum use
    $a_{\alpha,N,\gamma}$.'
  claims:
  - pitolli2014:eq5.3:index_order
  - pitolli2014:eq5.4:index_order
- id: scheme-symbol-s-a-gamma
  class: typo
  severity: notation
  title: '$S_{a,\gamma,2}$, $S_{a,\gamma,3}$ for $S_{a_{\gamma,2}}$, $S_{a_{\gamma,3}}$'
  locations:
  - Fig. 4 caption
  - Sect. 5, text on Fig. 5
  statement: the  $C^1$  limit curves obtained by  $\mathcal{S}_{a,\gamma,2}$  (left) and the  $C^2$  limit curves
    obtained by  $\mathcal{S}_{a,\gamma,3}$  (right)
  correction: '$S_{a_{\gamma,2}}$, $S_{a_{\gamma,3}}$ as in (5.3), Figs. 2, 3, 5 and 6.'
  evidence: '(5.3) and the captions of Figs. 2, 3, 5, 6 write $S_{a_{\gamma,N}}$.'
  claims:
  - pitolli2014:fig4:scheme_symbol
  - pitolli2014:sect5:scheme_symbol_fig5_text
notes:
  pitolli2014:eq2.13:derivative:
    definition: '(2.11), (2.14): iterating $\Delta(S_a \lambda) = S_d \Delta \lambda$ gives the derivative as the
      limit of $S_{d^\ell}$ applied to $\Delta^\ell \delta$; (2.5) $\varphi_a = S_a^\infty \delta$'
    hypothesis: 're-quoted: the quote now carries the definition of $S_d^\ell$ (''the subdivision operator associated
      with the $\ell$-order divided difference symbol'') on which the verdict depends; the hypothesis ''$a(z) =
      (1+z+z^2)^{m+1}/3^m d(z)$, $S_d$ contractive'' is not needed ($b_2$, $b_3$ satisfy it)'
    rebuttal: '$S_d^\ell \delta$ is shorthand for ''the scheme $S_{d^\ell}$ started from the $\ell$-th differences of
      $\delta$'''
    outcome: 'the printed symbol applies $S_d^\ell$ to $\delta$, not to $\Delta^\ell \delta$; as printed the $\ell$-th
      derivative of a compactly supported $\varphi_a$ would have nonzero integral. Typo (the paper''s own (2.11) gives
      the correct form); verdict stands'
  pitolli2014:eq2.17:equals_eq2.16:
    definition: '(2.16) $b_N(z) = (1+z+z^2)^{N+1}/3^N$; (2.17) as printed'
    hypothesis: 'the quote is the whole display including the range $0 \le \alpha \le 2(N+1)$'
    rebuttal: the intended bracket is floor, a common typographical confusion
    outcome: 'agreed that it is a misprint of the bracket: $\lceil(\alpha+1)/2\rceil$ drops $\beta = \alpha/2$ for
      even $\alpha$ ($b_{0,N} = 0 \ne 3^{-N}$); typo, verdict stands'
  pitolli2014:sect5:optimal_order:
    definition: '(2.15) support $[0, 2(N+1)]$; shape-preservation order = largest $\ell$ with $a/(1+z+z^2)^j \ge 0$,
      $j \le \ell$ ((3.2), (4.3)); $b_N = a_{1,N}$ (Sect. 5)'
    hypothesis: 're-quoted: the quote now carries the subject $S_{a_{\gamma,N}}$ and the range ''where $0 \le \gamma
      \le 3/2$ is a shape parameter'' (the verdict is for $\gamma \ne 1$) with ''the highest – w.r.t. to the mask
      support – possible order differences'''
    rebuttal: '(1) ''optimal'' means optimal within the one-parameter family for the order $N-1$ that the $d^\ell$
      argument gives; (2, second referee) with ''positive'' read strictly, $b_N$ does not preserve strict positivity
      of $\Delta^{N+1}$ (its order-$(N+1)$ mask is $3^{-N} \delta$, so 2/3 of the refined differences vanish), and
      then order $N$, which $a_{\gamma,N}$, $0 < \gamma < 3/2$, reaches strictly, would be the maximum'
    outcome: '(1) the paper defines the yardstick as the mask support, and the same family contains $b_N$ with that
      support and order $N+1$. (2) fails: the paper reads ''positive'' as nonnegative for compactly supported
      sequences (''the mask sequence $d = \{d_\alpha\}_{\alpha \in \mathbb{Z}}$ is positive'', Sect. 3; refinable
      functions ''always positive'', Sect. 2), and under that reading $b_N$ preserves $\Delta^{N+1}$. Verdict stands
      (false for $\gamma \ne 1$)'
  pitolli2014:fig1:data_convex:
    definition: '(4.2) $\Delta^2 \lambda_\alpha = \lambda_\alpha - 2 \lambda_{\alpha-1} + \lambda_{\alpha-2}$; convex
      = $\Delta^2 \ge 0$ (Definition 2, ''positive'')'
    hypothesis: the quote contains the data and the adjective
    rebuttal: 'Definition 2 treats both signs (''resp. negative''), so ''convex'' loosely means ''with a definite sign
      of $\Delta^2$''; also the polygon with the axis bounds a convex region'
    outcome: 'the demonstration of Fig. 1 is valid (sign preservation of $\Delta^2 < 0$), but the sequence is concave
      ($\Delta^2 = -2$) under the paper''s Definition 2; a wrong word, class typo, severity value'
  pitolli2014:eq4.4:factor:
    definition: '(4.2) plain $\Delta^2$, (3.2)-(3.3) $d = a/(1+z+z^2)$; ''Applying the difference operator $\Delta$ to
      (3.2)'' gives $c = d/(1+z+z^2)$'
    hypothesis: 're-quoted: the quote now carries (4.3) with the plain $\Delta^2$ as well as (4.4)'
    rebuttal: '$c$ is meant as the scheme of $\Delta$ of the divided first differences (4.5), which is
      $3a/(1+z+z^2)^2$'
    outcome: 'that reading is right for $3^k \Delta^2 \lambda^k$, not for (4.3) as printed; the two places use two
      conventions: reclassified inconsistent ((4.3) vs (4.4)-(4.5)), one erratum; the divided-difference reading row
      `eq4.4:factor_divided` is withdrawn (the paper never calls $c$ a divided-difference symbol), and `eq4.5:factor`
      is now a match ((4.5) = (4.4) under (2.14))'
  pitolli2014:sect4:d1_bell_if_factor2:
    definition: '(2.15) bell shape, (2.14) $d^1 = 3a/(1+z+z^2)$'
    hypothesis: 'yes: ''when $a(z)$ is bell-shaped and has a factor $(1+z+z^2)^2$'''
    rebuttal: 'the sentence is meant under the assumption of the previous sentence ($d^1$ bell-shaped)'
    outcome: 'the sentence says ''In fact, when ... then $d^1(z)$ is bell-shaped'' as a derivation; a bell-shaped mask
      with the factor whose $d^1$ is not bell-shaped refutes it; verdict stands, same defect as Theorem 2 (the step it
      rests on)'
  pitolli2014:thm2:random:
    definition: Definition 2 (convexity preserving for every starting sequence), (2.15)
    hypothesis: 'yes: the quote is the whole theorem'
    rebuttal: 'Theorem 2 is to be read with the hypothesis ''$d^1$ bell-shaped'' of the preceding paragraph'
    outcome: 'the theorem as stated has only bell shape and the factor; exact counterexamples (mask and strictly
      convex data) exist; false, one erratum with the false step `d1_bell_if_factor2`'
  pitolli2014:thm2:c2:
    definition: '(2.13): $a = (1+z+z^2)^{m+1}/3^m d$, $S_d$ contractive $\Rightarrow C^m$; a $C^k$ ternary scheme
      needs $(1+z+z^2)^{k+1}$'
    hypothesis: 're-quoted with Theorem 2''s hypothesis ''has a factor $(1+z+z^2)^2$'' (''in this case'')'
    rebuttal: '''in this case'' means the case of bell-shaped $d^1$ of the preceding paragraph, and the printed 2 is a
      misprint of the 1 that (2.13) gives with $m + 1 = 2$'
    outcome: 'second referee: ''in this case'' follows Theorem 2, whose hypotheses are bell shape and the factor only;
      $C^2$ is impossible with factor power 2 whatever $d^1$ is, and the typo reading ($C^1$) is not what the paper''s
      method gives either: (2.13) needs $S_d$ contractive, and $b_1 = (1+z+z^2)^2/3$ meets Theorem 2 and is only
      $C^0$. Reclassified false (was typo, before that false); verdict stands'
  pitolli2014:table1:d1_a_tilde:
    definition: '(2.14) $d^1 = 3 \tilde{a}/(1+z+z^2)$; Theorem 1 proof: $d$ symmetric'
    hypothesis: 're-quoted: the quote now joins the caption (second row = $\tilde{a}$) to the whole printed row'
    rebuttal: the row may be misaligned as a whole (shifted), not one wrong entry
    outcome: 'decided from the printed values: entries $\alpha = 1, \dots, 6$ equal $3\tilde{a}/(1+z+z^2)$ exactly and
      the row is symmetric except $\alpha = 0$; a shift would move every entry. One wrong entry ($1/81$ for $3/8$):
      typo, verdict stands'
  pitolli2014:sect5:a_tilde_2_order:
    definition: 'shape order via (3.2), (4.3) and their iterates; (5.1) = $a_{3/8,3}$'
    hypothesis: 'the quote is the conclusion; its premise ''has just bell-shaped first and second order divided
      difference masks'' holds (row `eq5.1:bell_dd_1_2`; $d^\ell$ is defined only for $\ell \le m = 2$ by (2.14))'
    rebuttal: the sentence states what the scheme does, not the maximum
    outcome: '''just'' ... ''while $\tilde{a}_4$ ... till order forth'' presents 2 as the extent; by the paper''s own
      argument bell-shaped $d^2$ gives $\Delta^3$; understated, part of the off-by-one erratum'
  pitolli2014:sect5:a_tilde_4_order:
    definition: 'as for `a_tilde_2_order`; (5.2)'
    hypothesis: 'the quote is the conclusion; the premise (bell-shaped $d^1, \dots, d^4$) holds (`eq5.2:bell_dd_1_4`)'
    rebuttal: '''till order forth'' is a lower bound'
    outcome: 'it is presented as the extent (contrast with $\tilde{a}_2$); the fifth difference mask is nonnegative;
      understated, off-by-one erratum'
  pitolli2014:sect5:a_gamma_order:
    definition: '(5.4); shape order via the nonnegative difference masks $a/(1+z+z^2)^j$'
    hypothesis: 're-quoted: the quote now carries the range ''where $0 \le \gamma \le 3/2$'' and ''$1 \le \ell \le
      N-1$''; the order $N$ holds at every $\gamma$ of the range'
    rebuttal: 'order $N-1$ is what the bell-shaped $d^\ell$, $\ell \le N-1$, give by the paper''s argument'
    outcome: 'by the paper''s own argument (bell-shaped $d^\ell \Rightarrow$ positive $d^\ell/(1+z+z^2) \Rightarrow
      \Delta^{\ell+1}$) the bell-shaped $d^{N-1}$ gives order $N$; presented as optimal; understated, one off-by-one
      erratum with the three other rows'
  pitolli2014:sect5:a_gamma6_order:
    definition: 'as for `a_gamma_order` with $N = 6$, $\gamma = 3/128$'
    hypothesis: 're-quoted: the quote now names the mask $a_{\gamma,6}$ ($\gamma = 3/2^7$ in the preceding sentence)
      and carries ''till order fifth'''
    rebuttal: a lower bound
    outcome: 'presented as the extent and as an advantage over $\tilde{a}_4$; order 6 holds; understated, off-by-one
      erratum'
  pitolli2014:eq5.3:bell_shaped:
    definition: '(2.15) (strict inequalities $a_\alpha < a_{\alpha+1}$, $0 \le \alpha \le N$)'
    hypothesis: 're-quoted with ''where $0 \le \gamma \le 3/2$ is a shape parameter''; the row now tests $\gamma =
      3/2$ only (the $\gamma = 0$ end point is the row `bell_shaped_gamma0`, the interior `bell_shaped_interior`, a
      match)'
    rebuttal: '$N = 2$ is a small case and $3/2$ an end point'
    outcome: '$3/2$ is admissible as printed and (2.15) is strict; verdict stands (`gamma-closed-range`, the $\gamma =
      3/2$ end point; merged by the second referee: one corrigendum, $0 < \gamma < 3/2$, fixes both end points)'
  pitolli2014:eq5.3:bell_shaped_gamma0:
    definition: '(2.15) read literally: $\mathrm{supp}(a) = [0, 2(N+1)]$, $a_\alpha > 0$ there, with the indexing
      $\{a_{\alpha,\gamma,N}\}_{0 \le \alpha \le 2(N+1)}$ of (5.3)'
    hypothesis: 'yes: the quote carries the range $0 \le \gamma \le 3/2$'
    rebuttal: '$a_{0,N}$ is bell-shaped up to a shift (it is $b_{N-1}$ shifted)'
    outcome: '(2.15) fixes the support and requires $a_0 > 0$; (5.3) gives $a_{0,0,N} = 0$; the rebuttal concedes the
      erratum: the printed admissible range contains $\gamma = 0$, where the paper''s own formula (5.4) gives the
      shifted B-spline of degree $N-1$; verdict stands, one defect with the other $\gamma = 0$ rows
      (`gamma-closed-range`)'
  pitolli2014:sect5:a_gamma_dd_bell:
    definition: '(2.14) $d^\ell = 3^\ell a/(1+z+z^2)^\ell$ and the strict inequalities of (2.15), applied to (5.4) at
      $\gamma = 3/2$'
    hypothesis: 're-quoted with the range; row restricted to $\gamma = 3/2$ ($\gamma = 0$ and the interior are
      separate rows)'
    rebuttal: the end point is degenerate
    outcome: '$3/2$ is admissible and $d^{N-1}_{3/2,N} = (1,1,2,1,1)/2$ has equal neighbours for every $N$; verdict
      stands (`gamma-closed-range`, the $\gamma = 3/2$ end point; merged by the second referee: one corrigendum, $0 <
      \gamma < 3/2$, fixes both end points)'
  pitolli2014:sect5:a_gamma_dd_bell_gamma0:
    definition: '(2.14) $d^\ell = 3^\ell a/(1+z+z^2)^\ell$ and (2.15), applied to (5.4) at $\gamma = 0$ ($a_{0,N} = z
      b_{N-1}$)'
    hypothesis: 'yes: the range is in the quote'
    rebuttal: '$\gamma = 0$ is a degenerate limit of the shape parameter and the closed interval is a slip for $0 <
      \gamma \le 3/2$ (the figures use 0.25-0.75)'
    outcome: '$d^{N-1}_{0,N} = z(1+z+z^2)$ is not bell-shaped; the rebuttal concedes the erratum: the printed
      admissible range contains $\gamma = 0$, where the paper''s own formula (5.4) gives the shifted B-spline of
      degree $N-1$; verdict stands, one defect with the other $\gamma = 0$ rows (`gamma-closed-range`)'
  pitolli2014:sect5:a_gamma_N1_smoothness:
    definition: '(5.3)-(5.4): $a_{\gamma,N}(z) = (1+z+z^2)^N (\gamma z^2 + (3-2\gamma) z + \gamma)/3^N$; at $\gamma =
      0$ this is $z b_{N-1}(z)$ (2.16); $C^k$ as in (2.3), (2.13); $N = 1$ uses $b_0$ of Sect. 2'
    hypothesis: 'yes: the quote now carries ''where $0 \le \gamma \le 3/2$ is a shape parameter'' and ''For any
      admissible $\gamma$''; the paper does not restrict $N$ ($b_{\alpha,0}$ is defined in Sect. 2)'
    rebuttal: '$\gamma = 0$ is a degenerate limit of the shape parameter and the closed interval is a slip for $0 <
      \gamma \le 3/2$ (the figures use 0.25-0.75); $N = 1$ is not meant'
    outcome: '$N = 1$ is not excluded anywhere and the same end point is at fault for every $N$; the rebuttal concedes
      the erratum: the printed admissible range contains $\gamma = 0$, where the paper''s own formula (5.4) gives the
      shifted B-spline of degree $N-1$; verdict stands, one defect with the other $\gamma = 0$ rows
      (`gamma-closed-range`)'
  pitolli2014:sect6:same_smoothness_as_bsplines:
    definition: '(5.3)-(5.4): $a_{\gamma,N}(z) = (1+z+z^2)^N (\gamma z^2 + (3-2\gamma) z + \gamma)/3^N$; at $\gamma =
      0$ this is $z b_{N-1}(z)$ (2.16); $C^k$ as in (2.3), (2.13); $b_N$ is $C^{N-1}$'
    hypothesis: 're-quoted: the quote now joins the range ''where $0 \le \gamma \le 3/2$'' to the Sect. 6 sentence'
    rebuttal: '$\gamma = 0$ is a degenerate limit of the shape parameter and the closed interval is a slip for $0 <
      \gamma \le 3/2$ (the figures use 0.25-0.75)'
    outcome: 'the rebuttal concedes the erratum: the printed admissible range contains $\gamma = 0$, where the
      paper''s own formula (5.4) gives the shifted B-spline of degree $N-1$; verdict stands, one defect with the other
      $\gamma = 0$ rows (`gamma-closed-range`)'
  pitolli2014:eq5.5:convexity:
    definition: 'Definition 2 (for every starting sequence) with (4.3): convexity preserving iff $c = a/(1+z+z^2)^2
      \ge 0$'
    hypothesis: 're-quoted: the quote now joins Definition 2 to the sentence on (5.5); ''for suitable values of
      $\mu$'' is an existence statement, decided exactly over all $\mu$'
    rebuttal: '[4] proves convexity preservation of strictly convex data under data-dependent conditions; no linear interpolatory
      scheme can do more'
    outcome: 'decidable under the paper''s own Definition 2: no $\mu$ works (exact; recomputed independently: first
      two entries of $c$ need $\mu \ge 1/3$ and $\mu \le 1/9$). Second referee: the paper states no other notion of
      convexity preservation, so the sentence does not hold under the paper''s own definitions; a definition and a
      false use of it are not two disagreeing places. Reclassified false (was inconsistent); the data-dependent sense
      of [4] is the correction'
  pitolli2014:sect6:convexity_needs_d1_bell:
    definition: 'Definition 2 with (4.3) ($c \ge 0$ is equivalent to convexity preservation for all data); (2.15),
      (2.14)'
    hypothesis: 're-quoted: the quote is the whole sentence, with its domain ''bell-shaped masks'' and the necessity ''to
      preserve convexity ... have to be bell-shaped'''
    rebuttal: 'the conclusion loosely summarises the sufficient condition of Sect. 4; the counterexample $a_{3/2,3}$
      sits at an end point'
    outcome: 'the abstract and Sect. 6 state necessity (''needs to'', ''have to''); besides $a_{3/2,3}$, interior
      bell-shaped masks with $c \ge 0$ and non-bell $d^1$ exist (evidence); verdict stands'
  pitolli2014:sect2:positive_mask_converges:
    definition: '(2.3) convergence to a uniformly continuous limit; $b_0 = \{1,1,1\}$ and its limit, the
      characteristic function of $[0, 1]$ (Sect. 2)'
    hypothesis: 'yes: the quote joins the general statement and the paper''s own $b_0$'
    rebuttal: 'the statement is the cited theorem of [8,14], meant for masks as in the paper ($N \ge 1$)'
    outcome: 'as printed it is a general statement that the paper''s own $b_0$ refutes; the use for bell-shaped masks
      survives (row `bell_masks_converge`): false, severity proof (a wrong premise of a correct conclusion)'
  pitolli2014:sect3:param_name_b3:
    definition: 'the family display $a(\gamma, \zeta, \eta)$ of Sect. 3'
    hypothesis: the quote joins the family display and the printed parameter list
    rebuttal: '$\beta$ is an obvious slip'
    outcome: 'agreed: notation typo, verdict stands'
  pitolli2014:sect3:param_name_a_tilde:
    definition: 'as for `param_name_b3`'
    hypothesis: 'as for `param_name_b3`'
    rebuttal: 'as for `param_name_b3`'
    outcome: 'same defect (`param-name-beta`)'
  pitolli2014:eq5.3:index_order:
    definition: '(5.3), first line: $\{a_{\alpha,\gamma,N}\}$'
    hypothesis: the quote carries both index orders
    rebuttal: the meaning is unambiguous from the context, so it is no erratum
    outcome: 'a notation typo; same defect as `eq5.4:index_order` (unambiguous, hence severity notation, but two
      symbols for one object is a misprint)'
  pitolli2014:eq5.4:index_order:
    definition: (5.3), first line
    hypothesis: the quote is the symbol sentence
    rebuttal: the meaning is unambiguous from the context, so it is no erratum
    outcome: 'same defect (`index-order-a-alpha`) (unambiguous, hence severity notation, but two symbols for one
      object is a misprint)'
  pitolli2014:fig4:scheme_symbol:
    definition: '(5.3) and the captions of Figs. 2, 3, 5: $S_{a_{\gamma,N}}$'
    hypothesis: the quote carries both symbols of Fig. 4
    rebuttal: the meaning is unambiguous from the context, so it is no erratum
    outcome: notation typo; same defect as the Fig. 5 text (unambiguous, hence severity notation, but two symbols
      for one object is a misprint)
  pitolli2014:sect5:scheme_symbol_fig5_text:
    definition: 'as for `fig4:scheme_symbol`'
    hypothesis: the quote carries both symbols
    rebuttal: the meaning is unambiguous from the context, so it is no erratum
    outcome: 'same defect (`scheme-symbol-s-a-gamma`) (unambiguous, hence severity notation, but two symbols for one
      object is a misprint)'
  pitolli2014:fig5:closer_than_4pt:
    definition: 'none: the paper defines neither the polygon of Fig. 5 nor a distance'
    hypothesis: the quote is about 'the picture'
    rebuttal: the claim is general (approximating curves are closer to the polygon than interpolating ones)
    outcome: 'was a match on our own polygon, a reading chosen by us; now unverifiable: the paper omits the control
      polygon of Fig. 5 and any distance measure; our polygon''s numbers stay in the reason as evidence of our choice
      only'
  pitolli2014:fig6:binary_c2:
    definition: 'none: [10]''s scheme is cited, not printed'
    hypothesis: 'the quote says ''a binary 3-point approximating scheme generating $C^2$ limit functions (cf. [10] for
      details)'''
    rebuttal: 'the cubic B-spline binary scheme is a $C^2$ 3-point scheme, so such a scheme exists'
    outcome: 'existence is true but the sentence names a specific scheme (the binary analogue of $S_{a_{1/4,3}}$ in
      Fig. 6); the paper omits its mask and its parameter, so it stays unverifiable'
  pitolli2014:sect5:a_gamma_N2_smoothness:
    definition: '(5.3)-(5.4): $a_{\gamma,N}(z) = (1+z+z^2)^N (\gamma z^2 + (3-2\gamma) z + \gamma)/3^N$; at $\gamma =
      0$ this is $z b_{N-1}(z)$ (2.16); $C^k$ as in (2.3), (2.13)'
    hypothesis: 'yes: the quote now carries ''where $0 \le \gamma \le 3/2$ is a shape parameter'' and ''For any
      admissible $\gamma$'' (re-quoted; the row tests $N = 2$ on the grid $0, 1/4, \dots, 3/2$)'
    rebuttal: '$\gamma = 0$ is a degenerate limit of the shape parameter and the closed interval is a slip for $0 <
      \gamma \le 3/2$ (the figures use 0.25-0.75)'
    outcome: 'at $\gamma = 0$, $a_{0,2} = z b_1$ is $C^0$ and $C^1$ is excluded (spectral bound); the rebuttal
      concedes the erratum: the printed admissible range contains $\gamma = 0$, where the paper''s own formula (5.4)
      gives the shifted B-spline of degree $N-1$; verdict stands, one defect with the other $\gamma = 0$ rows
      (`gamma-closed-range`)'
  pitolli2014:sect5:a_gamma_N3_smoothness:
    definition: '(5.3)-(5.4): $a_{\gamma,N}(z) = (1+z+z^2)^N (\gamma z^2 + (3-2\gamma) z + \gamma)/3^N$; at $\gamma =
      0$ this is $z b_{N-1}(z)$ (2.16); $C^k$ as in (2.3), (2.13)'
    hypothesis: 'yes: the quote now carries ''where $0 \le \gamma \le 3/2$ is a shape parameter'' and ''For any
      admissible $\gamma$'' (re-quoted; the row tests $N = 3$ on the grid $0, 1/4, \dots, 3/2$)'
    rebuttal: '$\gamma = 0$ is a degenerate limit of the shape parameter and the closed interval is a slip for $0 <
      \gamma \le 3/2$ (the figures use 0.25-0.75)'
    outcome: 'at $\gamma = 0$, $a_{0,3} = z b_2$ is $C^1$ and $C^2$ is excluded (spectral bound); the rebuttal
      concedes the erratum: the printed admissible range contains $\gamma = 0$, where the paper''s own formula (5.4)
      gives the shifted B-spline of degree $N-1$; verdict stands, one defect with the other $\gamma = 0$ rows
      (`gamma-closed-range`)'
  pitolli2014:sect5:a_gamma_N4_smoothness:
    definition: '(5.3)-(5.4): $a_{\gamma,N}(z) = (1+z+z^2)^N (\gamma z^2 + (3-2\gamma) z + \gamma)/3^N$; at $\gamma =
      0$ this is $z b_{N-1}(z)$ (2.16); $C^k$ as in (2.3), (2.13)'
    hypothesis: 'yes: the quote now carries ''where $0 \le \gamma \le 3/2$ is a shape parameter'' and ''For any
      admissible $\gamma$'' (re-quoted; the row tests $N = 4$ on the grid $0, 1/4, \dots, 3/2$)'
    rebuttal: '$\gamma = 0$ is a degenerate limit of the shape parameter and the closed interval is a slip for $0 <
      \gamma \le 3/2$ (the figures use 0.25-0.75)'
    outcome: 'at $\gamma = 0$, $a_{0,4} = z b_3$ is $C^2$ and $C^3$ is excluded (spectral bound); the rebuttal
      concedes the erratum: the printed admissible range contains $\gamma = 0$, where the paper''s own formula (5.4)
      gives the shifted B-spline of degree $N-1$; verdict stands, one defect with the other $\gamma = 0$ rows
      (`gamma-closed-range`)'
  pitolli2014:sect5:a_gamma_N5_smoothness:
    definition: '(5.3)-(5.4): $a_{\gamma,N}(z) = (1+z+z^2)^N (\gamma z^2 + (3-2\gamma) z + \gamma)/3^N$; at $\gamma =
      0$ this is $z b_{N-1}(z)$ (2.16); $C^k$ as in (2.3), (2.13)'
    hypothesis: 'yes: the quote now carries ''where $0 \le \gamma \le 3/2$ is a shape parameter'' and ''For any
      admissible $\gamma$'' (re-quoted; the row tests $N = 5$ on the grid $0, 1/4, \dots, 3/2$)'
    rebuttal: '$\gamma = 0$ is a degenerate limit of the shape parameter and the closed interval is a slip for $0 <
      \gamma \le 3/2$ (the figures use 0.25-0.75)'
    outcome: 'at $\gamma = 0$, $a_{0,5} = z b_4$ is $C^3$ and $C^4$ is excluded (spectral bound); the rebuttal
      concedes the erratum: the printed admissible range contains $\gamma = 0$, where the paper''s own formula (5.4)
      gives the shifted B-spline of degree $N-1$; verdict stands, one defect with the other $\gamma = 0$ rows
      (`gamma-closed-range`)'
  pitolli2014:sect5:a_gamma_N6_smoothness:
    definition: '(5.3)-(5.4): $a_{\gamma,N}(z) = (1+z+z^2)^N (\gamma z^2 + (3-2\gamma) z + \gamma)/3^N$; at $\gamma =
      0$ this is $z b_{N-1}(z)$ (2.16); $C^k$ as in (2.3), (2.13)'
    hypothesis: 'yes: the quote now carries ''where $0 \le \gamma \le 3/2$ is a shape parameter'' and ''For any
      admissible $\gamma$'' (re-quoted; the row tests $N = 6$ on the grid $0, 1/4, \dots, 3/2$)'
    rebuttal: '$\gamma = 0$ is a degenerate limit of the shape parameter and the closed interval is a slip for $0 <
      \gamma \le 3/2$ (the figures use 0.25-0.75)'
    outcome: 'at $\gamma = 0$, $a_{0,6} = z b_5$ is $C^4$ and $C^5$ is excluded (spectral bound); the rebuttal
      concedes the erratum: the printed admissible range contains $\gamma = 0$, where the paper''s own formula (5.4)
      gives the shifted B-spline of degree $N-1$; verdict stands, one defect with the other $\gamma = 0$ rows
      (`gamma-closed-range`)'
coverage:
- section: Abstract
  statement: any bell-shaped mask satisfying the basic sum rules gives a convergent monotonicity preserving scheme
  claims:
  - pitolli2014:thm1:random
  - pitolli2014:sect2:bell_masks_converge
- section: Abstract
  statement: to reach convexity preservation the first order divided difference scheme needs to be bell-shaped
  claims:
  - pitolli2014:sect6:convexity_needs_d1_bell
- section: Abstract
  statement: schemes of certain refinable functions with dilation 3 have shape-preserving properties of higher order
  claims:
  - pitolli2014:sect5:a_gamma_order
  - pitolli2014:sect2:masks11_convexity
- section: Sect. 1
  statement: ternary schemes converge faster / reduce the computational cost; improve smoothness with small support
  reason: 'not checkable: informal (the point count $\times 3$ per step is (2.2) itself)'
- section: Sect. 1
  statement: spline schemes are bell-shaped for any arity
  reason: 'not checkable under the paper''s definitions: (2.15) defines bell shape for ternary masks on $[0, 2(N+1)]$
    only; for the ternary B-splines see `sect2:bN_bell_shaped`'
- section: Sect. 1
  statement: cross-references [1,7,9,17], [2,3,13,16,19,20], [13], [15], [21], 'as defined in Section 2', '(see
    Section 3)', 'In Section 4', 'in Section 5'
  reason: 'checked by reading: every cited entry exists in the reference list with a matching title; the sections
    exist; the scheme-level citations have rows (`ref19`, `ref20`, `ref13`, `ref4`, `ref11`)'
- section: Sect. 2
  statement: '(2.1)-(2.7): scheme, convergence (2.3), limit notation, basic limit function, refinement equation,
    (2.7)'
  reason: 'definitions; (2.3) is used by every smoothness row (certified $C^0$ = convergence)'
- section: Sect. 2
  statement: '(2.8) basic sum rules necessary [12]; $a(z) = (1+z+z^2) d(z)$, $d(1) = 1$ ((2.9)-(2.10))'
  claims:
  - pitolli2014:eq2.8:factor_d1
- section: Sect. 2
  statement: '(2.11) $S_d \Delta \lambda = \Delta(S_a \lambda)$, (2.12)'
  claims:
  - pitolli2014:eq2.11:difference_scheme
- section: Sect. 2
  statement: '$S_a$ convergent if $S_d$ contractive; $a = (1+z+z^2)^{m+1}/3^m d$, $S_d$ contractive $\Rightarrow C^m$'
  claims:
  - pitolli2014:eq5.1:c2
  - pitolli2014:eq5.2:c4
  - pitolli2014:sect5:a_gamma6_c5
- section: Sect. 2
  statement: '(2.13) $\varphi_a^{(\ell)} = S_d^\ell \delta$'
  claims:
  - pitolli2014:eq2.13:derivative
- section: Sect. 2
  statement: '(2.14) $d^\ell = (1+z+z^2)^{-\ell} 3^\ell a$'
  claims:
  - pitolli2014:eq2.14:divided_difference_factor
- section: Sect. 2
  statement: (2.15) bell-shaped masks
  reason: 'definition; used literally by `bell_shaped_literal` rows and by `Mask.is_bell_shaped`'
- section: Sect. 2
  statement: positive mask with sum rules converges [8,14]; bell-shaped masks with (2.8) always convergent
  claims:
  - pitolli2014:sect2:positive_mask_converges
  - pitolli2014:sect2:bell_masks_converge
- section: Sect. 2
  statement: refinable functions of bell-shaped masks are positive
  claims:
  - pitolli2014:sect2:limit_functions_positive
- section: Sect. 2
  statement: '(2.16) $b_N(z) = (1+z+z^2)^{N+1}/3^N$ and (2.17) explicit coefficients [11]'
  claims:
  - pitolli2014:eq2.17:equals_eq2.16
  - pitolli2014:sect3:b3_printed
- section: Sect. 2
  statement: '$b_0 = \{1,1,1\}$, characteristic function of $[0,1]$, unique mask on $[0,2]$ with (2.8); no bell-shaped
    mask on $[0,2]$ with (2.8)'
  claims:
  - pitolli2014:sect2:b0_characteristic
  - pitolli2014:sect2:b0_sum_rules_not_bell
- section: Sect. 2
  statement: 'for $N \ge 1$, $b_N$ bell-shaped and satisfies the sum rules'
  claims:
  - pitolli2014:sect2:bN_bell_shaped
  - pitolli2014:sect2:bN_sum_rules
- section: Sect. 2
  statement: a wide family of ternary bell-shaped masks introduced in [11] (compact support, symmetry, smoothness)
  claims:
  - pitolli2014:sect2:ref11_ternary
  - pitolli2014:eq5.3:bell_shaped_interior
- section: Sect. 2
  statement: the masks in [11] generate monotonicity and convexity preserving approximations [11,16]
  claims:
  - pitolli2014:sect2:masks11_convexity
- section: Sect. 3
  statement: '(3.1), Definition 1, (3.2), (3.3); $S_a$ monotonicity preserving if $d$ positive'
  claims:
  - pitolli2014:eq3.2:difference_scheme
- section: Sect. 3
  statement: Theorem 1
  claims:
  - pitolli2014:thm1:random
- section: Sect. 3, proof of Theorem 1
  statement: '$d(z)$ Laurent polynomial of degree $2N$, $\mathrm{supp}\, d = [0, 2N]$'
  claims:
  - pitolli2014:thm1:d_support
- section: Sect. 3, proof of Theorem 1
  statement: '(3.4) $a_\alpha = d_\alpha + d_{\alpha-1} + d_{\alpha-2}$'
  claims:
  - pitolli2014:eq3.4:identity
- section: Sect. 3, proof of Theorem 1
  statement: '(3.5) $d_{3\alpha+r} = \sum \Delta a_{3\beta+r}$'
  claims:
  - pitolli2014:eq3.5:identity
- section: Sect. 3, proof of Theorem 1
  statement: '$(\Delta a)_\alpha > 0$ for $0 \le \alpha \le N$, so $d_\alpha > 0$ for $0 \le \alpha \le N$'
  claims:
  - pitolli2014:thm1:delta_a_positive
  - pitolli2014:thm1:d_positive_0_N
  - pitolli2014:thm1:d_positive
- section: Sect. 3, proof of Theorem 1
  statement: '$a_\alpha = a_{2(N+1)-\alpha} = d_{2N-\alpha+2} + d_{2N-\alpha+1} + d_{2N-\alpha}$'
  claims:
  - pitolli2014:thm1:symmetry_display
- section: Sect. 3, proof of Theorem 1
  statement: '$d_{2N-\alpha} = a_\alpha - d_{2N-\alpha+2} - d_{2N-\alpha+1}$; recursively $d_{2N-\alpha} = d_\alpha$,
    the claim follows'
  claims:
  - pitolli2014:thm1:recursion_display
  - pitolli2014:thm1:d_symmetric
- section: Sect. 3
  statement: '$a(\gamma, \zeta, \eta)$ satisfies (2.8); bell-shaped under $0 < \gamma < \zeta < \eta < 1-\gamma-\eta <
    1-2\zeta$'
  claims:
  - pitolli2014:sect3:abc_sum_rules
  - pitolli2014:sect3:abc_bell_region
- section: Sect. 3
  statement: '''$\gamma = 1/27, \beta = 4/27, \eta = 10/27$'' and ''$\gamma = 1/8, \beta = 3/16, \eta = 3/8$''
    (parameter name of $a(\gamma, \zeta, \eta)$)'
  claims:
  - pitolli2014:sect3:param_name_b3
  - pitolli2014:sect3:param_name_a_tilde
- section: Sect. 3
  statement: '$a(1/27, 4/27, 10/27)$ printed $= b_3$; $a(1/8, 3/16, 3/8)$ printed $= \tilde{a}$, bell-shaped'
  claims:
  - pitolli2014:sect3:abc_b3_member
  - pitolli2014:sect3:b3_printed
  - pitolli2014:sect3:a_tilde_printed
  - pitolli2014:sect3:a_tilde_bell_sum_rules
- section: Sect. 3, Fig. 1
  statement: 'caption and text: 4 iterations, starting sequence $\{0,5,8,9,8,5,0\}$ (count and data agree)'
  claims:
  - pitolli2014:fig1:iterations_caption_text
  - pitolli2014:fig1:data_caption_text
- section: Sect. 3, Fig. 1
  statement: '''the convex starting sequence'''
  claims:
  - pitolli2014:fig1:data_convex
- section: Sect. 4
  statement: '(4.1), (4.2) $\Delta^2 \lambda_\alpha = \lambda_\alpha - 2\lambda_{\alpha-1} + \lambda_{\alpha-2}$;
    Definition 2'
  reason: 'definitions; (4.2) is the $\Delta^2$ used by `data_property`, `shape_kept` and `difference_factor` rows
    (algebra checked by hand)'
- section: Sect. 4
  statement: '(4.3)-(4.4) $\Delta^2 \lambda^{k+1} = S_c \Delta^2 \lambda^k$, $c = (1+z+z^2)^{-2} 3a$'
  claims:
  - pitolli2014:eq4.4:factor
- section: Sect. 4
  statement: (4.4) read as the divided second-difference scheme
  reason: 'withdrawn: `pitolli2014:eq4.4:factor_divided` read $c$ as a divided-difference symbol, a labelling the
    paper does not use ((4.3) has the plain $\Delta^2$ of (4.2)); the factor 9 of (2.14) with $\ell = 2$ is the row
    `eq2.14:divided_difference_factor` and is evidence of erratum `eq4-4-factor`'
- section: Sect. 4
  statement: '$S_a$ convexity preserving if $c$ positive; Fig. 1: $S_{b_3}$ preserves convexity, $S_{\tilde{a}}$ does
    not'
  claims:
  - pitolli2014:fig1:b3_convexity
  - pitolli2014:fig1:a_tilde_convexity
- section: Sect. 4
  statement: 'convexity ensured if $d^1$ bell-shaped (same argument as Theorem 1)'
  claims:
  - pitolli2014:sect4:c_positive_if_d1_bell
- section: Sect. 4
  statement: 'bell-shaped $a$ with factor $(1+z+z^2)^2$ $\Rightarrow$ $d^1$ bell-shaped and with the sum rules'
  claims:
  - pitolli2014:sect4:d1_bell_if_factor2
  - pitolli2014:sect4:d1_sum_rules_if_factor2
- section: Sect. 4
  statement: '(4.5) $c = (1+z+z^2)^{-1} d^1$, a Laurent polynomial of degree $2(N-1)$'
  claims:
  - pitolli2014:eq4.5:factor
  - pitolli2014:eq4.5:degree
- section: Sect. 4
  statement: '(4.6) $d^1_\alpha = c_\alpha + c_{\alpha-1} + c_{\alpha-2}$, $0 \le \alpha \le 2N$'
  claims:
  - pitolli2014:eq4.6:identity
  - pitolli2014:sect4:d1_support
- section: Sect. 4
  statement: '(4.7) $c_{3\alpha+r} = \sum \Delta d^1_{3\beta+r}$'
  claims:
  - pitolli2014:eq4.7:identity
- section: Sect. 4
  statement: '$c$ symmetric and positive due to the bell shape of $d^1$'
  claims:
  - pitolli2014:sect4:c_symmetric
  - pitolli2014:sect4:c_positive_if_d1_bell
- section: Sect. 4
  statement: Theorem 2
  claims:
  - pitolli2014:thm2:random
- section: Sect. 4
  statement: '''at least $C^2$ (see (2.13))'''
  claims:
  - pitolli2014:thm2:c2
- section: Sect. 4
  statement: 'Theorem 2 allows us to conclude $S_{b_3}$ is convexity preserving (theorem reference exists)'
  claims:
  - pitolli2014:sect4:b3_convexity_theorem2
  - pitolli2014:sect4:theorem_refs
- section: Sect. 4
  statement: '... while $S_{\tilde{a}}$ is not (a sufficient condition used as necessary; location of erratum
    `convexity-necessity`, the conclusion itself holds)'
  claims:
  - pitolli2014:fig1:a_tilde_convexity
- section: Sect. 4
  statement: '$d^1$ of $b_3$ bell-shaped (cf. (2.16)); $d^1$ of $\tilde{a}$ neither bell-shaped nor (2.8)'
  claims:
  - pitolli2014:sect4:d1_b3_bell
  - pitolli2014:sect4:d1_a_tilde_not_bell
  - pitolli2014:sect4:d1_a_tilde_no_sum_rules
- section: Sect. 4, Table 1
  statement: 'caption ($b_3$ first row, $\tilde{a}$ second row), header $\alpha = 0, \dots, 6$ (7 entries =
    $\mathrm{supp}\, [0, 2N]$, $N = 3$), first row'
  claims:
  - pitolli2014:table1:d1_b3
- section: Sect. 4, Table 1
  statement: second row (one entry wrong, not shifted)
  claims:
  - pitolli2014:table1:d1_a_tilde
- section: Sect. 5
  statement: '[19,20]: [20] is the ternary three-point $C^2$ scheme (5.1), [19] the ternary $C^4$ scheme (5.2)'
  claims:
  - pitolli2014:sect5:ref20_three_point
  - pitolli2014:sect5:ref19_c4
- section: Sect. 5
  statement: '(5.1) printed, $C^2$; (5.2) printed (15 entries, $\alpha = 0, \dots, 14$), $C^4$'
  claims:
  - pitolli2014:eq5.1:printed
  - pitolli2014:eq5.1:c2
  - pitolli2014:eq5.2:printed
  - pitolli2014:eq5.2:c4
- section: Sect. 5
  statement: 'both masks bell-shaped; $\tilde{a}_2$ has just bell-shaped $d^1$, $d^2$; $\tilde{a}_4$ bell-shaped
    difference masks till order ''forth'''
  claims:
  - pitolli2014:sect5:a_tildes_bell
  - pitolli2014:eq5.1:bell_dd_1_2
  - pitolli2014:eq5.2:bell_dd_1_4
- section: Sect. 5
  statement: '''order forth'' (spelling of fourth)'
  reason: 'spelling only; the order it names is checked by `eq5.2:bell_dd_1_4` and `sect5:a_tilde_4_order`'
- section: Sect. 5
  statement: '$S_{\tilde{a}_2}$ monotonicity and convexity preserving; $S_{\tilde{a}_4}$ preserves differences till
    order forth'
  claims:
  - pitolli2014:sect5:a_tilde_2_order
  - pitolli2014:sect5:a_tilde_4_order
- section: Sect. 5
  statement: class of masks introduced in [11] (see also [16])
  claims:
  - pitolli2014:sect2:ref11_ternary
- section: Sect. 5
  statement: '(5.3) bell-shaped compactly supported masks, $0 \le \gamma \le 3/2$'
  claims:
  - pitolli2014:eq5.3:bell_shaped
  - pitolli2014:eq5.3:bell_shaped_gamma0
  - pitolli2014:eq5.3:bell_shaped_interior
- section: Sect. 5
  statement: '(5.3) index order $a_{\alpha,\gamma,N}$ vs $a_{\alpha,N,\gamma}$, also in the symbol before (5.4)'
  claims:
  - pitolli2014:eq5.3:index_order
  - pitolli2014:eq5.4:index_order
- section: Sect. 5
  statement: 'for any admissible $\gamma$, $S_{a_{\gamma,N}}$ converges and is $C^{N-1}$ [11]'
  claims:
  - pitolli2014:sect5:a_gamma_converges
  - pitolli2014:sect5:a_gamma_N1_smoothness
  - pitolli2014:sect5:a_gamma_N2_smoothness
  - pitolli2014:sect5:a_gamma_N3_smoothness
  - pitolli2014:sect5:a_gamma_N4_smoothness
  - pitolli2014:sect5:a_gamma_N5_smoothness
  - pitolli2014:sect5:a_gamma_N6_smoothness
- section: Sect. 5
  statement: (5.4) the symbol of (5.3)
  claims:
  - pitolli2014:eq5.3:equals_eq5.4
- section: Sect. 5
  statement: '$d^\ell_{\gamma,N}$, $1 \le \ell \le N-1$, all bell-shaped'
  claims:
  - pitolli2014:sect5:a_gamma_dd_bell
  - pitolli2014:sect5:a_gamma_dd_bell_gamma0
  - pitolli2014:sect5:a_gamma_dd_bell_interior
  - pitolli2014:eq5.4:bell_dd_gamma025_n3
- section: Sect. 5
  statement: 'shape-preserving properties of order $N-1$ ($\Delta^\ell = \Delta(\Delta^{\ell-1})$)'
  claims:
  - pitolli2014:sect5:a_gamma_order
- section: Sect. 5
  statement: optimal shape-preserving properties w.r.t. the mask support
  claims:
  - pitolli2014:sect5:optimal_order
- section: Sect. 5
  statement: 'the family contains $b_N$ and $\tilde{a}_2$: $b_N = a_{1,N}$; (5.1) = $a_{\gamma,3}$ at $\gamma =
    3/2^3$'
  claims:
  - pitolli2014:sect5:bN_is_a1N
  - pitolli2014:eq5.1:is_a_gamma3
  - pitolli2014:eq5.1:printed
- section: Sect. 5
  statement: '(5.2) approximately $a_{\gamma,6}$ at $\gamma = 3/2^7$, difference of the order of 3%'
  claims:
  - pitolli2014:eq5.2:is_a_gamma6
- section: Sect. 5
  statement: '$a_{\gamma,6}$ smoother ($C^5$ vs the $C^4$ of (5.2)) and preserves the sign till order fifth'
  claims:
  - pitolli2014:sect5:a_gamma6_c5
  - pitolli2014:eq5.2:c4
  - pitolli2014:sect5:a_gamma6_order
- section: Sect. 5, Figs. 2-4
  statement: 'captions: $C^1$ curves of $S_{a_{\gamma,2}}$, $C^2$ of $S_{a_{\gamma,3}}$, $\gamma = 0.75, 0.5, 0.25$
    (three values in each caption)'
  claims:
  - pitolli2014:fig2:c1_n2
  - pitolli2014:fig2:c2_n3
  - pitolli2014:fig3:c1_n2
  - pitolli2014:fig3:c2_n3
  - pitolli2014:fig4:c1_n2
  - pitolli2014:fig4:c2_n3
- section: Sect. 5, Figs. 2-4
  statement: 'B-spline curves of $S_{b_2}$, $S_{b_3}$ (Fig. 2), of $S_{b_2}$ only (Figs. 3, 4); line styles and
    colours; ''open polygon'', ''more realistic example'''
  reason: 'the figures and their control polygons are not available; the B-spline smoothness is `sect2:bN_bell_shaped`
    / (2.16)'
- section: Sect. 5, Fig. 4
  statement: '''$S_{a,\gamma,2}$'', ''$S_{a,\gamma,3}$''; also in the Fig. 5 text'
  claims:
  - pitolli2014:fig4:scheme_symbol
  - pitolli2014:sect5:scheme_symbol_fig5_text
- section: Sect. 5
  statement: '(5.5) the ternary 4-point scheme of [13]; $C^2$; convexity preserving for suitable $\mu$ [4]'
  claims:
  - pitolli2014:eq5.5:ref13_four_point
  - pitolli2014:eq5.5:c2
  - pitolli2014:eq5.5:ref4_convexity
  - pitolli2014:eq5.5:convexity
- section: Sect. 5, Fig. 5
  statement: 'caption: $C^2$ $S_{a_{\gamma,3}}$, $C^1$ $S_{a_{\gamma,2}}$, $\gamma = 0.25$ (caption and text agree),
    4-point scheme, $\mu = 7/81$'
  claims:
  - pitolli2014:fig5:c2_n3
  - pitolli2014:fig5:c1_n2
  - pitolli2014:fig5:gamma_caption_text
  - pitolli2014:sect6:ternary_4pt_c2
- section: Sect. 5, Fig. 5
  statement: '$S_{a_{\gamma,2}}$ curve closer to the control polygon than the 4-point curve'
  claims:
  - pitolli2014:fig5:closer_than_4pt
- section: Sect. 5, Fig. 6
  statement: 'caption: two iterations of $S_{a_{\gamma,3}}$, $\gamma = 0.25$, vs the binary analogue (cf. [10])
    (counts agree with Sect. 6)'
  claims:
  - pitolli2014:fig6:iterations_caption_text
  - pitolli2014:fig6:gamma_caption_text
- section: Sect. 6
  statement: 'bell-shaped masks preserve monotonicity; convexity needs bell-shaped $d^1$; higher orders with
    bell-shaped higher difference masks'
  claims:
  - pitolli2014:thm1:random
  - pitolli2014:sect6:convexity_needs_d1_bell
  - pitolli2014:sect5:a_gamma_order
- section: Sect. 6
  statement: binary combinations of B-spline masks cannot reach the B-spline smoothness (see [10,11])
  reason: 'not checkable from the paper: the class of binary combinations is defined in [10], not here'
- section: Sect. 6
  statement: '$S_{a_{\gamma,N}}$ have the same smoothness as the B-spline schemes and optimal shape-preserving
    properties'
  claims:
  - pitolli2014:sect6:same_smoothness_as_bsplines
  - pitolli2014:sect5:optimal_order
- section: Sect. 6
  statement: 'ternary 4-point scheme (5.5) $C^2$, binary 4-point $C^1$ (cf. [7])'
  claims:
  - pitolli2014:sect6:ternary_4pt_c2
  - pitolli2014:sect6:binary_4pt_c1
- section: Sect. 6
  statement: 'Fig. 6: binary 3-point approximating $C^2$ scheme (cf. [10])'
  claims:
  - pitolli2014:fig6:binary_c2
- section: Sect. 6
  statement: after two iterations the ternary curve is pleasant to see; applications to real-world images
  reason: 'not checkable: aesthetic / informal'
- section: Sect. 4 (also Abstract, Sect. 1)
  statement: '''This example shows that the assumptions on the mask in Theorem 1 are not sufficient to guarantee the
    convexity preservation'' (Abstract: ''convexity preservation is not guaranteed''; Sect. 1: ''not sufficient'')'
  claims:
  - pitolli2014:fig1:a_tilde_convexity
  - pitolli2014:sect3:a_tilde_bell_sum_rules
- section: Sect. 5, Fig. 5
  statement: '''even if the scheme $S_{a_{\gamma,2}}$ is not interpolatory'''
  reason: 'checked by hand: an interpolatory ternary mask has $a_{3\alpha} = \delta_{\alpha,0}$ (up to a shift);
    $a_{1/4,2}$ from (5.4) is positive on $[0, 6]$, so $a_0, a_3, a_6 > 0$ and it is not interpolatory'
- section: Sect. 5
  statement: 'the coefficient letter $\tilde{a}_\alpha$ used for both (5.1) and (5.2) (and the bold
    $\tilde{\mathbf{a}}$ of Sect. 3 for a third mask)'
  reason: 'notation overload, not an erratum: each display binds $\{\tilde{a}_\alpha\}$ to its own bold mask name
    ($\tilde{\mathbf{a}}_2$, $\tilde{\mathbf{a}}_4$), so no statement is ambiguous'
