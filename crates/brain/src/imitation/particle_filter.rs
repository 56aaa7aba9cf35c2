//! The particle filters of Section II (after ref. [26]): one for the person, ξ^p = {x, y},
//! predicted by a random walk ("the direction of a person's motion is hard to predict"),
//! and one for the robot, ξ^r = {x, y, o}, predicted from the robot's own motor commands.
//! Both are weighted by detections in PIXEL coordinates of the uncalibrated ceiling
//! camera, with a Gaussian likelihood in pixels, and resampled systematically.
//!
//! The robot's orientation o is never observed: particles whose o disagrees with the
//! motion the detections show drift away from them and lose their weight, so o becomes
//! consistent once the robot walks.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// Parameters of both filters. None are in the paper (its filters are ref. [5]'s); all
/// are ours, in pixels of the camera image and seconds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParticleParams {
    /// Particles per filter. Ours: 200.
    pub particles: usize,
    /// σ of the Gaussian detection likelihood (px). Ours: 10 px (about a person's
    /// bounding-box half-width in a fish-eye image of a room).
    pub detection_sigma: f32,
    /// The person's random walk: σ of the displacement per √s (px/√s). Ours: 60, so
    /// that a walk of ~1 m/s at ~80 px/m stays inside the cloud at 10 Hz.
    pub person_walk: f32,
    /// Diffusion of the robot's position per √s on top of its commanded motion (px/√s).
    /// Ours: 3 (the commanded motion, not diffusion, must dominate for o to be learnt).
    pub robot_walk: f32,
    /// Diffusion of the robot's orientation per √s (rad/√s). Ours: 0.15.
    pub robot_turn_noise: f32,
    /// Relative σ of the commanded step length in pixels: the spread of the local
    /// pixels-per-metre scale of the fish-eye image around `Camera::pixels_per_metre`.
    /// Ours: 0.3.
    pub scale_noise: f32,
    /// Resample when the effective sample size falls under this fraction of the
    /// particles. Ours: 0.5 (the usual choice).
    pub resample_below: f32,
    /// The filter is lost when no particle lies within this many `detection_sigma` of
    /// a detection; it then restarts around the detection (a person entering the room,
    /// the first sight of the robot). Ours: 3.
    pub lost_sigmas: f32,
    /// At each resampling, this fraction of the particles is drawn afresh around the
    /// detection (with a random orientation for the robot), so that the unobserved
    /// orientation keeps candidates and a wrong mode can be left. Ours: 0.05.
    pub inject: f32,
}

impl Default for ParticleParams {
    fn default() -> Self {
        Self {
            particles: 200,
            detection_sigma: 10.0,
            person_walk: 60.0,
            robot_walk: 3.0,
            robot_turn_noise: 0.15,
            scale_noise: 0.3,
            resample_below: 0.5,
            lost_sigmas: 3.0,
            inject: 0.05,
        }
    }
}

impl ParticleParams {
    /// Checks the ranges.
    pub fn validate(&self) -> Result<(), String> {
        if self.particles == 0 || self.particles > u32::MAX as usize {
            return Err(format!(
                "particles.particles must be in [1, 2^32), got {}",
                self.particles
            ));
        }
        for (name, v) in [
            ("detection_sigma", self.detection_sigma),
            ("person_walk", self.person_walk),
            ("robot_walk", self.robot_walk),
            ("robot_turn_noise", self.robot_turn_noise),
            ("scale_noise", self.scale_noise),
        ] {
            let ok = if name == "detection_sigma" {
                v.is_finite() && v > 0.0
            } else {
                v.is_finite() && v >= 0.0
            };
            if !ok {
                return Err(format!(
                    "particles.{name} must be finite and positive, got {v}"
                ));
            }
        }
        if !(self.lost_sigmas.is_finite() && self.lost_sigmas > 0.0) {
            return Err(format!(
                "particles.lost_sigmas must be finite and positive, got {}",
                self.lost_sigmas
            ));
        }
        if !(0.0..=1.0).contains(&self.inject) {
            return Err(format!(
                "particles.inject must be in [0, 1], got {}",
                self.inject
            ));
        }
        if !(0.0..=1.0).contains(&self.resample_below) {
            return Err(format!(
                "particles.resample_below must be in [0, 1], got {}",
                self.resample_below
            ));
        }
        Ok(())
    }
}

