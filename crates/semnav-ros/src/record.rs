//! A run recorded as a ROS2 bag in MCAP, and read back. The recorder is an event sink: what
//! [`GraphView`] shows of the events goes on the graph's topic names as the ROS nodes send it (CDR,
//! `ros2msg` schemas), every event also as JSON on [`EVENTS_TOPIC`] and the scenario on
//! [`SCENARIO_TOPIC`], each stamped in robot time; the keepout layer only where there is one. Reading
//! gives back the scenario and the events ([`read_recording`]), with a typed error for a file that is
//! not such a recording, truncated or malformed.

use std::collections::BTreeMap;
use std::io::{Seek, Write};
use std::path::Path;

use ros2_client::builtin_interfaces::Time;
use semnav_core::scenario::to_yaml;
use semnav_core::scene::Scenario;
use semnav_mission::{Event, EventSink};

use crate::channels::{
    string, string_from_cdr, Channels, Topic, EVENTS_TOPIC, MESSAGE_ENCODING, SCENARIO_TOPIC, SCHEMA_ENCODING,
};
use crate::config::RosConfig;
use crate::view::{GraphView, Shown};

/// A recording that could not be written.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// The file could not be created or written.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The MCAP writer refused.
    #[error("writing MCAP: {0}")]
    Mcap(#[from] mcap::McapError),
    /// The scenario could not be written as YAML.
    #[error("the scenario as YAML: {0}")]
    Scenario(String),
    /// A message could not be encoded.
    #[error(transparent)]
    Cdr(#[from] crate::channels::CdrError),
}

/// Writes a run's events to an MCAP file as they come.
pub struct McapRecorder<'s, W: Write + Seek> {
    writer: mcap::Writer<W>,
    channels: Channels,
    /// MCAP channel ids, by [`Channels::slot`].
    ids: Vec<u16>,
    view: GraphView<'s>,
    frame_id: String,
    sequence: u32,
    last_ns: u64,
    /// Whether a keepout layer with a keepout in it was recorded (from then on every layer is).
    keepout_seen: bool,
}

impl<'s> McapRecorder<'s, std::io::BufWriter<std::fs::File>> {
    /// Record the run of `scenario` to the file at `path` (replaced), with `config`'s topic names.
    pub fn create(path: &Path, scenario: &'s Scenario, config: &RosConfig) -> Result<Self, RecordError> {
        let file = std::fs::File::create(path).map_err(|source| RecordError::Io {
            file: path.display().to_string(),
            source,
        })?;
        McapRecorder::new(std::io::BufWriter::new(file), scenario, config)
    }
}

impl<'s, W: Write + Seek> McapRecorder<'s, W> {
    /// Record the run of `scenario` to `out`, with `config`'s topic names; the scenario is the first
    /// message.
    pub fn new(out: W, scenario: &'s Scenario, config: &RosConfig) -> Result<Self, RecordError> {
        let mut writer = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!("semnav ", env!("CARGO_PKG_VERSION")))
            .compression(None)
            .create(out)?;
        let channels = Channels::new(config);
        let mut ids = Vec::with_capacity(channels.all.len());
        for c in &channels.all {
            let schema = writer.add_schema(c.schema_name, SCHEMA_ENCODING, c.schema.as_bytes())?;
            ids.push(writer.add_channel(schema, &c.name, MESSAGE_ENCODING, &BTreeMap::new())?);
        }
        let mut recorder = McapRecorder {
            writer,
            channels,
            ids,
            view: GraphView::new(&scenario.scene),
            frame_id: config.frame_id.clone(),
            sequence: 0,
            last_ns: 0,
            keepout_seen: false,
        };
        let yaml = to_yaml(scenario).map_err(|e| RecordError::Scenario(e.to_string()))?;
        recorder.write(Topic::Scenario, 0, &string(&yaml)?)?;
        Ok(recorder)
    }

    /// Write the summary and the footer: the file is complete. Returns the output.
    pub fn finish(mut self) -> Result<W, RecordError> {
        self.writer.finish()?;
        Ok(self.writer.into_inner())
    }

    fn write(&mut self, topic: Topic, stamp_ns: u64, data: &[u8]) -> Result<(), mcap::McapError> {
        let Some(slot) = self.channels.slot(topic) else {
            return Ok(());
        };
        self.sequence += 1;
        let header = mcap::records::MessageHeader {
            channel_id: self.ids[slot],
            sequence: self.sequence,
            log_time: stamp_ns,
            publish_time: stamp_ns,
        };
        self.writer.write_to_known_channel(&header, data)
    }

    fn record(&mut self, event: &Event<'_>) -> Result<(), RecordError> {
        let shown = self
            .view
            .shown(event)
            .map_err(std::io::Error::from)
            .map_err(|source| RecordError::Io {
                file: "(event)".into(),
                source,
            })?;
        // Robot time, never going back (a stamp rounds to whole nanoseconds).
        let stamp_ns = ((self.view.now_s().max(0.0) * 1e9).round() as u64).max(self.last_ns);
        self.last_ns = stamp_ns;
        let stamp = Time::from_nanos(i64::try_from(stamp_ns).unwrap_or(i64::MAX));
        for s in &shown {
            if let Shown::Keepout(mask) = s {
                let any = mask
                    .cells()
                    .iter()
                    .any(|c| *c == semnav_core::grid::CellState::Occupied);
                self.keepout_seen |= any;
                if !self.keepout_seen {
                    continue;
                }
            }
            for m in self.channels.encode(s, &self.frame_id, stamp)? {
                self.write(m.topic, stamp_ns, &m.data)?;
            }
        }
        let json = serde_json::to_string(event).map_err(|e| RecordError::Io {
            file: "(event)".into(),
            source: e.into(),
        })?;
        self.write(Topic::Events, stamp_ns, &string(&json)?)?;
        Ok(())
    }
}

