//! The exact Euclidean distance transform (Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled
//! Functions", 2012): for every cell, the squared distance in cells from its centre to the centre of the
//! nearest blocked cell, in O(cells).
//!
//! Inflation for any footprint and buffer is a threshold on this field (see [`crate::inflation`]); no
//! per-obstacle dilation is ever done. The first pass (along columns) is a pair of sweeps over whole rows,
//! so it runs over contiguous memory; the second pass is the 1D lower envelope of parabolas on each row,
//! shared out over the machine's cores for large grids.

use crate::grid::OccupancyGrid;

/// Squared distance of a cell with no blocked cell anywhere (an empty grid with an open border).
pub const FAR_SQ: u32 = u32::MAX;

/// What lies beyond the grid's edge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Border {
    /// Nothing: the grid's edge is not an obstacle (Moving AI maps, map_server maps).
    Open,
    /// Obstacles: everything outside the grid is blocked (a scene's arena walls).
    Blocked,
}

/// Squared Euclidean distance, in cells, from every cell to the nearest blocked cell.
#[derive(Debug, Clone, PartialEq)]
pub struct DistanceField {
    width: usize,
    height: usize,
    resolution_m: f64,
    dist_sq_cells: Vec<u32>,
}

/// Grids with at least this many cells run the row pass on several threads.
const PARALLEL_MIN_CELLS: usize = 1 << 18;
/// At most this many threads.
const MAX_WORKERS: usize = 8;

/// Column distances larger than this are "none in this column"; small enough that squaring stays exact.
const NONE_IN_COLUMN: u32 = u32::MAX / 4;

impl DistanceField {
    /// The field of `grid`, where every cell that is not free is blocked.
    pub fn new(grid: &OccupancyGrid, border: Border) -> Self {
        let cells = grid.cells();
        Self::from_blocked(grid.width(), grid.height(), grid.resolution_m(), border, |i| {
            cells[i] != crate::grid::CellState::Free
        })
    }

    /// The field of a `width` x `height` grid whose blocked cells are those where `blocked(index)` holds.
    pub fn from_blocked(
        width: usize,
        height: usize,
        resolution_m: f64,
        border: Border,
        blocked: impl Fn(usize) -> bool,
    ) -> Self {
        let mut dist = vec![0u32; width * height];
        if width == 0 || height == 0 {
            return DistanceField {
                width,
                height,
                resolution_m,
                dist_sq_cells: dist,
            };
        }
        column_pass(&mut dist, width, height, border, blocked);
        // Rows are independent: large grids share them out over the cores.
        let workers = if dist.len() >= PARALLEL_MIN_CELLS {
            std::thread::available_parallelism()
                .map_or(1, |n| n.get())
                .min(MAX_WORKERS)
        } else {
            1
        };
        let row_passes = |chunk: &mut [u32]| {
            let mut scratch = RowScratch::new(width);
            for row in chunk.chunks_exact_mut(width) {
                row_pass(row, border, &mut scratch);
            }
        };
        if workers == 1 {
            row_passes(&mut dist);
        } else {
            let rows_per_worker = height.div_ceil(workers);
            std::thread::scope(|scope| {
                for chunk in dist.chunks_mut(rows_per_worker * width) {
                    scope.spawn(|| row_passes(chunk));
                }
            });
        }
        DistanceField {
            width,
            height,
            resolution_m,
            dist_sq_cells: dist,
        }
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }
    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }
    /// Cell size, metres.
    pub fn resolution_m(&self) -> f64 {
        self.resolution_m
    }
    /// Squared distance in cells from cell `index` to the nearest blocked cell ([`FAR_SQ`] if none).
    pub fn dist_sq_cells(&self, index: usize) -> u32 {
        self.dist_sq_cells[index]
    }
    /// All squared distances, row-major from the bottom row.
    pub fn as_slice(&self) -> &[u32] {
        &self.dist_sq_cells
    }
    /// Whether cell `index` is blocked.
    pub fn is_blocked(&self, index: usize) -> bool {
        self.dist_sq_cells[index] == 0
    }
    /// Clearance of cell `index` in metres: the distance from its centre to the nearest blocked cell's
    /// edge, taken as the centre-to-centre distance less half a cell (exact when the nearest blocked cell
    /// is straight along a row or column). `None` when there is no blocked cell at all.
    pub fn clearance_m(&self, index: usize) -> Option<f64> {
        match self.dist_sq_cells[index] {
            FAR_SQ => None,
            0 => Some(0.0),
            d => Some(((d as f64).sqrt() - 0.5) * self.resolution_m),
        }
    }
}

/// Vertical distance (in cells) to the nearest blocked cell in the same column, written into `dist`.
fn column_pass(
    dist: &mut [u32],
    width: usize,
    height: usize,
    border: Border,
    blocked: impl Fn(usize) -> bool,
) {
    let edge = match border {
        Border::Blocked => 1,
        Border::Open => NONE_IN_COLUMN,
    };
    for y in 0..height {
        let (below, row) = dist.split_at_mut(y * width);
        let row = &mut row[..width];
        let prev = if y == 0 {
            None
        } else {
            Some(&below[(y - 1) * width..])
        };
        for x in 0..width {
            row[x] = if blocked(y * width + x) {
                0
            } else {
                match prev {
                    Some(p) => (p[x] + 1).min(NONE_IN_COLUMN),
                    None => edge,
                }
            };
        }
    }
    for y in (0..height).rev() {
        let (row, above) = dist.split_at_mut((y + 1) * width);
        let row = &mut row[y * width..];
        if y + 1 == height {
            for v in row.iter_mut() {
                *v = (*v).min(edge);
            }
        } else {
            for (v, a) in row.iter_mut().zip(&above[..width]) {
                *v = (*v).min(a + 1);
            }
        }
    }
}