/// How the robot's metric motion appears in the uncalibrated image. The camera is never
/// calibrated; these two numbers are the only assumption about it (see DECISIONS.md).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// Assumed pixels per metre on the floor, one number for the whole image; the
    /// fish-eye's varying scale is absorbed by `ParticleParams::scale_noise`. Ours: 80.
    pub pixels_per_metre: f32,
    /// +1 when a counter-clockwise turn on the floor increases the image angle
    /// atan2(Δrow, Δcolumn), −1 when it decreases it: a ceiling camera's image with rows
    /// growing downwards mirrors the floor, hence ours −1 (it is also why eq 20 turns by
    /// −c when the desired image angle is larger).
    pub handedness: f32,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            pixels_per_metre: 80.0,
            handedness: -1.0,
        }
    }
}

impl Camera {
    /// Checks the ranges.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.pixels_per_metre.is_finite() && self.pixels_per_metre > 0.0) {
            return Err(format!(
                "camera.pixels_per_metre must be finite and positive, got {}",
                self.pixels_per_metre
            ));
        }
        if self.handedness != 1.0 && self.handedness != -1.0 {
            return Err(format!(
                "camera.handedness must be 1 or -1, got {}",
                self.handedness
            ));
        }
        Ok(())
    }
}

/// Weighted particles in the image plane: what eqs 1 and 5 read.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Particles {
    /// Positions ξ_j (px).
    pub xy: Vec<[f32; 2]>,
    /// Weights w_j, summing to 1.
    pub weights: Vec<f32>,
}

impl Particles {
    /// `n` particles spread uniformly over an image of `size` = [columns, rows] px.
    fn uniform(n: usize, size: [f32; 2], rng: &mut ChaCha8Rng) -> Self {
        let xy = (0..n)
            .map(|_| [rng.random::<f32>() * size[0], rng.random::<f32>() * size[1]])
            .collect();
        Self {
            xy,
            weights: vec![1.0 / n as f32; n],
        }
    }

    /// The weighted mean position (px).
    pub fn mean(&self) -> [f32; 2] {
        let mut m = [0.0_f64; 2];
        for (p, &w) in self.xy.iter().zip(&self.weights) {
            m[0] += (w * p[0]) as f64;
            m[1] += (w * p[1]) as f64;
        }
        [m[0] as f32, m[1] as f32]
    }

    /// Multiplies each weight by the Gaussian likelihood of a detection at `z` (px)
    /// and renormalises. Done in the log domain so that a detection far from every
    /// particle still leaves the nearest ones weighted rather than all weights zero.
    fn weigh(&mut self, z: [f32; 2], sigma: f32) {
        let k = 1.0 / (2.0 * sigma * sigma);
        let mut top = f32::NEG_INFINITY;
        let logs: Vec<f32> = self
            .xy
            .iter()
            .zip(&self.weights)
            .map(|(p, &w)| {
                let d2 = (p[0] - z[0]).powi(2) + (p[1] - z[1]).powi(2);
                let l = w.ln() - k * d2;
                top = top.max(l);
                l
            })
            .collect();
        if !top.is_finite() {
            return;
        }
        let mut sum = 0.0;
        for (w, l) in self.weights.iter_mut().zip(&logs) {
            *w = (l - top).exp();
            sum += *w;
        }
        for w in &mut self.weights {
            *w /= sum;
        }
    }

    /// The measurement update for a detection at `z` (px): weighting, then, when the
    /// effective sample size is low, systematic resampling with a few fresh particles;
    /// or a restart around `z` when the filter is lost. Returns where each particle now
    /// comes from (`Some(old index)`, or `None` for a fresh one), or `None` when the
    /// particles were only reweighted.
    fn update(
        &mut self,
        z: [f32; 2],
        p: &ParticleParams,
        rng: &mut ChaCha8Rng,
    ) -> Option<Vec<Option<usize>>> {
        let n = self.xy.len();
        let reach = (p.lost_sigmas * p.detection_sigma).powi(2);
        let lost = self
            .xy
            .iter()
            .all(|q| (q[0] - z[0]).powi(2) + (q[1] - z[1]).powi(2) > reach);
        let fresh = |xy: &mut [f32; 2], rng: &mut ChaCha8Rng| {
            let (a, b): (f32, f32) = (StandardNormal.sample(rng), StandardNormal.sample(rng));
            *xy = [z[0] + p.detection_sigma * a, z[1] + p.detection_sigma * b];
        };
        if lost {
            for xy in &mut self.xy {
                fresh(xy, rng);
            }
            self.weights.fill(1.0 / n as f32);
            return Some(vec![None; n]);
        }
        self.weigh(z, p.detection_sigma);
        if self.effective() >= p.resample_below * n as f32 {
            return None;
        }
        let mut source: Vec<Option<usize>> = systematic(&self.weights, rng)
            .into_iter()
            .map(Some)
            .collect();
        self.xy = source.iter().flatten().map(|&i| self.xy[i]).collect();
        for _ in 0..(p.inject * n as f32).round() as usize {
            let k = rng.random_range(0..n);
            fresh(&mut self.xy[k], rng);
            source[k] = None;
        }
        self.weights.fill(1.0 / n as f32);
        Some(source)
    }

    /// Effective sample size 1 / Σ w².
    pub fn effective(&self) -> f32 {
        1.0 / self.weights.iter().map(|w| w * w).sum::<f32>()
    }
}

/// Systematic (low-variance) resampling: the indices of the particles to keep, one
/// comb of N evenly spaced teeth with a single random offset laid over the cumulative
/// weights.
pub fn systematic(weights: &[f32], rng: &mut ChaCha8Rng) -> Vec<usize> {
    let n = weights.len();
    let step = 1.0 / n as f64;
    let mut u = rng.random::<f64>() * step;
    let mut out = Vec::with_capacity(n);
    let mut cum = 0.0_f64;
    let mut i = 0;
    for (j, &w) in weights.iter().enumerate() {
        cum += w as f64;
        while u < cum && out.len() < n {
            out.push(j);
            u += step;
        }
        i = j;
    }
    // Rounding can leave the comb's last teeth past the sum: they take the last one.
    while out.len() < n {
        out.push(i);
    }
    out
}

/// Checks a loaded particle set: as many finite positions as weights, and weights
/// that can be normalised.
fn check_loaded(p: &ParticleParams, particles: &Particles, extra: usize) -> Result<(), String> {
    p.validate()?;
    let n = particles.xy.len();
    let sum: f32 = particles.weights.iter().sum();
    if n == 0 || particles.weights.len() != n || extra != n {
        return Err(format!(
            "particles: {n} positions, {} weights and {extra} states must agree",
            particles.weights.len()
        ));
    }
    let finite = particles.xy.iter().flatten().all(|v| v.is_finite())
        && particles.weights.iter().all(|w| w.is_finite() && *w >= 0.0);
    if !(finite && sum > 0.0 && sum.is_finite()) {
        return Err("particles must be finite with positive total weight".to_string());
    }
    Ok(())
}

/// The person's filter: ξ^p = {x, y} (px), random-walk prediction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "StoredPerson")]
pub struct PersonFilter {
    params: ParticleParams,
    particles: Particles,
    rng: ChaCha8Rng,
}

/// The serialised form, checked on the way in.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StoredPerson {
    params: ParticleParams,
    particles: Particles,
    rng: ChaCha8Rng,
}

impl TryFrom<StoredPerson> for PersonFilter {
    type Error = String;

    fn try_from(s: StoredPerson) -> Result<Self, String> {
        check_loaded(&s.params, &s.particles, s.particles.xy.len())?;
        Ok(Self {
            params: s.params,
            particles: s.particles,
            rng: s.rng,
        })
    }
}

impl PersonFilter {
    /// Particles spread uniformly over an image of `size` = [columns, rows] px, with
    /// their own random stream.
    pub fn new(params: ParticleParams, size: [f32; 2], seed: u64) -> Result<Self, String> {
        params.validate()?;
        check_size(size)?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let particles = Particles::uniform(params.particles, size, &mut rng);
        Ok(Self {
            params,
            particles,
            rng,
        })
    }

    /// The particles.
    pub fn particles(&self) -> &Particles {
        &self.particles
    }

    /// The estimate: the weighted mean (px).
    pub fn estimate(&self) -> [f32; 2] {
        self.particles.mean()
    }

    /// One step of `dt` seconds: random-walk prediction, then, when the person was
    /// detected at `detection` (px), weighting and resampling. A missed detection
    /// (`None`) only predicts, so the cloud spreads until the person is seen again.
    pub fn step(&mut self, dt: f32, detection: Option<[f32; 2]>) {
        let s = self.params.person_walk * dt.max(0.0).sqrt();
        for p in &mut self.particles.xy {
            let (a, b): (f32, f32) = (
                StandardNormal.sample(&mut self.rng),
                StandardNormal.sample(&mut self.rng),
            );
            p[0] += s * a;
            p[1] += s * b;
        }
        if let Some(z) = detection.filter(|z| z[0].is_finite() && z[1].is_finite()) {
            self.particles.update(z, &self.params, &mut self.rng);
        }
    }
}

/// The robot's filter: ξ^r = {x, y, o} (px, px, image angle in rad), predicted from
/// the motor command through the `Camera` model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "StoredRobot")]
pub struct RobotFilter {
    params: ParticleParams,
    camera: Camera,
    particles: Particles,
    /// o_j: image angle atan2(Δrow, Δcolumn) of each particle's heading, in [0, 2π).
    orientation: Vec<f32>,
    rng: ChaCha8Rng,
}

/// The serialised form, checked on the way in.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StoredRobot {
    params: ParticleParams,
    camera: Camera,
    particles: Particles,
    orientation: Vec<f32>,
    rng: ChaCha8Rng,
}

impl TryFrom<StoredRobot> for RobotFilter {
    type Error = String;

    fn try_from(s: StoredRobot) -> Result<Self, String> {
        check_loaded(&s.params, &s.particles, s.orientation.len())?;
        s.camera.validate()?;
        if s.orientation.iter().any(|o| !o.is_finite()) {
            return Err("robot particles' orientations must be finite".to_string());
        }
        Ok(Self {
            params: s.params,
            camera: s.camera,
            particles: s.particles,
            orientation: s.orientation,
            rng: s.rng,
        })
    }
}

impl RobotFilter {
    /// Particles spread uniformly over the image with uniform orientations.
    pub fn new(
        params: ParticleParams,
        camera: Camera,
        size: [f32; 2],
        seed: u64,
    ) -> Result<Self, String> {
        params.validate()?;
        camera.validate()?;
        check_size(size)?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let particles = Particles::uniform(params.particles, size, &mut rng);
        let orientation = (0..params.particles)
            .map(|_| rng.random::<f32>() * std::f32::consts::TAU)
            .collect();
        Ok(Self {
            params,
            camera,
            particles,
            orientation,
            rng,
        })
    }

    /// The particles' positions and weights.
    pub fn particles(&self) -> &Particles {
        &self.particles
    }

    /// The particles' orientations o_j (rad, image angle).
    pub fn orientations(&self) -> &[f32] {
        &self.orientation
    }

    /// The estimate (x, y, o): weighted mean position and circular mean orientation,
    /// O^p of eq 20.
    pub fn estimate(&self) -> [f32; 3] {
        let [x, y] = self.particles.mean();
        let (mut s, mut c) = (0.0_f32, 0.0_f32);
        for (&o, &w) in self.orientation.iter().zip(&self.particles.weights) {
            s += w * o.sin();
            c += w * o.cos();
        }
        [x, y, s.atan2(c).rem_euclid(std::f32::consts::TAU)]
    }

    /// One step of `dt` seconds under the command `forward` (m/s) and `turn` (rad/s,
    /// counter-clockwise on the floor): each particle turns by handedness·turn·dt and
    /// advances forward·dt·pixels_per_metre·(1 + scale noise) px along its own o, plus
    /// diffusion; then weighting by `detection` (px) and resampling as the person's.
    pub fn step(&mut self, dt: f32, forward: f32, turn: f32, detection: Option<[f32; 2]>) {
        let p = self.params;
        let dt = dt.max(0.0);
        let root = dt.sqrt();
        let (forward, turn) = (finite_or_zero(forward), finite_or_zero(turn));
        let step = forward * dt * self.camera.pixels_per_metre;
        for (xy, o) in self.particles.xy.iter_mut().zip(&mut self.orientation) {
            let n: [f32; 4] = std::array::from_fn(|_| StandardNormal.sample(&mut self.rng));
            *o = (*o + self.camera.handedness * turn * dt + p.robot_turn_noise * root * n[0])
                .rem_euclid(std::f32::consts::TAU);
            let len = step * (1.0 + p.scale_noise * n[1]);
            xy[0] += len * o.cos() + p.robot_walk * root * n[2];
            xy[1] += len * o.sin() + p.robot_walk * root * n[3];
        }
        if let Some(z) = detection.filter(|z| z[0].is_finite() && z[1].is_finite()) {
            if let Some(source) = self.particles.update(z, &p, &mut self.rng) {
                let old = std::mem::take(&mut self.orientation);
                self.orientation = source
                    .iter()
                    .map(|s| match s {
                        Some(i) => old[*i],
                        None => self.rng.random::<f32>() * std::f32::consts::TAU,
                    })
                    .collect();
            }
        }
    }
}

fn finite_or_zero(v: f32) -> f32 {
    if v.is_finite() {
        v
    } else {
        0.0
    }
}

