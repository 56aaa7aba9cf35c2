//! Tests of `FollowPersonBrain` on hand-made senses.

use super::brain::*;
use crate::brain::{Brain, Exports};
use crate::senses::{Ceiling, Motor, Range, Senses};

fn senses(t: f64, person: [f32; 2], robot: [f32; 2]) -> Senses {
    Senses {
        time: t,
        dt: 0.05,
        ceiling: Some(Ceiling {
            person: Some(person),
            robot: Some(robot),
            image_size: [640, 480],
        }),
        range: vec![Range {
            name: "sonar".into(),
            angles: vec![0.4, -0.4],
            values: vec![0.8, 0.8],
            max_range: 0.8,
        }],
        ..Senses::default()
    }
}

fn mapped(seed: u64) -> FollowPersonBrain {
    let mut b = FollowPersonBrain::new(FollowParams::default(), seed).unwrap();
    for k in 0..1500 {
        // The person walks back and forth along a line, the robot stands.
        let x = 100.0 + (k % 150) as f32 * 3.0;
        let x = if (k / 150) % 2 == 0 { x } else { 650.0 - x };
        assert_eq!(
            b.step(&senses(k as f64 * 0.05, [x, 200.0], [320.0, 400.0]))
                .unwrap(),
            Motor::default()
        );
    }
    b
}

#[test]
fn mapping_grows_the_map_and_the_robot_stands() {
    let b = mapped(1);
    let g = b.gng.as_ref().unwrap();
    assert!(g.len() >= 10, "{} neurons", g.len());
    assert!(g.is_connected());
    for n in g.nodes().iter().filter(|n| n.alive) {
        assert!((n.position[1] - 200.0).abs() < 30.0, "{:?}", n.position);
    }
    let mut e = Exports::default();
    b.export(&mut e);
    assert_eq!(e.values["field"].len(), 36);
    assert_eq!(e.values["gng_nodes"], vec![g.len() as f32]);
}

#[test]
fn approach_moves_and_save_load_is_identical() {
    let mut b = mapped(2);
    // These senses hold the robot's pose fixed while it walks, a real stall: without
    // this the shared obstacle behaviour's escape (not the paper's) would take over.
    b.params.avoid.escape = false;
    b.set_mode(Mode::Approach);
    let json = serde_json::to_string(&b).unwrap();
    let mut c: FollowPersonBrain = serde_json::from_str(&json).unwrap();
    assert_eq!(serde_json::to_string(&c).unwrap(), json);
    let mut moved = false;
    for k in 0..100 {
        let s = senses(k as f64 * 0.05, [500.0, 200.0], [120.0, 200.0]);
        let (m, n) = (b.step(&s).unwrap(), c.step(&s).unwrap());
        assert_eq!(m, n);
        moved |= m.forward > 0.0;
    }
    assert!(moved);
    assert!(b.desired().is_some());
    // A sonar reading stops the robot (the reflex) and lowers the followed link.
    let mut s = senses(5.0, [500.0, 200.0], [120.0, 200.0]);
    s.range[0].values = vec![0.32, 0.5];
    let m = b.step(&s).unwrap();
    assert!(b.in_reflex());
    assert_eq!(m.forward, 0.0);
    assert!(m.turn < 0.0, "towards the right, the larger reading");
    // Both above reflex_below (0.35) but one below reflex_exit (0.5): it goes on.
    s.range[0].values = vec![0.4, 0.45];
    let m = b.step(&s).unwrap();
    assert!(b.in_reflex() && m.forward == 0.0 && m.turn < 0.0);
    // Both at 0.5 or more: it ends, and the robot walks straight.
    s.range[0].values = vec![0.6, 0.5];
    let m = b.step(&s).unwrap();
    assert!(!b.in_reflex());
    assert_eq!((m.forward, m.turn), (b.params.forward, 0.0));
    // A reflex during that walk continues the last one: the same side, although the
    // left sonar now reads more.
    s.range[0].values = vec![0.5, 0.32];
    let m = b.step(&s).unwrap();
    assert!(b.in_reflex() && m.turn < 0.0, "{m:?}");
}

#[test]
fn a_new_reflex_after_the_walk_chooses_its_side_afresh() {
    let mut b = mapped(2);
    b.set_mode(Mode::Approach);
    for k in 0..60 {
        b.step(&senses(k as f64 * 0.05, [500.0, 200.0], [120.0, 200.0]))
            .unwrap();
    }
    let mut s = senses(3.0, [500.0, 200.0], [120.0, 200.0]);
    s.range[0].values = vec![0.32, 0.5];
    assert!(b.step(&s).unwrap().turn < 0.0);
    // Clear for longer than after_reflex (1.5 s = 30 steps).
    for k in 0..40 {
        b.step(&senses(
            3.05 + k as f64 * 0.05,
            [500.0, 200.0],
            [120.0, 200.0],
        ))
        .unwrap();
    }
    s.range[0].values = vec![0.5, 0.32];
    let m = b.step(&s).unwrap();
    assert!(
        b.in_reflex() && m.turn > 0.0,
        "towards the left, now the larger reading"
    );
}

#[test]
fn bad_parameters_name_the_field() {
    let mut p = FollowParams {
        forward: -1.0,
        ..FollowParams::default()
    };
    let e = FollowPersonBrain::new(p, 0).unwrap_err().to_string();
    assert!(e.contains("forward"), "{e}");
    p.forward = 0.1;
    p.kernels.gng.lambda = 0;
    let e = FollowPersonBrain::new(p, 0).unwrap_err().to_string();
    assert!(e.contains("gng.lambda"), "{e}");
    p.kernels.gng.lambda = 50;
    p.reflex_exit = 0.2;
    let e = FollowPersonBrain::new(p, 0).unwrap_err().to_string();
    assert!(e.starts_with("reflex_exit"), "{e}");
    p.reflex_exit = 0.5;
    p.block_cone = -0.1;
    let e = FollowPersonBrain::new(p, 0).unwrap_err().to_string();
    assert!(e.starts_with("block_cone"), "{e}");
}

#[test]
fn place_units_are_the_gng_neurons_seeing_the_robot_where_it_stands() {
    let mut b = FollowPersonBrain::new(FollowParams::default(), 3).unwrap();
    assert!(b
        .place_units(&senses(0.0, [100.0, 200.0], [0.0, 0.0]))
        .is_none());
    let mut b = mapped(3);
    let nodes: Vec<[f32; 2]> = {
        let g = b.gng.as_ref().unwrap();
        g.nodes()
            .iter()
            .filter(|n| n.alive)
            .map(|n| n.position)
            .collect()
    };
    // The robot seen on a neuron: that neuron is the most active one.
    let on = nodes[0];
    let units = b.place_units(&senses(0.0, [0.0, 0.0], on)).unwrap();
    let slots = b.gng.as_ref().unwrap().nodes().len();
    assert_eq!(units.len(), slots);
    let best = units
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, _)| i)
        .unwrap();
    let g = b.gng.as_ref().unwrap();
    assert_eq!(g.nodes()[best].position, on);
    // Far from every neuron (they lie along y = 200) and unseen: nothing fires.
    let far = b
        .place_units(&senses(0.0, [0.0, 0.0], [320.0, 470.0]))
        .unwrap();
    assert!(far.iter().all(|&a| a < 1e-3), "{far:?}");
    let mut unseen = senses(0.0, [0.0, 0.0], [0.0, 0.0]);
    unseen.ceiling.as_mut().unwrap().robot = None;
    assert!(b.place_units(&unseen).unwrap().iter().all(|&a| a == 0.0));
}
