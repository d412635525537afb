# Two commands for a fresh Linux/macOS machine with Python 3:
#   make lab    open JupyterLab on the notebooks (creates .venv on first use)
#   make test   run the whole test suite in the same environment

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: lab test lint bench clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --upgrade pip
	$(PY) -m pip install -e '.[test]'
	touch $(STAMP)

lab: $(STAMP)
	$(PY) -m jupyter lab --ip=127.0.0.1 --notebook-dir=notebooks

test: $(STAMP)
	$(PY) -m ruff check .
	$(PY) -m pytest

lint: $(STAMP)
	$(PY) -m ruff check .

bench: $(STAMP)
	$(PY) benchmarks/solve.py

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis
