//! [`HippocampusBrain`]: HMAX + colour + HD cells → the rate network → Mhdg → readout;
//! what it perceives, decides and learns. Its per-step control (Algorithm 1 in the
//! loop) is in `algorithm.rs`.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::decision::Decision;
use super::drive::DriveParams;
use super::log::Log;
use super::trial::{Events, Trial};
use crate::check::{count, finite, nested, Checked, FieldError, Validate};
use crate::hmax::{Hmax, HmaxParams};
use crate::rate::{
    HeadDirectionCells, Network, NetworkDescription, PopulationReadout, ReadoutParams, Reward,
};
use crate::senses::Image;
use crate::steering::Avoidance;

/// The most HMAX prototypes: 4,096, 16 times the paper's 256 (C2 costs prototypes ×
/// positions per view). The brain also refuses more than its V1shape area has units,
/// which would be dropped.
pub const MAX_PROTOTYPES: usize = 4_096;

/// The brain's own parameters (the network's are in its description).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HippocampusParams {
    /// Seed of the wiring and of the prototype sampling.
    pub seed: u64,
    /// HMAX prototypes in all, in 1..=[`MAX_PROTOTYPES`] and at most V1shape's units
    /// (256 fill the paper's 16 × 16 V1shape one to one).
    pub prototypes: usize,
    /// The first views the prototypes are sampled from (an equal share from each), in
    /// 1..=`prototypes`.
    pub prototype_views: usize,
    /// Silence the network before each view (each view's 13 cycles start from rest).
    pub reset_per_view: bool,
    /// Contrast-normalise C2 before V1shape: [(C2 − mean) / (max − mean)]⁺ over the
    /// prototypes, so V1shape carries which prototypes this view matches best (raw C2
    /// is high for every prototype on every view of the maze).
    pub shape_contrast: bool,
    /// The HMAX and colour front end (its colour vector at most V1color's units).
    pub hmax: HmaxParams,
    /// The Mhdg population readout; `n` must be Mhdg's units (60 in the paper; the
    /// Python constructor defaults it to the network's).
    pub readout: ReadoutParams,
    /// The zone (by index) whose presence under the robot is the reward at an arm's
    /// end: the hidden platform, felt by the paper's bottom IR sensor. It must be a
    /// `platform` zone of the arena.
    pub platform_zone: usize,
    /// Algorithm 1's motor part: driving along the arms, turning to look.
    pub drive: DriveParams,
}

impl Validate for HippocampusParams {
    fn validate(&self) -> Checked {
        count("prototypes", self.prototypes, 1, MAX_PROTOTYPES as u64)?;
        count(
            "prototype_views",
            self.prototype_views,
            1,
            self.prototypes as u64,
        )?;
        nested("hmax", &self.hmax)?;
        nested("readout", &self.readout)?;
        count("platform_zone", self.platform_zone, 0, u32::MAX as u64)?;
        nested("drive", &self.drive)
    }
}

impl Default for HippocampusParams {
    fn default() -> Self {
        Self {
            seed: 0,
            prototypes: 256,
            prototype_views: 4,
            reset_per_view: true,
            shape_contrast: true,
            hmax: HmaxParams::default(),
            readout: ReadoutParams::default(),
            platform_zone: 0,
            drive: DriveParams::default(),
        }
    }
}

/// Paper 003's nervous system (see the module documentation).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HippocampusBrain {
    /// Its parameters.
    pub params: HippocampusParams,
    pub(super) network: Network,
    pub(super) hmax: Hmax,
    readout: PopulationReadout,
    rng: ChaCha8Rng,
    /// Images perceived so far.
    views_seen: usize,
    /// Σ Mhdg over the views since the last decision.
    mhdg_sum: Vec<f32>,
    /// The compass headings (degrees) of those views.
    view_headings: Vec<f32>,
    /// The last decoded direction.
    decoded: Option<f32>,
    /// The trial under way (Algorithm 1's phase and what it saw and chose).
    #[serde(default)]
    pub(super) trial: Trial,
    /// The obstacle behaviour of the drives.
    #[serde(default)]
    pub(super) avoidance: Avoidance,
    /// This step's events, for `export` (not saved, not compared).
    #[serde(skip)]
    pub(super) events: Events,
    /// Inputs, reused.
    #[serde(skip)]
    buffers: Buffers,
    /// Snapshots and looks while recording (neither saved nor compared).
    #[serde(skip)]
    pub(super) log: Log,
}

#[derive(Clone, Debug, Default)]
struct Buffers {
    shape: Vec<f32>,
    colour: Vec<f32>,
    hd: Vec<f32>,
}

