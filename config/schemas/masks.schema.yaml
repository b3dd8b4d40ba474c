$schema: "https://json-schema.org/draft/2020-12/schema"
description: config/masks.yaml of ternary-repro
type: object
additionalProperties: false
required: [masks]
properties:
  masks:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [source]
      properties:
        source: {type: string}
        family: {type: string}
        params:
          type: object
          additionalProperties: {type: [string, integer]}
        coefficients: {type: [string, array], minLength: 1, minItems: 1}
        offset: {type: integer}
        arity: {type: integer, minimum: 2}
      oneOf:
        - required: [family]
        - required: [coefficients]
