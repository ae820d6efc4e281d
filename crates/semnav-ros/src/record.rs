//! A run recorded as a ROS2 bag in MCAP, and read back. The recorder is an event sink that writes what
//! the channels' [`Encoder`] makes of each event: the graph's topics as the ROS nodes send them (CDR,
//! `ros2msg` schemas), every event also as JSON on [`EVENTS_TOPIC`] and the scenario on
//! [`SCENARIO_TOPIC`], each stamped in robot time; the keepout layer only where there is one. The
//! records are the ones the `mcap` crate's writer makes, written straight from the encoded bytes.
//! Reading gives back the scenario and the events ([`read_recording`]), with a typed error for a file
//! that is not such a recording, truncated or malformed (checked record by record, and by the chunks'
//! checksums where a file has them: semnav writes none).

use std::io::{Seek, Write};
use std::path::Path;

use semnav_core::scene::Scenario;
use semnav_mission::{Event, EventSink};

use crate::channels::{
    string_from_cdr, Channels, Encoder, Topic, EVENTS_TOPIC, MESSAGE_ENCODING, SCENARIO_TOPIC,
    SCHEMA_ENCODING,
};
use crate::config::RosConfig;
use crate::mcap_write::{op, McapWriter, MAGIC};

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
    /// The output refused a record.
    #[error("writing MCAP: {0}")]
    Write(#[from] std::io::Error),
    /// A message could not be encoded.
    #[error(transparent)]
    Cdr(#[from] crate::channels::CdrError),
}

/// Writes a run's events to an MCAP file as they come.
pub struct McapRecorder<'s, W: Write + Seek> {
    encoder: Encoder<'s>,
    bag: Bag<W>,
}

/// The MCAP file and its channels.
struct Bag<W: Write + Seek> {
    writer: McapWriter<W>,
    /// MCAP channel ids, by [`Channels::slot`], each added with its first message.
    ids: Vec<Option<u16>>,
    sequence: u32,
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
    /// message. The chunks are uncompressed and without checksums: computed a few bytes at a time as
    /// each record was written, checksums were a fifth of the recording's cost.
    pub fn new(out: W, scenario: &'s Scenario, config: &RosConfig) -> Result<Self, RecordError> {
        McapRecorder::start(out, scenario, Encoder::new(&scenario.scene, config))
    }

    /// Record the run of `scenario` to `out` on `channels` (made once for many recordings) in
    /// `frame_id`.
    pub fn sharing(
        out: W,
        scenario: &'s Scenario,
        channels: &'s Channels,
        frame_id: &'s str,
    ) -> Result<Self, RecordError> {
        McapRecorder::start(
            out,
            scenario,
            Encoder::sharing(&scenario.scene, channels, frame_id),
        )
    }

    fn start(out: W, scenario: &'s Scenario, mut encoder: Encoder<'s>) -> Result<Self, RecordError> {
        let writer = McapWriter::new(out, "ros2", concat!("semnav ", env!("CARGO_PKG_VERSION")))?;
        let mut bag = Bag {
            writer,
            ids: vec![None; encoder.channels().all.len()],
            sequence: 0,
        };
        encoder.scenario(scenario)?;
        bag.write_all(&encoder, 0)?;
        Ok(McapRecorder { encoder, bag })
    }

    /// Write the summary and the footer: the file is complete. Returns the output.
    pub fn finish(self) -> Result<W, RecordError> {
        Ok(self.bag.writer.finish()?)
    }

    fn record(&mut self, event: &Event<'_>) -> Result<(), RecordError> {
        let stamp_ns = self.encoder.event(event)?;
        Ok(self.bag.write_all(&self.encoder, stamp_ns)?)
    }
}

impl<W: Write + Seek> Bag<W> {
    /// The encoder's latest messages, at `stamp_ns`.
    fn write_all(&mut self, encoder: &Encoder<'_>, stamp_ns: u64) -> std::io::Result<()> {
        for (topic, data) in encoder.messages() {
            self.write(encoder.channels(), topic, data, stamp_ns)?;
        }
        Ok(())
    }

