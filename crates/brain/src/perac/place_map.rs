//! The cognitive map of places (paper 001, Section 5, eq 3; appendix): links between
//! successively recognised places learned by a Hebbian rule modulated by the change of
//! reward and slowly forgotten; goal diffusion by the max rule, equivalent to
//! Bellman–Ford on −log W; gradient following by choosing the most active neighbour,
//! with the inhibition of each sub-goal once reached; and the appendix's signed
//! diffusion, in which sated goals repel (active exploration).

use serde::{Deserialize, Serialize};

/// Parameters of eq 3.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MapParams {
    /// C, the constant reinforcement of a link between successive places ("C = 1 in our
    /// simulations", Section 5).
    pub c: f32,
    /// λ, the passive forgetting rate of every link ("a very low positive value"), per
    /// time unit. Ours: 3·10⁻⁴ per step, read from the garbled appendix ("0 0003").
    pub lambda: f32,
    /// τ, the time constant of the trace Ā_i that holds a place's activity after its
    /// recognition began (time units). Ours: 20 steps (the extraction gives none).
    pub trace_tau: f32,
}

impl Default for MapParams {
    fn default() -> Self {
        Self {
            c: 1.0,
            lambda: 3e-4,
            trace_tau: 20.0,
        }
    }
}

/// Links weaker than this are removed (they no longer carry a usable gradient).
pub const PRUNE: f32 = 1e-6;

/// How a diffusion ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Diffusion {
    /// Synchronous sweeps over the map, the last one included (the sweep that found the
    /// activity stable, when it converged).
    pub sweeps: usize,
    /// Whether the activity stabilised.
    pub converged: bool,
}

/// The map: W_ij ("from the place P_i it is possible to reach directly the place P_j")
/// and the traces Ā of the two most recently recognised places.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PlaceMap {
    /// λ, C, τ.
    pub params: MapParams,
    /// `links[i]`: (j, W_ij), sorted by j, W_ij in (0, 1].
    pub links: Vec<Vec<(u32, f32)>>,
    /// Ā: (place, trace) of the current and the previous winner, at most two.
    pub trace: Vec<(u32, f32)>,
    /// The last recognised place i* (kept through steps where none is recognised, so
    /// a brief loss of recognition does not break the link to the next place).
    pub winner: Option<usize>,
}

/// (1 − e^{−k·dt}) / k, and dt when k·dt is tiny.
fn phi(k: f32, dt: f32) -> f32 {
    let x = k * dt;
    if x.abs() < 1e-6 {
        dt
    } else {
        -(-x).exp_m1() / k
    }
}

impl PlaceMap {
    /// An empty map.
    pub fn new(params: MapParams) -> Self {
        Self {
            params,
            ..Self::default()
        }
    }

    /// Number of places.
    pub fn len(&self) -> usize {
        self.links.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.links.is_empty()
    }

    /// Grows to `n` places.
    pub fn resize(&mut self, n: usize) {
        if n > self.links.len() {
            self.links.resize(n, Vec::new());
        }
    }

    /// Number of links.
    pub fn synapses(&self) -> usize {
        self.links.iter().map(Vec::len).sum()
    }

    /// W_ij, or 0.
    pub fn weight(&self, i: usize, j: usize) -> f32 {
        self.links
            .get(i)
            .and_then(|row| {
                row.binary_search_by_key(&(j as u32), |e| e.0)
                    .ok()
                    .map(|k| row[k].1)
            })
            .unwrap_or(0.0)
    }

    /// Sets W_ij (a weight ≤ PRUNE removes the link; i = j is ignored). For building
    /// maps by hand, loading them, or benches.
    pub fn set_link(&mut self, i: usize, j: usize, w: f32) {
        if i == j {
            return;
        }
        self.resize(i.max(j) + 1);
        let row = &mut self.links[i];
        match row.binary_search_by_key(&(j as u32), |e| e.0) {
            Ok(k) if w > PRUNE => row[k].1 = w,
            Ok(k) => {
                row.remove(k);
            }
            Err(k) if w > PRUNE => row.insert(k, (j as u32, w)),
            Err(_) => {}
        }
    }

