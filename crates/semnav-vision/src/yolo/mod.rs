//! A YOLOv8 detector: letterboxing a frame to the network's square input, decoding its output
//! (`[1, 4 + classes, anchors]`: box centre x, y, width, height in input pixels, then one score per
//! class), non-maximum suppression, and the mapping of class ids to obstacles, goals and the robot.
//! Running the network needs ONNX Runtime (feature `yolo`, module `onnx`); the rest is plain Rust.

pub mod decode;
#[cfg(feature = "yolo")]
pub mod onnx;

pub use decode::{decode, letterbox, non_max_suppression, ClassRole, Detection, Letterbox, YoloConfig};

use semnav_core::geometry::{Point2, Shape};
use semnav_core::scene::{Goal, Obstacle};

use crate::calibration::Calibration;

/// Obstacles (each box's floor outline, a quadrilateral) and goals (each box's centre on the floor) of
/// `detections`, through the floor calibration; robot and ignored boxes are left out.
pub fn scene_parts(detections: &[Detection], calibration: &Calibration) -> (Vec<Obstacle>, Vec<Goal>) {
    let floor = |p: [f64; 2]| {
        calibration
            .image_to_floor
            .apply(p)
            .map(|q| Point2::new(q[0], q[1]))
    };
    let mut obstacles = Vec::new();
    let mut goals = Vec::new();
    for d in detections {
        match d.role {
            ClassRole::Obstacle => {
                let corners: Option<Vec<Point2>> = d.corners_px().into_iter().map(floor).collect();
                if let Some(corners) = corners {
                    obstacles.push(Obstacle {
                        id: format!("obstacle-{}", obstacles.len() + 1),
                        shape: Shape::Polygon(corners),
                        label: None,
                        keepout_m: None,
                    });
                }
            }
            ClassRole::Goal => {
                if let Some(position) = floor(d.center_px) {
                    goals.push(Goal {
                        id: format!("G{}", goals.len() + 1),
                        position,
                        label: None,
                    });
                }
            }
            ClassRole::Robot | ClassRole::Ignore => {}
        }
    }
    (obstacles, goals)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::homography::Homography;
    use nalgebra::Matrix3;

    #[test]
    fn boxes_land_on_the_floor_by_role() {
        // A camera looking straight down: 500 px per metre, y flipped, origin at (100, 600).
        let floor_to_image =
            Homography::new(Matrix3::new(500.0, 0.0, 100.0, 0.0, -500.0, 600.0, 0.0, 0.0, 1.0));
        let calibration = Calibration {
            image_to_floor: floor_to_image.inverse().unwrap(),
            floor_to_image,
            reprojection_rms_px: 0.0,
            reprojection_max_px: 0.0,
            tag_ids: vec![],
        };
        let det = |role, center_px, size_px| Detection {
            class_id: 0,
            role,
            score: 0.9,
            center_px,
            size_px,
        };
        let (obstacles, goals) = scene_parts(
            &[
                det(ClassRole::Obstacle, [350.0, 350.0], [100.0, 50.0]),
                det(ClassRole::Goal, [600.0, 100.0], [10.0, 10.0]),
                det(ClassRole::Robot, [200.0, 200.0], [60.0, 30.0]),
            ],
            &calibration,
        );
        assert_eq!((obstacles.len(), goals.len()), (1, 1));
        let bb = obstacles[0].shape.aabb();
        assert!(
            (bb.min.x - 0.4).abs() < 1e-9 && (bb.max.x - 0.6).abs() < 1e-9,
            "{bb:?}"
        );
        assert!(
            (bb.min.y - 0.45).abs() < 1e-9 && (bb.max.y - 0.55).abs() < 1e-9,
            "{bb:?}"
        );
        assert!(goals[0].position.distance(Point2::new(1.0, 1.0)) < 1e-9);
    }
}
