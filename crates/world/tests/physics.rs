//! The robot's body: walls stop it, it slides, it never ends up inside a wall.

use animat_world::{ArenaConfig, SenseRequest, World, WorldOptions};

fn room(extra: &str, start: [f64; 3]) -> World {
    let text = format!(
        "[arena]\nsize = [4.0, 3.0]\n{extra}\n[robot]\nstart = [{}, {}, {}]\nradius = 0.15\nmax_speed = 0.5\n",
        start[0], start[1], start[2]
    );
    World::new(
        ArenaConfig::from_toml(&text).unwrap(),
        WorldOptions::default(),
    )
    .unwrap()
}

#[test]
fn pushed_into_a_wall_for_ten_thousand_steps_it_stays_outside() {
    let mut w = room("", [1.0, 1.5, 180.0]);
    for k in 0..10_000 {
        w.step(0.5, 0.0).unwrap();
        let [x, _, _] = w.pose();
        assert!(
            x >= 0.15 - 0.005,
            "step {k}: centre at x = {x} is inside the wall"
        );
    }
    let [x, y, _] = w.pose();
    assert!(
        (x - 0.15).abs() < 0.01,
        "it rests against the wall: x = {x}"
    );
    assert!(
        (y - 1.5).abs() < 1e-3,
        "pushing straight in does not slide it: y = {y}"
    );
}

#[test]
fn pushed_into_an_interior_wall_it_stays_out() {
    let wall = "[[walls]]\nfrom = [2.0, 0.0]\nto = [2.0, 2.0]\nthickness = 0.1\n";
    let mut w = room(wall, [1.0, 1.0, 0.0]);
    for k in 0..10_000 {
        // Wobble the heading so it hits at varying angles.
        let turn = if (k / 200) % 2 == 0 { 0.4 } else { -0.4 };
        w.step(0.5, turn).unwrap();
        let [x, y, _] = w.pose();
        if y < 2.0 {
            assert!(
                x <= 2.0 - 0.05 - 0.15 + 0.005 || x >= 2.0 + 0.05 + 0.15 - 0.005,
                "step {k}: ({x}, {y}) in the wall"
            );
        }
    }
}

#[test]
fn it_slides_along_a_wall_when_pushed_at_an_angle() {
    let mut w = room("", [1.0, 1.0, 135.0]);
    for _ in 0..200 {
        w.step(0.5, 0.0).unwrap();
    }
    let [x, y, _] = w.pose();
    assert!((0.145..0.2).contains(&x), "against the wall: x = {x}");
    assert!(y > 1.6, "slid up along the wall: y = {y}");
    assert!(w.sense(SenseRequest::default()).bump, "touching the wall");
}

#[test]
fn commands_are_clamped_to_the_limits() {
    let mut w = room("", [2.0, 1.5, 0.0]);
    w.step(10.0, -100.0).unwrap();
    assert_eq!(w.last_command(), [0.5, -std::f64::consts::PI]);
    assert!(w.step(f64::NAN, 0.0).is_err());
    assert!(w.step(0.0, f64::INFINITY).is_err());
}

#[test]
fn free_motion_is_exact() {
    let mut w = room("", [1.0, 1.5, 0.0]);
    for _ in 0..20 {
        w.step(0.2, 0.0).unwrap();
    }
    let [x, y, h] = w.pose();
    assert!(
        (x - 1.2).abs() < 1e-4 && (y - 1.5).abs() < 1e-5 && h.abs() < 1e-6,
        "({x}, {y}, {h})"
    );
    let mut w = room("", [2.0, 1.5, 0.0]);
    for _ in 0..20 {
        w.step(0.0, 1.0).unwrap();
    }
    assert!((w.pose()[2] - 1.0).abs() < 1e-4);
}

#[test]
fn zero_noise_odometry_equals_the_true_pose() {
    let wall = "[[walls]]\nfrom = [2.0, 0.0]\nto = [2.0, 2.0]\n";
    let mut w = room(wall, [1.0, 1.0, 0.3]);
    for k in 0..3000 {
        let turn = ((k as f64) * 0.013).sin() * 2.0;
        w.step(0.4, turn).unwrap();
    }
    let (o, p) = (w.odometry().pose, w.pose());
    assert!(
        (o[0] - p[0]).abs() < 1e-6 && (o[1] - p[1]).abs() < 1e-6,
        "odometry {o:?} vs {p:?}"
    );
    assert!(animat_world::geometry::wrap_angle(o[2] - p[2]).abs() < 1e-6);
}

#[test]
fn noisy_odometry_drifts_but_same_seed_same_drift() {
    let text = "[arena]\nsize = [4.0, 3.0]\n[robot]\nstart = [1.0, 1.0, 0.0]\nnoise = { odometry_distance = 0.05, odometry_turn = 0.05 }\n";
    let make = |seed| {
        World::new(
            ArenaConfig::from_toml(text).unwrap(),
            WorldOptions { seed, dt: 0.05 },
        )
        .unwrap()
    };
    let drive = |w: &mut World| {
        for k in 0..1000 {
            w.step(0.3, ((k as f64) * 0.02).cos()).unwrap();
        }
        w.odometry().pose
    };
    let (mut a, mut b, mut c) = (make(1), make(1), make(2));
    let (pa, pb, pc) = (drive(&mut a), drive(&mut b), drive(&mut c));
    assert_eq!(pa, pb);
    assert_ne!(pa, pc);
    let truth = a.pose();
    assert!((pa[0] - truth[0]).hypot(pa[1] - truth[1]) > 1e-3);
}

#[test]
fn teleport_refuses_walls_and_is_seen_by_the_sensors() {
    let mut w = room("", [1.0, 1.0, 0.0]);
    assert!(w.teleport(0.05, 1.0, 0.0).is_err());
    assert!(w.teleport(5.0, 1.0, 0.0).is_err());
    w.teleport(3.0, 2.0, 1.0).unwrap();
    assert_eq!(w.pose()[0] as f32, 3.0);
    let p = w.sense(SenseRequest::default());
    // The IR ray straight ahead (heading 1 rad) sees the wall y = 3 at (3 - 2)/sin(1) − 0.15.
    let ahead = p.range[0].values[0] as f64;
    let expected = (1.0 / 1f64.sin() - 0.15).min(0.5);
    assert!((ahead - expected).abs() < 1e-3, "{ahead} vs {expected}");
}
