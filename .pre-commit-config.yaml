# The checks tests/test_style.py runs, before each commit: `pip install pre-commit && pre-commit install`.
# Local hooks use the tools pinned in requirements.lock (no second set of versions to keep in step).
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: ruff check --fix
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format
        entry: ruff format
        language: system
        types: [python]
      - id: snakefmt
        name: snakefmt
        entry: snakefmt
        language: system
        files: (^Snakefile$|\.smk$)
