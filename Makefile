# Entry points for users and CI. Every target bootstraps first (idempotent: a second run only checks).
VENV ?= .venv
PY := $(VENV)/bin/python

# The default experiment: one sphere, MUSEL, 300 iterations on the paper's test grid (simulated once, then cached).
RUN_ARGS ?= --task one_sphere --strategy musel --seed 0 --n-iter 300 --eval-every 25
# Extra pytest options, e.g. PYTEST_ARGS="--record-suite=results/suite_runs.json" (tests/cpu_accounting.py).
PYTEST_ARGS ?=

.PHONY: setup test run run-in-process bench calibrate scene clean

setup:
	@bash scripts/bootstrap.sh

test: setup
	$(PY) -m pytest $(PYTEST_ARGS)

run: setup
	bash scripts/start_nodes.sh --domain-id auto -- $(VENV)/bin/musel-run $(RUN_ARGS)

run-in-process: setup
	$(VENV)/bin/musel-run --in-process $(RUN_ARGS)

bench: setup
	$(PY) scripts/bench/bench_sim.py --paper-grid
	$(PY) scripts/bench/bench_learner.py
	$(PY) scripts/bench/bench_family_cost.py
	$(PY) scripts/bench/bench_services.py
	bash scripts/start_nodes.sh --domain-id auto -- $(PY) scripts/bench/bench_loop.py
	$(PY) scripts/bench/bench_study.py

# The cost model of the study estimate, measured on real lockstep groups (~20 min; after a change of code or machine).
calibrate: setup
	$(VENV)/bin/musel-study calibrate

scene: setup
	$(PY) scripts/tools/render_scene.py --task one_sphere --out results/scene_one_sphere.png
	$(PY) scripts/tools/render_scene.py --task two_sphere --out results/scene_two_sphere.png
	$(PY) scripts/tools/render_scene.py --task box --out results/scene_box.png

clean:
	rm -rf $(VENV) .pytest_cache
