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

# Every dependency, transitive ones included, is pinned in requirements.lock: set-up
# installs exactly that, then democollect itself without resolving anything.
LOCK := requirements.lock
UV_VERSION := 0.13.15
# The build tools are pinned too (they build democollect and pybullet).
PIP_VERSION := 26.3.1
SETUPTOOLS_VERSION := 84.2.1
WHEEL_VERSION := 0.48.0

.PHONY: setup demo test lock wheel-smoke clean

setup: $(STAMP)

$(STAMP): pyproject.toml $(LOCK)
	@test -n "$(PYTHON312)" || { echo "error: python3.12 not found (install it, or pass PYTHON312=/path/to/python3.12)"; exit 1; }
	test -x $(PY) || $(PYTHON312) -m venv $(VENV)
	$(PY) -m pip install pip==$(PIP_VERSION) setuptools==$(SETUPTOOLS_VERSION) wheel==$(WHEEL_VERSION)
	# pybullet has no 3.12 wheel: the first install compiles it (~6 min) and pip caches the wheel.
	$(PY) -m pip install -r $(LOCK)
	$(PY) -m pip install --no-deps -e .
	touch $(STAMP)

# Re-resolve the lock from pyproject's ranges (the newest releases they admit), with the
# extra bounds in lock-constraints.txt. Run `make lock test`, then commit requirements.lock.
lock:
	@test -n "$(PYTHON312)" || { echo "error: python3.12 not found"; exit 1; }
	test -x $(VENV)/bin/uv || { test -x $(PY) || $(PYTHON312) -m venv $(VENV); $(PY) -m pip install uv==$(UV_VERSION); }
	$(VENV)/bin/uv pip compile pyproject.toml --extra dev --extra lerobot --python-version 3.12 \
		--python-platform x86_64-unknown-linux-gnu -c lock-constraints.txt --upgrade -o $(LOCK)

demo: setup
	$(VENV)/bin/democollect record --task stack_blocks --headset sim --episodes 3 --out recordings

test: setup
	$(PY) -m pytest -q

# Build the wheel, install it (not editable) in a scratch venv with the locked
# dependencies, record and export from outside the checkout (CI runs this too).
wheel-smoke: setup
	.ci/wheel-smoke

clean:
	rm -rf $(VENV) recordings .pytest_cache build dist
