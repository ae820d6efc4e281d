//! MCAP records written straight from already encoded messages, the records the `mcap` crate's writer
//! makes with a recording's options (chunks of up to 1 MiB of records, uncompressed and without
//! checksums, no data-section checksum; message indexes; a summary of schemas, channels, statistics and
//! chunk indexes with its offsets and checksum), byte for byte, without that writer's per-record
//! buffers, maps and hashing: a recording is a few hundred small messages, written once.

use std::io::{Seek, SeekFrom, Write};

/// The MCAP magic, at both ends of a file.
pub(crate) const MAGIC: &[u8] = b"\x89MCAP0\r\n";

/// Record opcodes.
pub(crate) mod op {
    pub const HEADER: u8 = 0x01;
    pub const FOOTER: u8 = 0x02;
    pub const SCHEMA: u8 = 0x03;
    pub const CHANNEL: u8 = 0x04;
    pub const MESSAGE: u8 = 0x05;
    pub const CHUNK: u8 = 0x06;
    pub const MESSAGE_INDEX: u8 = 0x07;
    pub const CHUNK_INDEX: u8 = 0x08;
    pub const STATISTICS: u8 = 0x0B;
    pub const SUMMARY_OFFSET: u8 = 0x0E;
    pub const DATA_END: u8 = 0x0F;
}

/// A chunk is closed before a message once its records pass this many bytes (the `mcap` crate's
/// default chunk size).
const CHUNK_SIZE: u64 = 1024 * 1024;
/// A chunk record's opcode, length and header: times, sizes, checksum and the empty compression.
const CHUNK_HEAD: usize = 9 + 8 + 8 + 8 + 4 + 4 + 8;
/// A message record's opcode, length and header: channel, sequence, log and publish time.
const MESSAGE_HEAD: usize = 9 + 2 + 4 + 8 + 8;

/// The chunk being written.
struct Chunk {
    /// Where its record starts in the file.
    start: u64,
    /// Bytes of records in it so far.
    records: u64,
    /// Its messages' earliest and latest log times.
    bounds: Option<(u64, u64)>,
    /// Each message's channel, log time and offset among the chunk's records.
    index: Vec<(u16, u64, u64)>,
}

/// Writes an MCAP file's records to `W` as they come; chunk headers are filled in by seeking back.
pub(crate) struct McapWriter<W: Write + Seek> {
    out: W,
    /// Where the next byte goes in `out`.
    pos: u64,
    /// The record being put together.
    record: Vec<u8>,
    /// The schemas added (name, encoding, data), by id from 1, and their records.
    schemas: Vec<(&'static str, &'static str, &'static str)>,
    schema_records: Vec<u8>,
    /// The channels added (their topic's place in `channel_records`, schema id), by id from 1, and
    /// their records.
    channels: Vec<(std::ops::Range<usize>, u16)>,
    channel_records: Vec<u8>,
    /// Messages by channel id from 1.
    counts: Vec<u64>,
    /// All messages' earliest and latest log times.
    bounds: Option<(u64, u64)>,
    chunk: Option<Chunk>,
    chunk_count: u32,
    chunk_index_records: Vec<u8>,
}

impl<W: Write + Seek> McapWriter<W> {
    /// Start the file: magic and header record.
    pub(crate) fn new(mut out: W, profile: &str, library: &str) -> std::io::Result<McapWriter<W>> {
        let pos = out.stream_position()?;
        let mut w = McapWriter {
            out,
            pos,
            record: Vec::with_capacity(256),
            schemas: Vec::new(),
            schema_records: Vec::new(),
            channels: Vec::new(),
            channel_records: Vec::new(),
            counts: Vec::new(),
            bounds: None,
            chunk: None,
            chunk_count: 0,
            chunk_index_records: Vec::new(),
        };
        w.record.extend_from_slice(MAGIC);
        record(&mut w.record, op::HEADER, |b| {
            string(b, profile);
            string(b, library);
        });
        w.flush_record()?;
        Ok(w)
    }