impl<W: Write + Seek> EventSink for McapRecorder<'_, W> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        self.record(event).map_err(std::io::Error::other)
    }
}

/// What a recording holds for `semnav replay`.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    /// The scenario, YAML.
    pub scenario_yaml: String,
    /// Every event of the run log, in order.
    pub events: Vec<serde_json::Value>,
    /// Each channel's topic, ROS type and number of messages, in topic order.
    pub topics: Vec<(String, String, usize)>,
}

/// A file that is not a complete semnav recording.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// Not MCAP, or truncated or damaged.
    #[error("not a complete MCAP file (truncated or malformed): {0}")]
    Mcap(#[from] mcap::McapError),
    /// A message on semnav's own topics cannot be read.
    #[error("message {index} on {topic}: {message}")]
    Message {
        /// Its position among the messages, from 0.
        index: usize,
        /// Its topic.
        topic: String,
        /// What is wrong.
        message: String,
    },
    /// A topic the run must have has no message.
    #[error("no message on {0}: not a semnav recording")]
    Missing(&'static str),
}

/// The scenario and the events of a recording (the whole file's bytes).
pub fn read_recording(bytes: &[u8]) -> Result<Recording, ReadError> {
    // A file without its summary and footer was cut short: refuse it whole rather than read part.
    mcap::Summary::read(bytes)?.ok_or(ReadError::Missing("the summary section"))?;
    let mut scenario_yaml = None;
    let mut events = Vec::new();
    let mut topics: BTreeMap<String, (String, usize)> = BTreeMap::new();
    for (index, message) in mcap::MessageStream::new(bytes)?.enumerate() {
        let message = message?;
        let topic = &message.channel.topic;
        let schema = message
            .channel
            .schema
            .as_ref()
            .map_or(String::new(), |s| s.name.clone());
        topics.entry(topic.clone()).or_insert((schema, 0)).1 += 1;
        let bad = |message: String| ReadError::Message {
            index,
            topic: topic.clone(),
            message,
        };
        if topic == SCENARIO_TOPIC || topic == EVENTS_TOPIC {
            let text = string_from_cdr(&message.data).map_err(|e| bad(e.to_string()))?;
            if topic == SCENARIO_TOPIC {
                scenario_yaml = Some(text);
            } else {
                events.push(serde_json::from_str(&text).map_err(|e| bad(format!("not JSON: {e}")))?);
            }
        }
    }
    if events.is_empty() {
        return Err(ReadError::Missing(EVENTS_TOPIC));
    }
    Ok(Recording {
        scenario_yaml: scenario_yaml.ok_or(ReadError::Missing(SCENARIO_TOPIC))?,
        events,
        topics: topics.into_iter().map(|(t, (s, n))| (t, s, n)).collect(),
    })
}
