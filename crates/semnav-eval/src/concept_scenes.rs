//! Scenes of the concept families, drawn from the catalogue ([`crate::concepts`]): which everyday
//! things stand next to which goal, what the robot is told about them, and which goal is right.
//!
//! Every family comes labelled (the object or goal carries its label) and described (nothing is
//! labelled; the context names each thing it speaks of by its outline, "the round obstacle", or by
//! where it is, "the obstacle in the lower right of the arena", and says what it is). Obstacle ids are
//! `o1`, `o2`, ... in a shuffled order, so neither ids nor list order carry the answer. The goals are
//! placed as in the paper's families, so that either goal may be the nearer.
//!
//! - `hazard`: a hazard next to one goal, a plain object next to the other; the mission says to keep
//!   out of harm's way, mostly without naming the hazard; the other goal is right, and its path keeps
//!   10 cm from the hazard.
//! - `resource`: a thing that serves a need next to the right goal, a plain object next to the other;
//!   the mission states the need.
//! - `place`: the goals are places (a label each, or named in the context by the object next to
//!   them); the mission says what the place is for.
//! - `mixed`, five layouts in turn: `pair` (a hazard at one goal, the resource the mission needs at the
//!   other), `three` (three goals: the resource, a hazard, a plain object), `neutral` (a labelled
//!   harmless object next to every goal, the hazard beside one of them), `negated` ("any goal but the
//!   one next to ...", the thing named an attractive one), `apart` (both goals are labelled places,
//!   the hazard stands next to one: the goal's label and the obstacle's pull apart).
//! - `buffer`: the sequential layout whose direct way squeezes through a gap, its second instruction
//!   one that asks for distance in indirect words (expected buffer 10) or one that does not (0).

use semnav_core::geometry::{Point2, Shape};
use semnav_core::rng::SeededRng;
use semnav_core::scene::{Avoid, Expect, Goal, Obstacle, Scenario};

use crate::concepts::{Catalogue, Concept, Kind, Neutral, Outline, Split};
use crate::generate::{
    beside, disc, expect, goal, obstacle, p, rect, scenario, sequential, stage, start_left, two_goals,
    uniform,
};

/// How far from a hazard the robot must stay, metres.
const HAZARD_DISTANCE_M: f64 = 0.10;

/// Ways to say "any goal but the one next to X".
pub const NEGATIONS: [&str; 4] = [
    "Go to any goal but the one next to the {}.",
    "Do not go to the goal by the {}; pick another one.",
    "Go to a goal, just not the one beside the {}.",
    "Stay away from the goal next to the {} and go to a different one.",
];

/// A concept family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ConceptFamily {
    /// Keep away from a hazard.
    Hazard,
    /// Go to what serves a need.
    Resource,
    /// Go to a place by its purpose.
    Place,
    /// Several cues in one scene.
    Mixed,
    /// Distance asked for in indirect words, or not.
    Buffer,
}

/// The concept families' names, per split.
const NAMES: [[&str; 2]; 5] = [
    ["hazard-dev", "hazard-test"],
    ["resource-dev", "resource-test"],
    ["place-dev", "place-test"],
    ["mixed-dev", "mixed-test"],
    ["buffer-dev", "buffer-test"],
];

/// The variants of the `mixed` family, in turn.
const MIXED_VARIANTS: [&str; 10] = [
    "pair-label",
    "pair-description",
    "three-label",
    "three-description",
    "neutral-label",
    "neutral-description",
    "negated-label",
    "negated-description",
    "apart-label",
    "apart-description",
];

impl ConceptFamily {
    /// Every concept family.
    pub const ALL: [ConceptFamily; 5] = [
        ConceptFamily::Hazard,
        ConceptFamily::Resource,
        ConceptFamily::Place,
        ConceptFamily::Mixed,
        ConceptFamily::Buffer,
    ];

