# mk/view.mk: the demo's pictures, by headless crackview under Xvfb: the
# bundled plate with the library's pattern shown at the impact (before.png)
# and 0.6 s after the in-process Crack, pieces falling and landing
# (after.png), with the plate's pattern (the texture fracture uses for it).
# Included by mk/pipeline.mk after mk/fracture.mk (BIN, OUT from the top
# Makefile).
VIEW_TARGET  ?= data/meshes/plate.obj
VIEW_LIBRARY ?= $(OUT)/lib/library.json
VIEW_IMPACT  ?= 0.2,0.1,0.1
VIEW_CAMERA  ?= 30,40,4.5
VIEW_TIME    ?= 0.6
VIEW_TEXTURE ?= $(FRACTURE_plate_TEXTURE)
VIEW_SHOT     = xvfb-run -a -s "-screen 0 1280x720x24" $(BIN)/crackview --size 1280x720 \
                --camera $(VIEW_CAMERA) --library $(VIEW_LIBRARY) --impact $(VIEW_IMPACT) \
                $(if $(VIEW_TEXTURE),--texture $(VIEW_TEXTURE))

.PHONY: demo view-demo
demo: view-demo
view-demo: $(OUT)/demo/before.png $(OUT)/demo/after.png

# xvfb-run may fail its own clean-up (status 5) after crackview succeeded;
# crackview writes the PNG atomically, so a PNG that exists after `rm -f` is
# a success.
# `|| test -s $@`: xvfb-run can exit non-zero while it tears its X server
# down after crackview succeeded; crackview writes the PNG atomically, so a
# picture there means crackview finished (and none means it failed).
$(OUT)/demo/before.png: $(VIEW_TARGET) $(VIEW_LIBRARY) $(BIN)/crackview
	@mkdir -p $(@D)
	@rm -f $@
	$(VIEW_SHOT) $(VIEW_TARGET) --screenshot $@ || test -s $@

$(OUT)/demo/after.png: $(VIEW_TARGET) $(VIEW_LIBRARY) $(BIN)/crackview
	@mkdir -p $(@D)
	@rm -f $@
	$(VIEW_SHOT) $(VIEW_TARGET) --crack --time $(VIEW_TIME) --screenshot $@ || test -s $@