    /// Ā_i.
    pub fn trace_of(&self, i: usize) -> f32 {
        self.trace
            .iter()
            .find(|t| t.0 as usize == i)
            .map_or(0.0, |t| t.1)
    }

    /// One time step of eq 3 given the recognised place i* = argmax_i Act_Pi (`winner`,
    /// A^p_i = 1 for i = i*, 0 otherwise) and the reward change dR/dt (`reward_rate`):
    ///
    /// dW_ij/dt = −λ·W_ij + (C + dR/dt)·(1 − W_ij)·Ā^p_i·A^p_j, for i ≠ j.
    ///
    /// Ā^p_i is the "time integration" that holds A^p_i to a non-null value until the
    /// next place is recognised, and decreases with time: a "raw measure of the distance
    /// between i and j". Ours: Ā_i = 1 when P_i becomes the winner, then decays as
    /// e^{−t/τ}; when a new place wins, only its trace and the previous winner's are
    /// kept, so links join successively recognised places. With `winner` None no
    /// place is recognised (A = 0): the traces decay and links are only forgotten.
    ///
    /// With Ā and A held over the step, eq 3 is linear in W: it is integrated exactly,
    /// W(t+dt) = W·e^{−k·dt} + a·(1 − e^{−k·dt})/k with a = (C + dR/dt)·Ā_i·A_j and
    /// k = λ + a, so W stays in [0, 1) for any dt (a link learned under a negative
    /// reinforcement that outweighs C decays towards 0, clipped there).
    pub fn step(&mut self, winner: Option<usize>, reward_rate: f32, dt: f32) {
        let p = self.params;
        // Traces: decay, then the onset of a newly recognised place.
        let decay = (-dt / p.trace_tau).exp();
        for t in &mut self.trace {
            t.1 *= decay;
        }
        if let Some(j) = winner {
            self.resize(j + 1);
            if self.winner != Some(j) {
                let previous = self
                    .winner
                    .and_then(|w| self.trace.iter().find(|t| t.0 as usize == w).copied());
                self.trace.clear();
                self.trace.extend(previous);
                self.trace.push((j as u32, 1.0));
            }
            self.winner = winner;
        }
        // The Hebbian term onto the winner j from the traced places i ≠ j, integrated
        // exactly with the forgetting of the same link.
        let mut learned: Vec<(usize, usize, f32)> = Vec::new();
        if let Some(j) = winner {
            let gain = p.c + reward_rate;
            for &(i, ai) in &self.trace {
                let i = i as usize;
                if i == j || ai <= 0.0 {
                    continue;
                }
                let a = gain * ai;
                let k = p.lambda + a;
                let w0 = self.weight(i, j);
                learned.push((
                    i,
                    j,
                    (w0 * (-k * dt).exp() + a * phi(k, dt)).clamp(0.0, 1.0),
                ));
            }
        }
        // Passive forgetting of every other link: W ← W·e^{−λ·dt}.
        let forget = (-p.lambda * dt).exp();
        for row in &mut self.links {
            for e in row.iter_mut() {
                e.1 *= forget;
            }
            row.retain(|e| e.1 > PRUNE);
        }
        for (i, j, w) in learned {
            self.set_link(i, j, w);
        }
    }

