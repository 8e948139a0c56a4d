//! Ray tests on small grids: level-set hits against the analytic sphere, every crossing
//! mode, bad rays, and volume spans against a reference built from ray-box tests.

use glam::DVec3;

use super::*;
use crate::math::{CoordBBox, Ray, TimeSpan};
use crate::tools::level_set_sphere;
use crate::tree::{Grid, Node, ValueWrite};

fn sphere() -> Grid<f32> {
    level_set_sphere::<f32>(2.0, [0.25, -0.5, 0.125], 0.1, 3.0).unwrap()
}

#[test]
fn sphere_hits_match_the_analytic_surface() {
    let g = sphere();
    let int = LevelSetRayIntersector::new(&g, 0.0).unwrap();
    let mut q = int.query();
    let c = DVec3::new(0.25, -0.5, 0.125);
    let mut state = 12345u64;
    let mut rnd = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut hits = 0;
    for _ in 0..500 {
        let eye = c + DVec3::new(rnd(), rnd(), rnd()).normalize() * 5.0;
        let target = c + DVec3::new(rnd(), rnd(), rnd()) * 2.5;
        let ray = Ray::new(eye, (target - eye).normalize());
        let exact = ray.intersect_sphere(c, 2.0);
        match (q.intersect_world(&ray), exact) {
            (Some(hit), Some((t0, _))) => {
                hits += 1;
                // Linear search between voxel exits: close for steep crossings, up to
                // half a voxel for grazing ones.
                let chord = exact.unwrap().1 - t0;
                let tol = if chord > 0.5 { 0.02 } else { 0.06 };
                assert!(
                    (hit.t - t0).abs() < tol,
                    "t {} vs {t0}, chord {chord}",
                    hit.t
                );
                assert!((hit.position - ray.at(hit.t)).length() < 1e-9);
                let n = (hit.position - c).normalize();
                assert!(hit.normal.dot(n) > 0.99);
                // The farthest crossing is the exit, and all crossings are both.
                let far = q.intersect_world_at(&ray, Crossing::Farthest).unwrap();
                let (_, t1) = exact.unwrap();
                let mut all = Vec::new();
                q.all_world(&ray, &mut all);
                if t1 - t0 > 0.5 {
                    assert!((far.t - t1).abs() < 0.02);
                    assert_eq!(all.len(), 2);
                    assert_eq!(all[0], hit);
                    assert_eq!(all[1], far);
                }
            }
            (None, Some((t0, t1))) => assert!(t1 - t0 < 0.2, "missed a chord of {}", t1 - t0),
            (Some(hit), None) => panic!("hit {hit:?} outside the sphere"),
            (None, None) => {}
        }
    }
    assert!(hits > 100);
}

#[test]
fn index_and_world_agree_and_bad_rays_miss() {
    let g = sphere();
    let int = LevelSetRayIntersector::new(&g, 0.0).unwrap();
    let mut q = int.query();
    let ray = Ray::new(DVec3::new(-10.0, -0.5, 0.125), DVec3::X);
    let w = q.intersect_world(&ray).unwrap();
    assert!((w.position.x - -1.75).abs() < 0.01);
    assert!(w.normal.x < -0.99);
    let i = q
        .intersect_index(&ray.world_to_index(&g.transform))
        .unwrap();
    assert!((g.transform.index_to_world(i.position) - w.position).length() < 1e-9);
    // Backwards, zero, NaN and infinite rays miss; a ray starting inside hits the far side.
    assert!(q.intersect_world(&Ray::new(ray.eye(), -DVec3::X)).is_none());
    assert!(
        q.intersect_world(&Ray::new(ray.eye(), DVec3::ZERO))
            .is_none()
    );
    assert!(
        q.intersect_world(&Ray::new(DVec3::splat(f64::NAN), DVec3::X))
            .is_none()
    );
    assert!(
        q.intersect_world(&Ray::new(ray.eye(), DVec3::new(f64::INFINITY, 0.0, 0.0)))
            .is_none()
    );
    let inside = q
        .intersect_world(&Ray::new(DVec3::new(0.25, -0.5, 0.125), DVec3::Y))
        .unwrap();
    assert!((inside.t - 2.0).abs() < 0.02);
    // A non-unit world direction: t is still the parameter of eye + t * dir.
    let long = q
        .intersect_world(&Ray::new(ray.eye(), DVec3::X * 4.0))
        .unwrap();
    assert!((long.position - w.position).length() < 1e-9);
    assert!((long.t * 4.0 - w.t).abs() < 1e-9);
}

