//! The YAML limits checked before a scenario is parsed: nesting depth and node count.
//!
//! The deserializer loads a whole document before it looks at it, and deeply nested flow collections
//! cost it time far worse than linear in the depth (200 KB of `[` took 43 s). This pass walks the
//! document's events with `yaml-rust2` and stops at the first event past either limit, so its own cost
//! is bounded by the limits, not by the file. A document this parser rejects is rejected here, with its
//! position: the deserializer never sees a document whose size was not checked.

use yaml_rust2::parser::{Event, Parser};

use super::{ParseOptions, Problem, ProblemKind};

/// `Ok` if `text` nests no deeper than `options.max_yaml_depth` and has at most
/// `options.max_yaml_nodes` nodes; otherwise the problem, at the event that went past the limit.
pub(super) fn check(text: &str, options: &ParseOptions) -> Result<(), Problem> {
    let mut parser = Parser::new_from_str(text);
    let (mut depth, mut nodes) = (0usize, 0usize);
    loop {
        let (event, mark) = parser.next_token().map_err(|e| Problem {
            line: Some(e.marker().line()),
            column: Some(e.marker().col() + 1),
            key: String::new(),
            // The scanner looks ahead through flow collections and gives up past 255 levels, deeper
            // than any depth limit: that is the depth problem, found early.
            kind: if e.info() == "recursion limit exceeded" {
                ProblemKind::TooDeep(options.max_yaml_depth)
            } else {
                ProblemKind::Syntax(e.info().to_string())
            },
        })?;
        let at = |kind| Problem {
            line: Some(mark.line()),
            column: Some(mark.col() + 1),
            key: String::new(),
            kind,
        };
        match event {
            Event::StreamEnd => return Ok(()),
            Event::MappingStart(..) | Event::SequenceStart(..) => {
                depth += 1;
                nodes += 1;
                if depth > options.max_yaml_depth {
                    return Err(at(ProblemKind::TooDeep(options.max_yaml_depth)));
                }
            }
            Event::MappingEnd | Event::SequenceEnd => depth = depth.saturating_sub(1),
            Event::Scalar(..) | Event::Alias(_) => nodes += 1,
            _ => {}
        }
        if nodes > options.max_yaml_nodes {
            return Err(at(ProblemKind::TooManyNodes(options.max_yaml_nodes)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What [`check`] finds in `text` when at most 2 levels of nesting and 6 nodes are allowed.
    fn kind(text: &str) -> Option<ProblemKind> {
        let small = ParseOptions {
            max_yaml_depth: 2,
            max_yaml_nodes: 6,
            ..ParseOptions::default()
        };
        check(text, &small).err().map(|p| p.kind)
    }

    #[test]
    fn depth_and_nodes_are_counted() {
        assert_eq!(kind("a: [1, 2]"), None, "a map holding a list: depth 2, 5 nodes");
        assert_eq!(kind("a: [[1]]"), Some(ProblemKind::TooDeep(2)));
        assert_eq!(kind("a: [1, 2, 3]"), None);
        assert_eq!(kind("a: [1, 2, 3, 4]"), Some(ProblemKind::TooManyNodes(6)));
        assert_eq!(kind("- - x\n"), None);
        assert_eq!(kind("- - - x\n"), Some(ProblemKind::TooDeep(2)));
    }

    #[test]
    fn stops_at_the_limit_not_at_the_end() {
        // 200,000 `[`: the scanner's look-ahead stops at the 256th, in microseconds rather than the
        // deserializer's minute.
        let text = "[".repeat(200_000);
        let p = check(&text, &ParseOptions::default()).unwrap_err();
        assert_eq!(p.kind, ProblemKind::TooDeep(32));
        assert_eq!(p.line, Some(1));
        // 33 levels, closed: the 33rd is past the limit.
        let text = format!("{}{}", "[".repeat(33), "]".repeat(33));
        let p = check(&text, &ParseOptions::default()).unwrap_err();
        assert_eq!((p.kind, p.column), (ProblemKind::TooDeep(32), Some(33)));
        let text = format!("{}{}", "[".repeat(32), "]".repeat(32));
        assert!(check(&text, &ParseOptions::default()).is_ok());
    }

    #[test]
    fn a_syntax_error_is_reported_with_its_position() {
        let p = check("a: [1\nb: 2\n", &ParseOptions::default()).unwrap_err();
        assert!(matches!(p.kind, ProblemKind::Syntax(_)), "{p:?}");
        assert!(p.line.is_some());
    }
}
