$schema: "https://json-schema.org/draft/2020-12/schema"
description: config/claims.yaml of ternary-repro
type: object
additionalProperties: false
required: [tables, claims]
properties:
  tables: {type: object}
  claims:
    type: array
    minItems: 1
    items:
      type: object
      required: [id, location, quantity, published, kind]
      properties:
        id: {type: string, pattern: "^(pitolli2014|alshammari2025):[A-Za-z0-9_.]+:[A-Za-z0-9_.]+$"}
        location: {type: string}
        quantity: {type: string}
        kind: {type: string}
        note: {type: string}