#[test]
fn intersector_rejects_bad_grids() {
    let mut fog = sphere();
    fog.metadata.insert("class", "fog volume");
    assert_eq!(
        LevelSetRayIntersector::new(&fog, 0.0).err(),
        Some(RayError::NotLevelSet)
    );
    let g = sphere();
    assert!(matches!(
        LevelSetRayIntersector::new(&g, 1.0).err(),
        Some(RayError::IsovalueOutsideBand { .. })
    ));
    let mut empty = Grid::<f32>::new(0.3);
    empty.metadata.insert("class", "level set");
    assert_eq!(
        LevelSetRayIntersector::new(&empty, 0.0).err(),
        Some(RayError::EmptyGrid)
    );
    assert_eq!(
        VolumeRayIntersector::new(&empty, 0).err(),
        Some(RayError::EmptyGrid)
    );
}

/// The spans of `ray` over the given boxes (inclusive voxel boxes), merged where they
/// touch: what the hierarchical walk must report.
fn reference_spans(ray: &Ray, boxes: &[CoordBBox]) -> Vec<TimeSpan> {
    let mut v: Vec<(f64, f64)> = boxes
        .iter()
        .filter_map(|b| ray.intersect_box(b.min.to_dvec3(), b.max.to_dvec3() + DVec3::ONE))
        .filter(|(a, b)| b - a > 1e-9)
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<TimeSpan> = Vec::new();
    for (t0, t1) in v {
        match out.last_mut() {
            Some(last) if t0 <= last.t1 + 1e-9 => last.t1 = last.t1.max(t1),
            _ => out.push(TimeSpan { t0, t1 }),
        }
    }
    out
}

#[test]
fn volume_spans_match_a_ray_box_reference() {
    let mut g = Grid::<f32>::new(0.0);
    let mut state = 99u64;
    let mut rnd = |n: i32| {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 33) % n as u64) as i32
    };
    for _ in 0..60 {
        let c = crate::math::Coord::new(rnd(400) - 200, rnd(400) - 200, rnd(400) - 200);
        g.tree.set_value(c, 1.0);
    }
    // An active tile of a lower node and one of the root.
    g.tree
        .add_tile(1, crate::math::Coord::new(256, 0, 0), 2.0, true)
        .unwrap();
    g.tree
        .add_tile(3, crate::math::Coord::new(-8192, 0, 0), 2.0, true)
        .unwrap();
    let mut boxes: Vec<CoordBBox> = g
        .tree
        .leaves()
        .map(|l| CoordBBox::from_origin_dim(l.origin(), 8))
        .collect();
    boxes.extend(
        g.tree
            .iter_value_on()
            .filter(|v| v.level > 0)
            .map(|v| v.bbox()),
    );
    let int = VolumeRayIntersector::new(&g, 0).unwrap();
    let mut q = int.query();
    let mut spans = Vec::new();
    let mut checked = 0;
    for i in 0..400 {
        let eye = DVec3::new(
            -9000.0 + i as f64,
            rnd(50) as f64 - 25.5,
            rnd(50) as f64 - 25.5,
        );
        let target = DVec3::new(300.0, rnd(400) as f64 - 200.0, rnd(400) as f64 - 200.0);
        let ray = Ray::new(eye, (target - eye).normalize());
        if !q.set_index_ray(&ray) {
            continue;
        }
        q.hits(&mut spans);
        let want = reference_spans(&ray, &boxes);
        assert_eq!(
            spans.len(),
            want.len(),
            "ray {ray:?}: {spans:?} vs {want:?}"
        );
        for (a, b) in spans.iter().zip(&want) {
            assert!(
                (a.t0 - b.t0).abs() < 1e-6 && (a.t1 - b.t1).abs() < 1e-6,
                "{a:?} vs {b:?}"
            );
        }
        // march yields the same spans one at a time.
        q.set_index_ray(&ray);
        let mut marched = Vec::new();
        while let Some(s) = q.march() {
            marched.push(s);
        }
        assert_eq!(marched.len(), spans.len());
        checked += spans.len();
    }
    assert!(checked > 50, "only {checked} spans");
}

/// A ray whose samples land exactly on the surface (axis ray through the centre of a
/// sphere of integer radius in index units): each crossing counted once in every mode,
/// with and without refinement, at the exact times.
#[test]
fn exact_zero_samples_are_one_crossing() {
    let g = level_set_sphere::<f32>(20.0, [0.0, 0.0, 0.0], 1.0, 3.0).unwrap();
    for iterations in [0, 3] {
        let int = LevelSetRayIntersector::new(&g, 0.0)
            .unwrap()
            .with_iterations(iterations);
        let mut q = int.query();
        let ray = Ray::new(DVec3::new(-50.0, 0.0, 0.0), DVec3::X);
        let mut all = Vec::new();
        q.all_index(&ray, &mut all);
        let times: Vec<f64> = all.iter().map(|h| h.t).collect();
        assert_eq!(times, [30.0, 70.0], "iterations {iterations}");
        assert_eq!(q.intersect_index(&ray).unwrap().t, 30.0);
        let far = q.intersect_index_at(&ray, Crossing::Farthest).unwrap();
        assert_eq!(far.t, 70.0);
    }
}
