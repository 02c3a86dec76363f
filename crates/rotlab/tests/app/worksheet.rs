//! Worksheets read back: the PDF's text, extracted by poppler's `pdftotext` (scripts/test.sh
//! installs it), holds the generator's exercises and, after "Answer key", their worked
//! solutions; the key's numbers agree with glam; the command line writes the file whole and
//! refuses bad flags.

use std::collections::HashMap;
use std::process::Command;

use glam::DMat3;
use rotlab::worksheet::Worksheet;

use crate::cli::rotlab;
use crate::common::kinds;

/// The text of a PDF, in reading order, every run of white space one space.
fn pdf_text(pdf: &[u8], name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("rotlab-worksheet-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.pdf"));
    std::fs::write(&path, pdf).unwrap();
    let out = Command::new("pdftotext")
        .arg(&path)
        .arg("-")
        .output()
        .unwrap_or_else(|e| {
            panic!("pdftotext is missing ({e}): apt install poppler-utils (scripts/test.sh does)")
        });
    assert!(out.status.success(), "pdftotext failed on {name}");
    squeeze(&String::from_utf8(out.stdout).expect("UTF-8 text"))
}

fn squeeze(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Every essay lesson, every kind twice: each exercise's question, answer labels and link are
/// on the sheet before the key, each step of its solution after it, in order.
#[test]
fn a_worksheet_holds_the_generators_exercises_and_the_key_their_solutions() {
    for lesson in rotlab::lessons::all() {
        let id = lesson.id();
        if lesson.kinds().is_empty() {
            assert!(
                Worksheet::new(id, None, 4, 0).is_err(),
                "{id}: a tool has no sheet"
            );
            continue;
        }
        let count = 2 * lesson.kinds().len();
        let sheet = Worksheet::new(id, None, count, 3).unwrap();
        let text = pdf_text(&sheet.to_pdf().unwrap(), id);
        let (exercises, key) = text
            .split_once("Answer key: ")
            .unwrap_or_else(|| panic!("{id}: no answer key"));
        let items = sheet.items();
        assert_eq!(items.len(), count);
        let mut at = 0;
        for (n, item) in items.iter().enumerate() {
            let ex = &item.exercise;
            // The same exercise the app makes for this kind and number.
            let again = kinds(id)[item.kind].exercise(id, item.kind, item.number);
            assert_eq!(again.summary, ex.summary);
            let question = squeeze(&ex.question.replace('ᵀ', "^T"));
            let found = exercises[at..].find(&question).unwrap_or_else(|| {
                panic!("{id} #{}: question not on the sheet: {question}", n + 1)
            });
            at += found;
            let link = sheet.link(item);
            assert!(exercises.contains(&link), "{id}: no link {link}");
        }
        let mut at = 0;
        for item in &items {
            for step in &item.exercise.solution {
                let step = squeeze(&step.replace('ᵀ', "^T"));
                let found = key[at..]
                    .find(&step)
                    .unwrap_or_else(|| panic!("{id}: step not in the key: {step}"));
                at += found;
            }
        }
    }
}

/// The key of a composing sheet, against glam: each exercise, found again from the link the
/// sheet prints, is B·A of the turns its summary names, and the rows the key prints are those.
#[test]
fn the_keys_numbers_agree_with_glam() {
    let sheet = Worksheet::new("basis-3d", Some(&[4]), 6, 1).unwrap();
    let text = pdf_text(&sheet.to_pdf().unwrap(), "composing");
    let (exercises, key) = text.split_once("Answer key: ").unwrap();
    let rows_printed: Vec<Vec<f64>> = key
        .split("M's rows are ")
        .skip(1)
        .map(|rest| {
            let rows = rest.split(". ").next().unwrap();
            rows.replace(['(', ')'], "")
                .replace(" and ", ", ")
                .split(", ")
                .map(|x| x.trim().replace('−', "-").parse::<f64>().unwrap())
                .collect()
        })
        .collect();
    assert_eq!(rows_printed.len(), 6, "six keys");
    let numbers: Vec<u64> = exercises
        .split("practice.kind=3&practice.number=")
        .skip(1)
        .map(|rest| {
            rest.split(|c: char| !c.is_ascii_digit())
                .next()
                .unwrap()
                .parse()
                .unwrap()
        })
        .collect();
    assert_eq!(numbers.len(), 6, "six links");
    let kind = &kinds("basis-3d")[3];
    for (number, printed) in numbers.iter().zip(&rows_printed) {
        let ex = kind.exercise("basis-3d", 3, *number);
        let p: HashMap<&str, &str> = ex
            .summary
            .split_whitespace()
            .filter_map(|kv| kv.split_once('='))
            .collect();
        let turn = |axis: &str, deg: &str| {
            let t = deg.parse::<f64>().unwrap().to_radians();
            match axis {
                "x" => DMat3::from_rotation_x(t),
                "y" => DMat3::from_rotation_y(t),
                _ => DMat3::from_rotation_z(t),
            }
        };
        let m = turn(p["b"], p["beta"]) * turn(p["a"], p["alpha"]);
        for r in 0..3 {
            for c in 0..3 {
                let (want, got) = (m.row(r)[c], printed[3 * r + c]);
                assert!(
                    (want - got).abs() < 6e-4,
                    "{}: ({r}, {c}) {got} ≠ {want}",
                    ex.summary
                );
            }
        }
    }
}

#[test]
fn the_same_flags_make_the_same_sheet_and_seeds_differ() {
    let a = Worksheet::new("slerp", None, 6, 2).unwrap();
    let b = Worksheet::new("slerp", None, 6, 2).unwrap();
    let c = Worksheet::new("slerp", None, 6, 3).unwrap();
    let summaries = |w: &Worksheet| {
        w.items()
            .into_iter()
            .map(|i| i.exercise.summary)
            .collect::<Vec<_>>()
    };
    assert_eq!(summaries(&a), summaries(&b));
    assert_ne!(summaries(&a), summaries(&c));
    // No exercise twice on one sheet, even from a kind with few.
    let many = Worksheet::new("cost", Some(&[1]), 40, 0).unwrap();
    let all = summaries(&many);
    let distinct: std::collections::BTreeSet<_> = all.iter().collect();
    assert_eq!(distinct.len(), all.len());
}

#[test]
fn bad_sheets_are_refused_with_what_is_wrong() {
    let err = |r: Result<Worksheet, String>| r.err().unwrap_or_default();
    assert!(err(Worksheet::new("nope", None, 4, 0)).contains("no lesson called 'nope'"));
    assert!(err(Worksheet::new("converter", None, 4, 0)).contains("a tool"));
    assert!(err(Worksheet::new("cost", Some(&[4]), 4, 0)).contains("kinds 1 to 3, not 4"));
    assert!(err(Worksheet::new("cost", Some(&[0]), 4, 0)).contains("not 0"));
    assert!(err(Worksheet::new("cost", None, 0, 0)).contains("1 to 40"));
    assert!(err(Worksheet::new("cost", None, 41, 0)).contains("1 to 40"));
}

#[test]
fn the_command_line_writes_the_pdf_whole_and_refuses_bad_flags() {
    let dir = std::env::temp_dir().join(format!("rotlab-worksheet-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("sheet.pdf");
    let o = rotlab(&[
        "worksheet",
        "--lesson",
        "gimbal-lock",
        "--count",
        "5",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(
        o.stdout.contains("5 exercises of gimbal-lock"),
        "{}",
        o.stdout
    );
    let bytes = std::fs::read(&out).unwrap();
    assert!(
        bytes.starts_with(b"%PDF-") && bytes.ends_with(b"%%EOF\n") || bytes.ends_with(b"%%EOF")
    );
    // Nothing but the PDF is left in the folder (the temporary file was renamed).
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
    let o = rotlab(&[
        "worksheet",
        "--lesson",
        "gimbal-lock",
        "--kinds",
        "9",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 2);
    assert!(
        o.stderr
            .starts_with("error: 'gimbal-lock' has kinds 1 to 4, not 9"),
        "{}",
        o.stderr
    );
    let o = rotlab(&["worksheet", "--lesson", "gimbal-lock", "--out", "sheet.png"]);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("must name a .pdf file"), "{}", o.stderr);
    let o = rotlab(&["worksheet", "--lesson", "gimbal", "--out", "x.pdf"]);
    assert_eq!(o.code, 2);
    assert!(
        o.stderr.contains("gimbal-lock"),
        "a suggestion: {}",
        o.stderr
    );
    // A folder that does not exist: status 1, and no file.
    let missing = dir.join("no/such/sheet.pdf");
    let o = rotlab(&[
        "worksheet",
        "--lesson",
        "slerp",
        "--out",
        missing.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 1, "{}", o.stderr);
    assert!(
        o.stderr.starts_with("error: could not write"),
        "{}",
        o.stderr
    );
}

/// The app's button saves the same sheet as the command line, and says where.
#[test]
fn the_practice_parts_button_saves_the_lessons_worksheet() {
    use crate::common::{app, has_label_containing, DESKTOP};
    use egui_kittest::kittest::Queryable;
    let dir = std::env::temp_dir().join(format!("rotlab-worksheet-app-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // Only this test reads the variable.
    std::env::set_var("ROTLAB_WORKSHEET_DIR", &dir);
    let mut h = app("#cost?v=1", DESKTOP, false);
    h.get_by_label("Worksheet (PDF)").scroll_to_me();
    h.run();
    h.get_by_label("Worksheet (PDF)").click_accesskit();
    h.run();
    let path = dir.join("rotlab-worksheet-cost.pdf");
    assert!(has_label_containing(
        &h,
        &format!("Saved {}", path.display())
    ));
    let text = pdf_text(&std::fs::read(&path).unwrap(), "from-the-app");
    let same = Worksheet::new("cost", None, 6, 0).unwrap();
    let from_cli = pdf_text(&same.to_pdf().unwrap(), "from-the-cli");
    assert_eq!(text, from_cli, "the app's sheet is the command line's");
    assert!(text.contains("Answer key: "));
}
