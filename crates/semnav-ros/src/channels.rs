//! The graph's topics as channels of bytes, for a recording and the live view: each topic's ROS type
//! with its `ros2msg` schema (the definitions as rosbag2 stores them), and each [`Shown`] thing as the
//! CDR bytes the ROS nodes send (little-endian, with the 4-byte encapsulation header). Besides the ROS
//! graph's topics there are two of semnav's own: every event of the run log, and the scenario.

use std::sync::OnceLock;

use byteorder::LittleEndian;
use ros2_client::builtin_interfaces::Time;
use serde::{Deserialize, Serialize};

use semnav_core::grid::CellState;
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

/// One message for a channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Encoded {
    /// Its topic.
    pub topic: Topic,
    /// Its CDR bytes, encapsulation header first.
    pub data: Vec<u8>,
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
        let mut all = vec![
            channel(Topic::Map, &t.map, &grid),
            channel(Topic::Keepout, &t.keepout, &grid),
        ];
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

    /// The messages of `shown` at `stamp`, in `frame_id`: the candidates one per candidate topic, on
    /// the first `candidate_topics` (at most all of them), those beyond the set an empty path.
    pub fn encode(
        &self,
        shown: &Shown<'_>,
        frame_id: &str,
        stamp: Time,
        candidate_topics: usize,
    ) -> Result<Vec<Encoded>, CdrError> {
        let one = |topic, data| Ok(vec![Encoded { topic, data }]);
        match shown {
            Shown::Map(grid) => one(Topic::Map, cdr(&convert::map(grid, frame_id, stamp))?),
            Shown::Keepout(grid) => one(Topic::Keepout, cdr(&convert::map(grid, frame_id, stamp))?),
            Shown::Candidates(paths) => (0..candidate_topics.min(self.candidates))
                .map(|k| {
                    let points = paths.get(k).copied().unwrap_or(&[]);
                    Ok(Encoded {
                        topic: Topic::Candidate(k),
                        data: cdr(&convert::path(points, frame_id, stamp))?,
                    })
                })
                .collect(),
            Shown::Plan(points) => one(Topic::Plan, cdr(&convert::path(points, frame_id, stamp))?),
            Shown::Decision(json) => one(Topic::Decision, string(json)?),
            Shown::Pose(pose) => one(
                Topic::Pose,
                cdr(&msg::PoseStamped {
                    header: convert::header(frame_id, stamp),
                    pose: convert::pose(*pose),
                })?,
            ),
        }
    }
}

/// A run's events as channel messages: what [`GraphView`] shows of each, in CDR, and the event itself
/// on [`EVENTS_TOPIC`], stamped in robot time that never goes back (whole nanoseconds); the keepout
/// layer only from the first one with a keepout in it on; the candidates on as many topics as the set
/// has, and an empty path on each topic beyond that held one.
#[derive(Debug)]
pub struct Encoder<'s> {
    channels: Channels,
    view: GraphView<'s>,
    frame_id: String,
    last_ns: u64,
    keepout_seen: bool,
    /// Candidate topics that hold a path.
    candidates_held: usize,
}

