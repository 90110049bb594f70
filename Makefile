# One entry point. Every target sets up what it needs first, so a fresh clone needs one
# command for each.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
INSTALLED := $(VENV)/.installed
# The tests also run the Ray extra (benchmarks and sweeps on a cluster) on a local instance.
RAY_INSTALLED := $(VENV)/.installed-ray
# The browser tests drive Debian's Chromium (never a browser download).
CHROMIUM := /usr/bin/chromium
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
APT := DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get

.PHONY: setup test bench bench-rl demo serve screenshots clean
# The language benchmarks `make bench` runs (benchmarks/NAME.json; reports in benchmarks/results/).
SETS := dev dev_shapes dev_shapes_2 dev_shapes_3 dev_shapes_4 dev_shapes_5 dev_shapes_6 dev_shapes_7 dev_shapes_8 \
	dev_shapes_9 dev_shapes_10 dev_shapes_11 dev_paper_outside dev_paper_outside_2 dev_paper_outside_3 \
	dev_paper_outside_4 dev_paper_outside_5 dev_paper_outside_6 dev_paper_outside_7 dev_paper_outside_8 \
	dev_paper_outside_9 dev_paper_outside_10 dev_paper_outside_11 cleanup_dev drone_dev cleanup_crowd_dev heldout \
	heldout_paper cleanup_heldout drone_heldout cleanup_dev_2 drone_dev_2 warehouse_dev office_dev bakery_dev lab_dev \
	postoffice_dev hotel_dev cleanup_heldout_2 drone_heldout_2 clinic_heldout kitchen_heldout garage_heldout \
	clinic_deliveries_heldout kitchen_deliveries_heldout museum_heldout small_office_dev library_dev lifts_heldout \
	drone_dev_3 hospital_dev drone_heldout_3 cafe_heldout \
	drone_dev_4 ferry_dev cleanup_heldout_3 school_heldout carehome_dev community_heldout \
	townhall_dev theatre_dev vets_heldout brewery_dev firestation_heldout supermarket_dev datacentre_dev station_heldout

setup: $(INSTALLED)

$(INSTALLED): pyproject.toml constraints.txt
	@echo "Setting up $(VENV): DialogueSTL and its pinned dependencies (the first time takes a few minutes)"
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --disable-pip-version-check --progress-bar on -c constraints.txt -e '.[test]'
	touch $@

$(RAY_INSTALLED): $(INSTALLED)
	$(PY) -m pip install --disable-pip-version-check --progress-bar on -c constraints.txt -e '.[test,ray]'
	touch $@

$(CHROMIUM):
	$(APT) install -y -qq --no-install-recommends chromium || \
		($(APT) update -qq && $(APT) install -y -qq --no-install-recommends chromium)

test: setup $(RAY_INSTALLED) $(CHROMIUM)
	$(PY) -m pytest

bench: setup
	$(PY) benchmarks/stl_speed.py
	$(PY) benchmarks/nl_accuracy.py
	$(PY) benchmarks/nl_speed.py
	$(PY) benchmarks/planner.py
	$(PY) benchmarks/startup.py
	$(PY) benchmarks/session.py
	$(PY) benchmarks/policy.py
	$(PY) benchmarks/server_memory.py
	$(PY) benchmarks/readings.py
	$(VENV)/bin/dialoguestl bench benchmarks/paper/tasks.json --json benchmarks/results/paper_tasks.json \
		--markdown benchmarks/results/paper_tasks.md
	# every set in one call: its workers (one per core) load the models once, not once per set
	$(VENV)/bin/dialoguestl bench $(SETS:%=benchmarks/%.json) --json benchmarks/results \
		--markdown benchmarks/results > /dev/null  # the held-out sets' misses are not for reading
	for set in $(SETS); do grep '^| overall' benchmarks/results/$$set.md; done
	$(PY) benchmarks/long_tasks.py  # (after the sets: it reads their stored session times)

bench-rl: setup
	$(PY) benchmarks/rl.py

demo: setup
	$(VENV)/bin/dialoguestl learn "Turn on the lamp and then pick up the purple cube" \
		--state lamp=off --demo examples/running_example_demo.json \
		--user "oracle:F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"

serve: setup
	$(VENV)/bin/dialoguestl serve

screenshots: setup $(CHROMIUM)
	DIALOGUESTL_SCREENSHOTS=docs $(PY) -m pytest tests/web/test_browser.py

clean:
	rm -rf $(VENV) build src/*.egg-info .pytest_cache .hypothesis
