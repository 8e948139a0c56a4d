#!/usr/bin/env python3
"""Generates the cases of test_misuse.c from oxvdb.h.

    gen_misuse.py HEADER OUT

Reads every function the header declares (the exported `oxvdb_*` functions) and writes
OUT, a C header with one thunk per function and a table saying what each argument is:
a handle (which type), a handle output, an input or output array (of elements or of
fixed-size rows, `const double (*origins)[3]`), a string, or a value passed by copy (the
thunk holds a valid one), and what the valid call needs of its handles (PREP). test_misuse.c then calls each function
with each documented misuse that its signature admits (see there).

Every argument must be classified. A new handle type, a new argument type or a new
argument name that the tables below do not know fails the generator, so a new function
cannot go untested by accident: add it to the tables (or, with a reason, to SKIP).
The output depends only on the header.
"""
import re
import sys

TYPES = ["f32", "f64", "i32", "i64", "bool", "vec3f", "mask"]
VALUE_C = {"f32": "float", "f64": "double", "i32": "int32_t", "i64": "int64_t",
           "bool": "bool", "vec3f": "oxvdb_vec3f", "mask": "bool"}

# Opaque handle types: C type -> handle id in test_misuse.c.
HANDLES = {"oxvdb_file": "H_FILE", "oxvdb_file_writer": "H_WRITER", "oxvdb_mesh": "H_MESH"}
for t in TYPES:
    HANDLES[f"oxvdb_grid_{t}"] = f"H_GRID_{t.upper()}"
    HANDLES[f"oxvdb_accessor_{t}"] = f"H_ACC_{t.upper()}"
    HANDLES[f"oxvdb_value_iter_{t}"] = f"H_ITER_{t.upper()}"
    HANDLES[f"oxvdb_leaf_cursor_{t}"] = f"H_CURSOR_{t.upper()}"

# Valid values of the arguments passed by copy, by (C type, argument name).
VALUES = {
    ("float", "value"): "0.5f", ("float", "background"): "1.0f",
    ("float", "tolerance"): "0.0f", ("float", "inside"): "-1.0f",
    ("float", "outside"): "1.0f", ("float", "iso"): "0.0f", ("float", "radius"): "5.0f",
    ("float", "voxel_size"): "1.0f", ("float", "half_width"): "3.0f",
    ("float", "scale"): "1.0f",
    ("double", "value"): "0.5", ("double", "background"): "1.0",
    ("double", "tolerance"): "0.0", ("double", "inside"): "-1.0",
    ("double", "outside"): "1.0", ("double", "iso"): "0.0", ("double", "min"): "0.0",
    ("double", "max"): "1.0", ("double", "voxel_size"): "1.0",
    ("double", "half_width"): "3.0",
    ("int32_t", "value"): "2", ("int32_t", "background"): "1",
    ("int32_t", "tolerance"): "0", ("int32_t", "iterations"): "1",
    ("int64_t", "value"): "2", ("int64_t", "background"): "1",
    ("int64_t", "tolerance"): "0",
    ("bool", "value"): "true", ("bool", "background"): "false", ("bool", "active"): "true",
    ("bool", "tolerance"): "false", ("bool", "enabled"): "true",
    ("bool", "half_float"): "false", ("bool", "world_space"): "true",
    ("oxvdb_vec3f", "value"): "V3F(0.5f)", ("oxvdb_vec3f", "background"): "V3F(1.0f)",
    ("oxvdb_vec3f", "tolerance"): "V3F(0.0f)", ("oxvdb_vec3f", "center"): "V3F(0.0f)",
    ("oxvdb_vec3d", "value"): "V3D(1.0)", ("oxvdb_vec3d", "min"): "V3D(0.0)",
    ("oxvdb_vec3d", "max"): "V3D(4.0)", ("oxvdb_vec3d", "point"): "V3D(0.5)",
    ("oxvdb_vec3d", "world"): "V3D(0.5)", ("oxvdb_vec3d", "index"): "V3D(0.5)",
    ("oxvdb_vec3d", "translation"): "V3D(0.0)", ("oxvdb_vec3d", "voxel_size"): "V3D(1.0)",
    ("oxvdb_coord", "xyz"): "XYZ(1, 2, 3)", ("oxvdb_coord", "center"): "XYZ(0, 0, 0)",
    ("oxvdb_bbox", "bbox"): "BOX(0, 1)",
    ("uint32_t", "op"): "0", ("uint32_t", "level"): "1",
    ("uint32_t", "neighbors"): "OXVDB_NEIGHBORS_FACE", ("uint32_t", "tile_policy"): "0",
    ("uint32_t", "sampler"): "OXVDB_SAMPLER_BOX", ("uint32_t", "space"): "OXVDB_SPACE_INDEX",
    ("uint32_t", "filter"): "OXVDB_VALUE_FILTER_ALL",
    ("uint32_t", "compression"): "OXVDB_COMPRESSION_ZIP", ("uint32_t", "faces"): "4",
    ("uint32_t", "checks"): "9", ("uint32_t", "status"): "0",
    ("uint32_t", "dilation"): "1", ("uint32_t", "voxels"): "0",
    ("uint32_t", "half_width"): "1",
    ("size_t", "n"): "2", ("size_t", "capacity"): "64", ("size_t", "bins"): "4",
    ("size_t", "meta_index"): "0",
    ("double", "t0"): "0.0", ("double", "t1"): "1.0",
    ("oxvdb_velocity_fn", "velocity"): "misuse_velocity",
    # Conversions (src/capi/conversions.rs): BOX(0, 1) holds 8 voxels.
    ("float", "cutoff"): "3.0f", ("double", "cutoff"): "3.0",
    ("uint32_t", "layout"): "OXVDB_DENSE_X_MAJOR", ("size_t", "len"): "8",
    ("bool", "keep_interior"): "true",
    ("float", "isovalue"): "0.0f", ("double", "isovalue"): "0.0",
    ("uint32_t", "input"): "OXVDB_SWEEP_INPUT_SDF", ("uint32_t", "domain"): "OXVDB_SWEEP_ALL",
    ("bool", "ignore_active_tiles"): "false",
    ("oxvdb_ext_fn", "f"): "misuse_ext", ("oxvdb_ext_vec3_fn", "f"): "misuse_ext_vec3",
}

