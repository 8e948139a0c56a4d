#!/bin/sh
# The .vdb round trips through OpenVDB (issue 6), run by `make io-test` (mk/io.mk).
#
#   run.sh BUILD_DIR        with OXVDB, IO_GEN, IO_CHECK, CARGO set
#
# 1. io_gen writes files with OpenVDB (every type, compression, half floats,
#    instances, several grids, maps, level sets, a stream); io_check dumps how
#    OpenVDB reads each. oxvdb must read each the same (`oxvdb dump`, and the Rust
#    tests in tests/io_openvdb.rs), and `oxvdb print --json` must agree with OpenVDB.
# 2. `oxvdb copy` rewrites each file with every compression, and with --half; OpenVDB
#    must read each copy as it reads the original (for --half: as it reads OpenVDB's
#    own half-float rewrite of the original), and vdb_print must accept it.
# 3. tests/io_openvdb.rs writes files from scratch; OpenVDB must read them as oxvdb does.
# 4. The C API (io_capi, C99 against the installed library): it must list each file
#    (metadata, names, types, active boxes, counts, backgrounds, transforms) as OpenVDB
#    reads it, and its copies of each file (grids read by index and name, written with
#    every codec, and with 16-bit floats) must read in OpenVDB as the original (as
#    OpenVDB's own half-float rewrite): values, states, tiles, metadata, transforms.
# 5. Instances written through the C API: OpenVDB shares each parent's tree with its
#    instance (getGrids), reads each instance alone with its parent's tree (readGrid),
#    reads the file as oxvdb does, and vdb_print accepts it.
set -u
B=$1
: "${OXVDB:?}" "${IO_GEN:?}" "${IO_CHECK:?}" "${IO_CAPI:?}" "${CARGO:=cargo}"
files=$B/files
out=$B/out
rm -rf "$files" "$out" "$B/rust"
mkdir -p "$files" "$out"
passed=0
failed=0

pass() { passed=$((passed + 1)); }
fail() {
    failed=$((failed + 1))
    echo "FAIL: $*"
}
# same A B WHAT: files A and B are identical.
same() {
    if cmp -s "$1" "$2"; then pass; else
        fail "$3"
        diff "$1" "$2" | head -n 6
    fi
}
# json_same A B WHAT: the grids of two `print --json` outputs agree (by name; voxel
# sizes to 1e-9, since OpenVDB derives them from the map).
json_same() {
    if python3 - "$1" "$2" <<'PY'
import json, math, sys
a, b = (json.load(open(p))["grids"] for p in sys.argv[1:3])
key = lambda g: g["name"]
a, b = sorted(a, key=key), sorted(b, key=key)
ok = len(a) == len(b)
for x, y in zip(a, b):
    for k in ("name", "value_type", "active_voxel_count", "leaf_count", "active_bbox", "background"):
        ok &= x[k] == y[k]
    ok &= all(math.isclose(u, v, rel_tol=1e-9) for u, v in zip(x["voxel_size"], y["voxel_size"]))
sys.exit(0 if ok else 1)
PY
    then pass; else fail "$3"; fi
}
run() {
    if "$@" > /dev/null 2> "$out/stderr"; then pass; else
        fail "$*"
        head -n 5 "$out/stderr"
    fi
}