/// The lower envelope of one row's parabolas: positions, their values, and where each begins, as the
/// fraction `z_num / z_den` (kept as a fraction so that the hot loop multiplies instead of dividing).
struct RowScratch {
    v: Vec<i64>,
    fv: Vec<u64>,
    /// `fv + v * v`, as used by every intersection with parabola k.
    lifted: Vec<f64>,
    z_num: Vec<f64>,
    z_den: Vec<f64>,
}

impl RowScratch {
    fn new(width: usize) -> Self {
        RowScratch {
            v: vec![0; width + 2],
            fv: vec![0; width + 2],
            lifted: vec![0.0; width + 2],
            z_num: vec![0.0; width + 2],
            z_den: vec![1.0; width + 2],
        }
    }
}

/// Replace a row of column distances by exact squared Euclidean distances (the 1D transform of
/// Felzenszwalb and Huttenlocher applied to the squared column distances). With a blocked border the
/// virtual cells at -1 and `width` are sites of value 0. Intersections are compared as fractions of
/// integers held in `f64` (exact up to 2^53, i.e. for any grid within the scenario size limit).
fn row_pass(row: &mut [u32], border: Border, s: &mut RowScratch) {
    let n = row.len() as i64;
    let (first, last) = match border {
        Border::Blocked => (-1, n),
        Border::Open => (0, n - 1),
    };
    // The envelope is v[0..count]; parabola k starts at z[k] (z[0] is minus infinity).
    let mut count = 0usize;
    for q in first..=last {
        let fq = if q < 0 || q >= n {
            0
        } else {
            let g = row[q as usize];
            if g >= NONE_IN_COLUMN {
                continue;
            }
            g as u64 * g as u64
        };
        let a = fq as f64 + (q * q) as f64;
        while count > 0 {
            let k = count - 1;
            let num = a - s.lifted[k];
            let den = (2 * (q - s.v[k])) as f64;
            // The new parabola hides parabola k if it takes over at or before where k began.
            if k > 0 && num * s.z_den[k] <= s.z_num[k] * den {
                count -= 1;
                continue;
            }
            s.v[count] = q;
            s.fv[count] = fq;
            s.lifted[count] = a;
            s.z_num[count] = num;
            s.z_den[count] = den;
            count += 1;
            break;
        }
        if count == 0 {
            s.v[0] = q;
            s.fv[0] = fq;
            s.lifted[0] = a;
            count = 1;
        }
    }
    if count == 0 {
        row.fill(FAR_SQ);
        return;
    }
    let mut j = 0usize;
    for (x, out) in row.iter_mut().enumerate() {
        let xf = x as f64;
        while j + 1 < count && s.z_num[j + 1] < xf * s.z_den[j + 1] {
            j += 1;
        }
        let d = x as i64 - s.v[j];
        *out = ((d * d) as u64 + s.fv[j]).min(FAR_SQ as u64 - 1) as u32;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn brute(width: usize, height: usize, blocked: &[bool], border: Border) -> Vec<u32> {
        let mut out = vec![FAR_SQ; width * height];
        let (w, h) = (width as i64, height as i64);
        for y in 0..h {
            for x in 0..w {
                let mut best = u64::MAX;
                for by in -1..=h {
                    for bx in -1..=w {
                        let outside = bx < 0 || by < 0 || bx >= w || by >= h;
                        let is_blocked = if outside {
                            border == Border::Blocked
                        } else {
                            blocked[(by * w + bx) as usize]
                        };
                        if is_blocked {
                            best = best.min(((x - bx).pow(2) + (y - by).pow(2)) as u64);
                        }
                    }
                }
                if best != u64::MAX {
                    out[(y * w + x) as usize] = best as u32;
                }
            }
        }
        out
    }

    proptest! {
        #[test]
        fn matches_brute_force(
            width in 1usize..24, height in 1usize..24, density in 0.0f64..0.4, seed in any::<u64>(),
            blocked_border in any::<bool>(),
        ) {
            let mut state = seed | 1;
            let blocked: Vec<bool> = (0..width * height).map(|_| {
                state ^= state << 13; state ^= state >> 7; state ^= state << 17;
                (state % 1000) as f64 / 1000.0 < density
            }).collect();
            let border = if blocked_border { Border::Blocked } else { Border::Open };
            let field = DistanceField::from_blocked(width, height, 1.0, border, |i| blocked[i]);
            prop_assert_eq!(field.as_slice(), &brute(width, height, &blocked, border)[..]);
        }
    }

    #[test]
    fn empty_open_grid_is_far() {
        let field = DistanceField::from_blocked(5, 4, 0.1, Border::Open, |_| false);
        assert!(field.as_slice().iter().all(|&d| d == FAR_SQ));
        assert_eq!(field.clearance_m(0), None);
        let walled = DistanceField::from_blocked(5, 4, 0.1, Border::Blocked, |_| false);
        assert_eq!(walled.dist_sq_cells(0), 1);
        assert_eq!(
            walled.dist_sq_cells(5 + 2), // row 1 of width 5, column 2
            4,
            "(2,1): two cells from the bottom and left walls"
        );
        assert!((walled.clearance_m(0).unwrap() - 0.05).abs() < 1e-12);
    }
}
