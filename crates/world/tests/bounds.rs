//! Every number of the arena file and of the world's calls has a bound: a value at the
//! bound is accepted, one beyond it is an error naming the field and the bound.

use animat_world::limits::*;
use animat_world::{ArenaConfig, ErrorKind, WallConfig, World, WorldOptions};

/// A valid arena touching every table; `{name}` placeholders are set by [`doc`].
const TEMPLATE: &str = r##"
[arena]
size = [{sx}, 6.0]
wall_height = {wall_height}
wall_thickness = {wall_thickness}

[[walls]]
from = [3.0, 0.0]
to = [3.0, {wall_to}]
thickness = {thickness}
height = {height}
period = {period}

[[landmarks]]
kind = "pillar"
at = [4.5, 4.5]
radius = {pillar_radius}
height = {pillar_height}
color = "#ff0000"

[[landmarks]]
kind = "card"
at = [0.0, 3.0]
width = {card_width}
bottom = {card_bottom}
color = "#00ff00"

[[zones]]
kind = "food"
at = [5.0, 1.0]
radius = {zone_radius}

[[zones]]
kind = "nest"
at = [1.0, 5.0]
size = [{zone_size}, 1.0]

[robot]
start = [1.0, 1.0, {heading}]
radius = {radius}
height = {robot_height}
max_speed = {max_speed}
max_turn = {max_turn}
camera = { columns = {columns}, rows = {rows}, fov = {fov}, vfov = {vfov}, height = {camera_height}, range = {camera_range} }

[[robot.range]]
name = "ir"
angles = [{angles}]
max_range = {max_range}

[robot.noise]
compass = {compass}
odometry_distance = {odometry_distance}
odometry_drift = {odometry_drift}
range = {range_noise}
camera = {pixel_noise}

[person]
start = [5.0, 3.0]
radius = {person_radius}
speed = {person_speed}
pause_seconds = [0.0, {pause}]

[ceiling_camera]
height = {ceiling_height}
image_size = [{image_width}, 480]
focal = {focal}
centre_offset = [{centre_offset}, 0.0]
rotation = {rotation}
noise_px = {noise_px}
"##;

const DEFAULTS: &[(&str, &str)] = &[
    ("sx", "6.0"),
    ("wall_height", "1.0"),
    ("wall_thickness", "0.1"),
    ("wall_to", "2.0"),
    ("thickness", "0.1"),
    ("height", "1.0"),
    ("period", "0.25"),
    ("pillar_radius", "0.1"),
    ("pillar_height", "1.0"),
    ("card_width", "0.5"),
    ("card_bottom", "0.2"),
    ("zone_radius", "0.3"),
    ("zone_size", "1.0"),
    ("heading", "0.0"),
    ("radius", "0.15"),
    ("robot_height", "0.3"),
    ("max_speed", "0.5"),
    ("max_turn", "180.0"),
    ("columns", "36"),
    ("rows", "8"),
    ("fov", "360.0"),
    ("vfov", "60.0"),
    ("camera_height", "0.3"),
    ("camera_range", "30.0"),
    ("angles", "0.0, 90.0"),
    ("max_range", "0.5"),
    ("compass", "0.0"),
    ("odometry_distance", "0.0"),
    ("odometry_drift", "0.0"),
    ("range_noise", "0.0"),
    ("pixel_noise", "0.0"),
    ("person_radius", "0.25"),
    ("person_speed", "1.0"),
    ("pause", "5.0"),
    ("ceiling_height", "3.0"),
    ("image_width", "640"),
    ("focal", "200.0"),
    ("centre_offset", "0.0"),
    ("rotation", "0.0"),
    ("noise_px", "0.0"),
];

fn doc(name: &str, value: &str) -> String {
    assert!(DEFAULTS.iter().any(|(n, _)| *n == name), "{name}");
    let mut text = TEMPLATE.to_string();
    for (n, default) in DEFAULTS {
        let v = if *n == name { value } else { default };
        text = text.replace(&format!("{{{n}}}"), v);
    }
    text
}

