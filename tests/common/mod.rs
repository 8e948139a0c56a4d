//! Shared support for the integration tests: a seeded RNG, the value types and tree shapes
//! under test, a reference model of a tree's values and states, random operation sequences
//! that drive a tree and the model side by side, and the checks that compare the two.
//!
//! Seeds: every randomized test derives its seeds from its own name, so runs are
//! reproducible; `OXVDB_SEED=<n>` (decimal or `0x` hex) reruns one seed, and
//! `OXVDB_SCALE=<k>` multiplies the number of seeds (for long soak runs).

#![allow(dead_code)]

use std::collections::{HashMap, HashSet};
use std::fmt;
use std::hash::{BuildHasherDefault, Hasher};
use std::marker::PhantomData;

use glam::Vec3;
use oxvdb::math::{Coord, CoordBBox};
use oxvdb::tree::{
    InternalNode, Leaf, LeafNode, Node, NodeInfo, RootSlot, Tree, TreeError, Upper, Value,
    ValueItem, ValueMask, ValueWrite, WriteAccessor,
};
use rayon::prelude::*;

// ---------------------------------------------------------------------------------------
// Random numbers and seeds
// ---------------------------------------------------------------------------------------

/// xorshift64* seeded through splitmix64, so that nearby seeds give unrelated streams.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator for `seed` (any value, zero included).
    pub fn new(seed: u64) -> Self {
        let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        Rng(if z == 0 { 0x2545_F491_4F6C_DD1D } else { z })
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in `0..n` (`n > 0`).
    pub fn below(&mut self, n: u64) -> u64 {
        assert!(n > 0);
        ((self.next_u64() as u128 * n as u128) >> 64) as u64
    }

    /// Uniform in `lo..=hi`.
    pub fn range(&mut self, lo: i64, hi: i64) -> i64 {
        assert!(lo <= hi);
        lo + self.below((hi - lo) as u64 + 1) as i64
    }

    /// True with probability `num / den`.
    pub fn chance(&mut self, num: u64, den: u64) -> bool {
        self.below(den) < num
    }

    /// A fair coin.
    pub fn coin(&mut self) -> bool {
        self.next_u64() >> 63 != 0
    }

    /// A uniformly chosen element.
    pub fn pick<T: Copy>(&mut self, s: &[T]) -> T {
        s[self.below(s.len() as u64) as usize]
    }

    /// An index chosen with probability proportional to its weight.
    pub fn weighted(&mut self, weights: &[u32]) -> usize {
        let total: u64 = weights.iter().map(|&w| w as u64).sum();
        let mut r = self.below(total);
        for (i, &w) in weights.iter().enumerate() {
            if r < w as u64 {
                return i;
            }
            r -= w as u64;
        }
        unreachable!("weights sum to {total}")
    }

    /// Fisher-Yates shuffle.
    pub fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            v.swap(i, self.below(i as u64 + 1) as usize);
        }
    }
}

/// The seed given in `OXVDB_SEED`, if any.
pub fn env_seed() -> Option<u64> {
    let s = std::env::var("OXVDB_SEED").ok()?;
    let s = s.trim();
    let parsed = match s.strip_prefix("0x").or_else(|| s.strip_prefix("0X")) {
        Some(hex) => u64::from_str_radix(hex, 16),
        None => s.parse(),
    };
    Some(parsed.unwrap_or_else(|_| panic!("OXVDB_SEED={s:?} is not a u64")))
}

/// The multiplier in `OXVDB_SCALE` (default 1).
pub fn scale() -> usize {
    std::env::var("OXVDB_SCALE")
        .ok()
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or(1)
}

/// The seeds a test runs: `OXVDB_SEED` alone if set, else `count * OXVDB_SCALE` seeds
/// derived from the test's name.
pub fn seeds(test: &str, count: usize) -> Vec<u64> {
    if let Some(s) = env_seed() {
        return vec![s];
    }
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in test.bytes() {
        h = (h ^ b as u64).wrapping_mul(0x100_0000_01b3);
    }
    (0..(count * scale()) as u64)
        .map(|i| h.wrapping_add(i.wrapping_mul(0x9E37_79B9_7F4A_7C15)))
        .collect()
}

/// Where a randomized test is: printed in every assertion message.
#[derive(Clone, Debug)]
pub struct Ctx {
    /// The test function's name (a `cargo test` filter).
    pub test: String,
    /// The seed of this run.
    pub seed: u64,
    /// Operations done so far.
    pub step: usize,
    /// The operation or check under way.
    pub what: String,
}

impl Ctx {
    /// The context of a fresh run.
    pub fn new(test: &str, seed: u64) -> Self {
        Ctx {
            test: test.to_string(),
            seed,
            step: 0,
            what: String::from("start"),
        }
    }

    /// Moves to another step.
    pub fn at(&mut self, step: usize, what: impl Into<String>) {
        self.step = step;
        self.what = what.into();
    }
}

impl fmt::Display for Ctx {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "[{} seed {} step {} ({}); rerun: OXVDB_SEED={} cargo test {}]",
            self.test, self.seed, self.step, self.what, self.seed, self.test
        )
    }
}

/// Prints the seed if the thread unwinds (covers panics inside the engine, whose messages
/// cannot carry the seed).
pub struct SeedGuard {
    test: String,
    seed: u64,
}

impl SeedGuard {
    /// Guards one seed's run.
    pub fn new(test: &str, seed: u64) -> Self {
        SeedGuard {
            test: test.to_string(),
            seed,
        }
    }
}

impl Drop for SeedGuard {
    fn drop(&mut self) {
        if std::thread::panicking() {
            eprintln!(
                "{} failed with seed {}; rerun: OXVDB_SEED={} cargo test {}",
                self.test, self.seed, self.seed, self.test
            );
        }
    }
}

/// A multiplicative hasher: the tests hash many coordinates, and SipHash dominates debug
/// builds otherwise.
#[derive(Default, Clone, Copy)]
pub struct FastHasher(u64);