impl<'s> Encoder<'s> {
    /// The encoder of a run on `scene` with `config`'s topics and frame.
    pub fn new(scene: &'s Scene, config: &RosConfig) -> Encoder<'s> {
        Encoder {
            channels: Channels::new(config),
            view: GraphView::new(scene),
            frame_id: config.frame_id.clone(),
            last_ns: 0,
            keepout_seen: false,
            candidates_held: 0,
        }
    }

    /// The channels it encodes for.
    pub fn channels(&self) -> &Channels {
        &self.channels
    }

    /// The messages of `event` and their stamp, nanoseconds of robot time.
    pub fn event(&mut self, event: &Event<'_>) -> Result<(u64, Vec<Encoded>), CdrError> {
        let shown = self
            .view
            .shown(event)
            .map_err(|e| CdrError::Encode(e.to_string()))?;
        let stamp_ns = ((self.view.now_s().max(0.0) * 1e9).round() as u64).max(self.last_ns);
        self.last_ns = stamp_ns;
        let stamp = Time::from_nanos(i64::try_from(stamp_ns).unwrap_or(i64::MAX));
        let mut out = Vec::new();
        for s in &shown {
            let mut topics = 0;
            match s {
                Shown::Keepout(mask) => {
                    self.keepout_seen = self.keepout_seen || mask.cells().contains(&CellState::Occupied);
                    if !self.keepout_seen {
                        continue;
                    }
                }
                Shown::Candidates(paths) => {
                    topics = paths.len().max(self.candidates_held);
                    self.candidates_held = paths.len();
                }
                _ => {}
            }
            out.extend(self.channels.encode(s, &self.frame_id, stamp, topics)?);
        }
        let json = serde_json::to_string(event).map_err(|e| CdrError::Encode(e.to_string()))?;
        out.push(Encoded {
            topic: Topic::Events,
            data: string(&json)?,
        });
        Ok((stamp_ns, out))
    }
}

/// The scenario's message on [`SCENARIO_TOPIC`]: the scenario file's text, as JSON (YAML too; written
/// many times faster than YAML, which counts for a short trial).
pub fn scenario_message(scenario: &Scenario) -> Result<Encoded, CdrError> {
    let text = serde_json::to_string(&file_form(scenario))
        .map_err(|e| CdrError::Encode(format!("the scenario as JSON: {e}")))?;
    Ok(Encoded {
        topic: Topic::Scenario,
        data: string(&text)?,
    })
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

/// `message` in little-endian CDR, encapsulation header first: the bytes a ROS node sends.
pub fn cdr<M: Serialize>(message: &M) -> Result<Vec<u8>, CdrError> {
    let mut data = CDR_LE.to_vec();
    cdr_encoding::to_writer::<M, LittleEndian, _>(&mut data, message)
        .map_err(|e| CdrError::Encode(e.to_string()))?;
    Ok(data)
}

/// A `std_msgs/String` of `text` in CDR.
pub fn string(text: &str) -> Result<Vec<u8>, CdrError> {
    cdr(&msg::StringMsg {
        data: text.to_string(),
    })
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
    use semnav_core::geometry::Point2;

    #[test]
    fn slots_follow_the_channel_list() {
        let channels = Channels::new(&RosConfig::default());
        for (k, c) in channels.all.iter().enumerate() {
            assert_eq!(channels.slot(c.topic), Some(k), "{}", c.name);
        }
        assert_eq!(channels.slot(Topic::Candidate(16)), None);
        assert_eq!(channels.all[2].name, "/candidates/c0");
    }

    #[test]
    fn messages_survive_the_cdr_round_trip() {
        let channels = Channels::new(&RosConfig::default());
        let points = [Point2::new(0.1, 0.2), Point2::new(0.5, 0.2)];
        let encoded = channels
            .encode(&Shown::Plan(&points), "map", Time::new(3, 5), 0)
            .unwrap_or_default();
        assert_eq!(encoded.len(), 1);
        assert_eq!(&encoded[0].data[..4], &CDR_LE);
        let path: Result<msg::Path, _> = from_cdr(&encoded[0].data, "nav_msgs/Path");
        assert_eq!(
            path.ok().map(|p| convert::path_points_m(&p)),
            Some(points.to_vec())
        );
        assert_eq!(
            string_from_cdr(&string("{\"a\": 1}").unwrap_or_default())
                .ok()
                .as_deref(),
            Some("{\"a\": 1}")
        );
        assert!(string_from_cdr(&[0, 1]).is_err());
        assert!(string_from_cdr(&[0, 1, 0, 0, 200, 0, 0, 0, 1]).is_err());
        assert!(string_from_cdr(&[7, 7, 0, 0]).is_err());
    }
}
