//! Where each key of a YAML document is: a map from key paths (`obstacles[1].rect.size`) to source
//! positions, so that checks made after deserialization can still name the line of what they reject.
//!
//! `serde_norway` gives positions only for its own errors; `yaml-rust2`'s marked event parser gives a
//! position for every node, which is all this index needs.

use std::collections::HashMap;
use yaml_rust2::parser::{Event, MarkedEventReceiver, Parser};
use yaml_rust2::scanner::Marker;

/// A position in the source text: line and column, both 1-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SourcePos {
    /// Line, 1-based.
    pub line: usize,
    /// Column, 1-based.
    pub column: usize,
}

/// Key path to source position of every mapping key and sequence item of one YAML document.
#[derive(Debug, Default)]
pub struct LineIndex {
    positions: HashMap<String, SourcePos>,
}

impl LineIndex {
    /// Index `text`. A document that does not parse gives an empty index (the deserializer reports it).
    pub fn new(text: &str) -> LineIndex {
        let mut builder = Builder::default();
        let mut parser = Parser::new_from_str(text);
        if parser.load(&mut builder, false).is_err() {
            return LineIndex::default();
        }
        LineIndex {
            positions: builder.positions,
        }
    }

    /// The position of `path`, or of its nearest indexed ancestor (`a.b[2].c` falls back to `a.b[2]`).
    pub fn find(&self, path: &str) -> Option<SourcePos> {
        let mut p = path;
        loop {
            if let Some(pos) = self.positions.get(p) {
                return Some(*pos);
            }
            let cut = p.rfind(['.', '['])?;
            p = &p[..cut];
        }
    }
}

enum Frame {
    Map { path: String, key: Option<String> },
    Seq { path: String, next: usize },
}

#[derive(Default)]
struct Builder {
    stack: Vec<Frame>,
    positions: HashMap<String, SourcePos>,
}

fn pos(mark: Marker) -> SourcePos {
    SourcePos {
        line: mark.line(),
        column: mark.col() + 1,
    }
}

impl Builder {
    /// The path of the value that starts here, recording sequence items' positions.
    fn value_path(&mut self, mark: Marker) -> String {
        match self.stack.last() {
            None => String::new(),
            Some(Frame::Map { path, key }) => join(path, key.as_deref().unwrap_or("")),
            Some(Frame::Seq { path, next }) => {
                let p = format!("{path}[{next}]");
                self.positions.entry(p.clone()).or_insert(pos(mark));
                p
            }
        }
    }

    fn value_done(&mut self) {
        match self.stack.last_mut() {
            Some(Frame::Map { key, .. }) => *key = None,
            Some(Frame::Seq { next, .. }) => *next += 1,
            None => {}
        }
    }
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

impl MarkedEventReceiver for Builder {
    fn on_event(&mut self, ev: Event, mark: Marker) {
        match ev {
            Event::Scalar(value, ..) => {
                if let Some(Frame::Map {
                    path,
                    key: key @ None,
                }) = self.stack.last_mut()
                {
                    let p = join(path, &value);
                    self.positions.entry(p).or_insert(pos(mark));
                    *key = Some(value);
                } else {
                    self.value_path(mark);
                    self.value_done();
                }
            }
            Event::Alias(_) => {
                self.value_path(mark);
                self.value_done();
            }
            Event::MappingStart(..) => {
                let path = self.value_path(mark);
                self.stack.push(Frame::Map { path, key: None });
            }
            Event::SequenceStart(..) => {
                let path = self.value_path(mark);
                self.stack.push(Frame::Seq { path, next: 0 });
            }
            Event::MappingEnd | Event::SequenceEnd => {
                self.stack.pop();
                self.value_done();
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indexes_keys_and_items() {
        let text = "a: 1\nb:\n  c: [1, 2]\n  d:\n    - x: 1\n    - x: 2\n      y: 3\n";
        let idx = LineIndex::new(text);
        assert_eq!(idx.find("a").map(|p| p.line), Some(1));
        assert_eq!(idx.find("b.c").map(|p| p.line), Some(3));
        assert_eq!(idx.find("b.d[1]").map(|p| p.line), Some(6));
        assert_eq!(idx.find("b.d[1].y").map(|p| p.line), Some(7));
        assert_eq!(
            idx.find("b.d[1].nope").map(|p| p.line),
            Some(6),
            "falls back to the parent"
        );
        assert_eq!(idx.find("zzz"), None);
    }
}
