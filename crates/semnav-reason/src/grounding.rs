//! What the context says the scene's unlabelled things are, read without a model. A sentence that
//! picks out one obstacle by the words a person uses for its outline, its size or where it is, and
//! says what it is, names it: "The round obstacle is a hornet nest.", "the long thin one at the top
//! left is a power cable", "There is a puddle by the square obstacle.", "The hornet nest is in the
//! lower right." A goal is named the same way, through the obstacle next to it, its id or where it
//! is: "The goal next to the square obstacle is the laundry room.", "goal A is the kitchen", "the
//! upper goal is the pantry".
//!
//! The reasoners then ask about a named thing as about a labelled one. A small model links a thing's
//! name to a mission far better than it links an outline to a name given in another sentence (the
//! measurements are in `docs/reasoning.md`). A sentence counts only when its reference picks out
//! exactly one thing of the scene and that thing has no label of its own; every other sentence is
//! left to the model, in the context as it was.
//!
//! The context can also be restated as if the things had carried their labels ([`Grounding::restated`]):
//! each sentence read whole (one clause) that names an obstacle becomes "There is a hornet nest
//! here.", as a labelled scene's context says, and one that names a goal is left out (a labelled
//! goal's name is in its own question), so that no question can lean on which place the context named
//! first. The relevance reasoner asks with it only in a lab wording (it gained nothing on dev).

use semnav_core::geometry::Point2;
use semnav_core::scene::{Obstacle, Scene};

use crate::things::{article, outline_words, row_and_column};

/// The names the context gives to the scene's unlabelled obstacles and goals.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Grounding {
    /// (obstacle id, name) for each unlabelled obstacle a sentence names, in the context's order.
    pub obstacles: Vec<(String, String)>,
    /// (goal id, name) for each unlabelled goal a sentence names.
    pub goals: Vec<(String, String)>,
    /// The context's sentences, each one read whole restated (empty: none was).
    restated: Vec<String>,
}

impl Grounding {
    /// What `context` names in `scene`.
    pub fn of(scene: &Scene, context: &str) -> Grounding {
        let mut out = Grounding::default();
        let mut pieces = Vec::new();
        let mut restated_any = false;
        for (sentence, whole) in sentences(context) {
            let words = words(sentence);
            let named = read(scene, &words).and_then(|(target, name)| out.name(scene, target, name));
            // A sentence of more than one clause says more than the name: it stays as it was.
            let one_clause = !sentence.contains([',', ':', '(']) && !sentence.contains(" - ");
            match named {
                Some(restatement) if one_clause => {
                    restated_any = true;
                    pieces.extend(restatement);
                }
                _ => pieces.push(whole.to_string()),
            }
        }
        if restated_any {
            out.restated = pieces;
        }
        out
    }

    /// Record `name` for `target` if it has no label and no name yet: how the sentence that named it
    /// is restated (`Some(None)`: left out).
    fn name(&mut self, scene: &Scene, target: Target, name: String) -> Option<Option<String>> {
        match target {
            Target::Obstacle(o) if scene.obstacles[o].label.is_none() => {
                let id = &scene.obstacles[o].id;
                if self.obstacle(id).is_some() {
                    return None;
                }
                let restated = format!("There is {} {name} here.", article(&name));
                self.obstacles.push((id.clone(), name));
                Some(Some(restated))
            }
            Target::Goal(g) if scene.goals[g].label.is_none() => {
                let id = &scene.goals[g].id;
                if self.goal(id).is_some() {
                    return None;
                }
                self.goals.push((id.clone(), name));
                Some(None)
            }
            Target::Obstacle(_) | Target::Goal(_) => None,
        }
    }

    /// The context as it would read had the named things carried their names as labels: each
    /// one-clause sentence that named an obstacle restated, "There is a hornet nest here.", each that
    /// named a goal left out, the rest as it was. `None` when no sentence was restated.
    pub fn restated(&self) -> Option<String> {
        (!self.restated.is_empty()).then(|| self.restated.join(" "))
    }

