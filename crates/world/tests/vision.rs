//! Closed-form checks of the ray-cast camera and the landmark sensor.

use animat_world::{ArenaConfig, Rgb, SenseRequest, World, WorldOptions, NO_HIT};

const RED: [u8; 3] = [0xd0, 0x20, 0x20];
const GREEN: [u8; 3] = [0x20, 0xc0, 0x20];
const BLUE: [u8; 3] = [0x20, 0x40, 0xd0];
const YELLOW: [u8; 3] = [0xe0, 0xd0, 0x20];

/// A 4 × 4 m room whose four sides are covered by full-size cards of distinct colours:
/// landmark 0 on y = 0 (red), 1 on x = 4 (green), 2 on y = 4 (blue), 3 on x = 0 (yellow).
fn square_room(extra: &str) -> World {
    let text = format!(
        r##"
[arena]
name = "square"
size = [4.0, 4.0]
wall_height = 1.0
floor_color = "#402010"
sky_color = "#a0c0e0"

[[landmarks]]
kind = "card"
at = [2.0, 0.0]
width = 4.0
bottom = 0.0
height = 1.0
color = "#d02020"

[[landmarks]]
kind = "card"
at = [4.0, 2.0]
width = 4.0
bottom = 0.0
height = 1.0
color = "#20c020"

[[landmarks]]
kind = "card"
at = [2.0, 4.0]
width = 4.0
bottom = 0.0
height = 1.0
color = "#2040d0"

[[landmarks]]
kind = "card"
at = [0.0, 2.0]
width = 4.0
bottom = 0.0
height = 1.0
color = "#e0d020"
{extra}
[robot]
start = [2.0, 2.0, 0.0]
"##
    );
    let cfg = ArenaConfig::from_toml(&text).expect("test arena parses");
    World::new(cfg, WorldOptions::default()).expect("test world builds")
}

/// Distance from (x, y) along angle `a` to the boundary of [0, w] × [0, h], and which side.
fn to_box(x: f64, y: f64, a: f64, w: f64, h: f64) -> (f64, usize) {
    let (dx, dy) = (a.cos(), a.sin());
    let mut best = (f64::INFINITY, 0);
    let cands = [
        (if dy < 0.0 { -y / dy } else { f64::INFINITY }, 0),
        (
            if dx > 0.0 {
                (w - x) / dx
            } else {
                f64::INFINITY
            },
            1,
        ),
        (
            if dy > 0.0 {
                (h - y) / dy
            } else {
                f64::INFINITY
            },
            2,
        ),
        (if dx < 0.0 { -x / dx } else { f64::INFINITY }, 3),
    ];
    for c in cands {
        if c.0 < best.0 {
            best = c;
        }
    }
    best
}

fn azimuth(j: usize, cols: usize) -> f64 {
    let fov = std::f64::consts::TAU;
    fov / 2.0 - (j as f64 + 0.5) * fov / cols as f64
}

fn pixel(p: &animat_world::Panorama, i: usize, j: usize) -> [u8; 3] {
    let k = (i * p.columns + j) * 3;
    [p.pixels[k], p.pixels[k + 1], p.pixels[k + 2]]
}

#[test]
fn depth_matches_the_analytic_distance_at_several_poses() {
    let mut w = square_room("");
    for &(x, y, h) in &[
        (2.0, 2.0, 0.0),
        (1.0, 3.0, 0.7),
        (3.2, 0.9, -2.0),
        (0.6, 0.5, 3.0),
    ] {
        w.teleport(x, y, h).unwrap();
        let p = w.render();
        assert_eq!(p.depth.len(), 360);
        for j in 0..p.columns {
            let (d, _) = to_box(x, y, h + azimuth(j, p.columns), 4.0, 4.0);
            assert!(
                (p.depth[j] as f64 - d).abs() < 1e-3,
                "pose ({x},{y},{h}) column {j}: depth {} vs {d}",
                p.depth[j]
            );
        }
    }
}

