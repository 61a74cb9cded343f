//! Where a render's lit pixels fall on the framework's square, as a density: a histogram of
//! their points (x, y) over x ∈ [0, π/2] across and y ∈ [−π/2, π/2] up, the heatmaps' domain.
//! A scatter shows where pixels are; a density shows how many, which is what tells an artist
//! whether a technique's band holds 0.1 % of the surface or a tenth of it.

use crate::framework::{Point, X_MAX, Y_MAX, Y_MIN};

/// A histogram of points over the square, row 0 at the top (y = π/2).
#[derive(Clone, Debug, PartialEq)]
pub struct Density {
    /// Bins across (x).
    pub columns: usize,
    /// Bins up (y).
    pub rows: usize,
    /// Points per bin, row-major, row 0 on top.
    pub counts: Vec<u32>,
    /// The points counted (those inside the square).
    pub total: usize,
}

impl Density {
    /// The histogram of `points` in `columns` × `rows` bins (each at least 1); points outside
    /// the square or not finite are left out.
    pub fn of(points: &[Point], columns: usize, rows: usize) -> Self {
        let (columns, rows) = (columns.max(1), rows.max(1));
        let mut counts = vec![0u32; columns * rows];
        let mut total = 0;
        for p in points {
            let u = p.x / X_MAX;
            let v = (Y_MAX - p.y) / (Y_MAX - Y_MIN);
            if !((0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v)) {
                continue;
            }
            let i = ((u * columns as f32) as usize).min(columns - 1);
            let j = ((v * rows as f32) as usize).min(rows - 1);
            counts[j * columns + i] += 1;
            total += 1;
        }
        Self {
            columns,
            rows,
            counts,
            total,
        }
    }

    /// The most points in one bin.
    pub fn peak(&self) -> u32 {
        self.counts.iter().copied().max().unwrap_or(0)
    }

    /// Each bin's level in [0, 1] for display: √(count / peak), so that the sparse tails of the
    /// distribution stay visible beside its peak; 0 for an empty bin.
    pub fn levels(&self) -> Vec<f32> {
        let peak = self.peak();
        if peak == 0 {
            return vec![0.0; self.counts.len()];
        }
        let inv = 1.0 / peak as f32;
        self.counts
            .iter()
            .map(|&c| (c as f32 * inv).sqrt())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_land_in_their_bins() {
        let pts = [
            Point::new(0.0, Y_MAX),       // top left
            Point::new(X_MAX, Y_MIN),     // bottom right
            Point::new(X_MAX * 0.3, 0.0), // middle row
            Point::new(X_MAX * 0.3, 0.0),
            Point::new(2.0, 0.0),      // outside
            Point::new(f32::NAN, 0.0), // not a point
        ];
        let d = Density::of(&pts, 10, 4);
        assert_eq!(d.total, 4);
        assert_eq!(d.counts[0], 1);
        assert_eq!(d.counts[3 * 10 + 9], 1);
        assert_eq!(d.counts[2 * 10 + 3], 2);
        assert_eq!(d.peak(), 2);
        let levels = d.levels();
        assert_eq!(levels[2 * 10 + 3], 1.0);
        assert!((levels[0] - 0.5f32.sqrt()).abs() < 1e-6);
        assert!(levels.iter().all(|l| (0.0..=1.0).contains(l)));
        assert_eq!(Density::of(&[], 0, 0).levels(), vec![0.0]);
    }
}
