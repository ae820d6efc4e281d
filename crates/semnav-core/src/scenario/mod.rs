//! The scenario file format, version 1 (`SCENARIO.md`): parse, validate and write back.
//!
//! A malformed file is rejected before anything runs, with every problem found, each naming the file,
//! the line and the key. Parsing goes in two steps: serde (through `serde_path_to_error`, for the key
//! path) turns the text into the file's shape and rejects unknown keys, missing keys and wrong types;
//! then [`validate`] checks what types cannot say (unique ids, exactly one shape, positive sizes, grid
//! size, references between sections) and finds each problem's line in a [`lines::LineIndex`]. Before
//! either, the file's size and its YAML's depth and node count are held to the limits of
//! [`ParseOptions`] ([`yaml_budget`]), so that no file makes the parser itself run away.

pub mod lines;
mod wire;
mod yaml_budget;

use std::fmt;
use std::path::Path;

use crate::input::{read_text, ReadError};
use crate::limits;
use crate::scene::Scenario;
use crate::yaml_error::{locate, YamlProblem};
use lines::LineIndex;
use wire::ScenarioFile;

/// The only version of the format this build reads and writes.
pub const FORMAT_VERSION: u32 = 1;

/// Settings of the parser that are not part of the file: the limits a file is held to (their defaults
/// are the constants of [`crate::limits`]; `docs/limits.md` lists them).
#[derive(Debug, Clone, Copy)]
pub struct ParseOptions {
    /// Largest grid (columns x rows at the arena's resolution, each side rounded up) a scenario may ask
    /// for.
    pub max_grid_cells: usize,
    /// Largest file [`load`] reads, bytes.
    pub max_file_bytes: u64,
    /// Deepest nesting of YAML maps and lists.
    pub max_yaml_depth: usize,
    /// Most YAML nodes.
    pub max_yaml_nodes: usize,
    /// Most obstacles.
    pub max_obstacles: usize,
    /// Most vertices of one polygon.
    pub max_polygon_vertices: usize,
    /// Largest buffer in `planner.buffers_cells`, cells.
    pub max_buffer_cells: u32,
    /// Most distinct `keepout_m` values among the obstacles.
    pub max_keepouts: usize,
}

impl Default for ParseOptions {
    fn default() -> Self {
        ParseOptions {
            max_grid_cells: limits::MAX_GRID_CELLS,
            max_file_bytes: limits::MAX_SCENARIO_BYTES,
            max_yaml_depth: limits::MAX_YAML_DEPTH,
            max_yaml_nodes: limits::MAX_YAML_NODES,
            max_obstacles: limits::MAX_OBSTACLES,
            max_polygon_vertices: limits::MAX_POLYGON_VERTICES,
            max_buffer_cells: limits::MAX_BUFFER_CELLS,
            max_keepouts: limits::MAX_KEEPOUTS,
        }
    }
}

/// What is wrong at one place of a scenario file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ProblemKind {
    /// Not YAML, or a value of the wrong type; the parser's own words.
    #[error("{0}")]
    Syntax(String),
    /// A key the format does not have.
    #[error("unknown key `{0}`")]
    UnknownKey(String),
    /// A required key is absent.
    #[error("missing key `{0}`")]
    MissingKey(String),
    /// Another obstacle (or goal) already has this id.
    #[error("duplicate id `{id}` (first used on line {first_line})")]
    DuplicateId {
        /// The id.
        id: String,
        /// Line of its first use.
        first_line: usize,
    },
    /// An obstacle with no shape, or with more than one.
    #[error("an obstacle needs exactly one of rect, circle, polygon; found {}", if .0.is_empty() { "none".to_string() } else { .0.join(" and ") })]
    ShapeCount(Vec<&'static str>),
    /// A size that must be positive is zero or negative.
    #[error("must be positive, got {0}")]
    NotPositive(f64),
    /// A number that must be zero or more is negative.
    #[error("must not be negative, got {0}")]
    Negative(f64),
    /// NaN or infinite.
    #[error("must be a finite number, got {0}")]
    NotFinite(f64),
    /// An id that must name something is empty.
    #[error("must not be empty")]
    EmptyId,
    /// The arena at its resolution is a larger grid than allowed.
    #[error(transparent)]
    GridTooLarge(#[from] limits::GridTooLarge),
    /// More of something than its limit allows.
    #[error("{found} {what} exceed the limit of {limit} ({limit_name})")]
    TooMany {
        /// What is counted: `obstacles`, `vertices`.
        what: &'static str,
        /// How many the file has.
        found: usize,
        /// The limit.
        limit: usize,
        /// The limit's name in [`ParseOptions`] and `docs/limits.md`.
        limit_name: &'static str,
    },
    /// The YAML nests deeper than the depth limit.
    #[error("the YAML nests deeper than the limit of {0} levels (max_yaml_depth)")]
    TooDeep(usize),
    /// The YAML has more nodes than the node limit.
    #[error("the YAML has more than the limit of {0} nodes (max_yaml_nodes)")]
    TooManyNodes(usize),
    /// A buffer above the buffer limit.
    #[error("buffer {found} exceeds the limit of {limit} cells (max_buffer_cells)")]
    BufferTooLarge {
        /// The buffer listed, cells.
        found: u32,
        /// The limit, cells.
        limit: u32,
    },
    /// A distance larger than the arena can hold.
    #[error("must be at most the arena's diagonal, {diagonal_m} m, got {found_m}")]
    BeyondArena {
        /// The value given, metres.
        found_m: f64,
        /// The arena's diagonal, metres.
        diagonal_m: f64,
    },
    /// A reference to a goal id that no goal has.
    #[error("names no goal: `{id}` (goals: {known})")]
    UnknownGoal {
        /// The id named.
        id: String,
        /// The ids that exist, comma-separated.
        known: String,
    },
    /// A reference to an obstacle id that no obstacle has.
    #[error("names no obstacle: `{0}`")]
    UnknownObstacle(String),
    /// The robot starts outside the arena.
    #[error("robot position ({x}, {y}) is outside the {w} x {h} m arena")]
    PoseOutsideArena {
        /// x, metres.
        x: f64,
        /// y, metres.
        y: f64,
        /// Arena width, metres.
        w: f64,
        /// Arena height, metres.
        h: f64,
    },
    /// A `version` other than 1.
    #[error("unsupported version {0}; this build reads version 1")]
    UnsupportedVersion(u32),
    /// A polygon with fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, got {0}")]
    TooFewVertices(usize),
    /// A list that must not be empty is.
    #[error("must not be empty")]
    Empty,
    /// A value listed twice where each must be unique.
    #[error("lists {0} twice")]
    Repeated(String),
}

/// One problem in a scenario file: where, which key, what.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Line, 1-based, when known.
    pub line: Option<usize>,
    /// Column, 1-based, when known.
    pub column: Option<usize>,
    /// Key path, e.g. `obstacles[1].rect.size` (empty for the document itself).
    pub key: String,
    /// What is wrong.
    pub kind: ProblemKind,
}

