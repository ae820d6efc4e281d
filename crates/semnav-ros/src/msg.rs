//! The ROS2 message types semnav speaks, declared by hand (no maintained crate of Humble message types
//! matches ros2-client 0.12): serde structs with their fields in wire order, so CDR encoding gives what
//! rclpy, RViz and Nav2 read. Byte arrays (`int8[]`, `uint8[]`) go through `serde_bytes`.

use ros2_client::builtin_interfaces::Time;
use ros2_client::{Message, MessageTypeName};
use serde::{Deserialize, Serialize};

/// `std_msgs/Header`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// When the data was taken.
    pub stamp: Time,
    /// The coordinate frame of the data.
    pub frame_id: String,
}

/// `geometry_msgs/Point`, metres.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Point {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// z, metres.
    pub z: f64,
}

/// `geometry_msgs/Quaternion`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

/// `geometry_msgs/Pose`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Pose {
    /// Position, metres.
    pub position: Point,
    /// Orientation.
    pub orientation: Quaternion,
}

/// `geometry_msgs/PoseStamped`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PoseStamped {
    /// Time and frame.
    pub header: Header,
    /// The pose.
    pub pose: Pose,
}

/// `nav_msgs/MapMetaData`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapMetaData {
    /// When the map was loaded.
    pub map_load_time: Time,
    /// Cell size, metres (a `float32` on the wire).
    pub resolution: f32,
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// The lower-left corner of cell (0, 0) in the map frame.
    pub origin: Pose,
}

/// `nav_msgs/OccupancyGrid`: row-major from cell (0, 0), values 0..=100 occupancy in percent, -1 unknown.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OccupancyGrid {
    /// Time and frame.
    pub header: Header,
    /// Size, resolution and origin.
    pub info: MapMetaData,
    /// `int8[]` on the wire, kept as bytes (two's complement: 255 is -1, unknown).
    #[serde(with = "serde_bytes")]
    pub data: Vec<u8>,
}

/// `nav_msgs/Path`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Path {
    /// Time and frame.
    pub header: Header,
    /// The poses, in order.
    pub poses: Vec<PoseStamped>,
}

/// `std_msgs/String`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StringMsg {
    /// The text.
    pub data: String,
}

impl Message for OccupancyGrid {}
impl Message for Path {}
impl Message for PoseStamped {}
impl Message for StringMsg {}

/// ROS type names of the messages above.
pub mod type_names {
    use super::MessageTypeName;

    /// `nav_msgs/OccupancyGrid`.
    pub fn occupancy_grid() -> MessageTypeName {
        MessageTypeName::new("nav_msgs", "OccupancyGrid")
    }
    /// `nav_msgs/Path`.
    pub fn path() -> MessageTypeName {
        MessageTypeName::new("nav_msgs", "Path")
    }
    /// `geometry_msgs/PoseStamped`.
    pub fn pose_stamped() -> MessageTypeName {
        MessageTypeName::new("geometry_msgs", "PoseStamped")
    }
    /// `std_msgs/String`.
    pub fn string() -> MessageTypeName {
        MessageTypeName::new("std_msgs", "String")
    }
}
