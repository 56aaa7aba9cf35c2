//! The walking person: it never enters a wall, reaches way-points in both rooms,
//! pauses, is reproducible, and walks over robot-only obstacles that stop the robot.

use animat_world::geometry::point_rectangle_distance;
use animat_world::{ArenaConfig, PersonMode, World, WorldOptions};

/// Two 4 × 5 m rooms joined by a 1 m door (y in [3, 4]), a pillar in the west room.
const TWO_ROOMS: &str = r##"
[arena]
size = [8.0, 5.0]
[[walls]]
from = [4.0, 0.0]
to = [4.0, 3.0]
[[walls]]
from = [4.0, 4.0]
to = [4.0, 5.0]
[[landmarks]]
kind = "pillar"
at = [2.0, 2.0]
radius = 0.3
color = "#d02020"
[robot]
start = [0.5, 0.5, 0.0]
"##;

fn world(text: &str, seed: u64) -> World {
    let cfg = ArenaConfig::from_toml(text).unwrap();
    World::new(cfg, WorldOptions { seed, dt: 0.05 }).unwrap()
}

/// Distance from the person's surface to the nearest obstacle that stops it.
fn clearance(w: &World) -> f64 {
    let [x, y, _] = w.person_pose().unwrap();
    let cfg = w.config();
    let r = cfg.person.as_ref().unwrap().radius;
    let [sx, sy] = cfg.arena.size;
    let mut d = x.min(y).min(sx - x).min(sy - y);
    for wall in cfg.walls.iter().chain(w.added_obstacles()) {
        if wall.blocks == animat_world::Blocks::All {
            let half = wall.thickness / 2.0;
            d = d.min(point_rectangle_distance([x, y], wall.from, wall.to, half));
        }
    }
    for l in &cfg.landmarks {
        d = d.min((x - l.at[0]).hypot(y - l.at[1]) - l.radius);
    }
    d - r
}

#[test]
fn the_person_walks_both_rooms_for_twenty_thousand_steps_without_entering_a_wall() {
    let mut w = world(&format!("{TWO_ROOMS}[person]\nstart = [6.0, 1.5]\n"), 3);
    let (mut crossings, mut pauses, mut moving) = (0, 0, 0);
    let (mut east, mut was_pausing) = (true, false);
    let mut last = w.person_pose().unwrap();
    // The robot sits in the south-west corner, where some way-points fall: the person
    // must walk around it or give such a goal up, never dither next to it.
    let (mut goal, mut since_goal, mut longest) = (None, 0, 0);
    for k in 0..20_000 {
        w.step(0.0, 0.0).unwrap();
        let g = w.person().unwrap().path().last().copied();
        since_goal = if g != goal { 0 } else { since_goal + 1 };
        longest = longest.max(since_goal);
        goal = g;
        let c = clearance(&w);
        assert!(
            c >= -1e-9,
            "step {k}: the person is {c} m inside an obstacle"
        );
        let p = w.person_pose().unwrap();
        let stride = (p[0] - last[0]).hypot(p[1] - last[1]);
        assert!(
            stride <= 1.5 * 1.0 * 0.05 + 1e-9,
            "step {k}: stride {stride}"
        );
        moving += w.person_moving() as usize;
        if (p[0] > 4.0) != east {
            east = p[0] > 4.0;
            crossings += 1;
        }
        let pausing = w.person().unwrap().pausing();
        pauses += (pausing && !was_pausing) as usize;
        was_pausing = pausing;
        last = p;
    }
    assert!(crossings >= 6, "only {crossings} crossings of the door");
    assert!(longest < 1200, "{longest} steps on one goal");
    assert!(pauses >= 10, "only {pauses} pauses");
    let f = moving as f64 / 20_000.0;
    assert!(f > 0.3 && f < 0.98, "moving {f} of the time");
}

#[test]
fn the_walking_speed_is_near_the_configured_speed() {
    let text = format!("{TWO_ROOMS}[person]\nstart = [6.0, 1.5]\npause_probability = 0.0\n");
    let mut w = world(&text, 5);
    let mut last = w.person_pose().unwrap();
    let (mut dist, mut n) = (0.0, 0);
    for _ in 0..4000 {
        w.step(0.0, 0.0).unwrap();
        let p = w.person_pose().unwrap();
        assert!(w.person_moving(), "never still without pauses");
        dist += (p[0] - last[0]).hypot(p[1] - last[1]);
        n += 1;
        last = p;
    }
    let v = dist / (n as f64 * 0.05);
    assert!(v > 0.85 && v < 1.1, "mean speed {v} m/s");
}

