//! Tests of the shared obstacle behaviour on hand-made senses.

use super::*;

fn senses(t: f64, x: f64, front: f32, left: f32, back: f32) -> Senses {
    Senses {
        time: t,
        dt: 0.05,
        odometry_pose: [x, 0.0, 0.0],
        range: vec![Range {
            name: "ir".into(),
            angles: vec![0.0, 0.7, -0.7, std::f32::consts::PI],
            values: vec![front, left, 0.5, back],
            max_range: 0.5,
        }],
        ..Senses::default()
    }
}

const GO: Motor = Motor {
    forward: 0.2,
    turn: 0.0,
};

#[test]
fn the_side_is_kept_until_the_way_is_clear() {
    let p = AvoidParams::default();
    let mut a = Avoidance::default();
    // Left nearer: turn right, and keep turning right while the left clears first.
    let m = a.step(&p, &senses(0.0, 0.0, 0.5, 0.1, 0.5), GO);
    assert!(m.turn < 0.0);
    let m = a.step(&p, &senses(0.05, 0.01, 0.2, 0.5, 0.5), GO);
    assert!(m.turn < 0.0, "a head-on reading does not flip the side");
    let m = a.step(&p, &senses(0.1, 0.02, 0.33, 0.5, 0.5), GO);
    assert!(
        m.turn < 0.0 && m.forward == 0.2,
        "nearly clear: still turning"
    );
    let m = a.step(&p, &senses(0.15, 0.03, 0.5, 0.5, 0.5), GO);
    assert_eq!(m, GO, "clear: the brain's own command");
    assert!(a.was_free());
}

#[test]
fn a_stall_backs_off_then_turns_towards_the_open_side() {
    let p = AvoidParams::default();
    let mut a = Avoidance::default();
    let mut t = 0.0;
    // Told to go forward with a free way ahead, but not moving (pinned).
    let start = loop {
        let m = a.step(&p, &senses(t, 0.0, 0.5, 0.45, 0.5), GO);
        if a.is_escaping() {
            assert_eq!(m.forward, -p.back_speed);
            break t;
        }
        t += 0.05;
        assert!(t < p.stall_window + 0.2, "no escape after {t} s");
    };
    assert!(
        start >= p.stall_window - 0.06,
        "a stall needs a whole window"
    );
    // Backing off for back_time.
    t += 0.05;
    while t < start + p.back_time - 0.06 {
        let m = a.step(&p, &senses(t, 0.0, 0.5, 0.45, 0.5), GO);
        assert_eq!(m.forward, -p.back_speed, "at {t}");
        t += 0.05;
    }
    // Then turning in place towards the farthest ray (ahead, right and behind read
    // 0.5: ties go to behind).
    t = start + p.back_time + 0.05;
    let m = a.step(&p, &senses(t, 0.0, 0.5, 0.45, 0.5), GO);
    assert_eq!(m.forward, 0.0);
    assert_eq!(m.turn.abs(), p.escape_turn);
    assert_eq!(a.escapes(), 1);
}

#[test]
fn standing_still_on_purpose_is_no_stall() {
    let p = AvoidParams::default();
    let mut a = Avoidance::default();
    let stop = Motor::default();
    for k in 0..200 {
        let m = a.step(&p, &senses(k as f64 * 0.05, 0.0, 0.5, 0.5, 0.5), stop);
        assert_eq!(m, stop);
    }
    assert!(!a.is_escaping());
}

#[test]
fn no_escape_when_switched_off() {
    let p = AvoidParams {
        escape: false,
        ..AvoidParams::default()
    };
    let mut a = Avoidance::default();
    for k in 0..200 {
        a.step(&p, &senses(k as f64 * 0.05, 0.0, 0.5, 0.45, 0.5), GO);
    }
    assert_eq!(a.escapes(), 0);
}

