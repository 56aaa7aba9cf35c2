//! Boundary-vector and object-vector cells against closed forms and rapier's ray casts.

mod common;

use std::f64::consts::{FRAC_PI_2, TAU};

use animat_cells::fan::Rays;
use animat_cells::{
    BoundaryVectorCells, BoundaryVectorParams, Distribution, ObjectVectorCells, ObjectVectorParams,
    Population, ReferenceFrame, Scratch,
};
use common::{close, world, OPEN_ROOM, PILLAR_ROOM, SPLIT_ROOM};
use rapier2d::prelude::{Ray, Vector};

fn rate_at(cells: &dyn Population, pose: [f64; 3]) -> Vec<f32> {
    let mut out = vec![0.0; cells.len()];
    cells.rates_at(pose, &mut Scratch::default(), &mut out);
    out
}

/// One BVC with the given tuning (distance m, direction degrees).
fn one_bvc(mu: f64, sigma: f64, angle: f64, spread: f64) -> BoundaryVectorParams {
    BoundaryVectorParams {
        n: 1,
        tuning_distance: vec![mu],
        tuning_distance_distribution: Distribution::Given,
        sigma_distance: vec![sigma],
        sigma_distance_distribution: Distribution::Given,
        tuning_angle: vec![angle],
        tuning_angle_distribution: Distribution::Given,
        sigma_angle: vec![spread],
        sigma_angle_distribution: Distribution::Given,
        ..BoundaryVectorParams::default()
    }
}

#[test]
fn boundary_distances_are_rapiers_ray_casts() {
    let w = world(SPLIT_ROOM);
    let mut p = one_bvc(3.0, 0.5, 0.0, 20.0); // reaching past the room
    p.dtheta = 1.0;
    let cells = BoundaryVectorCells::new(p, &w).unwrap();
    let mut rays = Rays::default();
    let mut d = Vec::new();
    for pose in [
        [1.0, 0.5, 0.0],
        [2.6, 1.2, 1.0],
        [1.9, 1.85, -2.0],
        [0.3, 1.7, 0.5],
    ] {
        cells.boundary_distances(pose, &mut rays, &mut d);
        assert_eq!(d.len(), 360);
        w.with_query(|qp| {
            for (k, &got) in d.iter().enumerate() {
                let a = (k as f64).to_radians();
                let ray = Ray::new(
                    Vector::new(pose[0] as f32, pose[1] as f32),
                    Vector::new(a.cos() as f32, a.sin() as f32),
                );
                let want = qp.cast_ray(&ray, 100.0, true).map(|h| h.1).unwrap();
                assert!(
                    (got - want).abs() < 1e-4,
                    "{pose:?} ray {k}: {got} vs {want}"
                );
            }
        });
    }
}

#[test]
fn a_bvc_reads_a_wall_at_a_known_distance() {
    // 0.5 m north of the south wall of a 4 × 4 room: ray k at θ_k = k·2° meets y = 0 at
    // 0.5 / sin(−θ) below the horizon, and the other walls elsewhere.
    let w = world(OPEN_ROOM);
    let (mu, sigma, spread) = (0.5, 0.1, 20.0_f64);
    for (angle, frame) in [
        (270.0, ReferenceFrame::Allocentric),
        (270.0, ReferenceFrame::Egocentric),
        (0.0, ReferenceFrame::Allocentric),
    ] {
        let mut p = one_bvc(mu, sigma, angle, spread);
        p.reference_frame = frame;
        let cells = BoundaryVectorCells::new(p, &w).unwrap();
        let pose = [2.0, 0.5, FRAC_PI_2];
        let got = rate_at(&cells, pose)[0] as f64;
        let turn = if frame == ReferenceFrame::Egocentric {
            pose[2]
        } else {
            0.0
        };
        let kappa = 1.0 / spread.to_radians().powi(2);
        let (mut num, mut den) = (0.0, 0.0);
        for k in 0..180 {
            let rel = k as f64 * TAU / 180.0;
            let th = rel + turn;
            let (c, sn) = (th.cos(), th.sin());
            // Distance to the room's walls x = 0, 4 and y = 0, 4 from (2, 0.5).
            let tx = if c > 1e-12 {
                (4.0 - 2.0) / c
            } else if c < -1e-12 {
                -2.0 / c
            } else {
                f64::INFINITY
            };
            let ty = if sn > 1e-12 {
                3.5 / sn
            } else if sn < -1e-12 {
                -0.5 / sn
            } else {
                f64::INFINITY
            };
            let d = tx.min(ty);
            let g = (-(d - mu).powi(2) / (2.0 * sigma * sigma)).exp();
            let v = (kappa * ((rel - angle.to_radians()).cos() - 1.0)).exp();
            num += g * v;
            den += (kappa * (rel.cos() - 1.0)).exp();
        }
        let want = num / den;
        assert!(close(got, want, 2e-6), "{frame:?} {angle}: {got} vs {want}");
        if angle == 270.0 && frame == ReferenceFrame::Allocentric {
            assert!(got > 0.3, "a wall at the preferred distance: {got}");
        }
        if angle == 0.0 {
            assert!(got < 0.05, "the wall is south, not east: {got}");
        }
    }
}

