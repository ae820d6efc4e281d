//! Pinhole camera intrinsics, and the homography of a plane parallel to the floor at a given height
//! (the robot's tag rides 8 cm up: read through the floor homography it would be centimetres off).

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::homography::Homography;

/// Pinhole intrinsics, pixels (no lens distortion: rectify frames first if the lens has any).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Intrinsics {
    /// Focal length along x, pixels.
    pub fx_px: f64,
    /// Focal length along y, pixels.
    pub fy_px: f64,
    /// Principal point x, pixels.
    pub cx_px: f64,
    /// Principal point y, pixels.
    pub cy_px: f64,
}

impl Intrinsics {
    /// Square pixels with the principal point at the image centre.
    pub fn centred(focal_px: f64, width_px: u32, height_px: u32) -> Self {
        Intrinsics {
            fx_px: focal_px,
            fy_px: focal_px,
            cx_px: f64::from(width_px) / 2.0,
            cy_px: f64::from(height_px) / 2.0,
        }
    }

    /// The camera matrix K.
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.fx_px, 0.0, self.cx_px, 0.0, self.fy_px, self.cy_px, 0.0, 0.0, 1.0,
        )
    }
}

/// The homography from the plane `z = height_m` (world x, y in metres) to the image, given the floor's
/// (`z = 0`) homography and the intrinsics: the floor homography is `K [r1 r2 t]`, the raised plane's is
/// `K [r1 r2 (t + height r3)]`. `None` when the floor homography is singular.
pub fn raised_plane(
    floor_to_image: &Homography,
    intrinsics: &Intrinsics,
    height_m: f64,
) -> Option<Homography> {
    let k = intrinsics.matrix();
    let m = k.try_inverse()? * floor_to_image.m;
    let (c1, c2, c3) = (
        m.column(0).into_owned(),
        m.column(1).into_owned(),
        m.column(2).into_owned(),
    );
    let scale = 2.0 / (c1.norm() + c2.norm());
    if !scale.is_finite() {
        return None;
    }
    // The sign that puts the floor in front of the camera (positive depth).
    let sign = if c3.z >= 0.0 { 1.0 } else { -1.0 };
    let (r1, r2, t): (Vector3<f64>, Vector3<f64>, Vector3<f64>) =
        (c1 * scale * sign, c2 * scale * sign, c3 * scale * sign);
    let r3 = r1.cross(&r2).normalize();
    let t_raised = t + r3 * height_m;
    let mut raised = Matrix3::zeros();
    raised.set_column(0, &r1);
    raised.set_column(1, &r2);
    raised.set_column(2, &t_raised);
    Some(Homography::new(k * raised))
}