#[test]
fn a_wall_alongside_does_not_block_but_a_point_in_the_path_does() {
    let p = AvoidParams::default();
    let with_radius = |front: f32, left: f32, right: f32| {
        let mut s = senses(0.0, 0.0, front, left, 0.5);
        s.range[0].values[2] = right;
        s.body_radius = 0.15;
        s
    };
    // A corridor 0.301 m wide: the 40° rays meet its walls 0.0838 m from the body,
    // at 0.1505 m from the centre line, outside the path.
    let mut a = Avoidance::default();
    assert_eq!(a.step(&p, &with_radius(0.5, 0.0838, 0.0838), GO), GO);
    // A wall 0.1 m ahead blocks.
    let m = Avoidance::default().step(&p, &with_radius(0.1, 0.5, 0.5), GO);
    assert!(m.turn.abs() > 0.0 && m.forward < GO.forward);
    // A pillar met by the 40° ray 0.02 m from the body lies in the path: turn right.
    let m = Avoidance::default().step(&p, &with_radius(0.5, 0.02, 0.5), GO);
    assert!(m.turn < 0.0);
}

#[test]
fn the_most_open_ray_wins() {
    let s = senses(0.0, 0.0, 0.1, 0.3, 0.2);
    assert_eq!(most_open(&s.range), Some(-0.7f32 as f64));
}

/// An 8-ray ring (45° apart) reading `values` from straight ahead counter-clockwise.
fn ring(values: [f32; 8]) -> Senses {
    Senses {
        range: vec![Range {
            name: "ring".into(),
            angles: (0..8)
                .map(|k| k as f32 * std::f32::consts::FRAC_PI_4)
                .collect(),
            values: values.to_vec(),
            max_range: 2.0,
        }],
        body_radius: 0.15,
        ..Senses::default()
    }
}

#[test]
fn head_on_near_a_corner_it_turns_away_from_the_corner() {
    // Facing east into a wall 0.1 m ahead, a corner 0.3 m to the left (north), a door
    // along the wall to the right: the most open ray is the one behind (2.0 m), which
    // names no side; the rays across read 0.3 (left) and 1.5 (right), and the diagonals
    // are equal, so Σ d·sin a = 0.3 − 1.5 + (0.8 − 0.8)·sin 135° < 0: turn right.
    let s = ring([0.1, 0.14, 0.3, 0.8, 2.0, 0.8, 1.5, 0.14]);
    assert_eq!(open_side(&s.range), Some(-1.0));
    let m = Avoidance::default().step(&AvoidParams::default(), &s, GO);
    assert!(m.turn < 0.0, "turned left, into the corner: {m:?}");
    // Mirrored, it turns left.
    let s = ring([0.1, 0.14, 1.5, 0.8, 2.0, 0.8, 0.3, 0.14]);
    assert_eq!(open_side(&s.range), Some(1.0));
    assert!(
        Avoidance::default()
            .step(&AvoidParams::default(), &s, GO)
            .turn
            > 0.0
    );
    // Balanced sides: no side.
    assert_eq!(
        open_side(&ring([0.1, 0.5, 0.5, 0.5, 2.0, 0.5, 0.5, 0.5]).range),
        None
    );
}

#[test]
fn the_first_reflex_pinned_in_a_pocket_escapes_too() {
    // Paper 001's reflex (`Obstacle::Reflex`) in a pocket: it turns at every step and
    // the robot does not move. The stall escape guards it.
    let p = crate::steering::paper_avoid();
    let mut a = Avoidance::default();
    let mut t = 0.0;
    let mut turns = Vec::new();
    loop {
        let (left, right) = if turns.len() % 2 == 0 {
            (0.05, 0.15)
        } else {
            (0.15, 0.05)
        };
        let mut s = senses(t, 0.0, 0.5, left, 0.5);
        s.range[0].values[2] = right;
        let (m, overriding) = crate::steering::obstacle(
            crate::steering::Obstacle::Reflex,
            &mut a,
            &p,
            &s,
            GO,
            0.2,
            0.15,
            2.0,
        );
        assert!(overriding);
        if a.is_escaping() {
            assert_eq!(m.forward, -p.back_speed);
            break;
        }
        turns.push(m.turn.signum());
        t += 0.05;
        assert!(t < p.stall_window + 0.2, "no escape after {t} s");
    }
    assert!(
        turns.windows(2).any(|w| w[0] != w[1]),
        "the reflex flipped sides"
    );
    assert_eq!(a.escapes(), 1);
    // Switched off, the reflex stays pinned.
    let off = AvoidParams { escape: false, ..p };
    let mut a = Avoidance::default();
    for k in 0..200 {
        let s = senses(k as f64 * 0.05, 0.0, 0.15, 0.1, 0.5);
        crate::steering::obstacle(
            crate::steering::Obstacle::Reflex,
            &mut a,
            &off,
            &s,
            GO,
            0.2,
            0.15,
            2.0,
        );
    }
    assert_eq!(a.escapes(), 0);
}