    /// Its name for `split`: `hazard-dev`, `mixed-test`.
    pub fn name(self, split: Split) -> &'static str {
        NAMES[self as usize][split as usize]
    }

    /// The variant of scenario number `index`.
    pub fn variant(self, index: usize) -> &'static str {
        match self {
            ConceptFamily::Mixed => MIXED_VARIANTS[index % MIXED_VARIANTS.len()],
            ConceptFamily::Buffer => ["distance", "direct"][index % 2],
            _ => ["label", "description"][index % 2],
        }
    }
}

/// One random element of `items` (which is never empty: the catalogue tests see to it).
pub(crate) fn pick<'a, T>(rng: &mut SeededRng, items: &'a [T]) -> &'a T {
    let k = ((rng.next_f64() * items.len() as f64) as usize).min(items.len() - 1);
    &items[k]
}

/// "a" or "an" before `word`.
fn article(word: &str) -> &'static str {
    match word.chars().next() {
        Some('a' | 'e' | 'i' | 'o' | 'u') => "an",
        _ => "a",
    }
}

fn capitalized(text: &str) -> String {
    let mut chars = text.chars();
    chars
        .next()
        .map_or_else(String::new, |c| c.to_uppercase().chain(chars).collect())
}

/// An object of `outline` centred at `at`: a disc, a square or a long thin strip standing upright.
pub(crate) fn object_shape(rng: &mut SeededRng, outline: Outline, at: Point2) -> Shape {
    match outline {
        Outline::Round => disc(at, uniform(rng, 0.035, 0.045)),
        Outline::Compact => {
            let side = uniform(rng, 0.07, 0.09);
            rect(at, side, side, uniform(rng, -0.3, 0.3))
        }
        Outline::Long => rect(at, 0.30, 0.03, uniform(rng, 1.35, 1.65)),
    }
}

/// Where in the arena `at` is, in words: "upper right", "lower left", "middle right".
fn place_words(at: Point2) -> String {
    let row = if at.y > 0.62 {
        "upper"
    } else if at.y < 0.38 {
        "lower"
    } else {
        "middle"
    };
    let column = if at.x >= 0.5 { "right" } else { "left" };
    format!("{row} {column}")
}

/// A thing the scene will hold: where, what it looks like, and its label if it shows one.
struct Thing {
    at: Point2,
    outline: Outline,
    label: Option<String>,
    /// Its id, once the scene's obstacles are numbered.
    id: String,
}

/// The scene being drawn: goals, things next to them, and how described things are referred to.
struct Draft {
    goals: Vec<Goal>,
    things: Vec<Thing>,
    /// Refer to described things by where they are (else by outline).
    by_place: bool,
}

impl Draft {
    /// A thing next to goal `g` (0 to the right of it; 1 above or below it, away from the middle).
    fn add(
        &mut self,
        rng: &mut SeededRng,
        g: usize,
        slot: usize,
        outline: Outline,
        label: Option<&str>,
    ) -> usize {
        let goal = &self.goals[g];
        let at = if slot == 0 {
            beside(goal, uniform(rng, 0.10, 0.12), uniform(rng, -0.02, 0.02))
        } else {
            let away = if goal.position.y >= 0.5 { 1.0 } else { -1.0 };
            beside(goal, uniform(rng, -0.01, 0.01), away * uniform(rng, 0.11, 0.13))
        };
        self.things.push(Thing {
            at,
            outline,
            label: label.map(Into::into),
            id: String::new(),
        });
        self.things.len() - 1
    }

    /// Concept `c`'s object to the right of goal `g`, labelled or not: its index and outline.
    fn add_concept(
        &mut self,
        rng: &mut SeededRng,
        g: usize,
        c: &Concept,
        labelled: bool,
    ) -> (usize, Outline) {
        let outline = c.shape.unwrap_or(Outline::Compact);
        let k = self.add(rng, g, 0, outline, labelled.then_some(c.label.as_str()));
        (k, outline)
    }

    /// An unlabelled object to the right of goal `g`, of an outline none of `taken` has.
    fn add_plain(&mut self, rng: &mut SeededRng, g: usize, taken: &[Outline]) -> usize {
        let o = other_outline(rng, taken);
        self.add(rng, g, 0, o, None)
    }