# Arguments passed through untouched, by (C type, argument name): the valid value.
# A callback's `void *user` may be anything, NULL included.
PASSTHROUGH = {("void *", "user"): "NULL"}

# Valid values that depend on the function: (function pattern, argument name) -> value;
# these come before VALUES.
FN_VALUES = {
    (r"oxvdb_grid_\w+_volume_spans", "space"): "OXVDB_RAY_INDEX",
}

# Input arrays and structures by pointer, by C type (pointed-to, without const):
# what test_misuse.c fills them with.
INPUTS = {"oxvdb_coord": "IN_ZERO", "oxvdb_vec3d": "IN_ZERO", "oxvdb_mat34": "IN_IDENTITY",
          "float": "IN_ZERO", "double": "IN_ZERO", "int32_t": "IN_ZERO", "int64_t": "IN_ZERO",
          "bool": "IN_ZERO", "oxvdb_vec3f": "IN_ZERO", "double[3]": "IN_ZERO",
          "oxvdb_ray_options": "IN_ZERO", "oxvdb_tracker_options": "IN_ZERO",
          "oxvdb_advection_options": "IN_ZERO", "oxvdb_sweep_options": "IN_ZERO",
          "oxvdb_volume_to_mesh_options": "IN_ZERO"}

# Output pointed-to types (written by the call; buffers of 16 KiB each).
OUTPUTS = {"bool", "size_t", "uint32_t", "uint64_t", "int32_t", "int64_t", "float",
           "double", "char", "oxvdb_coord", "oxvdb_vec3f", "oxvdb_vec3d", "oxvdb_bbox",
           "oxvdb_mat34", "oxvdb_stats", "oxvdb_level_set_issue", "oxvdb_level_set_measures",
           "uint8_t", "double[2]", "double[3]", "oxvdb_tracker_options",
           "oxvdb_advection_options", "oxvdb_sweep_options", "oxvdb_sweep_report",
           "void", "oxvdb_volume_to_mesh_options", "float[3]", "uint32_t[3]",
           "uint32_t[4]"} | \
          {f"oxvdb_leaf_{t}" for t in TYPES} | {f"oxvdb_value_item_{t}" for t in TYPES}

