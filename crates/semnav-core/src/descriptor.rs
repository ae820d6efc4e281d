//! Plain-language descriptions of a goal's surroundings, for a language model that cannot see the map:
//! "goal B: one long skinny obstacle (30 x 3 cm, label 'toxic spill') 4 cm away".

use crate::metrics::NearbyObstacle;
use crate::scene::{Arena, Goal};

/// Aspect ratio from which an obstacle is called "long skinny".
pub const SKINNY_ASPECT: f64 = 4.0;
/// Aspect ratio from which an obstacle is called "elongated".
pub const ELONGATED_ASPECT: f64 = 2.0;

/// A length for people: centimetres below a metre, metres with two decimals above.
pub fn format_length(m: f64) -> String {
    if m.abs() < 1.0 {
        format!("{:.0} cm", m * 100.0)
    } else {
        format!("{m:.2} m")
    }
}

fn format_size(size_m: [f64; 2]) -> String {
    let unit_cm = size_m[0] < 1.0;
    if unit_cm {
        format!("{:.0} x {:.0} cm", size_m[0] * 100.0, size_m[1] * 100.0)
    } else {
        format!("{:.2} x {:.2} m", size_m[0], size_m[1])
    }
}

fn kind_words(o: &NearbyObstacle) -> &'static str {
    match (&*o.shape, o.aspect_ratio) {
        (_, Some(a)) if a >= SKINNY_ASPECT => "long skinny",
        (_, Some(a)) if a >= ELONGATED_ASPECT => "elongated",
        ("circle", _) => "round",
        _ => "compact",
    }
}

fn describe_obstacle(o: &NearbyObstacle, article: &str) -> String {
    let mut inner = format_size(o.size_m);
    if let Some(label) = &o.label {
        inner.push_str(&format!(", label '{label}'"));
    }
    let distance = if o.distance_m <= 0.0 {
        "touching it".to_string()
    } else {
        format!("{} away", format_length(o.distance_m))
    };
    format!("{article} {} obstacle ({inner}) {distance}", kind_words(o))
}

/// Distance from `goal` to the nearest arena wall, metres.
pub fn wall_distance_m(arena: &Arena, goal: &Goal) -> f64 {
    let p = goal.position;
    p.x.min(p.y).min(arena.size_m[0] - p.x).min(arena.size_m[1] - p.y)
}

/// One sentence on what surrounds `goal`: the obstacles within `within_m` (nearest first, as given) and
/// the arena wall if it is that close.
pub fn describe_goal(goal: &Goal, near: &[NearbyObstacle], wall_m: f64, within_m: f64) -> String {
    let mut name = format!("goal {}", goal.id);
    if let Some(label) = &goal.label {
        name.push_str(&format!(" ('{label}')"));
    }
    let mut text = match near {
        [] => format!("{name}: no obstacle within {}", format_length(within_m)),
        [one] => format!("{name}: {}", describe_obstacle(one, "one")),
        many => {
            let parts: Vec<String> = many.iter().map(|o| describe_obstacle(o, "a")).collect();
            format!(
                "{name}: {} obstacles within {}: {}",
                many.len(),
                format_length(within_m),
                parts.join("; ")
            )
        }
    };
    if wall_m <= within_m {
        text.push_str(&format!("; the arena wall {} away", format_length(wall_m)));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Point2;

    fn goal() -> Goal {
        Goal {
            id: "B".into(),
            position: Point2::new(0.5, 0.5),
            label: None,
        }
    }

    #[test]
    fn skinny_obstacle_with_label() {
        let bar = NearbyObstacle {
            id: "bar".into(),
            label: Some("toxic spill".into()),
            shape: "rect".into(),
            distance_m: 0.04,
            size_m: [0.30, 0.03],
            aspect_ratio: Some(10.0),
        };
        assert_eq!(
            describe_goal(&goal(), &[bar], 0.5, 0.2),
            "goal B: one long skinny obstacle (30 x 3 cm, label 'toxic spill') 4 cm away"
        );
        assert_eq!(
            describe_goal(&goal(), &[], 0.05, 0.2),
            "goal B: no obstacle within 20 cm; the arena wall 5 cm away"
        );
    }
}
