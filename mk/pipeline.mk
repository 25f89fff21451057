# The pipeline as file rules, run by `make lib` / `make demo` after the build
# (a second make, so the tools exist before their rules are read).
# BIN and OUT come from the top-level Makefile.
.DELETE_ON_ERROR:
SHELL := /bin/bash
BIN ?= build/bin
OUT ?= out

.PHONY: library demo
# mk/library.mk: grow -> layer -> enclose -> volumize -> mesh, library.json
# mk/fracture.mk: the demo's fractured pieces; mk/view.mk: the demo's pictures.
-include mk/library.mk
-include mk/fracture.mk
-include mk/view.mk