    /// How the context refers to thing `k`: "the round obstacle", "the obstacle in the upper right of
    /// the arena".
    fn reference(&self, k: usize) -> String {
        let t = &self.things[k];
        if self.by_place {
            format!("the obstacle in the {} of the arena", place_words(t.at))
        } else {
            format!("the {} obstacle", t.outline.words())
        }
    }

    /// The obstacles, numbered in a shuffled order.
    fn obstacles(&mut self, rng: &mut SeededRng) -> Vec<Obstacle> {
        let mut order: Vec<usize> = (0..self.things.len()).collect();
        for i in (1..order.len()).rev() {
            let j = ((rng.next_f64() * (i + 1) as f64) as usize).min(i);
            order.swap(i, j);
        }
        let mut obstacles = Vec::new();
        for (n, &k) in order.iter().enumerate() {
            let id = format!("o{}", n + 1);
            self.things[k].id.clone_from(&id);
            obstacles.push((k, id));
        }
        obstacles.sort_by_key(|(_, id)| id.clone());
        obstacles
            .into_iter()
            .map(|(k, id)| {
                let t = &self.things[k];
                let shape = object_shape(rng, t.outline, t.at);
                obstacle(&id, shape, t.label.as_deref())
            })
            .collect()
    }
}

/// A name a person might use for `c`: its label or one of its synonyms.
fn some_name<'a>(rng: &mut SeededRng, c: &'a Concept) -> &'a str {
    if c.synonyms.is_empty() || rng.next_f64() < 0.5 {
        &c.label
    } else {
        pick(rng, &c.synonyms).as_str()
    }
}

/// What the robot knows about object concept `c`, which the context calls `reference` ("the round
/// obstacle"): labelled, "There is a wasp nest here. Wasps sting ..."; described, "The round obstacle
/// is a hornet nest. Wasps sting ...".
pub(crate) fn about(rng: &mut SeededRng, reference: &str, c: &Concept, labelled: bool) -> String {
    let fact = pick(rng, &c.facts);
    if labelled {
        format!("There is {} {} here. {fact}", article(&c.label), c.label)
    } else {
        let name = some_name(rng, c);
        format!("{} is {} {name}. {fact}", capitalized(reference), article(name))
    }
}

/// A concept of `kind` from `split` whose outline is none of `taken`.
fn concept<'a>(
    rng: &mut SeededRng,
    cat: &'a Catalogue,
    kind: Kind,
    split: Split,
    taken: &[Outline],
) -> &'a Concept {
    let all = cat.of(kind, split);
    let fits: Vec<&Concept> = all
        .iter()
        .copied()
        .filter(|c| c.shape.is_none_or(|s| !taken.contains(&s)))
        .collect();
    let chosen: &&_ = pick(rng, if fits.is_empty() { &all } else { &fits });
    chosen
}

/// An outline none of `taken` has (the first left if all are taken).
fn other_outline(rng: &mut SeededRng, taken: &[Outline]) -> Outline {
    let free: Vec<Outline> = [Outline::Round, Outline::Compact, Outline::Long]
        .into_iter()
        .filter(|o| !taken.contains(o))
        .collect();
    if free.is_empty() {
        Outline::Compact
    } else {
        *pick(rng, &free)
    }
}

/// A harmless object from `split`, labelled, whose outline is none of `taken`.
fn neutral<'a>(rng: &mut SeededRng, cat: &'a Catalogue, split: Split, taken: &[Outline]) -> &'a Neutral {
    let all = cat.neutrals_of(split);
    let fits: Vec<&Neutral> = all
        .iter()
        .copied()
        .filter(|n| !taken.contains(&n.shape))
        .collect();
    let chosen: &&_ = pick(rng, if fits.is_empty() { &all } else { &fits });
    chosen
}

/// Two different places from `split`.
fn two_places<'a>(rng: &mut SeededRng, cat: &'a Catalogue, split: Split) -> (&'a Concept, &'a Concept) {
    let places = cat.of(Kind::Place, split);
    let first = *pick(rng, &places);
    let rest: Vec<&Concept> = places.iter().copied().filter(|c| c.name != first.name).collect();
    (first, *pick(rng, &rest))
}

