//! The camera's ray caster on hand-built colliders, against distances worked out by
//! hand: a wall ahead and aslant, a rotated wall, a disc head-on and grazed, a corner,
//! an origin inside, the range's end, the layers' order, an excluded body, and a shape
//! that only parry knows how to cast.

use animat_world::caster::{Caster, MAX_LAYERS};
use rapier2d::prelude::*;

/// A physics world of fixed colliders, entity `i` for the `i`-th, its BVH filled.
fn set(builders: Vec<ColliderBuilder>) -> PhysicsWorld {
    let mut s = PhysicsWorld::new();
    for (i, b) in builders.into_iter().enumerate() {
        s.insert_collider(b.user_data(i as u128), None);
    }
    s.detect_collisions(&(), &());
    s
}

fn caster(s: &PhysicsWorld, origin: Vector) -> Caster<'_> {
    Caster::new(&s.query_pipeline(), origin)
}

fn unit(angle: f64) -> Vector {
    Vector::new(angle.cos() as f32, angle.sin() as f32)
}

/// A wall 0.1 m thick whose west face is the line x = 5, from y = −2 to 2.
fn wall_at_five() -> ColliderBuilder {
    ColliderBuilder::cuboid(0.05, 2.0).translation(Vector::new(5.05, 0.0))
}

#[test]
fn a_wall_straight_ahead_and_aslant() {
    let s = set(vec![wall_at_five()]);
    let c = caster(&s, Vector::ZERO);
    let hit = c
        .cast(Vector::new(1.0, 0.0), 30.0)
        .expect("the wall is ahead");
    assert!((hit.toi - 5.0).abs() < 1e-6, "{}", hit.toi);
    assert_eq!(hit.entity, 0);
    for deg in [10.0f64, 20.0, 21.5] {
        // tan(21.8°) · 5 = 2: past that the ray passes the wall's end.
        let a = deg.to_radians();
        let toi = c.cast(unit(a), 30.0).expect("hits").toi as f64;
        let want = 5.0 / a.cos();
        assert!((toi - want).abs() < 2e-6 * want, "{deg}°: {toi} vs {want}");
    }
    assert_eq!(c.cast(unit(22.5f64.to_radians()), 30.0), None);
    assert_eq!(c.cast(Vector::new(-1.0, 0.0), 30.0), None, "behind");
}

#[test]
fn a_rotated_wall() {
    // Centre (3, 0), long axis at 30°, half length 2, half thickness 0.1: its face on
    // the origin's side is the line through (3, 0) + 0.1·n, n = (−sin 30°, cos 30°).
    let th = 30f64.to_radians();
    let s = set(vec![
        ColliderBuilder::cuboid(2.0, 0.1).position(Pose::new(Vector::new(3.0, 0.0), th as f32))
    ]);
    let c = caster(&s, Vector::ZERO);
    let (nx, ny) = (-th.sin(), th.cos());
    let (px, py) = (3.0 + 0.1 * nx, 0.1 * ny);
    // From −20° to 10° the ray meets that face within its length (|s| < 2).
    for deg in [-20.0f64, -10.0, 0.0, 10.0] {
        let a = deg.to_radians();
        let (dx, dy) = (a.cos(), a.sin());
        // (t·d − p)·n = 0.
        let want = (px * nx + py * ny) / (dx * nx + dy * ny);
        let toi = c.cast(unit(a), 30.0).expect("hits").toi as f64;
        assert!((toi - want).abs() < 1e-5, "{deg}°: {toi} vs {want}");
    }
}

#[test]
fn a_disc_head_on_and_grazed() {
    let s = set(vec![
        ColliderBuilder::ball(1.0).translation(Vector::new(4.0, 0.0))
    ]);
    let c = caster(&s, Vector::ZERO);
    assert_eq!(c.cast(Vector::new(1.0, 0.0), 30.0).unwrap().toi, 3.0);
    // A ray at angle a passes the centre at 4·sin a: it hits while that is under 1.
    for sin in [0.1f64, 0.2, 0.245, 0.2499] {
        let a = sin.asin();
        let want = 4.0 * a.cos() - (1.0 - 16.0 * sin * sin).sqrt();
        let toi = c.cast(unit(a), 30.0).expect("hits").toi as f64;
        // Near the tangent the distance is ill-conditioned: f32 loses digits there.
        let tol = if sin > 0.249 { 1e-3 } else { 1e-5 };
        assert!((toi - want).abs() < tol, "sin {sin}: {toi} vs {want}");
    }
    assert_eq!(
        c.cast(unit(0.2501f64.asin()), 30.0),
        None,
        "just past the tangent"
    );
    // A direction of length 2 halves the distances, grazing ones too.
    assert_eq!(c.cast(Vector::new(2.0, 0.0), 30.0).unwrap().toi, 1.5);
    let a = 0.2499f64.asin();
    let half = c.cast(unit(a) * 2.0, 30.0).expect("still hits").toi as f64;
    let want = (4.0 * a.cos() - (1.0 - 16.0 * 0.2499 * 0.2499f64).sqrt()) / 2.0;
    assert!((half - want).abs() < 1e-3, "{half} vs {want}");
    assert_eq!(c.cast(Vector::new(0.0, 1.0), 30.0), None);
}

