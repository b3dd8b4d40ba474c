$schema: "https://json-schema.org/draft/2020-12/schema"
description: config/findings.yaml of ternary-repro -- our own discoveries, computed with the ledger checkers
type: object
additionalProperties: false
required: [findings]
properties:
  findings:
    type: array
    items:
      type: object
      additionalProperties: false   # the kind arguments are checked per kind (subdiv.repro.config.check_claim_args)
      required: [id, topic, statement, kind, expected]
      properties:
        id: {type: string, pattern: "^[A-Za-z0-9_.]+:[A-Za-z0-9_.]+$"}
        topic: {type: string}
        statement: {type: string}
        kind: {type: string}
        expected: {description: "what we found, in the checker's published form"}
        evidence: {type: string}
        note: {type: string}
        # kind arguments (allowed per kind: subdiv.repro.config.KIND_ARGS)
        a: {}
        b: {}
        up_to_shift: {type: boolean}
        candidate: {type: string}
        x: {type: array}
        y: {type: array}
        mask: {type: string}
        masks: {type: array, items: {type: string}}
        family: {type: string}
        grid: {type: object, additionalProperties: {type: array}}
        fixed: {type: object, additionalProperties: {}}
        property: {type: string}
        order: {type: integer, minimum: 1}
        psi0: {}
        mode: {enum: [at_least, exact]}
        per_point_N_minus_1: {type: boolean}
        at_least: {type: boolean}
        curve: {type: string, description: "exact_range: a curve of results/regularity/exact_ranges.json"}
        k: {type: integer, minimum: 0}
        function: {enum: [g1, g2], description: "table2_closest: the function of Alshammari Table 2"}
        errors_claim: {type: string, description: "table2_closest: the ledger row whose published values are the printed errors"}
        orders_claim: {type: string, description: "table2_closest: the ledger row whose published values are the printed orders (i0 = 2..7)"}
