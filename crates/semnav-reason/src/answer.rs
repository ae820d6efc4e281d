//! Parsing and validating a model's answer.
//!
//! Accepted, because real models emit it: a Markdown code fence around the JSON, prose before it, text
//! after the object, integers written as strings (`"1"`) or as integral floats (`1.0`), extra fields
//! (ignored), `reason`/`explanation` as the reason, and an answer wrapped in the schema's own shape. Rejected with an [`AnswerError`] that says
//! exactly what is wrong: no JSON object at all, JSON that does not parse, a missing field, an unknown
//! mode, a value of the wrong type, an index out of range, a buffer that is not allowed, a waypoint that
//! is not a pair of finite numbers. A decision that fails validation never leaves this module.

use serde_json::{Map, Value};

use crate::decision::{Decision, DecisionSpace, WaypointPlan, MODE_CANDIDATE, MODE_WAYPOINTS};
use semnav_core::geometry::Point2;

/// What is wrong with an answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnswerError {
    /// The text holds no JSON object.
    #[error("the answer contains no JSON object")]
    NoJsonObject,
    /// A `{` was found but what follows is not valid JSON.
    #[error("the JSON object does not parse: {0}")]
    InvalidJson(String),
    /// A required field is absent.
    #[error("the field `{0}` is missing")]
    MissingField(&'static str),
    /// `mode` is not one this build knows.
    #[error("unknown mode `{found}`; expected `{expected}`")]
    UnknownMode {
        /// What the answer said.
        found: String,
        /// The mode that was asked for.
        expected: &'static str,
    },
    /// A field holds the wrong kind of value.
    #[error("the field `{field}` must be {expected}, got {found}")]
    WrongType {
        /// The field.
        field: &'static str,
        /// What it must be.
        expected: &'static str,
        /// What it was, as JSON.
        found: String,
    },
    /// The candidate index names no candidate.
    #[error("selected_candidate {index} is out of range: there are {count} candidates (0 to {})", .count.saturating_sub(1))]
    IndexOutOfRange {
        /// The index given.
        index: i64,
        /// How many candidates there are.
        count: usize,
    },
    /// The buffer is not one of the allowed values.
    #[error("buffer {buffer} is not allowed; choose one of {allowed:?}")]
    BufferNotAllowed {
        /// The buffer given.
        buffer: i64,
        /// The allowed buffers.
        allowed: Vec<u32>,
    },
    /// A waypoint is not a pair of finite numbers.
    #[error("waypoint {index} must be [x, y] in metres, got {found}")]
    BadWaypoint {
        /// Its position in the list.
        index: usize,
        /// What it was, as JSON.
        found: String,
    },
}

/// The first JSON object in `text`: inside a code fence or not, after any prose, before any trailing text.
pub fn extract_object(text: &str) -> Result<Map<String, Value>, AnswerError> {
    let mut first_error = None;
    for (start, _) in text.match_indices('{') {
        let mut stream = serde_json::Deserializer::from_str(&text[start..]).into_iter::<Value>();
        match stream.next() {
            Some(Ok(Value::Object(map))) => return Ok(map),
            Some(Err(e)) => {
                first_error.get_or_insert_with(|| e.to_string());
            }
            _ => {}
        }
    }
    Err(first_error.map_or(AnswerError::NoJsonObject, AnswerError::InvalidJson))
}

fn check_mode(map: &Map<String, Value>, expected: &'static str) -> Result<(), AnswerError> {
    match map.get("mode") {
        None => Err(AnswerError::MissingField("mode")),
        Some(Value::String(m)) if m.trim().eq_ignore_ascii_case(expected) => Ok(()),
        Some(Value::String(m)) => Err(AnswerError::UnknownMode {
            found: m.clone(),
            expected,
        }),
        Some(other) => Err(AnswerError::WrongType {
            field: "mode",
            expected: "a string",
            found: other.to_string(),
        }),
    }
}

/// An integer field, also when written as a string or an integral float.
fn integer(map: &Map<String, Value>, field: &'static str) -> Result<i64, AnswerError> {
    let value = map.get(field).ok_or(AnswerError::MissingField(field))?;
    let wrong = || AnswerError::WrongType {
        field,
        expected: "an integer",
        found: value.to_string(),
    };
    let number = match value {
        Value::Number(n) => n
            .as_i64()
            .or_else(|| n.as_f64().filter(|f| f.fract() == 0.0).map(|f| f as i64)),
        Value::String(s) => {
            let s = s.trim();
            s.parse::<i64>().ok().or_else(|| {
                s.parse::<f64>()
                    .ok()
                    .filter(|f| f.fract() == 0.0)
                    .map(|f| f as i64)
            })
        }
        _ => None,
    };
    number.ok_or_else(wrong)
}

