//! Sub-pixel sizes of dark regions. A thresholded mask places edges only to the pixel (2 mm); the
//! brightness of the pixels along an edge says how much of each the obstacle covers. With each pixel's
//! coverage `(floor - luminance) / (floor - obstacle)` (not clamped, so noise averages out), a region's
//! area, centroid and second moments are sub-pixel accurate; a rectangle's sides follow from its
//! moments (`side = sqrt(12 variance)`), a disc's radius and a polygon's scale from its area.

use semnav_core::geometry::Point2;

use crate::segment::TopDown;

/// A region's coverage-weighted area and moments, world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// Area, square metres.
    pub area_m2: f64,
    /// Centroid, metres.
    pub centroid: Point2,
    /// Covariance `[xx, xy, yy]`, square metres.
    pub cov: [f64; 3],
}

impl Moments {
    /// The variance along the unit direction `(cos a, sin a)`.
    pub fn variance_along(&self, angle_rad: f64) -> f64 {
        let (s, c) = angle_rad.sin_cos();
        c * c * self.cov[0] + 2.0 * s * c * self.cov[1] + s * s * self.cov[2]
    }
}

/// Pixels of the band searched around a region for partly covered pixels.
pub const BAND_PX: i64 = 3;

/// The coverage moments of region `pixels` (column, row), whose band of [`BAND_PX`] pixels is read
/// except where `other` says a pixel belongs to another region; `luma` and `floor` are per pixel.
pub fn coverage_moments(
    top: &TopDown,
    pixels: &[(u32, u32)],
    luma: &[f32],
    floor: &[f32],
    other: impl Fn(usize) -> bool,
) -> Option<Moments> {
    let (w, h) = (i64::from(top.width()), i64::from(top.height()));
    let (mut x0, mut y0, mut x1, mut y1) = (i64::MAX, i64::MAX, i64::MIN, i64::MIN);
    for &(x, y) in pixels {
        let (x, y) = (i64::from(x), i64::from(y));
        x0 = x0.min(x);
        y0 = y0.min(y);
        x1 = x1.max(x);
        y1 = y1.max(y);
    }
    if pixels.is_empty() {
        return None;
    }
    // Local bitmaps over the region's box grown by the band.
    let (bx0, by0) = ((x0 - BAND_PX).max(0), (y0 - BAND_PX).max(0));
    let (bx1, by1) = ((x1 + BAND_PX).min(w - 1), (y1 + BAND_PX).min(h - 1));
    let (bw, bh) = ((bx1 - bx0 + 1) as usize, (by1 - by0 + 1) as usize);
    let mut inside = vec![false; bw * bh];
    for &(x, y) in pixels {
        inside[(i64::from(y) - by0) as usize * bw + (i64::from(x) - bx0) as usize] = true;
    }
    // Horizontal then vertical dilation by the band.
    let r = BAND_PX as usize;
    let mut rows = vec![false; bw * bh];
    for y in 0..bh {
        for x in 0..bw {
            rows[y * bw + x] = (x.saturating_sub(r)..(x + r + 1).min(bw)).any(|xx| inside[y * bw + xx]);
        }
    }
    let mut band = vec![false; bw * bh];
    for y in 0..bh {
        for x in 0..bw {
            band[y * bw + x] = (y.saturating_sub(r)..(y + r + 1).min(bh)).any(|yy| rows[yy * bw + x]);
        }
    }
    // The floor right around the region: a plane fitted to the band's pixels at least two pixels out.
    let near = |lx: usize, ly: usize| {
        (ly.saturating_sub(1)..(ly + 2).min(bh))
            .any(|yy| (lx.saturating_sub(1)..(lx + 2).min(bw)).any(|xx| inside[yy * bw + xx]))
    };
    let mut normal = nalgebra::Matrix3::<f64>::zeros();
    let mut rhs = nalgebra::Vector3::<f64>::zeros();
    for ly in 0..bh {
        for lx in 0..bw {
            let li = ly * bw + lx;
            let (x, y) = (lx as i64 + bx0, ly as i64 + by0);
            let i = (y * w + x) as usize;
            if !band[li] || inside[li] || top.ignore[i] || other(i) || near(lx, ly) {
                continue;
            }
            let q = nalgebra::Vector3::new(1.0, lx as f64, ly as f64);
            normal += q * q.transpose();
            rhs += q * f64::from(luma[i]);
        }
    }
    let plane = normal.try_inverse().map(|inv| inv * rhs);
    // The obstacle's own darkness: the median of its pixels.
    let mut dark: Vec<f32> = pixels
        .iter()
        .map(|&(x, y)| luma[(y as usize) * w as usize + x as usize])
        .collect();
    dark.sort_by(f32::total_cmp);
    let d = f64::from(dark[dark.len() / 2]);
    let (mut sw, mut sx, mut sy, mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for ly in 0..bh {
        for lx in 0..bw {
            let li = ly * bw + lx;
            if !band[li] {
                continue;
            }
            let (x, y) = (lx as i64 + bx0, ly as i64 + by0);
            let i = (y * w + x) as usize;
            if top.ignore[i] || (!inside[li] && other(i)) {
                continue;
            }
            let f = plane.map_or(f64::from(floor[i]), |p| p.x + p.y * lx as f64 + p.z * ly as f64);
            if !f.is_finite() || f - d < 1.0 {
                continue;
            }
            let c = ((f - f64::from(luma[i])) / (f - d)).clamp(-0.5, 1.5);
            let p = top.world_of(x as f64 + 0.5, y as f64 + 0.5);
            sw += c;
            sx += c * p.x;
            sy += c * p.y;
            sxx += c * p.x * p.x;
            sxy += c * p.x * p.y;
            syy += c * p.y * p.y;
        }
    }
    if sw <= 0.0 {
        return None;
    }
    let (mx, my) = (sx / sw, sy / sw);
    // Each pixel's own extent adds 1/12 of a pixel squared to the variance of a continuous region.
    let px2 = top.m_per_px * top.m_per_px;
    Some(Moments {
        area_m2: sw * px2,
        centroid: Point2::new(mx, my),
        cov: [
            sxx / sw - mx * mx + px2 / 12.0,
            sxy / sw - mx * my,
            syy / sw - my * my + px2 / 12.0,
        ],
    })
}
