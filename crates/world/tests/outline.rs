//! Polygon outlines: an L-shaped room parses, its wall is seen and collides where its
//! edges are, and its cut-off quadrant is not free space; a room sealed by walls is not
//! free either.

use animat_world::metrics::coverage;
use animat_world::{ArenaConfig, EntityKind, World, WorldOptions};

/// A 4 × 4 m frame whose room is an L: the quadrant x > 2, y > 2 is cut off.
const L_ROOM: &str = r##"
[arena]
size = [4.0, 4.0]
outline = [[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [2.0, 2.0], [2.0, 4.0], [0.0, 4.0]]

[[landmarks]]
kind = "card"
at = [3.0, 2.0]
width = 0.4
color = "#ff0000"

[robot]
start = [1.0, 1.0, 0.0]
"##;

fn world(text: &str) -> World {
    let cfg = ArenaConfig::from_toml(text).unwrap_or_else(|e| panic!("{e}"));
    World::new(cfg, WorldOptions { seed: 0, dt: 0.05 }).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_cut_quadrant_is_not_free_and_the_arms_are() {
    let w = world(L_ROOM);
    assert!(w.is_free(1.0, 3.0));
    assert!(w.is_free(3.0, 1.0));
    assert!(!w.is_free(3.0, 3.0), "outside the outline");
    // The free area: the L's two 3.7 × 1.7 m arms (the walls less the robot's radius,
    // 0.15 m) overlapping in a 1.7 m square: 9.69 m², not the frame's 13.69 m².
    let g = w.free_grid(0.05).unwrap();
    let area = g.free.iter().filter(|&&f| f).count() as f64 * 0.05 * 0.05;
    assert!((area - 9.69).abs() < 0.1, "{area}");
    // A walk over the lower arm alone covers its share of the L, 6.29 / 9.69 ≈ 0.65
    // (0.46 if the cut quadrant counted).
    let path: Vec<[f64; 2]> = (0..7)
        .flat_map(|row| (0..75).map(move |i| [0.15 + 0.05 * i as f64, 0.25 + 0.25 * row as f64]))
        .collect();
    let c = coverage(&g, &path, 0.15);
    assert!((c - 0.65).abs() < 0.04, "{c}");
}

#[test]
fn the_robot_stops_at_the_outline_wall() {
    let mut w = world(L_ROOM);
    // From (3, 1), heading north into the edge y = 2 (x from 2 to 4).
    w.teleport(3.0, 1.0, std::f64::consts::FRAC_PI_2).unwrap();
    for _ in 0..200 {
        w.step(0.3, 0.0).unwrap();
    }
    let [_, y, _] = w.pose();
    assert!((y - (2.0 - 0.15)).abs() < 0.01, "stopped at y = {y}");
}

#[test]
fn the_camera_sees_the_outline_wall_and_its_card() {
    let mut w = world(L_ROOM);
    w.teleport(3.0, 1.0, std::f64::consts::FRAC_PI_2).unwrap();
    let pano = w.render();
    let cam = w.camera();
    let ahead = (0..pano.columns)
        .min_by(|&a, &b| {
            let (x, y) = (cam.column_azimuth(a).abs(), cam.column_azimuth(b).abs());
            x.total_cmp(&y)
        })
        .unwrap();
    assert!(
        (pano.depth[ahead] - 1.0).abs() < 0.02,
        "{}",
        pano.depth[ahead]
    );
    // Straight ahead is the card on the edge y = 2 (entity 0); behind is the outline's
    // edge y = 0 (an outer-wall entity), 1 m away.
    assert_eq!(pano.hit[ahead], 0);
    let behind = (0..pano.columns)
        .min_by(|&a, &b| {
            let (x, y) = (cam.column_azimuth(a).abs(), cam.column_azimuth(b).abs());
            (std::f32::consts::PI - x).total_cmp(&(std::f32::consts::PI - y))
        })
        .unwrap();
    let id = pano.hit[behind] as usize;
    assert_eq!(w.scene().entities[id].kind, EntityKind::OuterWall);
    assert!(w.scene().entities[id].label.starts_with("arena.outline"));
    assert!((pano.depth[behind] - 1.0).abs() < 0.02);
}

#[test]
fn points_outside_the_outline_are_refused_by_field() {
    let err = |text: String| ArenaConfig::from_toml(&text).unwrap_err().to_string();
    let start = L_ROOM.replace("start = [1.0, 1.0, 0.0]", "start = [3.0, 3.0, 0.0]");
    assert!(err(start).contains("robot.start"));
    let pillar =
        format!("{L_ROOM}\n[[landmarks]]\nkind = \"pillar\"\nat = [3.0, 3.0]\nradius = 0.1\ncolor = \"#00ff00\"\n");
    let e = err(pillar);
    assert!(
        e.contains("landmarks[1].at") && e.contains("outside arena.outline"),
        "{e}"
    );
    let zone = format!("{L_ROOM}\n[[zones]]\nkind = \"goal\"\nat = [3.5, 3.5]\nradius = 0.2\n");
    assert!(err(zone).contains("zones[0].at"));
    // Without a start the robot starts at the frame's centre (2, 2): cut off here.
    let no_start = L_ROOM
        .replace("start = [1.0, 1.0, 0.0]", "")
        .replace(
            "[4.0, 2.0], [2.0, 2.0], [2.0, 4.0]",
            "[4.0, 1.0], [1.0, 1.0], [1.0, 4.0]",
        )
        .replace("at = [3.0, 2.0]", "at = [3.0, 1.0]");
    let e = err(no_start);
    assert!(
        e.contains("robot.start") && e.contains("give a start"),
        "{e}"
    );
}

#[test]
fn a_room_sealed_by_walls_is_not_free() {
    // A 4 × 2 m room split by a full-height wall at x = 2: only the start's half is free.
    let text = r#"
[arena]
size = [4.0, 2.0]

[[walls]]
from = [2.0, 0.0]
to = [2.0, 2.0]

[robot]
start = [1.0, 1.0, 0.0]
"#;
    let mut w = world(text);
    assert!(w.is_free(1.0, 1.0));
    assert!(!w.is_free(3.0, 1.0));
    assert!(w.teleport(3.0, 1.0, 0.0).is_err());
    assert!(w
        .geodesic_distance([1.0, 1.0], [3.0, 1.0], 0.05)
        .unwrap()
        .is_none());
}