fn reason(map: &Map<String, Value>) -> Option<String> {
    ["reason", "explanation"]
        .iter()
        .find_map(|k| map.get(*k)?.as_str().map(|s| s.trim().to_string()))
}

/// The answer object itself. Small models often echo the schema's shape with their values filled in,
/// `{"type":"object","properties":{"mode":"candidate_selection",...}}` (seen from Qwen2.5-Coder-0.5B in
/// plain-text mode): without a `mode` of its own, an object whose `properties` has one is unwrapped. Its
/// values are validated like any others.
fn answer_object(text: &str) -> Result<Map<String, Value>, AnswerError> {
    let map = extract_object(text)?;
    if map.contains_key("mode") {
        return Ok(map);
    }
    match map.get("properties") {
        Some(Value::Object(inner)) if inner.contains_key("mode") => Ok(inner.clone()),
        _ => Ok(map),
    }
}

/// A candidate selection from a model's answer, validated against `space`.
pub fn parse_decision(text: &str, space: &DecisionSpace) -> Result<Decision, AnswerError> {
    let map = answer_object(text)?;
    check_mode(&map, MODE_CANDIDATE)?;
    let index = integer(&map, "selected_candidate")?;
    let buffer = integer(&map, "buffer")?;
    let candidate = usize::try_from(index)
        .ok()
        .filter(|&i| i < space.candidates)
        .ok_or(AnswerError::IndexOutOfRange {
            index,
            count: space.candidates,
        })?;
    let buffer_cells = u32::try_from(buffer)
        .ok()
        .filter(|b| space.buffers_cells.contains(b))
        .ok_or_else(|| AnswerError::BufferNotAllowed {
            buffer,
            allowed: space.buffers_cells.clone(),
        })?;
    Ok(Decision::new(candidate, buffer_cells, reason(&map)))
}