    /// The goal diffusion of Section 5 iterated to stability: with the goal neurons set
    /// by the motivations (`sources`, G_i0 ∝ motivation, 0 elsewhere), every sweep sets
    /// synchronously
    ///
    /// G_i ← max(s_i, max_j W_ij·G_j),
    ///
    /// the extraction's "∀j, G_j ← max_i(W_ij·G_i)" read along the links' meaning (W_ij:
    /// from P_i one reaches P_j, so the activity of P_j flows back to P_i), with the goal
    /// neurons kept by their motivation. Because every W ≤ 1, G_i is the largest product
    /// of weights over the paths from i to a goal, i.e. exp(−d_i) with d_i the shortest
    /// distance to a goal under the costs −log W_ij (Bellman–Ford): the activity is
    /// stable after at most N sweeps (N − 1 that change something, paths having at most
    /// N − 1 links, and one that finds it stable). Negative sources count as 0 here (see
    /// [`Self::diffuse_signed`]).
    pub fn diffuse(&self, sources: &[f32], out: &mut Vec<f32>) -> Diffusion {
        let n = self.links.len();
        let s = |i: usize| sources.get(i).copied().unwrap_or(0.0).max(0.0);
        out.clear();
        out.extend((0..n).map(s));
        let mut next = vec![0.0_f32; n];
        let mut sweeps = 0;
        let mut changed = n > 0;
        while changed && sweeps <= n {
            sweeps += 1;
            changed = false;
            for (i, row) in self.links.iter().enumerate() {
                let mut v = s(i);
                for &(j, w) in row {
                    v = v.max(w * out[j as usize]);
                }
                changed |= v != out[i];
                next[i] = v;
            }
            std::mem::swap(out, &mut next);
        }
        Diffusion {
            sweeps,
            converged: !changed,
        }
    }

    /// The appendix's diffusion of positive and negative goal activity (sated goals
    /// become repellers, for "an active exploration behavior"):
    ///
    /// G_i ← max_j(W_ij·(G_j)⁺) − max_j(W_ij·(G_j)⁻), with (x)⁺ = x if x > 0, 0
    /// otherwise, and (x)⁻ = (−x)⁺,
    ///
    /// the goal neurons held at their source value s_i ≠ 0 (ours: a repeller that its
    /// attractive neighbours could cancel would repel nothing). With only positive
    /// sources this is [`Self::diffuse`]. The paper has "no proof that new rule
    /// does not create local minima", nor that it converges: it stops after
    /// `max_sweeps` and says whether it stabilised.
    pub fn diffuse_signed(
        &self,
        sources: &[f32],
        max_sweeps: usize,
        out: &mut Vec<f32>,
    ) -> Diffusion {
        let n = self.links.len();
        let s = |i: usize| sources.get(i).copied().unwrap_or(0.0);
        out.clear();
        out.extend((0..n).map(s));
        let mut next = vec![0.0_f32; n];
        let mut sweeps = 0;
        let mut changed = n > 0;
        while changed && sweeps < max_sweeps {
            sweeps += 1;
            changed = false;
            for (i, row) in self.links.iter().enumerate() {
                let v = if s(i) != 0.0 {
                    s(i)
                } else {
                    let (mut pos, mut neg) = (0.0_f32, 0.0_f32);
                    for &(j, w) in row {
                        let g = out[j as usize];
                        if g > 0.0 {
                            pos = pos.max(w * g);
                        } else {
                            neg = neg.max(-w * g);
                        }
                    }
                    pos - neg
                };
                changed |= v != out[i];
                next[i] = v;
            }
            std::mem::swap(out, &mut next);
        }
        Diffusion {
            sweeps,
            converged: !changed,
        }
    }

    /// Gradient following: the most active neighbour of `current` (a place P_j with
    /// W_current,j > 0) in the goal activity `g`, skipping the inhibited sub-goals (the
    /// first on ties). A neighbour's activity is seen through its link, W_current,j·G_j
    /// (ours): the neighbour the current place's own activity came from, so the chain of
    /// sub-goals is the shortest path; with equal weights (Fig. 10) this is simply the
    /// most active neighbour. None when `current` has no eligible neighbour.
    pub fn next_subgoal(&self, current: usize, g: &[f32], inhibited: &[bool]) -> Option<usize> {
        let mut best: Option<(usize, f32)> = None;
        for &(j, w) in self.links.get(current)? {
            let j = j as usize;
            if inhibited.get(j).copied().unwrap_or(false) {
                continue;
            }
            let v = w * g.get(j).copied().unwrap_or(0.0);
            if best.is_none_or(|b| v > b.1) {
                best = Some((j, v));
            }
        }
        best.map(|b| b.0)
    }
}