# Output pointers that may be NULL (documented in the function's comment: "unless NULL"):
# function pattern -> argument names. NULL there must succeed.
OPTIONAL = {
    r"oxvdb_value_iter_\w+_next_chunk(_full)?": {"dims_out"},
    r"oxvdb_value_iter_\w+_next_chunk_full": {"levels_out", "active_out"},
    r"oxvdb_grid_f(32|64)_intersect_rays": {"hit_out", "t_out", "position_out",
                                            "normal_out"},
    r"oxvdb_grid_f(32|64)_level_set_resize": {"changed_out"},
    # The callback's user pointer (`void *user`), only passed on.
    r"oxvdb_grid_f(32|64)_level_set_advect_fn": {"user"},
}

# Inputs that may be NULL (documented: "NULL `options`: ..."): function pattern ->
# argument names. NULL there must succeed.
OPTIONAL_IN = {
    r"oxvdb_grid_f(32|64)_(intersect_rays|ray_crossings)": {"options"},
    r"oxvdb_grid_f(32|64)_level_set_(normalize|normalize_masked|trim|track|dilate|erode|resize)":
        {"options"},
    r"oxvdb_grid_f(32|64)_level_set_advect(_enright|_fn)?": {"options"},
    r"oxvdb_grid_f(32|64)_(fog_to_sdf|sdf_to_sdf|dilate_sdf|mask_sdf|extend_field(_vec3)?)":
        {"options"},
    r"oxvdb_grid_f(32|64)_volume_to_mesh": {"options"},
}

# What a valid call needs of its grid handles beyond test_misuse.c's grid (one active
# voxel, 0.5 over background 1): function pattern -> preparation in test_misuse.c.
PREP = {  # P_LEVEL_SET: the grid class "level set"
    r"oxvdb_grid_f(32|64)_(intersect_rays|ray_crossings|level_set_measure)": "P_LEVEL_SET",
    r"oxvdb_grid_f(32|64)_level_set_(normalize|normalize_masked|trim|track|dilate|erode|resize)":
        "P_LEVEL_SET",
    r"oxvdb_grid_f(32|64)_level_set_advect(_enright|_fn)?": "P_LEVEL_SET",
    r"oxvdb_grid_f(32|64)_sdf_to_fog_volume": "P_LEVEL_SET",
    # P_SWEEP: voxels -0.5, 0.5, 1.5 along x (a crossing and a voxel to solve for), and a
    # mask voxel apart from them
    r"oxvdb_grid_f(32|64)_(fog_to_sdf|sdf_to_sdf|dilate_sdf|mask_sdf|extend_field(_vec3)?)":
        "P_SWEEP",
}

# The level-set filters and the generic filter (src/capi/level_set_filter.rs).
VALUES.update({
    ("uint32_t", "width"): "1", ("uint32_t", "iterations"): "1",
    ("float", "distance"): "0.5f", ("double", "distance"): "0.5",
    ("float", "mask_min"): "0.0f", ("float", "mask_max"): "1.0f",
    ("bool", "invert_mask"): "false",
})
_LS_FILTERS = (r"oxvdb_grid_f(32|64)_level_set_(mean|median|gaussian|laplacian|"
               r"mean_curvature|offset)(_masked)?")
OPTIONAL_IN[_LS_FILTERS] = {"options"}
PREP[_LS_FILTERS] = "P_LEVEL_SET"

# Mesh to volume (src/capi/mesh_to_volume.rs): two points, one triangle and one quad, all
# zero (a degenerate mesh at the origin, which converts).
INPUTS.update({"float[3]": "IN_ZERO", "uint32_t[3]": "IN_ZERO", "uint32_t[4]": "IN_ZERO",
               "oxvdb_mesh_to_volume_options": "IN_ZERO"})
