//! Moving AI grid benchmarks (Sturtevant 2012): load `.map` files as occupancy grids and `.scen` files as
//! start/goal queries with their optimal lengths, for golden tests and benchmarks of the planner.
//!
//! A `.map` file is four header lines, `type octile`, `height H`, `width W`, `map`, then H rows of W
//! characters: `.` `G` `S` are passable ([`CellState::Free`]), `@` `O` `T` `W` blocked
//! ([`CellState::Occupied`]). Line ends may be LF or CRLF and the last row may lack one. In the file (0, 0)
//! is the top-left cell and x is the column; the grid has (0, 0) at the lower left, so file row `r` becomes
//! grid row `H - 1 - r`. The grid has a resolution of 1 m and its origin at (0, 0).
//!
//! A `.scen` file starts with `version 1` (or `version 1.0`), then one row per query:
//! `bucket map map_width map_height start_x start_y goal_x goal_y optimal_length`, coordinates in the
//! file's frame. The fields are tab-separated (the current layout, where a map name may hold spaces) or,
//! in a row without a tab, separated by spaces (the older layout of many published `version 1.0`
//! files). [`Query`] holds them converted to grid cells.
//!
//! Both files are read only if regular and at most [`crate::limits::MAX_MOVINGAI_BYTES`] long, and a map
//! is built only if its header's width x height is within the grid limit.

use std::path::Path;

use crate::geometry::Point2;
use crate::grid::{Cell, CellState, OccupancyGrid};
use crate::input::{read_text, ReadError};
use crate::limits::{self, GridTooLarge};

/// One start/goal pair of a `.scen` file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Query {
    /// The difficulty bucket (optimal length / 4, rounded down, in the published files).
    pub bucket: u32,
    /// Start cell, in the grid's frame (row 0 at the bottom).
    pub start: Cell,
    /// Goal cell, in the grid's frame (row 0 at the bottom).
    pub goal: Cell,
    /// Length of a shortest 8-connected path without corner cutting, in cells (straight 1, diagonal
    /// sqrt 2), as printed in the file (4 to 6 significant digits).
    pub optimal_length: f64,
}

/// What is wrong on one line of a `.map` or `.scen` file.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum MovingAiProblem {
    /// A header line other than the one expected (or the end of the file).
    #[error("expected `{expected}`, found `{found}`")]
    Header {
        /// What the line should be, e.g. `height H`.
        expected: &'static str,
        /// What it is.
        found: String,
    },
    /// A map `type` other than `octile`.
    #[error("map type `{0}` is not supported; only `octile` is")]
    UnsupportedType(String),
    /// A map larger than the grid limit.
    #[error(transparent)]
    GridTooLarge(#[from] GridTooLarge),
    /// A height or width that is not a positive whole number.
    #[error("{key} must be a positive whole number, got `{text}`")]
    BadDimension {
        /// `height` or `width`.
        key: &'static str,
        /// The text found.
        text: String,
    },
    /// A character that is no terrain type.
    #[error(
        "column {column}: unknown terrain {ch:?}; passable are `.` `G` `S`, blocked are `@` `O` `T` `W`"
    )]
    BadTerrain {
        /// Column, 1-based.
        column: usize,
        /// The character.
        ch: char,
    },
    /// A map row of the wrong length.
    #[error("map row has {found} characters, expected {expected} (the width)")]
    RowLength {
        /// The map's width.
        expected: usize,
        /// Characters in the row.
        found: usize,
    },
    /// The file ends before the last map row.
    #[error("the map ends after {found} of {expected} rows")]
    MissingRows {
        /// The map's height.
        expected: usize,
        /// Rows present.
        found: usize,
    },
    /// Text after the last map row.
    #[error("unexpected text after the last of the {height} map rows")]
    TrailingText {
        /// The map's height.
        height: usize,
    },
    /// A `.scen` file whose first line is not `version 1`.
    #[error("expected `version 1`, found `{0}`")]
    BadVersion(String),
    /// A query row without exactly nine fields.
    #[error("expected 9 fields separated by tabs, or by spaces in a row without a tab (bucket map map_width map_height start_x start_y goal_x goal_y optimal_length), found {0}")]
    FieldCount(usize),
    /// A field that is not a number of the right kind.
    #[error("field `{field}` must be {kind}, got `{text}`")]
    BadField {
        /// The field's name.
        field: &'static str,
        /// What it must be.
        kind: &'static str,
        /// The text found.
        text: String,
    },
    /// A query for a map of another size.
    #[error(
        "the query is for a {scen_width} x {scen_height} map, but the map is {map_width} x {map_height}"
    )]
    SizeMismatch {
        /// Width in the `.scen` row.
        scen_width: usize,
        /// Height in the `.scen` row.
        scen_height: usize,
        /// The map's width.
        map_width: usize,
        /// The map's height.
        map_height: usize,
    },
    /// A start or goal outside the map.
    #[error("{what} ({x}, {y}) is outside the {width} x {height} map")]
    OutOfBounds {
        /// `start` or `goal`.
        what: &'static str,
        /// Column in the file's frame.
        x: usize,
        /// Row in the file's frame (0 at the top).
        y: usize,
        /// The map's width.
        width: usize,
        /// The map's height.
        height: usize,
    },
}

/// Why a Moving AI file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum MovingAiError {
    /// The file could not be read: missing, not a regular file, too large, not UTF-8.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The cause.
        source: ReadError,
    },
    /// The file is malformed.
    #[error("{file}:{line}: {problem}")]
    Invalid {
        /// The file.
        file: String,
        /// Line, 1-based.
        line: usize,
        /// What is wrong.
        problem: MovingAiProblem,
    },
}

/// The file's lines, numbered from 1, without their `\n` or `\r\n` (the last may have none).
fn numbered_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .enumerate()
        .map(|(i, l)| (i + 1, l))
}

fn read(path: &Path) -> Result<(String, String), MovingAiError> {
    let file = path.display().to_string();
    match read_text(path, limits::MAX_MOVINGAI_BYTES, "max_movingai_bytes") {
        Ok(text) => Ok((text, file)),
        Err(source) => Err(MovingAiError::Io { file, source }),
    }
}

/// Load the `.map` file at `path` as an occupancy grid of at most `max_cells` cells.
pub fn load_map(path: &Path, max_cells: usize) -> Result<OccupancyGrid, MovingAiError> {
    let (text, file) = read(path)?;
    parse_map(&text, &file, max_cells)
}

/// Parse the text of a `.map` file, a grid of at most `max_cells` cells; `file_name` names it in
/// errors.
pub fn parse_map(text: &str, file_name: &str, max_cells: usize) -> Result<OccupancyGrid, MovingAiError> {
    let fail = |line, problem| MovingAiError::Invalid {
        file: file_name.to_string(),
        line,
        problem,
    };
    let mut lines = numbered_lines(text);
    // The next header line, which must be `key` followed by `values` words; a missing line is reported
    // as the end of the file, one line after the last.
    let mut header = |expected: &'static str, values: usize| {
        let (line, found) = match lines.next() {
            Some((line, found)) => (line, found),
            None => (text.lines().count() + 1, "end of file"),
        };
        let words: Vec<&str> = found.split_whitespace().collect();
        let key = expected.split(' ').next().unwrap_or(expected);
        if words.len() == 1 + values && words[0] == key {
            Ok((line, words.get(1).copied().unwrap_or("")))
        } else {
            Err(fail(
                line,
                MovingAiProblem::Header {
                    expected,
                    found: found.to_string(),
                },
            ))
        }
    };
    let (line, map_type) = header("type octile", 1)?;
    if map_type != "octile" {
        return Err(fail(line, MovingAiProblem::UnsupportedType(map_type.to_string())));
    }
    let mut dimension = |key: &'static str, expected| {
        let (line, value) = header(expected, 1)?;
        match value.parse::<usize>() {
            Ok(n) if n > 0 => Ok((line, n)),
            _ => Err(fail(
                line,
                MovingAiProblem::BadDimension {
                    key,
                    text: value.to_string(),
                },
            )),
        }
    };
    let (_, height) = dimension("height", "height H")?;
    let (width_line, width) = dimension("width", "width W")?;
    limits::grid_cells(width, height, max_cells).map_err(|e| fail(width_line, e.into()))?;
    let (header_end, _) = header("map", 0)?;

    // Cells in file order (top row first), grown row by row so a bogus header cannot allocate much.
    let mut file_cells = Vec::new();
    let mut rows = 0;
    for (line, row) in lines {
        if rows == height {
            if row.trim().is_empty() {
                continue;
            }
            return Err(fail(line, MovingAiProblem::TrailingText { height }));
        }
        let found = row.chars().count();
        if found != width {
            return Err(fail(
                line,
                MovingAiProblem::RowLength {
                    expected: width,
                    found,
                },
            ));
        }
        for (x, ch) in row.chars().enumerate() {
            file_cells.push(match ch {
                '.' | 'G' | 'S' => CellState::Free,
                '@' | 'O' | 'T' | 'W' => CellState::Occupied,
                _ => return Err(fail(line, MovingAiProblem::BadTerrain { column: x + 1, ch })),
            });
        }
        rows += 1;
    }
    if rows < height {
        let line = header_end + rows + 1;
        return Err(fail(
            line,
            MovingAiProblem::MissingRows {
                expected: height,
                found: rows,
            },
        ));
    }
    let mut grid = OccupancyGrid::new(width, height, 1.0, Point2::new(0.0, 0.0), CellState::Occupied);
    for (i, state) in file_cells.into_iter().enumerate() {
        let index = grid.index(Cell {
            x: i % width,
            y: height - 1 - i / width,
        });
        grid.set(index, state);
    }
    Ok(grid)
}

