# What `make lint` runs (ruff.toml's formatter and linter, the venv's pinned ruff): `pre-commit install` once.
repos:
  - repo: local
    hooks:
      - id: lint
        name: make lint (ruff format --check, ruff check)
        entry: make lint
        language: system
        pass_filenames: false
        always_run: true
