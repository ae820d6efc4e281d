//! serde YAML errors in the terms the file formats report: which key, where, and whether it was an
//! unknown key, a missing key or anything else (a syntax or type error, in the parser's words).
//!
//! Shared by the scenario format and the map_server map format, which both parse with `serde_norway`
//! through `serde_path_to_error`.

/// What kind of problem serde found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum YamlProblem {
    /// A key the format does not have (its name).
    UnknownKey(String),
    /// A required key that is absent (its name).
    MissingKey(String),
    /// Anything else, in the parser's words without its position.
    Other(String),
}

/// A serde YAML error located: the key path (`a.b[2].c`, empty for the document), line and column.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct LocatedYamlError {
    pub key: String,
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub problem: YamlProblem,
}

/// Classify a deserialization error; for unknown and missing keys the key path ends with that key.
pub(crate) fn locate(e: serde_path_to_error::Error<serde_norway::Error>) -> LocatedYamlError {
    let path = e.path().to_string();
    let path = if path == "." { String::new() } else { path };
    let inner = e.into_inner();
    let line = inner.location().map(|l| l.line());
    let column = inner.location().map(|l| l.column());
    let message = inner.to_string();
    // serde_norway puts the key path in front ("a.b: invalid type ...") and the position at the end.
    let message = match message.split_once(": ") {
        Some((head, rest)) if !head.contains(' ') => rest.to_string(),
        _ => message,
    };
    let message = match message.find(" at line ") {
        Some(cut) => message[..cut].to_string(),
        None => message,
    };
    // serde words these as "unknown field `x`, expected ..." and "missing field `x`".
    let quoted = |prefix: &str| {
        message
            .strip_prefix(prefix)
            .and_then(|r| r.split('`').next())
            .map(str::to_string)
    };
    let child = |k: &str| {
        if path.ends_with(k) {
            path.clone()
        } else if path.is_empty() {
            k.to_string()
        } else {
            format!("{path}.{k}")
        }
    };
    let (key, problem) = if let Some(k) = quoted("unknown field `").or_else(|| quoted("unknown variant `")) {
        (child(&k), YamlProblem::UnknownKey(k))
    } else if let Some(k) = quoted("missing field `") {
        (child(&k), YamlProblem::MissingKey(k))
    } else {
        (path, YamlProblem::Other(message))
    };
    LocatedYamlError {
        key,
        line,
        column,
        problem,
    }
}
