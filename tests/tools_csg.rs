//! CSG, composites and topology booleans (src/tools/{csg,composite,topology}.rs) against
//! exact models: level sets built here voxel by voxel (box and sphere SDFs, pruned so
//! that their interiors become tiles), compared with the voxel-wise definitions
//! (`min`, `max`, `max(a, -b)`); topology against a set of active voxels; composites
//! against a map of (value, state). Every operation gives identical trees with 1 and 2
//! threads. Small [2,2,2] trees put tiles at every level into few voxels; the standard
//! [5,4,3] tree checks the real configuration.

mod common;

use std::collections::{HashMap, HashSet};

use common::TinyUpper;
use oxvdb::math::{Coord, CoordBBox};
use oxvdb::tools::{
    CompositeOp, CsgError, CsgOp, comp_replace, composite, csg, csg_copy, csg_steal,
    narrow_band_sphere, topology_difference, topology_intersection, topology_union,
};
use oxvdb::tree::{Node, Tree, Tree543, ValueWrite};
use proptest::prelude::*;

type Tiny<T> = Tree<TinyUpper<T>>;

/// A narrow-band level set of the SDF `d`, voxels in `region`: active where `|d| < hw`,
/// inactive `±hw` elsewhere in the region, then pruned (interiors become `-hw` tiles).
fn level_set<C: Node<Value = f32>>(
    region: CoordBBox,
    hw: f32,
    d: impl Fn(f32, f32, f32) -> f32,
) -> Tree<C> {
    let mut t = Tree::<C>::new(hw);
    for x in region.min.x..=region.max.x {
        for y in region.min.y..=region.max.y {
            for z in region.min.z..=region.max.z {
                let v = d(x as f32, y as f32, z as f32);
                let c = Coord::new(x, y, z);
                if v.abs() < hw {
                    t.set_value(c, v);
                } else if v < 0.0 {
                    t.set_value_off_to(c, -hw);
                }
            }
        }
    }
    t.prune(0.0);
    t
}

fn sphere_sdf(c: [f32; 3], r: f32) -> impl Fn(f32, f32, f32) -> f32 {
    move |x, y, z| ((x - c[0]).powi(2) + (y - c[1]).powi(2) + (z - c[2]).powi(2)).sqrt() - r
}

fn box_sdf(lo: [f32; 3], hi: [f32; 3]) -> impl Fn(f32, f32, f32) -> f32 {
    move |x, y, z| {
        let p = [x, y, z];
        let mut out = 0.0f32;
        let mut inside = f32::NEG_INFINITY;
        for i in 0..3 {
            let q = (lo[i] - p[i]).max(p[i] - hi[i]);
            out += q.max(0.0).powi(2);
            inside = inside.max(q);
        }
        if inside > 0.0 { out.sqrt() } else { inside }
    }
}

fn region(lo: i32, hi: i32) -> CoordBBox {
    CoordBBox::new(Coord::splat(lo), Coord::splat(hi))
}

/// Two shapes from a seed: spheres or boxes, overlapping or not, at negative coordinates.
fn shapes<C: Node<Value = f32>>(seed: u64) -> (Tree<C>, Tree<C>, CoordBBox) {
    let mut r = common::Rng::new(seed);
    let hw = [1.5f32, 2.0, 3.0][r.below(3) as usize];
    let reg = region(-24, 18);
    let one = |r: &mut common::Rng| -> Tree<C> {
        let c = [
            r.range(-14, 8) as f32,
            r.range(-14, 8) as f32,
            r.range(-14, 8) as f32,
        ];
        let s = r.range(3, 9) as f32;
        if r.coin() {
            level_set(reg, hw, sphere_sdf(c, s))
        } else {
            let lo = [c[0] - s, c[1] - s * 0.5, c[2] - s * 0.7];
            let hi = [c[0] + s * 0.8, c[1] + s, c[2] + s * 0.3];
            level_set(reg, hw, box_sdf(lo, hi))
        }
    };
    let a = one(&mut r);
    let b = one(&mut r);
    let mut probe = reg;
    probe.min = probe.min.offset(-4, -4, -4);
    probe.max = probe.max.offset(4, 4, 4);
    (a, b, probe)
}