#[test]
fn each_wall_colour_appears_where_it_should() {
    let mut w = square_room("");
    let colours = [RED, GREEN, BLUE, YELLOW];
    for &(x, y, h) in &[(2.0, 2.0, 0.0), (1.2, 2.9, 1.3)] {
        w.teleport(x, y, h).unwrap();
        let p = w.render();
        let horizon = p.rows / 2; // just below the horizon: always on the wall here
        for j in 0..p.columns {
            let (d, side) = to_box(x, y, h + azimuth(j, p.columns), 4.0, 4.0);
            // Skip columns within a millimetre of a corner, where either side is right.
            let (_, side2) = to_box(x, y, h + azimuth(j, p.columns) + 1e-4, 4.0, 4.0);
            if side != side2 || d < 0.0 {
                continue;
            }
            assert_eq!(
                pixel(&p, horizon, j),
                colours[side],
                "column {j} at ({x},{y},{h})"
            );
            assert_eq!(p.hit[j], side as i32, "hit id is the card's landmark id");
        }
    }
}

#[test]
fn rows_split_into_sky_wall_and_floor_by_elevation() {
    let w = square_room("");
    let p = w.render();
    let (rows, vfov, cam_h) = (p.rows, 60f64.to_radians(), 0.3);
    let j = p.columns / 2 - 1; // looks (almost) straight ahead: +x, wall at 2 m
    let d = p.depth[j] as f64;
    for i in 0..rows {
        let e = vfov / 2.0 - (i as f64 + 0.5) * vfov / rows as f64;
        let z = cam_h + d * e.tan();
        let expected = if z > 1.0 {
            Rgb::parse("#a0c0e0").unwrap().0
        } else if z < 0.0 {
            Rgb::parse("#402010").unwrap().0
        } else {
            GREEN
        };
        assert_eq!(pixel(&p, i, j), expected, "row {i} (z = {z:.3})");
    }
}

#[test]
fn middle_column_looks_ahead_and_left_is_left() {
    let mut w = square_room("");
    w.teleport(2.0, 2.0, 0.0).unwrap();
    let p = w.render();
    let h = p.rows / 2;
    // Ahead (+x) is green; the robot's left (+y) is blue and shows in the image's left half.
    assert_eq!(pixel(&p, h, p.columns / 2), GREEN);
    assert_eq!(pixel(&p, h, p.columns / 4), BLUE);
    assert_eq!(pixel(&p, h, 3 * p.columns / 4), RED);
}

#[test]
fn a_pillar_occludes_what_lies_behind_it() {
    let pillar = r##"
[[landmarks]]
kind = "pillar"
at = [3.0, 2.0]
radius = 0.2
color = "#ffffff"
"##;
    let mut w = square_room(pillar);
    w.teleport(1.0, 2.0, 0.0).unwrap();
    let p = w.render();
    let h = p.rows / 2;
    for j in 0..p.columns {
        let a = azimuth(j, p.columns);
        // Closed form: distance to the disc of radius 0.2 centred 2 m ahead, if the ray meets it.
        let b = 4.0 * a.cos();
        let disc = b * b - 4.0 * (4.0 - 0.04);
        let miss = 2.0 * a.sin().abs() - 0.2; // the ray's closest approach minus the radius
        if miss.abs() < 1e-3 {
            continue; // grazing rays could go either way in f32
        }
        if a.cos() > 0.0 && disc > 0.0 {
            let t = (b - disc.sqrt()) / 2.0;
            assert!((p.depth[j] as f64 - t).abs() < 1e-3, "column {j}");
            assert_eq!(p.hit[j], 4, "the pillar (landmark 4) is hit");
            assert_eq!(pixel(&p, h, j), [255, 255, 255]);
        } else {
            assert_ne!(p.hit[j], 4);
        }
    }
    // The card behind the pillar is hidden from the landmark sensor; the others are seen.
    let percept = w.sense(SenseRequest::default());
    let ids: Vec<u32> = percept.landmarks.iter().map(|l| l.id).collect();
    assert!(ids.contains(&4));
    assert!(
        !ids.contains(&1),
        "the green card's centre is behind the pillar: {ids:?}"
    );
    assert!(ids.contains(&0) && ids.contains(&2) && ids.contains(&3));
}

