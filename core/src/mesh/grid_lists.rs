//! Triangles listed by the cells of a grid that their rectangles touch, as both ray bins
//! ([`super::screen_bins`], [`super::light_bins`]) keep them: every cell's list one after
//! another in one array, with where each begins beside it.

/// A rectangle of cells, (x0, y0, x1, y1), inclusive.
pub(crate) type Rect = (u32, u32, u32, u32);

/// Whether triangle `q` overlaps the box from `lo` to `hi` that its own bounding box already
/// overlaps: no edge of the triangle has the whole box strictly on its far side (the
/// separating axes left after the box's own). A degenerate triangle (its vertices in a line)
/// separates nothing: it is kept.
pub(crate) fn triangle_meets_box(q: &[glam::Vec2; 3], lo: glam::Vec2, hi: glam::Vec2) -> bool {
    let corners = [
        lo,
        glam::Vec2::new(hi.x, lo.y),
        glam::Vec2::new(lo.x, hi.y),
        hi,
    ];
    (0..3).all(|i| {
        let (a, b, c) = (q[i], q[(i + 1) % 3], q[(i + 2) % 3]);
        let n = (b - a).perp();
        let inside = n.dot(c - a);
        inside == 0.0
            || corners
                .iter()
                .any(|&p| n.dot(p - a) * inside.signum() >= 0.0)
    })
}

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
    /// the cells (x, y) of its rectangle where `touches(triangle, x, y)`, on a `width` ×
    /// `height` grid; `None` where the memory for the lists cannot be had.
    pub(crate) fn build(
        width: u32,
        height: u32,
        rects: &[(u32, Rect)],
        touches: impl Fn(u32, u32, u32) -> bool,
    ) -> Option<Self> {
        let cells = (width * height) as usize;
        let cell_ids = |triangle: u32, r: Rect| {
            let touches = &touches;
            (r.1..=r.3)
                .flat_map(move |y| (r.0..=r.2).map(move |x| (x, y)))
                .filter(move |&(x, y)| touches(triangle, x, y))
                .map(move |(x, y)| (y * width + x) as usize)
        };
        let mut count = crate::memory::try_zeros::<u32>(cells)?;
        for &(triangle, r) in rects {
            for k in cell_ids(triangle, r) {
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
            for k in cell_ids(triangle, r) {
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
        &self.items[self.span(x, y)]
    }

    /// Where cell (x, y)'s list lies in the items.
    fn span(&self, x: u32, y: u32) -> std::ops::Range<usize> {
        let k = (y * self.width + x) as usize;
        self.start[k] as usize..self.start[k + 1] as usize
    }

    /// Orders each cell's list by `key` of its triangles (then by number, as given), and
    /// returns each item's key beside it, for [`Self::keyed_at`].
    pub(crate) fn sort_by_key(&mut self, key: &[f32]) -> Vec<f32> {
        let cells = self.start.len() - 1;
        for k in 0..cells {
            let list = &mut self.items[self.start[k] as usize..self.start[k + 1] as usize];
            list.sort_by(|&a, &b| key[a as usize].total_cmp(&key[b as usize]).then(a.cmp(&b)));
        }
        self.items.iter().map(|&t| key[t as usize]).collect()
    }

    /// The triangles of cell (x, y) and their keys (`keys` from [`Self::sort_by_key`]).
    pub(crate) fn keyed_at<'a>(
        &'a self,
        keys: &'a [f32],
        x: u32,
        y: u32,
    ) -> (&'a [u32], &'a [f32]) {
        let span = self.span(x, y);
        (&self.items[span.clone()], &keys[span])
    }
}
