# mk/fracture.mk: the demo's fractured objects. Included by mk/pipeline.mk (BIN
# and OUT from the top-level Makefile); the library comes from mk/library.mk.
# Each object: pieces (GLB, one node per piece), the crackkit.pieces manifest,
# an exploded picture of the pieces (--debug-png), and a check of the GLB with
# the Khronos glTF Validator when it is installed (make deps).
#
# Pattern choice: --texture picks the library entries grown on that texture
# (plate.png for the plate, bowl.png for the bowl; the cup takes any entry, the
# nearest to the hit's UV; the box: crackgen's Voronoi entry, gen_voronoi). The
# impact is a ray from above (the meshes are y-up).
FRACTURE_LIBRARY ?= $(OUT)/lib/library.json
FRACTURE_OPTS    ?= --seed 1
FRACTURE_DEMO    := plate bowl cup $(if $(filter voronoi,$(LIB_GEN)),box)

FRACTURE_plate_RAY     ?= 0.12,2,0.08,0,-1,0
FRACTURE_plate_TEXTURE ?= plate
FRACTURE_bowl_RAY      ?= 0.1,2,-0.06,0,-1,0
FRACTURE_bowl_TEXTURE  ?= bowl
FRACTURE_cup_RAY       ?= 2,0.1,0.05,-1,0,0
FRACTURE_cup_TEXTURE   ?=
# The box breaks with crackgen's 3D Voronoi entry (mk/library.mk LIB_GEN).
FRACTURE_box_RAY       ?= 0.05,2,0.03,0,-1,0
FRACTURE_box_TEXTURE   ?= gen_voronoi

.PHONY: demo fracture-demo
demo: fracture-demo
fracture-demo: $(foreach m,$(FRACTURE_DEMO),$(OUT)/demo/$(m).glb $(OUT)/demo/$(m).pieces.json $(OUT)/demo/$(m).pieces.png)

# One rule makes the three files of an object (grouped target, GNU make 4.3).
$(OUT)/demo/%.glb $(OUT)/demo/%.pieces.json $(OUT)/demo/%.pieces.png &: data/meshes/%.obj $(FRACTURE_LIBRARY) $(BIN)/fracture
	@mkdir -p $(@D)
	$(BIN)/fracture $< --library $(FRACTURE_LIBRARY) --ray $(FRACTURE_$*_RAY) \
	  $(if $(FRACTURE_$*_TEXTURE),--texture $(FRACTURE_$*_TEXTURE)) $(FRACTURE_OPTS) \
	  -o $(OUT)/demo/$*.glb --manifest $(OUT)/demo/$*.pieces.json --debug-png $(OUT)/demo/$*.pieces.png
	@if [ -f node_modules/gltf-validator/package.json ]; then node tests/gltf/validate.js $(OUT)/demo/$*.glb; fi
