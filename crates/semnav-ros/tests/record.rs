//! Recordings: a two-stage run on the simulated Bittle recorded to MCAP reads back with its scenario and
//! every event; a file cut anywhere or damaged is a typed error, never a panic; and the MCAP project's own
//! Python reader with its ROS2 decoder (independent of this code) finds every topic with its schema,
//! decodes every message, and sees the map's cells and the plan's poses that semnav computed, with stamps
//! that never go back.
//!
//! The Python check needs `SEMNAV_RECORD_PEERS_PYTHON` (`scripts/record-peers` prints it); without it
//! that test skips, and fails with `SEMNAV_REQUIRE_RECORD_PEERS=1`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::io::Cursor;
use std::path::Path;

use semnav_core::raster::rasterize;
use semnav_core::scenario::{self, ParseOptions};
use semnav_core::scene::Scenario;
use semnav_mission::motion::GaitModel;
use semnav_mission::{run_mission, Event, EventSink, Mode, Recorded, TrackPoint};
use semnav_reason::baseline::Baseline;
use semnav_ros::channels::Encoder;
use semnav_ros::{convert, read_recording, McapRecorder, ReadError, RosConfig};
use semnav_sim::{FollowParams, MotionNoise, SimBittle, SimBody};
use serde_json::Value;

mod record_peers;

fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../examples/{name}.yaml"));
    scenario::load(&path, &ParseOptions::default()).unwrap()
}

/// Both sinks.
struct Tee<'a, 'b>(&'a mut dyn EventSink, &'b mut dyn EventSink);

impl EventSink for Tee<'_, '_> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        self.0.event(event)?;
        self.1.event(event)
    }
}

/// `s` run in hybrid mode by the shortest-path baseline on the noisy simulator, recorded: the file's
/// bytes and the events as the run log has them.
fn recorded_run(s: &Scenario) -> (Vec<u8>, Vec<Value>) {
    let mut recorder = McapRecorder::new(Cursor::new(Vec::new()), s, &RosConfig::default()).unwrap();
    let mut log = Recorded::default();
    run(s, &mut Tee(&mut recorder, &mut log));
    let bytes = recorder.finish().unwrap().into_inner();
    (bytes, log.events)
}

/// `s` run in hybrid mode by the shortest-path baseline on the noisy simulator, its events to `sink`.
fn run(s: &Scenario, sink: &mut dyn EventSink) {
    let mut body = SimBody {
        robot: SimBittle::new(
            s.scene.robot.pose,
            GaitModel::default(),
            MotionNoise::typical(),
            3,
        ),
        params: FollowParams::default(),
    };
    let reasoner = Baseline::Shortest;
    tokio::runtime::Builder::new_current_thread()
        .build()
        .unwrap()
        .block_on(run_mission(s, Mode::Hybrid(&reasoner), &mut body, sink))
        .unwrap();
}

/// The recorder as it was on the `mcap` crate's writer, with the options semnav recorded with: the
/// same messages of the same encoder through that writer give the file [`McapRecorder`] must write.
struct CrateWriter<'s> {
    writer: mcap::Writer<Cursor<Vec<u8>>>,
    encoder: Encoder<'s>,
    ids: Vec<Option<u16>>,
    sequence: u32,
}

impl<'s> CrateWriter<'s> {
    fn new(s: &'s Scenario, config: &RosConfig) -> CrateWriter<'s> {
        let writer = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!("semnav ", env!("CARGO_PKG_VERSION")))
            .compression(None)
            .calculate_chunk_crcs(false)
            .calculate_data_section_crc(false)
            .create(Cursor::new(Vec::new()))
            .unwrap();
        let mut encoder = Encoder::new(&s.scene, config);
        encoder.scenario(s).unwrap();
        let ids = vec![None; encoder.channels().all.len()];
        let mut w = CrateWriter {
            writer,
            encoder,
            ids,
            sequence: 0,
        };
        w.write(0);
        w
    }

