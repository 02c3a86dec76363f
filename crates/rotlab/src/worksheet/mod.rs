//! Printable worksheets: a lesson's exercises on paper, and an answer key with the worked
//! solutions on pages of their own. The exercises come from the same generator as the app's
//! Practice part, and each names the link that opens it there (`practice.kind`,
//! `practice.number`), so the sheet, its key and the app agree.
//!
//! ```text
//! rotlab worksheet --lesson rotation-2d --count 6 --seed 3 --out sheet.pdf
//! ```
//!
//! Seed 0 gives each kind's first exercises, the ones with values worked by hand; another seed
//! starts further on (exercise 1000 × seed), where the grids are finer.
//!
//! The sheet is laid out once, as [`Block`]s, and written two ways: natively as a PDF
//! (`page.rs`, krilla), in the browser as a page to print (`html.rs`: the browser's print
//! dialog saves it as a PDF too).

#[cfg(target_arch = "wasm32")]
mod html;
#[cfg(not(target_arch = "wasm32"))]
mod page;

#[cfg(not(target_arch = "wasm32"))]
use std::path::{Path, PathBuf};

#[cfg(target_arch = "wasm32")]
pub use html::print;

use crate::lessons;
use crate::practice::{Exercise, Given, Input, Kind};
use crate::widgets::fmt_fixed;

/// How a line of the sheet is set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    Title,
    Heading,
    Body,
    /// Grey body text: the line for a name and a date.
    Note,
    /// The math font: a quaternion, a vector.
    Math,
    /// Small grey text: how an answer is counted, the link that opens it.
    Small,
}

/// The worksheet's content, in order, for a writer to set.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A paragraph, `indent` steps in (0, 1 or 2).
    Text {
        text: String,
        style: Style,
        indent: u8,
    },
    /// A matrix's entries, row by row, as a bracketed grid.
    Matrix { cells: Vec<Vec<String>>, indent: u8 },
    /// "label: ______" with room to write.
    AnswerLine { label: String, indent: u8 },
    /// A thin rule across the page.
    Rule,
    /// Vertical space, in points.
    Space(f32),
    /// What follows starts a new page.
    NewPage,
    /// Blocks kept on one page.
    Together(Vec<Block>),
}

fn text(text: impl Into<String>, style: Style, indent: u8) -> Block {
    Block::Text {
        text: text.into(),
        style,
        indent,
    }
}

/// The most exercises one worksheet holds.
pub const MOST: usize = 40;

/// Which exercises a worksheet holds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Worksheet {
    /// The lesson's id, e.g. `rotation-2d`.
    pub lesson: &'static str,
    /// Its essay section and title, for the heading.
    heading: String,
    /// The kinds, as indices into the lesson's kinds (the app shows them numbered from 1).
    pub kinds: Vec<usize>,
    pub count: usize,
    pub seed: u64,
}

/// The folder the app saves worksheets in: `$ROTLAB_WORKSHEET_DIR` if set, else the
/// downloads folder (`$XDG_DOWNLOAD_DIR`, or `~/Downloads` where it exists), else the home
/// folder, else the current one.
#[cfg(not(target_arch = "wasm32"))]
#[must_use]
pub fn default_folder() -> PathBuf {
    let from = |var: &str| std::env::var_os(var).map(PathBuf::from);
    if let Some(dir) = from("ROTLAB_WORKSHEET_DIR").or_else(|| from("XDG_DOWNLOAD_DIR")) {
        return dir;
    }
    let home = from("HOME").or_else(|| from("USERPROFILE"));
    match home {
        Some(home) if home.join("Downloads").is_dir() => home.join("Downloads"),
        Some(home) => home,
        None => PathBuf::from("."),
    }
}

