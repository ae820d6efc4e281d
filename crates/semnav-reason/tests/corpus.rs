//! The regression corpus of malformed answers (`tests/corpus/`, also the fuzz target's seed corpus;
//! `real-*` files are answers a real model gave):
//! every file is rejected with a typed error or accepted only as an admissible decision, and never
//! panics. The expected outcome of each file is pinned below, so a parser change that flips one shows.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::Path;

use semnav_reason::answer::{parse_decision, parse_waypoints, AnswerError};
use semnav_reason::decision::DecisionSpace;

fn expected(name: &str) -> Option<fn(&AnswerError) -> bool> {
    Some(match name {
        "prose-no-json.txt" => |e| *e == AnswerError::NoJsonObject,
        "fence-unclosed-object.txt" | "single-quotes.txt" | "trailing-comma.txt" | "huge-number.txt" => {
            |e| matches!(e, AnswerError::InvalidJson(_))
        }
        "index-as-word.txt" => |e| {
            matches!(
                e,
                AnswerError::WrongType {
                    field: "selected_candidate",
                    ..
                }
            )
        },
        "buffer-not-allowed.txt" => |e| matches!(e, AnswerError::BufferNotAllowed { buffer: 5, .. }),
        "index-out-of-range.txt" => |e| matches!(e, AnswerError::IndexOutOfRange { index: 17, .. }),
        "unknown-mode.txt" => |e| matches!(e, AnswerError::UnknownMode { .. }),
        "missing-mode.txt" => |e| *e == AnswerError::MissingField("mode"),
        "waypoint-nan.txt" => |e| matches!(e, AnswerError::InvalidJson(_)),
        "waypoints-as-text.txt" => |e| {
            matches!(
                e,
                AnswerError::WrongType {
                    field: "waypoints",
                    ..
                }
            )
        },
        // A leading zero ("00") is not JSON.
        "odd-zeros.txt" => |e| matches!(e, AnswerError::InvalidJson(_)),
        // Accepted: the first of two objects.
        "two-objects.txt" => return None,
        // Real answers of Qwen2.5-Coder-0.5B-Instruct in plain-text mode (no response_format), which echoes
        // the schema's shape: accepted when the values under `properties` are values...
        "real-qwen05-course-1-1.txt"
        | "real-qwen05-course-1-2.txt"
        | "real-qwen05-crowded-goal-1.txt"
        | "real-qwen05-crowded-goal-2.txt"
        | "real-qwen05-two-stage-1.txt"
        | "real-qwen05-two-stage-2.txt" => return None,
        // ...rejected when they are schema fragments, or the answer was cut off.
        "real-qwen05-course-2-1.txt" => |e| matches!(e, AnswerError::WrongType { field: "buffer", .. }),
        "real-qwen05-course-2-2.txt" | "real-qwen05-low-battery-1.txt" | "real-qwen05-warehouse-1.txt" => {
            |e| matches!(e, AnswerError::WrongType { field: "mode", .. })
        }
        "real-qwen05-warehouse-2.txt" => |e| matches!(e, AnswerError::InvalidJson(_)),
        other => panic!("corpus file {other} has no expected outcome: add one"),
    })
}

#[test]
fn every_corpus_answer_has_its_pinned_outcome() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/corpus");
    let space = DecisionSpace {
        candidates: 4,
        buffers_cells: vec![0, 10],
    };
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = String::from_utf8_lossy(&std::fs::read(&path).unwrap()).into_owned();
        let result = if name.starts_with("waypoint") {
            parse_waypoints(&text).map(|_| ())
        } else {
            parse_decision(&text, &space).map(|d| {
                assert!(d.candidate < space.candidates && space.buffers_cells.contains(&d.buffer_cells));
            })
        };
        match (expected(&name), result) {
            (Some(check), Err(e)) => assert!(check(&e), "{name}: unexpected error {e:?}"),
            (None, Ok(())) => {}
            (want, got) => panic!(
                "{name}: expected {}, got {got:?}",
                if want.is_some() { "an error" } else { "a decision" }
            ),
        }
        seen += 1;
    }
    assert!(seen >= 25, "corpus files read: {seen}");
}
