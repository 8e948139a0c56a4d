//! An analytic narrow-band sphere: the workload of the benchmarks and examples.

use crate::math::Coord;
use crate::tree::{Tree543, ValueWrite};

/// A sphere of `radius` voxels centred at the origin as a narrow band of signed distances:
/// every voxel with `|d| < half_width` is active with value `d = |p| - radius`; everything
/// else is inactive background `half_width` (the interior is not sign-filled).
/// Visits only the band: for each (x, y) column, the z ranges of the two shells.
pub fn narrow_band_sphere(radius: f32, half_width: f32) -> Tree543<f32> {
    let mut tree = Tree543::<f32>::new(half_width);
    let mut acc = tree.write_accessor();
    let (r, w) = (radius as f64, half_width as f64);
    let outer = (r + w).ceil() as i32;
    let (r_in2, r_out2) = ((r - w).max(0.0).powi(2), (r + w).powi(2));
    for x in -outer..=outer {
        for y in -outer..=outer {
            let xy2 = (x as f64).powi(2) + (y as f64).powi(2);
            if xy2 >= r_out2 {
                continue;
            }
            let z_out = (r_out2 - xy2).sqrt().floor() as i32;
            let z_in = if xy2 < r_in2 {
                (r_in2 - xy2).sqrt().ceil() as i32 - 1
            } else {
                -1
            };
            for z in (z_in + 1)..=z_out {
                for z in [z, -z] {
                    let d = ((xy2 + (z as f64).powi(2)).sqrt() - r) as f32;
                    if d.abs() < half_width {
                        acc.set_value(Coord::new(x, y, z), d);
                    }
                    if z == 0 {
                        break;
                    }
                }
            }
        }
    }
    tree
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_matches_brute_force() {
        let (r, w) = (6.5f32, 2.0f32);
        let tree = narrow_band_sphere(r, w);
        let mut count = 0;
        for x in -10..=10 {
            for y in -10..=10 {
                for z in -10..=10 {
                    let d = (((x * x + y * y + z * z) as f64).sqrt() - r as f64) as f32;
                    let c = Coord::new(x, y, z);
                    if d.abs() < w {
                        count += 1;
                        assert_eq!(tree.probe_value(c), (d, true), "{c}");
                    } else {
                        assert_eq!(tree.probe_value(c), (w, false), "{c}");
                    }
                }
            }
        }
        assert_eq!(tree.active_voxel_count(), count);
    }
}