    /// The name the context gives obstacle `id`.
    pub fn obstacle(&self, id: &str) -> Option<&str> {
        named(&self.obstacles, id)
    }

    /// The name the context gives goal `id`.
    pub fn goal(&self, id: &str) -> Option<&str> {
        named(&self.goals, id)
    }

    /// For a decision's record: "the context names obstacle o2 the hornet nest, goal A the wardrobe".
    pub fn summary(&self) -> Option<String> {
        let obstacles = self
            .obstacles
            .iter()
            .map(|(id, n)| format!("obstacle {id} the {n}"));
        let goals = self.goals.iter().map(|(id, n)| format!("goal {id} the {n}"));
        let all: Vec<String> = obstacles.chain(goals).collect();
        (!all.is_empty()).then(|| format!("the context names {}", all.join(", ")))
    }
}

fn named<'a>(names: &'a [(String, String)], id: &str) -> Option<&'a str> {
    names.iter().find(|(k, _)| k == id).map(|(_, n)| n.as_str())
}

/// What a sentence speaks of: an obstacle or a goal, by index into the scene's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Target {
    Obstacle(usize),
    Goal(usize),
}

/// The context's sentences (split after `.`, `!`, `?` or `;` followed by a space or the end, so
/// "0.5 m" stays whole): each without its end mark, and whole.
fn sentences(context: &str) -> Vec<(&str, &str)> {
    let mut out = Vec::new();
    let mut start = 0;
    let bytes = context.as_bytes();
    for (i, b) in bytes.iter().enumerate() {
        let ends =
            matches!(b, b'.' | b'!' | b'?' | b';') && bytes.get(i + 1).is_none_or(u8::is_ascii_whitespace);
        if ends {
            out.push((context[start..i].trim(), context[start..=i].trim()));
            start = i + 1;
        }
    }
    out.push((context[start..].trim(), context[start..].trim()));
    out.retain(|(s, _)| !s.is_empty());
    out
}

/// A sentence's words, lower case, up to its first comma, colon, parenthesis or dash (what follows is
/// another clause: "..., so keep clear"), punctuation at their ends removed.
fn words(sentence: &str) -> Vec<String> {
    let clause = sentence.split([',', ':', '(']).next().unwrap_or_default();
    let clause = clause.split(" - ").next().unwrap_or_default();
    clause
        .split_whitespace()
        .map(|w| w.trim_matches(|c: char| !c.is_alphanumeric()).to_lowercase())
        .filter(|w| !w.is_empty())
        .collect()
}

/// Words that say where a thing is relative to a reference that follows them.
const LOCATIVE: [&str; 12] = [
    "in", "at", "on", "next", "near", "by", "beside", "close", "nearest", "closest", "behind", "around",
];
/// Nouns a person calls an obstacle by when they do not know what it is.
const THING_NOUNS: [&str; 24] = [
    "obstacle",
    "obstacles",
    "object",
    "objects",
    "thing",
    "things",
    "one",
    "shape",
    "item",
    "block",
    "box",
    "disc",
    "disk",
    "circle",
    "square",
    "cylinder",
    "strip",
    "bar",
    "plank",
    "ball",
    "pole",
    "post",
    "piece",
    "blob",
];
/// Words that start a clause about a thing, not its name.
const NOT_A_NAME: [&str; 12] = [
    "where", "what", "which", "who", "not", "no", "there", "here", "it", "robot", "start", "goal",
];
/// Words after which a name stops ("a hornet nest that stings").
const NAME_ENDS: [&str; 8] = ["that", "which", "who", "so", "but", "because", "where", "and"];
/// Words between a copula and what follows it that say nothing of what the thing is.
const HEDGES: [&str; 4] = ["actually", "really", "probably", "likely"];
/// Words that start a description rather than a name ("very hot").
const DEGREES: [&str; 6] = ["very", "extremely", "quite", "too", "so", "rather"];

