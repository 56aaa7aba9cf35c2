//! Unit tests of the essential variables (`essential.rs`).

use super::*;

/// Eq 4 alone: every contact consumes.
fn eq4() -> EssentialParams {
    EssentialParams {
        consume_while_seeking: false,
        ..EssentialParams::default()
    }
}

const NOTHING: Contacts = Contacts {
    food: false,
    water: false,
    nest: false,
};

#[test]
fn decay_without_food_reaches_lt_at_the_closed_form_time() {
    let p = eq4();
    let mut e = Essentials::new(p);
    // Resting at the nest (rest stays full), never eating.
    let no_food = Contacts {
        nest: true,
        ..NOTHING
    };
    // Off the resource with n_min = 0: dn/dt = −(α + γ)·n, n = 100·e^{−0.0033·t};
    // n = LT = 30 at t* = ln(100/30)/0.0033 = 364.84 steps.
    let k = p.food.alpha + p.food.gamma;
    let t_star = (100.0_f64 / 30.0).ln() / k;
    assert!((t_star - 364.84).abs() < 0.01);
    let mut t = 0;
    while e.drive[0] != Drive::Seeking {
        e.step(no_food, 1.0);
        t += 1;
        assert!((e.level[0] - 100.0 * (-k * t as f64).exp()).abs() < 1e-9);
    }
    assert_eq!(t, t_star.ceil() as usize, "the first step under LT");
    // The viability limit 10 is crossed at ln(100/10)/0.0033 = 697.76 steps.
    while e.alive {
        e.step(no_food, 1.0);
        t += 1;
    }
    assert_eq!(t, ((10.0_f64).ln() / k).ceil() as usize);
}

#[test]
fn with_a_non_zero_floor_the_decay_tends_to_gamma_n_min_over_alpha_plus_gamma() {
    let mut p = eq4();
    p.food.min = 20.0;
    p.viability[0] = 0.0;
    // n∞ = γ·n_min/(α + γ) = 0.006/0.0033 = 1.818…; n(t) = n∞ + (100 − n∞)e^{−kt}.
    let k = p.food.alpha + p.food.gamma;
    let n_inf = p.food.gamma * 20.0 / k;
    let mut e = Essentials::new(p);
    for _ in 0..500 {
        e.step(NOTHING, 1.0);
    }
    let expected = n_inf + (100.0 - n_inf) * (-k * 500.0).exp();
    assert!((e.level[0] - expected).abs() < 1e-9);
    // One long step gives the same as 500 short ones (exact integration).
    let mut long = Essentials::new(p);
    long.step(NOTHING, 500.0);
    assert!((long.level[0] - expected).abs() < 1e-9);
}

#[test]
fn eating_refills_towards_beta_n_max_over_alpha_plus_beta() {
    let p = eq4();
    let mut e = Essentials::with_levels(p, [30.0, 80.0, 80.0]);
    e.step(
        Contacts {
            food: true,
            ..NOTHING
        },
        1.0,
    );
    // dn/dt = β·n_max − (α + β)·n: n∞ = 30/0.303 = 99.0099, k = 0.303.
    let n_inf = 0.3 * 100.0 / 0.303;
    let expected = n_inf + (30.0 - n_inf) * (-0.303_f64).exp();
    assert!((e.level[0] - expected).abs() < 1e-9, "{}", e.level[0]);
}

#[test]
fn hysteresis_between_lt_and_ht() {
    let p = EssentialParams::default();
    let eat = Contacts {
        food: true,
        ..NOTHING
    };
    let mut e = Essentials::with_levels(p, [50.0, 100.0, 100.0]);
    assert_eq!(e.drive[0], Drive::Off);
    assert_eq!(e.motivation(Need::Food), 0.0);
    assert_eq!(e.drive[1], Drive::Sated);
    assert_eq!(e.motivation(Need::Water), -1.0);
    // Falling through the comfort area: still off until LT.
    while e.level[0] >= 30.0 {
        assert_eq!(e.drive[0], Drive::Off);
        e.step(NOTHING, 1.0);
    }
    assert_eq!(e.drive[0], Drive::Seeking);
    // Motivation (HT − n)/(HT − 10) just under LT: ≈ 40/60.
    assert!((e.motivation(Need::Food) - (70.0 - e.level[0]) / 60.0).abs() < 1e-12);
    assert!(e.motivation(Need::Food) > 0.66);
    // Eating: back over LT, the motivation stays on (decreasing) until HT.
    e.step(eat, 1.0);
    assert!(e.level[0] > 30.0 && e.level[0] < 70.0, "{}", e.level[0]);
    assert_eq!(e.drive[0], Drive::Seeking);
    while e.level[0] <= 70.0 {
        e.step(eat, 1.0);
    }
    assert_eq!(e.drive[0], Drive::Sated, "over HT: the food goals repel");
    assert!(e.motivation(Need::Food) < 0.0);
    // Leaving the food: back under HT the motivation is off, not seeking.
    while e.level[0] > 70.0 {
        e.step(NOTHING, 1.0);
    }
    assert_eq!(e.drive[0], Drive::Off);
    assert_eq!(e.motivations()[0], 0.0);
}

