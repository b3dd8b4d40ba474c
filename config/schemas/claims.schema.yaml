$schema: "https://json-schema.org/draft/2020-12/schema"
description: config/claims.yaml of ternary-repro (see config/README.md and subdiv.repro.ledger / subdiv.repro.checks_*)
type: object
additionalProperties: false
required: [tables, claims]
$defs:
  rational: {type: [string, integer]}
properties:
  tables:
    type: object
    additionalProperties: false
    required: [pitolli2014_table1, pitolli2014_a_gamma_range, alshammari2025_table1, alshammari2025_table2, alshammari2025_theorem4, alshammari2025_examples]
    properties:
      pitolli2014_table1:
        type: object
        additionalProperties: false
        required: [location, rows]
        properties:
          location: {type: string}
          rows:
            type: array
            items:
              type: object
              additionalProperties: false
              required: [mask, printed]
              properties: {mask: {type: string}, printed: {type: array, items: {$ref: "#/$defs/rational"}}}
      alshammari2025_table1:
        type: object
        additionalProperties: false
        required: [location, general_constant, general_psi, psi0, psi1]
        properties:
          location: {type: string}
          general_constant: {type: array}
          general_psi: {type: array}
          psi0: {type: array}
          psi1: {type: array}
      alshammari2025_table2:
        type: object
        additionalProperties: false
        required: [location, g1, g2]
        properties: {location: {type: string}, g1: {type: array}, g2: {type: array}}
      pitolli2014_a_gamma_range:
        type: object
        additionalProperties: false
        required: [location, gamma]
        properties:
          location: {type: string}
          gamma: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/rational"}}
      alshammari2025_theorem4:
        type: object
        additionalProperties: false
        required: [location, ranges]
        properties:
          location: {type: string}
          ranges:
            type: array
            items:
              type: object
              additionalProperties: false
              required: [k, printed]
              properties: {k: {type: integer, minimum: 0}, printed: {type: array, minItems: 2, maxItems: 2}}
      alshammari2025_examples:
        type: object
        additionalProperties: false
        required: [location, examples]
        properties:
          location: {type: string}
          examples:
            type: array
            items:
              type: object
              additionalProperties: false
              required: [name, order, candidate, x, y, printed_differences]
              properties:
                name: {type: string}
                order: {type: integer, minimum: 1}
                candidate: {type: string}
                x: {type: array}
                y: {type: array}
                printed_differences: {type: array}
  claims:
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [id, location, quote, quantity, published, kind]
      properties:
        # what the paper says
        id: {type: string, pattern: "^(pitolli2014|alshammari2025):[A-Za-z0-9_.]+:[A-Za-z0-9_.]+$"}
        location: {type: string, minLength: 1}
        quote: {type: string, minLength: 1, description: "verbatim from the paper's .md text; '[...]' joins two places"}
        quantity: {type: string, minLength: 1}
        published: {description: "what the quote states, as printed"}
        # how it is checked
        kind: {type: string}
        corrected: {description: "a published value the checker accepts (mismatches; tested), null if none exists"}
        perturbed: {description: "a published value the checker must reject (overrides the generic perturbation)"}
        explain: {type: string}
        note: {type: string}
        rd_printed:
          description: "alshammari_identity eq6: R_D as printed before (6)"
          type: object
          additionalProperties: false
          required: [coefficients, offset]
          properties: {coefficients: {type: string}, offset: {type: integer}}
        evidence: {type: string, description: "results path (relative to results/) of the file that shows the computation"}
        reason: {type: string}
        # kind arguments (which ones a kind takes: subdiv.repro.config.KIND_ARGS)
        candidate: {type: string}
        count: {type: integer, minimum: 1, maximum: 1000}
        seed: {type: integer}
        tau: {$ref: "#/$defs/rational"}
        level: {type: integer, minimum: 0, maximum: 8}
        x: {type: array}
        a: {}
        b: {}
        at_least: {type: boolean}
        beta: {type: integer}
        compare: {enum: [less, equal]}
        data: {type: array}
        divided: {type: boolean}
        divided_difference: {type: integer, minimum: 1}
        equal: {type: boolean}
        equation: {enum: [eq6, eq7, eq9, eq15]}
        factor: {type: integer, minimum: 1, maximum: 3}
        family: {type: string}
        fixed: {type: object, additionalProperties: {}, description: "family parameters (names checked per family: subdiv.repro.config)"}
        function: {enum: [g1, g2]}
        grid: {type: object, additionalProperties: {type: array}, description: "family parameter -> values (names checked per family)"}
        h: {$ref: "#/$defs/rational"}
        i0: {type: array, items: {type: integer, minimum: 1}}
        index: {type: integer, minimum: 0}
        k: {type: integer, minimum: 0}
        left: {type: array}
        right: {type: array}
        path: {type: array}
        mask: {type: string}
        masks: {type: array, items: {type: string}}
        max_N: {type: integer, minimum: 1}
        mode: {enum: [at_least, exact]}
        order: {type: integer, minimum: 1}
        orders: {type: array, items: {type: integer}}
        per_point_N_minus_1: {type: boolean}
        property: {type: string}
        psi0: {}
        psi_range: {type: array, minItems: 2, maxItems: 2}
        psi_rule: {enum: [lemma1, eq5, theorem5]}
        q: {type: array}
        result: {type: string}
        statement: {enum: [theorem6, lemma2, theorem7, eq26]}
        steps: {type: integer, minimum: 1}
        theorem: {enum: [1, 2]}
        up_to_shift: {type: boolean}
        # subdiv.repro.checks_accuracy (Alshammari Sects. 1-4, Table 2)
        measure: {enum: [orders, values]}
        variant: {enum: [eq13, d2_order]}
        # proof_step (subdiv.repro.checks_proofs): a displayed relation of a proof, checked exactly
        relation: {type: string, description: "'lhs == rhs' | 'lhs <= rhs' | 'lhs >= rhs' in the proof_step expression language"}
        assume: {type: array, items: {type: string}}
        c: {type: array}
        c_min: {type: string}
        defs: {type: object, additionalProperties: {type: string}}
        indices: {type: array, items: {type: integer}, minItems: 2, maxItems: 2}
        levels: {type: array, items: {type: integer, minimum: 0, maximum: 4}}
        readings: {type: array}
        sample: {enum: [random, increasing, convex]}
        var: {type: string}
        labels: {type: array, items: {type: string}, description: "printed_label: the labels the paper defines"}
        box_power: {type: integer, minimum: 0, description: "quotient_factor (subdiv.repro.checks_algebra): extra power of (1+z+z^2)"}
        step: {type: string, description: "random_bell_step (subdiv.repro.checks_theorems): the proof line"}
        y: {type: array}