/// The target and name a sentence's words give, if they give one.
fn read(scene: &Scene, words: &[String]) -> Option<(Target, String)> {
    let w: Vec<&str> = words.iter().map(String::as_str).collect();
    // "There is a puddle by the square obstacle."
    if let ["there", "is" | "are" | "sits" | "lies", rest @ ..] = w.as_slice() {
        let at = rest.iter().position(|x| LOCATIVE.contains(x))?;
        let name = name_of(&rest[..at])?;
        let o = obstacle(scene, &rest[at..])?;
        return Some((Target::Obstacle(o), name));
    }
    let copula = w.iter().position(|x| matches!(*x, "is" | "are" | "was"))?;
    let (subject, mut predicate) = (&w[..copula], &w[copula + 1..]);
    while let [first, rest @ ..] = predicate {
        if !HEDGES.contains(first) {
            break;
        }
        predicate = rest;
    }
    let first = *predicate.first()?;
    if LOCATIVE.contains(&first) {
        // "The hornet nest is in the lower right": the subject is the name, the predicate the place.
        if refers_to_a_thing(subject) || subject.contains(&"goal") {
            return None;
        }
        let name = name_of(subject)?;
        return Some((Target::Obstacle(obstacle(scene, predicate)?), name));
    }
    let name = name_of(predicate)?;
    Some((target(scene, subject)?, name))
}

/// A name from a noun phrase: its article dropped, cut where a clause starts; none if it is not a
/// name ("where the dog sleeps") or too long to be one. Without an article, one word or a degree
/// word first more likely describes than names ("hot", "very sharp"): the thing is called by it
/// ("hot thing").
fn name_of(phrase: &[&str]) -> Option<String> {
    let (article, phrase) = match phrase {
        ["a" | "an" | "the" | "some", rest @ ..] => (true, rest),
        _ => (false, phrase),
    };
    let end = phrase
        .iter()
        .position(|w| NAME_ENDS.contains(w))
        .unwrap_or(phrase.len());
    let phrase = &phrase[..end];
    let first = phrase.first()?;
    if NOT_A_NAME.contains(first) || LOCATIVE.contains(first) || phrase.len() > 6 {
        return None;
    }
    let name = phrase.join(" ");
    if !article && (phrase.len() == 1 || DEGREES.contains(first)) {
        Some(format!("{name} thing"))
    } else {
        Some(name)
    }
}

/// Whether a phrase names a thing by a word for an unknown obstacle ("the round one").
fn refers_to_a_thing(phrase: &[&str]) -> bool {
    phrase.iter().any(|w| THING_NOUNS.contains(w))
}

/// The one thing a sentence's subject picks out: a goal ("the goal next to the round obstacle",
/// "goal A", "the upper goal") or an obstacle ("the round obstacle in the lower left").
fn target(scene: &Scene, subject: &[&str]) -> Option<Target> {
    if !matches!(subject.first(), Some(&("the" | "this" | "that" | "goal"))) {
        return None;
    }
    match subject.iter().position(|w| *w == "goal") {
        Some(at) if !subject[..at].iter().any(|w| THING_NOUNS.contains(w)) => {
            let after = &subject[at + 1..];
            if let Some(g) = after.first().and_then(|id| goal_by_id(scene, id)) {
                return Some(Target::Goal(g));
            }
            if after.first().is_some_and(|w| LOCATIVE.contains(w)) && refers_to_a_thing(after) {
                let o = obstacle(scene, after)?;
                return nearest_goal(scene, &scene.obstacles[o]).map(Target::Goal);
            }
            goal_by_place(scene, subject).map(Target::Goal)
        }
        _ if refers_to_a_thing(subject) => obstacle(scene, subject).map(Target::Obstacle),
        _ => None,
    }
}

fn goal_by_id(scene: &Scene, word: &str) -> Option<usize> {
    scene.goals.iter().position(|g| g.id.to_lowercase() == word)
}

/// The goal nearest to an obstacle.
fn nearest_goal(scene: &Scene, o: &Obstacle) -> Option<usize> {
    (0..scene.goals.len()).min_by(|&a, &b| {
        let da = o.shape.distance_to_point(scene.goals[a].position);
        let db = o.shape.distance_to_point(scene.goals[b].position);
        da.total_cmp(&db)
    })
}

