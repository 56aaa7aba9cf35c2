//! Saved `FollowPersonBrain`s: hand-made corruptions are refused with their JSON path,
//! and no randomly corrupted state that `validate()` accepts makes a step or a query
//! panic.

use std::sync::LazyLock;

use proptest::prelude::*;
use serde_json::{json, Value};

use super::brain::{FollowParams, FollowPersonBrain, Mode};
use super::json_mutation::{mutations, survives};
use crate::brain::{ArenaInfo, Brain, Exports};
use crate::check::Validate;
use crate::senses::{Ceiling, Range, Senses};

fn senses(k: usize, sonar: [f32; 2]) -> Senses {
    // The person walks a loop, the robot stands apart.
    let a = k as f32 * 0.06;
    Senses {
        time: k as f64 * 0.05,
        dt: 0.05,
        ceiling: Some(Ceiling {
            person: (k % 7 != 3).then(|| [320.0 + 150.0 * a.cos(), 240.0 + 120.0 * a.sin()]),
            robot: Some([300.0 + 0.5 * (k % 40) as f32, 400.0]),
            image_size: [640, 480],
        }),
        range: vec![Range {
            name: "sonar".into(),
            angles: vec![0.35, -0.35],
            values: sonar.to_vec(),
            max_range: 0.8,
        }],
        ..Senses::default()
    }
}

fn small_params() -> FollowParams {
    let mut p = FollowParams::default();
    p.kernels.particles.particles = 40;
    p.kernels.gng.max_nodes = 24;
    p.kernels.gng.lambda = 10;
    p.kernels.gng.a_max = 30;
    p.motion_window = 3;
    p.motion_px = 2.0;
    p.settle = 0.2;
    p.after_reflex = 0.2;
    p
}

/// Readings that start and end reflexes now and then.
fn sonar(k: usize) -> [f32; 2] {
    match k % 13 {
        0..=2 => [0.32, 0.6],
        3 => [0.45, 0.4],
        _ => [0.8, 0.8],
    }
}

/// A brain that mapped the person's loop and approached, JSON.
fn trained() -> FollowPersonBrain {
    let mut b = FollowPersonBrain::new(small_params(), 7).unwrap();
    for k in 0..400 {
        b.step(&senses(k, [0.8, 0.8])).unwrap();
    }
    b.set_mode(Mode::Approach);
    for k in 400..460 {
        b.step(&senses(k, sonar(k))).unwrap();
    }
    b
}

static BASE: LazyLock<Value> = LazyLock::new(|| {
    let b = trained();
    let g = b.gng.as_ref().unwrap();
    assert!(g.len() >= 6 && !g.edges().is_empty(), "{} neurons", g.len());
    assert!(g.edges().iter().any(|e| !e.action(e.ends().0).is_empty()));
    serde_json::to_value(&b).unwrap()
});

/// Every step and every query of the brain and its map.
fn exercise(mut b: FollowPersonBrain) {
    let arena = ArenaInfo {
        range: vec!["sonar".into()],
        ceiling_camera: Some(b.params.image_size.map(|v| v as u32)),
        ..ArenaInfo::default()
    };
    let _ = b.check_arena(&arena);
    for k in 0..30 {
        if k == 15 {
            let other = if b.mode == Mode::Mapping {
                Mode::Approach
            } else {
                Mode::Mapping
            };
            b.set_mode(other);
        }
        let _ = b.step(&senses(460 + k, sonar(k)));
        let mut out = Exports::default();
        b.export(&mut out);
        let _ = (
            b.reward().len(),
            b.belief().len(),
            b.desired(),
            b.in_reflex(),
        );
        let _ = (b.needs(), b.name());
    }
    if let Some(g) = &b.gng {
        let _ = g.quantization_error(&[[10.0, 20.0], [600.0, 400.0]]);
        let _ = (g.is_connected(), g.len(), g.adjacency(), g.edge(0, 1));
    }
    let _ = (
        b.person.estimate(),
        b.robot.estimate(),
        b.field.desired_orientation(),
    );
    b.reset();
    serde_json::to_string(&b).unwrap();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn a_corrupted_brain_is_refused_or_runs(muts in mutations(3)) {
        let r = survives::<FollowPersonBrain, _>(&BASE, &muts, exercise);
        prop_assert!(r.is_ok(), "{}", r.unwrap_err());
    }
}

/// The field named when `edit` corrupts the saved brain.
fn refused(edit: impl FnOnce(&mut Value)) -> String {
    let mut v = BASE.clone();
    edit(&mut v);
    let b: FollowPersonBrain = serde_json::from_value(v).unwrap();
    b.validate().unwrap_err().field
}

#[test]
fn the_saved_brain_is_valid_and_runs() {
    let b: FollowPersonBrain = serde_json::from_value(BASE.clone()).unwrap();
    assert_eq!(b.validate(), Ok(()));
    assert!(survives::<FollowPersonBrain, _>(&BASE, &[], exercise).unwrap());
}

