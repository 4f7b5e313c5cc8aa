//! Per-particle view of a pair list sorted by (i, j): the pairs where a particle is `i`
//! form one contiguous range, those where it is `j` are listed in increasing pair order.
//! Gathering forces through it sums every particle's terms in a fixed order, which makes
//! the result independent of how many threads computed the pair forces.

#[derive(Clone, Debug, Default)]
pub struct PairIndex {
    pub i_start: Vec<u32>,
    pub j_start: Vec<u32>,
    pub j_items: Vec<u32>,
}

impl PairIndex {
    pub fn build(n: usize, pairs: impl Iterator<Item = (u32, u32)> + Clone) -> Self {
        let mut i_start = vec![0u32; n + 1];
        let mut j_start = vec![0u32; n + 1];
        let mut m = 0usize;
        for (i, j) in pairs.clone() {
            i_start[i as usize + 1] += 1;
            j_start[j as usize + 1] += 1;
            m += 1;
        }
        for k in 0..n {
            i_start[k + 1] += i_start[k];
            j_start[k + 1] += j_start[k];
        }
        let mut fill = j_start.clone();
        let mut j_items = vec![0u32; m];
        for (c, (_, j)) in pairs.enumerate() {
            let slot = &mut fill[j as usize];
            j_items[*slot as usize] = c as u32;
            *slot += 1;
        }
        PairIndex {
            i_start,
            j_start,
            j_items,
        }
    }

    /// The index cut to the particles `base..base + len`, addressed by their place in it.
    #[inline(always)]
    pub fn chunk(&self, base: usize, len: usize) -> ChunkIndex<'_> {
        ChunkIndex {
            i_start: &self.i_start[base..base + len + 1],
            j_start: &self.j_start[base..base + len + 1],
            j_items: &self.j_items,
        }
    }
}

/// A `PairIndex` cut to one chunk of particles: its starts hold one slot more than the
/// chunk, so a loop over the chunk's places `k` has `k` and `k + 1` in range by its own
/// bound and its loads need no check each (the integration's gather, the hot loop).
pub struct ChunkIndex<'a> {
    i_start: &'a [u32],
    j_start: &'a [u32],
    j_items: &'a [u32],
}

impl ChunkIndex<'_> {
    /// The pairs where the chunk's particle `k` is `i`: one contiguous range.
    #[inline(always)]
    pub fn as_i(&self, k: usize) -> std::ops::Range<usize> {
        self.i_start[k] as usize..self.i_start[k + 1] as usize
    }

    /// The pairs where the chunk's particle `k` is `j`, in increasing pair order.
    #[inline(always)]
    pub fn as_j(&self, k: usize) -> &[u32] {
        &self.j_items[self.j_start[k] as usize..self.j_start[k + 1] as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAIRS: [(u32, u32); 4] = [(0, 1), (0, 2), (1, 2), (2, 3)];

    #[test]
    fn ranges_and_lists_cover_every_pair_once() {
        let ix = PairIndex::build(4, PAIRS.iter().copied());
        let ix = ix.chunk(0, 4);
        assert_eq!(ix.as_i(0), 0..2);
        assert_eq!(ix.as_i(1), 2..3);
        assert_eq!(ix.as_i(3), 4..4);
        assert_eq!(ix.as_j(2), &[1, 2]);
        assert_eq!(ix.as_j(3), &[3]);
        assert!(ix.as_j(0).is_empty());
    }

    #[test]
    fn a_chunk_addresses_its_particles_by_their_place_in_it() {
        let ix = PairIndex::build(4, PAIRS.iter().copied());
        let tail = ix.chunk(2, 2);
        assert_eq!(tail.as_i(0), 3..4);
        assert_eq!(tail.as_j(0), &[1, 2]);
        assert_eq!(tail.as_j(1), &[3]);
    }
}
