//! No setting the arena file accepts lets the robot leave the free space: at the fastest
//! speed, the longest step and the thinnest walls it neither passes through a wall nor
//! sinks into one, and the person cannot push it through one either.

use animat_world::geometry::point_rectangle_distance;
use animat_world::limits::{
    CONTACT_TOLERANCE, MAX_DT, MAX_SPEED, MAX_TURN, MIN_FEATURE, MIN_PILLAR_RADIUS,
    MIN_ROBOT_RADIUS,
};
use animat_world::rng::{stream, Stream};
use animat_world::{ArenaConfig, LandmarkKind, WallConfig, World, WorldOptions};
use rand::Rng;

fn world(text: &str, dt: f64) -> World {
    let cfg = ArenaConfig::from_toml(text).unwrap_or_else(|e| panic!("{e}"));
    World::new(cfg, WorldOptions { seed: 1, dt }).unwrap_or_else(|e| panic!("{e}"))
}

/// Distance from the robot's surface to the nearest obstacle (negative: inside it).
fn clearance(w: &World) -> f64 {
    let [x, y, _] = w.pose();
    let cfg = w.config();
    let [sx, sy] = cfg.arena.size;
    let mut d = x.min(y).min(sx - x).min(sy - y);
    for wall in cfg.walls.iter().chain(w.added_obstacles()) {
        let half = wall.thickness / 2.0;
        d = d.min(point_rectangle_distance([x, y], wall.from, wall.to, half));
    }
    for l in cfg
        .landmarks
        .iter()
        .filter(|l| l.kind == LandmarkKind::Pillar)
    {
        d = d.min((x - l.at[0]).hypot(y - l.at[1]) - l.radius);
    }
    if let (Some(p), Some(c)) = (w.person_pose(), &cfg.person) {
        d = d.min((x - p[0]).hypot(y - p[1]) - c.radius);
    }
    d - cfg.robot.radius
}

/// Drives `w` for `steps` steps with random commands up to ±1e9 (clamped to the limits),
/// checking after each that the robot is in the free space; returns the deepest
/// penetration seen (m, ≥ 0).
fn thrash(w: &mut World, steps: usize, seed: u64) -> f64 {
    let mut rng = stream(seed, Stream::Experiment);
    let mut deepest: f64 = 0.0;
    for k in 0..steps {
        let huge = |rng: &mut rand_chacha::ChaCha8Rng| {
            let s: f64 = rng.random_range(-1.0..1.0);
            if rng.random_bool(0.5) {
                s * 1e9
            } else {
                s * 2.0
            }
        };
        let (v, turn) = (huge(&mut rng), huge(&mut rng));
        w.step(v, turn).unwrap();
        let p = w.pose();
        assert!(p.iter().all(|v| v.is_finite()), "step {k}: pose {p:?}");
        let c = clearance(w);
        deepest = deepest.max(-c);
        assert!(
            c >= -CONTACT_TOLERANCE,
            "step {k}: the robot at {p:?} is {} m inside an obstacle",
            -c
        );
        assert!(w.is_free(p[0], p[1]), "step {k}: {p:?} is not free");
    }
    deepest
}

#[test]
fn the_fuzzers_case_is_refused_and_the_fastest_robot_stays_inside() {
    let text = "[arena]\nsize = [7.0, 7.0]\n[robot]\nstart = [3.5, 3.5, 0.0]\nmax_speed = 1e4\n";
    let e = ArenaConfig::from_toml(text).unwrap_err();
    assert_eq!(e.field, "robot.max_speed");
    assert!(
        e.message.contains(&format!("at most {MAX_SPEED} m/s")),
        "{e}"
    );
    let text = format!(
        "[arena]\nsize = [7.0, 7.0]\n[robot]\nstart = [3.5, 3.5, 0.0]\nmax_speed = {MAX_SPEED}\n"
    );
    let mut w = world(&text, 0.05);
    for _ in 0..3 {
        w.step(1e9, 0.3).unwrap();
        let [x, y, _] = w.pose();
        assert!(
            (0.0..=7.0).contains(&x) && (0.0..=7.0).contains(&y),
            "({x}, {y})"
        );
    }
    assert_eq!(w.last_command()[0], MAX_SPEED);
    let deepest = thrash(&mut w, 1000, 1);
    println!("deepest penetration {deepest:e} m");
}

