//! Statistics over a tree's active values (OpenVDB's `tools::statistics`, `extrema` and
//! `histogram` on a `ValueOn` iterator): count, min, max, mean and variance, and
//! histograms. Active tiles count once per voxel they cover. Scalars are taken as they
//! are, vectors by their length (as OpenVDB).
//!
//! Parallel over fixed chunks of leaves and tiles, the chunk results merged in tree
//! order, so the result is the same at any thread count.

use glam::Vec3;
use rayon::prelude::*;

use crate::tree::{Block, Leaf, Node, Tree, Value, ValueFilter};

/// Value types statistics run on: each value as one `f64` sample.
pub trait StatValue: Value {
    /// The sample: the value itself, or a vector's length.
    fn sample(self) -> f64;
}

macro_rules! stat_value {
    ($($t:ty),*) => {$(
        impl StatValue for $t {
            #[inline(always)]
            fn sample(self) -> f64 {
                self as f64
            }
        }
    )*};
}
stat_value!(f32, f64, i32, i64);

impl StatValue for bool {
    #[inline(always)]
    fn sample(self) -> f64 {
        self as u8 as f64
    }
}

impl StatValue for Vec3 {
    #[inline(always)]
    fn sample(self) -> f64 {
        self.length() as f64
    }
}

/// Count, extrema, mean and variance of a set of samples (OpenVDB's `math::Stats`,
/// the same running updates).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Stats {
    /// Number of samples.
    pub count: u64,
    /// Smallest sample (`f64::MAX` when empty, as OpenVDB).
    pub min: f64,
    /// Largest sample (`-f64::MAX` when empty).
    pub max: f64,
    /// Mean.
    pub mean: f64,
    /// Sum of squared differences from the mean.
    m2: f64,
}

impl Default for Stats {
    fn default() -> Self {
        Stats {
            count: 0,
            min: f64::MAX,
            max: -f64::MAX,
            mean: 0.0,
            m2: 0.0,
        }
    }
}

impl Stats {
    /// Adds `n` samples of value `v`.
    #[inline]
    pub fn add(&mut self, v: f64, n: u64) {
        let denom = 1.0 / (self.count + n) as f64;
        let delta = v - self.mean;
        self.mean += denom * delta * n as f64;
        self.m2 += denom * delta * delta * self.count as f64 * n as f64;
        self.count += n;
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }

    /// Adds every sample of `other`.
    pub fn merge(&mut self, other: &Stats) {
        if other.count == 0 {
            return;
        }
        let denom = 1.0 / (self.count + other.count) as f64;
        let delta = other.mean - self.mean;
        self.mean += denom * delta * other.count as f64;
        self.m2 += other.m2 + denom * delta * delta * self.count as f64 * other.count as f64;
        self.count += other.count;
        self.min = self.min.min(other.min);
        self.max = self.max.max(other.max);
    }

    /// Population variance (0 under two samples), as OpenVDB's `Stats::var`.
    pub fn variance(&self) -> f64 {
        if self.count < 2 {
            0.0
        } else {
            self.m2 / self.count as f64
        }
    }

    /// Standard deviation: the square root of [`Stats::variance`].
    pub fn std_dev(&self) -> f64 {
        self.variance().sqrt()
    }
}

/// Leaves and tiles per parallel chunk.
const CHUNK: usize = 64;

/// Folds `f(acc, sample, count)` over every active value, in parallel chunks merged in
/// order by `merge`.
fn fold_active<C, A, F, M>(tree: &Tree<C>, init: impl Fn() -> A + Sync, f: F, merge: M) -> A
where
    C: Node<Value: StatValue>,
    A: Send,
    F: Fn(&mut A, f64, u64) + Sync,
    M: Fn(&mut A, A),
{
    let blocks: Vec<Block<'_, C::Leaf>> = tree.root().blocks(Some(ValueFilter::On)).collect();
    let parts: Vec<A> = blocks
        .par_chunks(CHUNK)
        .map(|chunk| {
            let mut acc = init();
            for block in chunk {
                match block {
                    Block::Leaf(leaf) => {
                        for (w, &word) in leaf.value_mask_words().iter().enumerate() {
                            let mut bits = word;
                            while bits != 0 {
                                let i = w * 64 + bits.trailing_zeros() as usize;
                                f(&mut acc, leaf.value_at(i).sample(), 1);
                                bits &= bits - 1;
                            }
                        }
                    }
                    Block::Tile(tile) => f(&mut acc, tile.value.sample(), tile.voxel_count()),
                }
            }
            acc
        })
        .collect();
    let mut total = init();
    for part in parts {
        merge(&mut total, part);
    }
    total
}