/// What a reference says of a thing's outline, size and place.
#[derive(Debug, Default, PartialEq)]
struct Description<'a> {
    outline: Option<&'static str>,
    row: Option<&'static str>,
    column: Option<&'static str>,
    /// +1 the biggest, -1 the smallest.
    size: i8,
    /// The goal it is next to, by id ("the obstacle by goal B").
    goal: Option<&'a str>,
}

/// Every word of a reference that says what a thing looks like or where it is.
fn describe<'a>(words: &[&'a str]) -> Description<'a> {
    let mut d = Description::default();
    for (i, &w) in words.iter().enumerate() {
        let next = words.get(i + 1).copied();
        match w {
            "round" | "circular" | "circle" | "disc" | "disk" | "ball" | "cylinder" | "cylindrical"
            | "rounded" | "oval" | "ring" => d.outline = Some("round"),
            "square" | "squarish" | "box" | "boxy" | "cube" | "block" | "blocky" | "compact" => {
                d.outline = Some("square");
            }
            "long" | "thin" | "narrow" | "elongated" | "strip" | "bar" | "plank" | "stick" | "pole"
            | "slim" | "skinny" | "line" | "rail" | "beam" => d.outline = Some("long"),
            "upper" | "top" | "north" => d.row = Some("upper"),
            "lower" | "bottom" | "south" => d.row = Some("lower"),
            "middle" | "centre" | "center" | "central" => d.row = Some("middle"),
            "left" | "west" => d.column = Some("left"),
            // "right next to" says how close, not which side.
            "right" if !next.is_some_and(|n| LOCATIVE.contains(&n)) => d.column = Some("right"),
            "east" => d.column = Some("right"),
            "big" | "bigger" | "biggest" | "large" | "larger" | "largest" | "huge" => d.size = 1,
            "small" | "smaller" | "smallest" | "little" | "tiny" => d.size = -1,
            "goal" => d.goal = next,
            _ => {}
        }
    }
    d
}

/// Where `p` is, by rows and columns as [`crate::things`] words them, or by halves (`loose`): a
/// person's "upper" may be a little lower than the arena's upper third.
fn place_matches(scene: &Scene, p: Point2, d: &Description, loose: bool) -> bool {
    let (row, column) = row_and_column(scene, p);
    let [_, h] = scene.arena.size_m;
    let row_ok = match (d.row, loose) {
        (None, _) => true,
        (Some(r), false) => r == row,
        (Some("upper"), true) => p.y >= 0.5 * h,
        (Some("lower"), true) => p.y < 0.5 * h,
        (Some(_), true) => (0.25 * h..=0.75 * h).contains(&p.y),
    };
    row_ok && d.column.is_none_or(|c| c == column)
}

fn centre(o: &Obstacle) -> Point2 {
    let b = o.shape.aabb();
    b.min.plus(b.max).scale(0.5)
}

fn outline_class(o: &Obstacle) -> &'static str {
    let [length, width] = o.shape.extent_m();
    match outline_words(o.shape.kind(), (width > 0.0).then(|| length / width)) {
        "long thin" | "elongated" => "long",
        other => other,
    }
}

/// The one obstacle a reference picks out, if exactly one fits it (with no descriptive word: the
/// scene's only obstacle).
fn obstacle(scene: &Scene, words: &[&str]) -> Option<usize> {
    let d = describe(words);
    let fits = |loose: bool| -> Vec<usize> {
        (0..scene.obstacles.len())
            .filter(|&k| {
                let o = &scene.obstacles[k];
                d.outline.is_none_or(|c| c == outline_class(o)) && place_matches(scene, centre(o), &d, loose)
            })
            .collect()
    };
    let mut found = fits(false);
    if found.is_empty() {
        found = fits(true);
    }
    if let Some(id) = d.goal {
        found = next_to_goal(scene, &found, goal_by_id(scene, id)?)?;
    }
    if found.len() > 1 && d.size != 0 {
        let area = |k: usize| {
            let [a, b] = scene.obstacles[k].shape.extent_m();
            a * b * f64::from(d.size)
        };
        found.sort_by(|&a, &b| area(b).total_cmp(&area(a)));
        found.truncate(1);
    }
    match found.as_slice() {
        [only] => Some(*only),
        _ => None,
    }
}

