//! The things next to the goals in a person's words, for the reasoners that ask a model about them:
//! "a wasp nest", "a round obstacle 8 cm across in the lower right of the arena".

use semnav_core::metrics::NearbyObstacle;
use semnav_core::scene::Scene;

/// How a labelled obstacle is put in words (an unlabelled one is always described by its outline,
/// its size and where it is: a context may name it by any of them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LabelledWords {
    /// Say where in the arena a labelled obstacle is.
    pub place: bool,
    /// Say its outline and size too ("a broken glass, a square obstacle 8 x 8 cm").
    pub shape: bool,
}

/// "a" or "an" before `word`.
pub(crate) fn article(word: &str) -> &'static str {
    match word.trim_start().chars().next().map(|c| c.to_ascii_lowercase()) {
        Some('a' | 'e' | 'i' | 'o' | 'u') => "an",
        _ => "a",
    }
}

/// An obstacle's outline in a person's words: "round", "long thin", "elongated", "square".
fn outline_words(o: &NearbyObstacle) -> &'static str {
    match (o.shape, o.aspect_ratio) {
        (_, Some(a)) if a >= semnav_core::descriptor::SKINNY_ASPECT => "long thin",
        (_, Some(a)) if a >= semnav_core::descriptor::ELONGATED_ASPECT => "elongated",
        ("circle", _) => "round",
        _ => "square",
    }
}

/// Where in the arena a point is: "upper right", "middle left".
fn place_words(scene: &Scene, x_m: f64, y_m: f64) -> String {
    let [w, h] = scene.arena.size_m;
    let row = if y_m > 0.62 * h {
        "upper"
    } else if y_m < 0.38 * h {
        "lower"
    } else {
        "middle"
    };
    let column = if x_m >= 0.5 * w { "right" } else { "left" };
    format!("{row} {column}")
}

/// An obstacle as a question introduces it, and what a question naming it calls it: its label if it
/// has one, its outline and size if it has none (or `labelled.shape`), and where it is (for a
/// labelled one only if `labelled.place`).
/// ("a wasp nest in the upper right of the arena", "the wasp nest"; "a round obstacle 8 cm across in
/// the lower right of the arena", "the round obstacle").
pub(crate) fn obstacle_words(scene: &Scene, o: &NearbyObstacle, labelled: LabelledWords) -> (String, String) {
    let place = scene
        .obstacle(&o.id)
        .filter(|_| o.label.is_none() || labelled.place)
        .map(|ob| {
            let b = ob.shape.aabb();
            let c = (b.min.plus(b.max)).scale(0.5);
            format!(" in the {} of the arena", place_words(scene, c.x, c.y))
        })
        .unwrap_or_default();
    let size = if o.shape == "circle" {
        format!("{:.0} cm across", o.size_m[0] * 100.0)
    } else {
        format!("{:.0} x {:.0} cm", o.size_m[0] * 100.0, o.size_m[1] * 100.0)
    };
    let outline = outline_words(o);
    let shaped = format!("{} {outline} obstacle {size}", article(outline));
    match &o.label {
        Some(label) if labelled.shape => (
            format!("{} {label}, {shaped}{place}", article(label)),
            format!("the {label}"),
        ),
        Some(label) => (
            format!("{} {label}{place}", article(label)),
            format!("the {label}"),
        ),
        None => (format!("{shaped}{place}"), format!("the {outline} obstacle")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn articles() {
        assert_eq!(article("wasp nest"), "a");
        assert_eq!(article("open flame"), "an");
    }
}
