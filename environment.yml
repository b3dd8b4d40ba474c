# Conda environment with the same dependencies as pyproject.toml (tests/test_packaging.py checks):
# the library's, the 'workflow' extra's, and the test and formatter tools.
name: ternary-repro
channels:
  - conda-forge
  - bioconda
dependencies:
  - python=3.11
  # the library
  - numpy>=1.26
  - matplotlib>=3.8
  - mpmath>=1.3
  - scipy>=1.11
  - python-flint>=0.6
  - numba>=0.60
  # the workflow extra
  - pyyaml>=6
  - jsonschema>=4
  - snakemake>=9,<10
  - snakemake-executor-plugin-slurm>=1
  - jinja2>=3.1
  - latex2mathml>=3.81
  - pandas>=2.1
  - tabulate>=0.9
  # tests and formatters
  - pytest>=8
  - hypothesis>=6
  - mypy>=1.10
  - sphinx>=7
  - ruff>=0.6
  - snakefmt>=0.10
  - pip
  - pip:
      - -e .
