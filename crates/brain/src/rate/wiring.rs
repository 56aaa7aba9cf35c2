//! Wiring a projection (Fig. 3): which presynaptic units each postsynaptic unit may see
//! (its receptive field), the connection probability, the initial weights, and the
//! sparse CSR storage that makes a cycle a sparse matrix–vector product.
//!
//! Mapping between areas of different shapes: postsynaptic unit (r, c) of an R × C area
//! looks at the presynaptic unit under its centre in an R' × C' area,
//! (⌊(r + ½)·R'/R⌋, ⌊(c + ½)·C'/C⌋), and its field is laid out around that unit on the
//! presynaptic grid, in presynaptic units, clipped at the borders (no wrap-around).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::topology::Topology;

/// Rows × columns of an area.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shape {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
}

impl Shape {
    /// A rows × cols shape.
    pub fn new(rows: usize, cols: usize) -> Self {
        Self { rows, cols }
    }

    /// Number of units.
    pub fn len(&self) -> usize {
        self.rows * self.cols
    }

    /// Whether the shape holds no unit.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Synapses onto each postsynaptic unit, compressed sparse rows: the synapses of unit
/// i are `pre[start[i]..start[i + 1]]` with weights `weight[..]` at the same indices.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Csr {
    /// Row starts, one per postsynaptic unit plus the end.
    pub start: Vec<u32>,
    /// Presynaptic unit of each synapse.
    pub pre: Vec<u32>,
    /// Weight of each synapse.
    pub weight: Vec<f32>,
}

impl Csr {
    /// Number of synapses.
    pub fn len(&self) -> usize {
        self.pre.len()
    }

    /// Whether there is no synapse.
    pub fn is_empty(&self) -> bool {
        self.pre.is_empty()
    }

    /// Number of postsynaptic units.
    pub fn rows(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    /// The synapse range of postsynaptic unit `i`.
    pub fn range(&self, i: usize) -> std::ops::Range<usize> {
        self.start[i] as usize..self.start[i + 1] as usize
    }

    /// Eq 2 for every postsynaptic unit: out_i = Σ_j w_ij·s_j.
    pub fn mat_vec(&self, s: &[f32], out: &mut [f32]) {
        for (i, o) in out.iter_mut().enumerate() {
            let r = self.range(i);
            let (pre, weight) = (&self.pre[r.clone()], &self.weight[r]);
            // Four partial sums: the adds of one sum would wait on each other.
            let mut acc = [0.0f32; 4];
            let (pc, wc) = (pre.chunks_exact(4), weight.chunks_exact(4));
            let (pr, wr) = (pc.remainder(), wc.remainder());
            for (p, w) in pc.zip(wc) {
                for k in 0..4 {
                    acc[k] += w[k] * s[p[k] as usize];
                }
            }
            let tail: f32 = pr.iter().zip(wr).map(|(&j, &w)| w * s[j as usize]).sum();
            *o = (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail;
        }
    }
}

/// The synapses of a [`Csr`] indexed by presynaptic unit: for unit j,
/// `synapse[start[j]..start[j + 1]]` are indices into the CSR arrays and `post[..]` the
/// postsynaptic units, so a cycle can push only the active units' outputs.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Csc {
    /// Column starts, one per presynaptic unit plus the end.
    pub start: Vec<u32>,
    /// Postsynaptic unit of each entry.
    pub post: Vec<u32>,
    /// Index of each entry's synapse in the CSR arrays.
    pub synapse: Vec<u32>,
}

impl Csc {
    /// The transpose index of `csr` for a presynaptic area of `pre_len` units.
    pub fn of(csr: &Csr, pre_len: usize) -> Self {
        let mut start = vec![0u32; pre_len + 1];
        for &j in &csr.pre {
            start[j as usize + 1] += 1;
        }
        for j in 0..pre_len {
            start[j + 1] += start[j];
        }
        let mut fill = start.clone();
        let mut post = vec![0u32; csr.len()];
        let mut synapse = vec![0u32; csr.len()];
        for i in 0..csr.rows() {
            for k in csr.range(i) {
                let j = csr.pre[k] as usize;
                let at = fill[j] as usize;
                post[at] = i as u32;
                synapse[at] = k as u32;
                fill[j] += 1;
            }
        }
        Self {
            start,
            post,
            synapse,
        }
    }

    /// Number of synapses leaving presynaptic unit `j`.
    pub fn degree(&self, j: usize) -> usize {
        (self.start[j + 1] - self.start[j]) as usize
    }