    fn write(
        &mut self,
        channels: &Channels,
        topic: Topic,
        data: &[u8],
        stamp_ns: u64,
    ) -> std::io::Result<()> {
        let Some(slot) = channels.slot(topic) else {
            return Ok(());
        };
        let channel_id = match self.ids[slot] {
            Some(id) => id,
            None => {
                let c = &channels.all[slot];
                let schema = self.writer.schema(c.schema_name, SCHEMA_ENCODING, c.schema)?;
                let id = self.writer.channel(&c.name, schema, MESSAGE_ENCODING)?;
                self.ids[slot] = Some(id);
                id
            }
        };
        self.sequence += 1;
        self.writer.message(channel_id, self.sequence, stamp_ns, data)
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
    /// Each topic with messages, its ROS type and its number of messages, in the order of their first.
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
    /// The records do not tile the file (the MCAP reader trusts a record's length inside a chunk, so
    /// the lengths are checked first).
    #[error("not a complete MCAP file (truncated or malformed): {0}")]
    Framing(String),
    /// A topic the run must have has no message.
    #[error("no message on {0}: not a semnav recording")]
    Missing(&'static str),
}

/// The scenario and the events of a recording (the whole file's bytes).
pub fn read_recording(bytes: &[u8]) -> Result<Recording, ReadError> {
    check_framing(bytes)?;
    // A file without its summary and footer was cut short: refuse it whole rather than read part.
    mcap::Summary::read(bytes)?.ok_or(ReadError::Missing("the summary section"))?;
    let mut scenario_yaml = None;
    let mut events = Vec::new();
    let mut topics: Vec<(String, String, usize)> = Vec::new();
    for (index, message) in mcap::MessageStream::new(bytes)?.enumerate() {
        let message = message?;
        let topic = &message.channel.topic;
        let schema = message
            .channel
            .schema
            .as_ref()
            .map_or(String::new(), |s| s.name.clone());
        match topics.iter_mut().find(|(t, _, _)| t == topic) {
            Some(seen) => seen.2 += 1,
            None => topics.push((topic.clone(), schema, 1)),
        }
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
        topics,
    })
}

/// Every record's length within the file and, inside each chunk, within the chunk, ending with the
/// footer and the magic; chunks uncompressed (semnav writes no other).
fn check_framing(bytes: &[u8]) -> Result<(), ReadError> {
    let bad = |message: String| Err(ReadError::Framing(message));
    if bytes.len() < 2 * MAGIC.len() || !bytes.starts_with(MAGIC) || !bytes.ends_with(MAGIC) {
        return bad(format!(
            "{} bytes without the MCAP magic at both ends",
            bytes.len()
        ));
    }
    let body = &bytes[MAGIC.len()..bytes.len() - MAGIC.len()];
    let mut at = 0;
    loop {
        let (opcode, record) = match next_record(body, at) {
            Ok(r) => r,
            Err(e) => return bad(format!("the record at byte {}: {e}", at + MAGIC.len())),
        };
        if opcode == op::CHUNK {
            if let Err(e) = check_chunk(record) {
                return bad(format!("the chunk at byte {}: {e}", at + MAGIC.len()));
            }
        }
        at += 9 + record.len();
        if opcode == op::FOOTER {
            return if at == body.len() {
                Ok(())
            } else {
                bad(format!("{} bytes after the footer", body.len() - at))
            };
        }
    }
}

/// The opcode and body of the record at `at` of `data`.
fn next_record(data: &[u8], at: usize) -> Result<(u8, &[u8]), String> {
    let head = data
        .get(at..at + 9)
        .ok_or("the file ends inside a record's header")?;
    let len = u64::from_le_bytes([
        head[1], head[2], head[3], head[4], head[5], head[6], head[7], head[8],
    ]);
    let end = usize::try_from(len)
        .ok()
        .and_then(|len| (at + 9).checked_add(len))
        .filter(|&end| end <= data.len())
        .ok_or_else(|| format!("a length of {len} bytes runs past the end"))?;
    Ok((head[0], &data[at + 9..end]))
}

/// A chunk's records fill its records section exactly, and match its checksum where it has one.
fn check_chunk(chunk: &[u8]) -> Result<(), String> {
    let u64_at = |k: usize| {
        chunk
            .get(k..k + 8)
            .map(|b| u64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]))
    };
    let compression_len = chunk
        .get(28..32)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
        .ok_or("its header is cut short")?;
    if compression_len != 0 {
        return Err("it is compressed (semnav writes and reads uncompressed recordings)".into());
    }
    let records_len = u64_at(32).ok_or("its header is cut short")?;
    let records = &chunk[40..];
    if records_len != records.len() as u64 {
        return Err(format!(
            "{records_len} bytes of records in {} bytes",
            records.len()
        ));
    }
    let crc = chunk
        .get(24..28)
        .map_or(0, |b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]));
    if crc != 0 && crc != crc32fast::hash(records) {
        return Err("its records do not match their checksum (damaged)".into());
    }
    let mut at = 0;
    while at < records.len() {
        let (_, record) = next_record(records, at)?;
        at += 9 + record.len();
    }
    Ok(())
}
