# Runs the project's CI entry point, .ci/run (system packages, then
# `make test`: book build, pytest, strict nbval, browser test), on every
# supported Python.
name: CI

on:
  push:
  pull_request:
  workflow_dispatch:

concurrency:
  group: ${{ github.workflow }}-${{ github.ref }}
  cancel-in-progress: true

permissions:
  contents: read

jobs:
  test:
    name: Python ${{ matrix.python-version }}
    runs-on: ubuntu-latest
    strategy:
      fail-fast: false
      matrix:
        python-version: ["3.11", "3.12", "3.13"]
    env:
      CI: "true"
    steps:
      - uses: actions/checkout@v4
        with:
          persist-credentials: false

      - uses: actions/setup-python@v5
        id: setup-python
        with:
          python-version: ${{ matrix.python-version }}

      # The Makefile would otherwise prefer any python3.11 on PATH; PYTHON
      # makes it build .venv with this job's interpreter.
      - name: Run .ci/run
        env:
          PYTHON: ${{ steps.setup-python.outputs.python-path }}
        run: bash .ci/run