    /// The id of the schema `name` in `encoding` with definition `data`, its record written in the
    /// chunk the first time.
    pub(crate) fn schema(
        &mut self,
        name: &'static str,
        encoding: &'static str,
        data: &'static str,
    ) -> std::io::Result<u16> {
        if let Some(k) = self.schemas.iter().position(|&s| s == (name, encoding, data)) {
            return Ok(k as u16 + 1);
        }
        self.schemas.push((name, encoding, data));
        let id = self.schemas.len() as u16;
        let start = self.record.len();
        record(&mut self.record, op::SCHEMA, |b| {
            b.extend_from_slice(&id.to_le_bytes());
            string(b, name);
            string(b, encoding);
            string(b, data);
        });
        self.schema_records.extend_from_slice(&self.record[start..]);
        self.in_chunk()?;
        Ok(id)
    }

    /// The id of the channel `topic` with `schema` and `encoding` (no metadata), its record written
    /// in the chunk the first time.
    pub(crate) fn channel(&mut self, topic: &str, schema: u16, encoding: &str) -> std::io::Result<u16> {
        let known = |(t, s): &(std::ops::Range<usize>, u16)| {
            *s == schema && self.channel_records[t.clone()] == *topic.as_bytes()
        };
        if let Some(k) = self.channels.iter().position(known) {
            return Ok(k as u16 + 1);
        }
        let id = self.channels.len() as u16 + 1;
        // The topic follows the opcode, the length, the id, the schema id and its own length.
        let at = self.channel_records.len() + 9 + 2 + 2 + 4;
        self.channels.push((at..at + topic.len(), schema));
        self.counts.push(0);
        let start = self.record.len();
        record(&mut self.record, op::CHANNEL, |b| {
            b.extend_from_slice(&id.to_le_bytes());
            b.extend_from_slice(&schema.to_le_bytes());
            string(b, topic);
            string(b, encoding);
            b.extend_from_slice(&0u32.to_le_bytes());
        });
        self.channel_records.extend_from_slice(&self.record[start..]);
        self.in_chunk()?;
        Ok(id)
    }

    /// A message on channel `channel` (an id it gave), logged and published at `time_ns`.
    pub(crate) fn message(
        &mut self,
        channel: u16,
        sequence: u32,
        time_ns: u64,
        data: &[u8],
    ) -> std::io::Result<()> {
        let count = usize::from(channel)
            .checked_sub(1)
            .and_then(|k| self.counts.get_mut(k))
            .ok_or_else(|| {
                std::io::Error::other(format!("message {sequence} on unknown channel {channel}"))
            })?;
        *count += 1;
        self.bounds = Some(widen(self.bounds, time_ns));
        if self.chunk.as_ref().is_some_and(|c| c.records > CHUNK_SIZE) {
            self.close_chunk()?;
        }
        let chunk = self.open_chunk()?;
        chunk.bounds = Some(widen(chunk.bounds, time_ns));
        chunk.index.push((channel, time_ns, chunk.records));
        chunk.records += (MESSAGE_HEAD + data.len()) as u64;
        let mut head = [0u8; MESSAGE_HEAD];
        head[0] = op::MESSAGE;
        head[1..9].copy_from_slice(&((MESSAGE_HEAD - 9 + data.len()) as u64).to_le_bytes());
        head[9..11].copy_from_slice(&channel.to_le_bytes());
        head[11..15].copy_from_slice(&sequence.to_le_bytes());
        head[15..23].copy_from_slice(&time_ns.to_le_bytes());
        head[23..31].copy_from_slice(&time_ns.to_le_bytes());
        self.out.write_all(&head)?;
        self.out.write_all(data)?;
        self.pos += (MESSAGE_HEAD + data.len()) as u64;
        Ok(())
    }

