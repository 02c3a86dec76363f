//! The quaternion lesson (§3.1–3.3): derivation, table, calculator, checked against rotmath and glam.

use crate::common::*;
use egui_kittest::kittest::Queryable;
use rotmath::Quat;
use serde_json::json;

// ---------------------------------------------------------------------------------------------
// quaternions

#[test]
fn quaternions_derivation_steps_forward_and_back() {
    let mut h = app("quaternions", DESKTOP, false);
    assert_eq!(state(&h)["step"], json!(0));
    assert!(
        !shows(&h, "divide both sides by −1"),
        "only the definition at the start"
    );
    for _ in 0..4 {
        click(&mut h, "Next step");
    }
    assert_eq!(state(&h)["step"], json!(4));
    assert_shows(&h, "divide both sides by −1");
    let ij = Quat::<f64>::I.mul_quat(Quat::J);
    assert_eq!(ij, Quat::K);
    assert_shows(&h, "checked with rotmath's Hamilton product: i·j = k");
    click(&mut h, "Previous step");
    assert_eq!(state(&h)["step"], json!(3));
    click(&mut h, "Show all steps");
    assert_shows(&h, "ik = i(ij) = i²j = −j");
}

#[test]
fn quaternions_table_is_rotmaths_and_hover_shows_both_orders() {
    let mut h = app("quaternions", DESKTOP, false);
    let t = rotmath::basis_product_table();
    assert_eq!(t[2][1], (-1, 'i'), "k·j = −i");
    assert_shows(&h, "i·j = k, j·i = −k");
    // the k row, j column holds −i (the first "−i" label is the table's)
    let cell = h.query_all_by_label("−i").next().expect("a −i cell");
    cell.hover();
    h.run();
    assert_shows(&h, "k·j = −i, j·k = i");
    click(&mut h, "Show the essay's Table 1 beside it");
    assert_eq!(state(&h)["show_essay_table"], json!(true));
    assert_shows(&h, "The essay's Table 1, as printed");
}

#[test]
fn quaternions_swap_factors_shows_noncommutativity() {
    let mut h = app("quaternions", DESKTOP, false);
    // Hand-derived: (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) and the other way round.
    assert_shows(&h, "q₁q₂ = −60 + 12i + 30j + 24k");
    assert_shows(&h, "q₂q₁ = −60 + 20i + 14j + 32k");
    assert_shows(&h, "they differ");
    // The 16-term table's headers are true equations: the term, not only its coefficient.
    for header in ["a₂ = 5", "b₁i = 2i", "c₂j = 7j", "d₁k = 4k"] {
        assert!(has_label(&h, header), "{header}");
    }
    click(&mut h, "Swap factors");
    assert_eq!(f64s(&state(&h)["q1"]), vec![5.0, 6.0, 7.0, 8.0]);
    assert_eq!(f64s(&state(&h)["q2"]), vec![1.0, 2.0, 3.0, 4.0]);
    assert_shows(&h, "q₁q₂ = −60 + 20i + 14j + 32k");
    // the collected real part, term by term: 5·1 − 6·2 − 7·3 − 8·4 = −60
    assert_shows(&h, "= −60");
    // norm and inverse of the new q₁: |q|² = 25 + 36 + 49 + 64 = 174, q⁻¹ = (5, −6, −7, −8)/174
    assert_shows(&h, "√174 = 13.1909");
    assert_shows(&h, "0.029 − 0.034i − 0.04j − 0.046k");
}

#[test]
fn quaternions_zero_has_no_inverse_and_the_last_good_result_stays() {
    let mut h = app("quaternions", DESKTOP, false);
    // The learner types q₁ down to zero, one component at a time.
    for c in ["w", "x", "y", "z"] {
        set_number(&mut h, &format!("q₁ {c}"), 0.0);
    }
    assert_eq!(f64s(&state(&h)["q1"]), vec![0.0; 4]);
    assert_shows(&h, "the zero quaternion has no inverse");
    // the last nonzero q₁ was 4k (w, x, y already zero); its inverse is −4k/16
    assert_shows(&h, "Kept from the last nonzero q₁ = 0 + 0i + 0j + 4k");
    assert_shows(&h, "0 + 0i + 0j − 0.25k");
    // the product with zero is still shown: zero
    assert_shows(&h, "q₁q₂ = 0 + 0i + 0j + 0k");
}

#[test]
fn quaternions_typing_nan_is_refused() {
    let mut h = app("quaternions", DESKTOP, false);
    // The real typing path: click the field, type, press Enter.
    type_number(&mut h, "q₁ w", "nan");
    assert_eq!(f64s(&state(&h)["q1"])[0], 1.0, "w kept");
    assert_shows(&h, "not a finite number");
    // and through accessibility: a NaN set on another field is refused too
    set_number(&mut h, "q₂ z", f64::NAN);
    assert_eq!(f64s(&state(&h)["q2"])[3], 8.0);
    // a good value clears the message
    set_number(&mut h, "q₂ z", 2.5);
    assert_eq!(f64s(&state(&h)["q2"])[3], 2.5);
    assert!(
        set_state(&mut h, json!({"step": 99})).is_err(),
        "bad state refused"
    );
}
