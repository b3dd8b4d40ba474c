# Every named mask of both papers.  Either a family of subdiv.families with exact parameters
# (quoted text, e.g. "1/4"), or explicit exact coefficients (low to high index) with the index
# `offset` of the first one and the `arity`.  `source` says where the mask is in the paper.
masks:
  # --- Pitolli (2014) ---------------------------------------------------------------
  b0:        {family: bspline, params: {N: 0}, source: "Pitolli eq. (2.16), $N = 0$"}
  b1:        {family: bspline, params: {N: 1}, source: "Pitolli eq. (2.16), $N = 1$"}
  b2:        {family: bspline, params: {N: 2}, source: "Pitolli eq. (2.16), $N = 2$"}
  b3:        {family: bspline, params: {N: 3}, source: "Pitolli eq. (2.16), $N = 3$; Sect. 3"}
  a_tilde:
    coefficients: "1/8 3/16 3/8 1/2 5/8 1/2 3/8 3/16 1/8"
    offset: 0
    arity: 3
    source: "Pitolli Sect. 3, $a(1/8, 3/16, 3/8)$"
  b4:        {family: bspline, params: {N: 4}, source: "Pitolli eq. (2.16), $N = 4$ (for the $R_A$ relation)"}
  abc_b3:    {family: pitolli_abc, params: {gamma: "1/27", zeta: "4/27", eta: "10/27"}, source: "Pitolli Sect. 3, $a(1/27, 4/27, 10/27)$"}
  abc_a_tilde: {family: pitolli_abc, params: {gamma: "1/8", zeta: "3/16", eta: "3/8"}, source: "Pitolli Sect. 3, $a(1/8, 3/16, 3/8)$"}
  a_g1_n3:   {family: a_gamma_n, params: {gamma: "1", N: 3}, source: 'Pitolli eq. (5.4), $\gamma = 1$'}
  a_g3o8_n3: {family: a_gamma_n, params: {gamma: "3/8", N: 3}, source: 'Pitolli Sect. 5, $a_{\gamma,3}$ at $\gamma = 3/2^3$'}
  a_tilde_2:  {family: a_tilde_2, params: {}, source: "Pitolli eq. (5.1)"}
  a_tilde_4:  {family: a_tilde_4, params: {}, source: "Pitolli eq. (5.2)"}
  a_g075_n2:  {family: a_gamma_n, params: {gamma: "3/4", N: 2}, source: "Pitolli eq. (5.4), Figs. 2-4"}
  a_g050_n2:  {family: a_gamma_n, params: {gamma: "1/2", N: 2}, source: "Pitolli eq. (5.4), Figs. 2-4"}
  a_g025_n2:  {family: a_gamma_n, params: {gamma: "1/4", N: 2}, source: "Pitolli eq. (5.4), Figs. 2-5"}
  a_g075_n3:  {family: a_gamma_n, params: {gamma: "3/4", N: 3}, source: "Pitolli eq. (5.4), Figs. 2-4"}
  a_g050_n3:  {family: a_gamma_n, params: {gamma: "1/2", N: 3}, source: "Pitolli eq. (5.4), Figs. 2-4"}
  a_g025_n3:  {family: a_gamma_n, params: {gamma: "1/4", N: 3}, source: "Pitolli eq. (5.4), Figs. 2-6"}
  a_g3o128_n6: {family: a_gamma_n, params: {gamma: "3/128", N: 6}, source: 'Pitolli Sect. 5, $a_{\gamma,6}$ at $\gamma = 3/2^7$'}
  four_point_7o81: {family: four_point_ternary, params: {mu: "7/81"}, source: 'Pitolli eq. (5.5), $\mu = 7/81$, Fig. 5'}
  binary_analogue_g025: {family: binary_analogue_a_gamma, params: {gamma: "1/4", N: 3}, source: "Pitolli Fig. 6 (our reading of the binary analogue, see subdiv.families)"}
  # --- Alshammari et al. (2025) -----------------------------------------------------
  ra_0:      {family: alshammari, params: {psi0: "0"}, source: 'Alshammari Table 1, $\psi_0 = 0$ ($R_D$)'}
  ra_1:      {family: alshammari, params: {psi0: "1"}, source: 'Alshammari Table 1, $\psi_0 = 1$ (''$R_B$'')'}
  ra_m1o5:   {family: alshammari, params: {psi0: "-1/5"}, source: "Alshammari Fig. 4 ($C^0$ label)"}
  ra_2o7:    {family: alshammari, params: {psi0: "2/7"}, source: "Alshammari Figs. 1, 6"}
  ra_3o7:    {family: alshammari, params: {psi0: "3/7"}, source: "Alshammari Figs. 1, 5, 6"}
  ra_4o7:    {family: alshammari, params: {psi0: "4/7"}, source: "Alshammari Figs. 1, 5, 6"}
  ra_5o7:    {family: alshammari, params: {psi0: "5/7"}, source: "Alshammari Figs. 1, 3-6"}
  ra_6o7:    {family: alshammari, params: {psi0: "6/7"}, source: "Alshammari Figs. 1, 3, 5, 6"}
  ra_symbol_3o7: {family: alshammari_symbol, params: {psi0: "3/7"}, source: 'Alshammari eq. (8), $\psi_0 = 3/7$'}
  rd_4pt:    {family: deslauriers_dubuc, params: {points: 4, arity: 3}, source: "Alshammari $R_D$ (ref. [6]), from Lagrange interpolation"}
  rb_sect5:  {family: alshammari_b_mask_sect5, params: {}, source: "Alshammari Sect. 5, mask B of eq. (15)"}
  rb_remark1:
    coefficients: "1/27 1/9 7/27 10/27 13/27 13/27 10/27 7/27 1/9 1/27"
    offset: -5
    arity: 3
    source: "Alshammari Remark 1, $R_B$ mask as printed (10 entries)"
  # --- added for the complete ledger -------------------------------------------------
  a_g3o2_n3: {family: a_gamma_n, params: {gamma: "3/2", N: 3}, source: 'Pitolli eq. (5.4), endpoint $\gamma = 3/2$'}
  dd4_binary: {family: deslauriers_dubuc, params: {points: 4, arity: 2}, source: "Pitolli Sect. 6, the binary 4-point scheme (cf. [7])"}
