# Shared by the tests/cli/crackview_* cases: small inputs written on the spot
# (so the cases need no other stage), and image checks with OpenImageIO's own
# tools (oiiotool, idiff), not ours.
#   make_slab FILE.obj            a closed 1 x 0.05 x 0.7 box resting on y = 0
#   make_pattern DIR N            DIR/pattern.json + DIR/pattern.obj: N x N
#                                 jittered quad prisms tiling [-0.5,0.5]^2 x [-1,0]
#                                 (a valid crack pattern: closed, outward,
#                                 sharing walls), and DIR/library.json naming it
#   shot ARGS...                  headless crackview under xvfb-run
#   bright PNG                    fraction of the 3D viewport (left 980 px) brighter
#                                 than 50% grey: the lit object, not the dark
#                                 background and ground
#   differ A.png B.png            "same" / "differ": idiff, over 1% of the pixels
#                                 off by more than 0.02 is a difference
CV_SIZE=1280x720

make_slab() {
  cat >"$1" <<'OBJ'
# slab for the crackview tests
o slab
v -0.5 0 -0.35
v 0.5 0 -0.35
v 0.5 0 0.35
v -0.5 0 0.35
v -0.5 0.05 -0.35
v 0.5 0.05 -0.35
v 0.5 0.05 0.35
v -0.5 0.05 0.35
f 1 2 3
f 1 3 4
f 5 8 7
f 5 7 6
f 1 5 6
f 1 6 2
f 2 6 7
f 2 7 3
f 3 7 8
f 3 8 4
f 4 8 5
f 4 5 1
OBJ
}

make_pattern() {
  local dir=$1 n=$2
  mkdir -p "$dir"
  awk -v n="$n" -v obj="$dir/pattern.obj" -v js="$dir/pattern.json" 'BEGIN {
    srand(7);
    # grid nodes (i, j), interior ones jittered; two layers z = 0 and z = -1
    for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) {
      x = i / n - 0.5; y = j / n - 0.5;
      if (i > 0 && i < n) x += (rand() - 0.5) * 0.5 / n;
      if (j > 0 && j < n) y += (rand() - 0.5) * 0.5 / n;
      X[i, j] = x; Y[i, j] = y;
    }
    print "# crackkit pattern (crackview test grid)" > obj;
    nv = 0; tri = 0;
    printf "{\"format\": \"crackkit.pattern\", \"version\": 1, \"generator\": \"crackview-test 1\", \"texture\": \"grid\", \"material\": \"glass\", \"impact_uv\": [0.5, 0.5], \"depth\": 1.0, \"layer_depths\": [0.0, 1.0], \"obj\": \"pattern.obj\", \"grid\": [%d, %d], \"mode\": \"rect\", \"volumes\": [", n + 1, n + 1 > js;
    for (j = 0; j < n; j++) for (i = 0; i < n; i++) {
      id = j * n + i;
      # corners counter-clockwise seen from +z: (i,j) (i+1,j) (i+1,j+1) (i,j+1)
      cx[0] = X[i, j]; cy[0] = Y[i, j]; cx[1] = X[i+1, j]; cy[1] = Y[i+1, j];
      cx[2] = X[i+1, j+1]; cy[2] = Y[i+1, j+1]; cx[3] = X[i, j+1]; cy[3] = Y[i, j+1];
      printf "o volume_%d\n", id >> obj;
      for (k = 0; k < 4; k++) printf "v %.6f %.6f 0\n", cx[k], cy[k] >> obj;
      for (k = 0; k < 4; k++) printf "v %.6f %.6f -1\n", cx[k], cy[k] >> obj;
      b = nv; nv += 8;
      # top (+z), bottom (-z), four sides (outward)
      printf "f %d %d %d\nf %d %d %d\n", b+1, b+2, b+3, b+1, b+3, b+4 >> obj;
      printf "f %d %d %d\nf %d %d %d\n", b+5, b+7, b+6, b+5, b+8, b+7 >> obj;
      gi[0] = j * (n + 1) + i; gi[1] = gi[0] + 1; gi[2] = gi[1] + n + 1; gi[3] = gi[0] + n + 1;
      for (k = 0; k < 4; k++) {
        # the diagonal starts at the top of the lower-numbered grid node, so
        # both volumes beside a wall triangulate it the same way
        k2 = (k + 1) % 4;
        if (gi[k] < gi[k2])
          printf "f %d %d %d\nf %d %d %d\n", b+1+k, b+5+k, b+5+k2, b+1+k, b+5+k2, b+1+k2 >> obj;
        else
          printf "f %d %d %d\nf %d %d %d\n", b+1+k, b+5+k, b+1+k2, b+5+k, b+5+k2, b+1+k2 >> obj;
      }
      area = 0; mx = 0; my = 0;
      for (k = 0; k < 4; k++) { k2 = (k + 1) % 4; area += cx[k] * cy[k2] - cx[k2] * cy[k]; mx += cx[k] / 4; my += cy[k] / 4; }
      printf "%s{\"id\": %d, \"triangles\": [%d, 12], \"volume\": %.6f, \"centroid\": [%.6f, %.6f, -0.5], \"neighbours\": []}", (id ? ", " : ""), id, tri, area / 2, mx, my >> js;
      tri += 12;
    }
    print "]}" >> js;
  }'
  printf '{"format": "crackkit.library", "version": 1, "generator": "crackview-test 1", "entries": [{"texture": "grid", "material": "glass", "impact": [0.5, 0.5], "pattern": "pattern.json"}]}\n' >"$dir/library.json"
}

# crackview's own exit status: xvfb-run sometimes fails its clean-up
# ("problem while cleaning up temporary directory", status 5) after the
# program has exited, so the status is passed through a file.
shot() {
  rm -f .shot_rc
  # Sanitized runs (make test SANITIZE=...): GCC 12's LeakSanitizer tracer
  # itself crashes now and then at exit ("Tracer caught signal 11") walking
  # the threads of Mesa's driver, dlopen'ed late; the windowed viewer runs
  # without the leak check there (ASan and UBSan stay on; the viewer's logic
  # is leak-checked in test_view).
  if [ "${CRACKKIT_SANITIZED:-}" = 1 ]; then
    local ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
    export ASAN_OPTIONS
  fi
  xvfb-run -a -s "-screen 0 ${CV_SIZE}x24" sh -c 'crackview "$@"; echo $? >.shot_rc' crackview --size "$CV_SIZE" "$@" \
    2>.shot_err
  grep -v '^xvfb-run: error: problem while cleaning up' .shot_err >&2
  local rc
  rc=$(cat .shot_rc 2>/dev/null || echo 99)
  rm -f .shot_rc .shot_err
  return "$rc"
}

bright() {
  oiiotool "$1" --cut 980x720+0+0 --chsum:weight=.3333,.3333,.3333 --subc 0.5 --clamp:min=0 --mulc 1000 \
    --clamp:max=1 -d float -o .bright.tif && oiiotool --stats .bright.tif | awk '/Stats Avg/ { print $3 }'
  rm -f .bright.tif
}

# "yes" when the first number is greater than the second.
gt() { awk -v a="$1" -v b="$2" 'BEGIN { print (a + 0 > b + 0) ? "yes" : "no (" a " <= " b ")" }'; }

differ() {
  if idiff -fail 0.02 -failpercent 1 -warn 0.02 -warnpercent 1 "$1" "$2" >/dev/null 2>&1; then echo same; else echo differ; fi
}