impl Hasher for FastHasher {
    fn finish(&self) -> u64 {
        self.0 ^ (self.0 >> 29)
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_u32(&mut self, v: u32) {
        self.write_u64(v as u64);
    }
    fn write_i32(&mut self, v: i32) {
        self.write_u64(v as u32 as u64);
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(26) ^ v).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
    fn write_usize(&mut self, v: usize) {
        self.write_u64(v as u64);
    }
}

/// A `HashMap` with [`FastHasher`].
pub type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FastHasher>>;
/// A `HashSet` with [`FastHasher`].
pub type FastSet<K> = HashSet<K, BuildHasherDefault<FastHasher>>;

// ---------------------------------------------------------------------------------------
// Value types and tree shapes
// ---------------------------------------------------------------------------------------

/// A value type under test: values come from a small palette symmetric under negation, so
/// that equal values (prune), old backgrounds and their negatives (set_background) recur.
pub trait TestValue: Value {
    /// The palette entry `i` (`-3 <= i <= 3` is the usual range).
    fn from_index(i: i64) -> Self;
    /// A random palette value (integer types sometimes give their extremes).
    fn random(rng: &mut Rng) -> Self {
        Self::from_index(rng.range(-3, 3))
    }
    /// OpenVDB's `math::negative`, written independently of the engine.
    fn neg(self) -> Self;
    /// A prune tolerance that merges neighbouring palette values.
    fn tolerance() -> Self;
    /// True if `a` and `b` differ by at most `steps` tolerances (exact for bool).
    fn within(a: Self, b: Self, steps: u32) -> bool;
}

impl TestValue for f32 {
    fn from_index(i: i64) -> Self {
        i as f32 * 0.5
    }
    fn neg(self) -> Self {
        -self
    }
    fn tolerance() -> Self {
        0.5
    }
    fn within(a: Self, b: Self, steps: u32) -> bool {
        (a - b).abs() <= steps as f32 * 0.5
    }
}

impl TestValue for f64 {
    fn from_index(i: i64) -> Self {
        i as f64 * 0.25
    }
    fn neg(self) -> Self {
        -self
    }
    fn tolerance() -> Self {
        0.25
    }
    fn within(a: Self, b: Self, steps: u32) -> bool {
        (a - b).abs() <= steps as f64 * 0.25
    }
}

impl TestValue for i32 {
    fn from_index(i: i64) -> Self {
        i as i32
    }
    fn random(rng: &mut Rng) -> Self {
        match rng.below(16) {
            0 => i32::MIN,
            1 => i32::MAX,
            _ => rng.range(-3, 3) as i32,
        }
    }
    fn neg(self) -> Self {
        self.wrapping_neg()
    }
    fn tolerance() -> Self {
        1
    }
    fn within(a: Self, b: Self, steps: u32) -> bool {
        (a as i128 - b as i128).abs() <= steps as i128
    }
}

impl TestValue for i64 {
    fn from_index(i: i64) -> Self {
        i * 3
    }
    fn random(rng: &mut Rng) -> Self {
        match rng.below(16) {
            0 => i64::MIN,
            1 => i64::MAX,
            _ => rng.range(-3, 3) * 3,
        }
    }
    fn neg(self) -> Self {
        self.wrapping_neg()
    }
    fn tolerance() -> Self {
        3
    }
    fn within(a: Self, b: Self, steps: u32) -> bool {
        (a as i128 - b as i128).abs() <= 3 * steps as i128
    }
}

impl TestValue for bool {
    fn from_index(i: i64) -> Self {
        i.rem_euclid(2) == 1
    }
    fn neg(self) -> Self {
        !self
    }
    fn tolerance() -> Self {
        true
    }
    fn within(a: Self, b: Self, _steps: u32) -> bool {
        a == b
    }
}

impl TestValue for Vec3 {
    fn from_index(i: i64) -> Self {
        i as f32 * Vec3::new(1.0, -0.5, 0.25)
    }
    fn neg(self) -> Self {
        -self
    }
    fn tolerance() -> Self {
        Vec3::ONE
    }
    fn within(a: Self, b: Self, steps: u32) -> bool {
        (a - b).abs().max_element() <= steps as f32
    }
}

impl TestValue for ValueMask {
    fn from_index(_i: i64) -> Self {
        ValueMask
    }
    fn neg(self) -> Self {
        self
    }
    fn tolerance() -> Self {
        ValueMask
    }
    fn within(_a: Self, _b: Self, _steps: u32) -> bool {
        true
    }
}

/// A tree shape under test: the root's child type and the tile size at each level.
pub trait Kind: 'static {
    /// The root's children.
    type C<T: TestValue>: Node<Value = T>;
    /// Name in messages.
    const NAME: &'static str;
    /// Log2 of the side of the cube one value covers at each level: `[0 (voxel), leaf,
    /// ..., root child]`; its length is the tree depth.
    const TILE_LOG2: &'static [u32];
    /// True if root children are big enough (2^18 slots) that tests keep them few.
    const BIG_NODES: bool = false;
}

/// OpenVDB's default [5,4,3] tree.
pub struct K543;
impl Kind for K543 {
    type C<T: TestValue> = Upper<T>;
    const NAME: &'static str = "Tree543";
    const TILE_LOG2: &'static [u32] = &[0, 3, 7, 12];
}

/// The [6,5,4,3] tree.
pub struct K6543;
impl Kind for K6543 {
    type C<T: TestValue> = InternalNode<Upper<T>, 6, 4096>;
    const NAME: &'static str = "Tree6543";
    const TILE_LOG2: &'static [u32] = &[0, 3, 7, 12, 18];
    const BIG_NODES: bool = true;
}

/// A 4^3 leaf.
pub type TinyLeaf<T> = LeafNode<T, 2, 64, 1>;
/// 4^3 slots of 4^3 leaves.
pub type TinyLower<T> = InternalNode<TinyLeaf<T>, 2, 1>;
/// 4^3 slots of tiny lower nodes: root children span 64^3 voxels.
pub type TinyUpper<T> = InternalNode<TinyLower<T>, 2, 1>;

/// A [2,2,2] tree: the same code paths as [5,4,3] with nodes of 64 slots, so that many
/// nodes, node boundaries and root keys are cheap to reach.
pub struct KTiny;
impl Kind for KTiny {
    type C<T: TestValue> = TinyUpper<T>;
    const NAME: &'static str = "Tree222";
    const TILE_LOG2: &'static [u32] = &[0, 2, 4, 6];
}

/// The tree of shape `K` holding `T`.
pub type TreeOf<K, T> = Tree<<K as Kind>::C<T>>;
/// Its leaf type.
pub type LeafOf<K, T> = <<K as Kind>::C<T> as Node>::Leaf;

/// Checks `K::TILE_LOG2` against the engine's constants.
pub fn check_shape<K: Kind, T: TestValue>() {
    let l2 = K::TILE_LOG2;
    let depth = l2.len();
    assert_eq!(depth as u32, TreeOf::<K, T>::DEPTH, "{}", K::NAME);
    assert_eq!(l2[depth - 1], <K::C<T> as Node>::TOTAL_LOG2, "{}", K::NAME);
    assert_eq!(
        l2[depth - 2],
        <K::C<T> as Node>::TOTAL_LOG2 - <K::C<T> as Node>::LOG2,
        "{}",
        K::NAME
    );
    assert_eq!(l2[1], <LeafOf<K, T> as Node>::TOTAL_LOG2, "{}", K::NAME);
    assert_eq!(<K::C<T> as Node>::LEVEL as usize, depth - 2, "{}", K::NAME);
}

/// The aligned cube a value at `level` covers around `c`.
pub fn tile_box(log2: u32, c: Coord) -> CoordBBox {
    CoordBBox::from_origin_dim(c.aligned(log2), 1u32 << log2)
}

fn axis(c: Coord, a: usize) -> i32 {
    [c.x, c.y, c.z][a]
}

fn sat(v: i32, d: i64) -> i32 {
    (v as i64 + d).clamp(i32::MIN as i64, i32::MAX as i64) as i32
}

/// `c + (dx, dy, dz)`, saturating at the i32 limits.
pub fn near(c: Coord, dx: i64, dy: i64, dz: i64) -> Coord {
    Coord::new(sat(c.x, dx), sat(c.y, dy), sat(c.z, dz))
}

/// The box of side lengths `ext` (>= 1) from `min`, clipped at `i32::MAX`.
pub fn box_from(min: Coord, ext: [i64; 3]) -> CoordBBox {
    CoordBBox::new(min, near(min, ext[0] - 1, ext[1] - 1, ext[2] - 1))
}

// ---------------------------------------------------------------------------------------
// Coordinates
// ---------------------------------------------------------------------------------------

/// Random coordinates: small neighbourhoods around 0 (negatives included), values within
/// 10 of `i32::MIN` and `i32::MAX`, neighbourhoods of two random full-range points on a
/// 4096 boundary (so leaf, internal and Tree543 root boundaries are crossed), and rarely
/// uniform full-range values. The axes mostly share one kind, which keeps the number of
/// root keys (and big nodes) moderate.
#[derive(Clone, Debug)]
pub struct CoordGen {
    anchors: [i32; 2],
    /// One coordinate in `wild` is uniform over the whole index space.
    pub wild: u64,
    /// One coordinate in `mixed` picks a kind per axis.
    pub mixed: u64,
}

impl CoordGen {
    /// A generator with random anchors.
    pub fn new(rng: &mut Rng) -> Self {
        let mut anchor = || (rng.range(-(1 << 18), (1 << 18) - 1) * 4096) as i32;
        CoordGen {
            anchors: [anchor(), anchor()],
            wild: 48,
            mixed: 6,
        }
    }

    fn kind(rng: &mut Rng) -> usize {
        rng.weighted(&[8, 3, 3, 2, 2])
    }

    fn component(&self, rng: &mut Rng, kind: usize) -> i32 {
        match kind {
            0 => rng.range(-20, 20) as i32,
            1 => i32::MIN + rng.below(11) as i32,
            2 => i32::MAX - rng.below(11) as i32,
            k => self.anchors[k - 3] + rng.range(-20, 20) as i32,
        }
    }

    /// A random coordinate.
    pub fn coord(&self, rng: &mut Rng) -> Coord {
        if rng.chance(1, self.wild) {
            return Coord::new(
                rng.next_u64() as i32,
                rng.next_u64() as i32,
                rng.next_u64() as i32,
            );
        }
        let k = Self::kind(rng);
        let mixed = rng.chance(1, self.mixed);
        let mut c = [0i32; 3];
        for v in &mut c {
            let kind = if mixed { Self::kind(rng) } else { k };
            *v = self.component(rng, kind);
        }
        Coord::from(c)
    }
}

// ---------------------------------------------------------------------------------------
// The model
// ---------------------------------------------------------------------------------------

