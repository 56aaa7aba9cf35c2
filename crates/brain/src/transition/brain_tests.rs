//! Tests of `TransitionBrain` on hand-made senses.

use super::*;
use crate::check::Validate;
use crate::senses::{Landmark, Range};
use crate::transition::params::FrontEndKind;

fn senses_at(x: f64, y: f64, t: f64) -> Senses {
    Senses {
        time: t,
        dt: 0.05,
        compass: 0.3,
        position: Some([x, y, 0.3]),
        landmarks: vec![Landmark {
            id: 0,
            azimuth: 0.4,
            distance: 2.0,
        }],
        range: vec![Range {
            name: "ir".into(),
            angles: vec![0.0],
            values: vec![0.5],
            max_range: 0.5,
        }],
        ..Senses::default()
    }
}

/// A body of 0.15 m with a wall 1 cm off its left flank (a ray across) and the way ahead
/// clear.
fn along_a_wall_on_the_left() -> Senses {
    let mut s = senses_at(1.0, 1.0, 0.0);
    s.body_radius = 0.15;
    s.range[0].angles = vec![0.0, 1.5];
    s.range[0].values = vec![0.5, 0.01];
    s
}

fn walk(b: &mut TransitionBrain, n: usize) {
    for k in 0..n {
        let t = k as f64 * 0.05;
        let s = senses_at(1.0 + 0.02 * k as f64, 1.0 + 0.01 * k as f64, t);
        b.step(&s).unwrap();
    }
}

#[test]
fn iterates_every_period_and_recruits_along_a_walk() {
    let mut b = TransitionBrain::new(TransitionParams::for_front_end(FrontEndKind::Ideal), 1);
    assert!(b.needs().position, "the first step is an iteration");
    b.step(&senses_at(1.0, 1.0, 0.0)).unwrap();
    assert!(!b.needs().position, "the next one (0.05 s later) is not");
    walk(&mut b, 400);
    // 400 steps × 0.05 s over 0.9 s periods: 23 iterations along a 8.9 m line.
    assert!(b.front_end.places() >= 8, "{} places", b.front_end.places());
    assert!(
        b.transitions.len() >= 2 * b.front_end.places() - 2,
        "reflexive and effective transitions"
    );
}

#[test]
fn saved_state_loads_back_identical() {
    let mut b = TransitionBrain::new(TransitionParams::for_front_end(FrontEndKind::Ideal), 3);
    walk(&mut b, 300);
    let text = serde_json::to_string(&b).unwrap();
    let c: TransitionBrain = serde_json::from_str(&text).unwrap();
    assert_eq!(b, c);
    assert_eq!(text, serde_json::to_string(&c).unwrap());
    // And it behaves the same afterwards.
    let (mut b2, mut c2) = (b.clone(), c);
    for k in 300..400 {
        let s = senses_at(1.0 + 0.02 * k as f64, 1.0, k as f64 * 0.05);
        assert_eq!(b2.step(&s).unwrap(), c2.step(&s).unwrap());
    }
    assert_eq!(b2, c2);
}

#[test]
fn the_obstacle_behaviour_has_priority() {
    let mut b = TransitionBrain::new(TransitionParams::for_front_end(FrontEndKind::Ideal), 1);
    let mut s = senses_at(1.0, 1.0, 0.0);
    s.range[0].values[0] = 0.05;
    let m = b.step(&s).unwrap();
    assert!(m.turn.abs() >= 0.3 * b.params.avoid.turn - 1e-9, "{m:?}");
    assert!(m.forward < b.params.speed);
    // Clear again: the heading it turned to becomes the one held.
    s.range[0].values[0] = 0.5;
    s.compass = 1.1;
    s.time = 0.05;
    let m = b.step(&s).unwrap();
    assert_eq!(m.turn, 0.0);
    assert_eq!(b.target, Some(1.1));
}

#[test]
fn a_wall_alongside_nudges_but_keeps_the_held_heading() {
    // Pressed along a wall on its left while its held heading points into it: the
    // nudge away must not replace the heading (it did, and the robot, turning in
    // place between the network and the avoidance, never moved again).
    let mut b = TransitionBrain::new(TransitionParams::for_front_end(FrontEndKind::Ideal), 1);
    let mut s = along_a_wall_on_the_left();
    b.step(&s).unwrap();
    b.target = Some(1.8);
    s.time = 0.05;
    let m = b.step(&s).unwrap();
    assert_eq!(b.target, Some(1.8));
    assert!(
        m.turn > 0.0,
        "still turning towards the held heading: {m:?}"
    );
}