    fn write(&mut self, stamp_ns: u64) {
        let channels = self.encoder.channels();
        for (topic, data) in self.encoder.messages() {
            let Some(slot) = channels.slot(topic) else {
                continue;
            };
            let id = *self.ids[slot].get_or_insert_with(|| {
                let c = &channels.all[slot];
                let schema = self
                    .writer
                    .add_schema(c.schema_name, "ros2msg", c.schema.as_bytes())
                    .unwrap();
                self.writer
                    .add_channel(schema, &c.name, "cdr", &std::collections::BTreeMap::new())
                    .unwrap()
            });
            self.sequence += 1;
            let header = mcap::records::MessageHeader {
                channel_id: id,
                sequence: self.sequence,
                log_time: stamp_ns,
                publish_time: stamp_ns,
            };
            self.writer.write_to_known_channel(&header, data).unwrap();
        }
    }

    fn finish(mut self) -> Vec<u8> {
        self.writer.finish().unwrap();
        self.writer.into_inner().into_inner()
    }
}

impl EventSink for CrateWriter<'_> {
    fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
        let stamp_ns = self.encoder.event(event)?;
        self.write(stamp_ns);
        Ok(())
    }
}

/// `events` recorded to memory with `config`, by [`McapRecorder`] and by the `mcap` crate's writer.
fn both_ways(
    s: &Scenario,
    config: &RosConfig,
    events: impl FnOnce(&mut dyn EventSink),
) -> (Vec<u8>, Vec<u8>) {
    let mut recorder = McapRecorder::new(Cursor::new(Vec::new()), s, config).unwrap();
    let mut reference = CrateWriter::new(s, config);
    events(&mut Tee(&mut recorder, &mut reference));
    (recorder.finish().unwrap().into_inner(), reference.finish())
}

#[test]
fn the_file_is_the_one_the_mcap_crates_writer_makes_of_the_same_messages() {
    let mut s = example("two-stage");
    for keepout_m in [None, Some(0.1)] {
        s.scene.obstacles[0].keepout_m = keepout_m;
        let (ours, theirs) = both_ways(&s, &RosConfig::default(), |sink| run(&s, sink));
        assert!(
            ours == theirs,
            "{keepout_m:?}: {} bytes, the crate's {}",
            ours.len(),
            theirs.len()
        );
    }
    // Over 1 MiB of poses (more than one chunk), on a graph where the map and the keepout layer share
    // a topic (one channel).
    let mut config = RosConfig::default();
    config.topics.keepout = config.topics.map.clone();
    let (ours, theirs) = both_ways(&s, &config, |sink| {
        sink.event(&Event::RunStart {
            scenario: "two-stage",
            mode: "hybrid",
            decider: "x",
            stages: 1,
        })
        .unwrap();
        for k in 0..5000 {
            let t = f64::from(k);
            let pose = TrackPoint {
                t_s: 0.2 * t,
                x_m: 0.001 * t,
                y_m: 0.5,
                heading_rad: 0.01 * t,
            };
            sink.event(&Event::Pose { stage: 1, pose }).unwrap();
        }
    });
    assert!(ours.len() > 1 << 20, "{}", ours.len());
    assert!(
        ours == theirs,
        "{} bytes, the crate's {}",
        ours.len(),
        theirs.len()
    );
    let summary = mcap::Summary::read(&ours).unwrap().unwrap();
    assert_eq!(summary.chunk_indexes.len(), 2);
    assert_eq!(read_recording(&ours).unwrap().events.len(), 5001);
}

#[test]
fn a_recorded_run_reads_back_with_its_scenario_and_every_event() {
    let s = example("two-stage");
    let (bytes, events) = recorded_run(&s);
    let read = read_recording(&bytes).unwrap();
    let back = scenario::parse(
        &read.scenario_yaml,
        "recorded",
        "recorded",
        &ParseOptions::default(),
    )
    .unwrap();
    assert_eq!(back.scene, s.scene);
    assert_eq!(back.mission, s.mission);
    assert_eq!(read.events, events);
    let topics: Vec<&str> = read.topics.iter().map(|(t, _, _)| t.as_str()).collect();
    for topic in [
        "/map",
        "/candidates/c0",
        "/candidates/c1",
        "/plan",
        "/decision",
        "/pose",
        "/semnav/events",
    ] {
        assert!(topics.contains(&topic), "{topic} missing from {topics:?}");
    }
    // The scene has no keepout: there is no keepout layer to record.
    assert!(!topics.contains(&"/keepout"), "{topics:?}");
    let count = |topic: &str| {
        read.topics
            .iter()
            .find(|(t, _, _)| t == topic)
            .map_or(0, |(_, _, n)| *n)
    };
    assert_eq!(
        count("/plan"),
        events.iter().filter(|e| e["event"] == "execute").count()
    );
    assert_eq!(count("/decision"), 2);
    assert_eq!(count("/map"), 1);
}

