//! §4's table through the page: the cells read from rotmath, checked here against sizes and
//! counts worked by hand, and each "where" button opening the state that shows its row.

use crate::common::*;
use egui_kittest::kittest::Queryable;

#[test]
fn the_table_shows_what_was_measured() {
    let h = app("conclusion", DESKTOP, false);
    // By hand: 3, 9, 4, 4 numbers of 4 and 8 bytes.
    for cell in ["12 / 24", "36 / 72"] {
        assert!(has_label(&h, cell), "{cell}");
    }
    assert!(
        h.query_all_by_label("16 / 32").count() == 2,
        "axis–angle and quaternion"
    );
    // M v, the Hamilton product and the optimized rotation (docs/errata.md, erratum 13).
    assert!(has_label_containing(&h, "9 ×, 6 + (M v)"));
    assert!(has_label_containing(
        &h,
        "16 ×, 12 + (one Hamilton product)"
    ));
    assert!(has_label_containing(&h, "18 ×, 12 + (the optimized q p q*"));
    assert!(has_label_containing(
        &h,
        "gimbal lock: σ_min 0 (to rounding) with the middle angle at 90°"
    ));
}

#[test]
fn each_where_button_opens_the_state_that_shows_its_row() {
    let mut h = app("conclusion", DESKTOP, false);
    click(&mut h, "the lock (§2.4)");
    assert_eq!(h.state().current_lesson().id(), "gimbal-lock");
    assert!(has_label(&h, "LOCKED"));
    let mut h = app("conclusion", DESKTOP, false);
    click(&mut h, "the counts and the drift (§3.5)");
    assert_eq!(h.state().current_lesson().id(), "cost");
    assert_eq!(state(&h)["renormalize"], true);
}
