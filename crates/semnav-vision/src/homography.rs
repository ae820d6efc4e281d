//! Plane-to-plane homographies: fitting (normalised DLT), mapping points, inverting.
//!
//! A [`Homography`] maps homogeneous 2D points of one plane to another; here mostly the floor (world
//! frame, metres) to the image (pixels), and a tag's own square to the image.

use nalgebra::{DMatrix, Matrix3, Vector3};

/// A 3x3 projective map from one plane to another.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Homography {
    /// The matrix; `to ~ m * [from, 1]`.
    pub m: Matrix3<f64>,
}

impl Homography {
    /// The map from a matrix.
    pub fn new(m: Matrix3<f64>) -> Self {
        Homography { m }
    }

    /// Map one point; `None` when it goes to infinity.
    pub fn apply(&self, p: [f64; 2]) -> Option<[f64; 2]> {
        let v = self.m * Vector3::new(p[0], p[1], 1.0);
        (v.z.abs() > 1e-12).then(|| [v.x / v.z, v.y / v.z])
    }

    /// The inverse map; `None` for a singular matrix.
    pub fn inverse(&self) -> Option<Homography> {
        self.m.try_inverse().map(Homography::new)
    }

    /// `self` after `first`: maps `first`'s source plane to `self`'s target plane.
    pub fn after(&self, first: &Homography) -> Homography {
        Homography::new(self.m * first.m)
    }

    /// The least-squares homography taking each `from[i]` to `to[i]` (at least four points, no three
    /// collinear), by the DLT on Hartley-normalised points. `None` when the points are degenerate.
    pub fn fit(from: &[[f64; 2]], to: &[[f64; 2]]) -> Option<Homography> {
        if from.len() < 4 || from.len() != to.len() {
            return None;
        }
        let (tf, nf) = normalise(from)?;
        let (tt, nt) = normalise(to)?;
        let n = from.len();
        let mut a = DMatrix::<f64>::zeros(2 * n.max(5), 9);
        for i in 0..n {
            let [x, y] = nf[i];
            let [u, v] = nt[i];
            let r = 2 * i;
            let row0 = [-x, -y, -1.0, 0.0, 0.0, 0.0, u * x, u * y, u];
            let row1 = [0.0, 0.0, 0.0, -x, -y, -1.0, v * x, v * y, v];
            for c in 0..9 {
                a[(r, c)] = row0[c];
                a[(r + 1, c)] = row1[c];
            }
        }
        let svd = a.svd(false, true);
        let v_t = svd.v_t?;
        // The right singular vector of the smallest singular value.
        let (imin, _) = svd
            .singular_values
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))?;
        let h = v_t.row(imin);
        let hn = Matrix3::new(h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7], h[8]);
        let m = tt.try_inverse()? * hn * tf;
        let scale = m[(2, 2)];
        if !scale.is_finite() || scale.abs() < 1e-15 {
            return Some(Homography::new(m / m.norm()));
        }
        Some(Homography::new(m / scale))
    }
}

/// Translate to the centroid and scale to mean distance sqrt(2); returns the transform and the points.
fn normalise(points: &[[f64; 2]]) -> Option<(Matrix3<f64>, Vec<[f64; 2]>)> {
    let n = points.len() as f64;
    let cx = points.iter().map(|p| p[0]).sum::<f64>() / n;
    let cy = points.iter().map(|p| p[1]).sum::<f64>() / n;
    let mean = points.iter().map(|p| (p[0] - cx).hypot(p[1] - cy)).sum::<f64>() / n;
    if mean <= 1e-12 {
        return None;
    }
    let s = std::f64::consts::SQRT_2 / mean;
    let t = Matrix3::new(s, 0.0, -s * cx, 0.0, s, -s * cy, 0.0, 0.0, 1.0);
    Some((
        t,
        points
            .iter()
            .map(|p| [s * (p[0] - cx), s * (p[1] - cy)])
            .collect(),
    ))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn fits_a_known_projective_map() {
        let truth = Homography::new(Matrix3::new(
            800.0, 20.0, 640.0, -10.0, -790.0, 360.0, 0.01, 0.02, 1.0,
        ));
        let from: Vec<[f64; 2]> = [
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.5, 0.3],
            [0.2, 0.8],
        ]
        .to_vec();
        let to: Vec<[f64; 2]> = from.iter().map(|&p| truth.apply(p).unwrap()).collect();
        let fitted = Homography::fit(&from, &to).unwrap();
        for (p, q) in from.iter().zip(&to) {
            let r = fitted.apply(*p).unwrap();
            assert!((r[0] - q[0]).abs() < 1e-6 && (r[1] - q[1]).abs() < 1e-6);
        }
        let back = fitted.inverse().unwrap().apply(to[4]).unwrap();
        assert!((back[0] - 0.5).abs() < 1e-9 && (back[1] - 0.3).abs() < 1e-9);
    }

    #[test]
    fn collinear_points_do_not_fit() {
        let from = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0]];
        assert!(Homography::fit(&from, &from).is_none_or(|h| h.m.determinant().abs() < 1e-9));
    }
}