/// The sub-goal chain of Section 5: "the most activated goal or subgoal in the
/// neighborhood of the current animat location is then selected and used to attract the
/// animat in its vicinity. When the robot is close enough to that location, the
/// associated subgoal is inhibited and the robot is attracted by the next subgoal".
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Subgoals {
    /// Sub-goals reached (inhibited) since the last release.
    pub inhibited: Vec<bool>,
    /// The sub-goal that attracts the animat now.
    pub target: Option<usize>,
}

impl Subgoals {
    /// Given the place recognised now: if it is the target (reached) or there is none,
    /// inhibits it and selects the most active non-inhibited neighbour. Returns the
    /// target.
    pub fn update(&mut self, map: &PlaceMap, g: &[f32], current: usize) -> Option<usize> {
        if self.target.is_none() || self.target == Some(current) {
            if self.inhibited.len() <= current {
                self.inhibited.resize(current + 1, false);
            }
            self.inhibited[current] = true;
            self.target = map.next_subgoal(current, g, &self.inhibited);
        }
        self.target
    }

    /// Lifts every inhibition (a goal was reached, or the plan changed).
    pub fn release(&mut self) {
        self.inhibited.clear();
        self.target = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;

    fn constant_trace(lambda: f32) -> PlaceMap {
        PlaceMap::new(MapParams {
            c: 1.0,
            lambda,
            trace_tau: f32::INFINITY,
        })
    }

    #[test]
    fn eq3_weight_follows_its_closed_form_to_the_fixed_point() {
        // Ā_0 held at 1 (τ = ∞) while place 1 is recognised: a = (C + dR/dt)·1·1 and
        // W_01(t) = W*·(1 − e^{−(λ+a)t}), W* = a/(λ + a).
        for (lambda, reward) in [(0.01_f32, 0.0_f32), (0.2, 0.5), (0.05, -0.5)] {
            let mut map = constant_trace(lambda);
            map.step(Some(0), 0.0, 1.0);
            let a = 1.0 + reward;
            let fixed = a / (lambda + a);
            for t in 1..=400 {
                map.step(Some(1), reward, 1.0);
                let expected = fixed * (1.0 - (-(lambda + a) * t as f32).exp());
                assert!(
                    (map.weight(0, 1) - expected).abs() < 1e-5,
                    "λ {lambda} R' {reward} t {t}: {} vs {expected}",
                    map.weight(0, 1)
                );
            }
            assert!((map.weight(0, 1) - fixed).abs() < 1e-5);
            assert!(fixed < 1.0, "links stay below 1 when λ > 0");
            assert_eq!(
                map.weight(1, 0),
                0.0,
                "the link goes from the earlier place"
            );
        }
    }

    #[test]
    fn unused_links_are_forgotten_exponentially() {
        let mut map = constant_trace(0.01);
        map.set_link(2, 3, 0.8);
        for _ in 0..50 {
            map.step(None, 0.0, 1.0);
        }
        assert!((map.weight(2, 3) - 0.8 * (-0.5_f32).exp()).abs() < 1e-6);
    }

    #[test]
    fn the_trace_measures_the_time_spent_between_places() {
        let p = MapParams {
            c: 1.0,
            lambda: 0.0,
            trace_tau: 10.0,
        };
        let crossing = |dwell: usize| {
            let mut map = PlaceMap::new(p);
            for _ in 0..dwell {
                map.step(Some(0), 0.0, 1.0);
            }
            map.step(Some(1), 0.0, 1.0);
            // Ā_0 = e^{−dwell/τ} at the onset of place 1; W_01 = 1 − e^{−Ā_0} (λ = 0).
            let a0 = (-(dwell as f32) / 10.0).exp();
            assert!((map.trace_of(0) - a0).abs() < 1e-6);
            assert!((map.weight(0, 1) - (1.0 - (-a0).exp())).abs() < 1e-6);
            map.weight(0, 1)
        };
        assert!(crossing(2) > crossing(5) && crossing(5) > crossing(20));
        // Only successive places are linked: after 0, 1, 2 the trace of 0 is gone.
        let mut map = PlaceMap::new(p);
        map.step(Some(0), 0.0, 1.0);
        map.step(Some(1), 0.0, 1.0);
        map.step(Some(2), 0.0, 1.0);
        assert!(map.weight(0, 1) > 0.0 && map.weight(1, 2) > 0.0);
        assert_eq!(map.weight(0, 2), 0.0);
        assert_eq!(map.trace_of(0), 0.0);
        assert_eq!(map.trace.len(), 2);
        // Two steps without any recognised place between 0 and 1 keep the link.
        let mut map = PlaceMap::new(p);
        map.step(Some(0), 0.0, 1.0);
        map.step(None, 0.0, 1.0);
        map.step(None, 0.0, 1.0);
        map.step(Some(1), 0.0, 1.0);
        let a0 = (-0.3_f32).exp();
        assert!((map.weight(0, 1) - (1.0 - (-a0).exp())).abs() < 1e-6);
    }

    #[test]
    fn a_negative_reward_reinforces_less_and_can_unlearn() {
        let run = |reward: f32| {
            let mut map = constant_trace(0.0);
            map.set_link(0, 1, 0.5);
            map.step(Some(0), 0.0, 1.0);
            map.step(Some(1), reward, 1.0);
            map.weight(0, 1)
        };
        // λ = 0: W = 1 − (1 − W0)·e^{−a}.
        assert!((run(0.0) - (1.0 - 0.5 * (-1.0_f32).exp())).abs() < 1e-6);
        assert!((run(-0.5) - (1.0 - 0.5 * (-0.5_f32).exp())).abs() < 1e-6);
        assert!(run(-0.5) < run(0.0));
        // C + dR/dt = −1 < 0: W = 1 − 0.5·e^{1} < 0, clipped: the link is removed.
        assert_eq!(run(-2.0), 0.0);
    }

    fn chain(n: usize, w: f32) -> PlaceMap {
        let mut map = PlaceMap::new(MapParams::default());
        for i in 0..n - 1 {
            map.set_link(i, i + 1, w);
            map.set_link(i + 1, i, w);
        }
        map
    }

    #[test]
    fn fig10_diffusion_with_weights_0_9() {
        // A chain 0–1–2–3–4 plus a shortcut 0–3; the goal is 4.
        let mut map = chain(5, 0.9);
        map.set_link(0, 3, 0.9);
        map.set_link(3, 0, 0.9);
        let mut g = Vec::new();
        let d = map.diffuse(&[0.0, 0.0, 0.0, 0.0, 1.0], &mut g);
        let expected = [0.81, 0.729, 0.81, 0.9, 1.0];
        for (a, b) in g.iter().zip(expected) {
            assert!((a - b).abs() < 1e-6, "{g:?}");
        }
        // Three sweeps change something (paths of ≤ 3 links), the fourth finds it
        // stable.
        assert_eq!(
            d,
            Diffusion {
                sweeps: 4,
                converged: true
            }
        );
        // The goal activity is proportional to the motivation; none, no gradient.
        map.diffuse(&[0.0, 0.0, 0.0, 0.0, 0.5], &mut g);
        assert!((g[0] - 0.405).abs() < 1e-6);
        map.diffuse(&[], &mut g);
        assert!(g.iter().all(|&v| v == 0.0));
        assert_eq!(PlaceMap::default().diffuse(&[1.0], &mut g).sweeps, 0);
    }

    /// A random sparse directed graph: ~`degree` out-links per node, W in [0.3, 0.99].
    fn random_map(n: usize, degree: usize, seed: u64) -> PlaceMap {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut map = PlaceMap::new(MapParams::default());
        map.resize(n);
        for i in 0..n {
            for _ in 0..degree {
                let j = rng.random_range(0..n);
                map.set_link(i, j, rng.random_range(0.3..0.99));
            }
        }
        map
    }

    /// Dijkstra from the goals along reversed links with costs −ln W_ij (f64).
    fn dijkstra(map: &PlaceMap, goal: usize) -> Vec<f64> {
        let n = map.len();
        let mut into = vec![Vec::new(); n];
        for (i, row) in map.links.iter().enumerate() {
            for &(j, w) in row {
                into[j as usize].push((i, -(w as f64).ln()));
            }
        }
        let mut dist = vec![f64::INFINITY; n];
        dist[goal] = 0.0;
        let mut heap = BinaryHeap::new();
        heap.push(Reverse((0u64, goal)));
        while let Some(Reverse((d, u))) = heap.pop() {
            let d = f64::from_bits(d);
            if d > dist[u] {
                continue;
            }
            for &(v, c) in &into[u] {
                if d + c < dist[v] {
                    dist[v] = d + c;
                    heap.push(Reverse(((d + c).to_bits(), v)));
                }
            }
        }
        dist
    }

    #[test]
    fn max_rule_is_bellman_ford_on_minus_log_w() {
        for (n, seed) in [(30, 1), (30, 2), (200, 3), (200, 4), (500, 5)] {
            for degree in [2, 6] {
                let map = random_map(n, degree, seed);
                let goal = (seed as usize * 7) % n;
                let mut sources = vec![0.0; n];
                sources[goal] = 1.0;
                let mut g = Vec::new();
                let d = map.diffuse(&sources, &mut g);
                assert!(d.converged && d.sweeps <= n, "{n} {seed}: {d:?}");
                let dist = dijkstra(&map, goal);
                for i in 0..n {
                    let expected = (-dist[i]).exp();
                    assert!(
                        (g[i] as f64 - expected).abs() <= 1e-5 * expected.max(1e-30),
                        "node {i}: {} vs {expected}",
                        g[i]
                    );
                    assert_eq!(g[i] > 0.0, dist[i].is_finite(), "reachability of {i}");
                }
                // The same ordering of the nodes by distance to the goal.
                let mut order: Vec<usize> = (0..n).filter(|&i| dist[i].is_finite()).collect();
                order.sort_by(|&a, &b| dist[a].total_cmp(&dist[b]));
                for w in order.windows(2) {
                    if dist[w[1]] - dist[w[0]] > 1e-4 {
                        assert!(g[w[0]] > g[w[1]], "{} before {}", w[0], w[1]);
                    }
                }
            }
        }
    }

    #[test]
    fn the_worst_case_chain_needs_n_sweeps() {
        // A chain of N nodes with the goal at one end: N − 1 sweeps change the
        // activity, the N-th finds it stable.
        let n = 12;
        let map = chain(n, 0.9);
        let mut sources = vec![0.0; n];
        sources[n - 1] = 1.0;
        let mut g = Vec::new();
        let d = map.diffuse(&sources, &mut g);
        assert_eq!(d.sweeps, n);
        assert!((g[0] - 0.9_f32.powi(n as i32 - 1)).abs() < 1e-6);
    }

    #[test]
    fn following_the_gradient_takes_the_shortest_path() {
        let n = 200;
        let map = random_map(n, 6, 11);
        let goal = 0;
        let mut sources = vec![0.0; n];
        sources[goal] = 1.0;
        let mut g = Vec::new();
        map.diffuse(&sources, &mut g);
        let dist = dijkstra(&map, goal);
        for start in [5, 50, 150] {
            if !dist[start].is_finite() {
                continue;
            }
            let mut plan = Subgoals::default();
            let (mut here, mut cost, mut hops) = (start, 0.0_f64, 0);
            while here != goal {
                let next = plan.update(&map, &g, here).expect("a neighbour");
                cost += -(map.weight(here, next) as f64).ln();
                here = next;
                hops += 1;
                assert!(hops < n);
            }
            assert!(
                (cost - dist[start]).abs() < 1e-4,
                "{cost} vs {}",
                dist[start]
            );
        }
    }

    #[test]
    fn signed_diffusion_by_hand() {
        let map = chain(5, 0.9);
        let mut g = Vec::new();
        // Attractor +1 at 0, repeller −1 at 4: they cancel in the middle.
        let d = map.diffuse_signed(&[1.0, 0.0, 0.0, 0.0, -1.0], 100, &mut g);
        assert!(d.converged);
        for (a, b) in g.iter().zip([1.0, 0.9, 0.0, -0.9, -1.0]) {
            assert!((a - b).abs() < 1e-6, "{g:?}");
        }
        // A weaker repeller −0.5: node 3 gets 0.9·0.81 − 0.9·0.5 = 0.279.
        let d = map.diffuse_signed(&[1.0, 0.0, 0.0, 0.0, -0.5], 100, &mut g);
        assert!(d.converged, "{d:?}");
        for (a, b) in g.iter().zip([1.0, 0.9, 0.81, 0.279, -0.5]) {
            assert!((a - b).abs() < 1e-5, "{g:?}");
        }
        // Only positive sources: the same as the max rule.
        let mut h = Vec::new();
        map.diffuse_signed(&[0.0, 0.0, 1.0, 0.0, 0.0], 100, &mut g);
        map.diffuse(&[0.0, 0.0, 1.0, 0.0, 0.0], &mut h);
        assert_eq!(g, h);
    }

    #[test]
    fn a_repeller_drives_exploration_away_and_inhibition_prevents_return() {
        // The only known goal is sated (a repeller at 0): G = −0.9^d.
        let map = chain(6, 0.9);
        let mut g = Vec::new();
        map.diffuse_signed(&[-1.0], 100, &mut g);
        for (d, v) in g.iter().enumerate() {
            assert!((v + 0.9_f32.powi(d as i32)).abs() < 1e-6);
        }
        let mut plan = Subgoals::default();
        let mut here = 1;
        let mut path = vec![here];
        while let Some(next) = plan.update(&map, &g, here) {
            here = next;
            path.push(here);
        }
        assert_eq!(
            path,
            vec![1, 2, 3, 4, 5],
            "away from the repeller, never back"
        );
        // Without the inhibition, at 5 the only neighbour is 4: the plan would bounce.
        assert_eq!(map.next_subgoal(5, &g, &[]), Some(4));
        plan.release();
        assert_eq!(plan.target, None);
        assert!(plan.inhibited.is_empty());
    }

    #[test]
    fn a_sub_goal_is_kept_until_reached() {
        let map = chain(4, 0.9);
        let mut g = Vec::new();
        map.diffuse(&[0.0, 0.0, 0.0, 1.0], &mut g);
        let mut plan = Subgoals::default();
        assert_eq!(plan.update(&map, &g, 0), Some(1));
        // Still recognising place 0 (not there yet): same target.
        assert_eq!(plan.update(&map, &g, 0), Some(1));
        assert_eq!(plan.update(&map, &g, 1), Some(2));
        assert_eq!(plan.update(&map, &g, 2), Some(3));
        assert!(plan.inhibited[0] && plan.inhibited[1] && plan.inhibited[2]);
    }

    #[test]
    fn map_round_trips_through_serde() {
        let mut map = PlaceMap::new(MapParams::default());
        map.step(Some(0), 0.0, 1.0);
        map.step(Some(1), 0.0, 1.0);
        let json = serde_json::to_string(&map).unwrap();
        let back: PlaceMap = serde_json::from_str(&json).unwrap();
        assert_eq!(back, map);
    }
}
