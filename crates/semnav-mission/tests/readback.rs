//! A run read back from its events is the run that wrote them: every example in hybrid mode with a
//! model-free reasoner, with noise, and a run with a monitor stop; events that are not a run's are named.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use semnav_core::candidates::CandidateSet;
use semnav_core::scene::Scenario;
use semnav_mission::{read_run, run_mission, score, Event, EventSink, Mode, ReadError, Recorded, RunSummary};
use semnav_reason::baseline::Baseline;
use semnav_sim::MotionNoise;

mod common;
use common::{block_on, example, sim};

/// Runs `s` with `reasoner` on the noisy simulator: the run, its events (summary last), the candidate
/// sets as the run made them, and the summary.
fn run(
    s: &Scenario,
    reasoner: Baseline,
    seed: u64,
) -> (
    semnav_mission::MissionRun,
    Recorded,
    Vec<CandidateSet>,
    RunSummary,
) {
    struct Sets(Recorded, Vec<CandidateSet>);
    impl EventSink for Sets {
        fn event(&mut self, event: &Event<'_>) -> std::io::Result<()> {
            if let Event::Candidates { set, .. } = event {
                self.1.push((*set).clone());
            }
            self.0.event(event)
        }
    }
    let mut body = sim(s, MotionNoise::typical(), seed);
    let mut sink = Sets(Recorded::default(), Vec::new());
    let mission = block_on(run_mission(s, Mode::Hybrid(&reasoner), &mut body, &mut sink)).unwrap();
    let summary = RunSummary::new(&mission, &score(s, &mission));
    sink.event(&Event::Summary { summary: &summary }).unwrap();
    (mission, sink.0, sink.1, summary)
}

#[test]
fn every_example_reads_back_as_the_run_that_wrote_it() {
    for name in [
        "two-stage",
        "toxic-spill",
        "low-battery",
        "crowded-goal",
        "warehouse",
        "course-1",
    ] {
        let s = example(name);
        for reasoner in [Baseline::Shortest, Baseline::Safest] {
            let (mission, log, sets, summary) = run(&s, reasoner, 7);
            // Through JSON text, as a log file or a recording holds them.
            let events: Vec<serde_json::Value> = log
                .events
                .iter()
                .map(|e| serde_json::from_str(&e.to_string()).unwrap())
                .collect();
            let read = read_run(&events).unwrap();
            assert_eq!(read.mission, mission, "{name}");
            assert_eq!(read.candidates, sets, "{name}");
            assert_eq!(read.summary.as_ref(), Some(&summary), "{name}");
            assert_eq!(read.instructions.len(), mission.stages.len(), "{name}");
        }
    }
}

#[test]
fn a_run_cut_short_reads_back_up_to_where_it_stopped() {
    let s = example("two-stage");
    let (mission, log, _, _) = run(&s, Baseline::Shortest, 1);
    let cut = log
        .events
        .iter()
        .position(|e| e["event"] == "pose" && e["stage"] == 2)
        .unwrap();
    let read = read_run(&log.events[..cut + 3]).unwrap();
    assert_eq!(read.summary, None);
    assert_eq!(read.mission.stages.len(), 2);
    // Without the summary the distance walked is the pose samples' polyline.
    let (got, want) = (&read.mission.stages[0], &mission.stages[0]);
    let (e, f) = (got.execution.as_ref().unwrap(), want.execution.as_ref().unwrap());
    assert!(
        (e.distance_m - f.distance_m).abs() < 0.01 * f.distance_m,
        "{} {}",
        e.distance_m,
        f.distance_m
    );
    assert_eq!((&e.track, e.time_s, e.reached), (&f.track, f.time_s, f.reached));
    assert_eq!(
        (&got.path_m, &got.record, &got.end),
        (&want.path_m, &want.record, &want.end)
    );
    assert_eq!(read.mission.stages[1].path_m, mission.stages[1].path_m);
    assert_eq!(read.mission.stages[1].end, semnav_mission::StageEnd::Halted);
}

#[test]
fn events_that_are_not_a_run_are_named() {
    let s = example("two-stage");
    let (_, log, _, _) = run(&s, Baseline::Shortest, 1);
    assert!(matches!(read_run(&log.events[1..]), Err(ReadError::NoStart)));
    assert!(matches!(read_run(&[]), Err(ReadError::NoStart)));
    let mut events = log.events.clone();
    events[2]["set"] = serde_json::json!("not a candidate set");
    let text = read_run(&events).unwrap_err().to_string();
    assert!(text.starts_with("event 2 (candidates):"), "{text}");
    let mut events = log.events.clone();
    events[1] = serde_json::json!({"event": "teleport", "stage": 1});
    let text = read_run(&events).unwrap_err().to_string();
    assert!(
        text.contains("event 1 (teleport)") && text.contains("teleport"),
        "{text}"
    );
}