    /// Close the chunk, write the data end, the summary and the footer: the file is complete. Returns
    /// the output.
    pub(crate) fn finish(mut self) -> std::io::Result<W> {
        self.close_chunk()?;
        record(&mut self.record, op::DATA_END, |b| {
            b.extend_from_slice(&0u32.to_le_bytes());
        });
        self.flush_record()?;
        let summary_start = self.pos;
        let at = |b: &Vec<u8>| summary_start + b.len() as u64;
        let mut b = std::mem::take(&mut self.record);
        b.reserve(
            // The groups, and a few hundred bytes of statistics, offsets and footer.
            self.schema_records.len() + self.channel_records.len() + self.chunk_index_records.len() + 512,
        );
        let mut groups = Vec::new();
        for (opcode, records) in [
            (op::SCHEMA, &self.schema_records),
            (op::CHANNEL, &self.channel_records),
        ] {
            if !records.is_empty() {
                groups.push((opcode, at(&b), records.len() as u64));
                b.extend_from_slice(records);
            }
        }
        let start = at(&b);
        record(&mut b, op::STATISTICS, |b| {
            let (first, last) = self.bounds.unwrap_or((0, 0));
            b.extend_from_slice(&self.counts.iter().sum::<u64>().to_le_bytes());
            b.extend_from_slice(&(self.schemas.len() as u16).to_le_bytes());
            b.extend_from_slice(&(self.channels.len() as u32).to_le_bytes());
            b.extend_from_slice(&[0; 8]); // attachments, metadata
            b.extend_from_slice(&self.chunk_count.to_le_bytes());
            b.extend_from_slice(&first.to_le_bytes());
            b.extend_from_slice(&last.to_le_bytes());
            let counted = self.counts.iter().filter(|&&n| n > 0).count();
            b.extend_from_slice(&((counted * 10) as u32).to_le_bytes());
            for (k, &n) in self.counts.iter().enumerate().filter(|(_, &n)| n > 0) {
                b.extend_from_slice(&(k as u16 + 1).to_le_bytes());
                b.extend_from_slice(&n.to_le_bytes());
            }
        });
        groups.push((op::STATISTICS, start, at(&b) - start));
        if self.chunk_count > 0 {
            groups.push((op::CHUNK_INDEX, at(&b), self.chunk_index_records.len() as u64));
            b.extend_from_slice(&self.chunk_index_records);
        }
        let offsets_start = at(&b);
        for (opcode, start, length) in groups {
            record(&mut b, op::SUMMARY_OFFSET, |b| {
                b.push(opcode);
                b.extend_from_slice(&start.to_le_bytes());
                b.extend_from_slice(&length.to_le_bytes());
            });
        }
        b.push(op::FOOTER);
        b.extend_from_slice(&20u64.to_le_bytes());
        b.extend_from_slice(&summary_start.to_le_bytes());
        b.extend_from_slice(&offsets_start.to_le_bytes());
        // The summary's checksum runs from its start to here, the footer's own fields included.
        let crc = crc32fast::hash(&b);
        b.extend_from_slice(&crc.to_le_bytes());
        b.extend_from_slice(MAGIC);
        self.out.write_all(&b)?;
        self.out.flush()?;
        Ok(self.out)
    }

    /// Write the record put together, in the chunk.
    fn in_chunk(&mut self) -> std::io::Result<()> {
        let len = self.record.len() as u64;
        self.open_chunk()?.records += len;
        self.flush_record()
    }

    /// Write the record put together.
    fn flush_record(&mut self) -> std::io::Result<()> {
        self.out.write_all(&self.record)?;
        self.pos += self.record.len() as u64;
        self.record.clear();
        Ok(())
    }

    /// The chunk being written, started (its header a placeholder) if there is none.
    fn open_chunk(&mut self) -> std::io::Result<&mut Chunk> {
        if let Some(chunk) = self.chunk.take() {
            return Ok(self.chunk.insert(chunk));
        }
        self.out.write_all(&[0; CHUNK_HEAD])?;
        let start = self.pos;
        self.pos += CHUNK_HEAD as u64;
        Ok(self.chunk.insert(Chunk {
            start,
            records: 0,
            bounds: None,
            index: Vec::new(),
        }))
    }

