//! Essential variables (paper 001, Section 6.1, eq 4): the nutrition level n and the
//! hydration level h, coupled ("eating induces thirst", "drinking reduces hunger"),
//! with a rest level that falls twice as fast; the comfort area between the thresholds
//! LT and HT switches the motivations on (under LT) and off, the goals becoming
//! repellers over HT; leaving the viability range is death.

use serde::{Deserialize, Serialize};

use crate::check::{all_finite64, finite, nested, non_negative, Checked, FieldError, Validate};

/// One essential variable's rates (per time unit of eq 4) and bounds (level units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariableParams {
    /// α (α'): the passive consumption, −α·x. Non-negative.
    pub alpha: f64,
    /// β (β'): the refill rate on the resource, β·(x_max − x)·δ. Non-negative.
    pub beta: f64,
    /// γ (γ'): the decay towards x_min off the resource, −γ·(x − x_min)·(1 − δ).
    /// Non-negative.
    pub gamma: f64,
    /// x_max (n_max, h_max), above `min`.
    pub max: f64,
    /// x_min (n_min, h_min).
    pub min: f64,
}

impl Validate for VariableParams {
    fn validate(&self) -> Checked {
        non_negative("alpha", self.alpha)?;
        non_negative("beta", self.beta)?;
        non_negative("gamma", self.gamma)?;
        finite("min", self.min)?;
        finite("max", self.max)?;
        if self.min < self.max {
            Ok(())
        } else {
            Err(FieldError::new(
                "max",
                format!("must be above min ({}), got {}", self.min, self.max),
            ))
        }
    }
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
#[serde(deny_unknown_fields)]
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
    /// Ours: 70. Above LT.
    pub ht: f64,
    /// The viability range [low, high]: outside it the animat dies. Ours: [10, 120].
    /// It holds [LT, HT] inside: low < LT and HT < high.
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

impl Validate for EssentialParams {
    fn validate(&self) -> Checked {
        nested("food", &self.food)?;
        nested("water", &self.water)?;
        nested("rest", &self.rest)?;
        finite("mu", self.mu)?;
        finite("mu_prime", self.mu_prime)?;
        finite("lt", self.lt)?;
        finite("ht", self.ht)?;
        if self.lt >= self.ht {
            return Err(FieldError::new(
                "lt",
                format!("must be under ht ({}), got {}", self.ht, self.lt),
            ));
        }
        all_finite64("viability", &self.viability)?;
        let [low, high] = self.viability;
        // One threshold outside the range is that threshold's error; both, the range's.
        let (lt_in, ht_in) = (low < self.lt, self.ht < high);
        if lt_in != ht_in {
            let (field, v) = if lt_in {
                ("ht", self.ht)
            } else {
                ("lt", self.lt)
            };
            return Err(FieldError::new(
                field,
                format!("must lie inside viability ({low}, {high}), got {v}"),
            ));
        }
        if !(lt_in && ht_in) {
            return Err(FieldError::new(
                "viability",
                format!(
                    "must contain [lt, ht] = [{}, {}], got [{low}, {high}]",
                    self.lt, self.ht
                ),
            ));
        }
        Ok(())
    }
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
#[serde(deny_unknown_fields)]
pub struct Contacts {
    /// On a food source (δn = 1).
    pub food: bool,
    /// On a water source (δh = 1).
    pub water: bool,
    /// At the nest (δr = 1).
    pub nest: bool,
}

impl Contacts {
    /// Whether any of the three holds.
    pub fn any(self) -> bool {
        self.food || self.water || self.nest
    }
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
#[serde(deny_unknown_fields)]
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

impl Validate for Essentials {
    /// The parameters and finite levels.
    fn validate(&self) -> Checked {
        nested("params", &self.params)?;
        all_finite64("level", &self.level)
    }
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
    /// integrated exactly, x(t+dt) = x·e^{−k·dt} + A·(1 − e^{−k·dt})/k. Returns the
    /// contacts that consumed ([`Self::consuming`]).
    pub fn step(&mut self, contacts: Contacts, dt: f64) -> Contacts {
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
        contacts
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
#[path = "essential_tests.rs"]
mod tests;