    /// Eq 2 from the active presynaptic units only: out_i = Σ_{j active} w_ij·s_j
    /// (the same sum as [`Csr::mat_vec`], in another order).
    pub fn push(&self, csr: &Csr, s: &[f32], active: &[u32], out: &mut [f32]) {
        out.fill(0.0);
        for &j in active {
            let sj = s[j as usize];
            let r = self.start[j as usize] as usize..self.start[j as usize + 1] as usize;
            for (&i, &k) in self.post[r.clone()].iter().zip(&self.synapse[r]) {
                out[i as usize] += csr.weight[k as usize] * sj;
            }
        }
    }
}

/// The presynaptic unit under the centre of postsynaptic unit (r, c).
pub fn centre(post: Shape, pre: Shape, r: usize, c: usize) -> (usize, usize) {
    let scale = |x: usize, from: usize, to: usize| {
        (((x as f64 + 0.5) * to as f64 / from as f64) as usize).min(to - 1)
    };
    (scale(r, post.rows, pre.rows), scale(c, post.cols, pre.cols))
}

/// The receptive field of postsynaptic unit `post_index`: the candidate presynaptic
/// units, in increasing index order, before the connection probability.
///
/// - Rectangular h × w: the block of n_h = max(1, round(h)) rows and n_w columns whose
///   row offsets from the centre are −⌊(n_h − 1)/2⌋ ..= ⌈(n_h − 1)/2⌉ (so 3 × 3 is the
///   centre and its 8 neighbours, 1 × 1 the centre alone, 1 × 6 offsets −2..=3).
/// - Doughnut r1 × r2: the units at Euclidean distance d (in presynaptic units) from
///   the centre with r1 ≤ d ≤ r2; with r1 > 0 the centre is excluded.
/// - Nontopo: all presynaptic units.
pub fn receptive_field(
    topology: Topology,
    pre: Shape,
    post: Shape,
    post_index: usize,
    out: &mut Vec<u32>,
) {
    out.clear();
    let (r, c) = (post_index / post.cols, post_index % post.cols);
    let (cr, cc) = centre(post, pre, r, c);
    let (cr, cc) = (cr as i64, cc as i64);
    let push_block = |out: &mut Vec<u32>,
                      r0: i64,
                      r1: i64,
                      c0: i64,
                      c1: i64,
                      keep: &dyn Fn(i64, i64) -> bool| {
        for a in r0.max(0)..=r1.min(pre.rows as i64 - 1) {
            for b in c0.max(0)..=c1.min(pre.cols as i64 - 1) {
                if keep(a - cr, b - cc) {
                    out.push((a as usize * pre.cols + b as usize) as u32);
                }
            }
        }
    };
    match topology {
        Topology::Rectangular { h, w } => {
            // Larger than twice the grid covers it from anywhere; the clamp keeps the
            // arithmetic small for absurd fields.
            let n_h = (h.round() as i64).clamp(1, 2 * pre.rows as i64 + 1);
            let n_w = (w.round() as i64).clamp(1, 2 * pre.cols as i64 + 1);
            let (lo_h, lo_w) = ((n_h - 1) / 2, (n_w - 1) / 2);
            push_block(
                out,
                cr - lo_h,
                cr - lo_h + n_h - 1,
                cc - lo_w,
                cc - lo_w + n_w - 1,
                &|_, _| true,
            );
        }
        Topology::Doughnut { r1, r2 } => {
            let reach = (r2.floor() as i64).min(pre.rows.max(pre.cols) as i64);
            let (lo, hi) = ((r1 as f64).powi(2), (r2 as f64).powi(2));
            push_block(
                out,
                cr - reach,
                cr + reach,
                cc - reach,
                cc + reach,
                &|dr, dc| {
                    let d2 = (dr * dr + dc * dc) as f64;
                    d2 >= lo - 1e-9 && d2 <= hi + 1e-9
                },
            );
        }
        Topology::Nontopo => out.extend(0..pre.len() as u32),
    }
}

/// Everything needed to wire one projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WiringSpec {
    /// Receptive field.
    pub topology: Topology,
    /// Presynaptic shape.
    pub pre: Shape,
    /// Postsynaptic shape.
    pub post: Shape,
    /// Connection probability of each candidate.
    pub probability: f32,
    /// Basic strength.
    pub strength: f32,
    /// Variation range.
    pub variation: f32,
    /// Whether pre and post are the same area (then no unit synapses onto itself).
    pub recurrent: bool,
}

/// The per-projection random generator: ChaCha8 seeded from the network seed, on a
/// stream derived from the projection's key (FNV-1a of "from->to#k", k counting the
/// earlier projections with the same pair), so adding or reordering other projections
/// leaves a projection's wiring unchanged.
pub fn projection_rng(seed: u64, key: &str) -> ChaCha8Rng {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in key.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(h);
    rng
}

/// Wire a projection: each candidate of each receptive field is kept with probability
/// P (one uniform draw per candidate, in postsynaptic then presynaptic index order) and
/// gets the weight strength + variation·(u − ½), u uniform in [0, 1), clipped to keep
/// the strength's sign.
pub fn wire(spec: &WiringSpec, rng: &mut ChaCha8Rng) -> Csr {
    let mut csr = Csr {
        start: Vec::with_capacity(spec.post.len() + 1),
        ..Csr::default()
    };
    csr.start.push(0);
    let mut field = Vec::new();
    for i in 0..spec.post.len() {
        receptive_field(spec.topology, spec.pre, spec.post, i, &mut field);
        for &j in &field {
            let keep = rng.random::<f32>() < spec.probability;
            if !keep || (spec.recurrent && j as usize == i) {
                continue;
            }
            let u: f32 = rng.random();
            let w = spec.strength + spec.variation * (u - 0.5);
            let w = if spec.strength >= 0.0 {
                w.max(0.0)
            } else {
                w.min(0.0)
            };
            csr.pre.push(j);
            csr.weight.push(w);
        }
        csr.start.push(csr.pre.len() as u32);
    }
    csr
}
