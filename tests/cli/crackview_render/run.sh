# The bundled plate renders headless: a 1280x720 PNG whose 3D viewport holds
# the lit object (bright pixels), unlike the same view with the camera so far
# away that the object is a dot; the same arguments give the same picture
# (within idiff's tolerance: only the FPS counter's digits may change).
source "$SRC/tests/cli/crackview_lib.sh"
plate="$DATA/meshes/plate.obj"
shot "$plate" --screenshot plate.png || echo "crackview failed"
shot "$plate" --screenshot again.png || echo "crackview failed"
shot "$plate" --camera 30,25,1000 --screenshot far.png || echo "crackview failed"
oiiotool --info plate.png | awk '{ print $3, $4, $5 }'
echo "object visible: $(gt "$(bright plate.png)" 0.02)"
echo "far away: $(gt 0.002 "$(bright far.png)")"
echo "same arguments: $(differ plate.png again.png)"