#[test]
fn a_resource_is_consumed_only_while_its_need_is_on() {
    let p = EssentialParams::default();
    let everything = Contacts {
        food: true,
        water: true,
        nest: true,
    };
    // n under LT (seeking), h in the comfort area (off), rest over HT (sated).
    let mut e = Essentials::with_levels(p, [25.0, 50.0, 90.0]);
    assert_eq!(
        e.consuming(everything),
        Contacts {
            food: true,
            ..NOTHING
        }
    );
    let mut reference = Essentials::with_levels(eq4(), [25.0, 50.0, 90.0]);
    assert_eq!(
        e.step(everything, 1.0),
        Contacts {
            food: true,
            ..NOTHING
        }
    );
    reference.step(
        Contacts {
            food: true,
            ..NOTHING
        },
        1.0,
    );
    // Eating only: h falls by eating's thirst, rest decays as off the nest.
    assert_eq!(e.level, reference.level);
    assert!(e.level[0] > 25.0 && e.level[1] < 50.0 && e.level[2] < 90.0);
    // Eating goes on past LT (hysteresis) and stops once n is over HT.
    while e.drive[0] == Drive::Seeking {
        e.step(everything, 1.0);
    }
    assert!(e.level[0] > 70.0);
    let sated = e.level[0];
    e.step(everything, 1.0);
    assert!(e.level[0] < sated, "over HT the food is left alone");
}

#[test]
fn eating_induces_thirst_and_drinking_reduces_hunger() {
    let p = eq4();
    let e = Essentials::with_levels(p, [50.0, 50.0, 50.0]);
    let base = e.derivative(NOTHING);
    let eating = e.derivative(Contacts {
        food: true,
        ..NOTHING
    });
    let drinking = e.derivative(Contacts {
        water: true,
        ..NOTHING
    });
    // Eating changes dh/dt by μ'·h = −0.03·50 = −1.5: hydration falls faster.
    assert!((eating[1] - base[1] - p.mu_prime * 50.0).abs() < 1e-12);
    assert!(eating[1] < base[1]);
    // Drinking changes dn/dt by μ·n = +0.5: nutrition rises.
    assert!((drinking[0] - base[0] - p.mu * 50.0).abs() < 1e-12);
    assert!(drinking[0] > base[0]);
    // Neither touches rest; the nest refills it.
    assert_eq!(eating[2], base[2]);
    let nest = e.derivative(Contacts {
        nest: true,
        ..NOTHING
    });
    assert!((nest[2] - (-0.006 * 50.0 + 0.3 * 50.0)).abs() < 1e-12);
    // Over time: 20 steps of eating leave the animat thirstier than 20 of nothing.
    let (mut a, mut b) = (e.clone(), e.clone());
    for _ in 0..20 {
        a.step(
            Contacts {
                food: true,
                ..NOTHING
            },
            1.0,
        );
        b.step(NOTHING, 1.0);
    }
    assert!(a.level[1] < b.level[1]);
}

#[test]
fn rest_need_grows_twice_as_fast() {
    let p = eq4();
    let mut e = Essentials::new(p);
    for _ in 0..100 {
        e.step(NOTHING, 1.0);
    }
    // With x_min = 0, r/r_max = (n/n_max)² when both start full.
    let n = e.level[0] / 100.0;
    let r = e.level[2] / 100.0;
    assert!((r - n * n).abs() < 1e-12);
    // So rest drops under LT first: at ln(100/30)/0.0066 = 182.4 steps.
    let mut e = Essentials::new(p);
    let mut t = 0;
    while e.drive[2] != Drive::Seeking {
        e.step(NOTHING, 1.0);
        t += 1;
    }
    assert_eq!(t, 183);
    // Meanwhile food has only fallen to 100·e^{−0.0033·183} = 54.7: in comfort.
    assert!((e.level[0] - 100.0 * (-0.0033_f64 * 183.0).exp()).abs() < 1e-9);
    assert_eq!(e.drive[0], Drive::Off);
}

#[test]
fn death_outside_the_viability_range_is_final() {
    let p = eq4();
    let mut e = Essentials::with_levels(p, [11.0, 50.0, 50.0]);
    assert!(e.alive);
    e.step(NOTHING, 100.0);
    assert!(!e.alive);
    e.step(
        Contacts {
            food: true,
            water: true,
            nest: true,
        },
        100.0,
    );
    assert!(!e.alive, "no coming back");
    assert!(!Essentials::with_levels(p, [50.0, 130.0, 50.0]).alive);
}

#[test]
fn essentials_round_trip_through_serde() {
    let e = Essentials::with_levels(eq4(), [20.0, 50.0, 90.0]);
    let json = serde_json::to_string(&e).unwrap();
    let back: Essentials = serde_json::from_str(&json).unwrap();
    assert_eq!(back, e);
}

#[test]
fn a_threshold_outside_the_viability_range_is_named() {
    use crate::check::Validate;
    let field = |f: fn(&mut EssentialParams)| {
        let mut p = EssentialParams::default();
        f(&mut p);
        p.validate().unwrap_err().field
    };
    // viability (10, 120), LT 30, HT 70: one threshold outside names it, both the range.
    assert_eq!(field(|p| p.lt = -5.0), "lt");
    assert_eq!(field(|p| p.ht = 130.0), "ht");
    assert_eq!(field(|p| p.viability = [50.0, 60.0]), "viability");
    assert!(EssentialParams::default().validate().is_ok());
}