#[test]
fn a_keepout_layer_is_recorded_where_there_is_one() {
    let mut s = example("two-stage");
    s.scene.obstacles[0].keepout_m = Some(0.1);
    let (bytes, _) = recorded_run(&s);
    let read = read_recording(&bytes).unwrap();
    let keepouts = read.topics.iter().find(|(t, _, _)| t == "/keepout").unwrap();
    assert_eq!(
        (keepouts.1.as_str(), keepouts.2),
        ("nav_msgs/msg/OccupancyGrid", 1)
    );
}

#[test]
fn a_file_cut_anywhere_or_damaged_is_an_error_not_a_panic() {
    let (bytes, _) = recorded_run(&example("two-stage"));
    let step = (bytes.len() / 400).max(1);
    for cut in (0..bytes.len()).step_by(step).chain([bytes.len() - 1]) {
        let result = read_recording(&bytes[..cut]);
        assert!(
            result.is_err(),
            "cut at {cut} of {} read as a recording",
            bytes.len()
        );
    }
    let text = read_recording(&bytes[..bytes.len() / 2]).unwrap_err().to_string();
    assert!(text.contains("MCAP"), "{text}");
    assert!(matches!(
        read_recording(b"not an mcap file at all"),
        Err(ReadError::Framing(_))
    ));
    // Eight bytes of a channel's record overwritten.
    let mut damaged = bytes.clone();
    let at = bytes.windows(14).position(|w| w == b"/semnav/events").unwrap() - 8;
    damaged[at..at + 8].copy_from_slice(&u64::MAX.to_le_bytes());
    let text = read_recording(&damaged).unwrap_err().to_string();
    assert!(text.contains("not a complete MCAP file"), "{text}");
    // Damaged bytes anywhere: read or refused, but never a panic.
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    for _ in 0..1500 {
        let mut damaged = bytes.clone();
        for _ in 0..1 + next() % 3 {
            let at = (next() % damaged.len() as u64) as usize;
            damaged[at] = next() as u8;
        }
        let _ = read_recording(&damaged);
    }
}

