//! Essential variables (paper 001, Section 6.1, eq 4): the nutrition level n and the
//! hydration level h, coupled ("eating induces thirst", "drinking reduces hunger"),
//! with a rest level that falls twice as fast; the comfort area between the thresholds
//! LT and HT switches the motivations on (under LT) and off, the goals becoming
//! repellers over HT; leaving the viability range is death.

use serde::{Deserialize, Serialize};

/// One essential variable's rates and bounds (time unit: one simulation step).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct VariableParams {
    /// α (α'): the passive consumption, −α·x.
    pub alpha: f64,
    /// β (β'): the refill rate on the resource, β·(x_max − x)·δ.
    pub beta: f64,
    /// γ (γ'): the decay towards x_min off the resource, −γ·(x − x_min)·(1 − δ).
    pub gamma: f64,
    /// x_max (n_max, h_max).
    pub max: f64,
    /// x_min (n_min, h_min).
    pub min: f64,
}

/// The food and water defaults. Ours, read from the garbled appendix where it can be:
/// α = 0.003 ("0 003"), β = 0.3 ("03"), x_max = 100 ("100"), x_min = 0 ("and 0.");
/// γ = 0.0003 is ours (an extra slow drift, same order as λ).
impl Default for VariableParams {
    fn default() -> Self {
        Self {
            alpha: 0.003,
            beta: 0.3,
            gamma: 0.0003,
            max: 100.0,
            min: 0.0,
        }
    }
}

/// Parameters of eq 4, the thresholds and the viability range.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EssentialParams {
    /// n (nutrition).
    pub food: VariableParams,
    /// h (hydration).
    pub water: VariableParams,
    /// The rest level, refilled at the nest; "the need for rest increases 2 times
    /// faster than the need for food or water" (Section 6.1): α and γ doubled.
    pub rest: VariableParams,
    /// μ: drinking's effect on n, +μ·δh·n. Positive: "drinking reduces hunger".
    /// Ours: 0.01.
    pub mu: f64,
    /// μ': eating's effect on h, +μ'·δn·h. Negative: "eating induces thirst".
    /// Ours: −0.03.
    pub mu_prime: f64,
    /// LT, the lower threshold of the comfort area: under it the motivation is on.
    /// 30 (the appendix's "30").
    pub lt: f64,
    /// HT, the higher threshold: over it the motivation is off and its goals repel.
    /// Ours: 70.
    pub ht: f64,
    /// The viability range [low, high]: outside it the animat dies. Ours: [10, 120].
    pub viability: [f64; 2],
    /// Whether a resource is consumed only while its need is on (δ = 1 on the resource
    /// and Seeking: from under LT until past HT). Ours, default true: "we imposed to
    /// the system that the level of the essential variables are maintained between 2
    /// thresholds" (Section 6.1). False: consumed whenever the animat is on it, so the
    /// sources met while exploring keep every level high and the needs rarely come on.
    #[serde(default = "yes")]
    pub consume_while_seeking: bool,
}

fn yes() -> bool {
    true
}

impl Default for EssentialParams {
    fn default() -> Self {
        let food = VariableParams::default();
        Self {
            food,
            water: food,
            rest: VariableParams {
                alpha: 2.0 * food.alpha,
                gamma: 2.0 * food.gamma,
                ..food
            },
            mu: 0.01,
            mu_prime: -0.03,
            lt: 30.0,
            ht: 70.0,
            viability: [10.0, 120.0],
            consume_while_seeking: true,
        }
    }
}

/// The essential variables, in the order of the arrays.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Need {
    /// n, "eat".
    Food = 0,
    /// h, "drink".
    Water = 1,
    /// Rest at the nest.
    Rest = 2,
}

/// Where the animat stands this step: δn, δh (and the nest for rest) are 1 on the
/// resource, 0 elsewhere.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Contacts {
    /// On a food source (δn = 1).
    pub food: bool,
    /// On a water source (δh = 1).
    pub water: bool,
    /// At the nest (δr = 1).
    pub nest: bool,
}

/// The state of a motivation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Drive {
    /// In the comfort area, not seeking.
    Off,
    /// Switched on under LT; stays on until HT is passed (hysteresis).
    Seeking,
    /// Over HT: the goals of this need repel.
    Sated,
}

/// The essential variables and their motivations.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Essentials {
    /// Rates and thresholds.
    pub params: EssentialParams,
    /// n, h and the rest level.
    pub level: [f64; 3],
    /// The motivations' states.
    pub drive: [Drive; 3],
    /// False once a level has left the viability range (it stays false).
    pub alive: bool,
}

impl Essentials {
    /// Every level at its maximum (sated).
    pub fn new(params: EssentialParams) -> Self {
        let level = [params.food.max, params.water.max, params.rest.max];
        Self::with_levels(params, level)
    }

