//! ROS `map_server` maps: load and save the YAML + PGM pair that `map_server` / `map_saver` use.
//!
//! The YAML file names the image (relative to the YAML file's directory, or absolute) and says how to read
//! it: `resolution` (metres per cell), `origin` (`[x, y, yaw]`, the world position of the lower-left corner
//! of the image), `negate`, `occupied_thresh`, `free_thresh` and optionally `mode`. Only what the occupancy
//! grid can represent is accepted: `mode` must be `trinary` (the default) and `yaw` must be 0, because the
//! grid is axis-aligned; anything else is a typed error naming the key.
//!
//! Pixels are classified exactly like `map_server` in trinary mode: with `p` the pixel value and `max` the
//! image's maxval (255 for every map `map_saver` writes), `occ = (max - p) / max`, or `p / max` when
//! `negate` is set; `occ > occupied_thresh` is [`CellState::Occupied`], `occ < free_thresh` is
//! [`CellState::Free`], anything in between is [`CellState::Unknown`]. Image row 0 is the top of the map,
//! grid row 0 the bottom, so rows are flipped.
//!
//! Only PGM images are supported (binary `P5` and ASCII `P2`, maxval up to 255), read and written by hand:
//! the format is a few lines of header and a block of bytes, and doing it here keeps image stacks (and their
//! build time) out of `semnav-core`, as `DESIGN.md` asks. Convert PNG maps to PGM with any image tool.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::geometry::Point2;
use crate::grid::{Cell, CellState, OccupancyGrid};
use crate::yaml_error::{locate, YamlProblem};

/// The pixel value [`save`] writes for an occupied cell (as `map_saver` does).
pub const OCCUPIED_PIXEL: u8 = 0;
/// The pixel value [`save`] writes for a free cell (as `map_saver` does).
pub const FREE_PIXEL: u8 = 254;
/// The pixel value [`save`] writes for an unknown cell (as `map_saver` does).
pub const UNKNOWN_PIXEL: u8 = 205;
/// The `occupied_thresh` [`save`] writes.
pub const SAVE_OCCUPIED_THRESH: f64 = 0.65;
/// The `free_thresh` [`save`] writes.
pub const SAVE_FREE_THRESH: f64 = 0.196;

/// What is wrong with a PGM image.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PgmProblem {
    /// The file does not start with `P5` or `P2`.
    #[error("bad header: not a PGM image (magic number `{0}`, expected `P5` or `P2`)")]
    BadMagic(String),
    /// A header field is missing or not a number.
    #[error("bad header: {0}")]
    BadHeader(String),
    /// Width or height is zero.
    #[error("bad header: the image is {width} x {height} pixels; both must be positive")]
    Empty {
        /// Width, pixels.
        width: usize,
        /// Height, pixels.
        height: usize,
    },
    /// A maxval of 0 or above 255.
    #[error("bad header: maxval {0} is not supported; it must be 1 to 255")]
    MaxValue(u64),
    /// Fewer pixel samples than width x height.
    #[error("truncated data: a {width} x {height} image needs {expected} pixel samples, found {found}")]
    Truncated {
        /// Width, pixels.
        width: usize,
        /// Height, pixels.
        height: usize,
        /// Samples needed.
        expected: usize,
        /// Samples present.
        found: usize,
    },
    /// More data than width x height samples.
    #[error("wrong size: a {width} x {height} image has {expected} pixel samples, found {found}")]
    TrailingData {
        /// Width, pixels.
        width: usize,
        /// Height, pixels.
        height: usize,
        /// Samples expected.
        expected: usize,
        /// Samples (P2) or bytes (P5) present.
        found: usize,
    },
    /// An ASCII sample that is not a number.
    #[error("pixel sample {index} is not a number: `{text}`")]
    BadSample {
        /// Index of the sample, 0-based, row-major from the top row.
        index: usize,
        /// The text found.
        text: String,
    },
    /// A sample larger than the maxval.
    #[error("pixel sample {index} is {value}, above the maxval {max_value}")]
    SampleAboveMax {
        /// Index of the sample, 0-based, row-major from the top row.
        index: usize,
        /// The sample.
        value: u64,
        /// The header's maxval.
        max_value: u8,
    },
}

