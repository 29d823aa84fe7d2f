# BakeBot: `make demo` sets everything up and cooks the bundled recipe; `make test` runs the checks
# (the slow, corpus-wide tests apart: `make test-slow`).
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test test-slow check lint typecheck pytest model word-classes clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $(STAMP)

DEMO_RECIPE := src/bakebot/data/recipes/afghan-biscuits.txt

demo: $(STAMP)
	$(BIN)/bakebot run $(DEMO_RECIPE) --partner auto --seed 0 --out runs/demo --force

test: check pytest

check: lint typecheck

lint: $(STAMP)
	$(BIN)/ruff check src tests

typecheck: $(STAMP)
	$(BIN)/mypy

pytest: $(STAMP)
	$(BIN)/pytest -q -m "not slow"

test-slow: $(STAMP)
	$(BIN)/pytest -q -m slow

model: $(STAMP)
	$(BIN)/bakebot train --corpus $(or $(CORPUS),../shared/corpus)/bakebot/train --features full --seed 0 -o src/bakebot/data/model.json
	$(BIN)/bakebot calibrate src/bakebot/data/model.json --corpus $(or $(CORPUS),../shared/corpus)/bakebot/train --folds 4

# the word classes the model's features read: vectors of the unlabelled, silver and training recipes' text
# (never dev's), clustered; deterministic
word-classes: $(STAMP)
	$(BIN)/bakebot train-words --corpus $(or $(CORPUS),../shared/corpus)/unlabeled \
		--corpus $(or $(CORPUS),../shared/corpus)/bakebot/silver --corpus $(or $(CORPUS),../shared/corpus)/bakebot/train \
		--seed 0 -o src/bakebot/data/word_classes.json

clean:
	rm -rf $(VENV) build *.egg-info src/*.egg-info
