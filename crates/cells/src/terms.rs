//! A cache of term rows for rate maps: a boundary-vector cell's term for one ray is a
//! function of the ray's index and the boundary distance along it only, and across a
//! map's grid the same (ray, distance) comes back again and again (along a row of points
//! every ray that meets a wall parallel to the row meets it at the same distance, to the
//! bit). So each thread keeps the row of every cell's term per (ray, distance bits) it
//! has met, and a point adds rows instead of evaluating exponentials. A row is computed
//! by the same arithmetic whether it is cached or not, so the sums are the same bits.

/// An empty slot's key (no ray index reaches 2^32 − 1).
const EMPTY: u64 = u64::MAX;

/// The most values (rows × cells) one cache holds before it starts again: 4 Mi f32,
/// 16 MiB per thread.
pub const MAX_VALUES: usize = 1 << 22;

/// Rows of `width` terms keyed by (ray, distance), for one kernel (`owner`).
#[derive(Clone, Debug, Default)]
pub struct TermCache {
    owner: u64,
    width: usize,
    /// Open addressing, linear probing: key, or [`EMPTY`].
    keys: Vec<u64>,
    /// The row index of each occupied key.
    slots: Vec<u32>,
    /// `rows.len() / width` rows.
    rows: Vec<f32>,
}

impl TermCache {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// How many rows it holds.
    pub fn len(&self) -> usize {
        self.rows.len().checked_div(self.width).unwrap_or(0)
    }

    /// Whether it holds no row.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    fn reset(&mut self, owner: u64, width: usize) {
        self.owner = owner;
        self.width = width;
        self.keys.clear();
        self.keys.resize(1024, EMPTY);
        self.slots.clear();
        self.slots.resize(1024, 0);
        self.rows.clear();
    }

    fn home(&self, key: u64) -> usize {
        let bits = self.keys.len().trailing_zeros();
        (key.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - bits)) as usize
    }

    fn grow(&mut self) {
        let old = std::mem::take(&mut self.keys);
        let slots = std::mem::take(&mut self.slots);
        self.keys = vec![EMPTY; old.len() * 2];
        self.slots = vec![0; old.len() * 2];
        let mask = self.keys.len() - 1;
        for (key, slot) in old.into_iter().zip(slots).filter(|(k, _)| *k != EMPTY) {
            let mut h = self.home(key);
            while self.keys[h] != EMPTY {
                h = (h + 1) & mask;
            }
            self.keys[h] = key;
            self.slots[h] = slot;
        }
    }

    /// The row of `width` terms of kernel `owner` for ray `ray` at distance `d`, made by
    /// `make(row)` the first time (a cache of another kernel or width is emptied first).
    pub fn row(
        &mut self,
        owner: u64,
        width: usize,
        ray: usize,
        d: f32,
        make: impl FnOnce(&mut [f32]),
    ) -> &[f32] {
        if owner != self.owner || width != self.width || self.keys.is_empty() {
            self.reset(owner, width);
        }
        let key = ((ray as u64) << 32) | d.to_bits() as u64;
        let mask = self.keys.len() - 1;
        let mut h = self.home(key);
        loop {
            match self.keys[h] {
                k if k == key => {
                    let at = self.slots[h] as usize * width;
                    return &self.rows[at..at + width];
                }
                EMPTY => break,
                _ => h = (h + 1) & mask,
            }
        }
        if self.rows.len() + width > MAX_VALUES.max(width) {
            self.reset(owner, width);
            return self.row(owner, width, ray, d, make);
        }
        let index = self.len();
        self.keys[h] = key;
        self.slots[h] = index as u32;
        let at = self.rows.len();
        self.rows.resize(at + width, 0.0);
        make(&mut self.rows[at..]);
        if 2 * (index + 1) > self.keys.len() {
            self.grow();
        }
        &self.rows[at..at + width]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_made_once_per_key_and_kept_apart() {
        let mut c = TermCache::new();
        let mut made = 0;
        let fill = |v: f32| {
            move |row: &mut [f32]| {
                for (i, x) in row.iter_mut().enumerate() {
                    *x = v + i as f32;
                }
            }
        };
        for round in 0..2 {
            for ray in 0..50 {
                for k in 0..40 {
                    let d = 0.25 * k as f32;
                    let row = c.row(7, 3, ray, d, |r| {
                        made += 1;
                        fill(ray as f32 * 100.0 + d)(r)
                    });
                    let v = ray as f32 * 100.0 + d;
                    assert_eq!(row, [v, v + 1.0, v + 2.0], "round {round}");
                }
            }
        }
        // 2,000 keys, each made once although looked up twice (the table grew past 1024).
        assert_eq!(made, 2000);
        assert_eq!(c.len(), 2000);
        // Another kernel starts from nothing.
        assert_eq!(c.row(8, 3, 0, 0.0, fill(-1.0)), [-1.0, 0.0, 1.0]);
        assert_eq!(c.len(), 1);
        // Distances that differ in their last bit are different keys.
        let d = 1.0f32;
        let next = f32::from_bits(d.to_bits() + 1);
        assert_eq!(c.row(8, 3, 1, d, fill(5.0))[0], 5.0);
        assert_eq!(c.row(8, 3, 1, next, fill(6.0))[0], 6.0);
        assert_eq!(c.row(8, 3, 1, d, fill(9.0))[0], 5.0);
    }

    #[test]
    fn a_full_cache_starts_again() {
        let mut c = TermCache::new();
        let width = MAX_VALUES / 4;
        for ray in 0..4 {
            c.row(1, width, ray, 1.0, |r| r.fill(ray as f32));
        }
        assert_eq!(c.len(), 4);
        // The fifth row does not fit: the cache is emptied and holds it alone.
        assert_eq!(c.row(1, width, 4, 1.0, |r| r.fill(4.0))[0], 4.0);
        assert_eq!(c.len(), 1);
        assert_eq!(c.row(1, width, 0, 1.0, |r| r.fill(-1.0))[0], -1.0);
    }
}