/// Saves the app's worksheet of `lesson` (every kind twice, seed 0, as `rotlab worksheet
/// --lesson LESSON` with `--count` twice the kinds) in `folder`, written whole or not at all.
/// Returns the file's path.
#[cfg(not(target_arch = "wasm32"))]
pub fn save(lesson: &str, folder: &Path) -> Result<PathBuf, String> {
    let pdf = Worksheet::of_the_app(lesson)?.to_pdf()?;
    let path = folder.join(format!("rotlab-worksheet-{lesson}.pdf"));
    crate::cli::write_atomically(&path, &pdf).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// One exercise on the sheet.
pub struct Item {
    pub kind: usize,
    pub kind_name: &'static str,
    pub number: u64,
    pub exercise: Exercise,
}

impl Worksheet {
    /// The app's worksheet of `lesson`: every kind twice, seed 0 (`rotlab worksheet --lesson
    /// LESSON --count` twice the kinds).
    pub fn of_the_app(lesson: &str) -> Result<Self, String> {
        let kinds = lessons::all()
            .iter()
            .find(|l| l.id() == lesson)
            .map_or(0, |l| l.kinds().len());
        Self::new(lesson, None, (2 * kinds).clamp(1, MOST), 0)
    }

    /// A worksheet of `count` exercises of `lesson`, taking the kinds in turn (`kinds` numbered
    /// from 1 as in the app; all of them when `None`). Errors name what is wrong.
    pub fn new(
        lesson: &str,
        kinds: Option<&[usize]>,
        count: usize,
        seed: u64,
    ) -> Result<Self, String> {
        let mut all = lessons::all();
        let Some(found) = all.iter_mut().find(|l| l.id() == lesson) else {
            return Err(format!("there is no lesson called '{lesson}'"));
        };
        let (id, section, title) = (found.id(), found.section(), found.title());
        let available = found.kinds().len();
        if available == 0 {
            return Err(format!("'{id}' is a tool, with no exercises"));
        }
        let kinds = match kinds {
            None => (0..available).collect(),
            Some([]) => return Err("no kinds given".to_owned()),
            Some(list) => list
                .iter()
                .map(|&k| {
                    if (1..=available).contains(&k) {
                        Ok(k - 1)
                    } else {
                        Err(format!("'{id}' has kinds 1 to {available}, not {k}"))
                    }
                })
                .collect::<Result<Vec<_>, _>>()?,
        };
        if !(1..=MOST).contains(&count) {
            return Err(format!(
                "a worksheet holds 1 to {MOST} exercises, not {count}"
            ));
        }
        if seed > 1_000_000 {
            return Err(format!(
                "the seed is a whole number up to 1000000, not {seed}"
            ));
        }
        Ok(Self {
            lesson: id,
            heading: format!("{section} {title}"),
            kinds,
            count,
            seed,
        })
    }

    fn lesson_kinds(&self) -> &'static [Kind] {
        lessons::all()
            .iter()
            .find(|l| l.id() == self.lesson)
            .map_or(&[], |l| l.kinds())
    }

    /// The exercises, kinds taken in turn; within a kind each one after the last (as "Next
    /// exercise" goes), none the same as one already on the sheet.
    #[must_use]
    pub fn items(&self) -> Vec<Item> {
        let kinds = self.lesson_kinds();
        let mut next: Vec<u64> = self.kinds.iter().map(|_| self.seed * 1000).collect();
        let mut seen = std::collections::BTreeSet::new();
        let mut items = Vec::new();
        for i in 0..self.count {
            let slot = i % self.kinds.len();
            let k = self.kinds[slot];
            let kind = &kinds[k];
            let mut number = next[slot];
            for _ in 0..64 {
                if !seen.contains(&(k, kind.exercise(self.lesson, k, number).summary)) {
                    break;
                }
                number = kind.next_after(self.lesson, k, number);
            }
            let exercise = kind.exercise(self.lesson, k, number);
            seen.insert((k, exercise.summary.clone()));
            next[slot] = kind.next_after(self.lesson, k, number);
            items.push(Item {
                kind: k,
                kind_name: kind.name,
                number,
                exercise,
            });
        }
        items
    }

    /// The link fragment that opens `item` in the app.
    #[must_use]
    pub fn link(&self, item: &Item) -> String {
        format!(
            "#{}?v=1&practice.kind={}&practice.number={}",
            self.lesson, item.kind, item.number
        )
    }

    /// The worksheet's title: "rotlab worksheet: §2.1 Rotation in two dimensions".
    #[must_use]
    pub fn title(&self) -> String {
        format!("rotlab worksheet: {}", self.heading)
    }

    /// The sheet: its title, the exercises, then the answer key from a new page.
    #[must_use]
    pub fn blocks(&self) -> Vec<Block> {
        let items = self.items();
        let mut out = vec![
            text(self.title(), Style::Title, 0),
            text(
                format!(
                    "{} exercises, seed {}. Name: ______________________   Date: ____________",
                    items.len(),
                    self.seed
                ),
                Style::Note,
                0,
            ),
            Block::Rule,
        ];
        for (i, item) in items.iter().enumerate() {
            out.push(Block::Together(exercise(i + 1, item, &self.link(item))));
        }
        out.push(Block::NewPage);
        out.push(text(
            format!("Answer key: {}", self.heading),
            Style::Title,
            0,
        ));
        out.push(Block::Rule);
        for (i, item) in items.iter().enumerate() {
            let mut key = vec![
                Block::Space(4.0),
                text(format!("{}. {}", i + 1, item.kind_name), Style::Heading, 0),
            ];
            key.extend(
                item.exercise
                    .solution
                    .iter()
                    .map(|step| text(step.clone(), Style::Body, 1)),
            );
            key.push(text(
                format!("Counted right: {}.", item.exercise.tolerance),
                Style::Small,
                1,
            ));
            out.push(Block::Together(key));
        }
        out
    }

    /// The worksheet as a PDF.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn to_pdf(&self) -> Result<Vec<u8>, String> {
        page::write(&self.title(), &self.blocks())
    }
}

/// One exercise on the sheet: its number and kind, the question, what is given, where to
/// answer, and the link that opens it in the app.
fn exercise(n: usize, item: &Item, link: &str) -> Vec<Block> {
    let ex = &item.exercise;
    let mut out = vec![
        Block::Space(6.0),
        text(format!("{n}. {}", item.kind_name), Style::Heading, 0),
        text(ex.question.clone(), Style::Body, 1),
    ];
    for given in &ex.given {
        out.push(match given {
            Given::Math(t) => text(t.clone(), Style::Math, 1),
            Given::Matrix2(m) => Block::Matrix {
                cells: cells(2, |r, c| m.get(r, c)),
                indent: 1,
            },
            Given::Matrix3(m) => Block::Matrix {
                cells: cells(3, |r, c| m.get(r, c)),
                indent: 1,
            },
        });
    }
    for input in &ex.inputs {
        match input {
            Input::Numbers { label, .. } | Input::Tips { label } => out.push(Block::AnswerLine {
                label: format!("{label}:"),
                indent: 1,
            }),
            Input::Choice { label, options } => {
                out.push(text(format!("{label} (tick one):"), Style::Body, 1));
                for option in options {
                    out.push(text(format!("( )  {option}"), Style::Body, 2));
                }
            }
        }
    }
    out.push(text(
        format!("Counted right: {}. In rotlab: {link}", ex.tolerance),
        Style::Small,
        1,
    ));
    out
}

/// A matrix's entries as the app prints them (three decimals, a real minus sign).
fn cells(n: usize, get: impl Fn(usize, usize) -> f64) -> Vec<Vec<String>> {
    (0..n)
        .map(|r| (0..n).map(|c| fmt_fixed(get(r, c), 3)).collect())
        .collect()
}