/// A region write (fill or tile): every voxel of `bbox` set to `value`, `active`.
#[derive(Clone, Debug)]
pub struct Region<T> {
    /// The voxels written.
    pub bbox: CoordBBox,
    /// Their value.
    pub value: T,
    /// Their state.
    pub active: bool,
}

/// The reference: what every voxel of the index space holds, as region writes (oldest
/// first) under point writes. A point write is always newer than every region containing
/// it (a region write drops the points inside), so a voxel reads its point if it has one,
/// else the newest region containing it, else the background, inactive.
#[derive(Clone, Debug)]
pub struct Model<T> {
    /// The background value.
    pub background: T,
    /// Region writes, oldest first.
    pub regions: Vec<Region<T>>,
    /// Point writes.
    pub points: FastMap<Coord, (T, bool)>,
}

/// Boundaries along `a` of the given regions inside `[lo, hi)`, with `lo` and `hi`.
fn cuts<T>(regs: &[&Region<T>], lo: i64, hi: i64, a: usize) -> Vec<i64> {
    let mut v = vec![lo, hi];
    for r in regs {
        for b in [axis(r.bbox.min, a) as i64, axis(r.bbox.max, a) as i64 + 1] {
            if b > lo && b < hi {
                v.push(b);
            }
        }
    }
    v.sort_unstable();
    v.dedup();
    v
}

/// The cells of a compressed grid: boxes between consecutive cuts.
fn cells(cx: &[i64], cy: &[i64], cz: &[i64]) -> impl Iterator<Item = ([usize; 3], CoordBBox)> {
    let b = |v: &[i64], i: usize| (v[i] as i32, (v[i + 1] - 1) as i32);
    (0..cx.len() - 1).flat_map(move |i| {
        (0..cy.len() - 1).flat_map(move |j| {
            (0..cz.len() - 1).map(move |k| {
                let (x0, x1) = b(cx, i);
                let (y0, y1) = b(cy, j);
                let (z0, z1) = b(cz, k);
                (
                    [i, j, k],
                    CoordBBox::new(Coord::new(x0, y0, z0), Coord::new(x1, y1, z1)),
                )
            })
        })
    })
}

fn cell_of(cuts: &[i64], v: i32) -> usize {
    cuts.partition_point(|&b| b <= v as i64) - 1
}

fn newest<'a, T>(regs: &[&'a Region<T>], c: Coord) -> Option<&'a Region<T>> {
    regs.iter().rev().find(|r| r.bbox.contains(c)).copied()
}

/// The extent of `cell` without the voxels in `holes` (distinct voxels of `cell`), or
/// `None` if the holes cover it.
fn extent_without(cell: CoordBBox, holes: &[Coord]) -> Option<CoordBBox> {
    let dims = cell.dim();
    let mut lo = [0i32; 3];
    let mut hi = [0i32; 3];
    for a in 0..3 {
        let area = (dims[(a + 1) % 3] * dims[(a + 2) % 3]) as u128;
        let mut per_slab: FastMap<i32, u128> = FastMap::default();
        for h in holes {
            *per_slab.entry(axis(*h, a)).or_default() += 1;
        }
        let full = |v: i32| per_slab.get(&v).copied().unwrap_or(0) >= area;
        let (mn, mx) = (axis(cell.min, a), axis(cell.max, a));
        let mut v = mn;
        while full(v) {
            if v == mx {
                return None;
            }
            v += 1;
        }
        lo[a] = v;
        let mut v = mx;
        while full(v) {
            v -= 1;
        }
        hi[a] = v;
    }
    Some(CoordBBox::new(Coord::from(lo), Coord::from(hi)))
}

/// What the model wrote inside one root-level region.
#[derive(Default)]
struct KeyWrites {
    /// Indices (oldest first) of the regions meeting it.
    regions: Vec<usize>,
    /// The points inside it.
    points: Vec<Coord>,
}

/// The model's regions and points by the root-level regions (root keys) they meet, with a
/// memo of the last key asked for (values are checked in tree order, key by key): what
/// [`Model::check_uniform`] looks up.
pub struct PointIndex {
    keys: FastMap<Coord, usize>,
    /// `writes[0]` is empty (keys without writes).
    writes: Vec<KeyWrites>,
    top: u32,
    last: (Coord, usize),
}

impl PointIndex {
    /// Indexes `model` for a tree with tile sizes `log2s`.
    pub fn new<T>(model: &Model<T>, log2s: &[u32]) -> Self {
        let top = log2s[log2s.len() - 1];
        let mut keys: FastMap<Coord, usize> = FastMap::default();
        let mut writes = vec![KeyWrites::default()];
        let mut slot = |key: Coord| {
            let next = writes.len();
            let i = *keys.entry(key).or_insert(next);
            if i == next {
                writes.push(KeyWrites::default());
            }
            i
        };
        let mut points = Vec::new();
        for &c in model.points.keys() {
            points.push((slot(c.aligned(top)), c));
        }
        let mut regions = Vec::new();
        for (i, r) in model.regions.iter().enumerate() {
            let (lo, hi) = (r.bbox.min.aligned(top), r.bbox.max.aligned(top));
            let steps = |a: i32, b: i32| (a as i64..=b as i64).step_by(1 << top);
            assert!(
                r.bbox.volume() <= 64 << (3 * top),
                "a test region spans too many root keys: {:?}",
                r.bbox
            );
            for x in steps(lo.x, hi.x) {
                for y in steps(lo.y, hi.y) {
                    for z in steps(lo.z, hi.z) {
                        regions.push((slot(Coord::new(x as i32, y as i32, z as i32)), i));
                    }
                }
            }
        }
        for (k, c) in points {
            writes[k].points.push(c);
        }
        for (k, i) in regions {
            writes[k].regions.push(i);
        }
        PointIndex {
            keys,
            writes,
            top,
            // Not an aligned key: the first lookup misses the memo.
            last: (Coord::splat(1), 0),
        }
    }

    /// What was written in the root-level region of `c`.
    fn near(&mut self, c: Coord) -> &KeyWrites {
        let key = c.aligned(self.top);
        if self.last.0 != key {
            self.last = (key, self.keys.get(&key).copied().unwrap_or(0));
        }
        &self.writes[self.last.1]
    }
}

impl<T: TestValue> Model<T> {
    /// Every voxel `background`, inactive.
    pub fn new(background: T) -> Self {
        Model {
            background,
            regions: Vec::new(),
            points: FastMap::default(),
        }
    }

    /// The value and state of `c`, ignoring point writes.
    pub fn region_state(&self, c: Coord) -> (T, bool) {
        match self.regions.iter().rev().find(|r| r.bbox.contains(c)) {
            Some(r) => (r.value, r.active),
            None => (self.background, false),
        }
    }

    /// The value and state of `c`.
    pub fn get(&self, c: Coord) -> (T, bool) {
        match self.points.get(&c) {
            Some(&p) => p,
            None => self.region_state(c),
        }
    }

    /// Sets one voxel.
    pub fn write(&mut self, c: Coord, value: T, active: bool) {
        self.points.insert(c, (value, active));
    }

    /// Sets every voxel of `bbox`.
    pub fn write_region(&mut self, bbox: CoordBBox, value: T, active: bool) {
        self.points.retain(|c, _| !bbox.contains(*c));
        self.regions.retain(|r| !bbox.contains_box(&r.bbox));
        self.regions.push(Region {
            bbox,
            value,
            active,
        });
    }

    /// OpenVDB's `setBackground`: inactive values equal to the old background become the
    /// new one, inactive values equal to its negative become the new one's negative.
    pub fn set_background(&mut self, new: T) {
        let old = self.background;
        let map = |v: T| {
            if v == old {
                new
            } else if v == old.neg() {
                new.neg()
            } else {
                v
            }
        };
        for r in self.regions.iter_mut().filter(|r| !r.active) {
            r.value = map(r.value);
        }
        for p in self.points.values_mut().filter(|p| !p.1) {
            p.0 = map(p.0);
        }
        self.background = new;
    }

    /// Forgets every write.
    pub fn clear(&mut self) {
        self.regions.clear();
        self.points.clear();
    }

    fn compressed(&self) -> (Vec<&Region<T>>, [Vec<i64>; 3]) {
        let regs: Vec<&Region<T>> = self.regions.iter().collect();
        let (lo, hi) = (i32::MIN as i64, i32::MAX as i64 + 1);
        let c = [0, 1, 2].map(|a| cuts(&regs, lo, hi, a));
        (regs, c)
    }