/// A 6 × 6 m room whose walls are all as thin as allowed, with a closed box of such
/// walls around the start, pillars as thin as allowed in it, and the smallest robot at
/// the largest speed and turn rate.
fn thin_box() -> String {
    let t = MIN_FEATURE;
    let mut text = format!(
        "[arena]\nsize = [6.0, 6.0]\nwall_thickness = {t}\n[robot]\nstart = [3.0, 3.0, 10.0]\n\
         radius = {MIN_ROBOT_RADIUS}\nmax_speed = {MAX_SPEED}\nmax_turn = {MAX_TURN}\n"
    );
    let corners = [[2.0, 2.0], [4.0, 2.0], [4.0, 4.0], [2.0, 4.0]];
    for k in 0..4 {
        let (a, b) = (corners[k], corners[(k + 1) % 4]);
        text += &format!(
            "[[walls]]\nfrom = [{}, {}]\nto = [{}, {}]\nthickness = {t}\n",
            a[0], a[1], b[0], b[1]
        );
    }
    for at in [[2.5, 2.5], [3.5, 3.5], [2.5, 3.5]] {
        text += &format!(
            "[[landmarks]]\nkind = \"pillar\"\nat = [{}, {}]\nradius = {MIN_PILLAR_RADIUS}\n\
             color = \"#ff0000\"\n",
            at[0], at[1]
        );
    }
    text
}

fn in_the_box(w: &World) -> bool {
    let [x, y, _] = w.pose();
    (2.0..4.0).contains(&x) && (2.0..4.0).contains(&y)
}

#[test]
fn at_the_bounds_the_robot_never_crosses_nor_sinks_into_a_thin_wall() {
    for (dt, steps) in [(0.05, 600), (MAX_DT, 40)] {
        let mut w = world(&thin_box(), dt);
        let mut rng = stream(2, Stream::Experiment);
        for k in 0..steps {
            w.step(rng.random_range(-1e9..1e9), rng.random_range(-1e9..1e9))
                .unwrap();
            assert!(
                in_the_box(&w),
                "dt {dt}, step {k}: {:?} left the box",
                w.pose()
            );
            let c = clearance(&w);
            assert!(c >= -CONTACT_TOLERANCE, "dt {dt}, step {k}: {c}");
        }
        let deepest = thrash(&mut w, steps, 3);
        assert!(in_the_box(&w), "dt {dt}");
        println!("dt {dt}: deepest penetration {deepest:e} m");
    }
}

#[test]
fn thin_obstacles_added_at_run_time_count_too() {
    let text = format!(
        "[arena]\nsize = [6.0, 6.0]\n[robot]\nstart = [3.0, 3.0, 0.0]\nmax_speed = {MAX_SPEED}\n"
    );
    let mut w = world(&text, MAX_DT);
    let before = w.substeps(MAX_SPEED, 0.0);
    for (a, b) in [
        ([2.0, 2.0], [4.0, 2.0]),
        ([4.0, 2.0], [4.0, 4.0]),
        ([4.0, 4.0], [2.0, 4.0]),
        ([2.0, 4.0], [2.0, 2.0]),
    ] {
        let mut wall = WallConfig::segment(a, b);
        wall.thickness = MIN_FEATURE;
        w.add_obstacle(wall).unwrap();
    }
    assert!(w.substeps(MAX_SPEED, 0.0) > before);
    for k in 0..40 {
        w.step(1e9, if k % 7 == 0 { 1e9 } else { 0.1 }).unwrap();
        assert!(in_the_box(&w), "step {k}: {:?}", w.pose());
    }
    thrash(&mut w, 40, 4);
    assert!(in_the_box(&w));
}

