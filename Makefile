# Entry points for users and CI. Every target bootstraps first (idempotent: a second run only checks).
VENV ?= .venv
PY := $(VENV)/bin/python

.PHONY: setup test bench scene clean

setup:
	@bash scripts/bootstrap.sh

test: setup
	$(PY) -m pytest

bench: setup
	$(PY) scripts/bench_sim.py --paper-grid

scene: setup
	$(PY) scripts/render_scene.py --task one_sphere --out results/scene_one_sphere.png
	$(PY) scripts/render_scene.py --task two_sphere --out results/scene_two_sphere.png

clean:
	rm -rf $(VENV) .pytest_cache
