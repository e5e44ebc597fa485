# Environment of every rule for `snakemake --use-conda`: the sphrc package and its
# dependencies (pyproject.toml). The local default (make study) uses the project's .venv.
channels:
  - conda-forge
dependencies:
  - python>=3.11
  - pip
  - pip:
      - -e ../..
