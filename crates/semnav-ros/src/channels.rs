//! The graph's topics as channels of bytes, for a recording and the live view: each topic's ROS type
//! with its `ros2msg` schema (the definitions as rosbag2 stores them), and each [`Shown`] thing as the
//! CDR bytes the ROS nodes send (little-endian, with the 4-byte encapsulation header), written field by
//! field into a reused buffer rather than through the [`msg`] structs, for a recording must stay cheap.
//! Besides the ROS graph's topics there are two of semnav's own: every event of the run log, and the
//! scenario.

use std::borrow::Cow;
use std::sync::OnceLock;

use byteorder::LittleEndian;
use ros2_client::builtin_interfaces::Time;
use serde::{Deserialize, Serialize};

use semnav_core::geometry::Point2;
use semnav_core::grid::{CellState, OccupancyGrid};
use semnav_core::scenario::file_form;
use semnav_core::scene::{Scenario, Scene};
use semnav_mission::Event;

use crate::config::RosConfig;
use crate::view::{GraphView, Shown};
use crate::{convert, msg};

/// Every event of the run log, as JSON (the log's lines), on this topic.
pub const EVENTS_TOPIC: &str = "/semnav/events";
/// The scenario file's text, once at the start, on this topic.
pub const SCENARIO_TOPIC: &str = "/semnav/scenario";

/// The schema encoding of every channel.
pub const SCHEMA_ENCODING: &str = "ros2msg";
/// The message encoding of every channel.
pub const MESSAGE_ENCODING: &str = "cdr";

/// The encapsulation header of little-endian plain CDR.
const CDR_LE: [u8; 4] = [0, 1, 0, 0];

/// Which topic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Topic {
    /// The occupancy grid.
    Map,
    /// The keepout layer.
    Keepout,
    /// Candidate k's path.
    Candidate(usize),
    /// The path being walked.
    Plan,
    /// The decisions.
    Decision,
    /// The robot's pose.
    Pose,
    /// The run log's events.
    Events,
    /// The scenario.
    Scenario,
}

/// One channel: a topic, its ROS type and that type's definition.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// Which topic.
    pub topic: Topic,
    /// Its name on the graph (`/map`, `/candidates/c3`, ...).
    pub name: String,
    /// The ROS type, `nav_msgs/msg/OccupancyGrid` and the like.
    pub schema_name: &'static str,
    /// The type's `ros2msg` definition, the types it uses appended.
    pub schema: &'static str,
}

/// The channels of a run with `config`'s topic names and candidate topics, in [`Channels::slot`] order.
#[derive(Debug, Clone, PartialEq)]
pub struct Channels {
    /// Every channel.
    pub all: Vec<Channel>,
    candidates: usize,
}

impl Channels {
    /// The channels `config` names.
    pub fn new(config: &RosConfig) -> Channels {
        let t = &config.topics;
        let [grid, path, pose] = schemas();
        let grid = ("nav_msgs/msg/OccupancyGrid", grid.as_str());
        let path = ("nav_msgs/msg/Path", path.as_str());
        let string = ("std_msgs/msg/String", STRING);
        let mut all = Vec::with_capacity(config.max_candidate_topics + 7);
        all.push(channel(Topic::Map, &t.map, &grid));
        all.push(channel(Topic::Keepout, &t.keepout, &grid));
        for k in 0..config.max_candidate_topics {
            all.push(channel(
                Topic::Candidate(k),
                &format!("{}/c{k}", t.candidates),
                &path,
            ));
        }
        all.push(channel(Topic::Plan, &t.plan, &path));
        all.push(channel(Topic::Decision, &t.decision, &string));
        all.push(channel(
            Topic::Pose,
            &t.pose,
            &("geometry_msgs/msg/PoseStamped", pose.as_str()),
        ));
        all.push(channel(Topic::Events, EVENTS_TOPIC, &string));
        all.push(channel(Topic::Scenario, SCENARIO_TOPIC, &string));
        Channels {
            all,
            candidates: config.max_candidate_topics,
        }
    }

    /// The position of `topic`'s channel in [`Channels::all`] (`None`: a candidate beyond the topics).
    pub fn slot(&self, topic: Topic) -> Option<usize> {
        let n = self.candidates;
        match topic {
            Topic::Map => Some(0),
            Topic::Keepout => Some(1),
            Topic::Candidate(k) => (k < n).then_some(2 + k),
            Topic::Plan => Some(2 + n),
            Topic::Decision => Some(3 + n),
            Topic::Pose => Some(4 + n),
            Topic::Events => Some(5 + n),
            Topic::Scenario => Some(6 + n),
        }
    }
}

