//! Decisions and the space they are drawn from, with the JSON schemas a model's answer must follow.
//!
//! The schemas are generated from the actual candidate count and allowed buffers, so a server that
//! enforces them (structured output) cannot produce an index that does not exist or a buffer that is not
//! allowed. They are written out field by field, in the paper's order: `serde_json::json!` would sort the
//! keys, and a grammar derived from the schema would then put the fields in another order.

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use semnav_core::candidates::CandidateSet;
use semnav_core::geometry::Point2;

/// `mode` of a candidate selection.
pub const MODE_CANDIDATE: &str = "candidate_selection";
/// `mode` of a raw waypoint plan.
pub const MODE_WAYPOINTS: &str = "waypoint_plan";
/// Longest `reason` a schema allows, characters.
pub const REASON_MAX_CHARS: usize = 300;

/// What a decision may choose: a candidate index below `candidates`, a buffer from `buffers_cells`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct DecisionSpace {
    /// Number of candidates; indices are `0..candidates`.
    pub candidates: usize,
    /// The allowed buffers, cells, ascending.
    pub buffers_cells: Vec<u32>,
}

impl DecisionSpace {
    /// The space of a candidate set: its candidates and the buffers it was planned with.
    pub fn of(set: &CandidateSet) -> Self {
        DecisionSpace {
            candidates: set.candidates.len(),
            buffers_cells: set.settings.buffers_cells.clone(),
        }
    }
}

/// A validated choice: the candidate to follow and the buffer to re-plan it with.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Decision {
    /// Index into the candidate list.
    pub candidate: usize,
    /// Buffer to re-plan with, cells; one of the allowed buffers.
    pub buffer_cells: u32,
    /// The model's one-sentence reason, if it gave one: logged, never required.
    pub reason: Option<String>,
    /// Obstacles that get a distance of their own, beyond the buffer, in the re-planned path.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub keepouts: Vec<Keepout>,
}

impl Decision {
    /// Candidate `candidate` at `buffer_cells`, for `reason`, with no keepout of its own.
    pub fn new(candidate: usize, buffer_cells: u32, reason: Option<String>) -> Self {
        Decision {
            candidate,
            buffer_cells,
            reason,
            keepouts: Vec::new(),
        }
    }
}

/// A keepout a reasoner gives one obstacle: the path keeps the larger of this and the buffer (and of
/// any `keepout_m` the scenario gives it) from that obstacle.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Keepout {
    /// The obstacle's id.
    pub obstacle: String,
    /// The distance beyond the footprint, cells; one of the allowed buffers.
    pub keepout_cells: u32,
    /// Why, for the record.
    pub why: String,
}

/// A raw waypoint plan (the paper's first experiment): the model proposes the motion itself, and the
/// collision checker decides whether it may run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WaypointPlan {
    /// Waypoints in the world frame, metres, after the robot's current position.
    pub waypoints_m: Vec<Point2>,
    /// The model's reason, if any.
    pub reason: Option<String>,
}

fn object(entries: Vec<(&str, Value)>) -> Value {
    let mut map = Map::new();
    for (k, v) in entries {
        map.insert(k.to_string(), v);
    }
    Value::Object(map)
}

/// An answer object: `mode` fixed to `mode`, then `fields` (all required), then an optional `reason`;
/// nothing else allowed.
fn answer_schema(mode: &str, fields: Vec<(&str, Value)>) -> Value {
    let mut required: Vec<Value> = vec!["mode".into()];
    required.extend(fields.iter().map(|(k, _)| Value::from(*k)));
    let mut properties = vec![(
        "mode",
        object(vec![
            ("type", "string".into()),
            ("enum", vec![Value::from(mode)].into()),
        ]),
    )];
    properties.extend(fields);
    properties.push((
        "reason",
        object(vec![
            ("type", "string".into()),
            ("maxLength", REASON_MAX_CHARS.into()),
        ]),
    ));
    object(vec![
        ("type", "object".into()),
        ("properties", object(properties)),
        ("required", required.into()),
        ("additionalProperties", false.into()),
    ])
}

/// The JSON schema of a candidate selection in `space`.
pub fn decision_schema(space: &DecisionSpace) -> Value {
    let indices: Vec<Value> = (0..space.candidates).map(Value::from).collect();
    let buffers: Vec<Value> = space.buffers_cells.iter().map(|&b| Value::from(b)).collect();
    answer_schema(
        MODE_CANDIDATE,
        vec![
            (
                "selected_candidate",
                object(vec![("type", "integer".into()), ("enum", indices.into())]),
            ),
            (
                "buffer",
                object(vec![("type", "integer".into()), ("enum", buffers.into())]),
            ),
        ],
    )
}

/// The JSON schema of a waypoint plan of at most `max_waypoints` points inside a `size_m` arena.
pub fn waypoint_schema(size_m: [f64; 2], max_waypoints: usize) -> Value {
    let coordinate = |max: f64| {
        object(vec![
            ("type", "number".into()),
            ("minimum", 0.0.into()),
            ("maximum", max.into()),
        ])
    };
    let point = object(vec![
        ("type", "array".into()),
        (
            "prefixItems",
            vec![coordinate(size_m[0]), coordinate(size_m[1])].into(),
        ),
        ("minItems", 2.into()),
        ("maxItems", 2.into()),
    ]);
    answer_schema(
        MODE_WAYPOINTS,
        vec![(
            "waypoints",
            object(vec![
                ("type", "array".into()),
                ("items", point),
                ("minItems", 1.into()),
                ("maxItems", max_waypoints.into()),
            ]),
        )],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schema_lists_exactly_the_admissible_values_in_the_papers_order() {
        let space = DecisionSpace {
            candidates: 3,
            buffers_cells: vec![0, 20],
        };
        let schema = decision_schema(&space);
        let text = serde_json::to_string(&schema).unwrap();
        let mode = text.find("\"mode\"").unwrap();
        let index = text.find("\"selected_candidate\"").unwrap();
        let buffer = text.find("\"buffer\"").unwrap();
        assert!(mode < index && index < buffer, "{text}");
        assert_eq!(
            schema["properties"]["selected_candidate"]["enum"],
            serde_json::json!([0, 1, 2])
        );
        assert_eq!(schema["properties"]["buffer"]["enum"], serde_json::json!([0, 20]));
        assert_eq!(schema["additionalProperties"], false);
    }

    #[test]
    fn waypoint_schema_bounds_the_plan() {
        let schema = waypoint_schema([1.0, 0.8], 12);
        assert_eq!(schema["properties"]["waypoints"]["maxItems"], 12);
        assert_eq!(
            schema["properties"]["waypoints"]["items"]["prefixItems"][1]["maximum"],
            0.8
        );
    }
}
