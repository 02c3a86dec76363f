//! A small typesetter for worksheets: A4 pages of wrapped text, monospace math lines, matrices
//! as bracketed grids and answer lines, written to PDF with krilla.
//!
//! Layout happens first, into a list of drawing operations per page; the PDF is written at the
//! end. Glyphs are placed one by one from the fonts' own cmap and advances (skrifa), with no
//! shaping: the worksheet's text is Latin, Greek and math symbols, which need none. A
//! character the text font lacks is taken from the math font (√, subscripts, arrows).

use krilla::color::luma;
use krilla::geom::{PathBuilder, Point};
use krilla::metadata::Metadata;
use krilla::page::PageSettings;
use krilla::paint::{Fill, Stroke};
use krilla::text::{Font, GlyphId, KrillaGlyph};
use krilla::Document;
use skrifa::instance::{LocationRef, Size};
use skrifa::MetadataProvider;

/// A4, in points.
const PAGE: (f32, f32) = (595.0, 842.0);
const MARGIN: f32 = 56.0;
/// Text and math sizes, in points.
const BODY: f32 = 10.5;
const SMALL: f32 = 8.0;
const TITLE: f32 = 16.0;
const HEADING: f32 = 12.5;
const LINE: f32 = 1.38;

/// Which of the two fonts a run of text is set in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    Text,
    Math,
}

/// One face: krilla's font for the PDF, and its bytes for skrifa's measurements.
#[derive(Clone)]
struct FontFace {
    pdf: Font,
    data: &'static [u8],
}

impl FontFace {
    fn new(data: &'static [u8]) -> Result<Self, String> {
        let pdf = Font::new(data.to_vec().into(), 0).ok_or("a font could not be read")?;
        Ok(Self { pdf, data })
    }

    /// The glyph of `ch` and its advance in ems, if the font has one.
    fn glyph(&self, ch: char) -> Option<(u32, f32)> {
        let font = skrifa::FontRef::new(self.data).ok()?;
        let id = font.charmap().map(ch)?;
        let upem = f32::from(
            font.metrics(Size::unscaled(), LocationRef::default())
                .units_per_em,
        );
        let advance = font
            .glyph_metrics(Size::unscaled(), LocationRef::default())
            .advance_width(id)?;
        Some((id.to_u32(), advance / upem))
    }
}

#[derive(Clone, Debug)]
enum Op {
    Text {
        x: f32,
        y: f32,
        size: f32,
        face: Face,
        gray: u8,
        text: String,
    },
    Line {
        from: (f32, f32),
        to: (f32, f32),
        width: f32,
    },
}

/// Pages being laid out: a cursor moving down, a new page when one is full.
pub struct Sheet {
    text: FontFace,
    math: FontFace,
    pages: Vec<Vec<Op>>,
    /// The baseline of the next line, from the top of the page.
    y: f32,
    title: String,
}

impl Sheet {
    /// An empty sheet whose PDF is called `title`.
    pub fn new(title: &str) -> Result<Self, String> {
        Ok(Self {
            text: FontFace::new(epaint_default_fonts::UBUNTU_LIGHT)?,
            math: FontFace::new(epaint_default_fonts::HACK_REGULAR)?,
            pages: vec![Vec::new()],
            y: MARGIN,
            title: title.to_owned(),
        })
    }

    /// The width lines are set to.
    #[must_use]
    pub fn width() -> f32 {
        PAGE.0 - 2.0 * MARGIN
    }

    /// Starts a new page.
    pub fn new_page(&mut self) {
        self.pages.push(Vec::new());
        self.y = MARGIN;
    }

    /// Room for `height` more points on this page, or a new one.
    pub fn keep(&mut self, height: f32) {
        if self.y + height > PAGE.1 - MARGIN {
            self.new_page();
        }
    }

    /// Draws what `draw` draws on one page: on a new one when it does not fit in what is left
    /// of this one (and would fit on a page of its own). Measured by drawing it once on a
    /// scratch sheet.
    pub fn together(&mut self, draw: impl Fn(&mut Sheet)) {
        let mut scratch = Sheet {
            text: self.text.clone(),
            math: self.math.clone(),
            pages: vec![Vec::new()],
            y: MARGIN,
            title: String::new(),
        };
        draw(&mut scratch);
        let fits_a_page = scratch.pages.len() == 1;
        if fits_a_page && self.y + (scratch.y - MARGIN) > PAGE.1 - MARGIN {
            self.new_page();
        }
        draw(self);
    }

    /// Vertical space.
    pub fn space(&mut self, points: f32) {
        self.y += points;
    }

