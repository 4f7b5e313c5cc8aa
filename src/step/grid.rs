//! A dense uniform cell grid over the particles' bounding box, cells at least as wide as
//! the largest interaction range, so every neighbour of a particle lies in the 3 × 3 cells
//! around it. Filled by counting sort: O(N) and allocation-free once warm.

#[derive(Clone, Debug, Default)]
pub struct CellGrid {
    pub origin: [f64; 2],
    pub cell: f64,
    pub nx: usize,
    pub ny: usize,
    pub cell_start: Vec<u32>,
    pub items: Vec<u32>,
    /// Each particle's cell at the last build, kept for its allocation.
    cell_of: Vec<u32>,
}

impl CellGrid {
    /// Bins `pos` with cells no smaller than `min_cell`; the grid never has many more
    /// cells than particles, so a sparse gas in a large box stays cheap.
    pub fn build(&mut self, pos: &[[f64; 2]], min_cell: f64) {
        let n = pos.len();
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in pos {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        if n == 0 {
            lo = [0.0; 2];
            hi = [0.0; 2];
        }
        let span = [(hi[0] - lo[0]).max(0.0), (hi[1] - lo[1]).max(0.0)];
        let mut cell = min_cell.max(1e-300);
        let max_cells = (4 * n + 16) as f64;
        while ((span[0] / cell).floor() + 1.0) * ((span[1] / cell).floor() + 1.0) > max_cells {
            cell *= 1.5;
        }
        self.origin = lo;
        self.cell = cell;
        self.nx = (span[0] / cell) as usize + 1;
        self.ny = (span[1] / cell) as usize + 1;
        let cells = self.nx * self.ny;
        // Each particle's cell once, in parallel chunks (two divisions a particle, which
        // the counting sort below would otherwise make twice, on one thread).
        let mut cell_of = std::mem::take(&mut self.cell_of);
        cell_of.clear();
        cell_of.resize(n, 0);
        let chunk = super::parallel::chunk();
        let grid = &*self;
        if super::parallel::serial(n) {
            for (c, p) in cell_of.iter_mut().zip(pos) {
                *c = grid.cell_index(*p) as u32;
            }
        } else {
            use rayon::prelude::*;
            cell_of
                .par_chunks_mut(chunk)
                .zip(pos.par_chunks(chunk))
                .with_min_len(super::parallel::min_chunks_per_task())
                .for_each(|(cs, ps)| {
                    for (c, p) in cs.iter_mut().zip(ps) {
                        *c = grid.cell_index(*p) as u32;
                    }
                });
        }
        self.cell_start.clear();
        self.cell_start.resize(cells + 1, 0);
        for &c in &cell_of {
            self.cell_start[c as usize + 1] += 1;
        }
        for c in 0..cells {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.items.clear();
        self.items.resize(n, 0);
        let mut fill: Vec<u32> = self.cell_start[..cells].to_vec();
        for (k, &c) in cell_of.iter().enumerate() {
            self.items[fill[c as usize] as usize] = k as u32;
            fill[c as usize] += 1;
        }
        self.cell_of = cell_of;
    }

    #[inline]
    pub fn coords(&self, p: [f64; 2]) -> (usize, usize) {
        let cx = ((p[0] - self.origin[0]) / self.cell).max(0.0) as usize;
        let cy = ((p[1] - self.origin[1]) / self.cell).max(0.0) as usize;
        (cx.min(self.nx - 1), cy.min(self.ny - 1))
    }

    #[inline]
    pub fn cell_index(&self, p: [f64; 2]) -> usize {
        let (cx, cy) = self.coords(p);
        cy * self.nx + cx
    }

    #[inline]
    pub fn cell(&self, cx: usize, cy: usize) -> &[u32] {
        let c = cy * self.nx + cx;
        &self.items[self.cell_start[c] as usize..self.cell_start[c + 1] as usize]
    }

    /// Cells overlapping the box [lo, hi] (clamped to the grid).
    pub fn cells_in_box(
        &self,
        lo: [f64; 2],
        hi: [f64; 2],
    ) -> (
        std::ops::RangeInclusive<usize>,
        std::ops::RangeInclusive<usize>,
    ) {
        let (x0, y0) = self.coords(lo);
        let (x1, y1) = self.coords(hi);
        (x0..=x1, y0..=y1)
    }
}
