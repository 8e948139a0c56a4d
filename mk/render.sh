#!/bin/sh
# `make render-test` (mk/render.mk): renders the same files with `oxvdb render` and
# OpenVDB's vdb_render, same camera and shader, and compares the two PPMs per channel
# (examples/render_compare.rs: mean absolute difference, PSNR).
#
#   mk/render.sh OXVDB RENDER_COMPARE VDB_RENDER DIR MAX_MAD MIN_PSNR
#
# Each case gives oxvdb's options; vdb_render gets the same ones with one dash (its
# spelling), less --volume (vdb_render renders every grid that is not a level set as a
# fog volume).
set -eu
oxvdb=$1 cmp=$2 vdb_render=$3 dir=$4 max_mad=$5 min_psnr=$6
command -v "$vdb_render" >/dev/null 2>&1 || {
  echo "render-test: $vdb_render not found (scripts/setup.sh installs libopenvdb-tools)" >&2
  exit 1
}
mkdir -p "$dir"

# The inputs: a sphere and a dodecahedron (level sets), an octahedron away from the
# origin (for the default camera) and a fog volume (a soft ball with a hole).
"$oxvdb" sphere "$dir/sphere.vdb" --radius 10 --voxel-size 0.2
"$oxvdb" platonic "$dir/dodecahedron.vdb" --faces 12 --scale 6 --voxel-size 0.1
"$oxvdb" platonic "$dir/octahedron.vdb" --faces 8 --scale 3 --center 5,4,-20 --voxel-size 0.1
"$cmp" fog "$dir/fog.vdb"

passed=0 failed=0
check() {
  name=$1 file=$2
  shift 2
  echo "== $name: oxvdb render $file $*"
  "$oxvdb" render "$dir/$file" "$dir/$name-oxvdb.ppm" "$@"
  vdb_args=""
  for a in "$@"; do
    case $a in
      --volume) ;;
      --*) vdb_args="$vdb_args ${a#-}" ;;
      *) vdb_args="$vdb_args $a" ;;
    esac
  done
  # No dot in the name but the extension's: vdb_render strips ".ppm" and adds it back
  # only if no other dot is left in the path.
  # shellcheck disable=SC2086 # the options are words without spaces
  "$vdb_render" "$dir/$file" "$dir/$name-vdb_render.ppm" $vdb_args
  if "$cmp" diff "$dir/$name-oxvdb.ppm" "$dir/$name-vdb_render.ppm" "$max_mad" "$min_psnr"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
  fi
}

check sphere-diffuse sphere.vdb --res 200x150 --translate 0,0,40 --shader diffuse
check sphere-normal sphere.vdb --res 200x150 --translate 0,0,40 --shader normal
check dodecahedron-diffuse dodecahedron.vdb --res 200x150 --translate 8,6,14 --shader diffuse
check dodecahedron-normal dodecahedron.vdb --res 200x150 --translate 8,6,14 --shader normal
check dodecahedron-matte-rotate dodecahedron.vdb --res 200x150 --translate 3,-2,15 \
  --rotate 10,20,5 --shader matte
check dodecahedron-ortho-position-4spp dodecahedron.vdb --res 200x150 --camera ortho \
  --frame 16 --translate 8,6,14 --shader position --samples 4
check octahedron-default-camera octahedron.vdb --res 200x150
check fog fog.vdb --volume --res 200x150 --translate 2,3,12
check fog-coloured fog.vdb --volume --res 200x150 --translate -4,2,11 --lookat 0,0,0 \
  --absorb 0.4,0.2,0.1 --scatter 1,1.5,2 --light 1,0.2,0.5,0.9,0.8,0.6 --gain 0.3

echo "render-test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