#[test]
fn landmark_sensor_reports_azimuth_and_distance() {
    let pillar = r##"
[[landmarks]]
kind = "pillar"
at = [3.0, 3.0]
radius = 0.1
color = "#ffffff"
"##;
    let mut w = square_room(pillar);
    w.teleport(1.0, 1.0, 0.5).unwrap();
    let p = w.sense(SenseRequest::default());
    let l = p
        .landmarks
        .iter()
        .find(|l| l.id == 4)
        .expect("pillar in sight");
    let expected_az = (std::f64::consts::FRAC_PI_4 - 0.5) as f32;
    assert!((l.azimuth - expected_az).abs() < 1e-5);
    assert!((l.distance - 8f32.sqrt()).abs() < 1e-5);
    // The yellow card's centre (0, 2) seen from (1, 1): azimuth 135° − heading.
    let y = p
        .landmarks
        .iter()
        .find(|l| l.id == 3)
        .expect("card in sight");
    assert!((y.azimuth as f64 - (3.0 * std::f64::consts::FRAC_PI_4 - 0.5)).abs() < 1e-5);
}

#[test]
fn out_of_range_columns_see_nothing() {
    let text = r##"
[arena]
size = [20.0, 4.0]
[robot]
start = [2.0, 2.0, 0.0]
camera = { columns = 8, rows = 4, fov = 90.0, vfov = 40.0, height = 0.3, range = 5.0 }
"##;
    let w = World::new(
        ArenaConfig::from_toml(text).unwrap(),
        WorldOptions::default(),
    )
    .unwrap();
    let p = w.render();
    // Ahead, the far wall is 18 m away: beyond the 5 m range.
    assert!(p.depth[3].is_infinite() && p.hit[3] == NO_HIT);
    assert!(p.depth[4].is_infinite());
}

#[test]
fn glyphs_read_the_right_way_round_on_every_face() {
    // An "L" (its bar on the left, its foot at the bottom) on the outer wall y = 0 and on
    // both faces of an interior wall: seen face-on, the bar is on the image's left.
    let text = r##"
[arena]
size = [6.0, 4.0]
wall_height = 1.0

[[walls]]
from = [3.0, 1.0]
to = [3.0, 3.0]
color = "#000000"
pattern = "glyph"
glyph = "L"
color2 = "#ffffff"

[[landmarks]]
kind = "card"
at = [1.5, 0.0]
width = 1.0
bottom = 0.0
height = 1.0
color = "#000000"
pattern = "glyph"
glyph = "L"
color2 = "#ffffff"

[robot]
start = [1.5, 2.0, -90.0]
camera = { columns = 720, rows = 96, fov = 90.0, vfov = 60.0, height = 0.5, range = 20.0 }
"##;
    let mut w = World::new(
        ArenaConfig::from_toml(text).unwrap(),
        WorldOptions::default(),
    )
    .unwrap();
    for (x, y, h) in [
        (1.5, 1.0, -std::f64::consts::FRAC_PI_2),
        (1.8, 2.0, 0.0),
        (4.2, 2.0, std::f64::consts::PI),
    ] {
        w.teleport(x, y, h).unwrap();
        let p = w.render();
        // White columns in the upper half of the glyph (only the bar is there).
        let row = p.rows / 2 - p.rows / 10;
        let white: Vec<usize> = (0..p.columns)
            .filter(|&j| pixel(&p, row, j) == [255, 255, 255])
            .collect();
        assert!(!white.is_empty(), "pose ({x},{y},{h}): glyph not seen");
        let bar = white.iter().sum::<usize>() as f64 / white.len() as f64;
        // Near the foot, the ink spans to the right of the bar.
        let foot_row = (p.rows / 2..p.rows).rev().find(|&i| {
            (0..p.columns)
                .filter(|&j| pixel(&p, i, j) == [255, 255, 255])
                .count()
                > white.len() * 2
        });
        let foot_row = foot_row.expect("the foot of the L is seen");
        let foot: Vec<usize> = (0..p.columns)
            .filter(|&j| pixel(&p, foot_row, j) == [255, 255, 255])
            .collect();
        let foot_mid = foot.iter().sum::<usize>() as f64 / foot.len() as f64;
        assert!(
            foot_mid > bar,
            "pose ({x},{y},{h}): the L is mirrored (bar at {bar}, foot centre at {foot_mid})"
        );
    }
}