OUTPUTS.add("oxvdb_mesh_to_volume_options")
VALUES.update({("size_t", "n_points"): "2", ("size_t", "n_tris"): "1",
               ("size_t", "n_quads"): "1"})
OPTIONAL_IN[r"oxvdb_mesh_to_level_set(_index)?_f(32|64)"] = {"options"}
# Particles to a level set (src/capi/particles_to_level_set.rs): rows of positions and
# velocities, the options filled with their defaults (zeros are out of range), the radii,
# velocities, options and report optional.
INPUTS.update({"float[3]": "IN_ZERO", "oxvdb_particles_options": "IN_PARTICLES_OPTIONS"})
OUTPUTS |= {"oxvdb_particles_options", "oxvdb_particles_report"}
OPTIONAL_IN[r"oxvdb_particles_to_level_set_f(32|64)"] = {"radii", "velocities", "options"}
OPTIONAL[r"oxvdb_particles_to_level_set_f(32|64)"] = {"report_out"}

# Functions not swept, with the reason. Keep it short: each entry is a function whose
# misuse nobody checks.
SKIP = {}

# Known failures: (function pattern, misuse) -> reason. A listed case is expected to
# fail; once it passes, test_misuse fails until the entry is removed.
KNOWN = {}


def fail(msg):
    sys.exit(f"gen_misuse.py: {msg}")