fn check_size(size: [f32; 2]) -> Result<(), String> {
    if size.iter().all(|s| s.is_finite() && *s > 0.0) {
        Ok(())
    } else {
        Err(format!(
            "image size must be finite and positive, got {size:?}"
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SIZE: [f32; 2] = [640.0, 480.0];

    fn noisy(rng: &mut ChaCha8Rng, z: [f32; 2], s: f32) -> [f32; 2] {
        let (a, b): (f32, f32) = (StandardNormal.sample(rng), StandardNormal.sample(rng));
        [z[0] + s * a, z[1] + s * b]
    }

    fn dist(a: [f32; 2], b: [f32; 2]) -> f32 {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
    }

    #[test]
    fn the_person_filter_converges_from_a_spread_start() {
        let mut f = PersonFilter::new(ParticleParams::default(), SIZE, 5).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let start = f.estimate();
        let truth = [500.0, 100.0];
        assert!(dist(start, truth) > 100.0, "starts spread over the image");
        for _ in 0..30 {
            f.step(0.1, Some(noisy(&mut rng, truth, 5.0)));
        }
        assert!(dist(f.estimate(), truth) < 6.0, "{:?}", f.estimate());
        let sum: f32 = f.particles().weights.iter().sum();
        assert!((sum - 1.0).abs() < 1e-4);
    }

    #[test]
    fn a_missed_detection_only_predicts() {
        let mut f = PersonFilter::new(ParticleParams::default(), SIZE, 5).unwrap();
        for _ in 0..30 {
            f.step(0.1, Some([300.0, 300.0]));
        }
        let spread = |f: &PersonFilter| {
            let m = f.estimate();
            f.particles().xy.iter().map(|p| dist(*p, m)).sum::<f32>()
        };
        let (before, weights) = (spread(&f), f.particles().weights.clone());
        f.step(0.1, None);
        f.step(0.1, Some([f32::NAN, 0.0]));
        assert_eq!(f.particles().weights, weights, "weights untouched");
        assert!(spread(&f) > before, "the cloud spreads");
        assert!(dist(f.estimate(), [300.0, 300.0]) < 10.0);
    }

    /// The robot walking a curve under a known command, in the image the `Camera`
    /// describes (the filter's own model, without its noise).
    #[test]
    fn the_robot_filter_finds_position_and_the_unobserved_orientation() {
        let cam = Camera::default();
        let mut f = RobotFilter::new(ParticleParams::default(), cam, SIZE, 11).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        let (mut x, mut y, mut o) = (150.0_f32, 200.0_f32, 0.3_f32);
        let (dt, forward, turn) = (0.1, 0.4, 0.15);
        for _ in 0..80 {
            o += cam.handedness * turn * dt;
            x += forward * dt * cam.pixels_per_metre * o.cos();
            y += forward * dt * cam.pixels_per_metre * o.sin();
            f.step(dt, forward, turn, Some(noisy(&mut rng, [x, y], 3.0)));
        }
        let [ex, ey, eo] = f.estimate();
        assert!(dist([ex, ey], [x, y]) < 8.0, "({ex}, {ey}) vs ({x}, {y})");
        let err = crate::steering::wrap((eo - o) as f64).abs();
        assert!(
            err < 0.25,
            "orientation {eo} vs {}",
            o.rem_euclid(std::f32::consts::TAU)
        );
    }

    #[test]
    fn same_seed_same_bits_and_a_saved_filter_continues_identically() {
        let run = |seed| {
            let mut f =
                RobotFilter::new(ParticleParams::default(), Camera::default(), SIZE, seed).unwrap();
            for t in 0..20 {
                let z = (t % 3 != 0).then_some([100.0 + t as f32, 100.0]);
                f.step(0.1, 0.2, 0.1, z);
            }
            f
        };
        let (a, b) = (run(1), run(1));
        assert_eq!(a, b);
        assert_ne!(a, run(2));
        let json = serde_json::to_string(&a).unwrap();
        let mut back: RobotFilter = serde_json::from_str(&json).unwrap();
        let mut a = a;
        a.step(0.1, 0.2, 0.0, Some([130.0, 100.0]));
        back.step(0.1, 0.2, 0.0, Some([130.0, 100.0]));
        assert_eq!(a, back);
        // A file with one orientation too few is refused, not a later panic.
        let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
        v["orientation"].as_array_mut().unwrap().pop();
        assert!(serde_json::from_value::<RobotFilter>(v).is_err());
    }

    #[test]
    fn systematic_resampling_keeps_the_weighted_counts() {
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let keep = systematic(&[0.5, 0.25, 0.0, 0.25], &mut rng);
        let count = |i| keep.iter().filter(|&&k| k == i).count();
        assert_eq!((count(0), count(1), count(2), count(3)), (2, 1, 0, 1));
    }

    #[test]
    fn bad_parameters_are_errors_naming_the_field() {
        let p = ParticleParams {
            particles: 0,
            ..ParticleParams::default()
        };
        assert!(PersonFilter::new(p, SIZE, 0)
            .unwrap_err()
            .contains("particles.particles"));
        let cam = Camera {
            pixels_per_metre: -1.0,
            ..Camera::default()
        };
        let e = RobotFilter::new(ParticleParams::default(), cam, SIZE, 0).unwrap_err();
        assert!(e.contains("camera.pixels_per_metre"));
        assert!(PersonFilter::new(ParticleParams::default(), [0.0, 1.0], 0).is_err());
    }
}