impl PartialEq for Buffers {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// The areas the brain drives or reads by name.
pub const REQUIRED_AREAS: [&str; 5] = ["V1shape", "V1color", "HD", "Mhdg", "CA1"];

impl HippocampusBrain {
    /// A brain wired from `description` (e.g. [`NetworkDescription::paper003`]). The
    /// error names the field: `network.…` for the description.
    pub fn new(params: HippocampusParams, description: &NetworkDescription) -> Checked<Self> {
        params.validate()?;
        let network = Network::new(description, params.seed).map_err(|e| e.under("network"))?;
        check::fits(&params, &network)?;
        let mhdg = params.readout.n;
        Ok(Self {
            params,
            network,
            hmax: Hmax::try_new(params.hmax).map_err(|e| e.under("hmax"))?,
            readout: PopulationReadout::new(params.readout),
            rng: ChaCha8Rng::seed_from_u64(params.seed ^ 0x4d41_5a45),
            views_seen: 0,
            mhdg_sum: vec![0.0; mhdg],
            view_headings: Vec::new(),
            decoded: None,
            trial: Trial::default(),
            avoidance: Avoidance::default(),
            events: Events::default(),
            buffers: Buffers::default(),
            log: Log::default(),
        })
    }

    /// The paper's network (`paper003.toml`) with `params`; panics if they do not fit it.
    pub fn paper003(params: HippocampusParams) -> Self {
        Self::new(params, &NetworkDescription::paper003()).expect("paper003 is valid")
    }

    /// Its parameters.
    pub fn params(&self) -> &HippocampusParams {
        &self.params
    }

    /// The rate network (areas, projections, weights).
    pub fn network(&self) -> &Network {
        &self.network
    }

    /// The visual front end.
    pub fn hmax(&self) -> &Hmax {
        &self.hmax
    }

    /// Images perceived so far.
    pub fn views_seen(&self) -> usize {
        self.views_seen
    }

    /// Σ Mhdg over the views since the last decision.
    pub fn mhdg_sum(&self) -> &[f32] {
        &self.mhdg_sum
    }

    /// The last decoded direction (degrees).
    pub fn decoded(&self) -> Option<f32> {
        self.decoded
    }

    /// Perceives `image` at compass heading `compass` (radians) and sets V1shape,
    /// V1color and HD. Among the first `prototype_views` images, samples its share of
    /// the prototypes from each first. A non-finite compass, or an image HMAX refuses
    /// (a side above `hmax::MAX_IMAGE_SIDE`), is an error naming `compass` or `image`.
    fn perceive(&mut self, image: &Image, compass: f64) -> Checked {
        finite("compass", compass)?;
        self.hmax
            .perceive(image)
            .map_err(|e| FieldError::new("image", e.0))?;
        if self.views_seen < self.params.prototype_views {
            let share = self.params.prototypes.div_ceil(self.params.prototype_views);
            let left = self
                .params
                .prototypes
                .saturating_sub(self.hmax.prototypes().len());
            self.hmax.sample_prototypes(share.min(left), &mut self.rng);
        }
        self.views_seen += 1;
        let net = &mut self.network;
        let b = &mut self.buffers;
        b.shape
            .resize(net.activity("V1shape").expect("checked").len(), 0.0);
        b.colour
            .resize(net.activity("V1color").expect("checked").len(), 0.0);
        self.hmax.v1shape_into(&mut b.shape);
        if self.params.shape_contrast {
            let n = self.hmax.c2().len().min(b.shape.len());
            contrast(&mut b.shape[..n]);
        }
        self.hmax.v1color_into(&mut b.colour);
        let hd = HeadDirectionCells {
            n: net.activity("HD").expect("checked").len(),
        };
        hd.activity(compass as f32, &mut b.hd);
        if self.params.reset_per_view {
            net.reset_activity();
        }
        let err = |e: crate::rate::NetworkError| FieldError::new("network", e.to_string());
        net.set_input("V1shape", &b.shape).map_err(err)?;
        net.set_input("V1color", &b.colour).map_err(err)?;
        net.set_input("HD", &b.hd).map_err(err)?;
        Ok(())
    }

    /// One view of Algorithm 1's look-around: perceive, run the network's cycles per
    /// input (13) with a BCM step after each (no reward; none with `learn` false, a
    /// probe), then add Mhdg to the sum.
    pub fn view(&mut self, image: &Image, compass: f64, learn: bool) -> Checked {
        self.perceive(image, compass)?;
        let n = self.network.cycles_per_input() as usize;
        self.run_cycles(n, learn.then_some(Reward::None));
        let m = self.network.activity("Mhdg").expect("checked");
        self.mhdg_sum.iter_mut().zip(m).for_each(|(s, &x)| *s += x);
        self.view_headings
            .push((compass.to_degrees() as f32).rem_euclid(360.0));
        Ok(())
    }

