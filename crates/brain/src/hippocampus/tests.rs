use super::*;
use crate::rate::NetworkDescription;
use crate::senses::Image;

/// A 64 × 48 view: a coloured card with a bright square at column `at`.
fn card(colour: [u8; 3], at: usize) -> Image {
    let (rows, columns) = (48, 64);
    let mut pixels = vec![128u8; rows * columns * 3];
    for r in 8..40 {
        for c in at..(at + 24).min(columns) {
            let bright = (14..34).contains(&r) && (at + 6..at + 18).contains(&c);
            let px = if bright { [255, 255, 255] } else { colour };
            pixels[(r * columns + c) * 3..][..3].copy_from_slice(&px);
        }
    }
    Image {
        rows,
        columns,
        pixels,
        depth: vec![1.0; columns],
        hit: vec![0; columns],
    }
}

fn small() -> HippocampusParams {
    HippocampusParams {
        prototypes: 64,
        prototype_views: 2,
        ..Default::default()
    }
}

#[test]
fn views_reach_mhdg_and_decide_among_the_views() {
    let mut b = HippocampusBrain::paper003(small());
    let views = [
        (0.0f64, card([200, 40, 40], 20)),
        (90.0, card([40, 60, 200], 10)),
    ];
    for (deg, img) in &views {
        b.view(img, deg.to_radians(), true).unwrap();
    }
    assert_eq!(b.hmax().prototypes().len(), 64);
    let ca1 = b.network().activity("CA1").unwrap();
    assert!(ca1.iter().any(|&x| x > 0.0), "CA1 silent");
    let d = b.decide().unwrap();
    assert!(d.mhdg.iter().any(|&x| x > 0.0), "Mhdg silent");
    assert!(d.choice < 2);
    assert!(b.decide().is_none(), "the views are cleared");
}

#[test]
fn a_reward_draws_the_choice_and_a_punishment_repels_it() {
    let mut b = HippocampusBrain::paper003(small());
    let east = card([200, 40, 40], 20);
    let north = card([40, 60, 200], 10);
    for _ in 0..2 {
        b.reward(&north, 90f64.to_radians(), true).unwrap();
        b.reward(&east, 0.0, false).unwrap();
    }
    b.view(&east, 0.0, false).unwrap();
    b.view(&north, 90f64.to_radians(), false).unwrap();
    let d = b.decide().unwrap();
    assert_eq!(d.heading, 90.0, "{:?}", d.decoded);
}

#[test]
fn same_seed_same_brain_and_json_round_trip() {
    let run = || {
        let mut b = HippocampusBrain::paper003(small());
        b.view(&card([200, 40, 40], 20), 0.0, true).unwrap();
        b.reward(&card([40, 60, 200], 10), 1.0, true).unwrap();
        b
    };
    let (a, b) = (run(), run());
    assert_eq!(a, b);
    let text = serde_json::to_string(&a).unwrap();
    let c: HippocampusBrain = serde_json::from_str(&text).unwrap();
    assert_eq!(a, c);
}

#[test]
fn a_description_without_the_areas_is_refused_by_name() {
    let mut d = NetworkDescription::paper003();
    d.areas.retain(|a| a.name != "CA1" && a.name != "CA1i");
    d.projections.retain(|p| {
        !["CA1", "CA1i"].contains(&p.from.as_str()) && !["CA1", "CA1i"].contains(&p.to.as_str())
    });
    let e = HippocampusBrain::new(small(), &d).unwrap_err().to_string();
    assert!(e.starts_with("network"), "{e}");
    let e = HippocampusBrain::new(
        HippocampusParams {
            prototypes: 0,
            ..small()
        },
        &NetworkDescription::paper003(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("prototypes"), "{e}");
}

#[test]
fn ca1_probes_change_nothing_and_tell_views_apart() {
    let mut b = HippocampusBrain::paper003(small());
    let (east, north) = (card([200, 40, 40], 20), card([40, 60, 200], 10));
    b.view(&east, 0.0, true).unwrap();
    b.view(&north, 90f64.to_radians(), true).unwrap();
    let before = b.clone();
    let a = b.ca1_probe(&east, 0.0).unwrap();
    let again = b.ca1_probe(&east, 0.0).unwrap();
    assert_eq!(a, again, "a probe starts from rest each time");
    assert_eq!(b, before, "nothing of the brain changed");
    let n = b.network().activity("CA1").unwrap().len();
    assert_eq!(a.len(), n);
    assert!(a.iter().any(|&x| x > 0.0), "CA1 silent");
    let other = b.ca1_probe(&north, 90f64.to_radians()).unwrap();
    assert_ne!(a, other, "two views, two CA1 patterns");
    // Through the Brain trait: the camera image of the senses, none without one.
    let mut s = crate::senses::Senses {
        camera: Some(east.clone()),
        ..Default::default()
    };
    assert_eq!(crate::brain::Brain::place_units(&mut b, &s), Some(a));
    s.camera = None;
    assert_eq!(crate::brain::Brain::place_units(&mut b, &s), None);
}