    /// Fill in the chunk's header, then write its message indexes (a channel at a time, in id
    /// order) and keep its chunk index for the summary.
    fn close_chunk(&mut self) -> std::io::Result<()> {
        let Some(mut chunk) = self.chunk.take() else {
            return Ok(());
        };
        let (first, last) = chunk.bounds.unwrap_or((0, 0));
        let mut head = [0u8; CHUNK_HEAD];
        head[0] = op::CHUNK;
        head[1..9].copy_from_slice(&((CHUNK_HEAD - 9) as u64 + chunk.records).to_le_bytes());
        head[9..17].copy_from_slice(&first.to_le_bytes());
        head[17..25].copy_from_slice(&last.to_le_bytes());
        head[25..33].copy_from_slice(&chunk.records.to_le_bytes());
        // 33..37: no checksum; 37..41: compression "", empty.
        head[41..49].copy_from_slice(&chunk.records.to_le_bytes());
        self.out.seek(SeekFrom::Start(chunk.start))?;
        self.out.write_all(&head)?;
        self.out.seek(SeekFrom::Start(self.pos))?;
        let chunk_length = self.pos - chunk.start;
        let indexes_start = self.pos;
        let mut offsets = Vec::new();
        // By channel, each channel's messages in the order they came (their offsets increase).
        chunk
            .index
            .sort_unstable_by_key(|&(channel, _, offset)| (channel, offset));
        for entries in chunk.index.chunk_by(|a, b| a.0 == b.0) {
            let channel = entries[0].0;
            offsets.push((channel, self.pos + self.record.len() as u64));
            record(&mut self.record, op::MESSAGE_INDEX, |b| {
                b.extend_from_slice(&channel.to_le_bytes());
                b.extend_from_slice(&((entries.len() * 16) as u32).to_le_bytes());
                for &(_, time_ns, offset) in entries {
                    b.extend_from_slice(&time_ns.to_le_bytes());
                    b.extend_from_slice(&offset.to_le_bytes());
                }
            });
        }
        self.flush_record()?;
        record(&mut self.chunk_index_records, op::CHUNK_INDEX, |b| {
            b.extend_from_slice(&first.to_le_bytes());
            b.extend_from_slice(&last.to_le_bytes());
            b.extend_from_slice(&chunk.start.to_le_bytes());
            b.extend_from_slice(&chunk_length.to_le_bytes());
            b.extend_from_slice(&((offsets.len() * 10) as u32).to_le_bytes());
            for (channel, offset) in offsets {
                b.extend_from_slice(&channel.to_le_bytes());
                b.extend_from_slice(&offset.to_le_bytes());
            }
            b.extend_from_slice(&(self.pos - indexes_start).to_le_bytes());
            string(b, "");
            b.extend_from_slice(&chunk.records.to_le_bytes());
            b.extend_from_slice(&chunk.records.to_le_bytes());
        });
        self.chunk_count += 1;
        Ok(())
    }
}

/// `bounds` widened to take in `t`.
fn widen(bounds: Option<(u64, u64)>, t: u64) -> (u64, u64) {
    bounds.map_or((t, t), |(first, last)| (first.min(t), last.max(t)))
}

/// A record appended to `b`: `op`, its length, and the body `body` writes.
fn record(b: &mut Vec<u8>, op: u8, body: impl FnOnce(&mut Vec<u8>)) {
    b.push(op);
    let at = b.len();
    b.extend_from_slice(&[0; 8]);
    body(b);
    let len = (b.len() - at - 8) as u64;
    b[at..at + 8].copy_from_slice(&len.to_le_bytes());
}

/// An MCAP string (or byte array): its length, then its bytes.
fn string(b: &mut Vec<u8>, s: &str) {
    b.extend_from_slice(&(s.len() as u32).to_le_bytes());
    b.extend_from_slice(s.as_bytes());
}
