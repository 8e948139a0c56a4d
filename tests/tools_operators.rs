//! Grid operators and samplers against exact reference models: direct per-voxel finite
//! differences through `Tree::get_value` (no stencils, no halos), analytic fields, and
//! the interpolation formulas written out with their weights.

use glam::{DAffine3, DMat3, DVec3, Vec3};
use oxvdb::math::{Coord, Transform};
use oxvdb::tools::narrow_band_sphere;
use oxvdb::tools::operators::{
    curl, divergence, gradient, gradient_weno5, laplacian, magnitude, mean_curvature,
};
use oxvdb::tools::sampler::{
    BoxSampler, GridSampler, PointSampler, QuadraticSampler, SamplerKind, Space, sample_batch,
};
use oxvdb::tree::{Grid, Tree543, ValueWrite};

fn sphere_grid(radius: f32, transform: Transform) -> Grid<f32> {
    let mut g = Grid::<f32>::new(3.0);
    g.tree = narrow_band_sphere(radius, 3.0);
    g.transform = transform;
    g
}

fn transforms() -> Vec<Transform> {
    vec![
        Transform::from_scale_translation(DVec3::splat(0.5), DVec3::new(-3.0, 1.0, 2.5)).unwrap(),
        Transform::from_scale_translation(DVec3::new(0.5, 0.8, 0.3), DVec3::ZERO).unwrap(),
        Transform::from_affine(DAffine3::from_mat3_translation(
            DMat3::from_rotation_z(0.3) * DMat3::from_diagonal(DVec3::splat(0.7)),
            DVec3::new(1.0, 2.0, 3.0),
        ))
        .unwrap(),
    ]
}

/// Index-space first and second derivatives at `c` by central differences, in f64.
fn derivatives(t: &Tree543<f32>, c: Coord) -> (DVec3, DMat3) {
    let v = |dx: i32, dy: i32, dz: i32| t.get_value(c.offset(dx, dy, dz)) as f64;
    let e = [(1, 0, 0), (0, 1, 0), (0, 0, 1)];
    let d1 = DVec3::from(std::array::from_fn::<f64, 3, _>(|a| {
        let (x, y, z) = e[a];
        0.5 * (v(x, y, z) - v(-x, -y, -z))
    }));
    let h = DMat3::from_cols_array_2d(&std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let (a, b) = (e[i], e[j]);
            if i == j {
                v(a.0, a.1, a.2) + v(-a.0, -a.1, -a.2) - 2.0 * v(0, 0, 0)
            } else {
                let s = |p: i32, q: i32| v(p * a.0 + q * b.0, p * a.1 + q * b.1, p * a.2 + q * b.2);
                0.25 * (s(1, 1) + s(-1, -1) - s(1, -1) - s(-1, 1))
            }
        })
    }));
    (d1, h)
}

fn ijt(t: &Transform) -> DMat3 {
    t.affine().matrix3.inverse().transpose()
}

fn max_abs(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(1e-3, |m, v| m.max(v.abs()))
}

#[test]
fn scalar_operators_match_direct_finite_differences() {
    for xf in transforms() {
        let g = sphere_grid(9.5, xf);
        let (grad, lap, curv) = (gradient(&g), laplacian(&g), mean_curvature(&g));
        let j = ijt(&xf);
        for out in [&lap.tree, &curv.tree] {
            assert_eq!(out.background(), 0.0);
            assert_eq!(out.active_voxel_count(), g.tree.active_voxel_count());
        }
        let lap_scale = max_abs(lap.tree.iter_value_on().map(|v| v.value as f64));
        let curv_scale = max_abs(curv.tree.iter_value_on().map(|v| v.value as f64));
        for item in g.tree.iter_value_on() {
            let c = item.coord;
            let (d1, h) = derivatives(&g.tree, c);
            let gw = j * d1;
            let hw = j * h * j.transpose();
            let (gv, on) = grad.tree.probe_value(c);
            assert!(on, "{c}");
            assert!(
                (gv.as_dvec3() - gw).abs().max_element() < 1e-5 * gw.length().max(1.0),
                "{c}"
            );
            let want_lap = hw.x_axis.x + hw.y_axis.y + hw.z_axis.z;
            let got = lap.tree.get_value(c) as f64;
            assert!(
                (got - want_lap).abs() < 1e-5 * lap_scale,
                "{c}: {got} vs {want_lap}"
            );
            let n2 = gw.length_squared();
            let want_curv = if n2 <= 1e-8 {
                0.0
            } else {
                let alpha =
                    gw.dot(gw) * (hw.x_axis.x + hw.y_axis.y + hw.z_axis.z) - gw.dot(hw * gw);
                alpha / (2.0 * n2.powf(1.5))
            };
            let got = curv.tree.get_value(c) as f64;
            assert!(
                (got - want_curv).abs() < 1e-5 * curv_scale,
                "{c}: {got} vs {want_curv}"
            );
        }
    }
}

