# Glyphsmith: `make run` opens the editor on the bundled sample font, `make test` runs the whole suite.
# Both create .venv when it is missing and install the project with its dependencies.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
# Bytecode of the project's own sources, rewritten when one changes: an editable install gets none from pip,
# and with PYTHONDONTWRITEBYTECODE set every command would compile core/ again (~60 ms of each start-up;
# one stale module costs every start-up its compile time).
BYTECODE := $(VENV)/.bytecode
SOURCES := $(shell find core app -name '*.py')
COMPILE := $(BIN)/python -m compileall -q core app
# Debian packages: gcc and the Python headers build the C inner loops; Qt's xcb platform plugin needs the
# xcb-* libraries for a real window; Xvfb runs the window test; DejaVu and TeX Gyre are the real fonts of the round-trip tests; potrace is the tracing peer.
DEBS := libxcb-cursor0 libxcb-icccm4 libxcb-keysyms1 libxcb-image0 libxcb-render-util0 libxcb-xinerama0 \
        libxcb-xkb1 libxkbcommon-x11-0 libegl1 libgl1 libfontconfig1 xvfb xauth gcc python3-dev \
        fonts-dejavu-core fonts-texgyre potrace

.PHONY: run test lint bench deps venv clean

# the C inner loops of the capture pipeline are built by the editable install: a change to them rebuilds
$(STAMP): pyproject.toml $(wildcard core/capture/_*.[ch])
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[dev]'
	touch $(STAMP)

$(BYTECODE): $(STAMP) $(SOURCES)
	$(COMPILE)
	touch $(BYTECODE)

venv: $(BYTECODE)

deps:
	@missing=$$(for p in $(DEBS); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing Debian packages: $$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null; \
	  elif command -v apt-get >/dev/null; then \
	    echo "missing Debian packages (run as root): sudo apt-get install $$missing"; \
	  fi; \
	fi

run: deps $(BYTECODE)
	$(BIN)/glyphsmith resources/Sample.ufo

test: deps $(BYTECODE)
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest -q -p no:cacheprovider

lint: $(STAMP)
	$(BIN)/ruff check .

bench: $(BYTECODE)
	$(BIN)/pip install -q -e '.[dev,bench]'
	for f in bench/bench_*.py; do echo "== $$f"; $(BIN)/python $$f || exit 1; done

clean:
	rm -rf $(VENV) build *.egg-info core/capture/_*.so
