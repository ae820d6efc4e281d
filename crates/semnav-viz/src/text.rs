//! Bitmap text: tiny-skia draws no text, so labels are drawn from the 8x8 glyphs of `font8x8`, each set
//! bit a filled square of `scale` x `scale` pixels. ASCII only; any other character is drawn as `?`.
//!
//! ```
//! use semnav_viz::text::{draw_text, text_width, GLYPH_PX};
//! use tiny_skia::{Color, Pixmap};
//!
//! let mut pixmap = Pixmap::new(100, 20).unwrap();
//! draw_text(&mut pixmap, 2, 2, "goal A", 1, Color::BLACK);
//! assert_eq!(text_width("goal A", 2), 6 * 2 * GLYPH_PX);
//! ```

use font8x8::{UnicodeFonts, BASIC_FONTS};
use tiny_skia::{Color, Paint, Pixmap, Rect, Transform};

/// Side of a glyph at scale 1, pixels.
pub const GLYPH_PX: u32 = 8;

/// Width in pixels of `text` drawn at `scale`: 8 x scale per character.
pub fn text_width(text: &str, scale: u32) -> u32 {
    let chars = u32::try_from(text.chars().count()).unwrap_or(u32::MAX);
    chars.saturating_mul(GLYPH_PX).saturating_mul(scale.max(1))
}

/// Height in pixels of a line of text at `scale`.
pub fn text_height(scale: u32) -> u32 {
    GLYPH_PX * scale.max(1)
}

/// The 8x8 bitmap of `ch`: one byte per row from the top, bit 0 the leftmost pixel. Characters outside
/// printable ASCII get the bitmap of `?`.
pub fn glyph(ch: char) -> [u8; 8] {
    let ch = if ch.is_ascii() && !ch.is_ascii_control() {
        ch
    } else {
        '?'
    };
    BASIC_FONTS.get(ch).unwrap_or([0; 8])
}

/// Draw `text` with its top-left corner at pixel (`x`, `y`), glyphs scaled by `scale` (0 counts as 1), in
/// `color`. Pixels outside the pixmap are skipped. Returns the width drawn, as [`text_width`].
pub fn draw_text(pixmap: &mut Pixmap, x: i32, y: i32, text: &str, scale: u32, color: Color) -> u32 {
    let scale = scale.max(1);
    let s = scale as f32;
    let mut paint = Paint::default();
    paint.set_color(color);
    paint.anti_alias = false;
    let step = (GLYPH_PX * scale) as f32;
    for (k, ch) in text.chars().enumerate() {
        let gx = x as f32 + k as f32 * step;
        if gx >= pixmap.width() as f32 {
            break;
        }
        for (row, bits) in glyph(ch).iter().enumerate() {
            let gy = y as f32 + row as f32 * s;
            // One rectangle per run of set bits.
            let mut col = 0u32;
            while col < GLYPH_PX {
                if bits & (1 << col) == 0 {
                    col += 1;
                    continue;
                }
                let start = col;
                while col < GLYPH_PX && bits & (1 << col) != 0 {
                    col += 1;
                }
                let run = (col - start) as f32;
                if let Some(rect) = Rect::from_xywh(gx + start as f32 * s, gy, run * s, s) {
                    pixmap.fill_rect(rect, &paint, Transform::identity(), None);
                }
            }
        }
    }
    text_width(text, scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dark_pixels(pixmap: &Pixmap) -> usize {
        pixmap
            .pixels()
            .iter()
            .filter(|p| p.alpha() > 0 && p.red() < 128)
            .count()
    }

    #[test]
    fn draws_and_measures() {
        let mut pixmap = Pixmap::new(200, 40).unwrap();
        pixmap.fill(Color::WHITE);
        assert_eq!(dark_pixels(&pixmap), 0);
        let w = draw_text(&mut pixmap, 3, 4, "A1 b?", 2, Color::BLACK);
        assert_eq!(w, 8 * 2 * 5);
        assert_eq!(text_width("A1 b?", 2), 80);
        assert_eq!(text_width("abc", 1), 24);
        assert_eq!(text_width("", 3), 0);
        let marked = dark_pixels(&pixmap);
        assert!(marked > 50, "{marked} pixels marked");
        // Nothing outside the text's box.
        for y in 0..40u32 {
            for x in 0..200u32 {
                let p = pixmap.pixel(x, y).unwrap();
                let inside = (3..3 + 80).contains(&x) && (4..4 + 16).contains(&y);
                assert!(
                    inside || p.red() == 255,
                    "pixel ({x}, {y}) marked outside the text"
                );
            }
        }
        // Scale 2 marks four times the pixels of scale 1.
        let mut small = Pixmap::new(200, 40).unwrap();
        small.fill(Color::WHITE);
        draw_text(&mut small, 3, 4, "A1 b?", 1, Color::BLACK);
        assert_eq!(dark_pixels(&small) * 4, marked);
    }

    #[test]
    fn non_ascii_is_a_question_mark_and_clipping_is_safe() {
        assert_eq!(glyph('é'), glyph('?'));
        assert_eq!(glyph('\n'), glyph('?'));
        assert_ne!(glyph('A'), glyph('?'));
        assert_eq!(glyph(' '), [0; 8]);
        assert_eq!(text_width("né", 1), 16, "characters, not bytes");
        let mut pixmap = Pixmap::new(10, 10).unwrap();
        draw_text(&mut pixmap, -5, -3, "clipped text", 3, Color::BLACK);
        draw_text(&mut pixmap, 50, 50, "far away", 1, Color::BLACK);
    }
}
