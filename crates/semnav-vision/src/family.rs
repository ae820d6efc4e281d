//! The printed appearance of tag36h11 tags, read from the AprilRobotics library's own family table
//! (so no code table is typed by hand): a 10 x 10 cell image per id, white outer ring, black border,
//! 6 x 6 data bits. The synthetic renderer draws these.
//!
//! This is the crate's only `unsafe`: reading the C library's static family struct once.

/// The cells of one tag, row 0 at the top of the printed tag; `true` is white.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TagPattern {
    /// Cells per side (10 for tag36h11).
    pub total_width: usize,
    /// Cells across the black border's outer edge (8 for tag36h11): the tag's nominal size.
    pub width_at_border: usize,
    /// Row-major cells, `total_width`^2, `true` white.
    pub white: Vec<bool>,
}

impl TagPattern {
    /// Whether the cell at column `x`, row `y` (from the top) is white.
    pub fn is_white(&self, x: usize, y: usize) -> bool {
        self.white.get(y * self.total_width + x).copied().unwrap_or(true)
    }
}

/// The tag36h11 family's codes and bit layout.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Tag36h11 {
    codes: Vec<u64>,
    bit_x: Vec<u32>,
    bit_y: Vec<u32>,
    width_at_border: usize,
    total_width: usize,
    reversed_border: bool,
}

impl Tag36h11 {
    /// The family as the C library defines it.
    #[allow(unsafe_code)]
    pub fn load() -> Tag36h11 {
        // SAFETY: `tag36h11_create` returns a freshly allocated, fully initialised family whose `codes`
        // points to `ncodes` static values and `bit_x`/`bit_y` to `nbits` values each (tag36h11.c). We
        // copy them out before `tag36h11_destroy` frees the struct, and never keep a pointer.
        unsafe {
            let fam = apriltag_sys::tag36h11_create();
            let f = &*fam;
            let codes = std::slice::from_raw_parts(f.codes, f.ncodes as usize).to_vec();
            let bit_x = std::slice::from_raw_parts(f.bit_x, f.nbits as usize).to_vec();
            let bit_y = std::slice::from_raw_parts(f.bit_y, f.nbits as usize).to_vec();
            let out = Tag36h11 {
                codes,
                bit_x,
                bit_y,
                width_at_border: f.width_at_border.max(0) as usize,
                total_width: f.total_width.max(0) as usize,
                reversed_border: f.reversed_border,
            };
            apriltag_sys::tag36h11_destroy(fam);
            out
        }
    }

    /// How many ids the family has.
    pub fn len(&self) -> usize {
        self.codes.len()
    }

    /// Whether the family has no ids (never, for tag36h11).
    pub fn is_empty(&self) -> bool {
        self.codes.is_empty()
    }

    /// The printed cells of tag `id`, as the library's `apriltag_to_image` draws them; `None` for an id
    /// outside the family.
    pub fn pattern(&self, id: u32) -> Option<TagPattern> {
        let code = *self.codes.get(id as usize)?;
        let tw = self.total_width;
        let mut white = vec![false; tw * tw];
        // The white ring just outside the black border (and everything beyond it).
        let white_border_width = self.width_at_border + if self.reversed_border { 0 } else { 2 };
        let white_start = (tw - white_border_width) / 2;
        let border_start = (tw - self.width_at_border) / 2;
        for y in 0..tw {
            for x in 0..tw {
                let inside_ring = |s: usize, w: usize| x > s && x + 1 < s + w && y > s && y + 1 < s + w;
                let in_white_ring = !inside_ring(white_start, white_border_width);
                white[y * tw + x] = in_white_ring;
            }
        }
        let nbits = self.bit_x.len();
        for i in 0..nbits {
            if code & (1u64 << (nbits - i - 1)) != 0 {
                let x = self.bit_x[i] as usize + border_start;
                let y = self.bit_y[i] as usize + border_start;
                if let Some(c) = white.get_mut(y * tw + x) {
                    *c = true;
                }
            }
        }
        Some(TagPattern {
            total_width: tw,
            width_at_border: self.width_at_border,
            white,
        })
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn tag36h11_has_the_known_layout() {
        let fam = Tag36h11::load();
        assert_eq!(fam.len(), 587);
        let p = fam.pattern(0).unwrap();
        assert_eq!((p.total_width, p.width_at_border), (10, 8));
        // Outer ring white, black border one cell in.
        for i in 0..10 {
            assert!(p.is_white(i, 0) && p.is_white(0, i) && p.is_white(i, 9) && p.is_white(9, i));
        }
        for i in 1..9 {
            assert!(!p.is_white(i, 1) && !p.is_white(1, i) && !p.is_white(i, 8) && !p.is_white(8, i));
        }
        assert!(fam.pattern(587).is_none());
    }
}