    /// Number of active voxels (exact, by coordinate compression of the regions).
    pub fn active_count(&self) -> u128 {
        let (regs, [cx, cy, cz]) = self.compressed();
        let mut total: i128 = 0;
        if !regs.is_empty() {
            for (_, cell) in cells(&cx, &cy, &cz) {
                if newest(&regs, cell.min).is_some_and(|r| r.active) {
                    total += cell.volume() as i128;
                }
            }
        }
        for (&c, &(_, on)) in &self.points {
            total += on as i128 - self.region_state(c).1 as i128;
        }
        total as u128
    }

    /// The smallest box holding every active voxel (exact).
    pub fn active_bbox(&self) -> Option<CoordBBox> {
        let mut bbox = CoordBBox::EMPTY;
        let (regs, [cx, cy, cz]) = self.compressed();
        let mut holes: FastMap<[usize; 3], Vec<Coord>> = FastMap::default();
        for (&c, &(_, on)) in &self.points {
            if on {
                bbox.expand(c);
            } else if !regs.is_empty() && self.region_state(c).1 {
                let key = [cell_of(&cx, c.x), cell_of(&cy, c.y), cell_of(&cz, c.z)];
                holes.entry(key).or_default().push(c);
            }
        }
        if !regs.is_empty() {
            for (key, cell) in cells(&cx, &cy, &cz) {
                if !newest(&regs, cell.min).is_some_and(|r| r.active) {
                    continue;
                }
                match holes.get(&key) {
                    None => bbox.expand_box(&cell),
                    Some(h) => {
                        if let Some(part) = extent_without(cell, h) {
                            bbox.expand_box(&part);
                        }
                    }
                }
            }
        }
        (!bbox.is_empty()).then_some(bbox)
    }