/// Why a map could not be loaded or saved. Every variant names the file it is about.
#[derive(Debug, thiserror::Error)]
pub enum MapError {
    /// A file could not be read or written.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The YAML file is not YAML, or a value has the wrong type; the parser's words.
    #[error("{file}{}: {}{message}", at_line(line), key_prefix(key))]
    Yaml {
        /// The YAML file.
        file: String,
        /// Line, 1-based, when known.
        line: Option<usize>,
        /// Key path of the bad value (empty for the document itself).
        key: String,
        /// What the parser says.
        message: String,
    },
    /// A key `map_server` files do not have.
    #[error("{file}{}: unknown key `{key}` (known keys: image, resolution, origin, negate, occupied_thresh, free_thresh, mode)", at_line(line))]
    UnknownKey {
        /// The YAML file.
        file: String,
        /// Line, 1-based, when known.
        line: Option<usize>,
        /// The key.
        key: String,
    },
    /// A required key is absent.
    #[error("{file}: missing key `{key}`")]
    MissingKey {
        /// The YAML file.
        file: String,
        /// The key.
        key: String,
    },
    /// A value of the right type that is out of range.
    #[error("{file}: key `{key}`: {reason}")]
    InvalidValue {
        /// The YAML file.
        file: String,
        /// The key.
        key: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// A `mode` other than `trinary`.
    #[error("{file}: key `mode`: `{mode}` is not supported; only `trinary` is")]
    UnsupportedMode {
        /// The YAML file.
        file: String,
        /// The mode given.
        mode: String,
    },
    /// An origin with a non-zero yaw: the grid is axis-aligned and cannot be rotated.
    #[error(
        "{file}: key `origin`: yaw {yaw_rad} rad is not supported; the grid is axis-aligned, so it must be 0"
    )]
    RotatedOrigin {
        /// The YAML file.
        file: String,
        /// The yaw given, radians.
        yaw_rad: f64,
    },
    /// An image that is not a `.pgm` file.
    #[error("{file}: image format `{extension}` is not supported; only .pgm (P5 or P2) is; convert the image to PGM")]
    UnsupportedImage {
        /// The image file.
        file: String,
        /// Its extension (empty when it has none).
        extension: String,
    },
    /// The PGM image is malformed.
    #[error("{file}: {problem}")]
    Pgm {
        /// The image file.
        file: String,
        /// What is wrong.
        problem: PgmProblem,
    },
}

fn at_line(line: &Option<usize>) -> String {
    line.map(|l| format!(":{l}")).unwrap_or_default()
}

fn key_prefix(key: &str) -> String {
    if key.is_empty() {
        String::new()
    } else {
        format!("key `{key}`: ")
    }
}

/// A PGM image in memory, as [`parse_pgm`] read it: at least one pixel, `width * height` of them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pgm {
    width: usize,
    height: usize,
    max_value: u8,
    pixels: Vec<u8>,
}

impl Pgm {
    /// Columns, pixels.
    pub fn width(&self) -> usize {
        self.width
    }
    /// Rows, pixels.
    pub fn height(&self) -> usize {
        self.height
    }
    /// The header's maxval: the value of white, 1 to 255.
    pub fn max_value(&self) -> u8 {
        self.max_value
    }
    /// Pixel values, row-major, row 0 at the TOP of the image.
    pub fn pixels(&self) -> &[u8] {
        &self.pixels
    }
}

/// The contents of a `map_server` YAML file, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct MapMetadata {
    /// The image path as written in the file (relative to the YAML file's directory, or absolute).
    pub image: PathBuf,
    /// Cell size, metres.
    pub resolution_m: f64,
    /// World position of the lower-left corner of the image, metres (the yaw, always 0, is dropped).
    pub origin_m: Point2,
    /// Whether white means occupied rather than free.
    pub negate: bool,
    /// Occupancy probability above which a cell is occupied.
    pub occupied_thresh: f64,
    /// Occupancy probability below which a cell is free.
    pub free_thresh: f64,
}

/// The YAML file's shape.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct MapYaml {
    image: String,
    resolution: f64,
    origin: [f64; 3],
    /// `0`, `1`, `true` or `false`; checked by hand for a clearer message than an untagged enum gives.
    negate: serde_norway::Value,
    occupied_thresh: f64,
    free_thresh: f64,
    #[serde(default)]
    mode: Option<String>,
}

/// Load the map described by the `map_server` YAML file at `yaml_path`, and its PGM image.
pub fn load(yaml_path: &Path) -> Result<OccupancyGrid, MapError> {
    let file = yaml_path.display().to_string();
    let text = std::fs::read_to_string(yaml_path).map_err(|source| MapError::Io {
        file: file.clone(),
        source,
    })?;
    let meta = parse_yaml(&text, &file)?;
    let image_path = yaml_path
        .parent()
        .unwrap_or_else(|| Path::new(""))
        .join(&meta.image);
    let image_file = image_path.display().to_string();
    let extension = image_path
        .extension()
        .map(|e| e.to_string_lossy().into_owned())
        .unwrap_or_default();
    if !extension.eq_ignore_ascii_case("pgm") {
        return Err(MapError::UnsupportedImage {
            file: image_file,
            extension,
        });
    }
    let bytes = std::fs::read(&image_path).map_err(|source| MapError::Io {
        file: image_file.clone(),
        source,
    })?;
    let pgm = parse_pgm(&bytes, &image_file)?;
    Ok(grid_from_pgm(&pgm, &meta))
}

