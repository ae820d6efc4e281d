//! GBNF grammars (llama.cpp's grammar format) generated from the answer schemas of [`crate::decision`], so a
//! model decoding under them can only write an answer the schema admits: an existing candidate index, an
//! allowed buffer, waypoints inside the arena's bounding digits.
//!
//! The layout is fixed, one space after each `:` and `,` and no other whitespace, and only the required
//! fields are generated (the optional `reason` is left out): a small model spends its time on tokens, and
//! a free-whitespace grammar lets it write many. The subset of JSON Schema understood is the one the
//! answer schemas use: objects with `properties` and `required`, `enum` of strings or integers, integers,
//! numbers with `minimum`/`maximum`, strings with `maxLength`, and arrays with `items` or `prefixItems`
//! and `minItems`/`maxItems`.

use serde_json::Value;

/// Digits after the decimal point a number may have.
const FRACTION_DIGITS: usize = 3;
/// Longest string when a schema sets no `maxLength`, characters.
const STRING_FALLBACK_CHARS: usize = 300;

/// A schema construct the generator does not support, and where it is.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("cannot make a grammar for {at}: {what}")]
pub struct GrammarError {
    /// A JSON pointer to the construct.
    pub at: String,
    /// What is unsupported.
    pub what: String,
}

/// The GBNF grammar, with start rule `root`, of the answers `schema` admits.
pub fn gbnf(schema: &Value) -> Result<String, GrammarError> {
    let mut rules = Vec::new();
    let root = expression(schema, "", &mut rules)?;
    let mut text = format!("root ::= {root}\n");
    for (name, body) in rules {
        text.push_str(&format!("{name} ::= {body}\n"));
    }
    Ok(text)
}