fn each(bbox: CoordBBox) -> impl Iterator<Item = Coord> {
    (bbox.min.x..=bbox.max.x).flat_map(move |x| {
        (bbox.min.y..=bbox.max.y)
            .flat_map(move |y| (bbox.min.z..=bbox.max.z).map(move |z| Coord::new(x, y, z)))
    })
}

fn voxel_op(op: CsgOp, a: f32, b: f32) -> f32 {
    match op {
        CsgOp::Union => a.min(b),
        CsgOp::Intersection => a.max(b),
        CsgOp::Difference => a.max(-b),
    }
}

fn threads<R: Send>(n: usize, f: impl FnOnce() -> R + Send) -> R {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

const OPS: [CsgOp; 3] = [CsgOp::Union, CsgOp::Intersection, CsgOp::Difference];

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Every voxel of the result is the voxel-wise operation of the inputs (level-set
    /// values lie in [-bg, bg], so the hierarchical shortcuts decide exactly as `min` and
    /// `max` would); the copy equals the in-place result; 1 and 2 threads agree.
    #[test]
    fn csg_is_voxelwise(seed in any::<u64>()) {
        let (a, b, probe) = shapes::<TinyUpper<f32>>(seed);
        for op in OPS {
            let mut x = a.clone();
            threads(1, || csg(&mut x, b.clone(), op)).unwrap();
            let mut y = a.clone();
            threads(2, || csg(&mut y, b.clone(), op)).unwrap();
            prop_assert!(x == y, "{op:?}: 1 and 2 threads differ");
            let z = csg_copy(&a, &b, op).unwrap();
            prop_assert!(x == z, "{op:?}: copy differs from in place");
            for c in each(probe) {
                let want = voxel_op(op, a.get_value(c), b.get_value(c));
                prop_assert_eq!(x.get_value(c), want, "{:?} at {}", op, c);
            }
        }
    }

    /// Union commutes: the same values and active states everywhere.
    #[test]
    fn union_commutes(seed in any::<u64>()) {
        let (a, b, probe) = shapes::<TinyUpper<f32>>(seed);
        let ab = csg_copy(&a, &b, CsgOp::Union).unwrap();
        let ba = csg_copy(&b, &a, CsgOp::Union).unwrap();
        prop_assert_eq!(ab.active_voxel_count(), ba.active_voxel_count());
        for c in each(probe) {
            prop_assert_eq!(ab.probe_value(c), ba.probe_value(c), "at {}", c);
        }
    }

    /// A shape minus itself is empty (no value below zero anywhere), and an
    /// intersection lies inside each operand.
    #[test]
    fn self_difference_empty_intersection_inside(seed in any::<u64>()) {
        let (a, b, probe) = shapes::<TinyUpper<f32>>(seed);
        let d = csg_copy(&a, &a, CsgOp::Difference).unwrap();
        prop_assert!(d.iter_value_all().all(|v| v.value >= 0.0));
        let i = csg_copy(&a, &b, CsgOp::Intersection).unwrap();
        for c in each(probe) {
            if i.get_value(c) < 0.0 {
                prop_assert!(a.get_value(c) < 0.0 && b.get_value(c) < 0.0, "at {}", c);
            }
        }
    }
}

/// The standard tree: a nested pair (the small sphere under the big one's interior
/// tiles), values voxel-wise as above, and the in-place forms consume `b`.
#[test]
fn standard_tree_nested_spheres() {
    let reg = region(-40, 40);
    let big: Tree543<f32> = level_set(reg, 3.0, sphere_sdf([0.0, 0.0, 0.0], 36.0));
    let small: Tree543<f32> = level_set(reg, 3.0, sphere_sdf([5.0, -4.0, 3.0], 6.0));
    assert!(big.iter_value_all().any(|v| v.level > 0 && v.value < 0.0));
    for op in OPS {
        let out = csg_copy(&big, &small, op).unwrap();
        for c in each(CoordBBox::new(
            Coord::new(-4, -12, -5),
            Coord::new(14, 4, 11),
        )) {
            assert_eq!(
                out.get_value(c),
                voxel_op(op, big.get_value(c), small.get_value(c)),
                "{op:?} at {c}"
            );
        }
    }
    // The union is the big sphere: the small one's leaves were dropped whole.
    let u = csg_copy(&big, &small, CsgOp::Union).unwrap();
    assert_eq!(u.leaf_count(), big.leaf_count());
    assert_eq!(u.active_voxel_count(), big.active_voxel_count());
}

/// `csg_steal` gives what `csg_copy` gives and leaves `b` empty with its background, as
/// OpenVDB documents for csgUnion's second grid; refused operands are both kept.
#[test]
fn steal_empties_b_and_keeps_operands_on_error() {
    let reg = region(-20, 20);
    for op in OPS {
        let mut a: Tree543<f32> = level_set(reg, 3.0, sphere_sdf([0.0, 0.0, 0.0], 10.0));
        let mut b: Tree543<f32> = level_set(reg, 2.0, sphere_sdf([6.0, 3.0, -2.0], 8.0));
        let want = csg_copy(&a, &b, op).unwrap();
        csg_steal(&mut a, &mut b, op).unwrap();
        assert!(a == want, "{op:?}");
        assert_eq!((b.leaf_count(), b.active_voxel_count()), (0, 0));
        assert_eq!(b.background(), 2.0);
    }
    let mut a: Tree543<f32> = level_set(reg, 3.0, sphere_sdf([0.0, 0.0, 0.0], 10.0));
    let (a0, mut bad) = (a.clone(), Tree543::<f32>::new(-1.0));
    bad.set_value(Coord::new(1, 2, 3), 0.5);
    let bad0 = bad.clone();
    assert_eq!(
        csg_steal(&mut a, &mut bad, CsgOp::Union),
        Err(CsgError::NotLevelSet("B"))
    );
    assert!(a == a0 && bad == bad0);
}

#[test]
fn csg_refuses_non_level_sets() {
    let mut a = narrow_band_sphere(5.0, 2.0);
    let b = Tree543::<f32>::new(-1.0);
    assert_eq!(
        csg(&mut a, b.clone(), CsgOp::Union),
        Err(CsgError::NotLevelSet("B"))
    );
    assert_eq!(
        csg_copy(&b, &a, CsgOp::Difference).err(),
        Some(CsgError::NotLevelSet("A"))
    );
}

// ------------------------------------------------------------------------------------
// Topology

/// A tree of random voxels and small (leaf-sized) tiles, and its active set.
fn random_topology<T: oxvdb::tree::Value>(seed: u64, value: T) -> (Tiny<T>, HashSet<Coord>) {
    let mut r = common::Rng::new(seed);
    let mut t = Tiny::<T>::new(value);
    for _ in 0..r.range(0, 300) {
        let c = Coord::new(
            r.range(-40, 40) as i32,
            r.range(-40, 40) as i32,
            r.range(-40, 40) as i32,
        );
        match r.below(4) {
            0 => {
                t.add_tile(1 + r.below(2) as u32, c, value, r.coin())
                    .unwrap();
            }
            1 => t.set_value_off(c),
            _ => t.set_value(c, value),
        }
    }
    let set = active_set(&t);
    (t, set)
}

fn active_set<C: Node>(t: &Tree<C>) -> HashSet<Coord> {
    let mut s = HashSet::new();
    for v in t.iter_value_on() {
        let d = v.dim as i32;
        for c in each(CoordBBox::new(v.coord, v.coord.offset(d - 1, d - 1, d - 1))) {
            s.insert(c);
        }
    }
    s
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Union, intersection and difference of an f32 tree with a bool tree against the
    /// set model; values of `a` never change where `a` had them; 1 and 2 threads agree.
    #[test]
    fn topology_matches_set_model(sa in any::<u64>(), sb in any::<u64>()) {
        let (a, ma) = random_topology::<f32>(sa, 1.5);
        let (b, mb) = random_topology::<bool>(sb, true);
        for (name, want) in [
            ("union", ma.union(&mb).copied().collect::<HashSet<_>>()),
            ("intersection", ma.intersection(&mb).copied().collect()),
            ("difference", ma.difference(&mb).copied().collect()),
        ] {
            let run = |n: usize| {
                let mut x = a.clone();
                threads(n, || match name {
                    "union" => topology_union(&mut x, &b),
                    "intersection" => topology_intersection(&mut x, &b),
                    _ => topology_difference(&mut x, &b),
                });
                x
            };
            let x = run(1);
            prop_assert!(x == run(2), "{}: 1 and 2 threads differ", name);
            prop_assert_eq!(&active_set(&x), &want, "{}", name);
            prop_assert_eq!(x.active_voxel_count() as usize, want.len());
            prop_assert!(x.iter_value_all().all(|v| v.value == 1.5), "{}: values", name);
        }
    }
}

// ------------------------------------------------------------------------------------
// Composites

/// A tree of random voxel values and states in a small box, with a leaf-sized tile.
fn random_values(seed: u64, bg: f32) -> Tiny<f32> {
    let mut r = common::Rng::new(seed);
    let mut t = Tiny::<f32>::new(bg);
    for _ in 0..200 {
        let c = Coord::new(
            r.range(-20, 20) as i32,
            r.range(-20, 20) as i32,
            r.range(-20, 20) as i32,
        );
        let v = r.range(-16, 16) as f32 / 4.0;
        if r.chance(3, 4) {
            t.set_value(c, v);
        } else {
            t.set_value_off_to(c, v);
        }
    }
    let c = Coord::new(r.range(-20, 20) as i32, 0, 0);
    t.add_tile(1, c, r.range(-8, 8) as f32, r.coin()).unwrap();
    t
}

fn comp_op(op: CompositeOp, a: f32, b: f32) -> f32 {
    match op {
        CompositeOp::Max => a.max(b),
        CompositeOp::Min => a.min(b),
        CompositeOp::Sum => a + b,
        CompositeOp::Mul => a * b,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// Every voxel is `op(a, b)`, active where either is; the background combines;
    /// replace writes b's active values over a and keeps a's elsewhere.
    #[test]
    fn composites_are_voxelwise(sa in any::<u64>(), sb in any::<u64>()) {
        let (a, b) = (random_values(sa, 0.5), random_values(sb, -2.0));
        let probe = region(-28, 28);
        for op in [CompositeOp::Max, CompositeOp::Min, CompositeOp::Sum, CompositeOp::Mul] {
            let mut x = a.clone();
            threads(1, || composite(&mut x, b.clone(), op));
            let mut y = a.clone();
            threads(2, || composite(&mut y, b.clone(), op));
            prop_assert!(x == y, "{:?}: 1 and 2 threads differ", op);
            prop_assert_eq!(x.background(), comp_op(op, 0.5, -2.0));
            for c in each(probe) {
                let ((av, aon), (bv, bon)) = (a.probe_value(c), b.probe_value(c));
                prop_assert_eq!(x.probe_value(c), (comp_op(op, av, bv), aon || bon), "{:?} at {}", op, c);
            }
        }
        let mut x = a.clone();
        comp_replace(&mut x, &b);
        let values: HashMap<Coord, f32> = active_set(&b).into_iter().map(|c| (c, b.get_value(c))).collect();
        for c in each(probe) {
            let (av, aon) = a.probe_value(c);
            let want = match values.get(&c) {
                Some(v) => (*v, true),
                None => (av, aon),
            };
            prop_assert_eq!(x.probe_value(c), want, "replace at {}", c);
        }
    }
}