/// Load the `.scen` file at `path`, whose queries are on `grid` (the map loaded with [`load_map`]).
pub fn load_scen(path: &Path, grid: &OccupancyGrid) -> Result<Vec<Query>, MovingAiError> {
    let (text, file) = read(path)?;
    parse_scen(&text, &file, grid)
}

/// Parse the text of a `.scen` file whose queries are on `grid`; `file_name` names it in errors. Every
/// row's map size must be the grid's, and its start and goal inside it.
pub fn parse_scen(text: &str, file_name: &str, grid: &OccupancyGrid) -> Result<Vec<Query>, MovingAiError> {
    let fail = |line, problem| MovingAiError::Invalid {
        file: file_name.to_string(),
        line,
        problem,
    };
    let mut lines = numbered_lines(text);
    let (line, first) = lines.next().unwrap_or((1, ""));
    if !matches!(
        first.split_whitespace().collect::<Vec<_>>().as_slice(),
        ["version", "1" | "1.0"]
    ) {
        return Err(fail(line, MovingAiProblem::BadVersion(first.to_string())));
    }
    let (width, height) = (grid.width(), grid.height());
    let mut queries = Vec::new();
    for (line, row) in lines {
        if row.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = if row.contains('\t') {
            row.split('\t').map(str::trim).collect()
        } else {
            row.split_whitespace().collect()
        };
        let [bucket, _map, scen_width, scen_height, sx, sy, gx, gy, optimal] = fields.as_slice() else {
            return Err(fail(line, MovingAiProblem::FieldCount(fields.len())));
        };
        let bad = |field, kind, text: &str| {
            fail(
                line,
                MovingAiProblem::BadField {
                    field,
                    kind,
                    text: text.into(),
                },
            )
        };
        let whole = |field, text: &str| {
            text.parse::<usize>()
                .map_err(|_| bad(field, "a whole number", text))
        };
        let bucket = bucket
            .parse::<u32>()
            .map_err(|_| bad("bucket", "a whole number", bucket))?;
        let (scen_width, scen_height) = (whole("map_width", scen_width)?, whole("map_height", scen_height)?);
        if (scen_width, scen_height) != (width, height) {
            let problem = MovingAiProblem::SizeMismatch {
                scen_width,
                scen_height,
                map_width: width,
                map_height: height,
            };
            return Err(fail(line, problem));
        }
        let cell = |what, (x_field, x), (y_field, y)| {
            let (x, y) = (whole(x_field, x)?, whole(y_field, y)?);
            if x >= width || y >= height {
                return Err(fail(
                    line,
                    MovingAiProblem::OutOfBounds {
                        what,
                        x,
                        y,
                        width,
                        height,
                    },
                ));
            }
            Ok(Cell { x, y: height - 1 - y })
        };
        let (start, goal) = (
            cell("start", ("start_x", sx), ("start_y", sy))?,
            cell("goal", ("goal_x", gx), ("goal_y", gy))?,
        );
        let optimal_length = match optimal.parse::<f64>() {
            Ok(v) if v.is_finite() && v >= 0.0 => v,
            _ => return Err(bad("optimal_length", "a finite number of at least 0", optimal)),
        };
        queries.push(Query {
            bucket,
            start,
            goal,
            optimal_length,
        });
    }
    Ok(queries)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::limits::MAX_GRID_CELLS;

    const MAP: &str = "type octile\nheight 3\nwidth 4\nmap\n.@..\nGSTW\n..O.\n";

    fn problem(result: Result<impl std::fmt::Debug, MovingAiError>) -> (usize, MovingAiProblem) {
        match result {
            Err(MovingAiError::Invalid { line, problem, .. }) => (line, problem),
            other => panic!("expected an invalid-file error, got {other:?}"),
        }
    }

    #[test]
    fn small_map_flipped() {
        let grid = parse_map(MAP, "t.map", MAX_GRID_CELLS).unwrap();
        assert_eq!((grid.width(), grid.height()), (4, 3));
        assert_eq!(
            (grid.resolution_m(), grid.origin_m()),
            (1.0, Point2::new(0.0, 0.0))
        );
        let state = |x, y| grid.state(grid.index(Cell { x, y }));
        // File row 0 (".@..") is grid row 2.
        assert_eq!(state(1, 2), CellState::Occupied);
        assert_eq!(state(0, 2), CellState::Free);
        assert_eq!(
            [state(0, 1), state(1, 1), state(2, 1), state(3, 1)],
            [
                CellState::Free,
                CellState::Free,
                CellState::Occupied,
                CellState::Occupied
            ]
        );
        assert_eq!(state(2, 0), CellState::Occupied);
        assert_eq!(grid.blocked_count(), 4);
    }

    #[test]
    fn crlf_and_no_trailing_newline() {
        let lf = parse_map(MAP, "t.map", MAX_GRID_CELLS).unwrap();
        let crlf = MAP.replace('\n', "\r\n");
        assert_eq!(parse_map(&crlf, "t.map", MAX_GRID_CELLS).unwrap(), lf);
        assert_eq!(parse_map(crlf.trim_end(), "t.map", MAX_GRID_CELLS).unwrap(), lf);
        assert_eq!(parse_map(MAP.trim_end(), "t.map", MAX_GRID_CELLS).unwrap(), lf);
        assert_eq!(
            parse_map(&format!("{MAP}\n\n"), "t.map", MAX_GRID_CELLS).unwrap(),
            lf,
            "blank lines at the end"
        );
    }

    #[test]
    fn map_errors() {
        let e = parse_map(&MAP.replace("GSTW", "GS?W"), "t.map", MAX_GRID_CELLS).unwrap_err();
        assert_eq!(
            e.to_string(),
            "t.map:6: column 3: unknown terrain '?'; passable are `.` `G` `S`, blocked are `@` `O` `T` `W`"
        );
        assert_eq!(
            problem(parse_map(&MAP.replace("GSTW", "GST"), "t.map", MAX_GRID_CELLS)),
            (
                6,
                MovingAiProblem::RowLength {
                    expected: 4,
                    found: 3
                }
            )
        );
        assert_eq!(
            problem(parse_map(&MAP.replace("..O.\n", ""), "t.map", MAX_GRID_CELLS)),
            (
                7,
                MovingAiProblem::MissingRows {
                    expected: 3,
                    found: 2
                }
            )
        );
        assert_eq!(
            problem(parse_map(&format!("{MAP}....\n"), "t.map", MAX_GRID_CELLS)),
            (8, MovingAiProblem::TrailingText { height: 3 })
        );
        assert_eq!(
            problem(parse_map(&MAP.replace("octile", "tile"), "t.map", MAX_GRID_CELLS)),
            (1, MovingAiProblem::UnsupportedType("tile".into()))
        );
        assert_eq!(
            problem(parse_map(
                &MAP.replace("height 3", "height x"),
                "t.map",
                MAX_GRID_CELLS
            )),
            (
                2,
                MovingAiProblem::BadDimension {
                    key: "height",
                    text: "x".into()
                }
            )
        );
        assert_eq!(
            problem(parse_map(
                &MAP.replace("width 4", "width 0"),
                "t.map",
                MAX_GRID_CELLS
            )),
            (
                3,
                MovingAiProblem::BadDimension {
                    key: "width",
                    text: "0".into()
                }
            )
        );
        assert_eq!(
            problem(parse_map(
                &MAP.replace("height 3\nwidth 4", "width 4\nheight 3"),
                "t.map",
                MAX_GRID_CELLS
            )),
            (
                2,
                MovingAiProblem::Header {
                    expected: "height H",
                    found: "width 4".into()
                }
            )
        );
        assert_eq!(
            problem(parse_map("type octile\nheight 3\n", "t.map", MAX_GRID_CELLS)),
            (
                3,
                MovingAiProblem::Header {
                    expected: "width W",
                    found: "end of file".into()
                }
            )
        );
        assert_eq!(
            problem(parse_map("", "t.map", MAX_GRID_CELLS)),
            (
                1,
                MovingAiProblem::Header {
                    expected: "type octile",
                    found: "end of file".into()
                }
            )
        );
    }

    const SCEN: &str = "version 1\n0\tt.map\t4\t3\t0\t0\t3\t2\t3.41421356\n\
                        2\tt.map\t4\t3\t3\t0\t0\t1\t8\n";

    #[test]
    fn scen_flipped() {
        let grid = parse_map(MAP, "t.map", MAX_GRID_CELLS).unwrap();
        let queries = parse_scen(SCEN, "t.scen", &grid).unwrap();
        assert_eq!(
            queries,
            vec![
                Query {
                    bucket: 0,
                    start: Cell { x: 0, y: 2 },
                    goal: Cell { x: 3, y: 0 },
                    optimal_length: 3.41421356
                },
                Query {
                    bucket: 2,
                    start: Cell { x: 3, y: 2 },
                    goal: Cell { x: 0, y: 1 },
                    optimal_length: 8.0
                },
            ]
        );
        let crlf = SCEN.replace("version 1", "version 1.0").replace('\n', "\r\n");
        assert_eq!(parse_scen(crlf.trim_end(), "t.scen", &grid).unwrap(), queries);
        // The older layout: the same fields separated by spaces (once refused).
        let spaced = SCEN.replace("version 1", "version 1.0").replace('\t', "   ");
        assert_eq!(parse_scen(&spaced, "t.scen", &grid).unwrap(), queries);
    }

    #[test]
    fn a_map_beyond_the_grid_limit_is_refused_at_its_header() {
        let text = "type octile\nheight 100000\nwidth 100000\nmap\n";
        let (line, p) = problem(parse_map(text, "t.map", MAX_GRID_CELLS));
        assert_eq!(line, 3);
        assert!(
            matches!(
                p,
                MovingAiProblem::GridTooLarge(GridTooLarge {
                    cells: 10_000_000_000,
                    ..
                })
            ),
            "{p:?}"
        );
        assert!(problem(parse_map(MAP, "t.map", 11))
            .1
            .to_string()
            .contains("max_grid_cells"));
        parse_map(MAP, "t.map", 12).unwrap();
    }

    #[test]
    fn scen_errors() {
        let grid = parse_map(MAP, "t.map", MAX_GRID_CELLS).unwrap();
        let parse = |text: &str| problem(parse_scen(text, "t.scen", &grid));
        assert_eq!(
            parse("version 2\n"),
            (1, MovingAiProblem::BadVersion("version 2".into()))
        );
        assert_eq!(parse(""), (1, MovingAiProblem::BadVersion(String::new())));
        assert_eq!(
            parse(&SCEN.replace("\t8\n", "\n")),
            (3, MovingAiProblem::FieldCount(8))
        );
        assert_eq!(
            parse(&SCEN.replace("t.map\t4\t3\t3", "t.map\t5\t3\t3")),
            (
                3,
                MovingAiProblem::SizeMismatch {
                    scen_width: 5,
                    scen_height: 3,
                    map_width: 4,
                    map_height: 3
                }
            )
        );
        assert_eq!(
            parse(&SCEN.replace("\t3\t2\t3.4", "\t4\t2\t3.4")),
            (
                2,
                MovingAiProblem::OutOfBounds {
                    what: "goal",
                    x: 4,
                    y: 2,
                    width: 4,
                    height: 3
                }
            )
        );
        assert_eq!(
            parse(&SCEN.replace("\t0\t1\t8", "\t0\t-1\t8")),
            (
                3,
                MovingAiProblem::BadField {
                    field: "goal_y",
                    kind: "a whole number",
                    text: "-1".into()
                }
            )
        );
        let e = parse_scen(&SCEN.replace("\t8\n", "\tx\n"), "t.scen", &grid).unwrap_err();
        assert_eq!(
            e.to_string(),
            "t.scen:3: field `optimal_length` must be a finite number of at least 0, got `x`"
        );
    }

    /// The Moving AI maps shipped with this crate, in `tests/data/movingai`.
    const DATA_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/movingai");

    #[test]
    fn real_benchmark_files() {
        let dir = Path::new(DATA_DIR);
        assert!(
            dir.is_dir(),
            "Moving AI data not found at {} (tests/data/movingai of semnav-core)",
            dir.display()
        );
        let expected = [
            ("arena", 49, 49, 160),
            ("brc202d", 530, 481, 2519),
            ("Berlin_0_512", 512, 512, 1870),
            ("maze512-8-0", 512, 512, 6470),
            ("random512-20-0", 512, 512, 1780),
            ("32room_000", 512, 512, 2130),
            ("Berlin_0_1024", 1024, 1024, 3850),
        ];
        for (name, width, height, count) in expected {
            let grid = load_map(&dir.join(format!("{name}.map")), MAX_GRID_CELLS).unwrap();
            assert_eq!((grid.width(), grid.height()), (width, height), "{name}");
            let queries = load_scen(&dir.join(format!("{name}.map.scen")), &grid).unwrap();
            assert_eq!(queries.len(), count, "{name}");
            for (i, q) in queries.iter().enumerate() {
                assert!(
                    grid.is_free(grid.index(q.start)),
                    "{name} query {i}: start {:?} is blocked",
                    q.start
                );
                assert!(
                    grid.is_free(grid.index(q.goal)),
                    "{name} query {i}: goal {:?} is blocked",
                    q.goal
                );
                assert!(q.optimal_length >= 0.0);
            }
        }
    }
}