/// Statistics of the active values of `tree` (OpenVDB's `tools::statistics` of
/// `beginValueOn()`).
pub fn statistics<C: Node<Value: StatValue>>(tree: &Tree<C>) -> Stats {
    fold_active(
        tree,
        Stats::default,
        |s, v, n| s.add(v, n),
        |s, part| s.merge(&part),
    )
}

/// A histogram of samples in `[min, max]` (OpenVDB's `math::Histogram`: bin
/// `floor(bins * (v - min) / (max - min))`, samples outside the range left out).
#[derive(Clone, PartialEq, Debug)]
pub struct Histogram {
    /// The range's lower end.
    pub min: f64,
    /// The range's upper end.
    pub max: f64,
    /// Samples per bin.
    pub bins: Vec<u64>,
    /// Samples counted (those in range).
    pub count: u64,
}

/// Why a histogram could not be made.
#[derive(Clone, Copy, PartialEq, Debug)]
pub enum HistogramError {
    /// `min < max` is required (and both finite).
    Range,
    /// At least one bin is required.
    NoBins,
}

impl std::fmt::Display for HistogramError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            HistogramError::Range => "histogram: expected finite min < max",
            HistogramError::NoBins => "histogram: expected at least one bin",
        })
    }
}

impl std::error::Error for HistogramError {}

impl Histogram {
    /// An empty histogram of `bins` bins over `[min, max]`.
    pub fn new(min: f64, max: f64, bins: usize) -> Result<Histogram, HistogramError> {
        if !(min.is_finite() && max.is_finite() && min < max) {
            return Err(HistogramError::Range);
        }
        if bins == 0 {
            return Err(HistogramError::NoBins);
        }
        Ok(Histogram {
            min,
            max,
            bins: vec![0; bins],
            count: 0,
        })
    }

    /// Adds `n` samples of `v` if it is in range; returns whether it was.
    #[inline]
    pub fn add(&mut self, v: f64, n: u64) -> bool {
        // OpenVDB's range end is max + 1e-10; a sample there would index one past the
        // last bin (out of bounds in OpenVDB), here it lands in the last bin.
        if !(v >= self.min && v <= self.max + 1e-10) {
            return false;
        }
        let delta = self.bins.len() as f64 / (self.max - self.min);
        let bin = ((delta * (v - self.min)) as usize).min(self.bins.len() - 1);
        self.bins[bin] += n;
        self.count += n;
        true
    }
}

/// A histogram of the active values of `tree` over `[min, max]` in `bins` bins
/// (OpenVDB's `tools::histogram` of `beginValueOn()`).
pub fn histogram<C: Node<Value: StatValue>>(
    tree: &Tree<C>,
    min: f64,
    max: f64,
    bins: usize,
) -> Result<Histogram, HistogramError> {
    let empty = Histogram::new(min, max, bins)?;
    Ok(fold_active(
        tree,
        || empty.clone(),
        |h, v, n| {
            h.add(v, n);
        },
        |h, part| {
            for (a, b) in h.bins.iter_mut().zip(&part.bins) {
                *a += b;
            }
            h.count += part.count;
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Coord;
    use crate::tree::{Tree543, ValueWrite};

    #[test]
    fn stats_of_voxels_and_tiles() {
        let mut t = Tree543::<f32>::new(0.0);
        t.set_value(Coord::new(0, 0, 0), 1.0);
        t.set_value(Coord::new(100, 0, 0), 3.0);
        t.add_tile(1, Coord::new(0, 4096, 0), 2.0, true).unwrap();
        t.set_value_off_to(Coord::new(5, 5, 5), 100.0);
        let s = statistics(&t);
        let n = 2 + 8u64.pow(3); // a level-1 tile covers one leaf
        assert_eq!((s.count, s.min, s.max), (n, 1.0, 3.0));
        assert!((s.mean - (4.0 + 2.0 * (n - 2) as f64) / n as f64).abs() < 1e-12);
        let h = histogram(&t, 0.0, 4.0, 4).unwrap();
        assert_eq!(h.bins, vec![0, 1, n - 2, 1]);
        assert_eq!(statistics(&Tree543::<f32>::new(1.0)).count, 0);
        assert_eq!(Histogram::new(1.0, 1.0, 3), Err(HistogramError::Range));
        assert_eq!(Histogram::new(0.0, 1.0, 0), Err(HistogramError::NoBins));
    }
}