/// Why a scenario could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be written.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The file could not be read: missing, not a regular file, too large, not UTF-8.
    #[error("{file}: {source}")]
    Read {
        /// The file.
        file: String,
        /// The cause.
        source: ReadError,
    },
    /// The file is malformed; every problem found is listed.
    #[error("{}", Problems { file, problems })]
    Invalid {
        /// The file.
        file: String,
        /// What is wrong, in file order.
        problems: Vec<Problem>,
    },
}

struct Problems<'a> {
    file: &'a str,
    problems: &'a [Problem],
}

impl fmt::Display for Problems<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{}", self.file)?;
            if let Some(line) = p.line {
                write!(f, ":{line}")?;
                if let Some(col) = p.column {
                    write!(f, ":{col}")?;
                }
            }
            if p.key.is_empty() {
                write!(f, ": {}", p.kind)?;
            } else {
                write!(f, ": {}: {}", p.key, p.kind)?;
            }
        }
        Ok(())
    }
}

/// Read and validate the scenario file at `path` (a regular file of at most
/// [`ParseOptions::max_file_bytes`]).
pub fn load(path: &Path, options: &ParseOptions) -> Result<Scenario, ScenarioError> {
    let file = path.display().to_string();
    let text =
        read_text(path, options.max_file_bytes, "max_file_bytes").map_err(|source| ScenarioError::Read {
            file: file.clone(),
            source,
        })?;
    let default_name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    parse(&text, &file, &default_name, options)
}

/// Parse and validate scenario `text`; `file` names it in errors, `default_name` is used when the file
/// gives no `name`. A UTF-8 byte order mark at the start is skipped.
pub fn parse(
    text: &str,
    file: &str,
    default_name: &str,
    options: &ParseOptions,
) -> Result<Scenario, ScenarioError> {
    let invalid = |problems| ScenarioError::Invalid {
        file: file.to_string(),
        problems,
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    yaml_budget::check(text, options).map_err(|p| invalid(vec![p]))?;
    let de = serde_norway::Deserializer::from_str(text);
    let parsed: ScenarioFile =
        serde_path_to_error::deserialize(de).map_err(|e| invalid(vec![serde_problem(e)]))?;
    let index = LineIndex::new(text);
    let mut problems = validate::validate(&parsed, options, &index);
    if !problems.is_empty() {
        problems.sort_by_key(|p| p.line.unwrap_or(usize::MAX));
        return Err(invalid(problems));
    }
    Ok(parsed.into_model(default_name))
}

/// The YAML text of a scenario, every planner setting written out; [`parse`] reads it back unchanged.
pub fn to_yaml(scenario: &Scenario) -> Result<String, serde_norway::Error> {
    serde_norway::to_string(&ScenarioFile::from_model(scenario))
}

/// The scenario in the form a file has it, every planner setting written out, for a serializer of
/// another format: written as JSON (which is YAML too), [`parse`] reads it back unchanged.
pub fn file_form(scenario: &Scenario) -> impl serde::Serialize {
    ScenarioFile::from_model(scenario)
}

/// Write `scenario` to `path` as YAML.
pub fn save(scenario: &Scenario, path: &Path) -> Result<(), ScenarioError> {
    let file = path.display().to_string();
    let text = to_yaml(scenario).map_err(|e| ScenarioError::Io {
        file: file.clone(),
        source: std::io::Error::other(e),
    })?;
    std::fs::write(path, text).map_err(|source| ScenarioError::Io { file, source })
}

fn serde_problem(e: serde_path_to_error::Error<serde_norway::Error>) -> Problem {
    let located = locate(e);
    let kind = match located.problem {
        YamlProblem::UnknownKey(k) => ProblemKind::UnknownKey(k),
        YamlProblem::MissingKey(k) => ProblemKind::MissingKey(k),
        YamlProblem::Other(message) => ProblemKind::Syntax(message),
    };
    Problem {
        line: located.line,
        column: located.column,
        key: located.key,
        kind,
    }
}

mod validate;

#[cfg(test)]
mod tests;