    /// Checks that every voxel of `bbox` (the aligned cube of a value at `level`, so inside
    /// one root-level region) holds `want` (only its state if `state_only`).
    pub fn check_uniform(
        &self,
        level: u32,
        bbox: CoordBBox,
        want: (T, bool),
        state_only: bool,
        idx: &mut PointIndex,
    ) -> Result<(), String> {
        let same = |got: (T, bool)| got.1 == want.1 && (state_only || got.0 == want.0);
        let near = idx.near(bbox.min);
        let mut pts: Vec<Coord> = Vec::new();
        if level == 0 {
            if self.points.contains_key(&bbox.min) {
                pts.push(bbox.min);
            }
        } else {
            pts.extend(near.points.iter().filter(|p| bbox.contains(**p)));
        }
        for p in &pts {
            let got = self.points[p];
            if !same(got) {
                return Err(format!("the model has {got:?} at point {p:?}"));
            }
        }
        let mut regs: Vec<&Region<T>> = Vec::new();
        for &i in &near.regions {
            let r = &self.regions[i];
            if r.bbox.intersects(&bbox) {
                regs.push(r);
            }
        }
        let cover = |cell: CoordBBox, got: (T, bool)| {
            let inside = pts.iter().filter(|p| cell.contains(**p)).count() as u128;
            if inside == cell.volume() {
                Ok(())
            } else {
                Err(format!("the model has {got:?} in {cell:?}"))
            }
        };
        // Fast paths: nothing written here, or the newest region covers the whole box.
        let uniform = match regs.last() {
            None => Some((self.background, false)),
            Some(r) if r.bbox.contains_box(&bbox) => Some((r.value, r.active)),
            Some(_) => None,
        };
        if let Some(got) = uniform {
            return if same(got) { Ok(()) } else { cover(bbox, got) };
        }
        let lo = [bbox.min.x as i64, bbox.min.y as i64, bbox.min.z as i64];
        let hi = [
            bbox.max.x as i64 + 1,
            bbox.max.y as i64 + 1,
            bbox.max.z as i64 + 1,
        ];
        let (cx, cy, cz) = (
            cuts(&regs, lo[0], hi[0], 0),
            cuts(&regs, lo[1], hi[1], 1),
            cuts(&regs, lo[2], hi[2], 2),
        );
        for (_, cell) in cells(&cx, &cy, &cz) {
            let got = match newest(&regs, cell.min) {
                Some(r) => (r.value, r.active),
                None => (self.background, false),
            };
            if !same(got) {
                cover(cell, got)?;
            }
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------
// Checks of a tree against the model
// ---------------------------------------------------------------------------------------

/// Checks an iterated value's extent: its level is a tile level, its cube has that level's
/// side, and it is aligned.
pub fn check_item_shape<T: fmt::Debug>(it: &ValueItem<T>, log2s: &[u32], ctx: &Ctx) {
    let level = it.level as usize;
    assert!(level < log2s.len(), "{ctx}: item {it:?} has a bad level");
    assert_eq!(it.dim, 1u32 << log2s[level], "{ctx}: item {it:?} dim");
    assert_eq!(
        it.coord,
        it.coord.aligned(log2s[level]),
        "{ctx}: item {it:?} is not aligned"
    );
    assert_eq!(
        it.voxel_count(),
        (it.dim as u64).pow(3),
        "{ctx}: item {it:?}"
    );
    assert_eq!(
        it.bbox(),
        tile_box(log2s[level], it.coord),
        "{ctx}: item {it:?}"
    );
}

/// Per-coordinate agreement: the tree's queries and a read accessor's (in the given order
/// and then sorted, for coherent access) match the model at every probe.
pub fn check_probes<K: Kind, T: TestValue>(
    tree: &TreeOf<K, T>,
    model: &Model<T>,
    probes: &[Coord],
    ctx: &Ctx,
) {
    let leaf_log2 = K::TILE_LOG2[1];
    let mut acc = tree.read_accessor();
    for &c in probes {
        let want = model.get(c);
        let got = tree.probe_value(c);
        assert!(
            got == want,
            "{ctx}: probe_value({c:?}) = {got:?}, model {want:?}"
        );
        assert!(tree.get_value(c) == want.0, "{ctx}: get_value({c:?})");
        assert_eq!(tree.is_value_on(c), want.1, "{ctx}: is_value_on({c:?})");
        let got = acc.probe_value(c);
        assert!(
            got == want,
            "{ctx}: read accessor probe_value({c:?}) = {got:?}, model {want:?}"
        );
        assert!(
            acc.get_value(c) == want.0,
            "{ctx}: accessor get_value({c:?})"
        );
        assert_eq!(
            acc.is_value_on(c),
            want.1,
            "{ctx}: accessor is_value_on({c:?})"
        );
        let leaf = tree.probe_leaf(c);
        assert_eq!(
            acc.probe_leaf(c).map(|l| l.origin()),
            leaf.map(|l| l.origin()),
            "{ctx}: accessor probe_leaf({c:?})"
        );
        if let Some(leaf) = leaf {
            assert_eq!(
                leaf.origin(),
                c.aligned(leaf_log2),
                "{ctx}: probe_leaf({c:?})"
            );
            let off = LeafOf::<K, T>::coord_to_offset(c);
            assert_eq!(leaf.offset_to_coord(off), c, "{ctx}: leaf offsets at {c:?}");
            assert!(
                leaf.value_at(off) == want.0 && leaf.is_on_at(off) == want.1,
                "{ctx}: leaf value at {c:?}"
            );
        }
    }
    let mut sorted = probes.to_vec();
    sorted.sort_unstable();
    let mut acc = tree.read_accessor();
    for c in sorted {
        let want = model.get(c);
        let got = acc.probe_value(c);
        assert!(
            got == want,
            "{ctx}: sorted read accessor probe_value({c:?}) = {got:?}, model {want:?}"
        );
    }
}

/// Structure: node counts, node extents and parents, root entries, leaf order, leaf
/// lookup, parallel leaves and memory use agree with each other. Returns the set of
/// `(level, origin)` of every node below the root.
pub fn check_structure<K: Kind, T: TestValue>(
    tree: &TreeOf<K, T>,
    ctx: &Ctx,
) -> FastSet<(u32, Coord)> {
    let l2 = K::TILE_LOG2;
    let depth = l2.len();
    let nodes: Vec<NodeInfo> = tree.nodes().collect();
    let counts = tree.node_counts();
    assert_eq!(counts.len(), depth - 1, "{ctx}: node_counts length");
    let mut set = FastSet::default();
    for n in &nodes {
        let level = n.level as usize;
        assert!(level < depth - 1, "{ctx}: node {n:?} has a bad level");
        assert_eq!(n.dim, 1u32 << l2[level + 1], "{ctx}: node {n:?} dim");
        assert_eq!(
            n.origin,
            n.origin.aligned(l2[level + 1]),
            "{ctx}: node {n:?}"
        );
        assert!(set.insert((n.level, n.origin)), "{ctx}: node {n:?} twice");
    }
    for n in &nodes {
        let level = n.level as usize;
        if level + 2 < depth {
            let parent = (n.level + 1, n.origin.aligned(l2[level + 2]));
            assert!(set.contains(&parent), "{ctx}: node {n:?} has no parent");
        }
    }
    for (level, &count) in counts.iter().enumerate() {
        let n = nodes.iter().filter(|n| n.level as usize == level).count() as u64;
        assert_eq!(count, n, "{ctx}: node_counts()[{level}] vs nodes()");
        assert_eq!(
            tree.nodes_at(level as u32).count() as u64,
            count,
            "{ctx}: nodes_at({level})"
        );
    }
    assert_eq!(tree.leaf_count(), counts[0], "{ctx}: leaf_count");
    let leaf_origins: Vec<Coord> = tree.leaves().map(|l| l.origin()).collect();
    let node_leaves: Vec<Coord> = nodes
        .iter()
        .filter(|n| n.level == 0)
        .map(|n| n.origin)
        .collect();
    assert_eq!(leaf_origins, node_leaves, "{ctx}: leaves() vs nodes_at(0)");
    let mut acc = tree.read_accessor();
    let mut leaf_active = 0u64;
    for leaf in tree.leaves() {
        let o = leaf.origin();
        assert_eq!(
            tree.probe_leaf(o).map(|l| l.origin()),
            Some(o),
            "{ctx}: leaf {o:?}"
        );
        assert_eq!(
            acc.probe_leaf(o).map(|l| l.origin()),
            Some(o),
            "{ctx}: leaf {o:?}"
        );
        leaf_active += leaf.active_voxel_count();
    }
    assert_eq!(
        tree.par_leaves().count() as u64,
        counts[0],
        "{ctx}: par_leaves"
    );
    let par_active: u64 = tree.par_leaves().map(|l| l.active_voxel_count()).sum();
    assert_eq!(par_active, leaf_active, "{ctx}: par_leaves active voxels");
    let mut children = 0u64;
    for (key, slot) in tree.root().entries() {
        assert_eq!(key, key.aligned(l2[depth - 1]), "{ctx}: root key {key:?}");
        if let RootSlot::Child(child) = slot {
            children += 1;
            assert_eq!(child.origin(), key, "{ctx}: root child at {key:?}");
            assert!(
                set.contains(&((depth - 2) as u32, key)),
                "{ctx}: root child {key:?} not in nodes()"
            );
        }
    }
    assert_eq!(children, counts[depth - 2], "{ctx}: root children");
    let leaf_size = std::mem::size_of::<LeafOf<K, T>>();
    assert!(
        tree.mem_usage() >= counts[0] as usize * leaf_size,
        "{ctx}: mem_usage {} below {} leaves",
        tree.mem_usage(),
        counts[0]
    );
    set
}

/// The full comparison of a tree with the model: every probe, the active voxel count and
/// bbox, value-on iteration (exactly the model's active set, as disjoint aligned voxels and
/// tiles inside existing nodes), structure, and (if `full`) value-off and value-all
/// iteration and structural equality with a clone.
pub fn check_tree<K: Kind, T: TestValue>(
    tree: &TreeOf<K, T>,
    model: &Model<T>,
    probes: &[Coord],
    ctx: &Ctx,
    full: bool,
) {
    let l2 = K::TILE_LOG2;
    let depth = l2.len();
    assert!(tree.background() == model.background, "{ctx}: background");
    check_probes::<K, T>(tree, model, probes, ctx);

    let want_count = model.active_count();
    assert_eq!(
        tree.active_voxel_count() as u128,
        want_count,
        "{ctx}: active_voxel_count"
    );
    assert_eq!(
        tree.active_bbox(),
        model.active_bbox(),
        "{ctx}: active_bbox"
    );

    let nodes = check_structure::<K, T>(tree, ctx);
    let root_tiles: FastMap<Coord, (T, bool)> = tree
        .root()
        .entries()
        .into_iter()
        .filter_map(|(k, s)| match s {
            RootSlot::Tile { value, active } => Some((k, (*value, *active))),
            RootSlot::Child(_) => None,
        })
        .collect();
    let mut last_parent = None;
    let mut in_structure = |it: &ValueItem<T>| {
        let level = it.level as usize;
        if level + 1 < depth {
            let parent = (it.level, it.coord.aligned(l2[level + 1]));
            if last_parent != Some(parent) {
                assert!(
                    nodes.contains(&parent),
                    "{ctx}: item {it:?} lies in no node"
                );
                last_parent = Some(parent);
            }
        } else {
            assert!(
                root_tiles.get(&it.coord) == Some(&(it.value, it.active)),
                "{ctx}: item {it:?} is not a root tile"
            );
        }
    };

    let mut idx = PointIndex::new(model, l2);
    let mut sum = 0u128;
    let mut tiles = FastSet::default();
    let mut voxels = FastSet::default();
    let mut items = Vec::new();
    let mut leaf_voxels = 0u64;
    for it in tree.iter_value_on() {
        check_item_shape(&it, l2, ctx);
        assert!(it.active, "{ctx}: value-on item {it:?} is inactive");
        in_structure(&it);
        if let Err(e) = model.check_uniform(it.level, it.bbox(), (it.value, true), false, &mut idx)
        {
            panic!("{ctx}: value-on item {it:?}: {e}");
        }
        sum += it.voxel_count() as u128;
        if it.level == 0 {
            leaf_voxels += 1;
            assert!(voxels.insert(it.coord), "{ctx}: voxel {it:?} twice");
        } else {
            assert!(
                tiles.insert((it.level, it.coord)),
                "{ctx}: tile {it:?} twice"
            );
        }
        items.push((it.level, it.coord));
    }
    assert_eq!(
        sum, want_count,
        "{ctx}: value-on iteration covers the active count"
    );
    for &(level, coord) in &items {
        for (l, &lg) in l2.iter().enumerate().skip(level as usize + 1) {
            assert!(
                !tiles.contains(&(l as u32, coord.aligned(lg))),
                "{ctx}: value at level {level} {coord:?} lies inside a level-{l} tile"
            );
        }
    }
    let leaf_active: u64 = tree.leaves().map(|l| l.active_voxel_count()).sum();
    assert_eq!(
        leaf_active, leaf_voxels,
        "{ctx}: leaf voxels in value-on iteration"
    );
    for (&key, &(value, active)) in &root_tiles {
        let bbox = tile_box(l2[depth - 1], key);
        if let Err(e) =
            model.check_uniform((depth - 1) as u32, bbox, (value, active), false, &mut idx)
        {
            panic!("{ctx}: root tile {key:?} {value:?} {active}: {e}");
        }
    }

    if !full {
        return;
    }
    let mut n_off = 0u64;
    for it in tree.iter_value_off() {
        check_item_shape(&it, l2, ctx);
        assert!(!it.active, "{ctx}: value-off item {it:?} is active");
        in_structure(&it);
        if let Err(e) = model.check_uniform(it.level, it.bbox(), (it.value, false), false, &mut idx)
        {
            panic!("{ctx}: value-off item {it:?}: {e}");
        }
        n_off += 1;
    }
    let counts = tree.node_counts();
    let mut want_all = counts[0] << (3 * l2[1]);
    for level in 1..depth - 1 {
        let slots = 1u64 << (3 * (l2[level + 1] - l2[level]));
        want_all += counts[level] * slots - counts[level - 1];
    }
    want_all += root_tiles.len() as u64;
    assert_eq!(
        items.len() as u64 + n_off,
        want_all,
        "{ctx}: value-on + value-off count vs node counts"
    );
    // Value-all iteration: its count, and leaves in `leaves()` order (a second pass over
    // every slot: skipped for big nodes).
    if !K::BIG_NODES {
        let mut leaf_order = Vec::new();
        let mut n_all = 0u64;
        for it in tree.iter_value_all() {
            if it.level == 0 {
                let o = it.coord.aligned(l2[1]);
                if leaf_order.last() != Some(&o) {
                    leaf_order.push(o);
                }
            }
            n_all += 1;
        }
        assert_eq!(n_all, want_all, "{ctx}: value-all count");
        let leaf_origins: Vec<Coord> = tree.leaves().map(|l| l.origin()).collect();
        assert_eq!(leaf_order, leaf_origins, "{ctx}: leaves in value-all order");
    }
    assert!(
        tree.clone() == *tree,
        "{ctx}: a clone is structurally equal"
    );
}

// ---------------------------------------------------------------------------------------
// Random operation sequences
// ---------------------------------------------------------------------------------------

/// A tree or a write accessor: what voxel operations run on.
pub trait Target<C: Node>: ValueWrite<Value = C::Value> {
    /// Value and state at `c`.
    fn probe(&mut self, c: Coord) -> (C::Value, bool);
    /// The leaf at `c`, created if missing.
    fn touch(&mut self, c: Coord) -> &mut C::Leaf;
    /// Whether a leaf holds `c`.
    fn has_leaf(&mut self, c: Coord) -> bool;
}

impl<C: Node> Target<C> for Tree<C> {
    fn probe(&mut self, c: Coord) -> (C::Value, bool) {
        self.probe_value(c)
    }
    fn touch(&mut self, c: Coord) -> &mut C::Leaf {
        self.touch_leaf(c)
    }
    fn has_leaf(&mut self, c: Coord) -> bool {
        self.probe_leaf(c).is_some()
    }
}

impl<C: Node> Target<C> for WriteAccessor<'_, C> {
    fn probe(&mut self, c: Coord) -> (C::Value, bool) {
        self.probe_value(c)
    }
    fn touch(&mut self, c: Coord) -> &mut C::Leaf {
        self.touch_leaf(c)
    }
    fn has_leaf(&mut self, c: Coord) -> bool {
        self.probe_leaf(c).is_some()
    }
}

/// One random operation.
#[derive(Clone, Debug)]
pub enum Op<T> {
    /// `set_value`.
    Set(Coord, T),
    /// `set_value_only`.
    SetOnly(Coord, T),
    /// `set_value_off`.
    Off(Coord),
    /// `set_value_off_to`.
    OffTo(Coord, T),
    /// `set_active_state`.
    Active(Coord, bool),
    /// `modify_value` (the closure also checks the value it is given).
    Modify(Coord, T),
    /// `modify_value_and_state`.
    ModifyBoth(Coord, T, bool),
    /// `touch_leaf`, then a write through the leaf.
    TouchLeaf(Coord, T, bool),
    /// A write of what the voxel already holds (variant 0..4): must not create a leaf.
    Noop(Coord, u8),
    /// A read through the target.
    Probe(Coord),
    /// `fill`.
    Fill(CoordBBox, T, bool),
    /// `add_tile(level, ..)`.
    AddTile(u32, Coord, T, bool),
    /// `prune(0)`.
    Prune0,
    /// `prune(tolerance)` on a clone.
    PruneTol,
    /// `clear`.
    Clear,
    /// `set_background`.
    Background(T),
    /// `voxelize_active_tiles` (when the active tiles are small).
    Voxelize,
    /// A `fill` that must fail (empty or too large box).
    BadFill(CoordBBox),
    /// An `add_tile` above the root level.
    BadTile(Coord),
}

impl<T> Op<T> {
    /// True for the operations a write accessor can run.
    pub fn is_voxel(&self) -> bool {
        matches!(
            self,
            Op::Set(..)
                | Op::SetOnly(..)
                | Op::Off(..)
                | Op::OffTo(..)
                | Op::Active(..)
                | Op::Modify(..)
                | Op::ModifyBoth(..)
                | Op::TouchLeaf(..)
                | Op::Noop(..)
                | Op::Probe(..)
        )
    }

    fn coord(&self) -> Option<Coord> {
        match *self {
            Op::Set(c, _)
            | Op::SetOnly(c, _)
            | Op::Off(c)
            | Op::OffTo(c, _)
            | Op::Active(c, _)
            | Op::Modify(c, _)
            | Op::ModifyBoth(c, _, _)
            | Op::TouchLeaf(c, _, _)
            | Op::Noop(c, _)
            | Op::Probe(c)
            | Op::AddTile(_, c, _, _) => Some(c),
            _ => None,
        }
    }
}

/// Randomness for operations: the RNG, the coordinate generator and recent coordinates.
pub struct OpGen {
    /// The RNG.
    pub rng: Rng,
    /// Coordinates.
    pub coords: CoordGen,
    /// Recently used coordinates (reused and perturbed to hit the same nodes).
    pub recent: Vec<Coord>,
    /// Region writes above this many become point writes (keeps the model cheap).
    pub max_regions: usize,
    /// Weights of the operations, in `Op` order.
    pub weights: [u32; 19],
}

impl OpGen {
    /// Operations for `seed`.
    pub fn new(seed: u64) -> Self {
        let mut rng = Rng::new(seed);
        let coords = CoordGen::new(&mut rng);
        OpGen {
            rng,
            coords,
            recent: Vec::new(),
            max_regions: 10,
            // A voxel operation starts a run of 1 to 8, so structural operations (the last
            // nine) are about one in five.
            //        Set SetO Off OffT Act Mod MB TL Noop Prb
            weights: [
                18, 6, 7, 5, 6, 4, 4, 3, 3, 5,
                //        Fill Tile P0 PT Clr Bg Vox BadF BadT
                18, 14, 6, 2, 2, 8, 3, 2, 2,
            ],
        }
    }

    /// A coordinate: fresh, near a recent one, or at / inside / next to a region.
    pub fn coord<T>(&mut self, model: &Model<T>) -> Coord {
        let c = match self.rng.below(10) {
            5 | 6 if !self.recent.is_empty() => {
                let c = self.rng.pick(&self.recent);
                let mut d = || self.rng.range(-9, 9);
                near(c, d(), d(), d())
            }
            7 | 8 if !model.regions.is_empty() => {
                let r = &model.regions[self.rng.below(model.regions.len() as u64) as usize];
                let b = r.bbox;
                if self.rng.coin() {
                    let pick = |rng: &mut Rng, lo: i32, hi: i32| {
                        let v = if rng.coin() { lo } else { hi };
                        sat(v, rng.range(-1, 1))
                    };
                    Coord::new(
                        pick(&mut self.rng, b.min.x, b.max.x),
                        pick(&mut self.rng, b.min.y, b.max.y),
                        pick(&mut self.rng, b.min.z, b.max.z),
                    )
                } else {
                    let mut inside = |lo: i32, hi: i32| self.rng.range(lo as i64, hi as i64) as i32;
                    Coord::new(
                        inside(b.min.x, b.max.x),
                        inside(b.min.y, b.max.y),
                        inside(b.min.z, b.max.z),
                    )
                }
            }
            _ => self.coords.coord(&mut self.rng),
        };
        if self.recent.len() < 64 {
            self.recent.push(c);
        } else {
            let i = self.rng.below(64) as usize;
            self.recent[i] = c;
        }
        c
    }

    /// A box for `fill`: small and arbitrary, aligned to one level's tiles across the next
    /// level's boundary, or whole root-level regions.
    pub fn bbox<T>(&mut self, model: &Model<T>, log2s: &[u32]) -> CoordBBox {
        let depth = log2s.len();
        match self.rng.below(4) {
            0 | 1 => {
                let min = self.coord(model);
                let mut e = || self.rng.range(1, 24);
                box_from(min, [e(), e(), e()])
            }
            2 => {
                let level = self.rng.range(2, depth as i64 - 1) as usize;
                let (sub, align) = (log2s[level - 1], log2s[level]);
                let base = self.coord(model).aligned(align);
                let k = [0; 3].map(|_| self.rng.range(1, 6));
                let back = k.map(|k| -(self.rng.range(0, k / 2) << sub));
                let min = near(base, back[0], back[1], back[2]).aligned(sub);
                box_from(min, k.map(|k| k << sub))
            }
            _ => {
                let top = log2s[depth - 1];
                let base = self.coord(model).aligned(top);
                let mut e = || self.rng.range(1, 2) << top;
                box_from(base, [e(), e(), e()])
            }
        }
    }

    /// A random operation (voxel operations only if `voxel_only`).
    pub fn op<T: TestValue>(&mut self, model: &Model<T>, log2s: &[u32], voxel_only: bool) -> Op<T> {
        let depth = log2s.len();
        let n = if voxel_only { 10 } else { self.weights.len() };
        let kind = self.rng.weighted(&self.weights[..n]);
        let kind = if (kind == 10 || kind == 11) && model.regions.len() >= self.max_regions {
            if self.rng.chance(1, 4) { 14 } else { 0 }
        } else {
            kind
        };
        // Values equal to the background or its negative are what set_background
        // rewrites and prune drops, so they come often.
        let mut v = || match self.rng.below(8) {
            0 | 1 => model.background,
            2 => model.background.neg(),
            _ => T::random(&mut self.rng),
        };
        let (a, b) = (v(), v());
        let on = self.rng.coin();
        match kind {
            0 => Op::Set(self.coord(model), a),
            1 => Op::SetOnly(self.coord(model), a),
            2 => Op::Off(self.coord(model)),
            3 => Op::OffTo(self.coord(model), a),
            4 => Op::Active(self.coord(model), on),
            5 => Op::Modify(self.coord(model), a),
            6 => Op::ModifyBoth(self.coord(model), a, on),
            7 => Op::TouchLeaf(self.coord(model), a, on),
            8 => Op::Noop(self.coord(model), self.rng.below(4) as u8),
            9 => Op::Probe(self.coord(model)),
            10 => Op::Fill(self.bbox(model, log2s), a, on),
            11 => {
                let level = self.rng.below(depth as u64) as u32;
                Op::AddTile(level, self.coord(model), a, on)
            }
            12 => Op::Prune0,
            13 => Op::PruneTol,
            14 => Op::Clear,
            15 => Op::Background(b),
            16 => Op::Voxelize,
            17 => {
                if self.rng.coin() {
                    let c = self.coord(model);
                    let lo = Coord::new(c.x.max(i32::MIN + 1), c.y, c.z);
                    Op::BadFill(CoordBBox::new(lo, near(lo, -1, 0, 0)))
                } else {
                    Op::BadFill(CoordBBox::new(Coord::MIN, Coord::MAX))
                }
            }
            _ => Op::BadTile(self.coord(model)),
        }
    }
}

/// Runs a voxel operation on `w` and the model, then reads the voxel back through `w`.
pub fn apply_voxel<C, T, W>(w: &mut W, model: &mut Model<T>, op: &Op<T>, leaf_log2: u32, ctx: &Ctx)
where
    C: Node<Value = T>,
    T: TestValue,
    W: Target<C>,
{
    match *op {
        Op::Set(c, v) => {
            w.set_value(c, v);
            model.write(c, v, true);
        }
        Op::SetOnly(c, v) => {
            w.set_value_only(c, v);
            let on = model.get(c).1;
            model.write(c, v, on);
        }
        Op::Off(c) => {
            w.set_value_off(c);
            let v = model.get(c).0;
            model.write(c, v, false);
        }
        Op::OffTo(c, v) => {
            w.set_value_off_to(c, v);
            model.write(c, v, false);
        }
        Op::Active(c, on) => {
            w.set_active_state(c, on);
            let v = model.get(c).0;
            model.write(c, v, on);
        }
        Op::Modify(c, v) => {
            let want = model.get(c).0;
            let mut seen = None;
            w.modify_value(c, |x| {
                seen = Some(*x);
                *x = v;
            });
            assert!(
                seen == Some(want),
                "{ctx}: modify_value saw {seen:?}, model {want:?}"
            );
            model.write(c, v, true);
        }
        Op::ModifyBoth(c, v, on) => {
            let want = model.get(c);
            let mut seen = None;
            w.modify_value_and_state(c, |x, s| {
                seen = Some((*x, *s));
                (*x, *s) = (v, on);
            });
            assert!(
                seen == Some(want),
                "{ctx}: modify_value_and_state saw {seen:?}, model {want:?}"
            );
            model.write(c, v, on);
        }
        Op::TouchLeaf(c, v, on) => {
            let want = model.get(c);
            let leaf = w.touch(c);
            assert_eq!(
                leaf.origin(),
                c.aligned(leaf_log2),
                "{ctx}: touch_leaf origin"
            );
            let off = C::Leaf::coord_to_offset(c);
            assert_eq!(leaf.offset_to_coord(off), c, "{ctx}: leaf offset");
            assert!(
                (leaf.value_at(off), leaf.is_on_at(off)) == want,
                "{ctx}: touched leaf holds {:?}, model {want:?}",
                (leaf.value_at(off), leaf.is_on_at(off))
            );
            if let Some(s) = leaf.values_slice() {
                assert!(s[off] == want.0, "{ctx}: values_slice");
            }
            leaf.set_value_at(off, v);
            leaf.set_active_at(off, on);
            model.write(c, v, on);
        }
        Op::Noop(c, variant) => {
            let had = w.has_leaf(c);
            let (v, on) = model.get(c);
            match variant {
                0 if on => w.set_value(c, v),
                0 => w.set_value_off_to(c, v),
                1 => w.set_value_only(c, v),
                2 => w.set_active_state(c, on),
                _ => w.modify_value_and_state(c, |_, _| {}),
            }
            assert_eq!(
                w.has_leaf(c),
                had,
                "{ctx}: a write that changes nothing made a leaf"
            );
        }
        Op::Probe(_) => {}
        _ => unreachable!("not a voxel operation: {op:?}"),
    }
    if let Some(c) = op.coord() {
        let got = w.probe(c);
        let want = model.get(c);
        assert!(got == want, "{ctx}: after {op:?}: {got:?}, model {want:?}");
    }
}

/// A tree and its model under a random operation sequence.
pub struct Harness<K: Kind, T: TestValue> {
    /// The tree under test.
    pub tree: TreeOf<K, T>,
    /// The reference.
    pub model: Model<T>,
    /// Operation randomness.
    pub rg: OpGen,
    /// Where the run is.
    pub ctx: Ctx,
    /// Operations done.
    pub steps: usize,
    /// Operations that changed the tree through a write accessor.
    pub via_accessor: usize,
    kind: PhantomData<K>,
}

impl<K: Kind, T: TestValue> Harness<K, T> {
    /// A fresh tree with a random background.
    pub fn new(test: &str, seed: u64) -> Self {
        check_shape::<K, T>();
        let mut rg = OpGen::new(seed);
        if K::BIG_NODES {
            rg.coords.wild = 400;
            rg.coords.mixed = 40;
        }
        let background = T::random(&mut rg.rng);
        Harness {
            tree: Tree::new(background),
            model: Model::new(background),
            rg,
            ctx: Ctx::new(test, seed),
            steps: 0,
            via_accessor: 0,
            kind: PhantomData,
        }
    }

    /// Runs `n` random operations; runs of voxel operations go through the tree or one
    /// write accessor.
    pub fn ops(&mut self, n: usize) {
        let l2 = K::TILE_LOG2;
        let end = self.steps + n;
        while self.steps < end {
            let op = self.rg.op(&self.model, l2, false);
            if !op.is_voxel() {
                self.steps += 1;
                self.ctx.at(self.steps, format!("{op:?}"));
                self.structural(op);
                continue;
            }
            let run = self.rg.rng.range(1, 8) as usize;
            let Harness {
                tree,
                model,
                rg,
                ctx,
                steps,
                via_accessor,
                ..
            } = self;
            if rg.rng.chance(2, 3) {
                let mut acc = tree.write_accessor();
                let mut op = op;
                for i in 0..run {
                    if i > 0 {
                        op = rg.op(model, l2, true);
                    }
                    *steps += 1;
                    *via_accessor += 1;
                    ctx.at(*steps, format!("write accessor: {op:?}"));
                    apply_voxel(&mut acc, model, &op, l2[1], ctx);
                }
            } else {
                let mut op = op;
                for i in 0..run {
                    if i > 0 {
                        op = rg.op(model, l2, true);
                    }
                    *steps += 1;
                    ctx.at(*steps, format!("tree: {op:?}"));
                    apply_voxel(tree, model, &op, l2[1], ctx);
                }
            }
        }
    }

    fn structural(&mut self, op: Op<T>) {
        let l2 = K::TILE_LOG2;
        let depth = l2.len();
        let ctx = &self.ctx;
        let tree = &mut self.tree;
        let model = &mut self.model;
        match op {
            Op::Fill(b, v, on) => {
                if let Err(e) = tree.fill(&b, v, on) {
                    panic!("{ctx}: fill failed: {e}");
                }
                model.write_region(b, v, on);
            }
            Op::AddTile(level, c, v, on) => {
                if let Err(e) = tree.add_tile(level, c, v, on) {
                    panic!("{ctx}: add_tile failed: {e}");
                }
                if level == 0 {
                    model.write(c, v, on);
                } else {
                    model.write_region(tile_box(l2[level as usize], c), v, on);
                }
                assert!(tree.probe_value(c) == (v, on), "{ctx}: after add_tile");
            }
            Op::Prune0 => {
                tree.prune(T::default());
                for leaf in tree.leaves() {
                    assert!(
                        Node::constant(leaf, T::default()).is_none(),
                        "{ctx}: prune(0) left a constant leaf at {:?}",
                        leaf.origin()
                    );
                }
                for (key, slot) in tree.root().entries() {
                    match slot {
                        RootSlot::Child(child) => assert!(
                            child.constant(T::default()).is_none(),
                            "{ctx}: prune(0) left a constant root child at {key:?}"
                        ),
                        RootSlot::Tile { value, active } => assert!(
                            *active || *value != model.background,
                            "{ctx}: prune(0) left an inactive background root tile at {key:?}"
                        ),
                    }
                }
                if self.rg.rng.chance(1, 4) {
                    let mut again = tree.clone();
                    again.prune(T::default());
                    assert!(again == *tree, "{ctx}: prune(0) is idempotent");
                }
            }
            Op::PruneTol => {
                let mut pruned = tree.clone();
                pruned.prune(T::tolerance());
                let probes = probes(model, &mut self.rg);
                check_pruned::<K, T>(&pruned, tree, model, &probes, ctx);
            }
            Op::Clear => {
                tree.clear();
                model.clear();
                assert_eq!(tree.active_voxel_count(), 0, "{ctx}: clear");
                assert_eq!(tree.leaf_count(), 0, "{ctx}: clear");
                assert_eq!(tree.root().table_len(), 0, "{ctx}: clear");
                assert!(
                    tree.background() == model.background,
                    "{ctx}: clear keeps the background"
                );
            }
            Op::Background(v) => {
                tree.set_background(v);
                model.set_background(v);
                assert!(tree.background() == v, "{ctx}: set_background");
            }
            Op::Voxelize => {
                let tiles: u64 = tree
                    .iter_value_on()
                    .filter(|it| it.level > 0)
                    .map(|it| it.voxel_count())
                    .sum();
                // Up to a root tile of the tiny shape (64^3): big enough for root tiles
                // there, small enough to iterate voxel by voxel.
                if tiles <= 1 << 18 {
                    let count = tree.active_voxel_count();
                    tree.voxelize_active_tiles();
                    assert!(
                        tree.iter_value_on().all(|it| it.level == 0),
                        "{ctx}: active tiles left after voxelize_active_tiles"
                    );
                    assert_eq!(tree.active_voxel_count(), count, "{ctx}: voxelize");
                }
            }
            Op::BadFill(b) => {
                let (len, count) = (tree.root().table_len(), tree.active_voxel_count());
                let err = tree.fill(&b, T::default(), true);
                if b.is_empty() {
                    assert_eq!(err, Err(TreeError::EmptyBBox), "{ctx}");
                } else {
                    assert!(
                        matches!(err, Err(TreeError::BBoxTooLarge { .. })),
                        "{ctx}: {err:?}"
                    );
                }
                assert_eq!(
                    tree.root().table_len(),
                    len,
                    "{ctx}: a failed fill changed the tree"
                );
                assert_eq!(tree.active_voxel_count(), count, "{ctx}: a failed fill");
            }
            Op::BadTile(c) => {
                let len = tree.root().table_len();
                let err = tree.add_tile(depth as u32, c, T::default(), true);
                assert_eq!(
                    err,
                    Err(TreeError::BadLevel {
                        level: depth as u32,
                        max: depth as u32 - 1
                    }),
                    "{ctx}"
                );
                assert_eq!(tree.root().table_len(), len, "{ctx}: a failed add_tile");
            }
            op => unreachable!("{ctx}: not a structural op: {op:?}"),
        }
    }

    /// Coordinates to compare at: every point write, the corners of every region and their
    /// neighbours outside, voxels inside regions, recent and fresh coordinates.
    pub fn probes(&mut self) -> Vec<Coord> {
        probes(&self.model, &mut self.rg)
    }

    /// The full comparison (see [`check_tree`]).
    pub fn check(&mut self, full: bool) {
        let probes = self.probes();
        self.ctx.what = format!("check after {} steps", self.steps);
        check_tree::<K, T>(&self.tree, &self.model, &probes, &self.ctx, full);
    }

    /// `batches` batches of `ops` operations, each followed by a check (a full one every
    /// `full_every` batches and after the last; only after the last for big nodes).
    pub fn run(&mut self, batches: usize, ops: usize, full_every: usize) {
        for b in 0..batches {
            self.ops(ops);
            let every = b % full_every == full_every - 1 && !K::BIG_NODES;
            self.check(every || b + 1 == batches);
        }
    }
}

/// See [`Harness::probes`].
pub fn probes<T: TestValue>(model: &Model<T>, rg: &mut OpGen) -> Vec<Coord> {
    let mut out: Vec<Coord> = model.points.keys().copied().collect();
    for r in &model.regions {
        let b = r.bbox;
        for corner in 0..8 {
            let c = Coord::new(
                if corner & 1 == 0 { b.min.x } else { b.max.x },
                if corner & 2 == 0 { b.min.y } else { b.max.y },
                if corner & 4 == 0 { b.min.z } else { b.max.z },
            );
            let out_x = if corner & 1 == 0 { -1 } else { 1 };
            let out_y = if corner & 2 == 0 { -1 } else { 1 };
            let out_z = if corner & 4 == 0 { -1 } else { 1 };
            out.extend([
                c,
                near(c, out_x, 0, 0),
                near(c, 0, out_y, 0),
                near(c, 0, 0, out_z),
                near(c, out_x, out_y, out_z),
            ]);
        }
        for _ in 0..4 {
            let mut inside = |lo: i32, hi: i32| rg.rng.range(lo as i64, hi as i64) as i32;
            out.push(Coord::new(
                inside(b.min.x, b.max.x),
                inside(b.min.y, b.max.y),
                inside(b.min.z, b.max.z),
            ));
        }
    }
    out.extend(rg.recent.iter().copied());
    for _ in 0..32 {
        out.push(rg.coords.coord(&mut rg.rng));
    }
    rg.rng.shuffle(&mut out);
    out
}

/// Checks `pruned` (a clone of `tree` after `prune(tolerance)`): no state changed, every
/// value moved by at most one tolerance per merged level, and the active set is intact.
pub fn check_pruned<K: Kind, T: TestValue>(
    pruned: &TreeOf<K, T>,
    tree: &TreeOf<K, T>,
    model: &Model<T>,
    probes: &[Coord],
    ctx: &Ctx,
) {
    let l2 = K::TILE_LOG2;
    let steps = l2.len() as u32 - 1;
    for &c in probes {
        let (was, now) = (tree.probe_value(c), pruned.probe_value(c));
        assert_eq!(
            now.1, was.1,
            "{ctx}: prune(tolerance) changed the state at {c:?}"
        );
        assert!(
            T::within(now.0, was.0, steps),
            "{ctx}: prune(tolerance) moved {c:?} from {:?} to {:?}",
            was.0,
            now.0
        );
    }
    assert_eq!(
        pruned.active_voxel_count(),
        tree.active_voxel_count(),
        "{ctx}: prune(tolerance) active count"
    );
    assert_eq!(
        pruned.active_bbox(),
        tree.active_bbox(),
        "{ctx}: prune(tolerance) bbox"
    );
    assert!(
        pruned.leaf_count() <= tree.leaf_count(),
        "{ctx}: prune(tolerance) leaves"
    );
    let mut idx = PointIndex::new(model, l2);
    for it in pruned.iter_value_on() {
        check_item_shape(&it, l2, ctx);
        if let Err(e) = model.check_uniform(it.level, it.bbox(), (it.value, true), true, &mut idx) {
            panic!("{ctx}: after prune(tolerance), value-on item {it:?}: {e}");
        }
    }
    check_structure::<K, T>(pruned, ctx);
}

/// Builds a tree and its model from `ops` random operations, without checks.
pub fn build<K: Kind, T: TestValue>(test: &str, seed: u64, ops: usize) -> Harness<K, T> {
    let mut h = Harness::<K, T>::new(test, seed);
    h.ops(ops);
    h
}