/// A run's events as channel messages: what [`GraphView`] shows of each, in CDR, and the event itself
/// on [`EVENTS_TOPIC`], stamped in robot time that never goes back (whole nanoseconds); the keepout
/// layer only from the first one with a keepout in it on; the candidates on as many topics as the set
/// has, and an empty path on each topic beyond that held one. The messages are written straight into
/// one buffer that every event reuses ([`Encoder::messages`]).
#[derive(Debug)]
pub struct Encoder<'s> {
    channels: Cow<'s, Channels>,
    view: GraphView<'s>,
    frame_id: Cow<'s, str>,
    last_ns: u64,
    keepout_seen: bool,
    /// Candidate topics that hold a path.
    candidates_held: usize,
    /// The latest messages' bytes, one after the other.
    buf: Vec<u8>,
    /// Each of the latest messages' topic and where its bytes end in `buf`.
    ends: Vec<(Topic, usize)>,
}

impl<'s> Encoder<'s> {
    /// The encoder of a run on `scene` with `config`'s topics and frame.
    pub fn new(scene: &'s Scene, config: &RosConfig) -> Encoder<'s> {
        Encoder::on(
            scene,
            Cow::Owned(Channels::new(config)),
            Cow::Owned(config.frame_id.clone()),
        )
    }

    /// The encoder of a run on `scene` with `channels` and `frame_id` made once for many runs.
    pub fn sharing(scene: &'s Scene, channels: &'s Channels, frame_id: &'s str) -> Encoder<'s> {
        Encoder::on(scene, Cow::Borrowed(channels), Cow::Borrowed(frame_id))
    }

    fn on(scene: &'s Scene, channels: Cow<'s, Channels>, frame_id: Cow<'s, str>) -> Encoder<'s> {
        Encoder {
            channels,
            view: GraphView::new(scene),
            frame_id,
            last_ns: 0,
            keepout_seen: false,
            candidates_held: 0,
            buf: Vec::new(),
            ends: Vec::new(),
        }
    }

    /// The channels it encodes for.
    pub fn channels(&self) -> &Channels {
        &self.channels
    }

    /// The messages of the latest [`Encoder::event`] or [`Encoder::scenario`], each with its topic.
    pub fn messages(&self) -> impl Iterator<Item = (Topic, &[u8])> {
        let mut start = 0;
        self.ends.iter().map(move |&(topic, end)| {
            let data = &self.buf[start..end];
            start = end;
            (topic, data)
        })
    }

    /// Encode the scenario's message on [`SCENARIO_TOPIC`] (stamp 0, the run's first), the one of
    /// [`Encoder::messages`] afterwards: the scenario file's text, as JSON (YAML too; written many
    /// times faster than YAML, which counts for a short trial).
    pub fn scenario(&mut self, scenario: &Scenario) -> Result<(), CdrError> {
        self.clear();
        let mut m = Cdr::begin(&mut self.buf);
        m.json(&file_form(scenario))
            .map_err(|e| CdrError::Encode(format!("the scenario as JSON: {e}")))?;
        self.ends.push((Topic::Scenario, self.buf.len()));
        Ok(())
    }

    /// Encode the messages of `event` ([`Encoder::messages`] afterwards); their stamp, nanoseconds of
    /// robot time.
    pub fn event(&mut self, event: &Event<'_>) -> Result<u64, CdrError> {
        self.clear();
        let shown = self
            .view
            .shown(event)
            .map_err(|e| CdrError::Encode(e.to_string()))?;
        let stamp_ns = ((self.view.now_s().max(0.0) * 1e9).round() as u64).max(self.last_ns);
        self.last_ns = stamp_ns;
        let stamp = Time::from_nanos(i64::try_from(stamp_ns).unwrap_or(i64::MAX));
        for s in &shown {
            match s {
                Shown::Map(grid) => self.push(Topic::Map, |m, frame| m.map(grid, frame, stamp)),
                Shown::Keepout(mask) => {
                    self.keepout_seen = self.keepout_seen || mask.cells().contains(&CellState::Occupied);
                    if self.keepout_seen {
                        self.push(Topic::Keepout, |m, frame| m.map(mask, frame, stamp));
                    }
                }
                Shown::Candidates(paths) => {
                    let topics = paths.len().max(self.candidates_held);
                    self.candidates_held = paths.len();
                    for k in 0..topics.min(self.channels.candidates) {
                        let points = paths.get(k).copied().unwrap_or(&[]);
                        self.push(Topic::Candidate(k), |m, frame| m.path(points, frame, stamp));
                    }
                }
                Shown::Plan(points) => self.push(Topic::Plan, |m, frame| m.path(points, frame, stamp)),
                Shown::Decision(json) => self.push(Topic::Decision, |m, _| m.string(json)),
                Shown::Pose(pose) => self.push(Topic::Pose, |m, frame| {
                    m.header(frame, stamp);
                    m.pose(&convert::pose(*pose));
                }),
            }
        }
        let line = shown.iter().find_map(|s| match s {
            Shown::Decision(json) => Some(json),
            _ => None,
        });
        let mut m = Cdr::begin(&mut self.buf);
        match line {
            // A decision's message is its line of the run log already.
            Some(json) => m.string(json),
            None => m.json(event).map_err(|e| CdrError::Encode(e.to_string()))?,
        }
        self.ends.push((Topic::Events, self.buf.len()));
        Ok(stamp_ns)
    }

    fn clear(&mut self) {
        self.buf.clear();
        self.ends.clear();
    }

    /// A message on `topic`, its body written by `body` (given the frame).
    fn push(&mut self, topic: Topic, body: impl FnOnce(&mut Cdr<'_>, &str)) {
        body(&mut Cdr::begin(&mut self.buf), &self.frame_id);
        self.ends.push((topic, self.buf.len()));
    }
}

/// A message appended to a buffer in little-endian CDR as RustDDS writes it: the encapsulation
/// header, then each field aligned to its size counted from the end of that header; strings with
/// their length (the terminating NUL included) and the NUL, sequences with their length.
struct Cdr<'b> {
    buf: &'b mut Vec<u8>,
    /// Where the message's body starts in `buf`.
    origin: usize,
}

impl<'b> Cdr<'b> {
    fn begin(buf: &'b mut Vec<u8>) -> Cdr<'b> {
        buf.extend_from_slice(&CDR_LE);
        let origin = buf.len();
        Cdr { buf, origin }
    }

    fn align(&mut self, size: usize) {
        let pad = (size - (self.buf.len() - self.origin) % size) % size;
        self.buf.resize(self.buf.len() + pad, 0);
    }

    fn u32(&mut self, v: u32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    fn i32(&mut self, v: i32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    fn f32(&mut self, v: f32) {
        self.align(4);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    fn f64(&mut self, v: f64) {
        self.align(8);
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    fn string(&mut self, text: &str) {
        self.u32(text.len() as u32 + 1);
        self.buf.extend_from_slice(text.as_bytes());
        self.buf.push(0);
    }

    /// A string of `value` as JSON, written in place.
    fn json<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), serde_json::Error> {
        self.u32(0);
        let at = self.buf.len();
        serde_json::to_writer(&mut *self.buf, value)?;
        self.buf.push(0);
        let len = (self.buf.len() - at) as u32;
        self.buf[at - 4..at].copy_from_slice(&len.to_le_bytes());
        Ok(())
    }

    /// `builtin_interfaces/Time` as rclcpp splits it: whole seconds (saturated) and the nanoseconds
    /// past them.
    fn time(&mut self, t: Time) {
        let ns = t.to_nanos();
        let sec = ns.div_euclid(1_000_000_000);
        self.i32(sec.clamp(i32::MIN.into(), i32::MAX.into()) as i32);
        self.u32(ns.rem_euclid(1_000_000_000) as u32);
    }

    /// `std_msgs/Header`.
    fn header(&mut self, frame_id: &str, stamp: Time) {
        self.time(stamp);
        self.string(frame_id);
    }

    /// `geometry_msgs/Pose`.
    fn pose(&mut self, p: &msg::Pose) {
        for v in [p.position.x, p.position.y, p.position.z] {
            self.f64(v);
        }
        let q = &p.orientation;
        for v in [q.x, q.y, q.z, q.w] {
            self.f64(v);
        }
    }

    /// `nav_msgs/OccupancyGrid` of `grid` ([`convert::map`]).
    fn map(&mut self, grid: &OccupancyGrid, frame_id: &str, stamp: Time) {
        let info = convert::map_info(grid, stamp);
        self.header(frame_id, stamp);
        self.time(info.map_load_time);
        self.f32(info.resolution);
        self.u32(info.width);
        self.u32(info.height);
        self.pose(&info.origin);
        let cells = grid.cells();
        self.u32(cells.len() as u32);
        let at = self.buf.len();
        self.buf.resize(at + cells.len(), 0);
        for (b, &c) in self.buf[at..].iter_mut().zip(cells) {
            *b = convert::occupancy_value(c);
        }
    }

    /// `nav_msgs/Path` of `points_m` ([`convert::path`]).
    fn path(&mut self, points_m: &[Point2], frame_id: &str, stamp: Time) {
        self.header(frame_id, stamp);
        self.u32(points_m.len() as u32);
        for pose in convert::path_poses(points_m) {
            self.header(frame_id, stamp);
            self.pose(&pose);
        }
    }
}

fn channel(topic: Topic, name: &str, &(schema_name, schema): &(&'static str, &'static str)) -> Channel {
    Channel {
        topic,
        name: name.to_string(),
        schema_name,
        schema,
    }
}

/// A message that could not be put into, or read from, CDR.
#[derive(Debug, thiserror::Error)]
pub enum CdrError {
    /// Serialising failed.
    #[error("encoding CDR: {0}")]
    Encode(String),
    /// The bytes are not a message of the type.
    #[error("not a CDR {what}: {message}")]
    Decode {
        /// The type expected.
        what: &'static str,
        /// Why not.
        message: String,
    },
}

impl From<CdrError> for std::io::Error {
    fn from(e: CdrError) -> Self {
        std::io::Error::other(e.to_string())
    }
}

/// A message of type `M` (`what` names it in errors) from CDR bytes with their encapsulation header
/// (little- or big-endian plain CDR).
pub fn from_cdr<'de, M: Deserialize<'de>>(data: &'de [u8], what: &'static str) -> Result<M, CdrError> {
    let fail = |message: String| CdrError::Decode { what, message };
    let (header, body) = data
        .split_at_checked(4)
        .ok_or_else(|| fail(format!("{} bytes, no header", data.len())))?;
    let decoded = match header {
        [0, 1, _, _] => cdr_encoding::from_bytes::<M, LittleEndian>(body),
        [0, 0, _, _] => cdr_encoding::from_bytes::<M, byteorder::BigEndian>(body),
        _ => return Err(fail(format!("encapsulation {header:?} is not plain CDR"))),
    };
    decoded.map(|(m, _)| m).map_err(|e| fail(e.to_string()))
}

/// The text of a `std_msgs/String` in CDR.
pub fn string_from_cdr(data: &[u8]) -> Result<String, CdrError> {
    from_cdr::<msg::StringMsg>(data, "std_msgs/String").map(|m| m.data)
}

/// The line between the definitions of a type and of each type it uses.
const SEPARATOR: &str = "================================================================================";

const HEADER: (&str, &str) = (
    "std_msgs/Header",
    "builtin_interfaces/Time stamp\nstring frame_id",
);
const TIME: (&str, &str) = ("builtin_interfaces/Time", "int32 sec\nuint32 nanosec");
const POSE: (&str, &str) = (
    "geometry_msgs/Pose",
    "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation",
);
const POINT: (&str, &str) = ("geometry_msgs/Point", "float64 x\nfloat64 y\nfloat64 z");
const QUATERNION: (&str, &str) = (
    "geometry_msgs/Quaternion",
    "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1",
);
const MAP_META_DATA: (&str, &str) = (
    "nav_msgs/MapMetaData",
    "builtin_interfaces/Time map_load_time\nfloat32 resolution\nuint32 width\nuint32 height\ngeometry_msgs/Pose origin",
);
const POSE_STAMPED: (&str, &str) = (
    "geometry_msgs/PoseStamped",
    "std_msgs/Header header\ngeometry_msgs/Pose pose",
);
const STRING: &str = "string data";

/// A definition and those of the types it uses, as rosbag2 writes them.
fn definition(own: &str, uses: &[(&str, &str)]) -> String {
    let mut text = own.to_string();
    for (name, body) in uses {
        text.push_str(&format!("\n{SEPARATOR}\nMSG: {name}\n{body}"));
    }
    text.push('\n');
    text
}

/// The definitions of the map's, a path's and a pose's types, made once.
fn schemas() -> &'static [String; 3] {
    static TEXTS: OnceLock<[String; 3]> = OnceLock::new();
    TEXTS.get_or_init(|| {
        [
            definition(
                "std_msgs/Header header\nnav_msgs/MapMetaData info\nint8[] data",
                &[HEADER, TIME, MAP_META_DATA, POSE, POINT, QUATERNION],
            ),
            definition(
                "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses",
                &[HEADER, TIME, POSE_STAMPED, POSE, POINT, QUATERNION],
            ),
            definition(POSE_STAMPED.1, &[HEADER, TIME, POSE, POINT, QUATERNION]),
        ]
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::scene::Pose2;

    #[test]
    fn slots_follow_the_channel_list() {
        let channels = Channels::new(&RosConfig::default());
        for (k, c) in channels.all.iter().enumerate() {
            assert_eq!(channels.slot(c.topic), Some(k), "{}", c.name);
        }
        assert_eq!(channels.slot(Topic::Candidate(16)), None);
        assert_eq!(channels.all[2].name, "/candidates/c0");
    }

    /// `message` in CDR through serde, as RustDDS sends it: what [`Cdr`] must write.
    fn serde_cdr<M: Serialize>(message: &M) -> Vec<u8> {
        let mut data = CDR_LE.to_vec();
        cdr_encoding::to_writer::<M, LittleEndian, _>(&mut data, message).unwrap();
        data
    }

    /// The bytes `body` writes as one message.
    fn written(body: impl FnOnce(&mut Cdr<'_>)) -> Vec<u8> {
        let mut buf = vec![9; 3];
        body(&mut Cdr::begin(&mut buf));
        buf.split_off(3)
    }

    #[test]
    fn messages_are_the_bytes_serde_and_cdr_encoding_make() {
        let mut grid = OccupancyGrid::new(3, 2, 0.01, Point2::new(0.5, -0.25), CellState::Free);
        grid.set(1, CellState::Occupied);
        grid.set(5, CellState::Unknown);
        let paths: [&[Point2]; 3] = [
            &[],
            &[Point2::new(0.1, 0.2)],
            &[
                Point2::new(0.1, 0.2),
                Point2::new(0.5, 0.2),
                Point2::new(0.5, -0.7),
            ],
        ];
        let pose = Pose2 {
            position: Point2::new(-1.5, 2.25),
            heading_rad: 2.0,
        };
        // Frames of every length modulo 8 shift what follows them against the 8-byte alignment.
        for frame in ["", "m", "map", "odom", "base_lin", "a_longer_frame"] {
            for stamp in [Time::ZERO, Time::new(3, 5), Time::from_nanos(i64::MAX)] {
                assert_eq!(
                    written(|m| m.map(&grid, frame, stamp)),
                    serde_cdr(&convert::map(&grid, frame, stamp)),
                    "{frame}"
                );
                for points in paths {
                    assert_eq!(
                        written(|m| m.path(points, frame, stamp)),
                        serde_cdr(&convert::path(points, frame, stamp)),
                        "{frame} {points:?}"
                    );
                }
                let stamped = msg::PoseStamped {
                    header: convert::header(frame, stamp),
                    pose: convert::pose(pose),
                };
                let pose_bytes = written(|m| {
                    m.header(frame, stamp);
                    m.pose(&convert::pose(pose));
                });
                assert_eq!(pose_bytes, serde_cdr(&stamped), "{frame}");
            }
            let text = msg::StringMsg { data: frame.into() };
            assert_eq!(written(|m| m.string(frame)), serde_cdr(&text));
            let json = msg::StringMsg {
                data: serde_json::to_string(&[frame]).unwrap(),
            };
            assert_eq!(written(|m| m.json(&[frame]).unwrap()), serde_cdr(&json));
        }
    }

    #[test]
    fn an_event_is_encoded_as_what_it_shows_and_its_log_line() {
        let scene: Scene = crate::two_stage_scene();
        let mut encoder = Encoder::new(&scene, &RosConfig::default());
        let points = [Point2::new(0.1, 0.2), Point2::new(0.5, 0.2)];
        let event = Event::Execute {
            stage: 1,
            goal: "R",
            buffer_cells: Some(0),
            t_s: 2.5,
            path_m: &points,
        };
        assert_eq!(encoder.event(&event).ok(), Some(2_500_000_000));
        let messages: Vec<(Topic, &[u8])> = encoder.messages().collect();
        assert_eq!(
            messages.iter().map(|m| m.0).collect::<Vec<_>>(),
            [Topic::Plan, Topic::Events]
        );
        let path: msg::Path = from_cdr(messages[0].1, "nav_msgs/Path").unwrap();
        assert_eq!(convert::path_points_m(&path), points.to_vec());
        assert_eq!(
            string_from_cdr(messages[1].1).ok(),
            serde_json::to_string(&event).ok()
        );
        assert!(string_from_cdr(&[0, 1]).is_err());
        assert!(string_from_cdr(&[0, 1, 0, 0, 200, 0, 0, 0, 1]).is_err());
        assert!(string_from_cdr(&[7, 7, 0, 0]).is_err());
    }
}
