# README's two commands: `make run` (the main job) and `make test` (the whole suite). Both set up
# whatever is missing first (setup/bootstrap.sh is idempotent: seconds when nothing changed).
SHELL := /bin/bash
SCENARIO ?= scenarios/paper_sea_state_4.yaml

.PHONY: setup run test lint bench
setup:
	@setup/bootstrap.sh

run: setup
	./skijump run $(SCENARIO)

test: setup
	@set +u; source setup/env.sh && python -m pytest -q -p no:cacheprovider tests

lint: setup
	@set +u; source setup/env.sh && ruff check src tests

bench: setup
	./skijump bench lockstep
