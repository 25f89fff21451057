# Every bad input of issue 5: exit code, one message (stderr, compared), no output left.
D=$SRC/tests/cli/fracture_data
cp "$D/slab.obj" slab.obj
printf '' > empty.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' > points.obj
printf 'v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n' > nan.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' > index.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n' > nonmanifold.obj
printf '{"format": "crackkit.grow", "version": 1, "generator": "x"}\n' > wrongformat.json
printf '{"format": "crackkit.library", "version": 1, "generator": "x", "entries": [{"texture": "plate", "material": "glass", "impact": [0.5, 0.5], "pattern": "nope.json"}]}\n' > missing_entry.json
L="--library $D/library.json"
t() {  # name, then the command's arguments
  local name=$1; shift
  fracture "$@" 2>&1 >/dev/null | sed "s#$D#DATA#g" >&2
  local rc=${PIPESTATUS[0]}
  local left=$(ls | grep -v -E '^(slab|empty|points|nan|index|nonmanifold|huge|grid3)\.obj$|^(wrongformat|missing_entry|library|grid3)\.json$' | tr '\n' ' ')
  echo "$name: exit $rc; left: ${left:-nothing}"
  rm -f $left
}
t missing_mesh missing.obj $L --impact 0,0,0 -o out.glb --manifest out.json
t empty_mesh empty.obj $L --impact 0,0,0 -o out.glb --manifest out.json
t no_triangles points.obj $L --impact 0,0,0 -o out.glb
t nan_coordinate nan.obj $L --impact 0,0,0 -o out.glb
t index_out_of_range index.obj $L --impact 0,0,0 -o out.glb
t non_manifold nonmanifold.obj $L --impact 0,0,0 -o out.glb
t impact_far slab.obj $L --impact 100,0,0 -o out.glb --manifest out.json
t ray_misses slab.obj $L --ray 5,5,5,1,0,0 -o out.glb
t zero_direction slab.obj $L --impact 0,0,0.1 --direction 0,0,0 -o out.glb
t zero_ray slab.obj $L --ray 0,0,1,0,0,0 -o out.glb
t library_wrong_format slab.obj --library wrongformat.json --impact 0,0,0.1 -o out.glb
t library_entry_missing slab.obj --library missing_entry.json --impact 0,0,0.1 -o out.glb
t no_entry_for_texture slab.obj $L --texture nosuch --impact 0,0,0.1 -o out.glb
t output_dir_missing slab.obj $L --impact 0,0,0.1 -o nodir/out.glb --manifest out.json
t output_is_input slab.obj $L --impact 0,0,0.1 -o slab.obj
cp "$D/library.json" "$D/grid3.json" "$D/grid3.obj" .
t manifest_is_the_library slab.obj --library library.json --impact 0,0,0.1 -o out.glb --manifest library.json
t picture_is_the_pattern slab.obj --pattern grid3.json --impact 0,0,0.1 -o out.glb --debug-png grid3.json
rm -f library.json grid3.json grid3.obj
printf 'v 0 0 0\nv 1e300 0 0\nv 0 1e300 0\nv 0 0 1e300\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n' > huge.obj
t huge_coordinates huge.obj $L --impact 0,0,0 -o out.glb
rm -f huge.obj
t bad_output_extension slab.obj $L --impact 0,0,0.1 -o out.stl
t no_impact slab.obj $L -o out.glb
t library_and_pattern slab.obj $L --pattern "$D/grid3.json" --impact 0,0,0.1 -o out.glb
t force_out_of_range slab.obj $L --impact 0,0,0.1 --force 0 -o out.glb
t impact_not_3_numbers slab.obj $L --impact 0,0 -o out.glb
# A pattern that misses: one piece, the target unchanged, a warning, exit 0.
fracture slab.obj --pattern "$D/far.json" --impact 0,0,0.1 -o far.glb --manifest far.json 2>&1 >/dev/null | sed "s#$D#DATA#g" >&2
echo "pattern_misses: exit ${PIPESTATUS[0]}; pieces: $(python3 -c 'import json; j=json.load(open("far.json")); print(len(j["pieces"]), j["pieces"][0]["triangles"], j["pieces"][0]["source_volume"])')"
rm -f far.glb far.json
# --overwrite lets the output replace the input.
fracture slab.obj $L --impact 0,0,0.1 -o slab.obj --overwrite -q
echo "overwrite: exit $?; objects now in slab.obj: $(grep -c '^o piece_' slab.obj)"
