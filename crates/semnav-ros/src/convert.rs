//! Conversions between semnav's world-frame types and the ROS messages: the occupancy grid (same
//! row-major layout, origin at the lower-left corner of cell (0, 0)), paths with headings along their
//! segments, and planar poses (heading as a rotation about z).

use ros2_client::builtin_interfaces::Time;
use semnav_core::geometry::Point2;
use semnav_core::grid::{CellState, OccupancyGrid};
use semnav_core::scene::Pose2;

use crate::msg;

/// ROS occupancy of a cell: 0 free, 100 occupied, -1 (255 as a byte) unknown.
pub fn occupancy_value(state: CellState) -> u8 {
    match state {
        CellState::Free => 0,
        CellState::Occupied => 100,
        CellState::Unknown => (-1i8) as u8,
    }
}

/// The quaternion of a rotation by `heading_rad` about z.
pub fn heading_quaternion(heading_rad: f64) -> msg::Quaternion {
    let half_rad = heading_rad / 2.0;
    msg::Quaternion {
        x: 0.0,
        y: 0.0,
        z: half_rad.sin(),
        w: half_rad.cos(),
    }
}

/// The rotation about z of a quaternion (its yaw), radians in (-pi, pi].
pub fn quaternion_heading_rad(q: &msg::Quaternion) -> f64 {
    let siny_cosp = 2.0 * (q.w * q.z + q.x * q.y);
    let cosy_cosp = 1.0 - 2.0 * (q.y * q.y + q.z * q.z);
    siny_cosp.atan2(cosy_cosp)
}

/// A header for `frame_id` at `stamp`.
pub fn header(frame_id: &str, stamp: Time) -> msg::Header {
    msg::Header {
        stamp,
        frame_id: frame_id.to_string(),
    }
}

/// A planar pose as a ROS pose on the floor (z = 0).
pub fn pose(pose: Pose2) -> msg::Pose {
    msg::Pose {
        position: msg::Point {
            x: pose.position.x,
            y: pose.position.y,
            z: 0.0,
        },
        orientation: heading_quaternion(pose.heading_rad),
    }
}

/// The planar pose of a ROS pose (z and tilt dropped).
pub fn pose2(pose: &msg::Pose) -> Pose2 {
    Pose2 {
        position: Point2::new(pose.position.x, pose.position.y),
        heading_rad: quaternion_heading_rad(&pose.orientation),
    }
}

/// The map message of `grid`.
pub fn map(grid: &OccupancyGrid, frame_id: &str, stamp: Time) -> msg::OccupancyGrid {
    msg::OccupancyGrid {
        header: header(frame_id, stamp),
        info: map_info(grid, stamp),
        data: grid.cells().iter().map(|&c| occupancy_value(c)).collect(),
    }
}

/// The size, resolution and origin of `grid`, loaded at `stamp`.
pub fn map_info(grid: &OccupancyGrid, stamp: Time) -> msg::MapMetaData {
    msg::MapMetaData {
        map_load_time: stamp,
        resolution: grid.resolution_m() as f32,
        width: grid.width() as u32,
        height: grid.height() as u32,
        origin: pose(Pose2 {
            position: grid.origin_m(),
            heading_rad: 0.0,
        }),
    }
}

/// The path message of `points_m` ([`path_poses`]).
pub fn path(points_m: &[Point2], frame_id: &str, stamp: Time) -> msg::Path {
    msg::Path {
        header: header(frame_id, stamp),
        poses: path_poses(points_m)
            .map(|pose| msg::PoseStamped {
                header: header(frame_id, stamp),
                pose,
            })
            .collect(),
    }
}

/// The poses of a path through `points_m`: each faces the next point (the last keeps the last
/// segment's heading; a single point faces +x).
pub fn path_poses(points_m: &[Point2]) -> impl Iterator<Item = msg::Pose> + '_ {
    let mut heading_rad = 0.0;
    points_m.iter().enumerate().map(move |(k, &p)| {
        if let Some(next) = points_m.get(k + 1) {
            heading_rad = (next.y - p.y).atan2(next.x - p.x);
        }
        pose(Pose2 {
            position: p,
            heading_rad,
        })
    })
}

/// The points of a path message, metres.
pub fn path_points_m(path: &msg::Path) -> Vec<Point2> {
    path.poses
        .iter()
        .map(|p| Point2::new(p.pose.position.x, p.pose.position.y))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_survive_the_quaternion_round_trip() {
        for k in -35..=35 {
            let heading_rad = k as f64 * 0.09;
            let back = quaternion_heading_rad(&heading_quaternion(heading_rad));
            let wrapped = (heading_rad - back + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                - std::f64::consts::PI;
            assert!(wrapped.abs() < 1e-12, "{heading_rad} came back as {back}");
        }
    }

    #[test]
    fn the_map_keeps_the_row_major_layout_and_codes_occupancy_as_ros_does() {
        let mut grid = OccupancyGrid::new(3, 2, 0.01, Point2::new(0.5, -0.25), CellState::Free);
        grid.set(1, CellState::Occupied); // column 1, row 0
        grid.set(5, CellState::Unknown); // column 2, row 1
        let m = map(&grid, "map", Time::ZERO);
        assert_eq!((m.info.width, m.info.height), (3, 2));
        assert_eq!(m.info.resolution, 0.01f32);
        assert_eq!((m.info.origin.position.x, m.info.origin.position.y), (0.5, -0.25));
        assert_eq!(m.data, vec![0, 100, 0, 0, 0, 255]);
        assert_eq!(m.data[5] as i8, -1);
        assert_eq!(m.header.frame_id, "map");
    }

    #[test]
    fn path_poses_face_along_their_segments() {
        let points = [
            Point2::new(0.0, 0.0),
            Point2::new(1.0, 0.0),
            Point2::new(1.0, 1.0),
        ];
        let p = path(&points, "map", Time::ZERO);
        let headings: Vec<f64> = p.poses.iter().map(|s| pose2(&s.pose).heading_rad).collect();
        let quarter = std::f64::consts::FRAC_PI_2;
        assert!(headings[0].abs() < 1e-12);
        assert!((headings[1] - quarter).abs() < 1e-12);
        assert!((headings[2] - quarter).abs() < 1e-12);
        assert_eq!(path_points_m(&p), points.to_vec());
    }
}
