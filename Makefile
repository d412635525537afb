# Two commands for a fresh Linux/macOS machine with Python 3:
#   make lab    open JupyterLab on the student notebooks (creates .venv on first use)
#   make test   run the whole test suite in the same environment

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
# Jupyter refuses to run as root unless told; containers often are root.
ROOT_OK := $(if $(filter 0,$(shell id -u 2>/dev/null)),--allow-root,)
# nbval: every notebook, solution and student versions, in this environment's kernel;
# a per-cell timeout, and `timeout` bounds the whole run. tests/conftest.py then runs each
# solution notebook's cells a second time in the same kernel ("Run All" twice) and reads the
# key answers from every notebook's kernel: keep `tests` on the same pytest command line.
NBVAL  := --nbval-lax --nbval-current-env --nbval-cell-timeout=300 --durations=12
# Jupyter settings for the live explorers (jupyter-config/README.md): the kernel's websocket
# without Nagle's 40 ms delay, and JupyterLab's kernel indicator left alone by widget messages.
JUPYTER_CONFIG := JUPYTER_CONFIG_PATH="$(CURDIR)/jupyter-config$(if $(JUPYTER_CONFIG_PATH),:$(JUPYTER_CONFIG_PATH))"
# pytest-xdist: JOBS worker processes (2 cores here and on CI; JOBS=0 runs in one process).
# --dist loadfile keeps each file on one worker, in order (a notebook's cells and its second
# run in one kernel, a browser module's JupyterLab); tests/conftest.py hands out the heaviest
# files first, and --no-loadscope-reorder keeps that order.
JOBS   ?= 2
XDIST  := -n $(JOBS) --dist loadfile --no-loadscope-reorder

.PHONY: lab lab-solutions present html test lint bench bench-browser student notebooks clean

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --upgrade pip
	$(PY) -m pip install -e '.[test,grading,hub]'
	touch $(STAMP)

# npm packages for the tests (node_modules/ is git-ignored): axe-core for the accessibility
# tests (package.json) and configurable-http-proxy for the JupyterHub tests
# (deploy/jupyterhub/package.json, also what a hub machine installs).
NPM_STAMP := node_modules/.installed
$(NPM_STAMP): package.json package-lock.json deploy/jupyterhub/package.json deploy/jupyterhub/package-lock.json
	npm ci --no-audit --no-fund
	cd deploy/jupyterhub && npm ci --no-audit --no-fund
	touch $(NPM_STAMP)

lab: $(STAMP)
	$(JUPYTER_CONFIG) $(PY) -m jupyter lab --ip=127.0.0.1 --notebook-dir=notebooks/student $(ROOT_OK)

lab-solutions: $(STAMP)
	$(JUPYTER_CONFIG) $(PY) -m jupyter lab --ip=127.0.0.1 --notebook-dir=notebooks/solutions $(ROOT_OK)

# Lecture mode: the explorers with Voila (outputs and widgets, no code) on 127.0.0.1.
# `make present LARGE=1` enlarges figures and text for a projector.
present: $(STAMP)
	VDLAB_SCALE=$(if $(LARGE),1.6,1) $(JUPYTER_CONFIG) $(PY) -m voila \
	    notebooks/lecture/explorers.ipynb --Voila.ip=127.0.0.1 --port=8866 --no-browser \
	    --strip_sources=True

# Static pages for instructors to post: the executed solution notebooks as HTML, in
# build/html/. Animations play there (no kernel needed); each explorer shows its
# default state as a picture.
# The template (vdlab/templates/vdlab_html) adds each picture's alt text and colours at
# WCAG AA contrast to nbconvert's lab template.
HTML_TEMPLATE := --TemplateExporter.extra_template_basedirs=vdlab/templates --template vdlab_html
html: $(STAMP)
	$(PY) -m jupyter nbconvert --to html --execute --output-dir build/html $(HTML_TEMPLATE) \
	    --ExecutePreprocessor.store_widget_state=False notebooks/solutions/*.ipynb

test: $(STAMP) $(NPM_STAMP)
	$(PY) -m ruff check .
	MPLBACKEND=Agg timeout 1800 $(PY) -m pytest $(NBVAL) $(XDIST) tests notebooks/solutions notebooks/student notebooks/lecture

lint: $(STAMP)
	$(PY) -m ruff check .

bench: $(STAMP)
	$(PY) benchmarks/solve.py
	$(PY) benchmarks/explore.py
	$(PY) benchmarks/animate.py

bench-browser: $(STAMP)
	$(PY) benchmarks/browser.py

# Regenerate the student notebooks from the solution notebooks.
student: $(STAMP)
	$(PY) -m vdlab.student

# Re-run the solution notebooks, store their NBVAL_CHECK_OUTPUT outputs (no other output,
# no widget state), then regenerate the student notebooks. `make notebooks NB=02_quarter_car.ipynb`
# re-runs that one notebook only (NB may list several, separated by spaces).
notebooks: $(STAMP)
	$(PY) -m vdlab.student --execute $(foreach nb,$(NB),--only $(nb))

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis node_modules