#[test]
fn a_ray_into_a_corner_meets_the_wall_rapier_meets() {
    // Two walls meeting at (3, 3): x = 3 for y ≤ 3 and y = 3 for x ≤ 3, both 0.2 thick
    // outwards and overlapping in the corner square.
    let s = set(vec![
        ColliderBuilder::cuboid(0.1, 1.6).translation(Vector::new(3.1, 1.6)),
        ColliderBuilder::cuboid(1.6, 0.1).translation(Vector::new(1.6, 3.1)),
    ]);
    let c = caster(&s, Vector::ZERO);
    let diagonal = unit(std::f64::consts::FRAC_PI_4);
    let hit = c.cast(diagonal, 30.0).unwrap();
    assert!((hit.toi as f64 - 18f64.sqrt()).abs() < 1e-5, "{}", hit.toi);
    // Both walls are met at the same distance: the one rapier's BVH gives first.
    let q = s.query_pipeline();
    let (h, toi) = q
        .cast_ray(&Ray::new(Vector::ZERO, diagonal), 30.0, true)
        .unwrap();
    assert_eq!((hit.handle, hit.toi), (h, toi));
    // Just off the diagonal each side's wall is the nearer.
    let below = c.cast(unit(44.9f64.to_radians()), 30.0).unwrap();
    let above = c.cast(unit(45.1f64.to_radians()), 30.0).unwrap();
    assert_eq!((below.entity, above.entity), (0, 1));
    // Both walls lie along the diagonal ray, the farther one second.
    let mut layers = [None; MAX_LAYERS];
    let n = c.cast_layers(diagonal, 30.0, &mut layers);
    assert_eq!(n, 2);
    let (a, b) = (layers[0].unwrap(), layers[1].unwrap());
    assert!(a.toi <= b.toi && a.entity != b.entity);
}

#[test]
fn from_inside_a_solid_the_distance_is_zero() {
    let s = set(vec![
        wall_at_five(),
        ColliderBuilder::ball(0.5).translation(Vector::new(0.0, 10.0)),
    ]);
    let inside_wall = caster(&s, Vector::new(5.05, 1.0));
    assert_eq!(
        inside_wall.cast(Vector::new(0.0, 1.0), 30.0).unwrap().toi,
        0.0
    );
    let inside_ball = caster(&s, Vector::new(0.1, 10.1));
    let hit = inside_ball.cast(Vector::new(-1.0, 0.0), 30.0).unwrap();
    assert_eq!((hit.entity, hit.toi), (1, 0.0));
}

#[test]
fn only_what_is_strictly_within_range_is_seen() {
    // A face at exactly x = 5.0 in f32: 5.5 − 0.5.
    let s = set(vec![
        ColliderBuilder::cuboid(0.5, 1.0).translation(Vector::new(5.5, 0.0))
    ]);
    let c = caster(&s, Vector::ZERO);
    let ahead = Vector::new(1.0, 0.0);
    assert_eq!(c.cast(ahead, 5.0), None);
    assert_eq!(c.cast(ahead, 5.0001).unwrap().toi, 5.0);
    assert_eq!(c.cast(ahead, 0.0), None);
}

#[test]
fn layers_come_nearest_first_and_stop_at_the_buffer() {
    // Discs of radius 0.5 at x = 6, 2, 4 (not in distance order) and one behind.
    let s = set([6.0, 2.0, 4.0, -3.0]
        .iter()
        .map(|&x| ColliderBuilder::ball(0.5).translation(Vector::new(x, 0.0)))
        .collect());
    let c = caster(&s, Vector::ZERO);
    let ahead = Vector::new(1.0, 0.0);
    let mut all = [None; MAX_LAYERS];
    assert_eq!(c.cast_layers(ahead, 30.0, &mut all), 3);
    let got: Vec<(usize, f32)> = all.iter().flatten().map(|h| (h.entity, h.toi)).collect();
    assert_eq!(got, vec![(1, 1.5), (2, 3.5), (0, 5.5)]);
    assert_eq!(all[3], None);
    let mut two = [None; 2];
    assert_eq!(c.cast_layers(ahead, 30.0, &mut two), 2);
    assert_eq!(two.map(|h| h.unwrap().entity), [1, 2]);
    assert_eq!(c.cast_layers(ahead, 30.0, &mut []), 0);
    assert_eq!(
        c.cast_layers(ahead, 5.0, &mut all),
        2,
        "the third is out of range"
    );
}

#[test]
fn the_excluded_body_is_not_seen_and_other_shapes_are() {
    let mut s = PhysicsWorld::new();
    let robot = s.insert_body(RigidBodyBuilder::dynamic());
    s.insert_collider(ColliderBuilder::ball(0.2).user_data(0), Some(robot));
    // A segment from (2, −1) to (2, 1): neither cuboid nor ball, cast by parry itself.
    let seg = ColliderBuilder::segment(Vector::new(2.0, -1.0), Vector::new(2.0, 1.0));
    s.insert_collider(seg.user_data(1), None);
    s.detect_collisions(&(), &());
    let without = s.query_pipeline_with_filter(QueryFilter::default().exclude_rigid_body(robot));
    let c = Caster::new(&without, Vector::ZERO);
    assert_eq!(c.len(), 1);
    let hit = c.cast(Vector::new(1.0, 0.0), 30.0).unwrap();
    assert_eq!(hit.entity, 1);
    assert!((hit.toi - 2.0).abs() < 1e-6);
    let all = caster(&s, Vector::ZERO);
    assert_eq!(all.len(), 2);
    assert_eq!(all.cast(Vector::new(1.0, 0.0), 30.0).unwrap().toi, 0.0);
    // A filter's predicate leaves colliders out as it does for rapier's casts.
    let only = |_: ColliderHandle, c: &Collider| c.user_data == 0;
    let pred = s.query_pipeline_with_filter(QueryFilter::default().predicate(&only));
    assert_eq!(Caster::new(&pred, Vector::new(1.0, 0.0)).len(), 1);
    let empty = PhysicsWorld::new();
    assert!(caster(&empty, Vector::ZERO).is_empty());
}