#[test]
fn the_mcap_projects_own_reader_decodes_every_topic_as_semnav_computed_it() {
    let Some(python) = record_peers::python() else {
        return;
    };
    let mut s = example("two-stage");
    s.scene.obstacles[0].keepout_m = Some(0.1);
    let (bytes, events) = recorded_run(&s);
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("run.mcap");
    std::fs::write(&file, &bytes).unwrap();
    let out = std::process::Command::new(python)
        .arg(record_peers::script("mcap_peer.py"))
        .arg(&file)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let lines: Vec<Value> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let (head, messages) = lines.split_first().unwrap();
    assert_eq!(head["profile"], "ros2");

    // Every topic with its schema.
    let config = RosConfig::default();
    let mut expected = vec![
        ("/map".to_string(), "nav_msgs/msg/OccupancyGrid"),
        ("/keepout".into(), "nav_msgs/msg/OccupancyGrid"),
        ("/plan".into(), "nav_msgs/msg/Path"),
        ("/pose".into(), "geometry_msgs/msg/PoseStamped"),
        ("/decision".into(), "std_msgs/msg/String"),
        ("/semnav/events".into(), "std_msgs/msg/String"),
        ("/semnav/scenario".into(), "std_msgs/msg/String"),
    ];
    // As many candidate topics as the largest set had.
    let offered = events
        .iter()
        .filter(|e| e["event"] == "candidates")
        .map(|e| e["set"]["candidates"].as_array().unwrap().len())
        .max()
        .unwrap();
    assert!(
        offered >= 2 && offered <= config.max_candidate_topics,
        "{offered}"
    );
    expected.extend((0..offered).map(|k| (format!("/candidates/c{k}"), "nav_msgs/msg/Path")));
    let channels = head["channels"].as_object().unwrap();
    assert_eq!(channels.len(), expected.len(), "{channels:?}");
    for (topic, schema) in &expected {
        let c = &channels[topic.as_str()];
        assert_eq!(
            (
                c["schema"].as_str(),
                c["schema_encoding"].as_str(),
                c["message_encoding"].as_str()
            ),
            (Some(*schema), Some("ros2msg"), Some("cdr")),
            "{topic}"
        );
        assert!(
            messages.iter().any(|m| m["topic"] == topic.as_str()),
            "no message on {topic}"
        );
    }

    // The map's cells as semnav rasterised them.
    let grid = rasterize(&s.scene);
    let map: Vec<&Value> = messages.iter().filter(|m| m["topic"] == "/map").collect();
    assert_eq!(map.len(), 1);
    assert_eq!(
        (map[0]["width"].as_u64(), map[0]["height"].as_u64()),
        (Some(grid.width() as u64), Some(grid.height() as u64))
    );
    let cells: Vec<i64> = convert::map(&grid, "map", ros2_client::builtin_interfaces::Time::ZERO)
        .data
        .iter()
        .map(|&b| i64::from(b as i8))
        .collect();
    let decoded: Vec<i64> = map[0]["data"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_i64().unwrap())
        .collect();
    assert_eq!(decoded, cells);
    assert!(cells.contains(&100) && cells.contains(&0));
    assert_eq!(map[0]["frame_id"], "map");

    // Each plan's poses are the path the mission executed.
    let executed: Vec<Vec<[f64; 2]>> = events
        .iter()
        .filter(|e| e["event"] == "execute")
        .map(|e| {
            let points: Vec<semnav_core::geometry::Point2> =
                serde_json::from_value(e["path_m"].clone()).unwrap();
            points.iter().map(|p| [p.x, p.y]).collect()
        })
        .collect();
    let plans: Vec<Vec<[f64; 2]>> = messages
        .iter()
        .filter(|m| m["topic"] == "/plan")
        .map(|m| serde_json::from_value(m["poses"].clone()).unwrap())
        .collect();
    assert_eq!(plans.len(), 2, "two stages, one path each");
    assert_eq!(plans, executed);

    // The decisions are the run log's decision events; the events are all of the log.
    let decisions: Vec<Value> = messages
        .iter()
        .filter(|m| m["topic"] == "/decision")
        .map(|m| serde_json::from_str(m["data"].as_str().unwrap()).unwrap())
        .collect();
    let logged: Vec<&Value> = events.iter().filter(|e| e["event"] == "decision").collect();
    assert_eq!(decisions.iter().collect::<Vec<_>>(), logged);
    let all: Vec<Value> = messages
        .iter()
        .filter(|m| m["topic"] == "/semnav/events")
        .map(|m| serde_json::from_str(m["data"].as_str().unwrap()).unwrap())
        .collect();
    assert_eq!(all, events);

    // Stamps: in robot time, never going back; the pose samples' strictly increasing, and the headers'
    // stamps are the log times.
    let times: Vec<u64> = messages.iter().map(|m| m["log_time"].as_u64().unwrap()).collect();
    assert!(times.windows(2).all(|w| w[0] <= w[1]), "log times go back");
    let poses: Vec<&Value> = messages.iter().filter(|m| m["topic"] == "/pose").collect();
    assert!(poses.len() > 20, "{} poses", poses.len());
    assert!(poses
        .windows(2)
        .all(|w| w[0]["log_time"].as_u64() < w[1]["log_time"].as_u64()));
    for m in messages.iter().filter(|m| m.get("stamp").is_some()) {
        assert_eq!(m["stamp"], m["log_time"], "{}", m["topic"]);
    }
    let last_s = times.last().copied().unwrap() as f64 / 1e9;
    let total_s = events.iter().rev().find(|e| e["event"] == "stage_end").unwrap()["t_s"]
        .as_f64()
        .unwrap();
    assert!((last_s - total_s).abs() < 1e-6, "{last_s} {total_s}");
}
