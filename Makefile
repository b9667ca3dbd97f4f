# strider: `make test` and `make demo` install the system packages the build needs, then run cargo.
# highs-sys compiles the bundled HiGHS with cmake and generates its bindings with bindgen (libclang).
# deps asks dpkg whether the packages themselves are installed: a file check once matched
# libclang-cpp.so and skipped libclang-dev, which bindgen needs.
SHELL := /bin/bash
CARGO ?= cargo
PACKAGES := cmake libclang-dev g++

.PHONY: test cargo-test demo deps lint bench campaign viewer test-viewer viewer-check chromium test-python python-check python-env tools test-setup campaign-ray scip-env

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

# The whole suite: the Rust workspace, then the viewer (node unit tests, headless Chromium) and
# the Python package (pytest, including the Ray campaign on a local two-CPU Ray instance).
# `viewer` runs first so that the strider binary the tests build embeds the 3-D viewer.
test: deps tools viewer chromium
	$(MAKE) --no-print-directory -j2 --output-sync=target cargo-test python-env
	$(MAKE) --no-print-directory -j2 --output-sync=target viewer-check python-check

# The Rust tests of `make test`. The Python environment (downloads) is set up beside them, and the
# viewer's and the Python package's checks run side by side after them (2 jobs).
cargo-test:
	$(CARGO) test --workspace --release

demo: deps
	$(CARGO) run --release -- plan scenarios/steps.json --out out/steps
	@echo "plots and plan.json are in out/steps/"

# Node.js + npm (the viewer's build and tests) and Python's venv module (the Python package's
# tests), installed from Debian when missing and running as root.
tools:
	@missing=""; \
	command -v npm >/dev/null 2>&1 || missing="$$missing nodejs npm"; \
	$(PYTHON) -c 'import venv, ensurepip' >/dev/null 2>&1 || missing="$$missing python3-venv"; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	  else \
	    echo "missing:$$missing (run: sudo apt-get install -y$$missing)"; \
	    exit 1; \
	  fi; \
	fi

# Everything `make test` installs, without building: system packages, Node.js, npm packages,
# Chromium and the Python venv (what scripts/fresh_system_check.sh checks on a fresh Debian).
test-setup: deps tools viewer chromium python-env

lint:
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets --release -- -D warnings

bench: deps
	$(CARGO) bench --workspace

# The campaign of issue 9: 8 families x 13 seeds x {LittleDog, hexapod} = 208 generated scenarios,
# planned by `strider batch --jobs 2`; summary.csv/json and families.md in out/campaign/.
campaign: deps
	$(CARGO) build --release
	scripts/campaign.sh $(or $(SEEDS),13) $(or $(JOBS),2)

# Fuzzing (cargo-fuzz, nightly): each target runs FUZZ_SECONDS on fuzz/corpus/TARGET (new inputs
# are written there) plus the committed seeds, with libFuzzer's memory limits. Crashes land in
# fuzz/artifacts/TARGET/. Needs `cargo install cargo-fuzz` and the nightly toolchain.
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= scenario_loader plan_checker mps_reader lp_reader cbf_reader
FUZZ_FLAGS ?= -rss_limit_mb=2048 -malloc_limit_mb=1024 -timeout=20

.PHONY: fuzz
fuzz:
	@for t in $(FUZZ_TARGETS); do \
	  mkdir -p fuzz/corpus/$$t; \
	  d=$$(case $$t in scenario_loader) echo scenario;; plan_checker) echo plan;; lp_reader) echo lp;; cbf_reader) echo cbf;; *) echo mps;; esac); \
	  echo "== fuzz $$t for $(FUZZ_SECONDS) s"; \
	  (cd fuzz && $(CARGO) +nightly fuzz run $$t corpus/$$t seeds/$$t -- \
	    -dict=dict/$$d.dict -max_total_time=$(FUZZ_SECONDS) $(FUZZ_FLAGS)) || exit 1; \
	done