    /// The runs of `text` in `face`, each character in the face that has it (the other one
    /// else, `?` if neither does), with the width of each run at `size`.
    fn runs(&self, text: &str, face: Face, size: f32) -> Vec<(Face, String, f32)> {
        let mut runs: Vec<(Face, String, f32)> = Vec::new();
        // No bundled font has ᵀ: written ^T, as the app writes it.
        let text = text.replace('ᵀ', "^T");
        let (first, second) = match face {
            Face::Text => (Face::Text, Face::Math),
            Face::Math => (Face::Math, Face::Text),
        };
        for ch in text.chars() {
            let (face, ch, advance) = match self.face(first).glyph(ch) {
                Some((_, a)) => (first, ch, a),
                None => match self.face(second).glyph(ch) {
                    Some((_, a)) => (second, ch, a),
                    None => (first, '?', self.face(first).glyph('?').map_or(0.5, |g| g.1)),
                },
            };
            match runs.last_mut() {
                Some((f, s, w)) if *f == face => {
                    s.push(ch);
                    *w += advance * size;
                }
                _ => runs.push((face, ch.to_string(), advance * size)),
            }
        }
        runs
    }

    fn face(&self, face: Face) -> &FontFace {
        match face {
            Face::Text => &self.text,
            Face::Math => &self.math,
        }
    }

    /// The width of `text` set in `face` at `size`.
    #[must_use]
    pub fn measure(&self, text: &str, face: Face, size: f32) -> f32 {
        self.runs(text, face, size).iter().map(|r| r.2).sum()
    }

    /// Puts `text` on the current line at `x` (from the left margin), without moving down.
    pub fn put(&mut self, x: f32, text: &str, face: Face, size: f32, gray: u8) {
        let mut at = MARGIN + x;
        let y = self.y;
        for (face, run, width) in self.runs(text, face, size) {
            self.op(Op::Text {
                x: at,
                y,
                size,
                face,
                gray,
                text: run,
            });
            at += width;
        }
    }

    fn op(&mut self, op: Op) {
        if let Some(page) = self.pages.last_mut() {
            page.push(op);
        }
    }

    /// A paragraph: `text` wrapped to the width from `indent` on, a new page where needed.
    pub fn paragraph(&mut self, text: &str, face: Face, size: f32, indent: f32, gray: u8) {
        let width = Self::width() - indent;
        for line in self.wrap(text, face, size, width) {
            self.keep(size * LINE);
            self.y += size * LINE * 0.8;
            self.put(indent, &line, face, size, gray);
            self.y += size * LINE * 0.2;
        }
    }

    /// `text` broken into lines no wider than `width`: at spaces, and inside a word only when
    /// the word alone is wider.
    fn wrap(&self, text: &str, face: Face, size: f32, width: f32) -> Vec<String> {
        let mut lines = Vec::new();
        let mut line = String::new();
        for word in text.split(' ') {
            let candidate = if line.is_empty() {
                word.to_owned()
            } else {
                format!("{line} {word}")
            };
            if self.measure(&candidate, face, size) <= width || line.is_empty() {
                line = candidate;
            } else {
                lines.push(std::mem::take(&mut line));
                line = word.to_owned();
            }
            // A word wider than the line: cut it where it overflows.
            while self.measure(&line, face, size) > width && line.chars().count() > 1 {
                let mut cut = String::new();
                for ch in line.chars() {
                    cut.push(ch);
                    if self.measure(&cut, face, size) > width {
                        cut.pop();
                        break;
                    }
                }
                let rest: String = line.chars().skip(cut.chars().count().max(1)).collect();
                lines.push(cut);
                line = rest;
            }
        }
        if !line.is_empty() {
            lines.push(line);
        }
        lines
    }

    /// A matrix as a bracketed grid of right-aligned cells in the math font, at `indent`.
    pub fn matrix(&mut self, rows: &[Vec<String>], indent: f32) {
        let size = BODY;
        let columns = rows.first().map_or(0, Vec::len);
        let widths: Vec<f32> = (0..columns)
            .map(|c| {
                rows.iter()
                    .map(|r| self.measure(&r[c], Face::Math, size))
                    .fold(0.0, f32::max)
            })
            .collect();
        let gap = size;
        let total: f32 = widths.iter().sum::<f32>() + gap * (columns as f32 + 1.0);
        let height = rows.len() as f32 * size * LINE;
        self.keep(height + size);
        let (top, left) = (self.y + 2.0, MARGIN + indent);
        for row in rows {
            self.y += size * LINE * 0.8;
            let mut x = indent + gap;
            for (c, cell) in row.iter().enumerate() {
                let w = self.measure(cell, Face::Math, size);
                self.put(x + widths[c] - w, cell, Face::Math, size, 0);
                x += widths[c] + gap;
            }
            self.y += size * LINE * 0.2;
        }
        let bottom = self.y + 3.0;
        let right = left + total;
        let tick = 4.0;
        for (x, dir) in [(left, 1.0), (right, -1.0)] {
            self.op(Op::Line {
                from: (x, top),
                to: (x, bottom),
                width: 0.8,
            });
            for y in [top, bottom] {
                self.op(Op::Line {
                    from: (x, y),
                    to: (x + dir * tick, y),
                    width: 0.8,
                });
            }
        }
        self.y = bottom + 4.0;
    }

    /// "label: ______" to the right margin, with room to write above the line.
    pub fn answer_line(&mut self, label: &str, indent: f32) {
        let size = BODY;
        self.keep(size * 2.4);
        self.y += size * 1.9;
        self.put(indent, label, Face::Text, size, 0);
        let start = MARGIN + indent + self.measure(label, Face::Text, size) + 6.0;
        let y = self.y + 2.0;
        self.op(Op::Line {
            from: (start, y),
            to: (PAGE.0 - MARGIN, y),
            width: 0.5,
        });
        self.y += size * 0.5;
    }