/// The length tolerance of the published optimal lengths (printed with 4 to 6 significant digits):
/// `1e-4 + 5e-6 * optimal`, in either direction.
pub fn tolerance(optimal_length: f64) -> f64 {
    1e-4 + 5e-6 * optimal_length
}

/// What the planner found for one benchmark query.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct QueryResult {
    /// Position of the query in the `.scen` file, from 0.
    pub query: usize,
    /// The published optimal length.
    pub optimal_length: f64,
    /// The length found, `None` if no path was found.
    pub length: Option<f64>,
    /// Cells expanded.
    pub expansions: usize,
    /// Search time, seconds.
    pub time_s: f64,
    /// Whether `length` is within [`tolerance`] of the optimal length.
    pub matches: bool,
}

/// Run every query with A* on `grid` (one reused search arena) and compare with the optimal lengths.
pub fn run_queries(grid: &OccupancyGrid, queries: &[Query]) -> Vec<QueryResult> {
    let mut arena = crate::astar::SearchArena::new();
    let mut path = Vec::new();
    queries
        .iter()
        .enumerate()
        .map(|(query, q)| {
            let started = std::time::Instant::now();
            let found = arena.search(grid, q.start, q.goal, &mut path);
            let time_s = started.elapsed().as_secs_f64();
            let (length, expansions) = match found {
                Ok(stats) => (Some(stats.length_cells), stats.expansions),
                Err(crate::astar::SearchError::Unreachable { expansions }) => (None, expansions),
                Err(_) => (None, 0),
            };
            let matches = length.is_some_and(|l| (l - q.optimal_length).abs() <= tolerance(q.optimal_length));
            QueryResult {
                query,
                optimal_length: q.optimal_length,
                length,
                expansions,
                time_s,
                matches,
            }
        })
        .collect()
}
