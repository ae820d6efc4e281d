//! The things next to the goals in a person's words, for the reasoners that ask a model about them:
//! "a wasp nest", "a round obstacle 8 cm across in the lower right of the arena".

use semnav_core::geometry::Point2;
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

/// An outline in a person's words: "round", "long thin", "elongated", "square", from the shape's
/// kind (`circle`, `rect`, `polygon`) and its length over width.
pub(crate) fn outline_words(shape: &str, aspect_ratio: Option<f64>) -> &'static str {
    match (shape, aspect_ratio) {
        (_, Some(a)) if a >= semnav_core::descriptor::SKINNY_ASPECT => "long thin",
        (_, Some(a)) if a >= semnav_core::descriptor::ELONGATED_ASPECT => "elongated",
        ("circle", _) => "round",
        _ => "square",
    }
}

/// Which third of the arena's height a point is in ("upper", "middle", "lower") and which half of
/// its width ("left", "right").
pub(crate) fn row_and_column(scene: &Scene, p: Point2) -> (&'static str, &'static str) {
    let [w, h] = scene.arena.size_m;
    let row = if p.y > 0.62 * h {
        "upper"
    } else if p.y < 0.38 * h {
        "lower"
    } else {
        "middle"
    };
    let column = if p.x >= 0.5 * w { "right" } else { "left" };
    (row, column)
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
            let (row, column) = row_and_column(scene, b.min.plus(b.max).scale(0.5));
            format!(" in the {row} {column} of the arena")
        })
        .unwrap_or_default();
    let size = if o.shape == "circle" {
        format!("{:.0} cm across", o.size_m[0] * 100.0)
    } else {
        format!("{:.0} x {:.0} cm", o.size_m[0] * 100.0, o.size_m[1] * 100.0)
    };
    let outline = outline_words(&o.shape, o.aspect_ratio);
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
