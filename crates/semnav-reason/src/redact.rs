//! Secrets out of server text: a server may echo the request's headers in its body or its error, so
//! every text a backend passes on (answers, model names, error messages) goes through a [`Redactor`]
//! first, which replaces the API key in use and anything shaped like a credential (`Bearer <token>`,
//! `sk-...` keys) with [`REDACTED`] before it can reach a record, a log or the terminal.

use std::borrow::Cow;
use std::sync::LazyLock;

use regex::Regex;

/// What a secret is replaced with.
pub const REDACTED: &str = "[redacted]";

/// Credential shapes, whatever the key in use: an `Authorization: Bearer` value and OpenAI-style keys.
/// (A constant pattern: `shapes_of_credentials_are_redacted` proves it compiles.)
static CREDENTIAL: LazyLock<Result<Regex, regex::Error>> =
    LazyLock::new(|| Regex::new(r"(?i:\b(bearer)\s+)[A-Za-z0-9._~+/=-]+|\bsk-[A-Za-z0-9_-]{8,}"));

/// Replaces one API key (in its plain and JSON-escaped spellings) and every credential-shaped text.
#[derive(Clone, Default)]
pub struct Redactor {
    spellings: Vec<String>,
}

impl std::fmt::Debug for Redactor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Redactor(***)")
    }
}

impl Redactor {
    /// A redactor of `key` (none: credential shapes only).
    pub fn new(key: Option<&str>) -> Self {
        let mut spellings = Vec::new();
        if let Some(key) = key.filter(|k| !k.is_empty()) {
            spellings.push(key.to_string());
            // Some servers escape `/` in JSON strings.
            let escaped = key.replace('/', "\\/");
            if escaped != key {
                spellings.push(escaped);
            }
        }
        Redactor { spellings }
    }

    /// `text` without the key or anything credential-shaped.
    pub fn redact<'a>(&self, text: &'a str) -> Cow<'a, str> {
        let mut out = Cow::Borrowed(text);
        for secret in &self.spellings {
            if out.contains(secret.as_str()) {
                out = Cow::Owned(out.replace(secret.as_str(), REDACTED));
            }
        }
        // Were the pattern broken, nothing could be shown safely.
        let Ok(credential) = &*CREDENTIAL else {
            return Cow::Borrowed(REDACTED);
        };
        let replaced = match credential.replace_all(&out, |c: &regex::Captures<'_>| match c.get(1) {
            Some(bearer) => format!("{} {REDACTED}", bearer.as_str()),
            None => REDACTED.to_string(),
        }) {
            Cow::Borrowed(_) => None,
            Cow::Owned(replaced) => Some(replaced),
        };
        match replaced {
            Some(replaced) => Cow::Owned(replaced),
            None => out,
        }
    }

    /// [`Redactor::redact`] into an owned string.
    pub fn redact_owned(&self, text: String) -> String {
        let replaced = match self.redact(&text) {
            Cow::Borrowed(_) => None,
            Cow::Owned(replaced) => Some(replaced),
        };
        replaced.unwrap_or(text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_in_use_is_redacted_in_every_spelling() {
        let r = Redactor::new(Some("k3y/with-slash"));
        assert_eq!(
            r.redact(r#"{"echo": "api-key: k3y/with-slash", "json": "k3y\/with-slash"}"#),
            r#"{"echo": "api-key: [redacted]", "json": "[redacted]"}"#
        );
    }

    #[test]
    fn shapes_of_credentials_are_redacted() {
        assert!(CREDENTIAL.is_ok());
        let r = Redactor::new(None);
        assert_eq!(
            r.redact("authorization: Bearer abc.DEF-123_x=, then sk-proj-0123456789abcdef and sk-no"),
            "authorization: Bearer [redacted], then [redacted] and sk-no"
        );
        assert_eq!(r.redact("BEARER token"), "BEARER [redacted]");
    }

    #[test]
    fn clean_text_is_not_copied() {
        let r = Redactor::new(Some("secret-key"));
        let text = r#"{"mode":"candidate_selection","selected_candidate":1,"buffer":0}"#;
        assert!(matches!(r.redact(text), Cow::Borrowed(t) if t == text));
        assert_eq!(r.redact_owned(text.to_string()), text);
    }
}