/// Parse and check the text of a `map_server` YAML file; `file` names it in errors.
pub fn parse_yaml(text: &str, file: &str) -> Result<MapMetadata, MapError> {
    let de = serde_norway::Deserializer::from_str(text);
    let raw: MapYaml = serde_path_to_error::deserialize(de).map_err(|e| yaml_error(e, file))?;
    let invalid = |key, reason: String| MapError::InvalidValue {
        file: file.to_string(),
        key,
        reason,
    };

    if let Some(mode) = raw.mode.filter(|m| m != "trinary") {
        return Err(MapError::UnsupportedMode {
            file: file.to_string(),
            mode,
        });
    }
    if !(raw.resolution.is_finite() && raw.resolution > 0.0) {
        return Err(invalid(
            "resolution",
            format!("must be a positive number of metres, got {}", raw.resolution),
        ));
    }
    let [x, y, yaw_rad] = raw.origin;
    if !(x.is_finite() && y.is_finite()) {
        return Err(invalid(
            "origin",
            format!("x and y must be finite, got [{x}, {y}]"),
        ));
    }
    if yaw_rad != 0.0 {
        return Err(MapError::RotatedOrigin {
            file: file.to_string(),
            yaw_rad,
        });
    }
    let negate = match &raw.negate {
        serde_norway::Value::Bool(b) => *b,
        serde_norway::Value::Number(n) if n.as_u64() == Some(0) => false,
        serde_norway::Value::Number(n) if n.as_u64() == Some(1) => true,
        other => {
            let shown = serde_norway::to_string(other).unwrap_or_default();
            return Err(invalid(
                "negate",
                format!("must be 0, 1, true or false, got `{}`", shown.trim_end()),
            ));
        }
    };
    for (key, value) in [
        ("occupied_thresh", raw.occupied_thresh),
        ("free_thresh", raw.free_thresh),
    ] {
        if !(0.0..=1.0).contains(&value) {
            return Err(invalid(key, format!("must be between 0 and 1, got {value}")));
        }
    }
    if raw.free_thresh > raw.occupied_thresh {
        return Err(invalid(
            "free_thresh",
            format!(
                "{} is above occupied_thresh {}",
                raw.free_thresh, raw.occupied_thresh
            ),
        ));
    }
    Ok(MapMetadata {
        image: PathBuf::from(raw.image),
        resolution_m: raw.resolution,
        origin_m: Point2::new(x, y),
        negate,
        occupied_thresh: raw.occupied_thresh,
        free_thresh: raw.free_thresh,
    })
}

fn yaml_error(e: serde_path_to_error::Error<serde_norway::Error>, file: &str) -> MapError {
    let located = locate(e);
    let (file, line) = (file.to_string(), located.line);
    match located.problem {
        YamlProblem::UnknownKey(key) => MapError::UnknownKey { file, line, key },
        YamlProblem::MissingKey(key) => MapError::MissingKey { file, key },
        YamlProblem::Other(message) => MapError::Yaml {
            file,
            line,
            key: located.key,
            message,
        },
    }
}

/// Parse a PGM image, binary (`P5`) or ASCII (`P2`), maxval at most 255, `#` comments in the header;
/// `file` names it in errors.
pub fn parse_pgm(bytes: &[u8], file: &str) -> Result<Pgm, MapError> {
    parse_pgm_inner(bytes).map_err(|problem| MapError::Pgm {
        file: file.to_string(),
        problem,
    })
}

/// Splits PGM text into whitespace-separated tokens, skipping `#` comments (to the end of the line).
struct Tokens<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Tokens<'a> {
    fn next_token(&mut self) -> Option<&'a [u8]> {
        loop {
            while self.bytes.get(self.pos).is_some_and(u8::is_ascii_whitespace) {
                self.pos += 1;
            }
            if self.bytes.get(self.pos) != Some(&b'#') {
                break;
            }
            while self
                .bytes
                .get(self.pos)
                .is_some_and(|b| *b != b'\n' && *b != b'\r')
            {
                self.pos += 1;
            }
        }
        let start = self.pos;
        while self
            .bytes
            .get(self.pos)
            .is_some_and(|b| !b.is_ascii_whitespace() && *b != b'#')
        {
            self.pos += 1;
        }
        (self.pos > start).then(|| &self.bytes[start..self.pos])
    }

    fn header_number(&mut self, name: &str) -> Result<u64, PgmProblem> {
        let token = self
            .next_token()
            .ok_or_else(|| PgmProblem::BadHeader(format!("missing {name}")))?;
        let text = String::from_utf8_lossy(token);
        text.parse()
            .map_err(|_| PgmProblem::BadHeader(format!("{name} is not a whole number: `{text}`")))
    }
}