#[test]
fn a_pinned_robot_escapes_unless_the_escape_is_off() {
    for escape in [true, false] {
        let mut p = TransitionParams::for_front_end(FrontEndKind::Ideal);
        p.avoid.escape = escape;
        let mut b = TransitionBrain::new(p, 1);
        // Told to go forward, nothing ahead, but never moving (wedged by its flanks).
        let mut backed = false;
        for k in 0..200 {
            let s = Senses {
                odometry_pose: [1.0, 1.0, 0.3],
                ..senses_at(1.0, 1.0, k as f64 * 0.05)
            };
            backed |= b.step(&s).unwrap().forward < 0.0;
        }
        assert_eq!(backed, escape);
        assert_eq!(b.avoidance.escapes() > 0, escape);
    }
}

#[test]
fn the_reflex_turns_away_from_the_nearer_side_and_a_pinned_one_escapes() {
    let mut p = TransitionParams::for_front_end(FrontEndKind::Ideal);
    p.obstacle = Obstacle::Reflex;
    let mut b = TransitionBrain::new(p, 1);
    // A ray 45° to the left reads 0.05 m (under avoid.distance, 0.2 m): the reflex
    // turns right at avoid.turn and halves the slowed speed: 0.15·(1 − w)·0.5 with
    // w = (1 − 0.05/0.2)·cos 45° the strength of the nearest ray.
    let mut s = senses_at(1.0, 1.0, 0.0);
    s.range[0].angles = vec![std::f32::consts::FRAC_PI_4];
    s.range[0].values = vec![0.05];
    let m = b.step(&s).unwrap();
    assert_eq!(m.turn, -p.avoid.turn);
    let w = 0.75 * std::f64::consts::FRAC_1_SQRT_2;
    assert!((m.forward - 0.15 * (1.0 - w) * 0.5).abs() < 1e-6, "{m:?}");
    // Pinned (told forward, never moving): the stall escape backs it off.
    let backed = (1..200).any(|k| {
        let s = Senses {
            odometry_pose: [1.0, 1.0, 0.3],
            ..senses_at(1.0, 1.0, k as f64 * 0.05)
        };
        b.step(&s).unwrap().forward < 0.0
    });
    assert!(backed && b.avoidance.escapes() > 0);
}

#[test]
fn a_new_winner_is_the_place_after_confirm_wins_in_a_row() {
    let mut p = TransitionParams::for_front_end(FrontEndKind::Ideal);
    p.confirm = 3;
    let mut b = TransitionBrain::new(p, 0);
    assert_eq!(
        b.confirmed(5),
        5,
        "no place yet: the first winner is the place"
    );
    b.place = Some(5);
    assert_eq!(b.confirmed(7), 5);
    assert_eq!(b.confirmed(7), 5);
    assert_eq!(b.confirmed(8), 5, "another winner starts the count over");
    assert_eq!(b.confirmed(8), 5);
    assert_eq!(b.confirmed(8), 8, "the third win in a row");
    b.place = Some(8);
    assert_eq!(b.confirmed(7), 8);
    assert_eq!(
        b.confirmed(8),
        8,
        "the place winning again forgets the candidate"
    );
    assert_eq!(b.candidate, None);
    assert_eq!(b.confirmed(7), 8);
    assert_eq!(b.confirmed(7), 8);
    assert_eq!(b.confirmed(7), 7);
    // The paper's WTA: every winner at once.
    let mut b = TransitionBrain::new(TransitionParams::default(), 0);
    b.place = Some(5);
    assert_eq!(b.confirmed(7), 7);
    let bad = TransitionParams {
        confirm: 0,
        ..TransitionParams::default()
    };
    assert_eq!(
        crate::check::Validate::validate(&bad).unwrap_err().field,
        "confirm"
    );
}