/// A raw waypoint plan from a model's answer. Whether the waypoints are inside the arena, few enough and
/// collision-free is for the caller (the raw mode's checks) to decide.
pub fn parse_waypoints(text: &str) -> Result<WaypointPlan, AnswerError> {
    let map = answer_object(text)?;
    check_mode(&map, MODE_WAYPOINTS)?;
    let list = map
        .get("waypoints")
        .ok_or(AnswerError::MissingField("waypoints"))?;
    let Value::Array(items) = list else {
        return Err(AnswerError::WrongType {
            field: "waypoints",
            expected: "a list",
            found: list.to_string(),
        });
    };
    let coordinate = |v: &Value| {
        match v {
            Value::Number(n) => n.as_f64(),
            Value::String(s) => s.trim().parse::<f64>().ok(),
            _ => None,
        }
        .filter(|f| f.is_finite())
    };
    let waypoints_m = items
        .iter()
        .enumerate()
        .map(|(index, item)| match item.as_array().map(Vec::as_slice) {
            Some([x, y]) => match (coordinate(x), coordinate(y)) {
                (Some(x), Some(y)) => Ok(Point2::new(x, y)),
                _ => Err(AnswerError::BadWaypoint {
                    index,
                    found: item.to_string(),
                }),
            },
            _ => Err(AnswerError::BadWaypoint {
                index,
                found: item.to_string(),
            }),
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(WaypointPlan {
        waypoints_m,
        reason: reason(&map),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn space() -> DecisionSpace {
        DecisionSpace {
            candidates: 4,
            buffers_cells: vec![0, 20],
        }
    }

    fn ok(text: &str) -> Decision {
        parse_decision(text, &space()).unwrap_or_else(|e| panic!("{text:?}: {e}"))
    }

    fn err(text: &str) -> AnswerError {
        parse_decision(text, &space()).expect_err(text)
    }

    #[test]
    fn plain_answer() {
        let d = ok(r#"{"mode":"candidate_selection","selected_candidate":2,"buffer":20}"#);
        assert_eq!(d, Decision::new(2, 20, None));
    }

    #[test]
    fn what_real_models_emit() {
        let fenced =
            "```json\n{\"mode\": \"candidate_selection\", \"selected_candidate\": 1, \"buffer\": 0}\n```";
        assert_eq!(ok(fenced).candidate, 1);
        let prose = "Sure! Candidate 3 avoids the spill. {\"mode\":\"candidate_selection\",\"selected_candidate\":3,\"buffer\":0}";
        assert_eq!(ok(prose).candidate, 3);
        let trailing =
            "{\"mode\":\"candidate_selection\",\"selected_candidate\":0,\"buffer\":20} I hope this helps {";
        assert_eq!(ok(trailing).buffer_cells, 20);
        let strings = r#"{"mode":"candidate_selection","selected_candidate":"1","buffer":"20"}"#;
        assert_eq!((ok(strings).candidate, ok(strings).buffer_cells), (1, 20));
        let floats = r#"{"mode":"candidate_selection","selected_candidate":1.0,"buffer":0.0}"#;
        assert_eq!(ok(floats).candidate, 1);
        let braces_in_prose =
            "Options {A, B}: {\"mode\":\"candidate_selection\",\"selected_candidate\":2,\"buffer\":0}";
        assert_eq!(ok(braces_in_prose).candidate, 2);
        let wrapped = r#"{"type":"object","properties":{"mode":"candidate_selection","selected_candidate":"1","buffer":"0"},"required":["mode"]}"#;
        assert_eq!(ok(wrapped).candidate, 1);
        let with_reason = r#"{"mode":"candidate_selection","selected_candidate":0,"buffer":0,"reason":" far from the spill ","confidence":0.9}"#;
        assert_eq!(ok(with_reason).reason.as_deref(), Some("far from the spill"));
    }

    #[test]
    fn what_is_wrong_is_named() {
        assert_eq!(err("I choose candidate 2."), AnswerError::NoJsonObject);
        assert!(matches!(
            err(r#"{"mode": "candidate_selection", "selected_candidate": 2,"#),
            AnswerError::InvalidJson(_)
        ));
        assert_eq!(
            err(r#"{"selected_candidate":1,"buffer":0}"#),
            AnswerError::MissingField("mode")
        );
        assert_eq!(
            err(r#"{"mode":"candidate_selection","buffer":0}"#),
            AnswerError::MissingField("selected_candidate")
        );
        assert_eq!(
            err(r#"{"mode":"candidate_selection","selected_candidate":1}"#),
            AnswerError::MissingField("buffer")
        );
        assert_eq!(
            err(r#"{"mode":"go_left","selected_candidate":1,"buffer":0}"#),
            AnswerError::UnknownMode {
                found: "go_left".into(),
                expected: MODE_CANDIDATE
            }
        );
        assert_eq!(
            err(r#"{"mode":"candidate_selection","selected_candidate":4,"buffer":0}"#),
            AnswerError::IndexOutOfRange { index: 4, count: 4 }
        );
        assert_eq!(
            err(r#"{"mode":"candidate_selection","selected_candidate":-1,"buffer":0}"#),
            AnswerError::IndexOutOfRange { index: -1, count: 4 }
        );
        assert_eq!(
            err(r#"{"mode":"candidate_selection","selected_candidate":1,"buffer":10}"#),
            AnswerError::BufferNotAllowed {
                buffer: 10,
                allowed: vec![0, 20]
            }
        );
        assert!(matches!(
            err(r#"{"mode":"candidate_selection","selected_candidate":"two","buffer":0}"#),
            AnswerError::WrongType {
                field: "selected_candidate",
                ..
            }
        ));
        assert!(matches!(
            err(r#"{"mode":"candidate_selection","selected_candidate":1.5,"buffer":0}"#),
            AnswerError::WrongType {
                field: "selected_candidate",
                ..
            }
        ));
        let shown = err(r#"{"mode":"candidate_selection","selected_candidate":9,"buffer":0}"#).to_string();
        assert_eq!(
            shown,
            "selected_candidate 9 is out of range: there are 4 candidates (0 to 3)"
        );
    }

    #[test]
    fn waypoint_plans() {
        let plan = parse_waypoints(r#"Here: {"mode":"waypoint_plan","waypoints":[[0.2,0.3],["0.5", 0.6]]}"#)
            .unwrap();
        assert_eq!(
            plan.waypoints_m,
            vec![Point2::new(0.2, 0.3), Point2::new(0.5, 0.6)]
        );
        assert_eq!(
            parse_waypoints(r#"{"mode":"waypoint_plan","waypoints":[[0.2,0.3],[0.5]]}"#),
            Err(AnswerError::BadWaypoint {
                index: 1,
                found: "[0.5]".into()
            })
        );
        assert!(matches!(
            parse_waypoints(r#"{"mode":"candidate_selection","selected_candidate":1,"buffer":0}"#),
            Err(AnswerError::UnknownMode {
                expected: MODE_WAYPOINTS,
                ..
            })
        ));
        assert_eq!(
            parse_waypoints(r#"{"mode":"waypoint_plan"}"#),
            Err(AnswerError::MissingField("waypoints"))
        );
    }
}
