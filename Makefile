# animat: `make demo` and `make test` set everything up from nothing.
VENV    ?= .venv
PY      := $(VENV)/bin/python
STAMP   := $(VENV)/.deps-stamp
export PYO3_PYTHON := $(abspath $(PY))
# A fresh clone gains nothing from incremental caches, which double the target folder.
export CARGO_INCREMENTAL ?= 0
# mkdocs-material prints a banner about its successor on every build.
export NO_MKDOCS_2_WARNING := 1

.PHONY: demo test develop lint rust-test py-test docs layers bench clean

$(PY):
	python3 -m venv $(VENV)

# Requirements read from pyproject.toml (the one list of them): the package's dependencies,
# then those of the extras named after it.
REQUIREMENTS = $(PY) -c "import sys, tomllib; p = tomllib.load(open('pyproject.toml', 'rb'))['project']; \
	print('\n'.join(p['dependencies'] + [r for e in sys.argv[1:] for r in p['optional-dependencies'][e]]))"

# The dependencies and the `dev` and `ray` extras, installed before the first build.
$(STAMP): pyproject.toml | $(PY)
	$(PY) -m pip install --quiet --upgrade pip
	$(REQUIREMENTS) dev ray > $(VENV)/requirements.txt
	$(PY) -m pip install --quiet -r $(VENV)/requirements.txt
	touch $(STAMP)

# Builds the native module (release) and installs the package into the venv, editable.
develop: $(STAMP)
	@echo "building the native module (release; a few minutes the first time)"
	VIRTUAL_ENV=$(abspath $(VENV)) $(VENV)/bin/maturin develop --release

# The project's main job: paper 000's brain learns its map by exploring, then homes.
demo: develop
	$(VENV)/bin/animat run homing --out runs/demo

lint: develop
	cargo fmt --all --check
	cargo clippy --workspace --all-targets -- -D warnings
	$(VENV)/bin/ruff check python tests benchmarks examples tools
	$(VENV)/bin/ruff format --check python tests benchmarks examples tools

layers:
	bash .ci/check_layers.sh

rust-test:
	cargo test

# On every core: the tests are independent (each writes under its own tmp_path).
py-test: develop
	$(PY) -m pytest -q -n auto

# The documentation site in site/, strict: a broken link, reference or anchor fails; the
# tutorials' code runs while it builds and their figures are the ones it draws.
docs: develop
	$(VENV)/bin/mkdocs build --strict --quiet

test: lint layers rust-test py-test docs

bench: develop
	cargo bench -p animat-world -p animat-sim
	$(REQUIREMENTS) bench > $(VENV)/requirements-bench.txt
	$(PY) -m pip install --quiet -r $(VENV)/requirements-bench.txt
	$(PY) benchmarks/bench_simulate.py

clean:
	rm -rf $(VENV) target runs site