#[test]
fn a_new_exploration_direction_stays_within_explore_turn_of_the_held_one() {
    use std::f32::consts::PI;
    let mut p = TransitionParams::for_front_end(FrontEndKind::Ideal);
    p.explore_turn = 0.5;
    let mut b = TransitionBrain::new(p, 7);
    // Near the wrap: held at 3.0 rad, so a turn of up to 0.5 may cross ±π.
    let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
    for _ in 0..2000 {
        let a = b.explore_direction(3.0);
        assert!((-PI..=PI).contains(&a), "{a} wrapped into [-π, π]");
        let turn = (a - 3.0 + PI).rem_euclid(std::f32::consts::TAU) - PI;
        assert!(turn.abs() <= 0.5 + 1e-5, "turn {turn}");
        lo = lo.min(turn);
        hi = hi.max(turn);
    }
    assert!(
        lo < -0.45 && hi > 0.45,
        "the whole range is drawn: {lo}..{hi}"
    );
    // π: uniform over the circle whatever the held direction, the paper's walk: the
    // same draws as the generator's own.
    p.explore_turn = PI;
    let mut b = TransitionBrain::new(p, 7);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for held in [0.0, 3.0, -2.0] {
        let want: f32 = rng.random_range(-PI..PI);
        assert_eq!(b.explore_direction(held), want);
    }
    for bad in [0.0, -0.1, 3.2, f32::NAN] {
        let p = TransitionParams {
            explore_turn: bad,
            ..TransitionParams::default()
        };
        assert_eq!(
            crate::check::Validate::validate(&p).unwrap_err().field,
            "explore_turn",
            "{bad}"
        );
    }
}

#[test]
fn touching_a_wall_the_held_heading_becomes_the_robots_unless_switched_off() {
    // Grazing a wall on its left (a ray across reads 1 cm) with a held heading at a
    // shallow angle into it: the bump sensor on.
    for on in [true, false] {
        let mut p = TransitionParams::for_front_end(FrontEndKind::Ideal);
        p.contact_heading = on;
        let mut b = TransitionBrain::new(p, 1);
        let mut s = along_a_wall_on_the_left();
        b.step(&s).unwrap();
        b.target = Some(1.0);
        s.time = 0.05;
        s.bump = true;
        b.step(&s).unwrap();
        let want = if on { s.compass as f32 } else { 1.0 };
        assert_eq!(b.target, Some(want), "contact_heading {on}");
        // The next step steers away from the wall (right) only with the heading let go.
        s.time = 0.1;
        s.bump = false;
        let m = b.step(&s).unwrap();
        assert_eq!(m.turn < 0.0, on, "{m:?}");
    }
}

/// Landmark senses with the same view (one landmark at the same azimuth) wherever the
/// odometry puts the robot.
fn same_view_at(x: f64, t: f64) -> Senses {
    let mut s = senses_at(x, 0.0, t);
    s.odometry_pose = [x, 0.0, 0.3];
    s
}

#[test]
fn path_integration_keeps_a_look_alike_place_apart() {
    let mut p = TransitionParams::for_front_end(FrontEndKind::Landmarks);
    assert_eq!(p.path_integration, 0.0, "off for the landmark code");
    let mut off = TransitionBrain::new(p, 1);
    p.path_integration = 1.5;
    let mut on = TransitionBrain::new(p, 1);
    for b in [&mut off, &mut on] {
        b.step(&same_view_at(0.0, 0.0)).unwrap();
        assert_eq!(b.front_end.places(), 1);
        // 1.4 m on by odometry, the same view: the place is recognised by both.
        assert_eq!(b.place_activities(&same_view_at(1.4, 0.9)), vec![1.0]);
    }
    // 5 m on, the same view: the paper's code recognises the place; the gate reads 0
    // there (the tag is 5 m away), so the next iteration recruits a place of its own.
    assert_eq!(off.place_activities(&same_view_at(5.0, 0.9)), vec![1.0]);
    assert_eq!(on.place_activities(&same_view_at(5.0, 0.9)), vec![0.0]);
    for b in [&mut off, &mut on] {
        b.step(&same_view_at(5.0, 0.9)).unwrap();
    }
    assert_eq!(off.front_end.places(), 1);
    assert_eq!(on.front_end.places(), 2);
    assert_eq!(on.tags.at, vec![[0.0, 0.0], [5.0, 0.0]]);
    assert_eq!(on.place(), Some(1), "the new place, not the look-alike");
}

#[test]
fn the_visual_code_integrates_the_path_by_default() {
    assert_eq!(TransitionParams::default().path_integration, 1.5);
    for r in [-1.0, f32::NAN, f32::INFINITY] {
        let p = TransitionParams {
            path_integration: r,
            ..TransitionParams::default()
        };
        assert!(p.validate().is_err(), "{r}");
    }
}
