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

    #[inline]
    pub fn as_i(&self, p: usize) -> std::ops::Range<usize> {
        self.i_start[p] as usize..self.i_start[p + 1] as usize
    }

    #[inline]
    pub fn as_j(&self, p: usize) -> &[u32] {
        &self.j_items[self.j_start[p] as usize..self.j_start[p + 1] as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_and_lists_cover_every_pair_once() {
        let pairs = [(0u32, 1u32), (0, 2), (1, 2), (2, 3)];
        let ix = PairIndex::build(4, pairs.iter().copied());
        assert_eq!(ix.as_i(0), 0..2);
        assert_eq!(ix.as_i(1), 2..3);
        assert_eq!(ix.as_i(3), 4..4);
        assert_eq!(ix.as_j(2), &[1, 2]);
        assert_eq!(ix.as_j(3), &[3]);
        assert!(ix.as_j(0).is_empty());
    }
}
