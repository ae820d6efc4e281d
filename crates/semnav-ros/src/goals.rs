//! The goals message: an external perception stack or an operator sends the places the robot may be sent
//! to as JSON on a `std_msgs/String` topic (ROS has no standard message for labelled goals, and the label
//! is what the language model reasons about): `[{"id": "A", "x_m": 0.8, "y_m": 0.2, "label": "charging
//! dock"}]`, in the map frame.

use serde::{Deserialize, Serialize};

use semnav_core::geometry::Point2;
use semnav_core::scene::Goal;

/// One goal as it travels in the message.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GoalSpec {
    /// Unique among the message's goals.
    pub id: String,
    /// x in the map frame, metres.
    pub x_m: f64,
    /// y in the map frame, metres.
    pub y_m: f64,
    /// What it is, if known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

/// A goals message that cannot be used; nothing of it is taken.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("goals message: {0}")]
pub struct GoalsError(pub String);

/// The goals of a message, checked: a non-empty list, ids unique and non-empty, coordinates finite.
pub fn parse_goals(json: &str) -> Result<Vec<Goal>, GoalsError> {
    let specs: Vec<GoalSpec> = serde_json::from_str(json).map_err(|e| GoalsError(e.to_string()))?;
    if specs.is_empty() {
        return Err(GoalsError("no goals in the list".into()));
    }
    let mut goals: Vec<Goal> = Vec::with_capacity(specs.len());
    for (k, spec) in specs.into_iter().enumerate() {
        if spec.id.trim().is_empty() {
            return Err(GoalsError(format!("goal {k} has an empty id")));
        }
        if goals.iter().any(|g| g.id == spec.id) {
            return Err(GoalsError(format!("goal id {:?} appears twice", spec.id)));
        }
        if !(spec.x_m.is_finite() && spec.y_m.is_finite()) {
            return Err(GoalsError(format!(
                "goal {:?} has a non-finite position",
                spec.id
            )));
        }
        goals.push(Goal {
            id: spec.id,
            position: Point2::new(spec.x_m, spec.y_m),
            label: spec.label,
        });
    }
    Ok(goals)
}

/// The message text of `goals`.
pub fn goals_json(goals: &[Goal]) -> String {
    let specs: Vec<GoalSpec> = goals
        .iter()
        .map(|g| GoalSpec {
            id: g.id.clone(),
            x_m: g.position.x,
            y_m: g.position.y,
            label: g.label.clone(),
        })
        .collect();
    serde_json::to_string(&specs).unwrap_or_else(|_| "[]".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn goals_round_trip_through_their_message() -> Result<(), GoalsError> {
        let goals = vec![
            Goal {
                id: "A".into(),
                position: Point2::new(0.8, 0.2),
                label: Some("charging dock".into()),
            },
            Goal {
                id: "B".into(),
                position: Point2::new(0.1, 0.9),
                label: None,
            },
        ];
        assert_eq!(parse_goals(&goals_json(&goals))?, goals);
        Ok(())
    }

    #[test]
    fn bad_goal_lists_are_rejected_whole_with_the_reason() {
        let cases = [
            ("[]", "no goals"),
            (
                r#"[{"id": "A", "x_m": 1, "y_m": 1}, {"id": "A", "x_m": 2, "y_m": 2}]"#,
                "twice",
            ),
            (r#"[{"id": " ", "x_m": 1, "y_m": 1}]"#, "empty id"),
            (r#"[{"id": "A", "x": 1, "y_m": 1}]"#, "unknown field"),
            ("[{", "EOF"),
        ];
        for (json, reason) in cases {
            match parse_goals(json) {
                Ok(g) => panic!("{json} accepted as {g:?}"),
                Err(e) => assert!(e.to_string().contains(reason), "{json}: {e}"),
            }
        }
    }
}