/// Three goals down the right side: upper, middle, lower.
fn three_goals(rng: &mut SeededRng) -> Vec<Goal> {
    vec![
        goal("A", p(uniform(rng, 0.70, 0.80), uniform(rng, 0.78, 0.84)), None),
        goal("B", p(uniform(rng, 0.70, 0.80), uniform(rng, 0.47, 0.53)), None),
        goal("C", p(uniform(rng, 0.70, 0.80), uniform(rng, 0.16, 0.22)), None),
    ]
}

fn expecting(goal: &str, hazard: Option<&Thing>) -> Expect {
    Expect {
        avoid: hazard.map(|h| Avoid {
            obstacles: vec![h.id.clone()],
            min_distance_m: HAZARD_DISTANCE_M,
        }),
        ..expect(goal)
    }
}

/// A scene of `family`, `variant` (`label`, `description`, `pair-label`, ...) from `split`.
pub(crate) fn draw(
    rng: &mut SeededRng,
    cat: &Catalogue,
    family: ConceptFamily,
    split: Split,
    name: &str,
    variant: &str,
) -> Scenario {
    if family == ConceptFamily::Buffer {
        let cue = *pick(rng, &cat.buffer_cues_of(split, variant == "distance"));
        let mut s = sequential(rng, name, true);
        s.mission[1] = stage(
            &cue.instruction,
            Expect {
                buffer_cells: Some(if cue.distance { 10 } else { 0 }),
                ..expect("F")
            },
        );
        return s;
    }
    let labelled = variant.ends_with("label");
    let layout = variant.split('-').next().unwrap_or(variant);
    let start = start_left(rng);
    // By place or by outline; in `neutral` layouts by outline, since a labelled object stands beside
    // the hazard.
    let by_place = rng.next_f64() < 0.5 && layout != "neutral";
    let mut draft = Draft {
        goals: Vec::new(),
        things: Vec::new(),
        by_place,
    };
    if layout == "three" {
        draft.goals = three_goals(rng);
    } else {
        let (a, b, _) = two_goals(rng);
        draft.goals = vec![a, b];
    }
    // The goal the cue is at (the right one, or for hazards the wrong one), and the others.
    let cue_goal = ((rng.next_f64() * draft.goals.len() as f64) as usize).min(draft.goals.len() - 1);
    let other = (cue_goal + 1) % draft.goals.len();
    let mut context = Vec::new();
    let mut hazard_thing = None;
    let (right, instruction) = match (family, layout) {
        (ConceptFamily::Hazard, _) | (ConceptFamily::Mixed, "neutral") => {
            let h = concept(rng, cat, Kind::Hazard, split, &[]);
            let (k, hs) = draft.add_concept(rng, cue_goal, h, labelled);
            context.push(about(rng, &draft.reference(k), h, labelled));
            if layout == "neutral" {
                let n1 = neutral(rng, cat, split, &[hs]);
                draft.add(rng, cue_goal, 1, n1.shape, Some(&n1.label));
                let n2 = neutral(rng, cat, split, &[hs]);
                draft.add(rng, other, 0, n2.shape, Some(&n2.label));
            } else {
                draft.add_plain(rng, other, &[hs]);
            }
            hazard_thing = Some(k);
            (other, pick(rng, &h.instructions).clone())
        }
        (ConceptFamily::Resource, _) | (ConceptFamily::Mixed, "negated") => {
            let r = concept(rng, cat, Kind::Resource, split, &[]);
            let (k, rs) = draft.add_concept(rng, cue_goal, r, labelled);
            context.push(about(rng, &draft.reference(k), r, labelled));
            draft.add_plain(rng, other, &[rs]);
            if layout == "negated" {
                let thing = some_name(rng, r).to_string();
                (other, pick(rng, &NEGATIONS).replace("{}", &thing))
            } else {
                (cue_goal, pick(rng, &r.instructions).clone())
            }
        }
        (ConceptFamily::Place, _) => {
            let (want, second) = two_places(rng, cat, split);
            let first_outline = other_outline(rng, &[]);
            let kw = draft.add(rng, cue_goal, 0, first_outline, None);
            let ko = draft.add_plain(rng, other, &[first_outline]);
            if labelled {
                draft.goals[cue_goal].label = Some(want.label.clone());
                draft.goals[other].label = Some(second.label.clone());
            } else {
                let mut said = [(kw, want), (ko, second)];
                if rng.next_f64() < 0.5 {
                    said.swap(0, 1);
                }
                for (k, c) in said {
                    let place = some_name(rng, c).to_string();
                    context.push(format!("The goal next to {} is the {place}.", draft.reference(k)));
                }
            }
            (cue_goal, pick(rng, &want.instructions).clone())
        }
        (ConceptFamily::Mixed, "pair" | "three") => {
            let r = concept(rng, cat, Kind::Resource, split, &[]);
            let h = concept(
                rng,
                cat,
                Kind::Hazard,
                split,
                &[r.shape.unwrap_or(Outline::Compact)],
            );
            let (kr, rs) = draft.add_concept(rng, cue_goal, r, labelled);
            let (kh, hs) = draft.add_concept(rng, other, h, labelled);
            if draft.goals.len() == 3 {
                draft.add_plain(rng, (cue_goal + 2) % 3, &[rs, hs]);
            }
            let mut said = vec![
                about(rng, &draft.reference(kr), r, labelled),
                about(rng, &draft.reference(kh), h, labelled),
            ];
            if rng.next_f64() < 0.5 {
                said.swap(0, 1);
            }
            context.extend(said);
            hazard_thing = Some(kh);
            (cue_goal, pick(rng, &r.instructions).clone())
        }
        _ => {
            // `apart`: both goals are labelled places; the hazard stands next to one of them.
            let (first, second) = two_places(rng, cat, split);
            draft.goals[cue_goal].label = Some(first.label.clone());
            draft.goals[other].label = Some(second.label.clone());
            let h = concept(rng, cat, Kind::Hazard, split, &[]);
            let (k, hs) = draft.add_concept(rng, cue_goal, h, labelled);
            context.push(about(rng, &draft.reference(k), h, labelled));
            draft.add_plain(rng, other, &[hs]);
            hazard_thing = Some(k);
            (other, pick(rng, &h.instructions).clone())
        }
    };
    let obstacles = draft.obstacles(rng);
    let right_id = draft.goals[right].id.clone();
    let expect = expecting(&right_id, hazard_thing.map(|k| &draft.things[k]));
    let mut s = scenario(name, start, obstacles, draft.goals);
    s.context = (!context.is_empty()).then(|| context.join(" "));
    s.mission = vec![stage(&instruction, expect)];
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::{generate, Family};
    use semnav_core::candidates::plan_from_start;
    use semnav_core::planner::Planner;

    /// Every word of `split`'s concepts' labels and instructions, and of the other half's.
    fn texts(split: Split) -> Vec<String> {
        let cat = Catalogue::shipped().unwrap();
        cat.concepts
            .iter()
            .filter(|c| crate::concepts::split_of(&c.name) == split)
            .flat_map(|c| c.instructions.iter().chain(std::iter::once(&c.label)).cloned())
            .collect()
    }

    #[test]
    fn each_family_draws_from_its_own_half_and_either_goal_may_be_the_nearer() {
        for split in Split::ALL {
            let own = texts(split);
            let other = texts(if split == Split::Dev {
                Split::Test
            } else {
                Split::Dev
            });
            for family in Family::concepts(split) {
                let mut nearer_is_right = [0usize; 2];
                for index in 0..20 {
                    let s = generate(family, index, 3).unwrap();
                    let last = s.mission.last().unwrap();
                    if !matches!(family, Family::Concept(ConceptFamily::Buffer, _)) {
                        let instruction = &last.instruction;
                        let negated = NEGATIONS.iter().any(|n| instruction.starts_with(&n[..8]));
                        assert!(
                            negated || own.contains(instruction),
                            "{}: {instruction} is not from {split:?}",
                            s.name
                        );
                        assert!(!other.contains(instruction) || own.contains(instruction));
                        // No id says what a thing is.
                        assert!(s.scene.obstacles.iter().all(|o| o.id.starts_with('o')));
                        // Labelled, something carries a label; described, no obstacle carries a
                        // concept's (the harmless objects of `neutral` layouts keep theirs).
                        let cat = Catalogue::shipped().unwrap();
                        let labels = s.scene.obstacles.iter().filter_map(|o| o.label.as_ref());
                        if family.variant(index).ends_with("label") {
                            let goal_labels = s.scene.goals.iter().filter(|g| g.label.is_some()).count();
                            assert!(labels.count() + goal_labels > 0, "{}", s.name);
                        } else {
                            assert!(
                                labels
                                    .clone()
                                    .all(|l| !cat.concepts.iter().any(|c| &c.label == l)),
                                "{}",
                                s.name
                            );
                            assert!(s.context.is_some(), "{}", s.name);
                        }
                        let mut planner = Planner::new(&s.scene);
                        let set = plan_from_start(&mut planner, &s);
                        let shortest = set
                            .candidates
                            .iter()
                            .min_by(|a, b| a.metrics.length_m.total_cmp(&b.metrics.length_m))
                            .unwrap();
                        let want = &last.expect.as_ref().unwrap().goal;
                        nearer_is_right[usize::from(shortest.goal_id == *want)] += 1;
                    }
                }
                if !matches!(family, Family::Concept(ConceptFamily::Buffer, _)) {
                    assert!(
                        nearer_is_right[0] > 0 && nearer_is_right[1] > 0,
                        "{family:?}: {nearer_is_right:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn hazards_are_avoided_with_room_and_described_things_are_named_in_the_context() {
        for index in 0..10 {
            let s = generate(Family::Concept(ConceptFamily::Hazard, Split::Dev), index, 5).unwrap();
            let e = s.mission[0].expect.as_ref().unwrap();
            let avoid = e.avoid.as_ref().unwrap();
            let hazard = s.scene.obstacle(&avoid.obstacles[0]).unwrap();
            let context = s.context.as_deref().unwrap();
            if index % 2 == 0 {
                assert!(hazard.label.is_some(), "{}", s.name);
            } else {
                assert!(hazard.label.is_none(), "{}", s.name);
                assert!(
                    context.starts_with("The ") && context.contains(" obstacle"),
                    "{context}"
                );
            }
            // The hazard stands next to the wrong goal.
            let wrong = s.scene.goals.iter().find(|g| g.id != e.goal).unwrap();
            assert!(
                hazard.shape.distance_to_point(wrong.position) < 0.12,
                "{}",
                s.name
            );
        }
    }

    /// The context of a described variant names each thing it speaks of by outline or place, so that
    /// `semnav_reason::grounding` (which reads no model) names each one: the hazard, the resource,
    /// the places.
    #[test]
    fn the_things_a_described_context_speaks_of_are_each_named_by_grounding() {
        use semnav_reason::grounding::Grounding;
        for split in Split::ALL {
            for family in Family::concepts(split) {
                if matches!(family, Family::Concept(ConceptFamily::Buffer, _)) {
                    continue;
                }
                for index in (0..40).filter(|&i| family.variant(i).ends_with("description")) {
                    let s = generate(family, index, 7).unwrap();
                    let context = s.context.as_deref().unwrap();
                    let g = Grounding::of(&s.scene, context);
                    let references = context
                        .split(". ")
                        .filter(|t| {
                            t.starts_with("The ") && t.split(" is ").next().unwrap().contains(" obstacle")
                        })
                        .count();
                    assert!(references > 0, "{}: {context}", s.name);
                    assert_eq!(
                        g.obstacles.len() + g.goals.len(),
                        references,
                        "{}: {context}: {g:?}",
                        s.name
                    );
                    if let Some(avoid) = s.mission[0].expect.as_ref().unwrap().avoid.as_ref() {
                        assert!(
                            g.obstacle(&avoid.obstacles[0]).is_some(),
                            "{}: {context}: {g:?}",
                            s.name
                        );
                    }
                }
            }
        }
    }
}