#[test]
fn an_obstacle_on_the_robot_is_refused_and_one_touching_it_is_not() {
    let mut w = world(
        "[arena]\nsize = [6.0, 6.0]\n[robot]\nstart = [3.0, 3.0, 0.0]\n",
        0.05,
    );
    let e = w
        .add_obstacle(WallConfig::segment([3.0, 2.0], [3.0, 4.0]))
        .unwrap_err();
    assert_eq!(e.field, "obstacle", "{e}");
    let e = w
        .add_obstacle(WallConfig::rectangle([3.0, 3.0], [3.0, 3.0]))
        .unwrap_err();
    assert_eq!(e.field, "obstacle", "an obstacle around the robot: {e}");
    // Its face 1 mm from the robot's surface: accepted, and the robot rests against it.
    w.add_obstacle(WallConfig::segment([3.201, 2.0], [3.201, 4.0]))
        .unwrap();
    for _ in 0..100 {
        w.step(10.0, 0.0).unwrap();
        let p = w.pose();
        assert!(w.is_free(p[0], p[1]) && clearance(&w) >= -CONTACT_TOLERANCE);
    }
    assert!(w.pose()[0] < 3.15 + 0.001);
}

#[test]
fn the_person_cannot_push_the_robot_through_a_wall() {
    // A closed corridor 0.8 m wide of thin walls; the robot pushes itself against the
    // south one while the fastest person runs up and down the corridor past it.
    let t = MIN_FEATURE;
    for (dt, steps) in [(0.05, 1500), (MAX_DT, 100)] {
        let text = format!(
            "[arena]\nsize = [8.0, 3.0]\n\
             [[walls]]\nfrom = [0.5, 1.0]\nto = [7.5, 1.0]\nthickness = {t}\n\
             [[walls]]\nfrom = [0.5, 1.8]\nto = [7.5, 1.8]\nthickness = {t}\n\
             [[walls]]\nfrom = [0.5, 1.0]\nto = [0.5, 1.8]\nthickness = {t}\n\
             [[walls]]\nfrom = [7.5, 1.0]\nto = [7.5, 1.8]\nthickness = {t}\n\
             [robot]\nstart = [4.0, 1.2, -90.0]\nmax_speed = {MAX_SPEED}\n\
             [person]\nstart = [1.0, 1.4]\nradius = 0.1\nmode = \"scripted\"\n\
             points = [[7.0, 1.4], [1.0, 1.4]]\nspeed = 10.0\npause_probability = 0.0\n"
        );
        let mut w = world(&text, dt);
        let mut met = 0;
        for k in 0..steps {
            w.step(1e9, if k % 50 < 40 { 0.0 } else { 0.5 }).unwrap();
            let [x, y, _] = w.pose();
            let inside = y > 1.0 && y < 1.8 && x > 0.5 && x < 7.5;
            assert!(inside, "dt {dt}, step {k}: the robot left the corridor");
            let c = clearance(&w);
            assert!(c >= -CONTACT_TOLERANCE, "dt {dt}, step {k}: {c}");
            assert!(w.is_free(x, y));
            let p = w.person_pose().unwrap();
            met += ((p[0] - x).abs() < 0.5) as usize;
        }
        if dt < 0.1 {
            assert!(met > 10, "the person came by the robot {met} times");
        }
    }
}

#[test]
fn a_turn_of_several_turns_in_one_step_is_measured_whole() {
    let text = format!(
        "[arena]\nsize = [6.0, 6.0]\n[robot]\nstart = [3.0, 3.0, 0.0]\nmax_turn = {MAX_TURN}\n"
    );
    let mut w = world(&text, MAX_DT);
    // 1.8 turns in one step: rapier integrates each sub-step's 0.2 rad to within 0.1 %,
    // as it does the default robot's 0.16 rad steps.
    let rate = 1.8 * std::f64::consts::TAU;
    w.step(0.0, rate).unwrap();
    let o = w.odometry();
    assert!(
        (o.delta[2] / rate - 1.0).abs() < 1e-3,
        "odometry turned {}",
        o.delta[2]
    );
    let truth = animat_world::geometry::wrap_angle(o.delta[2]);
    assert!(
        (w.pose()[2] - truth).abs() < 1e-5,
        "{:?} vs {truth}",
        w.pose()
    );
    assert!(animat_world::geometry::wrap_angle(o.pose[2] - truth).abs() < 1e-5);
}

