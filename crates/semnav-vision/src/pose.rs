//! The robot's pose from its tag: the tag's own homography mapped through the homography of the plane
//! at the tag's height (from the floor calibration and the intrinsics), or through the floor's when no
//! intrinsics are known.

use semnav_core::geometry::Point2;
use semnav_core::scene::Pose2;

use crate::calibration::Calibration;
use crate::camera::{raised_plane, Intrinsics};
use crate::error::VisionError;
use crate::homography::Homography;
use crate::tags::TagDetection;

/// The robot's pose as seen in one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotPose {
    /// Position (the tag's centre) and heading (the printed tag's x axis), world frame.
    pub pose: Pose2,
    /// Whether the tag was read on its own height's plane (intrinsics known).
    pub height_corrected: bool,
    /// Image (pixels) to the tag's plane (world x, y, metres).
    pub image_to_tag_plane: Homography,
}

/// The pose of the robot whose tag is `detection`, `height_m` above the floor.
pub fn robot_pose(
    calibration: &Calibration,
    intrinsics: Option<&Intrinsics>,
    height_m: f64,
    detection: &TagDetection,
) -> Result<RobotPose, VisionError> {
    let plane_to_image = match intrinsics {
        Some(k) => raised_plane(&calibration.floor_to_image, k, height_m).ok_or(VisionError::Homography {
            what: "robot tag plane",
            reason: "the floor homography does not decompose with these intrinsics",
        })?,
        None => calibration.floor_to_image,
    };
    let image_to_plane = plane_to_image.inverse().ok_or(VisionError::Homography {
        what: "robot tag plane",
        reason: "singular",
    })?;
    let tag_to_plane = image_to_plane.after(&detection.tag_to_image);
    let bad = VisionError::Homography {
        what: "robot tag",
        reason: "the tag maps to infinity",
    };
    let centre = tag_to_plane.apply([0.0, 0.0]).ok_or(bad)?;
    // The heading from both of the tag's axes: its x axis, and its y axis (down the print) turned
    // by 90 degrees; their circular mean halves the corner noise's effect.
    let points: Option<Vec<[f64; 2]>> = [[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0], [0.0, -1.0]]
        .iter()
        .map(|&q| tag_to_plane.apply(q))
        .collect();
    let Some(p) = points else {
        return Err(VisionError::Homography {
            what: "robot tag",
            reason: "the tag maps to infinity",
        });
    };
    let along_x = (p[0][1] - p[1][1]).atan2(p[0][0] - p[1][0]);
    let along_y = (p[2][1] - p[3][1]).atan2(p[2][0] - p[3][0]) + std::f64::consts::FRAC_PI_2;
    let heading_rad = (along_x.sin() + along_y.sin()).atan2(along_x.cos() + along_y.cos());
    Ok(RobotPose {
        pose: Pose2 {
            position: Point2::new(centre[0], centre[1]),
            heading_rad,
        },
        height_corrected: intrinsics.is_some(),
        image_to_tag_plane: image_to_plane,
    })
}
