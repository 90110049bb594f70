# One entry point. Every target sets up what it needs first, so a fresh clone needs one
# command for each.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
INSTALLED := $(VENV)/.installed

.PHONY: setup test bench demo clean

setup: $(INSTALLED)

$(INSTALLED): pyproject.toml constraints.txt
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -c constraints.txt -e '.[test]'
	touch $@

test: setup
	$(PY) -m pytest

bench: setup
	$(PY) benchmarks/stl_speed.py
	$(PY) benchmarks/nl_accuracy.py
	$(PY) benchmarks/nl_speed.py

demo: setup
	$(VENV)/bin/dialoguestl formula "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))" \
		--state lamp=off --demo examples/running_example_demo.json

clean:
	rm -rf $(VENV) build src/*.egg-info .pytest_cache .hypothesis