fn parse_pgm_inner(bytes: &[u8]) -> Result<Pgm, PgmProblem> {
    let binary = match bytes.get(..2) {
        Some(b"P5") => true,
        Some(b"P2") => false,
        _ => {
            let head = &bytes[..bytes.len().min(2)];
            return Err(PgmProblem::BadMagic(String::from_utf8_lossy(head).into_owned()));
        }
    };
    if !bytes
        .get(2)
        .is_some_and(|b| b.is_ascii_whitespace() || *b == b'#')
    {
        return Err(PgmProblem::BadHeader(
            "the magic number must be followed by whitespace".to_string(),
        ));
    }
    let mut tokens = Tokens { bytes, pos: 2 };
    let width = tokens.header_number("width")?;
    let height = tokens.header_number("height")?;
    let max_value = tokens.header_number("maxval")?;
    let too_large = || PgmProblem::BadHeader(format!("a {width} x {height} image is too large"));
    let width = usize::try_from(width).map_err(|_| too_large())?;
    let height = usize::try_from(height).map_err(|_| too_large())?;
    let expected = width.checked_mul(height).ok_or_else(too_large)?;
    if expected == 0 {
        return Err(PgmProblem::Empty { width, height });
    }
    let max_value = match u8::try_from(max_value) {
        Ok(m) if m > 0 => m,
        _ => return Err(PgmProblem::MaxValue(max_value)),
    };
    let truncated = |found| PgmProblem::Truncated {
        width,
        height,
        expected,
        found,
    };
    let trailing = |found| PgmProblem::TrailingData {
        width,
        height,
        expected,
        found,
    };

    let pixels = if binary {
        // Exactly one whitespace byte separates the maxval from the raster.
        match bytes.get(tokens.pos) {
            None => return Err(truncated(0)),
            Some(b) if b.is_ascii_whitespace() => {}
            Some(_) => {
                return Err(PgmProblem::BadHeader(
                    "the maxval must be followed by one whitespace byte".to_string(),
                ))
            }
        }
        let data = &bytes[tokens.pos + 1..];
        if data.len() < expected {
            return Err(truncated(data.len()));
        }
        if data.len() > expected {
            return Err(trailing(data.len()));
        }
        if let Some(index) = data.iter().position(|p| *p > max_value) {
            let value = u64::from(data[index]);
            return Err(PgmProblem::SampleAboveMax {
                index,
                value,
                max_value,
            });
        }
        data.to_vec()
    } else {
        let mut pixels = Vec::with_capacity(expected);
        while let Some(token) = tokens.next_token() {
            let index = pixels.len();
            if index == expected {
                let extra = std::iter::from_fn(|| tokens.next_token()).count();
                return Err(trailing(expected + 1 + extra));
            }
            let text = String::from_utf8_lossy(token);
            let value: u64 = text.parse().map_err(|_| PgmProblem::BadSample {
                index,
                text: text.clone().into_owned(),
            })?;
            match u8::try_from(value) {
                Ok(p) if p <= max_value => pixels.push(p),
                _ => {
                    return Err(PgmProblem::SampleAboveMax {
                        index,
                        value,
                        max_value,
                    })
                }
            }
        }
        if pixels.len() < expected {
            return Err(truncated(pixels.len()));
        }
        pixels
    };
    Ok(Pgm {
        width,
        height,
        max_value,
        pixels,
    })
}

/// The state `map_server` (trinary mode) gives pixel value `p` of an image with maxval `max_value`.
pub fn classify(p: u8, max_value: u8, meta: &MapMetadata) -> CellState {
    let max = f64::from(max_value);
    let p = f64::from(p);
    let occ = if meta.negate { p / max } else { (max - p) / max };
    if occ > meta.occupied_thresh {
        CellState::Occupied
    } else if occ < meta.free_thresh {
        CellState::Free
    } else {
        CellState::Unknown
    }
}

