$schema: "https://json-schema.org/draft/2020-12/schema"
description: config/sweeps.yaml of ternary-repro
type: object
additionalProperties: false
required: [sweep_scale, large_factor, chunk_size, test_data, sweeps]
properties:
  sweep_scale: {enum: [small, large]}
  large_factor: {type: integer, minimum: 1, maximum: 1000}
  chunk_size: {type: integer, minimum: 1}
  test_data:
    type: object
    additionalProperties:
      type: object
      required: [order, values]
      properties:
        order: {type: integer, minimum: 1}
        steps: {type: integer, minimum: 1, maximum: 8}
        values: {type: array, minItems: 3}
  sweeps:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
    additionalProperties:
      type: object
      required: [family, grid, compute]
      additionalProperties: false
      properties:
        family: {type: string}
        grid: {type: object, minProperties: 1}
        fixed: {type: object}
        region: {enum: [bell_shaped]}
        compute: {type: array}
        max_L: {type: integer, minimum: 1, maximum: 16}
        plot: {type: object}
        claims: {type: array}
