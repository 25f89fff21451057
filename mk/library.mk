# mk/library.mk: the crack library (docs/library.md). Included by mk/pipeline.mk
# (BIN and OUT from the top-level Makefile); `make lib` builds $(OUT)/lib/library.json.
#
# One entry per texture x material x impact:
#   every texture in data/textures with the default material (glass), plus the
#   other materials (ceramic, stone, wood) for fig35 and radial;
#   5 impacts each: the centre and the centres of the four quadrants (report §4.4.1);
#   and crackgen's patterns (LIB_GEN, below).
# Each entry is its own folder, $(OUT)/lib/<texture>/<material>/<impact>/, with
# every stage's file: grow.json -> layers.json -> pslg.json -> cells.json ->
# pattern.obj + pattern.json (+ debug PNGs of the last three). The rules are
# generated per entry with $(eval), so `make` rebuilds only what changed and
# `make -j` runs entries in parallel; every tool writes its outputs atomically.

LIB_DIR             ?= $(OUT)/lib
LIB_TEXTURES        ?= $(sort $(basename $(notdir $(wildcard data/textures/*.png))))
LIB_MATERIAL        ?= glass
LIB_MORE_MATERIALS  ?= ceramic stone wood
LIB_MORE_TEXTURES   ?= fig35 radial
LIB_IMPACTS         ?= c q1 q2 q3 q4
LIB_GROW_OPTS       ?= --grid 257x257
LIB_LAYER_OPTS      ?= --layers 4 --depth 0.1
LIB_ENCLOSE_OPTS    ?= --mode clockwise --fallback extend
LIB_DEBUG_PNG       ?= 1

LIB_UV_c  := 0.5,0.5
LIB_UV_q1 := 0.25,0.25
LIB_UV_q2 := 0.75,0.25
LIB_UV_q3 := 0.25,0.75
LIB_UV_q4 := 0.75,0.75

LIB_PATTERNS :=

# $(call lib_entry,TEXTURE,MATERIAL,IMPACT)
define lib_entry
LIB_PATTERNS += $(LIB_DIR)/$1/$2/$3/pattern.json

$(LIB_DIR)/$1/$2/$3/grow.json: data/textures/$1.png data/materials/$2.json $(BIN)/crackgrow
	@mkdir -p $$(@D)
	$(BIN)/crackgrow -q $$< -o $$@ --impact $(LIB_UV_$3) --material data/materials/$2.json $(LIB_GROW_OPTS)

$(LIB_DIR)/$1/$2/$3/layers.json: $(LIB_DIR)/$1/$2/$3/grow.json $(BIN)/cracklayer
	$(BIN)/cracklayer -q $$< -o $$@ $(LIB_LAYER_OPTS)

$(LIB_DIR)/$1/$2/$3/pslg.json: $(LIB_DIR)/$1/$2/$3/layers.json $(BIN)/crackenclose
	$(BIN)/crackenclose $$< -o $$@ $(LIB_ENCLOSE_OPTS) $(if $(filter 1,$(LIB_DEBUG_PNG)),--debug-png $$(@D)/pslg.png)

$(LIB_DIR)/$1/$2/$3/cells.json: $(LIB_DIR)/$1/$2/$3/pslg.json $(BIN)/crackvolumize
	$(BIN)/crackvolumize -q $$< -o $$@ $(if $(filter 1,$(LIB_DEBUG_PNG)),--debug-png $$(@D)/cells.png)

$(LIB_DIR)/$1/$2/$3/pattern.obj $(LIB_DIR)/$1/$2/$3/pattern.json &: $(LIB_DIR)/$1/$2/$3/cells.json $(BIN)/crackmesh
	$(BIN)/crackmesh -q $$< -o $$(@D)/pattern.obj --json $$(@D)/pattern.json $(if $(filter 1,$(LIB_DEBUG_PNG)),--debug-png $$(@D)/pattern.png)
endef

$(foreach t,$(LIB_TEXTURES),$(foreach i,$(LIB_IMPACTS),$(eval $(call lib_entry,$t,$(LIB_MATERIAL),$i))))
$(foreach t,$(filter $(LIB_TEXTURES),$(LIB_MORE_TEXTURES)),$(foreach m,$(LIB_MORE_MATERIALS),$(foreach i,$(LIB_IMPACTS),$(eval $(call lib_entry,$t,$m,$i)))))

# crackgen's entries (docs/crackgen.md): patterns made without a texture, each
# listed as texture gen_<mode> with its material at the centre impact (c), in
# $(LIB_DIR)/gen_<mode>/<material>/c/. Names sort after the textures', so an
# entry of a texture still wins a tie at the same impact.
LIB_GEN             ?= voronoi radial slice
LIB_GEN_voronoi     ?= --material stone --cells 20 --seed 1
LIB_GEN_radial      ?= --material glass --spokes 8 --rings 3 --seed 1
LIB_GEN_slice       ?= --material wood --cells 6 --noise 0.2 --frequency 2 --seed 1

# $(call lib_gen_entry,MODE,MATERIAL)
define lib_gen_entry
LIB_PATTERNS += $(LIB_DIR)/gen_$1/$2/c/pattern.json

$(LIB_DIR)/gen_$1/$2/c/pattern.obj $(LIB_DIR)/gen_$1/$2/c/pattern.json &: $(BIN)/crackgen
	@mkdir -p $$(@D)
	$(BIN)/crackgen $1 -q -o $$(@D)/pattern.obj --json $$(@D)/pattern.json --name gen_$1 --impact $(LIB_UV_c) \
	  $(LIB_GEN_$1) $(if $(filter 1,$(LIB_DEBUG_PNG)),--debug-png $$(@D)/pattern.png)
endef
$(foreach g,$(LIB_GEN),$(eval $(call lib_gen_entry,$g,$(word 2,$(LIB_GEN_$g)))))

# library.json: every entry, sorted (texture, material, v, u), paths relative to it.
$(LIB_DIR)/library.json: $(LIB_PATTERNS) $(BIN)/crackmesh
	$(BIN)/crackmesh -q --library -o $@ $(LIB_PATTERNS)

.PHONY: library lib-clean
library: $(LIB_DIR)/library.json

lib-clean:
	rm -rf $(LIB_DIR)
