//! Text from users and servers (ids, labels, instructions, model answers, error messages) made safe to
//! print: control characters, which a terminal would act on (escape sequences that move the cursor,
//! recolour, retitle the window or clear the screen), are shown escaped as `\u{1b}`, never sent raw.

use std::borrow::Cow;

/// `text` with every control character but the line break and the tab escaped.
pub fn shown(text: &str) -> Cow<'_, str> {
    shown_in(text, |c| c == '\n' || c == '\t')
}

/// `text` on one line: every control character escaped, line breaks and tabs too.
pub fn shown_line(text: &str) -> Cow<'_, str> {
    shown_in(text, |_| false)
}

fn shown_in(text: &str, kept: impl Fn(char) -> bool) -> Cow<'_, str> {
    let escaped = |c: char| c.is_control() && !kept(c);
    if !text.chars().any(escaped) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if escaped(c) {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(
            shown("A\u{1b}[2J\u{9b}31m\u{7}B\nC\tD"),
            "A\\u{1b}[2J\\u{9b}31m\\u{7}B\nC\tD"
        );
        assert_eq!(shown_line("one\ntwo\r"), "one\\ntwo\\r");
        assert!(matches!(shown("plain goal B, café"), Cow::Borrowed(_)));
    }
}
