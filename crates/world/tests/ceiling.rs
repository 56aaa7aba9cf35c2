//! The fish-eye ceiling camera: its projection, its noise and misses, and its config.

use animat_world::ceiling::project;
use animat_world::{ArenaConfig, CeilingCameraConfig, SenseRequest, World, WorldOptions};

const NOTHING: SenseRequest = SenseRequest {
    camera: false,
    landmarks: false,
    range: false,
};

fn world(extra: &str, seed: u64) -> World {
    let text = format!("[arena]\nsize = [6.0, 4.0]\n[robot]\nstart = [2.0, 1.0, 0.0]\n{extra}");
    World::new(
        ArenaConfig::from_toml(&text).unwrap(),
        WorldOptions { seed, dt: 0.05 },
    )
    .unwrap()
}

fn cam(height: f64, rotation: f64, offset: [f64; 2]) -> CeilingCameraConfig {
    CeilingCameraConfig {
        height,
        rotation,
        centre_offset: offset,
        ..CeilingCameraConfig::default()
    }
}

#[test]
fn the_arena_centre_is_imaged_at_the_principal_point() {
    let size = [6.0, 4.0];
    assert_eq!(
        project(&cam(3.0, 0.0, [0.0, 0.0]), size, [3.0, 2.0]),
        [320.0, 240.0]
    );
    let p = project(&cam(3.0, 37.0, [12.5, -7.0]), size, [3.0, 2.0]);
    assert!(
        (p[0] - 332.5).abs() < 1e-9 && (p[1] - 233.0).abs() < 1e-9,
        "{p:?}"
    );
}

#[test]
fn the_radius_is_the_focal_length_times_the_angle_off_the_axis() {
    let size = [6.0, 4.0];
    // 2 m below a lens 2 m high, 2 m east: 45° off the axis, r = 200 · π/4 = 157.08 px.
    let c = cam(2.0, 0.0, [0.0, 0.0]);
    let p = project(&c, size, [5.0, 2.0]);
    assert!((p[0] - (320.0 + 157.079_632_679)).abs() < 1e-6, "{p:?}");
    assert!((p[1] - 240.0).abs() < 1e-9, "{p:?}");
    // North is image up; a 90° rotation turns east to image up.
    let p = project(&c, size, [3.0, 3.0]);
    assert!(p[0] == 320.0 && p[1] < 240.0, "{p:?}");
    let p = project(&cam(2.0, 90.0, [0.0, 0.0]), size, [5.0, 2.0]);
    assert!((p[0] - 320.0).abs() < 1e-9 && (p[1] - (240.0 - 157.079_632_679)).abs() < 1e-6);
    // Along any ray from the centre the image radius grows monotonically, and
    // r / θ is the focal length (equidistant, not the pinhole's r = f · tan θ).
    let mut last = 0.0;
    for k in 1..=30 {
        let d = k as f64 * 0.1;
        let q = project(&c, size, [3.0 + 0.6 * d, 2.0 - 0.8 * d]);
        let r = (q[0] - 320.0).hypot(q[1] - 240.0);
        assert!(r > last, "monotone at {d} m");
        let theta = d.atan2(2.0);
        assert!((r / theta - 200.0).abs() < 1e-9);
        last = r;
    }
}

#[test]
fn pixel_noise_has_zero_mean_and_the_configured_spread() {
    let mut w = world("[ceiling_camera]\nnoise_px = 2.0\n", 4);
    let truth = w.ceiling_camera().unwrap().project([2.0, 1.0]);
    let n = 20_000;
    let (mut s, mut s2) = ([0.0; 2], [0.0; 2]);
    for _ in 0..n {
        let d = w.sense(NOTHING).ceiling.unwrap();
        assert!(d.person.is_none(), "no person in this arena");
        let r = d.robot.expect("never missed");
        for k in 0..2 {
            let e = r[k] as f64 - truth[k];
            s[k] += e;
            s2[k] += e * e;
        }
    }
    for k in 0..2 {
        let mean = s[k] / n as f64;
        let std = (s2[k] / n as f64 - mean * mean).sqrt();
        assert!(mean.abs() < 0.05, "axis {k}: mean {mean}");
        assert!((std - 2.0).abs() < 0.05, "axis {k}: std {std}");
    }
}

