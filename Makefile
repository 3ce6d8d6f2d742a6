# TIN Edge Detection — set-up, tests, demo, benchmarks and packaging.
# The repository root is the plugin folder; QGIS finds it as
# build/qgis-plugins/tin_edge_detection (a link back to this folder).

PLUGIN := tin_edge_detection
ROOT := $(abspath .)
VENV := $(ROOT)/.venv
PY := $(VENV)/bin/python
PLUGIN_PATH := $(ROOT)/build/qgis-plugins
QGIS_PROFILE ?= default
QGIS_PROFILES_DIR ?= $(HOME)/.local/share/QGIS/QGIS3/profiles
VERSION := $(shell sed -n 's/^version=//p' metadata.txt)
# the venv's ruff, pinned in requirements-test.txt: a clean clone has no other (make setup installs it)
RUFF := $(VENV)/bin/ruff
export QT_QPA_PLATFORM := offscreen
export QGIS_PLUGINPATH := $(PLUGIN_PATH)

.PHONY: setup test test-fast lint demo bench package deploy clean translations docs figures

QM := $(patsubst %.ts,%.qm,$(wildcard i18n/*.ts))

setup: $(VENV)/.ready $(PLUGIN_PATH)/$(PLUGIN)

$(VENV)/.ready: scripts/setup-debian.sh requirements.txt requirements-test.txt
	bash scripts/setup-debian.sh all
	touch $@

$(PLUGIN_PATH)/$(PLUGIN):
	mkdir -p $(PLUGIN_PATH)
	ln -sfn $(ROOT) $@

# the suite on every core (pytest-xdist): each test runs in one of the workers, the slow ones spread out
test: setup lint $(PLUGIN_PATH)/$(PLUGIN) $(QM)
	$(PY) -m pytest -n auto tests

# the core unit tests, without those marked slow (workers, large meshes, real samples): under a minute
test-fast: setup $(PLUGIN_PATH)/$(PLUGIN)
	$(PY) -m pytest -q -m "not slow" tests/test_core_*.py

# ruff (ruff.toml): the code is formatted and lint-free, or the tests do not start; what .pre-commit-config.yaml runs
lint: $(VENV)/.ready
	$(RUFF) format --check .
	$(RUFF) check .

demo: setup $(PLUGIN_PATH)/$(PLUGIN) $(QM)
	bash scripts/demo.sh

bench: setup $(PLUGIN_PATH)/$(PLUGIN)
	$(PY) -m bench

# Qt 5's lrelease (Debian's qttools5-dev-tools) compiles a translation
i18n/%.qm: i18n/%.ts
	lrelease -silent $< -qm $@

docs: setup $(PLUGIN_PATH)/$(PLUGIN)
	$(PY) scripts/docs.py

# the README's pictures, from the demo's outputs through a QGIS print layout, and a 2x2 region run of IGN's sample;
# the quarry's TIN and edges in a QGIS 3D view (the desktop under Xvfb with software OpenGL)
figures: demo
	TINEDGES_SCREENSHOTS=$(ROOT)/docs/screenshots $(PY) -m pytest -q tests/test_gui_smoke.py
	$(PY) scripts/render_docs.py
	$(PY) scripts/render_tiles.py
	$(PY) scripts/render_3d.py

translations:
	/usr/bin/python3 scripts/translations.py
	$(MAKE) $(QM)

package: $(QM)
	rm -rf build/package && mkdir -p build/package/$(PLUGIN) dist
	git archive --format=tar HEAD | tar -x -C build/package/$(PLUGIN)
	cp $(QM) build/package/$(PLUGIN)/i18n/
	cd build/package/$(PLUGIN) && rm -rf tests bench synthetic probes .ci scripts docs .gitignore .pre-commit-config.yaml Makefile \
		requirements-test.txt pytest.ini ruff.toml i18n/*.ts
	rm -f dist/$(PLUGIN)-$(VERSION).zip  # zip would add to an old archive, keeping files removed since
	cd build/package && zip -qr $(ROOT)/dist/$(PLUGIN)-$(VERSION).zip $(PLUGIN)
	@echo "dist/$(PLUGIN)-$(VERSION).zip"

deploy: package
	mkdir -p $(QGIS_PROFILES_DIR)/$(QGIS_PROFILE)/python/plugins
	rm -rf $(QGIS_PROFILES_DIR)/$(QGIS_PROFILE)/python/plugins/$(PLUGIN)
	cd $(QGIS_PROFILES_DIR)/$(QGIS_PROFILE)/python/plugins && unzip -q $(ROOT)/dist/$(PLUGIN)-$(VERSION).zip
	[ ! -d ext-libs ] || cp -r ext-libs $(QGIS_PROFILES_DIR)/$(QGIS_PROFILE)/python/plugins/$(PLUGIN)/
	@echo "Installed into $(QGIS_PROFILES_DIR)/$(QGIS_PROFILE)/python/plugins/$(PLUGIN)"

clean:
	rm -rf build dist demo-output .pytest_cache

# the whole suite inside a root of Debian's unstable suite, with its newest QGIS, Python and numpy, built once
# under build/qgis-latest (or $TINEDGES_QGIS_LATEST_CACHE); needs root for chroot (scripts/qgis-latest.sh)
.PHONY: test-qgis-latest
test-qgis-latest:
	bash scripts/qgis-latest.sh test