    /// Decoding(S_Mhdg): the readout's direction of the summed Mhdg restricted to the
    /// units within 45° of a viewed direction (so never back, which was not viewed),
    /// and the viewed direction where the readout's settled hill is highest. With no activity
    /// at all, the view whose heading has the most Mhdg activity. Clears the sum and
    /// the views. `None` when no view was given.
    pub fn decide(&mut self) -> Option<Decision> {
        if self.view_headings.is_empty() {
            return None;
        }
        // Only the viewed directions are candidates ("never back"): the units farther
        // than 45° from every view are masked before decoding.
        let n = self.mhdg_sum.len().max(1) as f32;
        let masked: Vec<f32> = (0..self.mhdg_sum.len())
            .map(|k| {
                let pref = 360.0 * k as f32 / n;
                let near = self
                    .view_headings
                    .iter()
                    .any(|&h| angle_between(h, pref) <= 45.0);
                if near {
                    self.mhdg_sum[k]
                } else {
                    0.0
                }
            })
            .collect();
        let decoded = self.readout.decode(&masked);
        let unit = |deg: f32| ((deg / 360.0 * n).round() as usize) % self.mhdg_sum.len();
        // The viewed direction where the settled hill is highest (the one nearest
        // the decoded peak unless the hill sits between two views); with no
        // activity, the view whose heading has the most Mhdg.
        let hill = if decoded.is_some() {
            self.readout.settle(&masked)
        } else {
            self.mhdg_sum.clone()
        };
        let choice = (0..self.view_headings.len())
            .max_by(|&a, &b| {
                let (ua, ub) = (unit(self.view_headings[a]), unit(self.view_headings[b]));
                hill[ua].total_cmp(&hill[ub]).then(b.cmp(&a))
            })
            .expect("non-empty");
        let d = Decision {
            decoded,
            choice,
            heading: self.view_headings[choice],
            mhdg: self.mhdg_sum.clone(),
        };
        self.decoded = decoded;
        self.mhdg_sum.fill(0.0);
        self.view_headings.clear();
        Some(d)
    }

    /// RewardUpdate and the 13 learning cycles at the end of the chosen arm: perceive
    /// `image` (the close view), then 13 × (one cycle, BCM + TD with a positive reward
    /// if `found`, else a negative one).
    pub fn reward(&mut self, image: &Image, compass: f64, found: bool) -> Checked {
        self.perceive(image, compass)?;
        let n = self.network.cycles_per_input() as usize;
        let r = if found {
            Reward::Positive
        } else {
            Reward::Negative
        };
        self.run_cycles(n, Some(r));
        Ok(())
    }

    /// `n` cycles, each followed by a learning step with `learn`'s reward if any; a
    /// snapshot of the recorded areas after each while recording.
    fn run_cycles(&mut self, n: usize, learn: Option<Reward>) {
        for _ in 0..n {
            self.network.cycle();
            if let Some(r) = learn {
                self.network.learn(r);
            }
            self.snapshot();
        }
    }

    /// CA1's activity for `image` seen at `compass` (rad), probed on a copy: from rest,
    /// perceived without sampling prototypes, the network's cycles per input run without
    /// learning. `None` if the image is refused. Nothing of `self` changes.
    pub fn ca1_probe(&self, image: &Image, compass: f64) -> Option<Vec<f32>> {
        let mut probe = self.clone();
        probe.network.reset_activity();
        probe.views_seen = probe.views_seen.max(probe.params.prototype_views);
        probe.perceive(image, compass).ok()?;
        let n = probe.network.cycles_per_input() as usize;
        probe.run_cycles(n, None);
        probe.network.activity("CA1").ok().map(<[f32]>::to_vec)
    }

    /// Forgets the decision under way (the views summed so far) and the network's
    /// activity; keeps what was learned. (`Brain::reset` also starts a new trial.)
    pub fn forget_decision(&mut self) {
        self.mhdg_sum.fill(0.0);
        self.view_headings.clear();
        self.network.reset_activity();
    }
}

#[path = "check.rs"]
mod check;

/// [(x − mean) / (max − mean)]⁺ in place (all 0 when flat).
fn contrast(x: &mut [f32]) {
    if x.is_empty() {
        return;
    }
    let mean = x.iter().sum::<f32>() / x.len() as f32;
    let max = x.iter().copied().fold(f32::MIN, f32::max);
    let span = max - mean;
    for v in x.iter_mut() {
        *v = if span > 1e-6 {
            ((*v - mean) / span).max(0.0)
        } else {
            0.0
        };
    }
}

/// |a − b| in degrees on the circle, in [0, 180].
fn angle_between(a: f32, b: f32) -> f32 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}
