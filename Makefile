# strider: `make test` and `make demo` install the system packages the build needs, then run cargo.
# highs-sys compiles the bundled HiGHS with cmake and generates its bindings with bindgen (libclang).
# deps asks dpkg whether the packages themselves are installed: a file check once matched
# libclang-cpp.so and skipped libclang-dev, which bindgen needs.
SHELL := /bin/bash
CARGO ?= cargo
PACKAGES := cmake libclang-dev g++

.PHONY: test demo deps lint bench test-python

deps:
	@missing=""; \
	if command -v dpkg-query >/dev/null 2>&1; then \
	  for p in $(PACKAGES); do \
	    dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	  done; \
	else \
	  command -v cmake >/dev/null 2>&1 || missing="$$missing cmake"; \
	  command -v g++ >/dev/null 2>&1 || missing="$$missing g++"; \
	  ls /usr/lib/llvm-*/lib/libclang.so* /usr/lib/llvm-*/lib/libclang-[0-9]*.so* \
	     /usr/lib/x86_64-linux-gnu/libclang.so* /usr/lib/x86_64-linux-gnu/libclang-[0-9]*.so* \
	     /usr/lib64/libclang.so* >/dev/null 2>&1 || missing="$$missing libclang-dev"; \
	fi; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	  else \
	    echo "missing system packages:$$missing"; \
	    echo "run: sudo apt-get install -y$$missing"; \
	    exit 1; \
	  fi; \
	fi

test: deps
	$(CARGO) test --workspace --release

demo: deps
	$(CARGO) run --release -- plan scenarios/steps.json --out out/steps
	@echo "plots and plan.json are in out/steps/"

lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets --release -- -D warnings

bench: deps
	$(CARGO) bench --workspace

# The Python package (python/, pyo3 + maturin): a virtual environment in .venv-py/ (git-ignored)
# with maturin, pytest and numpy from PyPI, the package built in release mode into the root's
# target directory (reusing its HiGHS build), then pytest. Not part of `make test` yet.
PYTHON ?= python3
VENV := .venv-py
test-python: deps
	@test -x $(VENV)/bin/python || $(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install -q --upgrade pip
	$(VENV)/bin/python -m pip install -q "maturin>=1.5,<2" pytest numpy
	cd python && VIRTUAL_ENV=$(CURDIR)/$(VENV) PATH=$(CURDIR)/$(VENV)/bin:$$PATH \
	  CARGO_TARGET_DIR=$${CARGO_TARGET_DIR:-$(CURDIR)/target} $(CURDIR)/$(VENV)/bin/maturin develop --release
	$(VENV)/bin/python -m pytest -q python/tests