/// The occupancy grid of image `pgm` read with `meta`: rows flipped so that the image's top row becomes
/// the grid's top row (`height - 1`).
pub fn grid_from_pgm(pgm: &Pgm, meta: &MapMetadata) -> OccupancyGrid {
    let (width, height) = (pgm.width, pgm.height);
    let mut grid = OccupancyGrid::new(
        width,
        height,
        meta.resolution_m,
        meta.origin_m,
        CellState::Unknown,
    );
    for (i, p) in pgm.pixels.iter().enumerate() {
        let cell = Cell {
            x: i % width,
            y: height - 1 - i / width,
        };
        let index = grid.index(cell);
        grid.set(index, classify(*p, pgm.max_value, meta));
    }
    grid
}

/// The binary PGM (`P5`, maxval 255) of `grid`, top row first: occupied [`OCCUPIED_PIXEL`], free
/// [`FREE_PIXEL`], unknown [`UNKNOWN_PIXEL`].
pub fn to_pgm_bytes(grid: &OccupancyGrid) -> Vec<u8> {
    let (width, height) = (grid.width(), grid.height());
    let mut bytes = format!("P5\n# semnav occupancy grid\n{width} {height}\n255\n").into_bytes();
    bytes.reserve(width * height);
    if width > 0 {
        for row in grid.cells().chunks_exact(width).rev() {
            bytes.extend(row.iter().map(|c| match c {
                CellState::Occupied => OCCUPIED_PIXEL,
                CellState::Free => FREE_PIXEL,
                CellState::Unknown => UNKNOWN_PIXEL,
            }));
        }
    }
    bytes
}

/// Save `grid` as a `map_server` map: the YAML at `yaml_path` and, beside it with the same stem, the
/// `.pgm` image (`NAME.yaml` + `NAME.pgm`). Values as `map_saver` writes them: trinary, negate 0,
/// occupied_thresh 0.65, free_thresh 0.196, origin from the grid with yaw 0. Both files are overwritten.
pub fn save(grid: &OccupancyGrid, yaml_path: &Path) -> Result<(), MapError> {
    let file = yaml_path.display().to_string();
    let invalid = |key, reason: String| MapError::InvalidValue {
        file: file.clone(),
        key,
        reason,
    };
    let pgm_path = yaml_path.with_extension("pgm");
    if pgm_path == yaml_path {
        return Err(invalid(
            "image",
            "the YAML file must not itself end in .pgm".to_string(),
        ));
    }
    let image_name = pgm_path.file_name().and_then(|n| n.to_str()).ok_or_else(|| {
        invalid(
            "image",
            format!("image file name of {} is not valid UTF-8", pgm_path.display()),
        )
    })?;
    if grid.width() == 0 || grid.height() == 0 {
        return Err(invalid(
            "image",
            format!(
                "the grid is {} x {} cells; PGM needs at least one",
                grid.width(),
                grid.height()
            ),
        ));
    }
    let resolution_m = grid.resolution_m();
    if !(resolution_m.is_finite() && resolution_m > 0.0) {
        return Err(invalid(
            "resolution",
            format!("must be a positive number of metres, got {resolution_m}"),
        ));
    }
    let origin_m = grid.origin_m();
    if !(origin_m.x.is_finite() && origin_m.y.is_finite()) {
        return Err(invalid(
            "origin",
            format!("x and y must be finite, got [{}, {}]", origin_m.x, origin_m.y),
        ));
    }

    let pgm_file = pgm_path.display().to_string();
    std::fs::write(&pgm_path, to_pgm_bytes(grid)).map_err(|source| MapError::Io {
        file: pgm_file,
        source,
    })?;

    // `{:?}` prints the shortest text that reads back as the same f64, always with a `.` or exponent.
    let mut text = String::new();
    let _ = writeln!(text, "image: {}", yaml_string(image_name));
    let _ = writeln!(text, "mode: trinary");
    let _ = writeln!(text, "resolution: {resolution_m:?}");
    let _ = writeln!(text, "origin: [{:?}, {:?}, 0.0]", origin_m.x, origin_m.y);
    let _ = writeln!(text, "negate: 0");
    let _ = writeln!(text, "occupied_thresh: {SAVE_OCCUPIED_THRESH:?}");
    let _ = writeln!(text, "free_thresh: {SAVE_FREE_THRESH:?}");
    std::fs::write(yaml_path, text).map_err(|source| MapError::Io { file, source })
}

