# The two commands a newcomer runs: `make report` and `make test`.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
CASE   ?= cases/paper-sample.yaml

.PHONY: report test lint bench charts clean system-packages mutation

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e .
	touch $@

$(VENV)/.installed-test: $(VENV)/.installed
	$(PY) -m pip install --quiet -e '.[test]'
	touch $@

report: $(VENV)/.installed
	$(VENV)/bin/gustreport run $(CASE) --out out

# Debian's poppler-utils and chromium, installed when missing (scripts/system-packages.sh).
system-packages:
	@bash scripts/system-packages.sh

test: $(VENV)/.installed-test system-packages
	$(PY) -m pytest -q

lint: $(VENV)/.installed-test
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .

# Mutation testing (docs/testing.md): mutmut over gustreport/core, then every number of
# the regulation tables, at low priority; not part of CI. The last runs took 27 to 30 min
# on a quiet 2-core machine, up to 46 min beside other work (docs/testing.md, "Last
# run"); mutmut keeps its results, so an interrupted run resumes where it stopped.
$(VENV)/.installed-mutation: $(VENV)/.installed-test
	$(PY) -m pip install --quiet -e '.[test,mutation]'
	touch $@

mutation: $(VENV)/.installed-mutation
	-nice -n 10 $(VENV)/bin/mutmut run --max-children 2
	$(PY) scripts/mutation_report.py --survivors
	-nice -n 10 $(PY) scripts/mutate_regulations.py

bench: $(VENV)/.installed-test
	$(PY) benchmarks/integrals.py

clean:
	rm -rf $(VENV) out/*/ .pytest_cache