/// Of `found`, the obstacle next to goal `g`: the nearest to it, if the next nearest is at least half
/// as far again.
fn next_to_goal(scene: &Scene, found: &[usize], g: usize) -> Option<Vec<usize>> {
    let at = scene.goals[g].position;
    let mut by_distance: Vec<(f64, usize)> = found
        .iter()
        .map(|&k| (scene.obstacles[k].shape.distance_to_point(at), k))
        .collect();
    by_distance.sort_by(|a, b| a.0.total_cmp(&b.0));
    match by_distance.as_slice() {
        [] => None,
        [(_, k)] => Some(vec![*k]),
        [(d1, k), (d2, _), ..] => (*d2 >= 1.5 * d1.max(0.01)).then(|| vec![*k]),
    }
}

/// The one goal a reference picks out by where it is ("the upper goal", "the goal on the left").
fn goal_by_place(scene: &Scene, words: &[&str]) -> Option<usize> {
    let d = describe(words);
    if d.row.is_none() && d.column.is_none() {
        return None;
    }
    let fits = |loose: bool| -> Vec<usize> {
        (0..scene.goals.len())
            .filter(|&g| place_matches(scene, scene.goals[g].position, &d, loose))
            .collect()
    };
    let mut found = fits(false);
    if found.is_empty() {
        found = fits(true);
    }
    match found.as_slice() {
        [only] => Some(*only),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use semnav_core::scenario::{parse, ParseOptions};

    /// Goals A (upper right) and B (lower right); next to A a round obstacle, next to B a long thin
    /// one, an 8 cm square in the lower left, and a labelled 10 cm square in the middle left.
    fn scene() -> Scene {
        let yaml = "
version: 1
arena: {size_m: [1.0, 1.0], resolution_m: 0.01}
robot: {pose: [0.1, 0.5, 0.0], footprint: {circle: {radius_m: 0.06}}}
obstacles:
  - {id: o1, circle: {center: [0.86, 0.75], radius_m: 0.04}}
  - {id: o2, rect: {center: [0.86, 0.25], size: [0.30, 0.03], angle_rad: 1.5}}
  - {id: o3, rect: {center: [0.30, 0.20], size: [0.08, 0.08], angle_rad: 0.0}}
  - {id: o4, rect: {center: [0.30, 0.50], size: [0.10, 0.10], angle_rad: 0.0}, label: shoe box}
goals:
  - {id: A, position: [0.75, 0.75]}
  - {id: B, position: [0.75, 0.25]}
mission:
  - instruction: Go.
";
        parse(yaml, "test.yaml", "test", &ParseOptions::default())
            .unwrap()
            .scene
    }

    /// (id, name) pairs.
    type Names = Vec<(&'static str, String)>;

    /// What `context` names in the test scene: its obstacles, its goals.
    fn names(context: &str) -> (Names, Names) {
        let g = Grounding::of(&scene(), context);
        let ids = ["o1", "o2", "o3", "o4", "A", "B"];
        let pick = |v: &[(String, String)]| {
            v.iter()
                .map(|(id, n)| (*ids.iter().find(|k| *k == id).unwrap(), n.clone()))
                .collect::<Vec<_>>()
        };
        (pick(&g.obstacles), pick(&g.goals))
    }

    fn one(id: &'static str, name: &str) -> Names {
        vec![(id, name.to_string())]
    }

    /// Each context names the one thing `id` (an obstacle's `o...` or a goal's) `name`.
    fn each_names_one(cases: &[(&str, &'static str, &str)]) {
        for &(context, id, name) in cases {
            let expected = if id.starts_with('o') {
                (one(id, name), vec![])
            } else {
                (vec![], one(id, name))
            };
            assert_eq!(names(context), expected, "{context}");
        }
    }

    #[test]
    fn an_obstacle_is_named_by_its_outline_or_its_place() {
        each_names_one(&[
            (
                "The round obstacle is a hornet nest. Wasps sting.",
                "o1",
                "hornet nest",
            ),
            ("the long thin one is a power cable", "o2", "power cable"),
            (
                "The obstacle in the lower right of the arena is an open drain.",
                "o2",
                "open drain",
            ),
            (
                "The thing at the bottom left is actually a sleeping cat, so be quiet.",
                "o3",
                "sleeping cat",
            ),
            (
                "The square obstacle at the bottom is a tray of broken glass.",
                "o3",
                "tray of broken glass",
            ),
            (
                "The obstacle right next to goal A is a candle that burns.",
                "o1",
                "candle",
            ),
            ("There is a puddle by the narrow strip.", "o2", "puddle"),
            ("The hot iron is in the upper right.", "o1", "hot iron"),
            ("The circular thing is hot.", "o1", "hot thing"),
        ]);
    }

    #[test]
    fn a_goal_is_named_by_the_obstacle_next_to_it_its_id_or_its_place() {
        each_names_one(&[
            (
                "The goal next to the round obstacle is the wardrobe.",
                "A",
                "wardrobe",
            ),
            (
                "The goal next to the obstacle in the lower right of the arena is the laundry room.",
                "B",
                "laundry room",
            ),
            ("Goal B is the kitchen.", "B", "kitchen"),
            ("The upper goal is the pantry.", "A", "pantry"),
        ]);
    }

    #[test]
    fn what_picks_out_no_one_thing_or_names_nothing_is_left_alone() {
        for context in [
            // Two square obstacles (o3 and the labelled o4), none on the right.
            "The square obstacle is a wasp nest.",
            "The square obstacle on the right is a wasp nest.",
            // Not a reference to an obstacle, or not a name.
            "There is a wasp nest here. Wasps sting.",
            "The floor is wet.",
            "The round obstacle is next to goal A.",
            "The robot is in the middle left.",
            "It is a hornet nest.",
            // A labelled obstacle keeps its label.
            "The obstacle in the middle left is a bomb.",
        ] {
            assert_eq!(names(context), (vec![], vec![]), "{context}");
        }
    }

    #[test]
    fn a_size_word_chooses_among_the_things_that_fit_and_the_first_name_stands() {
        assert_eq!(
            names("The small obstacle on the left is a bee. The big one on the left is a bear."),
            (one("o3", "bee"), vec![]),
            "the bigger left square is labelled: it keeps its label"
        );
        assert_eq!(
            names("The round obstacle is a candle. The round obstacle is a cake."),
            (one("o1", "candle"), vec![])
        );
    }

    #[test]
    fn sentences_split_at_their_ends_not_inside_numbers() {
        let split = sentences("Keep 0.5 m away. Go! Why? Now; then");
        assert_eq!(
            split.iter().map(|s| s.0).collect::<Vec<_>>(),
            ["Keep 0.5 m away", "Go", "Why", "Now", "then"]
        );
        assert_eq!(split[1].1, "Go!");
        let g = Grounding::of(&scene(), "The round obstacle is a candle. Goal B is the kitchen.");
        assert_eq!(
            g.summary().unwrap(),
            "the context names obstacle o1 the candle, goal B the kitchen"
        );
        assert_eq!(Grounding::default().summary(), None);
    }

    #[test]
    fn the_context_is_restated_as_if_the_named_things_were_labelled() {
        let g = Grounding::of(
            &scene(),
            "The round obstacle is a candle. Candles are hot! Goal B is the kitchen. The square \
             obstacle is a box, probably empty.",
        );
        // The candle's sentence restated, the kitchen's left out, the two-clause one kept.
        assert_eq!(
            g.restated().unwrap(),
            "There is a candle here. Candles are hot! The square obstacle is a box, probably empty."
        );
        assert_eq!(Grounding::of(&scene(), "Candles are hot.").restated(), None);
    }
}