    /// A thin rule across the page.
    pub fn rule(&mut self) {
        self.keep(8.0);
        self.y += 4.0;
        let y = self.y;
        self.op(Op::Line {
            from: (MARGIN, y),
            to: (PAGE.0 - MARGIN, y),
            width: 0.4,
        });
        self.y += 4.0;
    }

    /// The PDF: every page, with "page n of m" at the foot of each.
    pub fn finish(mut self) -> Result<Vec<u8>, String> {
        let count = self.pages.len();
        let footers: Vec<Vec<Op>> = (0..count)
            .map(|i| {
                let text = format!("{} · page {} of {count}", self.title, i + 1);
                let runs = self.runs(&text, Face::Text, SMALL);
                let mut x = MARGIN;
                runs.into_iter()
                    .map(|(face, run, width)| {
                        let op = Op::Text {
                            x,
                            y: PAGE.1 - MARGIN / 2.0,
                            size: SMALL,
                            face,
                            gray: 90,
                            text: run,
                        };
                        x += width;
                        op
                    })
                    .collect()
            })
            .collect();
        for (page, footer) in self.pages.iter_mut().zip(footers) {
            page.extend(footer);
        }
        let mut document = Document::new();
        document.set_metadata(
            Metadata::new()
                .title(self.title.clone())
                .language("en".to_owned())
                .creator("rotlab".to_owned()),
        );
        for ops in &self.pages {
            let settings = PageSettings::from_wh(PAGE.0, PAGE.1).ok_or("the page size")?;
            let mut page = document.start_page_with(settings);
            let mut surface = page.surface();
            for op in ops {
                match op {
                    Op::Text {
                        x,
                        y,
                        size,
                        face,
                        gray,
                        text,
                    } => {
                        let font = self.face(*face);
                        let mut glyphs = Vec::new();
                        let mut at = 0;
                        for ch in text.chars() {
                            let (id, advance) = font.glyph(ch).unwrap_or((0, 0.5));
                            let len = ch.len_utf8();
                            glyphs.push(KrillaGlyph {
                                glyph_id: GlyphId::new(id),
                                text_range: at..at + len,
                                x_advance: advance,
                                x_offset: 0.0,
                                y_offset: 0.0,
                                y_advance: 0.0,
                                location: None,
                            });
                            at += len;
                        }
                        surface.set_fill(Some(Fill {
                            paint: luma::Color::new(*gray).into(),
                            ..Fill::default()
                        }));
                        surface.draw_glyphs(
                            Point::from_xy(*x, *y),
                            &glyphs,
                            font.pdf.clone(),
                            text,
                            *size,
                            false,
                        );
                    }
                    Op::Line { from, to, width } => {
                        let mut path = PathBuilder::new();
                        path.move_to(from.0, from.1);
                        path.line_to(to.0, to.1);
                        if let Some(path) = path.finish() {
                            surface.set_fill(None);
                            surface.set_stroke(Some(Stroke {
                                width: *width,
                                ..Stroke::default()
                            }));
                            surface.draw_path(&path);
                            surface.set_stroke(None);
                        }
                    }
                }
            }
            surface.finish();
            page.finish();
        }
        document
            .finish()
            .map_err(|e| format!("the PDF could not be written: {e:?}"))
    }
}

/// How far in one indent step sets a line, in points.
const INDENT: f32 = 14.0;

/// The PDF of `blocks`, called `title`.
pub fn write(title: &str, blocks: &[super::Block]) -> Result<Vec<u8>, String> {
    let mut sheet = Sheet::new(title)?;
    for block in blocks {
        set(&mut sheet, block);
    }
    sheet.finish()
}

/// Sets one block on the sheet.
fn set(sheet: &mut Sheet, block: &super::Block) {
    use super::{Block, Style};
    let indent = |steps: &u8| f32::from(*steps) * INDENT;
    match block {
        Block::Text {
            text,
            style,
            indent: steps,
        } => {
            let (face, size, gray) = match style {
                Style::Title => (Face::Text, TITLE, 0),
                Style::Heading => (Face::Text, HEADING, 0),
                Style::Body => (Face::Text, BODY, 0),
                Style::Note => (Face::Text, BODY, 60),
                Style::Math => (Face::Math, BODY, 0),
                Style::Small => (Face::Text, SMALL, 90),
            };
            sheet.paragraph(text, face, size, indent(steps), gray);
        }
        Block::Matrix {
            cells,
            indent: steps,
        } => sheet.matrix(cells, indent(steps)),
        Block::AnswerLine {
            label,
            indent: steps,
        } => sheet.answer_line(label, indent(steps)),
        Block::Rule => sheet.rule(),
        Block::Space(points) => sheet.space(*points),
        Block::NewPage => sheet.new_page(),
        Block::Together(blocks) => sheet.together(|s| blocks.iter().for_each(|b| set(s, b))),
    }
}