/// (placeholder, a value at the bound, a value beyond it, the field, words of the error)
#[rustfmt::skip]
const CASES: &[(&str, &str, &str, &str, &str)] = &[
    ("sx", "1000.0", "1e39", "arena.size[0]", "at most 1000 m (f32 physics), got 1e39"),
    ("wall_height", "1000.0", "1000.5", "arena.wall_height", "at most 1000 m"),
    ("wall_thickness", "0.02", "0.019", "arena.wall_thickness", "at least 0.02 m"),
    ("thickness", "0.02", "0.019", "walls[0].thickness", "at least 0.02 m"),
    ("wall_to", "0.02", "0.015", "walls[0].to", "at least 0.02 m"),
    ("height", "1000.0", "1e300", "walls[0].height", "at most 1000 m"),
    ("period", "0.001", "0.0009", "walls[0].period", "at least 0.001 m"),
    ("pillar_radius", "0.01", "0.009", "landmarks[0].radius", "at least 0.01 m"),
    ("pillar_height", "1000.0", "1e39", "landmarks[0].height", "at most 1000 m"),
    // (The card must also fit its 6 m wall: tests/cards.rs.)
    ("card_width", "6.0", "1e39", "landmarks[1].width", "at most 1000 m"),
    ("card_bottom", "0.0", "-0.1", "landmarks[1].bottom", "must not be negative"),
    ("zone_radius", "1000.0", "1001.0", "zones[0].radius", "at most 1000 m"),
    ("zone_size", "1000.0", "1e39", "zones[1].size[0]", "at most 1000 m"),
    ("heading", "1e300", "nan", "robot.start[2]", "finite"),
    ("radius", "0.02", "0.0199", "robot.radius", "at least 0.02 m"),
    ("robot_height", "1000.0", "1e39", "robot.height", "at most 1000 m"),
    ("max_speed", "10.0", "10.01", "robot.max_speed", "at most 10 m/s"),
    ("max_speed", "0.001", "0.0009", "robot.max_speed", "at least 0.001 m/s"),
    ("max_turn", "720.0", "721.0", "robot.max_turn", "at most 720 degrees/s"),
    ("max_turn", "0.1", "0.09", "robot.max_turn", "at least 0.1 degrees/s"),
    ("columns", "16384", "16385", "robot.camera.columns", "1..=16384"),
    ("rows", "4096", "4097", "robot.camera.rows", "1..=4096"),
    ("fov", "360.0", "360.5", "robot.camera.fov", "at most 360 degrees"),
    ("vfov", "179.9", "180.0", "robot.camera.vfov", "below 180 degrees"),
    ("camera_height", "1000.0", "1e39", "robot.camera.height", "at most 1000 m"),
    ("camera_range", "2000.0", "2000.5", "robot.camera.range", "at most 2000 m"),
    ("angles", "1e300, -1e300", "nan", "robot.range[0].angles[0]", "finite"),
    ("max_range", "2000.0", "1e39", "robot.range[0].max_range", "at most 2000 m"),
    ("compass", "360.0", "361.0", "robot.noise.compass", "at most 360 degrees"),
    ("odometry_distance", "10.0", "11.0", "robot.noise.odometry_distance", "at most 10"),
    ("odometry_drift", "360.0", "1e39", "robot.noise.odometry_drift", "at most 360"),
    ("range_noise", "2000.0", "2001.0", "robot.noise.range", "at most 2000 m"),
    ("pixel_noise", "1024.0", "1025.0", "robot.noise.camera", "at most 1024 grey"),
    ("person_radius", "0.01", "0.009", "person.radius", "at least 0.01 m"),
    // (2 m does not fit where the person stands.)
    ("person_radius", "0.9", "2.01", "person.radius", "at most 2 m"),
    ("person_speed", "10.0", "10.5", "person.speed", "at most 10 m/s"),
    ("pause", "3600.0", "3601.0", "person.pause_seconds[1]", "at most 3600 s"),
    ("ceiling_height", "100.0", "100.5", "ceiling_camera.height", "at most 100 m"),
    ("image_width", "16384", "16385", "ceiling_camera.image_size[0]", "1..=16384"),
    ("focal", "1000000.0", "1e7", "ceiling_camera.focal", "at most 1000000"),
    ("centre_offset", "-1e6", "-1e7", "ceiling_camera.centre_offset[0]", "at least -1000000"),
    ("rotation", "-360.0", "-361.0", "ceiling_camera.rotation", "at least -360 degrees"),
    ("noise_px", "10000.0", "1e39", "ceiling_camera.noise_px", "at most 10000 px"),
];

#[test]
fn every_bound_accepts_its_edge_and_names_the_field_beyond_it() {
    ArenaConfig::from_toml(&doc("sx", "6.0")).expect("the template is valid");
    for (name, edge, beyond, field, words) in CASES {
        // A 1000 m room is too large for the person's grid: its own case, below.
        let mut edge_doc = doc(name, edge);
        if *name == "sx" {
            let (a, b) = (
                edge_doc.find("[person]").unwrap(),
                edge_doc.find("[ceiling").unwrap(),
            );
            edge_doc.replace_range(a..b, "");
        }
        ArenaConfig::from_toml(&edge_doc)
            .unwrap_or_else(|e| panic!("{name} = {edge} must be accepted: {e}"));
        let e = ArenaConfig::from_toml(&doc(name, beyond)).unwrap_err();
        assert_eq!(e.kind, ErrorKind::Arena);
        assert_eq!(e.field, *field, "{name} = {beyond}: {e}");
        assert!(e.message.contains(words), "{name} = {beyond}: {e}");
    }
}

