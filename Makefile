# README's two commands: `make run` (the main job) and `make test` (the whole suite). Both set up
# whatever is missing first (setup/bootstrap.sh is idempotent: seconds when nothing changed).
SHELL := /bin/bash
SCENARIO ?= scenarios/paper_sea_state_4.yaml

.PHONY: setup system-tools run test lint bench
setup:
	@setup/bootstrap.sh

# tmux, iproute2, nftables for the console and multi-host tests: installed when root with apt-get,
# else those tests skip and pytest's summary (-rs) says why
system-tools:
	@setup/system-tools.sh

run: setup
	./skijump run $(SCENARIO)

test: setup system-tools
	@set +u; source setup/env.sh && python -m pytest -q -rs -p no:cacheprovider tests

lint: setup
	@set +u; source setup/env.sh && ruff check src tests && mypy

bench: setup
	./skijump bench lockstep