#[test]
fn a_start_heading_of_1e300_degrees_is_the_exact_wrap() {
    let text = "[arena]\nsize = [7.0, 7.0]\n[robot]\nstart = [3.5, 3.5, 1e300]\n";
    let mut w = world(text, 0.05);
    let exact = animat_world::geometry::degrees_to_radians(1e300);
    let h = w.pose()[2];
    assert!(h.is_finite());
    assert!((h - exact as f32 as f64).abs() < 1e-6, "{h} vs {exact}");
    w.step(0.3, 0.0).unwrap();
    let p = w.pose();
    assert!(p.iter().all(|v| v.is_finite()), "{p:?}");
    assert!((p[2] - h).abs() < 1e-6);
    let moved = (p[0] - 3.5).hypot(p[1] - 3.5);
    assert!((moved - 0.015).abs() < 1e-5, "moved {moved}");
    w.teleport(3.5, 3.5, 1e39).unwrap();
    let exact = animat_world::geometry::reduce_angle(1e39);
    assert!(
        (w.pose()[2] - exact).abs() < 1e-6,
        "{:?} vs {exact}",
        w.pose()
    );
    w.step(0.3, 0.1).unwrap();
    assert!(w.pose().iter().all(|v| v.is_finite()));
}

#[test]
fn the_fastest_robot_never_wedges_into_a_gap_narrower_than_itself() {
    // A wall across the room with a door 0.28 m wide, less than the robot's 0.3 m, and a
    // pillar 0.28 m from the wall: driven straight at the door, or thrashed about next to
    // it, the robot stops in front of it and is never left inside a wall or the pillar
    // (it goes back where it fitted when no projection gets it out of both sides).
    for dt in [0.05, MAX_DT] {
        let text = format!(
            "[arena]\nsize = [4.0, 3.0]\n\
             [[walls]]\nfrom = [2.0, 0.0]\nto = [2.0, 1.2]\n\
             [[walls]]\nfrom = [2.0, 1.48]\nto = [2.0, 3.0]\n\
             [[landmarks]]\nkind = \"pillar\"\nat = [1.53, 2.5]\nradius = 0.14\ncolor = \"#00ff00\"\n\
             [robot]\nstart = [1.0, 1.34, 0.0]\nmax_speed = {MAX_SPEED}\nmax_turn = {MAX_TURN}\n"
        );
        let mut w = world(&text, dt);
        for k in 0..200 {
            w.step(1e9, 0.0).unwrap();
            let [x, y, _] = w.pose();
            let c = clearance(&w);
            assert!(
                c >= -CONTACT_TOLERANCE,
                "dt {dt}, step {k}: {c} at ({x}, {y})"
            );
            assert!(w.is_free(x, y), "dt {dt}, step {k}: ({x}, {y})");
            assert!(x < 2.0, "dt {dt}, step {k}: through the gap to ({x}, {y})");
        }
        thrash(&mut w, 2000, 7);
    }
}

#[test]
fn a_robot_the_person_pins_against_a_wall_is_never_left_inside_it() {
    // Found by the Python property test (tests/test_world_properties.py): the person
    // walked up beside a robot against the wall, and the robot, reversing at 10 m/s into
    // the gap between them (narrower than itself), was left 5.6 mm inside the wall.
    let text = "[arena]\nsize = [6.0, 5.0]\n\
        [[walls]]\nfrom = [3.0, 0.0]\nto = [3.0, 3.0]\n\
        [[landmarks]]\nkind = \"pillar\"\nat = [1.5, 3.5]\nradius = 0.2\ncolor = \"#d02020\"\n\
        [robot]\nstart = [1.0, 1.0, 0.0]\nmax_speed = 10.0\nmax_turn = 720.0\n\
        [person]\nstart = [5.0, 4.0]\nspeed = 2.0\n[ceiling_camera]\n";
    let cfg = ArenaConfig::from_toml(text).unwrap();
    let mut w = World::new(cfg, WorldOptions { seed: 0, dt: 0.05 }).unwrap();
    let commands = [
        (0.0, 0.0),
        (0.0, 5.5),
        (0.0, -13.0),
        (1.0, 13.0),
        (0.0, 13.0),
        (0.0, 13.0),
        (0.0, 1.25),
        (0.0, 0.5),
        (0.0, -13.0),
        (-10.0, -13.0),
    ];
    for k in 0..300 {
        let (v, turn) = commands[k % commands.len()];
        w.step(v, turn).unwrap();
        let [x, y, _] = w.pose();
        let c = clearance(&w);
        assert!(c >= -CONTACT_TOLERANCE, "step {k}: {c} at ({x}, {y})");
        assert!(w.is_free(x, y), "step {k}: ({x}, {y})");
    }
}