"$IO_GEN" "$files" || { echo "io_gen failed"; exit 1; }
for f in "$files"/*.vdb; do
    n=$(basename "$f" .vdb)
    "$IO_CHECK" dump "$f" > "$out/$n.ref" || fail "OpenVDB dumps $n"
done

# Rust tests: oxvdb reads OpenVDB's files; oxvdb writes files for step 3.
if OXVDB_IO_DIR=$B "$CARGO" test --quiet --test io_openvdb -- --include-ignored > "$out/cargo.log" 2>&1; then pass; else
    fail "cargo test --test io_openvdb"
    tail -n 20 "$out/cargo.log"
fi

for f in "$files"/*.vdb; do
    n=$(basename "$f" .vdb)
    "$OXVDB" dump "$f" > "$out/$n.ox" 2>&1
    same "$out/$n.ref" "$out/$n.ox" "oxvdb reads $n as OpenVDB does"
    "$OXVDB" print --json "$f" > "$out/$n.json" 2>&1
    "$IO_CHECK" json "$f" > "$out/$n.refjson"
    json_same "$out/$n.refjson" "$out/$n.json" "oxvdb print --json $n"
    run "$OXVDB" print "$f"
    for c in keep none zip blosc; do
        o=$out/$n.$c.vdb
        if [ "$c" = keep ]; then run "$OXVDB" copy "$f" "$o"
        else run "$OXVDB" copy "$f" "$o" --compression "$c"; fi
        "$IO_CHECK" dump "$o" > "$o.dump" 2>&1
        same "$out/$n.ref" "$o.dump" "OpenVDB reads oxvdb's $c copy of $n as the original"
        run vdb_print "$o"
    done
    "$IO_CHECK" halfref "$f" "$out/$n.halfref.vdb"
    "$IO_CHECK" dump "$out/$n.halfref.vdb" > "$out/$n.halfref" 2>&1
    for c in zip blosc; do
        o=$out/$n.half.$c.vdb
        run "$OXVDB" copy "$f" "$o" --compression "$c" --half
        "$IO_CHECK" dump "$o" > "$o.dump" 2>&1
        same "$out/$n.halfref" "$o.dump" "OpenVDB reads oxvdb's --half $c copy of $n as its own"
        run vdb_print -l "$o"
    done
done

for f in "$B"/rust/*.vdb; do
    n=rust_$(basename "$f" .vdb)
    "$IO_CHECK" dump "$f" > "$out/$n.ref" 2>&1
    "$OXVDB" dump "$f" > "$out/$n.ox" 2>&1
    same "$out/$n.ox" "$out/$n.ref" "OpenVDB reads oxvdb-written $n as oxvdb does"
    run vdb_print -l "$f"
done

# The C API.
for f in "$files"/*.vdb; do
    n=$(basename "$f" .vdb)
    "$IO_CHECK" list "$f" > "$out/$n.reflist" 2>&1
    "$IO_CAPI" list "$f" > "$out/$n.capilist" 2>&1
    same "$out/$n.reflist" "$out/$n.capilist" "the C API lists $n as OpenVDB does"
    case $n in *instance*) continue ;; esac  # copies hold each instance's own tree
    for c in none zip blosc; do
        o=$out/$n.capi.$c.vdb
        run "$IO_CAPI" copy "$f" "$o" "$c"
        "$IO_CHECK" dump "$o" > "$o.dump" 2>&1
        same "$out/$n.ref" "$o.dump" "OpenVDB reads the C API's $c copy of $n as the original"
    done
    o=$out/$n.capi.half.vdb
    run "$IO_CAPI" copy "$f" "$o" zip half
    "$IO_CHECK" dump "$o" > "$o.dump" 2>&1
    same "$out/$n.halfref" "$o.dump" "OpenVDB reads the C API's half copy of $n as its own"
done
o=$out/capi_instance.vdb
run "$IO_CAPI" instance "$o"
"$IO_CHECK" dump "$o" > "$o.dump" 2>&1
"$OXVDB" dump "$o" > "$o.ox" 2>&1
same "$o.dump" "$o.ox" "OpenVDB reads the C API's instances as oxvdb does"
grep '^grid ' "$o.dump" > "$o.grids"
printf '%s\n' "grid 0 density float half=0 tree=0" "grid 1 density_instance float half=0 tree=0" \
    "grid 2 labels int32 half=0 tree=2" "grid 3 labels_instance int32 half=0 tree=2" > "$o.expect"
same "$o.expect" "$o.grids" "OpenVDB shares each parent's tree with its C API instance"
for g in density labels; do
    if "$IO_CHECK" tree "$o" "$g" > "$o.$g" 2>&1 &&
        "$IO_CHECK" tree "$o" "${g}_instance" > "$o.${g}_instance" 2>&1; then
        same "$o.$g" "$o.${g}_instance" "OpenVDB's readGrid gives ${g}_instance the tree of $g"
    else fail "OpenVDB's readGrid of $g and ${g}_instance"; fi
done
run vdb_print -l "$o"
printf 'not a vdb' > "$out/bad.vdb"
if "$IO_CAPI" list "$out/bad.vdb" 2> "$out/bad.err" || ! grep -q "OXVDB_STATUS_CORRUPT_FILE" "$out/bad.err"; then
    fail "the C API rejects a bad file"
else pass; fi

# Errors: a clear message and a non-zero exit.
printf 'not a vdb' > "$out/bad.vdb"
if "$OXVDB" print "$out/bad.vdb" 2> "$out/bad.err" || ! grep -q "not a VDB file" "$out/bad.err"; then
    fail "oxvdb print rejects a bad file"
else pass; fi
if "$OXVDB" copy "$out/missing.vdb" "$out/x.vdb" 2> /dev/null; then fail "copy of a missing file"; else pass; fi

echo "io round trips: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