#[test]
fn mean_curvature_of_a_sphere_is_one_over_its_radius() {
    let xf = Transform::from_voxel_size(0.25).unwrap();
    let g = sphere_grid(40.0, xf);
    let curv = mean_curvature(&g);
    let r_world = 40.0 * 0.25;
    // On the zero crossing the discrete curvature approaches 1 / r.
    let near: Vec<f64> = g
        .tree
        .iter_value_on()
        .filter(|v| v.value.abs() < 0.3)
        .map(|v| curv.tree.get_value(v.coord) as f64)
        .collect();
    assert!(!near.is_empty());
    for k in near {
        assert!((k - 1.0 / r_world).abs() < 0.02 / r_world, "{k}");
    }
}

#[test]
fn active_tiles_are_voxelized_and_see_their_neighbours() {
    let mut g = Grid::<f64>::new(0.0);
    for x in -4..8 {
        for y in 0..8 {
            for z in 0..8 {
                g.tree.set_value(Coord::new(x, y, z), (x * x + y) as f64);
            }
        }
    }
    g.tree.add_tile(1, Coord::new(8, 0, 0), 5.0, true).unwrap();
    let lap = laplacian(&g);
    assert_eq!(lap.tree.active_voxel_count(), g.tree.active_voxel_count());
    for x in 8..16 {
        for y in 0..8 {
            for z in 0..8 {
                let c = Coord::new(x, y, z);
                let v = |dx, dy, dz| g.tree.get_value(c.offset(dx, dy, dz));
                let want =
                    v(1, 0, 0) + v(-1, 0, 0) + v(0, 1, 0) + v(0, -1, 0) + v(0, 0, 1) + v(0, 0, -1)
                        - 6.0 * v(0, 0, 0);
                assert_eq!(lap.tree.probe_value(c), (want, true), "{c}");
            }
        }
    }
}

fn field(p: DVec3) -> Vec3 {
    Vec3::new(
        ((0.3 * p.y).sin() + 0.05 * p.x * p.z) as f32,
        ((0.2 * p.z).cos() * p.x * 0.1) as f32,
        (0.03 * p.x * p.y - 0.2 * p.z) as f32,
    )
}

#[test]
fn divergence_curl_magnitude_match_direct_differences() {
    for xf in transforms() {
        let mut g = Grid::<Vec3>::new(Vec3::new(0.0, 0.0, 1.0));
        g.transform = xf;
        for x in -11..9 {
            for y in -7..10 {
                for z in -13..3 {
                    let c = Coord::new(x, y, z);
                    g.tree.set_value(c, field(xf.coord_to_world(c)));
                }
            }
        }
        g.tree
            .add_tile(1, Coord::new(16, 0, 0), Vec3::new(3.0, 4.0, 0.0), true)
            .unwrap();
        let (div, cu, mag) = (divergence(&g), curl(&g), magnitude(&g));
        let j = ijt(&xf);
        assert_eq!(mag.tree.background(), 1.0);
        assert_eq!(mag.tree.probe_value(Coord::new(20, 3, 3)), (5.0, true));
        for item in g.tree.iter_value_on().filter(|v| v.level == 0) {
            let c = item.coord;
            let v = |dx, dy, dz| g.tree.get_value(c.offset(dx, dy, dz)).as_dvec3();
            let d = [
                0.5 * (v(1, 0, 0) - v(-1, 0, 0)),
                0.5 * (v(0, 1, 0) - v(0, -1, 0)),
                0.5 * (v(0, 0, 1) - v(0, 0, -1)),
            ];
            // Row i: world gradient of component i.
            let rows: [DVec3; 3] =
                std::array::from_fn(|i| j * DVec3::new(d[0][i], d[1][i], d[2][i]));
            let want_div = rows[0].x + rows[1].y + rows[2].z;
            let want_curl = DVec3::new(
                rows[2].y - rows[1].z,
                rows[0].z - rows[2].x,
                rows[1].x - rows[0].y,
            );
            let got = div.tree.get_value(c) as f64;
            assert!(
                (got - want_div).abs() < 1e-5 * want_div.abs().max(1.0),
                "{c}: {got} vs {want_div}"
            );
            let got = cu.tree.get_value(c).as_dvec3();
            assert!(
                (got - want_curl).abs().max_element() < 1e-5 * want_curl.length().max(1.0),
                "{c}"
            );
            assert!(
                (mag.tree.get_value(c) - item.value.length()).abs() < 1e-6,
                "{c}"
            );
        }
    }
}

