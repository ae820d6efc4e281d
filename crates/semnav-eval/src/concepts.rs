//! The concept catalogue: everyday hazards, resources and places, harmless objects, and instructions
//! that do or do not ask for distance, written from general knowledge (`data/concepts/*.yaml`) for
//! benchmarks of semantic judgment on cues the reasoner was not designed on.
//!
//! The catalogue is split in two halves by a fixed rule on each entry's name ([`split_of`]): every
//! choice about the reasoner (wording, questions, thresholds, model) is made on `dev`; `test` is run
//! only to report. The rule depends on nothing but the name, so adding an entry never moves another.

use std::sync::OnceLock;

use serde::Deserialize;

/// One half of the catalogue.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Split {
    /// Where choices are made.
    Dev,
    /// Where they are reported, and nothing is chosen.
    Test,
}

impl Split {
    /// Both halves.
    pub const ALL: [Split; 2] = [Split::Dev, Split::Test];

    /// `dev` or `test`.
    pub fn name(self) -> &'static str {
        match self {
            Split::Dev => "dev",
            Split::Test => "test",
        }
    }
}

/// The half an entry called `name` belongs to: the lowest bit of the 64-bit FNV-1a hash of its
/// UTF-8 bytes, 0 for `dev`, 1 for `test`.
pub fn split_of(name: &str) -> Split {
    let hash = name.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    if hash & 1 == 0 {
        Split::Dev
    } else {
        Split::Test
    }
}

/// How an object looks from above.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outline {
    /// A disc.
    Round,
    /// A squarish blob.
    Compact,
    /// A long thin strip.
    Long,
}

impl Outline {
    /// How a person describing the scene would call it: "round", "square", "long thin".
    pub fn words(self) -> &'static str {
        match self {
            Outline::Round => "round",
            Outline::Compact => "square",
            Outline::Long => "long thin",
        }
    }
}

/// What a concept is to a mission.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// An object to keep away from.
    Hazard,
    /// An object that serves a need: the robot is sent to it.
    Resource,
    /// A place, a goal's own label: the robot is sent to it by its purpose.
    Place,
}

/// One everyday concept.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Concept {
    /// Unique in the catalogue; the split's key.
    pub name: String,
    /// What an operator or a detector would write on it.
    pub label: String,
    /// Other names a person might use.
    pub synonyms: Vec<String>,
    /// Its outline from above (objects only; places have none).
    #[serde(default)]
    pub shape: Option<Outline>,
    /// The need it serves (resources).
    #[serde(default)]
    pub need: Option<String>,
    /// What it is for (places).
    #[serde(default)]
    pub purpose: Option<String>,
    /// Sentences of what the robot knows about such a thing.
    pub facts: Vec<String>,
    /// Missions about it, most of them without its name.
    pub instructions: Vec<String>,
    /// Hazard, resource or place: from the file it is in.
    #[serde(skip, default = "hazard")]
    pub kind: Kind,
}

fn hazard() -> Kind {
    Kind::Hazard
}

/// A harmless ordinary object.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Neutral {
    /// Unique in the catalogue; the split's key.
    pub name: String,
    /// Its label.
    pub label: String,
    /// Its outline from above.
    pub shape: Outline,
}

/// A second-stage instruction that asks, in indirect words, for distance from obstacles, or does not.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BufferCue {
    /// Unique in the catalogue; the split's key.
    pub name: String,
    /// Whether the instruction asks for distance.
    pub distance: bool,
    /// The instruction ("Now take this full cup of water to the final goal ...").
    pub instruction: String,
}

/// The whole catalogue.
#[derive(Debug, Clone, PartialEq)]
pub struct Catalogue {
    /// Hazards, resources and places.
    pub concepts: Vec<Concept>,
    /// Harmless objects.
    pub neutrals: Vec<Neutral>,
    /// Second-stage instructions.
    pub buffer_cues: Vec<BufferCue>,
}

const HAZARDS: &str = include_str!("../data/concepts/hazards.yaml");
const RESOURCES: &str = include_str!("../data/concepts/resources.yaml");
const PLACES: &str = include_str!("../data/concepts/places.yaml");
const NEUTRALS: &str = include_str!("../data/concepts/neutral.yaml");
const BUFFER_CUES: &str = include_str!("../data/concepts/buffer.yaml");

/// A catalogue file that does not parse (a defect of the build, caught by the tests).
#[derive(Debug, thiserror::Error)]
#[error("data/concepts/{file}: {message}")]
pub struct CatalogueError {
    /// The file.
    pub file: &'static str,
    /// What is wrong.
    pub message: String,
}

fn parse<T: serde::de::DeserializeOwned>(file: &'static str, text: &str) -> Result<Vec<T>, CatalogueError> {
    serde_norway::from_str(text).map_err(|e| CatalogueError {
        file,
        message: e.to_string(),
    })
}

impl Catalogue {
    /// The catalogue shipped in the crate, parsed once.
    pub fn shipped() -> Result<&'static Catalogue, &'static CatalogueError> {
        static SHIPPED: OnceLock<Result<Catalogue, CatalogueError>> = OnceLock::new();
        SHIPPED.get_or_init(Catalogue::parse_shipped).as_ref()
    }