#[test]
fn hand_made_corruptions_name_their_path() {
    let e = refused(|v| {
        v["person"]["particles"]["weights"]
            .as_array_mut()
            .unwrap()
            .pop();
    });
    assert_eq!(e, "person.particles.weights");
    let e = refused(|v| v["robot"]["orientation"][3] = json!(-1.0));
    assert_eq!(e, "robot.orientation[3]");
    let e = refused(|v| v["gng"]["edges"][0]["b"] = json!(1000));
    assert_eq!(e, "gng.edges[0].b");
    let e = refused(|v| v["gng"]["edges"][0]["c"] = json!(1.5));
    assert_eq!(e, "gng.edges[0].c");
    let e = refused(|v| {
        v["gng"]["edges"][0]["sigma_pi"]
            .as_array_mut()
            .unwrap()
            .truncate(5)
    });
    assert_eq!(e, "gng.edges[0].sigma_pi");
    let e = refused(|v| {
        let n = v["gng"]["nodes"].as_array().unwrap().len();
        v["gng"]["nodes"][n - 1]["error"] = json!(-3.0);
    });
    assert!(e.starts_with("gng.nodes[") && e.ends_with("].error"), "{e}");
    let e = refused(|v| v["params"]["kernels"]["gng"]["lambda"] = json!(0));
    assert_eq!(e, "params.kernels.gng.lambda");
    let e = refused(|v| v["params"]["kernels"]["particles"]["particles"] = json!(41));
    assert_eq!(e, "person.params", "41 particles declared, the filter's 40");
    let e = refused(|v| v["field"]["u"].as_array_mut().unwrap().push(json!(0.0)));
    assert_eq!(e, "field.u");
    let e = refused(|v| v["field"]["params"]["tau"] = json!(0.3));
    assert_eq!(e, "field.params");
    let e = refused(|v| v["followed"] = json!([0, 1, 100_000]));
    assert_eq!(e, "followed[2]");
    let e = refused(|v| v["last_winner"] = json!(1000));
    assert_eq!(e, "last_winner");
    let e = refused(|v| v["turn_side"] = json!(0.5));
    assert_eq!(e, "turn_side");
}

#[test]
fn unknown_keys_and_huge_sizes_are_refused() {
    let mut v = BASE.clone();
    v["gng"]["edges"][0]["d"] = json!(1);
    assert!(serde_json::from_value::<FollowPersonBrain>(v).is_err());
    let mut p = small_params();
    p.kernels.particles.particles = 10_000_000;
    let e = FollowPersonBrain::new(p, 0).unwrap_err();
    assert_eq!(e.field, "kernels.particles.particles");
    assert_eq!(e.message, "must be in 1..=10000, got 10000000");
    p.kernels.particles.particles = 10_000;
    assert!(FollowPersonBrain::new(p, 0).is_ok());
    p.image_size = [1e6, 480.0];
    assert_eq!(
        FollowPersonBrain::new(p, 0).unwrap_err().field,
        "image_size[0]"
    );
}

#[test]
fn the_arena_needs_a_ceiling_camera_and_the_sonars_to_approach() {
    let mut b = FollowPersonBrain::new(small_params(), 0).unwrap();
    let mut arena = ArenaInfo {
        range: vec!["ir".into()],
        ..ArenaInfo::default()
    };
    let e = b.check_arena(&arena).unwrap_err();
    assert_eq!(e.field, "ceiling_camera");
    assert!(e.message.contains("ceiling_camera"), "{e}");
    arena.ceiling_camera = Some(b.params.image_size.map(|v| v as u32));
    assert_eq!(b.check_arena(&arena), Ok(()), "mapping reads no sonar");
    b.set_mode(Mode::Approach);
    let e = b.check_arena(&arena).unwrap_err();
    assert_eq!(e.field, "mode");
    assert!(e.message.contains("\"sonar\""), "{e}");
    arena.range.push("sonar".into());
    assert_eq!(b.check_arena(&arena), Ok(()));
}

#[test]
fn the_brains_ceiling_image_is_the_arenas() {
    let b = FollowPersonBrain::new(small_params(), 0).unwrap();
    let [w, h] = small_params().image_size;
    let mut arena = ArenaInfo {
        ceiling_camera: Some([w as u32, h as u32]),
        ..ArenaInfo::default()
    };
    assert_eq!(b.check_arena(&arena), Ok(()));
    // A brain for 10 × 10 px under a 640 × 480 camera ran in silence before.
    arena.ceiling_camera = Some([w as u32 + 10, h as u32]);
    let e = b.check_arena(&arena).unwrap_err();
    assert_eq!(e.field, "image_size");
    assert!(e.message.contains("ceiling_camera.image_size"), "{e}");
}
