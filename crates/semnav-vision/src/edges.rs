//! Sub-pixel refinement of a detected tag's outline: each side of the black border's outer edge is
//! located along its normal at many points (where the brightness crosses half-way from the black
//! border to the white ring), a line is fitted to each side, and the four lines' intersections give
//! the corners of a new tag-to-image homography. Noise moves single corners by tenths of a pixel;
//! a line through dozens of edge points moves much less.

use image::GrayImage;

use crate::homography::Homography;
use crate::tags::TagDetection;

/// Bilinear sample of a grey image at continuous coordinates (pixel centres at +0.5).
fn sample(img: &GrayImage, x: f64, y: f64) -> Option<f64> {
    let (u, v) = (x - 0.5, y - 0.5);
    if u < 0.0 || v < 0.0 || u >= f64::from(img.width() - 1) || v >= f64::from(img.height() - 1) {
        return None;
    }
    let (x0, y0) = (u as u32, v as u32);
    let (ax, ay) = (u - f64::from(x0), v - f64::from(y0));
    let p = |xx: u32, yy: u32| f64::from(img.get_pixel(xx, yy).0[0]);
    let top = p(x0, y0) * (1.0 - ax) + p(x0 + 1, y0) * ax;
    let bottom = p(x0, y0 + 1) * (1.0 - ax) + p(x0 + 1, y0 + 1) * ax;
    Some(top * (1.0 - ay) + bottom * ay)
}

/// The line `point + t * direction` best fitting `points` (total least squares).
fn fit_line(points: &[[f64; 2]]) -> Option<([f64; 2], [f64; 2])> {
    if points.len() < 4 {
        return None;
    }
    let n = points.len() as f64;
    let (mx, my) = (
        points.iter().map(|p| p[0]).sum::<f64>() / n,
        points.iter().map(|p| p[1]).sum::<f64>() / n,
    );
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for p in points {
        let (dx, dy) = (p[0] - mx, p[1] - my);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    Some(([mx, my], [angle.cos(), angle.sin()]))
}

fn intersect(a: ([f64; 2], [f64; 2]), b: ([f64; 2], [f64; 2])) -> Option<[f64; 2]> {
    let ((p, d), (q, e)) = (a, b);
    let den = d[0] * e[1] - d[1] * e[0];
    if den.abs() < 1e-9 {
        return None;
    }
    let t = ((q[0] - p[0]) * e[1] - (q[1] - p[1]) * e[0]) / den;
    Some([p[0] + t * d[0], p[1] + t * d[1]])
}

/// The detection's tag-to-image homography refitted to sub-pixel edges of its black border, or `None`
/// when the edges cannot be found (then keep the detector's own).
pub fn refine(gray: &GrayImage, det: &TagDetection, cells_across_border: f64) -> Option<Homography> {
    let h = &det.tag_to_image;
    // Sides as (fixed coordinate index, its value): x = -1, y = -1, x = 1, y = 1 in tag coordinates.
    let sides: [(usize, f64); 4] = [(1, -1.0), (0, 1.0), (1, 1.0), (0, -1.0)];
    // Search half a cell either side of the current edge.
    let cell = 2.0 / cells_across_border;
    let mut lines = Vec::with_capacity(4);
    for (axis, value) in sides {
        let mut edge_points = Vec::new();
        let samples = 40;
        for k in 0..samples {
            let t = -0.85 + 1.7 * (k as f64 + 0.5) / samples as f64;
            let on = |offset: f64| {
                let mut q = [t, t];
                q[axis] = value * (1.0 + offset);
                q
            };
            let p = h.apply(on(0.0))?;
            let out = h.apply(on(cell / 2.0))?;
            let len = (out[0] - p[0]).hypot(out[1] - p[1]);
            if len < 0.5 {
                return None;
            }
            let n = [(out[0] - p[0]) / len, (out[1] - p[1]) / len];
            // Profile from half a cell inside (black) to half a cell outside (white), quarter pixels.
            let steps = (2.0 * len / 0.25).ceil() as usize;
            let offsets: Vec<f64> = (0..=steps)
                .map(|i| -len + 2.0 * len * i as f64 / steps as f64)
                .collect();
            let profile: Option<Vec<f64>> = offsets
                .iter()
                .map(|&o| sample(gray, p[0] + n[0] * o, p[1] + n[1] * o))
                .collect();
            let Some(profile) = profile else { continue };
            let m = (profile.len() / 5).max(1);
            let inner = profile[..m].iter().sum::<f64>() / m as f64;
            let outer = profile[profile.len() - m..].iter().sum::<f64>() / m as f64;
            if outer - inner < 20.0 {
                continue;
            }
            let mid = (inner + outer) / 2.0;
            let crossing = profile
                .windows(2)
                .enumerate()
                .find(|(_, w)| w[0] < mid && w[1] >= mid);
            if let Some((i, w)) = crossing {
                let f = (mid - w[0]) / (w[1] - w[0]);
                let o = offsets[i] + f * (offsets[i + 1] - offsets[i]);
                edge_points.push([p[0] + n[0] * o, p[1] + n[1] * o]);
            }
        }
        if edge_points.len() < samples / 2 {
            return None;
        }
        lines.push(fit_line(&edge_points)?);
    }
    // Corners: (-1,-1) = sides y=-1 and x=-1, (1,-1), (1,1), (-1,1).
    let corners = [
        intersect(lines[0], lines[3])?,
        intersect(lines[0], lines[1])?,
        intersect(lines[2], lines[1])?,
        intersect(lines[2], lines[3])?,
    ];
    let tag = [[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]];
    // A refinement that moves a corner by more than a pixel found something else.
    for (q, c) in tag.iter().zip(&corners) {
        let old = h.apply(*q)?;
        if (old[0] - c[0]).hypot(old[1] - c[1]) > 1.0 {
            return None;
        }
    }
    Homography::fit(&tag, &corners)
}
