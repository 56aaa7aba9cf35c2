//! The camera frames a trace keeps, in chunks of frames and one growing buffer for
//! their depths and hits, instead of allocations per frame.
//!
//! Why: a run with the camera every step keeps 50 KB or more a step. Kept as one
//! allocation per frame (three: pixels, depth, hit), each frame was rendered into fresh
//! memory and the next render into another. Here the camera renders into the same warm
//! buffers every step, and the frame is copied to the end of a chunk of about 1 MiB of
//! frames, so that a trace of N frames is N / 20 allocations at 360 × 48.

/// Bytes of pixels a chunk holds at most (one frame at least): large enough that a
/// chunk is one allocation for 20 frames of 360 × 48, small enough that the allocator
/// keeps freed chunks for the next trace instead of returning them to the kernel.
const CHUNK_BYTES: usize = 1 << 20;

/// Camera frames with their steps. Frame `k`'s pixels (row-major RGB) are in chunk
/// `k / per_chunk`, its `depth` and `hit` `columns` values each from `k * columns`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Frames {
    steps: Vec<u64>,
    rows: usize,
    columns: usize,
    /// Frames per chunk of pixels.
    per_chunk: usize,
    chunks: Vec<Vec<u8>>,
    depth: Vec<f32>,
    hit: Vec<i32>,
}

/// One kept frame, borrowed from [`Frames`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameRef<'a> {
    /// The step it was rendered at.
    pub step: u64,
    /// Image rows.
    pub rows: usize,
    /// Image columns.
    pub columns: usize,
    /// Row-major RGB, `rows * columns * 3` bytes.
    pub pixels: &'a [u8],
    /// Per column, the distance to the first surface (m).
    pub depth: &'a [f32],
    /// Per column, the entity id of the first surface.
    pub hit: &'a [i32],
}

impl Frames {
    /// Number of frames.
    pub fn len(&self) -> usize {
        self.steps.len()
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// The step of every frame.
    pub fn steps(&self) -> &[u64] {
        &self.steps
    }

    /// Rows and columns of every frame ((0, 0) while there is none).
    pub fn shape(&self) -> (usize, usize) {
        (self.rows, self.columns)
    }

    /// Every frame's pixels in order, a chunk of whole frames at a time: concatenated,
    /// they are the (frames, rows, columns, 3) array.
    pub fn pixel_chunks(&self) -> impl Iterator<Item = &[u8]> + '_ {
        self.chunks.iter().map(|c| c.as_slice())
    }

    /// Frame `k`, if there is one.
    pub fn get(&self, k: usize) -> Option<FrameRef<'_>> {
        let step = *self.steps.get(k)?;
        let (r, c) = (self.rows, self.columns);
        let px = r * c * 3;
        let (chunk, at) = (k / self.per_chunk, k % self.per_chunk);
        Some(FrameRef {
            step,
            rows: r,
            columns: c,
            pixels: &self.chunks[chunk][at * px..(at + 1) * px],
            depth: &self.depth[k * c..(k + 1) * c],
            hit: &self.hit[k * c..(k + 1) * c],
        })
    }

    /// The frames in order.
    pub fn iter(&self) -> impl Iterator<Item = FrameRef<'_>> + '_ {
        (0..self.len()).filter_map(|k| self.get(k))
    }

    /// Appends a frame rendered at `step`, or says why memory for it could not be had.
    ///
    /// # Panics
    /// If its size is not that of the frames already kept (or the arrays' lengths do not
    /// match its size): every frame of one trace comes from one camera.
    pub fn push(
        &mut self,
        step: u64,
        (rows, columns): (usize, usize),
        pixels: &[u8],
        depth: &[f32],
        hit: &[i32],
    ) -> Result<(), String> {
        if self.is_empty() {
            (self.rows, self.columns) = (rows, columns);
            self.per_chunk = (CHUNK_BYTES / (rows * columns * 3).max(1)).max(1);
            self.chunks.clear();
        }
        assert_eq!(
            (rows, columns),
            (self.rows, self.columns),
            "every frame of a trace has the same size"
        );
        assert_eq!(pixels.len(), rows * columns * 3);
        assert!(depth.len() == columns && hit.len() == columns);
        let held = self.len();
        let fail = |e: std::collections::TryReserveError| {
            format!("the trace could not keep more than {held} frames ({e}); keep fewer frames")
        };
        if held.is_multiple_of(self.per_chunk) {
            let mut chunk = Vec::new();
            chunk
                .try_reserve_exact(self.per_chunk * pixels.len())
                .map_err(fail)?;
            self.chunks.try_reserve(1).map_err(fail)?;
            self.chunks.push(chunk);
        }
        self.steps.try_reserve(1).map_err(fail)?;
        self.depth.try_reserve(columns).map_err(fail)?;
        self.hit.try_reserve(columns).map_err(fail)?;
        self.steps.push(step);
        if let Some(chunk) = self.chunks.last_mut() {
            chunk.extend_from_slice(pixels);
        }
        self.depth.extend_from_slice(depth);
        self.hit.extend_from_slice(hit);
        Ok(())
    }

    /// Appends the frames of `other` (a later chunk of the same run).
    pub fn extend(&mut self, other: Frames) {
        if self.is_empty() {
            *self = other;
            return;
        }
        for f in other.iter() {
            let shape = (f.rows, f.columns);
            self.push(f.step, shape, f.pixels, f.depth, f.hit)
                .unwrap_or_else(|e| panic!("{e}"));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_kept_in_order_and_extend() {
        let mut f = Frames::default();
        for s in 0..40u64 {
            let px = vec![s as u8; 2 * 3 * 3];
            f.push(s * 2, (2, 3), &px, &[s as f32; 3], &[s as i32; 3])
                .unwrap();
        }
        assert_eq!(f.len(), 40);
        assert_eq!(f.shape(), (2, 3));
        let k = f.get(7).unwrap();
        assert_eq!((k.step, k.pixels[0], k.depth[2], k.hit[1]), (14, 7, 7.0, 7));
        let all: Vec<u8> = f.pixel_chunks().flatten().copied().collect();
        assert_eq!(all.len(), 40 * 18);
        assert_eq!(&all[7 * 18..8 * 18], k.pixels);
        let mut g = Frames::default();
        g.extend(f.clone());
        g.extend(f.clone());
        assert_eq!(g.len(), 80);
        assert_eq!(g.get(47).unwrap(), f.get(7).unwrap());
        assert!(f.get(40).is_none());
    }
}
