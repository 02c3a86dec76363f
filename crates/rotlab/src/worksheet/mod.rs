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

mod page;

use std::path::{Path, PathBuf};

use crate::lessons;
use crate::practice::{Exercise, Given, Input, Kind};
use crate::widgets::fmt_fixed;
use page::{Face, Sheet, BODY, HEADING, SMALL, TITLE};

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
pub fn save(lesson: &str, folder: &Path) -> Result<PathBuf, String> {
    let kinds = lessons::all()
        .iter()
        .find(|l| l.id() == lesson)
        .map_or(0, |l| l.kinds().len());
    let sheet = Worksheet::new(lesson, None, (2 * kinds).clamp(1, MOST), 0)?;
    let pdf = sheet.to_pdf()?;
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

    /// The worksheet as a PDF: the exercises, then the answer key from a new page.
    pub fn to_pdf(&self) -> Result<Vec<u8>, String> {
        let title = format!("rotlab worksheet: {}", self.heading);
        let mut sheet = Sheet::new(&title)?;
        let items = self.items();
        sheet.paragraph(&title, Face::Text, TITLE, 0.0, 0);
        sheet.paragraph(
            &format!(
                "{} exercises, seed {}. Name: ______________________   Date: ____________",
                items.len(),
                self.seed
            ),
            Face::Text,
            BODY,
            0.0,
            60,
        );
        sheet.rule();
        for (i, item) in items.iter().enumerate() {
            sheet.together(|s| exercise(s, i + 1, item, &self.link(item)));
        }
        sheet.new_page();
        sheet.paragraph(
            &format!("Answer key: {}", self.heading),
            Face::Text,
            TITLE,
            0.0,
            0,
        );
        sheet.rule();
        for (i, item) in items.iter().enumerate() {
            sheet.together(|s| {
                s.space(4.0);
                s.paragraph(
                    &format!("{}. {}", i + 1, item.kind_name),
                    Face::Text,
                    HEADING,
                    0.0,
                    0,
                );
                for step in &item.exercise.solution {
                    s.paragraph(step, Face::Text, BODY, 14.0, 0);
                }
                s.paragraph(
                    &format!("Counted right: {}.", item.exercise.tolerance),
                    Face::Text,
                    SMALL,
                    14.0,
                    90,
                );
            });
        }
        sheet.finish()
    }
}

/// One exercise on the sheet: its number and kind, the question, what is given, where to
/// answer, and the link that opens it in the app.
fn exercise(sheet: &mut Sheet, n: usize, item: &Item, link: &str) {
    let ex = &item.exercise;
    sheet.space(6.0);
    sheet.paragraph(
        &format!("{n}. {}", item.kind_name),
        Face::Text,
        HEADING,
        0.0,
        0,
    );
    sheet.paragraph(&ex.question, Face::Text, BODY, 14.0, 0);
    for given in &ex.given {
        match given {
            Given::Math(text) => sheet.paragraph(text, Face::Math, BODY, 14.0, 0),
            Given::Matrix2(m) => sheet.matrix(&cells(2, |r, c| m.get(r, c)), 14.0),
            Given::Matrix3(m) => sheet.matrix(&cells(3, |r, c| m.get(r, c)), 14.0),
        }
    }
    for input in &ex.inputs {
        match input {
            Input::Numbers { label, .. } | Input::Tips { label } => {
                sheet.answer_line(&format!("{label}:"), 14.0);
            }
            Input::Choice { label, options } => {
                sheet.paragraph(&format!("{label} (tick one):"), Face::Text, BODY, 14.0, 0);
                for option in options {
                    sheet.paragraph(&format!("( )  {option}"), Face::Text, BODY, 28.0, 0);
                }
            }
        }
    }
    sheet.paragraph(
        &format!("Counted right: {}. In rotlab: {link}", ex.tolerance),
        Face::Text,
        SMALL,
        14.0,
        90,
    );
}

/// A matrix's entries as the app prints them (three decimals, a real minus sign).
fn cells(n: usize, get: impl Fn(usize, usize) -> f64) -> Vec<Vec<String>> {
    (0..n)
        .map(|r| (0..n).map(|c| fmt_fixed(get(r, c), 3)).collect())
        .collect()
}
