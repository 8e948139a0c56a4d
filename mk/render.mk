# `oxvdb render` against OpenVDB's vdb_render (issue 16): `make render-test`. Builds the
# tool and examples/render_compare (debug), then mk/render.sh writes a sphere, two
# platonic solids and a fog volume, renders each with both tools (200x150, the same
# camera and shader: diffuse, normal, matte, position; 1 and 4 samples; perspective,
# orthographic and the default camera; two fog lightings) and compares the PPMs.
# Included from the top-level Makefile.
#
# A case fails if a channel's mean absolute difference exceeds RENDER_MAX_MAD (in 8-bit
# steps) or its PSNR falls below RENDER_MIN_PSNR dB. The renders agree bit for bit today;
# the bounds leave room for last-bit float differences (a 1-step difference in half the
# pixels is MAD 0.5, PSNR 51 dB) and for a few silhouette pixels that one tool hits and
# the other grazes past (each costs up to 255: 40 dB allows about 3 such pixels of the
# 30000), and fail on anything a reader would see.
#
#   make render-pictures    re-renders docs/render/*.png (the README's pair)
RENDER_B := build/render
RENDER_OXVDB ?= $(TARGET_DIR)/debug/oxvdb
RENDER_COMPARE ?= $(TARGET_DIR)/debug/examples/render_compare
VDB_RENDER ?= vdb_render
RENDER_MAX_MAD ?= 0.5
RENDER_MIN_PSNR ?= 40

.PHONY: render-test render-pictures

render-test:
	$(CARGO) build --bin oxvdb --example render_compare
	mk/render.sh $(RENDER_OXVDB) $(RENDER_COMPARE) $(VDB_RENDER) $(RENDER_B) \
		$(RENDER_MAX_MAD) $(RENDER_MIN_PSNR)

# The dodecahedron of render-test at 320x240, 4 rays per pixel, diffuse.
render-pictures:
	$(CARGO) build --bin oxvdb
	@mkdir -p $(RENDER_B) docs/render
	$(RENDER_OXVDB) platonic $(RENDER_B)/dodecahedron.vdb --faces 12 --scale 6 --voxel-size 0.1
	$(RENDER_OXVDB) render $(RENDER_B)/dodecahedron.vdb docs/render/oxvdb.png \
		--res 320x240 --translate 8,6,14 --samples 4
	$(VDB_RENDER) $(RENDER_B)/dodecahedron.vdb docs/render/vdb_render.png \
		-res 320x240 -translate 8,6,14 -samples 4