#[test]
fn pauses_last_the_configured_time() {
    let text = format!(
        "{TWO_ROOMS}[person]\nstart = [6.0, 1.5]\npause_probability = 1.0\npause_seconds = [2.0, 2.0]\n"
    );
    let mut w = world(&text, 1);
    let (mut still, mut stretches) = (0, Vec::new());
    for _ in 0..6000 {
        w.step(0.0, 0.0).unwrap();
        if w.person_moving() {
            if still > 0 {
                stretches.push(still);
            }
            still = 0;
        } else {
            still += 1;
        }
    }
    assert!(stretches.len() >= 5, "pauses: {stretches:?}");
    // A 2 s pause at dt = 0.05 s is 40 still steps, plus the step choosing the next goal.
    assert!(
        stretches.iter().all(|&s| (40..=42).contains(&s)),
        "{stretches:?}"
    );
}

#[test]
fn the_same_seed_gives_the_same_trajectory_bits() {
    let text = format!("{TWO_ROOMS}[person]\nstart = [6.0, 1.5]\n");
    let run = |seed| {
        let mut w = world(&text, seed);
        let mut bits = Vec::new();
        for _ in 0..3000 {
            w.step(0.3, 0.2).unwrap();
            bits.extend(w.person_pose().unwrap().map(f64::to_bits));
            bits.extend(w.pose().map(f64::to_bits));
        }
        bits
    };
    assert_eq!(run(11), run(11));
    assert_ne!(run(11), run(12));
}

/// A 6 × 3 m room cut in two by a sofa (x in [2.7, 3.3]) that stops only the robot.
const SOFA: &str = r#"
[arena]
size = [6.0, 3.0]
[[walls]]
from = [3.0, 0.0]
to = [3.0, 3.0]
thickness = 0.6
height = 0.45
blocks = "robot"
[robot]
start = [1.0, 1.0, 0.0]
[person]
start = [1.0, 2.4]
mode = "scripted"
points = [[5.0, 1.5], [1.0, 2.4]]
"#;

#[test]
fn a_robot_only_obstacle_stops_the_robot_but_not_the_person() {
    let mut w = world(SOFA, 0);
    let (mut east, mut on_sofa, mut back_west) = (false, false, false);
    for k in 0..2000 {
        w.step(0.5, 0.0).unwrap();
        let [x, _, _] = w.pose();
        assert!(
            x <= 2.7 - 0.15 + 0.005,
            "step {k}: the robot at x = {x} crossed the sofa"
        );
        let [px, _, _] = w.person_pose().unwrap();
        on_sofa |= (px - 3.0).abs() < 0.3;
        east |= px > 4.5;
        back_west |= east && px < 1.5;
    }
    assert!(
        on_sofa && east && back_west,
        "the person crosses the sofa both ways"
    );
    assert!(w.pose()[0] > 2.5, "the robot reached the sofa");
}

#[test]
fn a_wall_for_everyone_makes_the_scripted_point_unreachable() {
    let text = SOFA.replace("blocks = \"robot\"\n", "");
    let e = ArenaConfig::from_toml(&text)
        .and_then(|c| World::new(c, WorldOptions::default()))
        .err()
        .expect("the east half cannot be reached");
    assert_eq!(e.field, "person.points[0]", "{e}");
}

#[test]
fn modes_can_be_changed_at_run_time() {
    let mut w = world(&format!("{TWO_ROOMS}[person]\nstart = [6.0, 1.5]\n"), 2);
    w.set_person_target(1.0, 4.0).unwrap();
    for _ in 0..400 {
        w.step(0.0, 0.0).unwrap();
    }
    let p = w.person_pose().unwrap();
    assert!(
        (p[0] - 1.0).hypot(p[1] - 4.0) < 1e-9,
        "arrived at the target: {p:?}"
    );
    assert!(!w.person_moving());
    w.set_person_stand(6.5, 2.5).unwrap();
    w.step(0.0, 0.0).unwrap();
    assert_eq!(&w.person_pose().unwrap()[..2], &[6.5, 2.5]);
    let e = w.set_person_stand(4.0, 1.0).unwrap_err();
    assert_eq!(e.field, "x, y", "{e}");
    let e = w.set_person_target(4.0, 1.0).unwrap_err();
    assert_eq!(e.field, "x, y", "{e}");
    w.set_person_mode(PersonMode::Scripted {
        points: vec![[7.0, 4.0], [5.0, 1.0]],
        looped: false,
        next: 0,
    })
    .unwrap();
    for _ in 0..600 {
        w.step(0.0, 0.0).unwrap();
    }
    let p = w.person_pose().unwrap();
    assert!(
        (p[0] - 5.0).hypot(p[1] - 1.0) < 1e-9,
        "script ended at its last point: {p:?}"
    );
    assert_eq!(w.person().unwrap().mode(), &PersonMode::Stand);
}

