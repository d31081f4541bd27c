# democollect: set-up and the two commands of the README.
#   make demo  - set up, then record stack_blocks through the simulated headset (sim robot)
#   make test  - set up, then run the whole test suite
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
# Python 3.12 (LeRobot 0.6 needs it): the first candidate that really runs (a pyenv shim
# for a version that is not active is on the PATH but fails).
PYTHON312 ?= $(shell for p in python3.12 $$HOME/.pyenv/versions/3.12*/bin/python3.12 /usr/local/bin/python3.12 /usr/bin/python3.12; do \
	"$$p" -c 'import sys; assert sys.version_info[:2] == (3, 12)' >/dev/null 2>&1 && { command -v "$$p"; break; }; done)
export HF_HUB_OFFLINE := 1
export HF_DATASETS_OFFLINE := 1

.PHONY: setup demo test clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	@test -n "$(PYTHON312)" || { echo "error: python3.12 not found (install it, or pass PYTHON312=/path/to/python3.12)"; exit 1; }
	test -x $(PY) || $(PYTHON312) -m venv $(VENV)
	$(PY) -m pip install --upgrade pip wheel setuptools
	# pybullet has no 3.12 wheel: the first install compiles it (~6 min) and pip caches the wheel.
	$(PY) -m pip install -e '.[dev,lerobot]'
	touch $(STAMP)

demo: setup
	$(VENV)/bin/democollect record --task stack_blocks --headset sim --episodes 3 --out recordings

test: setup
	$(PY) -m pytest -q

clean:
	rm -rf $(VENV) recordings .pytest_cache
