# Conda environment with the same dependencies as pyproject.toml (tests/test_packaging.py checks).
name: ternary-repro
channels:
  - conda-forge
  - bioconda
dependencies:
  - python=3.11
  - numpy>=1.26
  - matplotlib>=3.8
  - mpmath>=1.3
  - pyyaml>=6
  - jsonschema>=4
  - python-flint>=0.6
  - numba>=0.60
  - snakemake>=9,<10
  - snakemake-executor-plugin-slurm>=1
  - jinja2>=3.1
  - latex2mathml>=3.81
  - pytest>=8
  - hypothesis>=6
  - mypy>=1.10
  - sphinx>=7
  - scipy>=1.11
  - pip
  - pip:
      - -e .