def declarations(header):
    """(return type, name, [(C type, argument name)]) of each exported function."""
    text = re.sub(r"/\*.*?\*/", " ", header, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    text = "\n".join(l for l in text.split("\n") if not l.lstrip().startswith("#"))
    text = text.replace('extern "C" {', " ")
    stmts, depth, cur = [], 0, []
    for ch in text:
        cur.append(ch)
        if ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
            if depth < 0:  # the end of extern "C"
                depth, cur = 0, []
            elif depth == 0 and "".join(cur).split("{", 1)[0].strip().endswith(")"):
                stmts.append("".join(cur))  # a function definition (static inline)
                cur = []
        elif ch == ";" and depth == 0:
            stmts.append("".join(cur))
            cur = []
    out = []
    for s in stmts:
        s = " ".join(s.split())
        if "{" in s or re.match(r"(typedef|static|enum|struct)\b", s):
            continue
        m = re.fullmatch(r"(?:extern )?([\w ]+?[\s*]+)(oxvdb_\w+)\s*\((.*)\)\s*;", s)
        if not m:
            if "oxvdb_" in s and "(" in s:
                fail(f"cannot parse the declaration `{s}`")
            continue
        ret, name, params = " ".join(m.group(1).split()), m.group(2), m.group(3).strip()
        args = []
        if params != "void":
            for p in params.split(","):
                # A pointer to rows of a fixed size: `const double (*origins)[3]`, or an
                # output of such a pointer: `const float (**points_out)[3]`.
                am = re.fullmatch(r"\s*(.*?)\(\s*(\*+)\s*(\w+)\s*\)\s*\[(\d+)\]\s*", p)
                if am:
                    args.append((f"{' '.join(am.group(1).split())} ({am.group(2)})"
                                 f"[{am.group(4)}]", am.group(3)))
                    continue
                pm = re.fullmatch(r"\s*(.*?)\s*\b(\w+)\s*", p)
                if not pm:
                    fail(f"{name}: cannot parse the argument `{p}`")
                ctype = " ".join(pm.group(1).replace("*", " * ").split())
                args.append((ctype.replace("* *", "**"), pm.group(2)))
        out.append((ret, name, args))
    return out


def opaque_types(header):
    return set(re.findall(r"typedef struct (oxvdb_\w+) \1;", header))


def value_type(name):
    m = re.search(r"_(f32|f64|i32|i64|bool|vec3f|mask)(?:_|$)", name)
    return m.group(1) if m else None


def string_for(fn, arg):
    """The valid contents of a `const char *` argument."""
    if arg == "key":
        for kind, key in (("int64", "i"), ("double", "d"), ("bool", "b"), ("vec3d", "v"),
                          ("string", "s")):
            if re.search(rf"_meta_get_{kind}$", fn):
                return key
        if re.search(r"_meta_(type|remove)$", fn):
            return "i"
        if re.search(r"_meta_set_\w+$", fn):
            return "k"
    if arg == "name":
        if fn == "oxvdb_file_find":
            return "g_f32"
        m = re.fullmatch(r"oxvdb_file_read_grid_(\w+)_by_name", fn)
        if m:
            return f"g_{m.group(1)}"
        if re.fullmatch(r"oxvdb_grid_\w+_set_name", fn):
            return "n"
    if arg == "path":
        if fn == "oxvdb_file_open":
            return "@in"
        if fn == "oxvdb_file_writer_write":
            return "@out"
    if arg == "value" and re.search(r"_meta_set_string$", fn):
        return "x"
    fail(f"{fn}: no valid string for `const char *{arg}`: add it to string_for")


def index_for(fn, arg):
    """Valid grid indices: the test file and the test writer hold one grid of each value
    type, in TYPES order."""
    t = value_type(fn)
    if arg == "index" and fn.startswith("oxvdb_file_"):
        return str(TYPES.index(t)) if re.fullmatch(r"oxvdb_file_read_grid_\w+", fn) else "0"
    if arg == "index" and re.fullmatch(r"oxvdb_leaf_cursor_\w+_at", fn):
        return "0"  # the test grids hold one leaf
    if arg == "parent" and fn.startswith("oxvdb_file_writer_add_instance_"):
        return str(TYPES.index(t))
    return None


def classify(fn, args, opaque):
    """Per argument: (kind, handle id or input fill or string, C expression for a
    by-copy value) and the thunk's C argument list."""
    kinds, exprs = [], []
    for i, (ctype, arg) in enumerate(args):
        base = ctype.replace("const", "").replace("*", "").strip()
        stars = ctype.count("*")
        const = ctype.startswith("const ")
        rows = re.fullmatch(r"(?:const )?(\w+) \(\*+\)\[(\d+)\]", ctype)
        if rows:  # an array of rows: its element type is the row
            base = f"{rows.group(1)}[{rows.group(2)}]"
        if base in opaque and base not in HANDLES:
            fail(f"{fn}: unknown handle type {base}: add it to HANDLES and test_misuse.c")
        if (ctype, arg) in PASSTHROUGH:
            kinds.append(("A_VALUE", "0", "NULL"))
            exprs.append(PASSTHROUGH[(ctype, arg)])
        elif base in HANDLES and stars == 1:
            kinds.append(("A_HANDLE", HANDLES[base], "NULL"))
            exprs.append(f"({ctype})p[{i}]")
        elif base in HANDLES and stars == 2 and not const:
            kinds.append(("A_HANDLE_OUT", HANDLES[base], "NULL"))
            exprs.append(f"({ctype})p[{i}]")
        elif ctype == "const char *":
            kinds.append(("A_STR", "0", f'"{string_for(fn, arg)}"'))
            exprs.append(f"(const char *)p[{i}]")
        elif stars == 1 and const:
            if base not in INPUTS:
                fail(f"{fn}: unknown input type `{ctype} {arg}`: add it to INPUTS")
            optional = any(re.fullmatch(pat, fn) and arg in names
                           for pat, names in OPTIONAL_IN.items())
            kinds.append(("A_IN_OPTIONAL" if optional else "A_IN", INPUTS[base], "NULL"))
            exprs.append(f"({ctype})p[{i}]")
        elif stars == 1:
            if base not in OUTPUTS:
                fail(f"{fn}: unknown output type `{ctype} {arg}`: add it to OUTPUTS")
            optional = any(re.fullmatch(pat, fn) and arg in names
                           for pat, names in OPTIONAL.items())
            kinds.append(("A_OUT_OPTIONAL" if optional else "A_OUT", "0", "NULL"))
            exprs.append(f"({ctype})p[{i}]")
        elif stars == 0:
            v = index_for(fn, arg) if ctype == "size_t" else None
            if v is None:
                v = next((fv for (pat, name), fv in FN_VALUES.items()
                          if name == arg and re.fullmatch(pat, fn)), None)
            if v is None:
                v = VALUES.get((ctype, arg))
            if v is None:
                fail(f"{fn}: no valid value for `{ctype} {arg}`: add it to VALUES")
            kinds.append(("A_VALUE", "0", "NULL"))
            exprs.append(v)
        elif stars == 2 and rows:  # an output of a pointer to rows
            if base not in OUTPUTS:
                fail(f"{fn}: unknown output type `{ctype} {arg}`: add it to OUTPUTS")
            kinds.append(("A_OUT", "0", "NULL"))
            exprs.append(f"({ctype})p[{i}]")
        else:
            fail(f"{fn}: cannot classify the argument `{ctype} {arg}`")
    return kinds, exprs


def main():
    if len(sys.argv) != 3:
        fail("usage: gen_misuse.py HEADER OUT")
    header = open(sys.argv[1], encoding="utf-8").read()
    opaque = opaque_types(header)
    for t in sorted(opaque - set(HANDLES)):
        fail(f"unknown opaque type {t}: add it to HANDLES and test_misuse.c")
    decls = declarations(header)
    if len(decls) < 100:
        fail(f"only {len(decls)} functions found in {sys.argv[1]}")
    known_used = set()
    thunks, rows, untested = [], [], []
    for ret, fn, args in decls:
        if fn in SKIP:
            untested.append((fn, SKIP[fn]))
            continue
        kinds, exprs = classify(fn, args, opaque)
        if all(k == "A_VALUE" for k, _, _ in kinds):
            untested.append((fn, "no pointer or handle argument"))
            continue
        if ret != "oxvdb_status":
            fail(f"{fn}: takes pointers but returns {ret}, not oxvdb_status")
        if len(args) > 10:
            fail(f"{fn}: more than 10 arguments: raise MAX_ARGS in test_misuse.c")
        n = len(rows)
        thunks.append(f"static oxvdb_status f{n}(void *const *p)\n{{\n"
                      f"    return {fn}({', '.join(exprs)});\n}}")
        known = [(m, why) for (pat, m), why in KNOWN.items() if re.fullmatch(pat, fn)]
        if len(known) > 1:
            fail(f"{fn}: more than one KNOWN entry")
        for pat, m in KNOWN:
            if re.fullmatch(pat, fn):
                known_used.add((pat, m))
        km, kwhy = known[0] if known else ("M_NONE", None)
        km = km if km == "M_NONE" else f"M_{km}"
        kwhy = "NULL" if kwhy is None else '"' + kwhy.replace('"', '\\"') + '"'
        cargs = ", ".join(f"{{{k}, {h}, {s}}}" for k, h, s in kinds)
        preps = [p for pat, p in PREP.items() if re.fullmatch(pat, fn)]
        prep = preps[0] if preps else "P_NONE"
        rows.append(f'    {{"{fn}", f{n}, {len(args)}, {{{cargs}}}, {km}, {kwhy}, {prep}}},')
    for pat, m in sorted(set(KNOWN) - known_used):
        fail(f"KNOWN entry ({pat}, {m}) matches no function: remove it")
    for pat, names in list(OPTIONAL.items()) + list(OPTIONAL_IN.items()):
        for name in names:
            if not any(re.fullmatch(pat, fn) and name in (a for _, a in args)
                       for _, fn, args in decls):
                fail(f"OPTIONAL(_IN) entry ({pat}, {name}) matches no argument: remove it")
    for pat, name in FN_VALUES:
        if not any(re.fullmatch(pat, fn) and name in (a for _, a in args)
                   for _, fn, args in decls):
            fail(f"FN_VALUES entry ({pat}, {name}) matches no argument: remove it")
    for pat in PREP:
        if not any(re.fullmatch(pat, fn) for _, fn, _ in decls):
            fail(f"PREP entry {pat} matches no function: remove it")
    out = ["/* Generated by capi-tests/gen_misuse.py from oxvdb.h: do not edit. */", ""]
    out += thunks
    out.append("static const struct fn_case CASES[] = {")
    out += rows
    out.append("};")
    out.append("static const char *const UNTESTED[][2] = {")
    out += [f'    {{"{fn}", "{why}"}},' for fn, why in untested]
    out.append('    {NULL, NULL},')
    out.append("};")
    with open(sys.argv[2], "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