#[test]
fn the_person_stands_beside_the_end_of_a_thick_wall() {
    // A 0.5 m block (a Tartarus module): its cuboid ends at x = 2.0; a capsule round its
    // segment reached 0.25 m further and refused the free module beside it.
    let text = r##"
[arena]
size = [4.0, 4.0]
[[walls]]
from = [2.0, 2.0]
to = [2.5, 2.0]
thickness = 0.5
[robot]
start = [0.5, 0.5, 0.0]
[person]
start = [1.75, 2.0]
mode = "stand"
radius = 0.15
"##;
    let mut w = world(text, 0);
    w.set_person_stand(1.75, 2.0).unwrap();
    let e = w.set_person_stand(1.9, 2.0).unwrap_err();
    assert_eq!(e.field, "x, y", "{e}");
}

#[test]
fn a_world_without_a_person_has_none() {
    let mut w = world(TWO_ROOMS, 0);
    assert!(w.person_pose().is_none() && !w.person_moving());
    let e = w.set_person_target(1.0, 1.0).unwrap_err();
    assert_eq!(e.field, "person");
}

#[test]
fn the_robot_sees_the_person_in_its_colour_and_cannot_walk_through_it() {
    let text = "[arena]\nsize = [6.0, 3.0]\n[robot]\nstart = [1.0, 1.5, 0.0]\n\
                [person]\nstart = [2.5, 1.5]\nmode = \"stand\"\ncolor = \"#ff00ff\"\n";
    let mut w = world(text, 0);
    let p = w.sense(animat_world::SenseRequest::default());
    let pano = p.panorama.unwrap();
    let j = pano.columns / 2;
    assert_eq!(pano.hit[j], w.person_entity().unwrap() as i32);
    assert!(
        (pano.depth[j] - 1.25).abs() < 1e-3,
        "depth {}",
        pano.depth[j]
    );
    let i = pano.rows / 2;
    let k = (i * pano.columns + j) * 3;
    assert_eq!(&pano.pixels[k..k + 3], &[255, 0, 255]);
    for _ in 0..200 {
        w.step(0.5, 0.0).unwrap();
    }
    let x = w.pose()[0];
    assert!(
        x <= 2.5 - 0.25 - 0.15 + 0.005,
        "the robot at x = {x} went into the person"
    );
    assert!(w.sense(animat_world::SenseRequest::default()).bump);
    assert_eq!(
        &w.person_pose().unwrap()[..2],
        &[2.5, 1.5],
        "it is not pushed"
    );
    // The metric grid ignores the person, who moves: its cell is free for the robot.
    let grid = w.free_grid(0.05).unwrap();
    assert!(grid.free_at([2.5, 1.5]));
    assert!(
        !w.is_free(2.5, 1.5),
        "but the robot cannot be put there now"
    );
}

#[test]
fn ray_casts_follow_the_walking_person_and_so_does_the_ceiling_camera() {
    let text = "[arena]\nsize = [6.0, 3.0]\n[robot]\nstart = [1.0, 1.5, 0.0]\n\
                [person]\nstart = [3.0, 0.5]\nmode = \"scripted\"\n\
                points = [[3.0, 2.5], [3.0, 0.5]]\npause_probability = 0.0\n\
                [ceiling_camera]\nrotation = 30.0\n";
    let mut w = world(text, 0);
    let id = w.person_entity().unwrap();
    for k in 0..600 {
        w.step(0.0, 0.0).unwrap();
        let [px, py, _] = w.person_pose().unwrap();
        let (dx, dy) = (px - 1.0, py - 1.5);
        let d = dx.hypot(dy);
        let seen = w.with_query(|qp| {
            let ray = rapier2d::prelude::Ray::new(
                rapier2d::prelude::Vector::new(1.0, 1.5),
                rapier2d::prelude::Vector::new((dx / d) as f32, (dy / d) as f32),
            );
            qp.cast_ray(&ray, 10.0, true)
                .map(|(h, toi)| (qp.colliders[h].user_data as usize, toi))
        });
        let (hit, toi) = seen.expect("the ray hits something");
        assert_eq!(hit, id, "step {k}");
        assert!(
            (toi as f64 - (d - 0.25)).abs() < 1e-3,
            "step {k}: toi {toi}, d {d}"
        );
        let c = w
            .sense(animat_world::SenseRequest {
                camera: false,
                landmarks: false,
                range: false,
            })
            .ceiling
            .unwrap();
        let want = w.ceiling_camera().unwrap().project([px, py]);
        assert_eq!(c.person, Some([want[0] as f32, want[1] as f32]), "step {k}");
    }
}