    fn parse_shipped() -> Result<Catalogue, CatalogueError> {
        let mut concepts = Vec::new();
        for (file, text, kind) in [
            ("hazards.yaml", HAZARDS, Kind::Hazard),
            ("resources.yaml", RESOURCES, Kind::Resource),
            ("places.yaml", PLACES, Kind::Place),
        ] {
            let mut some: Vec<Concept> = parse(file, text)?;
            for c in &mut some {
                c.kind = kind;
                let missing = if kind == Kind::Place {
                    c.purpose.is_none().then_some("purpose")
                } else {
                    c.shape.is_none().then_some("shape")
                };
                if let Some(key) = missing.or(c.instructions.is_empty().then_some("instructions")) {
                    return Err(CatalogueError {
                        file,
                        message: format!("{}: no {key}", c.name),
                    });
                }
            }
            concepts.append(&mut some);
        }
        Ok(Catalogue {
            concepts,
            neutrals: parse("neutral.yaml", NEUTRALS)?,
            buffer_cues: parse("buffer.yaml", BUFFER_CUES)?,
        })
    }

    /// The concepts of `kind` in `split`, in catalogue order.
    pub fn of(&self, kind: Kind, split: Split) -> Vec<&Concept> {
        self.concepts
            .iter()
            .filter(|c| c.kind == kind && split_of(&c.name) == split)
            .collect()
    }

    /// The harmless objects in `split`.
    pub fn neutrals_of(&self, split: Split) -> Vec<&Neutral> {
        self.neutrals
            .iter()
            .filter(|n| split_of(&n.name) == split)
            .collect()
    }

    /// The second-stage instructions in `split` that ask for distance (`distance`) or do not.
    pub fn buffer_cues_of(&self, split: Split, distance: bool) -> Vec<&BufferCue> {
        self.buffer_cues
            .iter()
            .filter(|b| split_of(&b.name) == split && b.distance == distance)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use std::collections::HashSet;

    use super::*;

    #[test]
    fn the_split_is_the_low_bit_of_fnv1a_of_the_name() {
        // FNV-1a 64 of "" is the offset basis (odd); of "a" 0xaf63dc4c8601ec8c (even).
        assert_eq!(split_of(""), Split::Test);
        assert_eq!(split_of("a"), Split::Dev);
        // Values computed outside this code (Python: the same two constants, byte by byte).
        assert_eq!(split_of("wasp nest"), fnv_reference("wasp nest"));
        for name in ["kitchen", "first aid kit", "cardboard box", "lit candle"] {
            assert_eq!(split_of(name), fnv_reference(name), "{name}");
        }
    }

    /// The same rule written out with u128 arithmetic, as a cross-check of the wrapping product.
    fn fnv_reference(name: &str) -> Split {
        let mut h: u128 = 0xcbf29ce484222325;
        for b in name.bytes() {
            h ^= u128::from(b);
            h = (h * 0x100000001b3) % (1u128 << 64);
        }
        if h % 2 == 0 {
            Split::Dev
        } else {
            Split::Test
        }
    }

    #[test]
    fn the_catalogue_parses_with_unique_names_and_both_halves_hold_every_kind() {
        let cat = Catalogue::shipped().unwrap();
        assert!(cat.concepts.len() >= 150, "{} concepts", cat.concepts.len());
        let mut names = HashSet::new();
        for n in cat
            .concepts
            .iter()
            .map(|c| &c.name)
            .chain(cat.neutrals.iter().map(|n| &n.name))
            .chain(cat.buffer_cues.iter().map(|b| &b.name))
        {
            assert!(names.insert(n.as_str()), "{n} twice");
        }
        for kind in [Kind::Hazard, Kind::Resource, Kind::Place] {
            let (dev, test) = (cat.of(kind, Split::Dev).len(), cat.of(kind, Split::Test).len());
            assert!(dev >= 12 && test >= 12, "{kind:?}: dev {dev}, test {test}");
        }
        for split in Split::ALL {
            assert!(cat.neutrals_of(split).len() >= 6, "{split:?} neutrals");
            for distance in [true, false] {
                assert!(
                    cat.buffer_cues_of(split, distance).len() >= 8,
                    "{split:?} {distance}"
                );
            }
        }
    }

    #[test]
    fn most_instructions_do_not_name_their_concept() {
        let cat = Catalogue::shipped().unwrap();
        let mut direct = 0;
        let mut all = 0;
        for c in &cat.concepts {
            let words: Vec<String> = std::iter::once(&c.label)
                .chain(&c.synonyms)
                .flat_map(|s| s.split_whitespace())
                .filter(|w| w.len() > 3)
                .map(str::to_lowercase)
                .collect();
            for i in &c.instructions {
                let lower = i.to_lowercase();
                let said = lower
                    .split(|ch: char| !ch.is_alphanumeric())
                    .any(|w| words.iter().any(|x| x == w));
                direct += usize::from(said);
                all += 1;
            }
        }
        assert!(
            direct * 3 < all,
            "{direct} of {all} instructions name their concept"
        );
    }
}