#[test]
fn counts_are_bounded() {
    let pixels = doc("columns", "4096").replace("rows = 8", "rows = 1025");
    let e = ArenaConfig::from_toml(&pixels).unwrap_err();
    assert_eq!(e.field, "robot.camera.rows", "{e}");
    assert!(e.message.contains(&MAX_CAMERA_PIXELS.to_string()), "{e}");
    let rays = vec!["0.0"; MAX_RANGE_RAYS + 1].join(", ");
    let e = ArenaConfig::from_toml(&doc("angles", &rays)).unwrap_err();
    assert_eq!(e.field, "robot.range[0].angles", "{e}");
    let mut text = doc("sx", "6.0");
    let wall = "[[walls]]\nfrom = [3.0, 3.0]\nto = [3.0, 4.0]\n";
    text.push_str(&wall.repeat(MAX_ITEMS));
    let e = ArenaConfig::from_toml(&text).unwrap_err();
    assert_eq!(
        (e.field.as_str(), e.message.contains("at most 10000")),
        ("walls", true)
    );
}

#[test]
fn an_arena_with_a_person_keeps_its_planning_grid_bounded() {
    let text = "[arena]\nsize = [1000.0, 1000.0]\n[person]\nstart = [5.0, 5.0]\n";
    let e = ArenaConfig::from_toml(text).unwrap_err();
    assert_eq!(e.field, "person", "{e}");
    assert!(e.message.contains(&MAX_GRID_CELLS.to_string()), "{e}");
}

fn box_world(dt: f64) -> animat_world::Result<World> {
    let cfg = ArenaConfig::from_toml("[arena]\nsize = [6.0, 6.0]\n").unwrap();
    World::new(cfg, WorldOptions { seed: 0, dt })
}

#[test]
fn the_time_step_is_bounded() {
    for dt in [MIN_DT, 0.05, MAX_DT] {
        box_world(dt).unwrap();
    }
    for dt in [1e-300, 0.0009, 1.01, f64::NAN, -0.05, 0.0] {
        let e = box_world(dt).err().unwrap();
        assert_eq!((e.kind, e.field.as_str()), (ErrorKind::Value, "dt"), "{e}");
    }
    let e = box_world(1e-300).err().unwrap();
    assert!(e.message.contains("at least 0.001 s"), "{e}");
}

#[test]
fn grids_are_bounded_in_cells_and_say_how_coarse_to_go() {
    let w = box_world(0.05).unwrap();
    assert!(w.free_grid(0.01).is_ok());
    for r in [1e-300, 1e-3, 0.0, -1.0, f64::INFINITY, 6.5] {
        let e = w.free_grid(r).unwrap_err();
        assert_eq!(
            (e.kind, e.field.as_str()),
            (ErrorKind::Value, "resolution"),
            "{e}"
        );
    }
    let e = w
        .geodesic_distance([1.0, 1.0], [5.0, 5.0], 1e-4)
        .unwrap_err();
    assert_eq!(e.field, "resolution");
    let e = w.distance_field([1.0, 1.0], 1e-4).unwrap_err();
    assert_eq!(e.field, "resolution");
    // The finest resolution it suggests is accepted.
    let e = w.free_grid(1e-3).unwrap_err();
    let finest: f64 = e
        .message
        .rsplit("at least ")
        .next()
        .and_then(|s| s.trim_end_matches(" m").parse().ok())
        .unwrap();
    assert!(finest > 0.0029 && finest < 0.0031, "{e}");
}

#[test]
fn added_obstacles_are_bounded_like_walls() {
    let mut w = box_world(0.05).unwrap();
    let mut thin = WallConfig::segment([1.0, 4.0], [2.0, 4.0]);
    thin.thickness = 0.019;
    let e = w.add_obstacle(thin.clone()).unwrap_err();
    assert_eq!(
        (e.kind, e.field.as_str()),
        (ErrorKind::Value, "obstacle.thickness")
    );
    thin.thickness = 1e39;
    assert_eq!(
        w.add_obstacle(thin).unwrap_err().field,
        "obstacle.thickness"
    );
    let short = WallConfig::segment([1.0, 4.0], [1.0, 4.01]);
    let e = w.add_obstacle(short).unwrap_err();
    assert_eq!(e.field, "obstacle.to", "{e}");
    let mut tall = WallConfig::segment([1.0, 4.0], [2.0, 4.0]);
    tall.height = Some(1e39);
    assert_eq!(w.add_obstacle(tall).unwrap_err().field, "obstacle.height");
    let mut edge = WallConfig::segment([1.0, 4.0], [1.0, 4.0 + MIN_FEATURE]);
    edge.thickness = MIN_FEATURE;
    w.add_obstacle(edge).unwrap();
}