#[test]
fn a_stall_backs_out_along_the_way_it_came() {
    let p = AvoidParams::default();
    let mut a = Avoidance::default();
    let at = |t: f64, x: f64, heading: f64| {
        let mut s = senses(t, x, 0.5, 0.45, 0.5);
        s.odometry_pose = [x, 0.0, heading];
        s.compass = heading;
        s
    };
    // In along +x from x = -1 m to 0, then pinned there, still told to go forward.
    let mut t = 0.0;
    for k in 0..=20 {
        a.step(&p, &at(t, -1.0 + 0.05 * k as f64, 0.0), GO);
        t += 0.05;
    }
    // The first stall: backing off, turning towards the most open ray (whose turn never
    // ends here: the compass does not move), then the brain's command again.
    while !a.is_escaping() {
        a.step(&p, &at(t, 0.0, 0.0), GO);
        t += 0.05;
        assert!(t < 10.0, "no escape");
    }
    while a.is_escaping() {
        a.step(&p, &at(t, 0.0, 0.0), GO);
        t += 0.05;
    }
    // Stalled again at the same place: this escape backs out along the trail.
    while !a.is_escaping() {
        a.step(&p, &at(t, 0.0, 0.0), GO);
        t += 0.05;
        assert!(t < 30.0, "no second escape");
    }
    assert_eq!(a.escapes(), 2);
    // Backing off, then turning towards the trail's point 0.5-0.6 m back, behind (at π).
    t += p.back_time + 0.05;
    let m = a.step(&p, &at(t, 0.0, 0.0), GO);
    assert_eq!((m.forward, m.turn.abs()), (0.0, p.escape_turn), "{m:?}");
    // Facing the way back: it drives there, steering onto the line.
    let m = a.step(&p, &at(t + 0.05, 0.0, 3.1), GO);
    assert_eq!(m.forward, p.back_speed);
    assert!(m.turn > 0.0, "towards π from 3.1: {m:?}");
    let m = a.step(&p, &at(t + 0.1, -0.2, std::f64::consts::PI), GO);
    assert_eq!(m.forward, p.back_speed);
    assert!(a.is_escaping());
    // Within 0.1 m of the point (a crumb 0.5-0.6 m back, 0.1 m apart): done, the
    // brain's command again.
    let m = a.step(&p, &at(t + 0.15, -0.55, std::f64::consts::PI), GO);
    assert!(!a.is_escaping());
    assert_eq!(m, GO);
    // Without `retrace`, a stall again at the same place turns towards the most open ray
    // too and stops there.
    let p = AvoidParams {
        retrace: false,
        ..p
    };
    let mut a = Avoidance::default();
    let mut t = 0.0;
    for k in 0..=20 {
        a.step(&p, &at(t, -1.0 + 0.05 * k as f64, 0.0), GO);
        t += 0.05;
    }
    for _ in 0..2 {
        while !a.is_escaping() {
            a.step(&p, &at(t, 0.0, 0.0), GO);
            t += 0.05;
        }
        t += p.back_time + 0.05;
        a.step(&p, &at(t, 0.0, 0.0), GO);
        let m = a.step(&p, &at(t + 0.05, 0.0, std::f64::consts::PI), GO);
        assert!(!a.is_escaping(), "turned to the most open ray: done");
        assert_eq!(m, GO);
        t += 0.1;
    }
}

#[test]
fn retrace_distance_is_checked() {
    for bad in [0.0, -1.0, 7.0, f64::NAN] {
        let p = AvoidParams {
            retrace_distance: bad,
            ..AvoidParams::default()
        };
        assert_eq!(p.validate().unwrap_err().field, "retrace_distance", "{bad}");
    }
}
