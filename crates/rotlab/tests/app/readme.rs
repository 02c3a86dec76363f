//! The README's table of lessons is the registry's: every lesson, in order, by id, title and
//! essay section.

#[test]
fn the_readme_lists_every_lesson_in_order() {
    let readme = include_str!("../../../../README.md");
    let rows: Vec<Vec<&str>> = readme
        .lines()
        .skip_while(|l| *l != "## Lessons")
        .take_while(|l| !l.starts_with("Keys:"))
        .filter(|l| l.starts_with("| `"))
        .map(|l| l.trim_matches('|').split(" | ").map(str::trim).collect())
        .collect();
    let lessons = rotlab::lessons::all();
    let ids: Vec<String> = rows
        .iter()
        .map(|r| r[0].trim_matches('`').to_owned())
        .collect();
    let want: Vec<&str> = lessons.iter().map(|l| l.id()).collect();
    assert_eq!(
        ids, want,
        "README.md's lesson table: the ids in the app's order"
    );
    for (row, lesson) in rows.iter().zip(&lessons) {
        assert!(
            row[1].starts_with(lesson.title()),
            "README.md: the {} row starts with its title, {:?}",
            lesson.id(),
            lesson.title()
        );
        assert_eq!(
            row[2],
            lesson.section(),
            "README.md: the {} row's section",
            lesson.id()
        );
    }
}