#[test]
fn weno_gradient_norm_is_one_on_a_distance_field() {
    let g = sphere_grid(20.0, Transform::from_voxel_size(0.5).unwrap());
    let w = gradient_weno5(&g, 0.0);
    assert_eq!(w.tree.active_voxel_count(), g.tree.active_voxel_count());
    // Near the surface the values are index-space distances, so in world units of
    // voxel size 0.5 the upwind gradient has length 2.
    for item in g.tree.iter_value_on().filter(|v| v.value.abs() < 0.5) {
        let n = w.tree.get_value(item.coord).length();
        assert!((n - 2.0).abs() < 0.02, "{}: {n}", item.coord);
    }
}

fn pool(n: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    let g = sphere_grid(25.0, transforms()[0]);
    let run = |n: usize| {
        pool(n).install(|| {
            (
                gradient(&g),
                gradient_weno5(&g, 0.0),
                laplacian(&g),
                mean_curvature(&g),
            )
        })
    };
    let (a, b) = (run(1), run(2));
    assert!(a.0.tree == b.0.tree && a.1.tree == b.1.tree);
    assert!(a.2.tree == b.2.tree && a.3.tree == b.3.tree);
    let grad = &a.0;
    let vec_run = |n: usize| pool(n).install(|| (divergence(grad), curl(grad), magnitude(grad)));
    let (c, d) = (vec_run(1), vec_run(2));
    assert!(c.0.tree == d.0.tree && c.1.tree == d.1.tree && c.2.tree == d.2.tree);
}

fn smooth_grid() -> Grid<f64> {
    let mut g = Grid::<f64>::new(-1.0);
    g.transform =
        Transform::from_scale_translation(DVec3::splat(0.4), DVec3::new(1.0, -2.0, 0.5)).unwrap();
    for x in -12..12 {
        for y in -10..9 {
            for z in -9..17 {
                let (a, b, c) = (x as f64, y as f64, z as f64);
                g.tree.set_value(
                    Coord::new(x, y, z),
                    (0.3 * a).sin() * (0.2 * b).cos() + 0.01 * c * c,
                );
            }
        }
    }
    g
}

#[test]
fn samplers_match_their_formulas() {
    let g = smooth_grid();
    let mut rng = 0x1234_5678_9abc_def0u64;
    let mut uniform = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut point = GridSampler::<f64, PointSampler>::new(&g);
    let mut boxs = GridSampler::<f64, BoxSampler>::new(&g);
    let mut quad = GridSampler::<f64, QuadraticSampler>::new(&g);
    let v = |c: Coord| g.tree.get_value(c);
    for _ in 0..2000 {
        let p = DVec3::new(
            uniform() * 30.0 - 15.0,
            uniform() * 26.0 - 13.0,
            uniform() * 32.0 - 12.0,
        );
        let r = p.round();
        assert_eq!(
            point.is_sample(p),
            v(Coord::new(r.x as i32, r.y as i32, r.z as i32))
        );
        let f = p.floor();
        let (i, t) = (Coord::new(f.x as i32, f.y as i32, f.z as i32), p - f);
        let mut tri = 0.0;
        let mut q = 0.0;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let w1 = |d: i32, t: f64| match d {
                        0 => 1.0 - t,
                        1 => t,
                        _ => 0.0,
                    };
                    let w2 = |d: i32, t: f64| match d {
                        -1 => 0.5 * t * (t - 1.0),
                        0 => 1.0 - t * t,
                        _ => 0.5 * t * (t + 1.0),
                    };
                    let val = v(i.offset(dx, dy, dz));
                    tri += w1(dx, t.x) * w1(dy, t.y) * w1(dz, t.z) * val;
                    q += w2(dx, t.x) * w2(dy, t.y) * w2(dz, t.z) * val;
                }
            }
        }
        assert!((boxs.is_sample(p) - tri).abs() < 1e-12, "{p}");
        assert!((quad.is_sample(p) - q).abs() < 1e-12, "{p}");
        let w = g.transform.index_to_world(p);
        assert!((boxs.ws_sample(w) - tri).abs() < 1e-9, "{p}");
    }
}

#[test]
fn batches_equal_single_samples_at_any_thread_count() {
    let g = smooth_grid();
    let pts: Vec<DVec3> = (0..5000)
        .map(|i| {
            let t = i as f64 * 0.37;
            DVec3::new(
                12.0 * t.sin(),
                9.0 * (1.3 * t).cos(),
                11.0 * (0.7 * t).sin() + 3.0,
            )
        })
        .collect();
    for kind in [SamplerKind::Point, SamplerKind::Box, SamplerKind::Quadratic] {
        for space in [Space::Index, Space::World] {
            let run = |n: usize| {
                let mut out = vec![0.0; pts.len()];
                pool(n).install(|| sample_batch(&g, kind, space, &pts, &mut out));
                out
            };
            let (one, two) = (run(1), run(2));
            assert_eq!(one, two);
            let mut single = vec![0.0];
            for (p, &b) in pts.iter().zip(&one).step_by(97) {
                sample_batch(&g, kind, space, std::slice::from_ref(p), &mut single);
                assert_eq!(single[0], b);
            }
        }
    }
}