/// A GBNF string literal of `text`.
fn literal(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn unsupported(at: &str, what: impl Into<String>) -> GrammarError {
    GrammarError {
        at: if at.is_empty() { "/".into() } else { at.into() },
        what: what.into(),
    }
}

fn count(schema: &Value, key: &str) -> Option<usize> {
    schema
        .get(key)
        .and_then(Value::as_u64)
        .and_then(|n| usize::try_from(n).ok())
}

/// The grammar expression of `schema` at pointer `at`; helper rules are appended to `rules`.
fn expression(schema: &Value, at: &str, rules: &mut Vec<(String, String)>) -> Result<String, GrammarError> {
    if let Some(values) = schema.get("enum").and_then(Value::as_array) {
        let alternatives = values
            .iter()
            .map(|v| match v {
                Value::String(_) | Value::Number(_) => Ok(literal(&v.to_string())),
                other => Err(unsupported(at, format!("an enum value {other}"))),
            })
            .collect::<Result<Vec<_>, _>>()?;
        if alternatives.is_empty() {
            return Err(unsupported(at, "an empty enum admits nothing"));
        }
        return Ok(format!("({})", alternatives.join(" | ")));
    }
    match schema.get("type").and_then(Value::as_str) {
        Some("object") => object(schema, at, rules),
        Some("array") => array(schema, at, rules),
        Some("integer") => Ok(r#""-"? [0-9]{1,9}"#.into()),
        Some("number") => Ok(number(schema)),
        Some("string") => {
            let most = count(schema, "maxLength").unwrap_or(STRING_FALLBACK_CHARS);
            Ok(format!(r#""\"" [^"\\\x00-\x1f]{{0,{most}}} "\"""#))
        }
        other => Err(unsupported(at, format!("type {other:?}"))),
    }
}

/// A decimal number with as many integer digits as `maximum` needs, a minus sign only if `minimum` is
/// negative, and up to [`FRACTION_DIGITS`] decimals. The bounds themselves are the caller's to check.
fn number(schema: &Value) -> String {
    let max = schema.get("maximum").and_then(Value::as_f64).unwrap_or(1e9);
    let min = schema.get("minimum").and_then(Value::as_f64).unwrap_or(-1e9);
    let magnitude = max.abs().max(min.abs()).max(1.0);
    let digits = (magnitude.log10().floor() as usize + 1).min(9);
    let sign = if min < 0.0 { r#""-"? "# } else { "" };
    format!(r#"{sign}[0-9]{{1,{digits}}} ("." [0-9]{{1,{FRACTION_DIGITS}}})?"#)
}

fn object(schema: &Value, at: &str, rules: &mut Vec<(String, String)>) -> Result<String, GrammarError> {
    let properties = schema
        .get("properties")
        .and_then(Value::as_object)
        .ok_or_else(|| unsupported(at, "an object without properties"))?;
    let required: Vec<&str> = schema
        .get("required")
        .and_then(Value::as_array)
        .map(|r| r.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let mut parts = Vec::new();
    // In the properties' order (the schemas are written in the paper's order), required ones only.
    for (key, value) in properties.iter().filter(|(k, _)| required.contains(&k.as_str())) {
        let inner = expression(value, &format!("{at}/properties/{key}"), rules)?;
        let separator = if parts.is_empty() { "{" } else { ", " };
        parts.push(format!("{} {inner}", literal(&format!("{separator}\"{key}\": "))));
    }
    if parts.is_empty() {
        return Ok(literal("{}"));
    }
    parts.push(literal("}"));
    Ok(parts.join(" "))
}

fn array(schema: &Value, at: &str, rules: &mut Vec<(String, String)>) -> Result<String, GrammarError> {
    if let Some(items) = schema.get("prefixItems").and_then(Value::as_array) {
        // A fixed tuple: every prefix item, in order.
        let parts = items
            .iter()
            .enumerate()
            .map(|(k, item)| expression(item, &format!("{at}/prefixItems/{k}"), rules))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(format!(r#""[" {} "]""#, parts.join(r#" ", " "#)));
    }
    let item = schema
        .get("items")
        .ok_or_else(|| unsupported(at, "an array without items or prefixItems"))?;
    let body = expression(item, &format!("{at}/items"), rules)?;
    let name = format!("item{}", rules.len() + 1);
    rules.push((name.clone(), body));
    let least = count(schema, "minItems").unwrap_or(0);
    let most = count(schema, "maxItems");
    if most.is_some_and(|m| m < least) {
        return Err(unsupported(at, "maxItems below minItems"));
    }
    let more = match (least, most) {
        (0, Some(0)) => return Ok(literal("[]")),
        (_, Some(m)) => format!("{{{},{}}}", least.saturating_sub(1), m - 1),
        (_, None) => format!("{{{},}}", least.saturating_sub(1)),
    };
    let list = format!(r#"{name} ("," " " {name}){more}"#);
    Ok(if least == 0 {
        format!(r#""[" ({list})? "]""#)
    } else {
        format!(r#""[" {list} "]""#)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::decision::{decision_schema, waypoint_schema, DecisionSpace};

    #[test]
    fn the_decision_grammar_lists_exactly_the_admissible_indices_and_buffers() {
        let space = DecisionSpace {
            candidates: 3,
            buffers_cells: vec![0, 10],
        };
        assert_eq!(
            gbnf(&decision_schema(&space)).unwrap(),
            concat!(
                r#"root ::= "{\"mode\": " ("\"candidate_selection\"") ", \"selected_candidate\": " "#,
                r#"("0" | "1" | "2") ", \"buffer\": " ("0" | "10") "}""#,
                "\n"
            )
        );
    }

    #[test]
    fn the_waypoint_grammar_bounds_the_count_and_the_digits() {
        let text = gbnf(&waypoint_schema([1.0, 12.5], 12)).unwrap();
        assert_eq!(
            text,
            concat!(
                r#"root ::= "{\"mode\": " ("\"waypoint_plan\"") ", \"waypoints\": " "[" item1 ("," " " item1){0,11} "]" "}""#,
                "\n",
                r#"item1 ::= "[" [0-9]{1,1} ("." [0-9]{1,3})? ", " [0-9]{1,2} ("." [0-9]{1,3})? "]""#,
                "\n"
            )
        );
    }

    #[test]
    fn unsupported_constructs_are_named_with_their_place() {
        let schema = serde_json::json!({
            "type": "object",
            "properties": {"choice": {"type": "boolean"}},
            "required": ["choice"]
        });
        let e = gbnf(&schema).unwrap_err();
        assert_eq!(e.at, "/properties/choice");
        assert!(e.to_string().contains("boolean"), "{e}");
        let empty = serde_json::json!({"enum": []});
        assert!(gbnf(&empty).unwrap_err().what.contains("empty enum"));
    }
}
