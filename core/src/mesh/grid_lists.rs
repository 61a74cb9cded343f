//! Triangles listed by the cells of a grid that their rectangles touch, as both ray bins
//! ([`super::screen_bins`], [`super::light_bins`]) keep them: every cell's list one after
//! another in one array, with where each begins beside it.

/// A rectangle of cells, (x0, y0, x1, y1), inclusive.
pub(crate) type Rect = (u32, u32, u32, u32);

/// The cells a rectangle covers.
pub(crate) fn cells_in(r: Rect) -> usize {
    ((r.2 - r.0 + 1) * (r.3 - r.1 + 1)) as usize
}

/// Each cell's triangles on a grid `width` cells across.
pub(crate) struct GridLists {
    width: u32,
    /// Where each cell's list starts in `items` (one more than there are cells).
    start: Vec<u32>,
    /// The cells' lists one after another, each in the order the triangles were given.
    items: Vec<u32>,
}

impl GridLists {
    /// Lists each triangle of `rects` (its number and its rectangle, in the order given) in
    /// every cell of its rectangle on a `width` × `height` grid; `None` where the memory for
    /// the lists cannot be had.
    pub(crate) fn build(width: u32, height: u32, rects: &[(u32, Rect)]) -> Option<Self> {
        let cells = (width * height) as usize;
        let cell_ids = move |r: Rect| {
            (r.1..=r.3).flat_map(move |y| (r.0..=r.2).map(move |x| (y * width + x) as usize))
        };
        let mut count = crate::memory::try_zeros::<u32>(cells)?;
        for &(_, r) in rects {
            for k in cell_ids(r) {
                count[k] += 1;
            }
        }
        let mut start = crate::memory::try_zeros::<u32>(cells + 1)?;
        let mut sum = 0u32;
        for (k, c) in count.iter().enumerate() {
            start[k] = sum;
            sum += c;
        }
        start[cells] = sum;
        let mut items = crate::memory::try_zeros::<u32>(sum as usize)?;
        // The counts are spent: their room holds where each list fills next.
        let mut fill = count;
        fill.copy_from_slice(&start[..cells]);
        for &(triangle, r) in rects {
            for k in cell_ids(r) {
                items[fill[k] as usize] = triangle;
                fill[k] += 1;
            }
        }
        Some(Self {
            width,
            start,
            items,
        })
    }

    /// The triangles of cell (x, y).
    pub(crate) fn at(&self, x: u32, y: u32) -> &[u32] {
        let k = (y * self.width + x) as usize;
        &self.items[self.start[k] as usize..self.start[k + 1] as usize]
    }
}