#[test]
fn detections_are_missed_at_the_configured_rate() {
    let extra = "[person]\nstart = [4.0, 3.0]\nmode = \"stand\"\n\
                 [ceiling_camera]\nmiss_probability = 0.2\n";
    let mut w = world(extra, 9);
    let person_at = w.ceiling_camera().unwrap().project([4.0, 3.0]);
    let n = 10_000;
    let (mut missed_p, mut missed_r) = (0, 0);
    for _ in 0..n {
        let d = w.sense(NOTHING).ceiling.unwrap();
        match d.person {
            None => missed_p += 1,
            Some(p) => assert_eq!(
                [p[0] as f64, p[1] as f64],
                person_at.map(|v| v as f32 as f64)
            ),
        }
        missed_r += d.robot.is_none() as usize;
    }
    for (who, m) in [("person", missed_p), ("robot", missed_r)] {
        let rate = m as f64 / n as f64;
        assert!((rate - 0.2).abs() < 0.015, "{who}: missed {rate}");
    }
}

#[test]
fn points_outside_the_image_are_not_detected_and_the_same_seed_repeats() {
    // A long lens sees only the middle of the arena.
    let extra = "[ceiling_camera]\nfocal = 2000.0\nnoise_px = 1.0\n";
    let mut w = world(extra, 1);
    assert!(w.sense(NOTHING).ceiling.unwrap().robot.is_none());
    let run = |seed| {
        let mut w = world(
            "[ceiling_camera]\nnoise_px = 1.5\nmiss_probability = 0.3\n",
            seed,
        );
        (0..200)
            .map(|_| w.sense(NOTHING).ceiling)
            .collect::<Vec<_>>()
    };
    assert_eq!(run(3), run(3));
    assert_ne!(run(3), run(4));
    // Without the table there are no detections.
    assert!(world("", 0).sense(NOTHING).ceiling.is_none());
}

#[test]
fn bad_values_name_their_field() {
    let cases = [
        ("[ceiling_camera]\nheight = -1.0\n", "ceiling_camera.height"),
        ("[ceiling_camera]\nfocal = 0.0\n", "ceiling_camera.focal"),
        ("[ceiling_camera]\nimage_size = [0, 480]\n", "ceiling_camera.image_size[0]"),
        ("[ceiling_camera]\nmiss_probability = 1.5\n", "ceiling_camera.miss_probability"),
        ("[ceiling_camera]\nnoise_px = -2.0\n", "ceiling_camera.noise_px"),
        ("[ceiling_camera]\nat = [9.0, 1.0]\n", "ceiling_camera.at[0]"),
        ("[ceiling_camera]\nfocus = 1.0\n", "ceiling_camera.focus"),
        ("[person]\nstart = [4.0, 3.0]\nspeed = 0.0\n", "person.speed"),
        ("[person]\nstart = [4.0, 3.0]\nradius = -0.2\n", "person.radius"),
        ("[person]\nstart = [4.0, 3.0]\npause_probability = 2.0\n", "person.pause_probability"),
        ("[person]\nstart = [4.0, 3.0]\npause_seconds = [5.0, 1.0]\n", "person.pause_seconds"),
        ("[person]\nstart = [5.9, 3.0]\n", "person.start"),
        ("[person]\nstart = [2.1, 1.1]\n", "person.start"),
        ("[person]\nstart = [4.0, 3.0]\nmode = \"scripted\"\n", "person.points"),
        (
            "[person]\nstart = [4.0, 3.0]\nmode = \"scripted\"\npoints = [[1.0, 3.0], [0.1, 1.0]]\n",
            "person.points[1]",
        ),
        ("[person]\nstart = [4.0, 3.0]\nmode = \"run\"\n", "person.mode"),
        ("[person]\nstart = [4.0, 3.0]\nsped = 1.0\n", "person.sped"),
    ];
    for (extra, field) in cases {
        let text = format!("[arena]\nsize = [6.0, 4.0]\n[robot]\nstart = [2.0, 1.0, 0.0]\n{extra}");
        let e = ArenaConfig::from_toml(&text)
            .and_then(|c| World::new(c, WorldOptions::default()).map(|_| ()))
            .err()
            .unwrap_or_else(|| panic!("{extra:?} was accepted"));
        assert_eq!(e.field, field, "{extra:?}: {e}");
    }
}

#[test]
fn the_new_tables_round_trip_through_toml() {
    let text = "[arena]\nsize = [6.0, 4.0]\n[[walls]]\nfrom = [3.0, 0.0]\nto = [3.0, 1.0]\n\
                blocks = \"robot\"\n[person]\nstart = [4.0, 3.0]\nmode = \"scripted\"\n\
                points = [[1.0, 3.0]]\n[ceiling_camera]\nrotation = 12.0\nat = [2.0, 2.0]\n";
    let cfg = ArenaConfig::from_toml(text).unwrap();
    assert_eq!(ArenaConfig::from_toml(&cfg.to_toml()).unwrap(), cfg);
    let e = ArenaConfig::from_toml(&text.replace("\"robot\"", "\"cat\"")).unwrap_err();
    assert_eq!(e.field, "walls[0].blocks", "{e}");
}