/// `s` as a YAML scalar: plain when it is only letters, digits, `.`, `_` and `-` (a file name ending in
/// `.pgm` then cannot read as a number, bool or null), double-quoted with escapes otherwise.
fn yaml_string(s: &str) -> String {
    if !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'))
    {
        return s.to_string();
    }
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04x}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn meta(negate: bool, occupied_thresh: f64, free_thresh: f64) -> MapMetadata {
        MapMetadata {
            image: PathBuf::from("m.pgm"),
            resolution_m: 0.05,
            origin_m: Point2::new(0.0, 0.0),
            negate,
            occupied_thresh,
            free_thresh,
        }
    }

    const YAML: &str = "image: m.pgm\nresolution: 0.05\norigin: [-1.5, 2.0, 0.0]\nnegate: 0\n\
                        occupied_thresh: 0.65\nfree_thresh: 0.196\n";

    fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        path
    }

    #[test]
    fn round_trip_all_three_states() {
        let dir = tempfile::tempdir().unwrap();
        let mut grid = OccupancyGrid::new(5, 3, 0.05, Point2::new(-1.25, 3.1), CellState::Free);
        grid.set(grid.index(Cell { x: 0, y: 0 }), CellState::Occupied);
        grid.set(grid.index(Cell { x: 4, y: 2 }), CellState::Unknown);
        grid.set(grid.index(Cell { x: 2, y: 1 }), CellState::Occupied);
        grid.set(grid.index(Cell { x: 3, y: 0 }), CellState::Unknown);
        let yaml = dir.path().join("room.yaml");
        save(&grid, &yaml).unwrap();
        assert!(dir.path().join("room.pgm").is_file());
        let text = std::fs::read_to_string(&yaml).unwrap();
        assert!(text.contains("image: room.pgm\n"), "{text}");
        assert!(text.contains("origin: [-1.25, 3.1, 0.0]\n"), "{text}");
        let back = load(&yaml).unwrap();
        assert_eq!(back, grid);
    }

    #[test]
    fn saved_pixels_and_row_order() {
        let mut grid = OccupancyGrid::new(2, 2, 1.0, Point2::new(0.0, 0.0), CellState::Free);
        grid.set(grid.index(Cell { x: 0, y: 1 }), CellState::Occupied); // top-left
        grid.set(grid.index(Cell { x: 1, y: 0 }), CellState::Unknown); // bottom-right
        let bytes = to_pgm_bytes(&grid);
        let pgm = parse_pgm(&bytes, "t.pgm").unwrap();
        assert_eq!((pgm.width(), pgm.height(), pgm.max_value()), (2, 2, 255));
        assert_eq!(
            pgm.pixels(),
            &[OCCUPIED_PIXEL, FREE_PIXEL, FREE_PIXEL, UNKNOWN_PIXEL]
        );
    }

    #[test]
    fn row_flip() {
        // 3 wide, 2 high; the black pixel is in the top image row, column 2.
        let pgm = parse_pgm(b"P2\n3 2\n255\n255 255 0\n255 255 255\n", "t.pgm").unwrap();
        let grid = grid_from_pgm(&pgm, &meta(false, 0.65, 0.196));
        assert_eq!(grid.state(grid.index(Cell { x: 2, y: 1 })), CellState::Occupied);
        assert_eq!(grid.blocked_count(), 1);
    }

    #[test]
    fn trinary_thresholds() {
        let m = meta(false, 0.65, 0.196);
        assert_eq!(classify(0, 255, &m), CellState::Occupied);
        assert_eq!(classify(254, 255, &m), CellState::Free);
        assert_eq!(
            classify(205, 255, &m),
            CellState::Unknown,
            "occ 50/255 = 0.19608 is not < 0.196"
        );
        assert_eq!(classify(206, 255, &m), CellState::Free, "occ 49/255 = 0.19216");
        // occ = 89/255 = 0.349 > 0.3 -> occupied with a lower threshold, unknown with the default.
        assert_eq!(classify(166, 255, &meta(false, 0.3, 0.1)), CellState::Occupied);
        assert_eq!(classify(166, 255, &m), CellState::Unknown);
        // Exactly at a threshold is neither above nor below: unknown.
        assert_eq!(
            classify(51, 255, &meta(false, 0.8, 0.1)),
            CellState::Unknown,
            "occ = 204/255 = 0.8"
        );
        // A maxval below 255 scales: p = max is white.
        assert_eq!(classify(15, 15, &m), CellState::Free);
        assert_eq!(classify(0, 15, &m), CellState::Occupied);
    }

    #[test]
    fn negate() {
        let m = meta(true, 0.65, 0.196);
        assert_eq!(classify(255, 255, &m), CellState::Occupied);
        assert_eq!(classify(0, 255, &m), CellState::Free);
        assert_eq!(classify(128, 255, &m), CellState::Unknown);
        let dir = tempfile::tempdir().unwrap();
        write(dir.path(), "m.pgm", b"P5 2 1 255\n\xff\x00");
        let yaml = write(
            dir.path(),
            "m.yaml",
            YAML.replace("negate: 0", "negate: true").as_bytes(),
        );
        let grid = load(&yaml).unwrap();
        assert_eq!(grid.cells(), &[CellState::Occupied, CellState::Free]);
        assert_eq!(grid.origin_m(), Point2::new(-1.5, 2.0));
        assert_eq!(grid.resolution_m(), 0.05);
        let yaml = write(
            dir.path(),
            "m.yaml",
            YAML.replace("negate: 0", "negate: 1").as_bytes(),
        );
        assert_eq!(
            load(&yaml).unwrap().cells(),
            &[CellState::Occupied, CellState::Free]
        );
    }

    #[test]
    fn p2_with_comments() {
        let text = b"P2\n# a comment\n# another one\n3 # width\n2\n# before maxval\n15\n0 7 15\n15 15 0\n";
        let pgm = parse_pgm(text, "c.pgm").unwrap();
        assert_eq!((pgm.width(), pgm.height(), pgm.max_value()), (3, 2, 15));
        assert_eq!(pgm.pixels(), &[0, 7, 15, 15, 15, 0]);
    }

    #[test]
    fn p5_with_comment_in_header() {
        let pgm = parse_pgm(b"P5\n# made by hand\n2 2\n255\n\x00\x0a\x0d\x20", "c.pgm").unwrap();
        // The data may contain bytes that look like whitespace.
        assert_eq!(pgm.pixels(), &[0, 10, 13, 32]);
    }

    #[test]
    fn absolute_image_path_and_mode() {
        let dir = tempfile::tempdir().unwrap();
        let image = write(dir.path(), "abs.pgm", b"P5 1 1 255\n\x00");
        let sub = dir.path().join("sub");
        std::fs::create_dir(&sub).unwrap();
        let text = YAML.replace("image: m.pgm", &format!("image: {}", image.display())) + "mode: trinary\n";
        let yaml = write(&sub, "m.yaml", text.as_bytes());
        assert_eq!(load(&yaml).unwrap().cells(), &[CellState::Occupied]);
    }

    #[test]
    fn pgm_errors() {
        let err = |bytes: &[u8]| match parse_pgm(bytes, "x.pgm") {
            Err(MapError::Pgm { file, problem }) => {
                assert_eq!(file, "x.pgm");
                problem
            }
            other => panic!("expected a PGM error, got {other:?}"),
        };
        assert_eq!(err(b"P6 1 1 255\n\x00"), PgmProblem::BadMagic("P6".into()));
        assert_eq!(err(b""), PgmProblem::BadMagic(String::new()));
        assert!(matches!(err(b"P5 1"), PgmProblem::BadHeader(m) if m == "missing height"));
        assert!(matches!(err(b"P2 a 1 255\n0"), PgmProblem::BadHeader(m) if m.contains("width")));
        assert_eq!(err(b"P5 2 1 65535\n\x00\x00"), PgmProblem::MaxValue(65535));
        assert_eq!(err(b"P5 0 1 255\n"), PgmProblem::Empty { width: 0, height: 1 });
        // Too few samples and too many, in the binary (P5) and the plain (P2) encoding.
        let truncated = PgmProblem::Truncated {
            width: 2,
            height: 2,
            expected: 4,
            found: 3,
        };
        let trailing = PgmProblem::TrailingData {
            width: 1,
            height: 1,
            expected: 1,
            found: 2,
        };
        for (bytes, problem) in [
            (&b"P5 2 2 255\n\x00\x00\x00"[..], &truncated),
            (b"P2 2 2 255\n0 0 0", &truncated),
            (b"P5 1 1 255\n\x00\x00", &trailing),
            (b"P2 1 1 255\n0 0\n", &trailing),
        ] {
            assert_eq!(&err(bytes), problem, "{:?}", String::from_utf8_lossy(bytes));
        }
        assert_eq!(
            err(b"P2 2 1 255\n0 x"),
            PgmProblem::BadSample {
                index: 1,
                text: "x".into()
            }
        );
        assert_eq!(
            err(b"P2 2 1 100\n0 101"),
            PgmProblem::SampleAboveMax {
                index: 1,
                value: 101,
                max_value: 100
            }
        );
        assert_eq!(
            err(b"P5 1 1 100\n\xc8"),
            PgmProblem::SampleAboveMax {
                index: 0,
                value: 200,
                max_value: 100
            }
        );
        let msg = parse_pgm(b"P5 2 2 255\n\x00", "x.pgm").unwrap_err().to_string();
        assert_eq!(
            msg,
            "x.pgm: truncated data: a 2 x 2 image needs 4 pixel samples, found 1"
        );
    }

    #[test]
    fn yaml_errors() {
        let parse = |text: &str| parse_yaml(text, "m.yaml").unwrap_err();
        match parse(&format!("{YAML}colour: red\n")) {
            MapError::UnknownKey { file, key, line } => {
                assert_eq!((file.as_str(), key.as_str(), line), ("m.yaml", "colour", Some(7)));
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(parse(&YAML.replace("free_thresh: 0.196\n", "")),
            MapError::MissingKey { key, .. } if key == "free_thresh"));
        let e = parse(&format!("{YAML}mode: scale\n"));
        assert!(matches!(&e, MapError::UnsupportedMode { mode, .. } if mode == "scale"));
        assert!(e.to_string().contains("key `mode`"), "{e}");
        let e = parse(&YAML.replace("2.0, 0.0]", "2.0, 0.5]"));
        assert!(matches!(e, MapError::RotatedOrigin { yaw_rad, .. } if yaw_rad == 0.5));
        let e = parse(&YAML.replace("negate: 0", "negate: 2"));
        assert!(matches!(&e, MapError::InvalidValue { key: "negate", .. }), "{e}");
        assert!(e.to_string().contains("got `2`"), "{e}");
        let e = parse(&YAML.replace("resolution: 0.05", "resolution: 0"));
        assert!(matches!(
            e,
            MapError::InvalidValue {
                key: "resolution",
                ..
            }
        ));
        let e = parse(&YAML.replace("occupied_thresh: 0.65", "occupied_thresh: 1.5"));
        assert!(matches!(
            e,
            MapError::InvalidValue {
                key: "occupied_thresh",
                ..
            }
        ));
        let e = parse(&YAML.replace("free_thresh: 0.196", "free_thresh: 0.7"));
        assert!(matches!(
            e,
            MapError::InvalidValue {
                key: "free_thresh",
                ..
            }
        ));
        let e = parse(&YAML.replace("[-1.5, 2.0, 0.0]", "[-1.5, 2.0]"));
        assert!(matches!(&e, MapError::Yaml { key, .. } if key == "origin"), "{e}");
        let e = parse(&YAML.replace("resolution: 0.05", "resolution: fine"));
        assert!(
            matches!(&e, MapError::Yaml { key, line: Some(2), .. } if key == "resolution"),
            "{e}"
        );
        assert!(e.to_string().starts_with("m.yaml:2: key `resolution`: "), "{e}");
        // Integers are fine where numbers are expected.
        let m = parse_yaml(&YAML.replace("resolution: 0.05", "resolution: 1"), "m.yaml").unwrap();
        assert_eq!(m.resolution_m, 1.0);
    }

    #[test]
    fn load_errors() {
        let dir = tempfile::tempdir().unwrap();
        let yaml = write(dir.path(), "m.yaml", YAML.replace("m.pgm", "m.png").as_bytes());
        match load(&yaml).unwrap_err() {
            MapError::UnsupportedImage { file, extension } => {
                assert_eq!(extension, "png");
                assert!(file.ends_with("m.png"), "{file}");
            }
            other => panic!("{other:?}"),
        }
        let yaml = write(dir.path(), "m.yaml", YAML.as_bytes());
        assert!(matches!(load(&yaml).unwrap_err(), MapError::Io { file, .. } if file.ends_with("m.pgm")));
        write(dir.path(), "m.pgm", b"P5 2 2 255\n\x00");
        let e = load(&yaml).unwrap_err();
        assert!(
            matches!(
                &e,
                MapError::Pgm {
                    problem: PgmProblem::Truncated { .. },
                    ..
                }
            ),
            "{e}"
        );
        assert!(matches!(
            load(&dir.path().join("none.yaml")),
            Err(MapError::Io { .. })
        ));
    }

    #[test]
    fn save_errors_and_quoting() {
        let dir = tempfile::tempdir().unwrap();
        let empty = OccupancyGrid::new(0, 3, 0.1, Point2::new(0.0, 0.0), CellState::Free);
        assert!(matches!(
            save(&empty, &dir.path().join("e.yaml")),
            Err(MapError::InvalidValue { .. })
        ));
        let grid = OccupancyGrid::new(1, 1, 0.1, Point2::new(0.0, 0.0), CellState::Free);
        assert!(matches!(
            save(&grid, &dir.path().join("e.pgm")),
            Err(MapError::InvalidValue { .. })
        ));
        assert_eq!(yaml_string("my map: \"x\".pgm"), "\"my map: \\\"x\\\".pgm\"");
        let yaml = dir.path().join("my map: #1.yaml");
        save(&grid, &yaml).unwrap();
        assert_eq!(load(&yaml).unwrap(), grid);
    }
}