#[test]
fn bvc_fields_hug_the_walls_and_maps_match_rates() {
    let w = world(SPLIT_ROOM);
    let p = BoundaryVectorParams {
        n: 12,
        seed: 3,
        ..BoundaryVectorParams::default()
    };
    let mut cells = BoundaryVectorCells::new(p.clone(), &w).unwrap();
    assert_eq!(
        cells.tuning,
        BoundaryVectorCells::new(p, &w).unwrap().tuning
    );
    assert!(cells
        .tuning
        .sigma_distances
        .iter()
        .zip(&cells.tuning.tuning_distances)
        .all(|(s, d)| close(*s, 0.08 + d / 12.0, 1e-12)));
    let map = animat_cells::rate_map(&mut cells, &w, 0.1, 0.3, 1).unwrap();
    let map2 = animat_cells::rate_map(&mut cells, &w, 0.1, 0.3, 2).unwrap();
    assert_eq!(
        map.data.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        map2.data.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    for (iy, ix) in [(5, 10), (3, 30), (17, 19)] {
        let r = rate_at(
            &cells,
            [(ix as f64 + 0.5) * 0.1, (iy as f64 + 0.5) * 0.1, 0.3],
        );
        for (u, want) in r.iter().enumerate() {
            assert_eq!(map.at(u, iy, ix).to_bits(), want.to_bits());
        }
    }
    // Far from every wall (> 1.4 m) nothing fires; near them something does.
    let far = rate_at(&cells, [1.0, 1.0, 0.0]);
    let near = rate_at(&cells, [0.2, 1.0, 0.0]);
    assert!(far.iter().all(|&r| r < 1e-6), "{far:?}");
    assert!(near.iter().any(|&r| r > 0.01), "{near:?}");
}

#[test]
fn object_vector_cells_have_their_closed_form_and_are_occluded() {
    let w = world(PILLAR_ROOM);
    let p = ObjectVectorParams {
        n: 2,
        object_tuning_type: vec![0, 1],
        tuning_distance: vec![1.5, 2.0],
        tuning_distance_distribution: Distribution::Given,
        sigma_distance: vec![0.4, 0.5],
        sigma_distance_distribution: Distribution::Given,
        tuning_angle: vec![10.0, 60.0],
        tuning_angle_distribution: Distribution::Given,
        sigma_angle: vec![25.0, 30.0],
        sigma_angle_distribution: Distribution::Given,
        min_fr: 1.0,
        max_fr: 5.0,
        ..ObjectVectorParams::default()
    };
    let cells = ObjectVectorCells::new(p.clone(), &w).unwrap();
    let card = cells.surroundings().shapes.landmarks[1].at;
    assert!(
        close(card[1], 4.0, 1e-6),
        "the card is on the north wall: {card:?}"
    );
    let closed = |pose: [f64; 3], at: [f64; 2], mu: f64, s: f64, phi: f64, sa: f64, turn: f64| {
        let (dx, dy) = (at[0] - pose[0], at[1] - pose[1]);
        let g = (-(dx.hypot(dy) - mu).powi(2) / (2.0 * s * s)).exp();
        let sa = sa.to_radians();
        let v = ((dy.atan2(dx) - turn - phi.to_radians()).cos() - 1.0) / (sa * sa);
        1.0 + 4.0 * g * v.exp()
    };
    let pose = [1.0, 2.0, 0.3];
    let r = rate_at(&cells, pose);
    assert!(close(
        r[0] as f64,
        closed(pose, [3.0, 2.0], 1.5, 0.4, 10.0, 25.0, 0.0),
        1e-5
    ));
    assert!(close(
        r[1] as f64,
        closed(pose, card, 2.0, 0.5, 60.0, 30.0, 0.0),
        1e-5
    ));
    // Egocentric: the bearing from the heading.
    let ego = ObjectVectorCells::new(
        ObjectVectorParams {
            reference_frame: ReferenceFrame::Egocentric,
            ..p.clone()
        },
        &w,
    )
    .unwrap();
    let r = rate_at(&ego, pose);
    assert!(close(
        r[0] as f64,
        closed(pose, [3.0, 2.0], 1.5, 0.4, 10.0, 25.0, 0.3),
        1e-5
    ));
    // The short wall at x = 2.5, y ∈ [3.2, 3.9] hides the card from (3.3, 3.6).
    let hidden = rate_at(&cells, [3.3, 3.6, 0.0]);
    assert_eq!(hidden[1], 1.0);
    let open = ObjectVectorCells::new(
        ObjectVectorParams {
            walls_occlude: false,
            ..p
        },
        &w,
    )
    .unwrap();
    assert!(rate_at(&open, [3.3, 3.6, 0.0])[1] > 1.0);
    // The world's landmark sensor agrees on what is in sight.
    let mut w2 = world(PILLAR_ROOM);
    w2.teleport(3.3, 3.6, 0.0).unwrap();
    let seen = w2.sense(Default::default()).landmarks;
    assert!(!seen.iter().any(|l| l.id == 1) && seen.iter().any(|l| l.id == 0));
    assert!(cells.sees([3.3, 3.6], 0) && !cells.sees([3.3, 3.6], 1));
}

#[test]
fn vector_cell_parameters_are_named() {
    let w = world(PILLAR_ROOM);
    let bvc = |p: BoundaryVectorParams| BoundaryVectorCells::new(p, &w).unwrap_err().field;
    let d = BoundaryVectorParams::default;
    assert_eq!(bvc(BoundaryVectorParams { dtheta: 0.0, ..d() }), "dtheta");
    assert_eq!(
        bvc(BoundaryVectorParams {
            sigma_distance: vec![0.1],
            ..d()
        }),
        "sigma_distance"
    );
    assert_eq!(
        bvc(BoundaryVectorParams {
            tuning_angle: vec![0.0, f64::NAN],
            ..d()
        }),
        "tuning_angle[1]"
    );
    assert_eq!(
        bvc(BoundaryVectorParams {
            tuning_distance_distribution: Distribution::Diverging,
            ..d()
        }),
        "tuning_distance_distribution"
    );
    assert_eq!(
        bvc(BoundaryVectorParams {
            sigma_angle: vec![-5.0],
            sigma_angle_distribution: Distribution::Delta,
            ..d()
        }),
        "sigma_angle"
    );
    let ovc = |p: ObjectVectorParams| ObjectVectorCells::new(p, &w).unwrap_err().field;
    let o = ObjectVectorParams::default;
    assert_eq!(
        ovc(ObjectVectorParams {
            object_tuning_type: vec![2],
            ..o()
        }),
        "object_tuning_type"
    );
    assert_eq!(
        ovc(ObjectVectorParams {
            object_tuning_type: vec![0, 1],
            ..o()
        }),
        "object_tuning_type"
    );
    let none = world(OPEN_ROOM);
    assert_eq!(
        ObjectVectorCells::new(o(), &none).unwrap_err().field,
        "world"
    );
}

#[test]
fn bvc_maps_with_their_term_cache_are_the_rates_at_every_point() {
    // Walls parallel to the grid (rows of points share their distances, the cache hits)
    // and a pillar (it does not): every inside point of the map, on 1 and 2 threads, is
    // the rate evaluated on its own without the cache, to the bit.
    let w = world(PILLAR_ROOM);
    for frame in [ReferenceFrame::Allocentric, ReferenceFrame::Egocentric] {
        let p = BoundaryVectorParams {
            n: 40,
            seed: 9,
            reference_frame: frame,
            ..BoundaryVectorParams::default()
        };
        let mut cells = BoundaryVectorCells::new(p, &w).unwrap();
        let heading = 0.7;
        let one = animat_cells::rate_map(&mut cells, &w, 0.05, heading, 1).unwrap();
        let two = animat_cells::rate_map(&mut cells, &w, 0.05, heading, 2).unwrap();
        let mut checked = 0;
        for iy in 0..one.ny {
            for ix in 0..one.nx {
                if one.at(0, iy, ix).is_nan() {
                    continue;
                }
                let pose = [(ix as f64 + 0.5) * 0.05, (iy as f64 + 0.5) * 0.05, heading];
                let want = rate_at(&cells, pose);
                for (u, r) in want.iter().enumerate() {
                    assert_eq!(one.at(u, iy, ix).to_bits(), r.to_bits(), "{pose:?} {u}");
                    assert_eq!(two.at(u, iy, ix).to_bits(), r.to_bits(), "{pose:?} {u}");
                }
                checked += 1;
            }
        }
        assert!(checked > 5000, "{checked} points");
    }
}