# The 3-D viewer (viewer/): npm ci installs the pinned three.js, esbuild and playwright-core from the
# lockfile; the build writes viewer/dist/viewer.js (git-ignored), which build.rs embeds into strider,
# so the next cargo build writes plan.html with the 3-D view.
viewer: tools
	cd viewer && npm ci --no-audit --no-fund && npm run build

# Debian's chromium for the headless test (installed when missing and running as root).
chromium:
	@if [ ! -x "$${CHROMIUM:-/usr/bin/chromium}" ]; then \
	  if [ "$$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then \
	    echo "installing: chromium"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; \
	  else \
	    echo "missing: chromium (run: sudo apt-get install -y chromium, or set CHROMIUM=/path/to/chromium)"; \
	    exit 1; \
	  fi; \
	fi

# Unit tests of the plan-to-scene conversion (node --test), then plan.html of docs/steps/plan.json
# in headless Chromium: no console errors, foothold count, canvas not blank, t = 0 and mid-plan differ.
test-viewer: viewer chromium deps
	$(CARGO) build --release
	$(MAKE) --no-print-directory viewer-check

viewer-check:
	cd viewer && npm test
	mkdir -p out/viewer-test && cp docs/steps/plan.json out/viewer-test/plan.json
	$${CARGO_TARGET_DIR:-target}/release/strider view out/viewer-test
	cd viewer && node test/browser.test.mjs ../out/viewer-test/plan.html

# The Python package (python/, pyo3 + maturin): a virtual environment in .venv-py/ (git-ignored)
# with maturin, pytest, numpy and ray from PyPI, the package built in release mode into the
# root's target directory (reusing its HiGHS build), then pytest; STRIDER_BIN lets the Ray
# campaign test compare its rows with `strider batch`.
PYTHON ?= python3
VENV := .venv-py
PY_PACKAGES := "maturin>=1.5,<2" pytest numpy "ray>=2.9"
test-python: deps
	$(CARGO) build --release
	$(MAKE) --no-print-directory python-check

python-env: tools
	@test -x $(VENV)/bin/python || $(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install -q --upgrade pip
	$(VENV)/bin/python -m pip install -q $(PY_PACKAGES)

python-check: python-env
	cd python && VIRTUAL_ENV=$(CURDIR)/$(VENV) PATH=$(CURDIR)/$(VENV)/bin:$$PATH \
	  CARGO_TARGET_DIR=$${CARGO_TARGET_DIR:-$(CURDIR)/target} $(CURDIR)/$(VENV)/bin/maturin develop --release
	STRIDER_BIN=$${CARGO_TARGET_DIR:-$(CURDIR)/target}/release/strider \
	  $(VENV)/bin/python -m pytest -q python/tests

# The Ray campaign example alone, with more scenarios (COUNT, WORKERS): throughput in plans/s.
campaign-ray: test-python
	$(VENV)/bin/python python/examples/ray_campaign.py --count $(or $(COUNT),40) \
	  --workers $(or $(WORKERS),2) --out out/ray-campaign

# SCIP for `strider bench --compare scip` (optional; never a dependency of `test`): a virtual
# environment in .venv-scip/ (git-ignored) with pyscipopt from PyPI, whose wheel bundles SCIP.
# Then: strider bench --compare scip --scip-python .venv-scip/bin/python (the default path).
SCIP_VENV := .venv-scip
scip-env: tools
	@test -x $(SCIP_VENV)/bin/python || $(PYTHON) -m venv $(SCIP_VENV)
	$(SCIP_VENV)/bin/python -m pip install -q --upgrade pip
	$(SCIP_VENV)/bin/python -m pip install -q pyscipopt
	$(SCIP_VENV)/bin/python -c 'import pyscipopt; print("pyscipopt", pyscipopt.__version__, "SCIP", pyscipopt.Model().version())'