    /// Given levels; the drives follow from the thresholds (Seeking under LT).
    pub fn with_levels(params: EssentialParams, level: [f64; 3]) -> Self {
        let mut s = Self {
            params,
            level,
            drive: [Drive::Off; 3],
            alive: true,
        };
        s.update_drives();
        s.check_viability();
        s
    }

    fn variable(&self, k: usize) -> VariableParams {
        [self.params.food, self.params.water, self.params.rest][k]
    }

    /// δ of each variable's own resource and the cross-coupling coefficient times the
    /// other resource's δ: (δ_k, μ_k·δ_other).
    fn coefficients(&self, c: Contacts) -> [(f64, f64); 3] {
        let d = |b: bool| if b { 1.0 } else { 0.0 };
        [
            (d(c.food), self.params.mu * d(c.water)),
            (d(c.water), self.params.mu_prime * d(c.food)),
            (d(c.nest), 0.0),
        ]
    }

    /// Eq 4's right-hand side at the current levels:
    ///
    /// dn/dt = −α·n + Q_n + μ·δh·n,   dh/dt = −α'·h + Q_h + μ'·δn·h,
    /// Q_n = β·(n_max − n)·δn − γ·(n − n_min)·(1 − δn),
    /// Q_h = β'·(h_max − h)·δh − γ'·(h − h_min)·(1 − δh),
    ///
    /// and for rest the same form without coupling, refilled at the nest.
    pub fn derivative(&self, contacts: Contacts) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (k, &(delta, cross)) in self.coefficients(contacts).iter().enumerate() {
            let v = self.variable(k);
            let x = self.level[k];
            out[k] = -v.alpha * x + v.beta * (v.max - x) * delta
                - v.gamma * (x - v.min) * (1.0 - delta)
                + cross * x;
        }
        out
    }

    /// The contacts that consume this step: all of them, or (with
    /// `consume_while_seeking`) those whose need is on.
    pub fn consuming(&self, contacts: Contacts) -> Contacts {
        if !self.params.consume_while_seeking {
            return contacts;
        }
        let on = |k: usize| self.drive[k] == Drive::Seeking;
        Contacts {
            food: contacts.food && on(0),
            water: contacts.water && on(1),
            nest: contacts.nest && on(2),
        }
    }

    /// One step of eq 4, then the motivations and the viability. With the contacts held
    /// over the step, each equation is linear in its own variable, dx/dt = A − k·x with
    /// A = β·x_max·δ + γ·x_min·(1 − δ) and k = α + β·δ + γ·(1 − δ) − μ·δ_other: it is
    /// integrated exactly, x(t+dt) = x·e^{−k·dt} + A·(1 − e^{−k·dt})/k.
    pub fn step(&mut self, contacts: Contacts, dt: f64) {
        let contacts = self.consuming(contacts);
        for (k, &(delta, cross)) in self.coefficients(contacts).iter().enumerate() {
            let v = self.variable(k);
            let a = v.beta * v.max * delta + v.gamma * v.min * (1.0 - delta);
            let rate = v.alpha + v.beta * delta + v.gamma * (1.0 - delta) - cross;
            let x = rate * dt;
            let phi = if x.abs() < 1e-12 {
                dt
            } else {
                -(-x).exp_m1() / rate
            };
            self.level[k] = self.level[k] * (-x).exp() + a * phi;
        }
        self.update_drives();
        self.check_viability();
    }

    fn update_drives(&mut self) {
        let (lt, ht) = (self.params.lt, self.params.ht);
        for (d, &x) in self.drive.iter_mut().zip(&self.level) {
            *d = if x < lt {
                Drive::Seeking
            } else if x > ht {
                Drive::Sated
            } else if *d == Drive::Seeking {
                Drive::Seeking
            } else {
                Drive::Off
            };
        }
    }

    fn check_viability(&mut self) {
        let [low, high] = self.params.viability;
        if self.level.iter().any(|&x| !(low..=high).contains(&x)) {
            self.alive = false;
        }
    }

    /// The signed motivation of a need, for the goal neurons (eq 2's Motiv_j, the
    /// sources of the diffusion). Ours: while Seeking, (HT − x)/(HT − viability low)
    /// in [0, 1], growing as the level falls; Off, 0; Sated, −(x − HT)/(x_max − HT) in
    /// [−1, 0], the strength of the repeller.
    pub fn motivation(&self, need: Need) -> f64 {
        let k = need as usize;
        let p = self.params;
        let x = self.level[k];
        match self.drive[k] {
            Drive::Off => 0.0,
            Drive::Seeking => ((p.ht - x) / (p.ht - p.viability[0])).clamp(0.0, 1.0),
            Drive::Sated => -((x - p.ht) / (self.variable(k).max - p.ht)).clamp(0.0, 1.0),
        }
    }

    /// The three signed motivations, in [`Need`] order.
    pub fn motivations(&self) -> [f64; 3] {
        [Need::Food, Need::Water, Need::Rest].map(|n| self.motivation(n))
    }
}

#[cfg(test)]
mod tests {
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
        e.step(everything, 1.0);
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
}
