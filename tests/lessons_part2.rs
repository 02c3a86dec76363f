//! The §3 lessons and the tools (quaternions, rotating vectors, cost, slerp, converter, errata)
//! driven through their controls; what they show is checked against rotmath (and glam, and the
//! `rotlab convert` binary).

mod common;

use common::{app, DESKTOP, PHONE};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use rotlab::lessons::quaternions::part2_widgets::{fmt, fmt_quat};
use rotlab::lessons::{converter, cost, rotating_vectors, slerp};
use rotlab::RotlabApp;
use rotmath::Arc;
use rotmath::{Mat3, Quat, Vec3};
use serde_json::{json, Value};

type H = Harness<'static, RotlabApp>;

fn state(h: &H) -> Value {
    h.state().current_lesson().state()
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn shows(h: &H, text: &str) -> bool {
    h.query_all_by_label_contains(text).next().is_some()
}

#[track_caller]
fn assert_shows(h: &H, text: &str) {
    assert!(shows(h, text), "nothing on screen contains {text:?}");
}

/// Clicks a control through accessibility (works for controls scrolled out of view).
fn click(h: &mut H, label: &str) {
    h.get_by_label(label).click_accesskit();
    h.run();
}

/// A number field (not its visible label, which has the same text).
fn field<'a>(h: &'a H, label: &'a str) -> egui_kittest::Node<'a> {
    h.get_by_role_and_label(egui::accesskit::Role::SpinButton, label)
}

fn set_state(h: &mut H, v: Value) -> Result<(), String> {
    let r = h.state_mut().current_lesson_mut().set_state(v);
    h.run();
    r
}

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
        h.get_by_label("Next step").click_accesskit();
        h.run();
    }
    assert_eq!(state(&h)["step"], json!(4));
    assert_shows(&h, "divide both sides by −1");
    let ij = Quat::<f64>::I.mul(Quat::J);
    assert_eq!(ij, Quat::K);
    assert_shows(&h, "checked with rotmath's Hamilton product: i·j = k");
    h.get_by_label("Previous step").click_accesskit();
    h.run();
    assert_eq!(state(&h)["step"], json!(3));
    h.get_by_label("Show all steps").click_accesskit();
    h.run();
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
    let q1 = Quat::new(1.0, 2.0, 3.0, 4.0);
    let q2 = Quat::new(5.0, 6.0, 7.0, 8.0);
    assert_shows(&h, &format!("q₁q₂ = {}", fmt_quat(q1.mul(q2))));
    assert_shows(&h, &format!("q₂q₁ = {}", fmt_quat(q2.mul(q1))));
    assert_shows(&h, "they differ");
    click(&mut h, "Swap factors");
    assert_eq!(f64s(&state(&h)["q1"]), vec![5.0, 6.0, 7.0, 8.0]);
    assert_eq!(f64s(&state(&h)["q2"]), vec![1.0, 2.0, 3.0, 4.0]);
    assert_shows(&h, &format!("q₁q₂ = {}", fmt_quat(q2.mul(q1))));
    // the collected real part, term by term: 5·1 − 6·2 − 7·3 − 8·4
    assert_shows(&h, &format!("= {}", fmt(q2.mul(q1).w)));
    // norm and inverse of the new q₁
    assert_shows(
        &h,
        &format!(
            "√{} = {}",
            fmt(q2.norm_squared()),
            rotlab::lessons::quaternions::part2_widgets::fmt_dec(q2.norm(), 4)
        ),
    );
    assert_shows(&h, &fmt_quat(q2.inverse().unwrap()));
}

#[test]
fn quaternions_zero_has_no_inverse_and_the_last_good_result_stays() {
    let mut h = app("quaternions", DESKTOP, false);
    let good = Quat::new(1.0, 2.0, 3.0, 4.0);
    set_state(
        &mut h,
        json!({"q1": [0.0, 0.0, 0.0, 0.0], "q2": [5.0, 6.0, 7.0, 8.0]}),
    )
    .unwrap();
    assert_shows(&h, "the zero quaternion has no inverse");
    assert_shows(
        &h,
        &format!("Kept from the last nonzero q₁ = {}", fmt_quat(good)),
    );
    assert_shows(&h, &fmt_quat(good.inverse().unwrap()));
    // the product with zero is still shown: zero
    assert_shows(&h, "q₁q₂ = 0 + 0i + 0j + 0k");
}

#[test]
fn quaternions_typing_nan_is_refused() {
    let mut h = app("quaternions", DESKTOP, false);
    // The real typing path: click the field, type, press Enter.
    h.get_by_label("q₁ w").click();
    h.run();
    h.get_by_label("q₁ w").type_text("nan");
    h.run();
    h.key_press(egui::Key::Enter);
    h.run();
    assert_eq!(f64s(&state(&h)["q1"])[0], 1.0, "w kept");
    assert_shows(&h, "not a finite number");
    // and through accessibility: a NaN set on another field is refused too
    h.get_by_label("q₂ z").set_value_accesskit(f64::NAN);
    h.run();
    assert_eq!(f64s(&state(&h)["q2"])[3], 8.0);
    // a good value clears the message
    h.get_by_label("q₂ z").set_value_accesskit(2.5);
    h.run();
    assert_eq!(f64s(&state(&h)["q2"])[3], 2.5);
    assert!(
        set_state(&mut h, json!({"step": 99})).is_err(),
        "bad state refused"
    );
}

// ---------------------------------------------------------------------------------------------
// rotating vectors

#[test]
fn rotating_vectors_steps_are_rotate_literal() {
    let h = app("rotating-vectors", DESKTOP, false);
    let n = Vec3::new(1.0, 1.0, 1.0);
    let q = Quat::from_axis_angle(n, 120f64.to_radians()).unwrap();
    let v = Vec3::new(0.8, 0.0, 0.6);
    let lit = q.rotate_literal(v);
    assert_shows(&h, &format!("p = 0 + xi + yj + zk = {}", fmt_quat(lit.p)));
    assert_shows(&h, &format!("q = {}", fmt_quat(q)));
    assert_shows(&h, &format!("q p = {}", fmt_quat(lit.qp)));
    assert_shows(&h, &format!("= {}: not zero", fmt(lit.qp.w)));
    assert_shows(&h, &format!("q p q* = {}", fmt_quat(lit.qpq_conj)));
    let r = lit.result;
    assert!((r - Vec3::new(0.6, 0.8, 0.0)).length() < 1e-12);
    assert_shows(&h, "r = Im(q p q*) = (0.6, 0.8, 0)");
    // the matrix: essay's formula = rotmath = glam
    let m = rotating_vectors::essay_matrix(q);
    assert!(m.max_abs_diff(&q.to_mat3()) < 1e-15);
    let g = glam::DMat3::from_quat(glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w));
    assert!(m.max_abs_diff(&Mat3::from(g)) < 1e-15);
    assert_shows(&h, "against glam's DMat3::from_quat");
    for r in 0..3 {
        for c in 0..3 {
            assert!(shows(&h, &rotlab::widgets::num(m.get(r, c))));
        }
    }
}

#[test]
fn rotating_vectors_perpendicular_vector_keeps_qp_pure() {
    let mut h = app("rotating-vectors", DESKTOP, false);
    assert!(!shows(&h, "inevitably"));
    click(&mut h, "Make v perpendicular to the axis");
    let s = state(&h);
    let v = Vec3::from_array(f64s(&s["v"]).try_into().unwrap());
    let n = Vec3::from_array(f64s(&s["axis"]).try_into().unwrap());
    assert!(v.dot(n).abs() < 1e-12, "v ⊥ axis");
    let q = Quat::from_axis_angle(n, 120f64.to_radians()).unwrap();
    assert!(q.rotate_literal(v).qp.w.abs() < 1e-12);
    assert_shows(&h, "exactly: v is perpendicular to the axis");
    assert_shows(&h, "inevitably");
}

#[test]
fn rotating_vectors_full_angle_turns_twice_and_minus_q_is_the_same() {
    let mut h = app("rotating-vectors", DESKTOP, false);
    h.get_by_label("Build q with the full angle θ (the mistake)")
        .click_accesskit();
    h.run();
    assert_eq!(state(&h)["full_angle"], json!(true));
    let n = Vec3::new(1.0, 1.0, 1.0);
    let wrong = rotmath::essay::quat_from_axis_full_angle(n, 120f64.to_radians()).unwrap();
    let twice = Quat::from_axis_angle(n, 240f64.to_radians()).unwrap();
    let v = Vec3::new(0.8, 0.0, 0.6);
    assert!((wrong.rotate_literal(v).result - twice.rotate(v)).length() < 1e-12);
    assert_shows(&h, "v turned by 240° (= 2θ mod 360°)");
    h.get_by_label("Build q with the full angle θ (the mistake)")
        .click_accesskit();
    h.run();
    click(&mut h, "Use −q");
    assert_eq!(state(&h)["negate"], json!(true));
    let q = Quat::from_axis_angle(n, 120f64.to_radians()).unwrap();
    assert_shows(&h, &format!("q = {}", fmt_quat(-q)));
    assert_eq!(
        rotating_vectors::essay_matrix(-q),
        rotating_vectors::essay_matrix(q)
    );
    assert_shows(&h, "r = Im(q p q*) = (0.6, 0.8, 0)");
}

#[test]
fn rotating_vectors_zero_axis_and_nan_are_refused() {
    let mut h = app("rotating-vectors", DESKTOP, false);
    assert!(set_state(&mut h, json!({"axis": [0.0, 0.0, 0.0]})).is_err());
    set_state(
        &mut h,
        json!({"axis": [0.0, 0.0, 1.0], "angle_deg": 90.0, "v": [1.0, 0.0, 0.0]}),
    )
    .unwrap();
    h.get_by_label("Axis z").set_value_accesskit(0.0);
    h.run();
    assert_eq!(
        f64s(&state(&h)["axis"]),
        vec![0.0, 0.0, 1.0],
        "kept the last good axis"
    );
    assert_shows(&h, "The zero vector has no direction");
    field(&h, "Angle θ").set_value_accesskit(f64::NAN);
    h.run();
    assert_eq!(state(&h)["angle_deg"], json!(90.0));
    assert_shows(&h, "not a finite number");
    h.get_by_label("Vector v y")
        .set_value_accesskit(f64::INFINITY);
    h.run();
    assert_eq!(f64s(&state(&h)["v"]), vec![1.0, 0.0, 0.0]);
    // a good axis clears the message and is used
    click(&mut h, "x axis");
    assert_eq!(f64s(&state(&h)["axis"]), vec![1.0, 0.0, 0.0]);
    assert!(!shows(&h, "The zero vector has no direction"));
}

#[test]
fn rotating_vectors_dragging_the_handle_turns_the_axis_not_the_view() {
    let mut h = app("rotating-vectors", DESKTOP, false);
    let rect = h
        .get_by_label_contains("The unit sphere with the axis")
        .rect();
    let camera = rotrender::OrbitCamera::with_distance(3.6);
    let n = glam::Vec3::ONE.normalize();
    let [hx, hy] = camera.project(n, rect.width(), rect.height()).unwrap();
    let handle = rect.min + egui::vec2(hx, hy);
    let target = rect.center();
    h.hover_at(handle);
    h.run();
    h.drag_at(handle);
    h.run();
    for i in 1..=5 {
        h.hover_at(handle + (target - handle) * (i as f32 / 5.0));
        h.run();
    }
    h.drop_at(target);
    h.run();
    let axis = f64s(&state(&h)["axis"]);
    assert_ne!(axis, vec![1.0, 1.0, 1.0], "the axis moved");
    let len = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    assert!(
        (len - 1.0).abs() < 0.01,
        "the handle stays on the sphere: {axis:?}"
    );
    // the centre of the view is the front of the sphere, towards the camera
    let eye = camera.eye().normalize();
    let a = glam::Vec3::new(axis[0] as f32, axis[1] as f32, axis[2] as f32);
    assert!(
        a.dot(eye) > 0.95,
        "axis {a:?} should point at the eye {eye:?}"
    );
    // and a drag elsewhere leaves the axis alone
    let before = state(&h)["axis"].clone();
    let start = rect.min + egui::vec2(20.0, 20.0);
    h.drag_at(start);
    h.run();
    h.hover_at(start + egui::vec2(60.0, 0.0));
    h.run();
    h.drop_at(start + egui::vec2(60.0, 0.0));
    h.run();
    assert_eq!(state(&h)["axis"], before);
}

// ---------------------------------------------------------------------------------------------
// cost

#[test]
fn cost_table_shows_rotmaths_counts_and_the_essays_claim() {
    let h = app("cost", DESKTOP, false);
    let table = rotmath::cost_table();
    for row in &table {
        assert_shows(&h, row.name);
    }
    let get = |n: &str| table.iter().find(|r| r.name == n).unwrap().counts;
    let q2m = get("quaternion → matrix");
    let e2m = get("Euler → matrix (closed form)");
    assert_ne!(
        (q2m.mul, q2m.add),
        (e2m.mul, e2m.add),
        "the essay's claim is wrong"
    );
    assert_shows(
        &h,
        &format!("the quaternion's matrix takes {} ×, {} +", q2m.mul, q2m.add),
    );
    assert_shows(
        &h,
        &format!(
            "{} ×, {} +, {} trig in closed form",
            e2m.mul, e2m.add, e2m.trig
        ),
    );
    assert_shows(&h, "Counted by running rotmath's own formulas");
    assert_shows(&h, "Nothing measured yet");
}

#[test]
fn cost_benchmark_runs_only_when_asked_and_measures_every_method() {
    let mut h = app("cost", DESKTOP, false);
    click(&mut h, "1e3");
    assert_eq!(state(&h)["bench_n"], json!(1000.0));
    assert!(!shows(&h, "ns per point"), "nothing runs by itself");
    h.get_by_label("Run benchmark").click_accesskit();
    let mut steps = 0;
    while !shows(&h, "Time per point, N = 1000:") || shows(&h, "Cancel benchmark") {
        h.step();
        steps += 1;
        assert!(steps < 3000, "the benchmark did not finish");
    }
    assert!(steps > 3, "the work was spread over frames ({steps})");
    for m in cost::Method::ALL {
        assert_shows(&h, &format!("{}: ", m.name()));
    }
    assert_eq!(
        h.query_all_by_label_contains("ns per point (").count(),
        cost::Method::ALL.len()
    );
    h.run(); // settles: no repaint requested once finished

    // cancel part-way
    click(&mut h, "1e7");
    h.get_by_label("Run benchmark").click_accesskit();
    h.step();
    h.step();
    click(&mut h, "Cancel benchmark");
    assert!(shows(&h, "(cancelled)") || shows(&h, "Nothing measured yet"));
    assert!(h.query_by_label("Run benchmark").is_some());
}

#[test]
fn cost_bench_run_state_machine_finishes_with_positive_times() {
    let mut run = cost::BenchRun::new(2000);
    assert!(!run.done());
    run.run_to_completion();
    assert!(run.done());
    assert_eq!(run.progress(), 1.0);
    let r = run.results();
    assert_eq!(r.len(), cost::Method::ALL.len());
    for res in r {
        assert!(
            res.ns_per_point.is_finite() && res.ns_per_point > 0.0,
            "{res:?}"
        );
        assert!(res.points >= 2000);
    }
}

#[test]
fn cost_drift_is_deterministic_and_renormalizing_keeps_rotations() {
    let a = cost::drift(10_000, 1.0, true);
    let b = cost::drift(10_000, 1.0, true);
    assert_eq!(a, b);
    let last = |v: &[[f64; 2]]| v.last().unwrap()[1];
    assert!(last(&a.matrix) > 1e-6, "plain f32 products drift");
    assert!(last(&a.matrix_renorm) < last(&a.matrix));
    assert!(last(&a.quat_renorm) < last(&a.quat));
    assert!(last(&a.quat_renorm) < 1e-6);

    let mut h = app("cost", DESKTOP, false);
    let d = cost::drift(10_000, 1.0, false);
    assert_shows(
        &h,
        &format!(
            "matrix error {}",
            rotlab::lessons::quaternions::part2_widgets::fmt_sci(last(&d.matrix))
        ),
    );
    click(&mut h, "Renormalize after every step");
    assert_eq!(state(&h)["renormalize"], json!(true));
    assert_shows(&h, "Renormalized every step:");
    h.get_by_label("Drift steps").set_value_accesskit(f64::NAN);
    h.run();
    assert_eq!(state(&h)["drift_steps"], json!(10000.0));
    assert_shows(&h, "not a finite number");
    assert!(set_state(&mut h, json!({"bench_n": 5.0})).is_err());
}

// ---------------------------------------------------------------------------------------------
// slerp

fn slerp_quats(s: &Value) -> (Quat<f64>, Quat<f64>) {
    let from: [f64; 3] = f64s(&s["from"]).try_into().unwrap();
    let to: [f64; 3] = f64s(&s["to"]).try_into().unwrap();
    (slerp::quat(from), slerp::quat(to))
}

#[test]
fn slerp_values_are_rotmaths_and_slerp_speed_is_constant() {
    let h = app("slerp", DESKTOP, false);
    let s = state(&h);
    assert_eq!(s["t"], json!(0.5));
    let (a, b) = slerp_quats(&s);
    assert_shows(&h, &fmt_quat(rotmath::slerp(a, b, 0.5, Arc::Shortest)));
    assert_shows(&h, &fmt_quat(rotmath::nlerp(a, b, 0.5)));
    assert_shows(&h, &fmt_quat(rotmath::lerp(a, b, 0.5)));
    assert_shows(
        &h,
        &format!(
            "|q| = {}",
            rotlab::lessons::quaternions::part2_widgets::fmt_dec(
                rotmath::lerp(a, b, 0.5).norm(),
                4
            )
        ),
    );
    let st: slerp::State = serde_json::from_value(s).unwrap();
    let speed = slerp::angular_speed(&st, slerp::Method::Slerp, 200);
    let (lo, hi) = speed
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(p[1]), h.max(p[1])));
    assert!(hi - lo < 1e-6, "slerp's speed is constant");
    let total = rotmath::angular_distance(a, b).to_degrees();
    assert!((lo - total).abs() < 1e-6);
    let lerp_speed = slerp::angular_speed(&st, slerp::Method::Lerp, 200);
    let (llo, lhi) = lerp_speed
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(p[1]), h.max(p[1])));
    assert!(lhi - llo > 10.0, "lerp's speed varies");
    assert_shows(&h, "non-smooth and unexpected jumps");
}

#[test]
fn slerp_far_apart_preset_shows_the_long_way() {
    let mut h = app("slerp", DESKTOP, false);
    h.get_by_label("Across ±180° yaw").click_accesskit();
    h.run();
    let s = state(&h);
    assert_eq!(f64s(&s["from"]), vec![170.0, 0.0, 0.0]);
    let (a, b) = slerp_quats(&s);
    assert!(a.dot(b) < 0.0);
    let essay_turn = 2.0 * a.dot(b).acos().to_degrees();
    assert!((essay_turn - 340.0).abs() < 1e-9);
    assert_shows(&h, "q_a·q_b < 0");
    assert_shows(&h, &format!("by 2θ = {}°, the long way", fmt(essay_turn)));
    assert_shows(
        &h,
        &format!("only {}° apart", fmt(a.angle_to(b).to_degrees())),
    );
    // the essay's formula at t = ½ is rotmath's slerp along the long arc
    let essay = rotmath::essay::slerp(a, b, 0.5);
    assert!(essay.is_same_rotation(rotmath::slerp(a, b, 0.5, Arc::Long), 1e-9));
    assert_shows(&h, &fmt_quat(essay));
    click(&mut h, "the long arc");
    assert_eq!(state(&h)["arc"], json!("Long"));
    assert_shows(&h, &fmt_quat(rotmath::slerp(a, b, 0.5, Arc::Long)));
}

#[test]
fn slerp_equal_ends_make_the_essays_formula_nan() {
    let mut h = app("slerp", DESKTOP, false);
    h.get_by_label("Equal ends").click_accesskit();
    h.run();
    let (a, b) = slerp_quats(&state(&h));
    assert_eq!(a, b);
    assert!(rotmath::essay::slerp(a, b, 0.5).w.is_nan());
    assert_eq!(rotmath::slerp(a, b, 0.5, Arc::Shortest), a);
    assert_shows(&h, "NaN: the two quaternions are equal");
    assert_shows(&h, "NaN + NaNi + NaNj + NaNk");
}

#[test]
fn slerp_play_advances_t_and_stops_at_one() {
    let mut h = app("slerp", DESKTOP, false);
    h.get_by_label("t").set_value_accesskit(0.0);
    h.run();
    assert_eq!(state(&h)["t"], json!(0.0));
    h.get_by_label("▶ Play").click_accesskit();
    h.step();
    h.step();
    h.step();
    let t1 = state(&h)["t"].as_f64().unwrap();
    assert!(t1 > 0.0 && t1 < 1.0, "t = {t1}");
    let mut steps = 0;
    while state(&h)["t"].as_f64().unwrap() < 1.0 {
        h.step();
        steps += 1;
        assert!(steps < 2000, "never reached t = 1");
    }
    h.run(); // paused at the end: no more repaints
    assert!(h.query_by_label("▶ Play").is_some());
    // typed NaN is refused
    h.get_by_label("A yaw").set_value_accesskit(f64::NAN);
    h.run();
    assert_eq!(f64s(&state(&h)["from"])[0], 0.0);
    assert_shows(&h, "not a finite number");
    assert!(set_state(&mut h, json!({"t": 2.0})).is_err());
}

// ---------------------------------------------------------------------------------------------
// converter

fn run_cli(args: &[&str]) -> Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_rotlab"))
        .args(args)
        .output()
        .expect("run rotlab");
    assert!(
        out.status.success(),
        "rotlab {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

fn cli_quat_and_matrix(v: &Value) -> (Quat<f64>, Mat3<f64>) {
    let q = f64s(&v["quat"]);
    let rows: Vec<Vec<f64>> = v["matrix"].as_array().unwrap().iter().map(f64s).collect();
    let m = Mat3::from_rows([
        [rows[0][0], rows[0][1], rows[0][2]],
        [rows[1][0], rows[1][1], rows[1][2]],
        [rows[2][0], rows[2][1], rows[2][2]],
    ]);
    (Quat::new(q[0], q[1], q[2], q[3]), m)
}

#[test]
fn converter_agrees_with_rotlab_convert() {
    use converter::{convert_input, ConverterInput, InputKind, QuatOrder};
    let cases: Vec<(Vec<&str>, ConverterInput)> = vec![
        (
            vec!["convert", "--euler", "ZYX:30,45,60", "--json"],
            ConverterInput::default(),
        ),
        (
            vec![
                "convert",
                "--euler",
                "XZX:10,-120,200",
                "--extrinsic",
                "--json",
            ],
            ConverterInput {
                euler_text: "10 -120 200".into(),
                euler_order: rotmath::EulerOrder::XZX,
                euler_frame: rotmath::Frame::Extrinsic,
                out_order: rotmath::EulerOrder::XZX,
                out_frame: rotmath::Frame::Extrinsic,
                ..ConverterInput::default()
            },
        ),
        (
            vec!["convert", "--quat", "-0.5,0.5,0.5,0.5", "--json"],
            ConverterInput {
                kind: InputKind::Quaternion,
                quat_text: "[0.5, 0.5, 0.5, -0.5]".into(),
                quat_order: QuatOrder::WLast,
                ..ConverterInput::default()
            },
        ),
        (
            vec!["convert", "--axis-angle", "1,1,1:120", "--json"],
            ConverterInput {
                kind: InputKind::AxisAngle,
                ..ConverterInput::default()
            },
        ),
        (
            vec!["convert", "--matrix", "0,-1,0,1,0,0,0,0,1", "--json"],
            ConverterInput {
                kind: InputKind::Matrix,
                ..ConverterInput::default()
            },
        ),
    ];
    for (args, input) in cases {
        let cli = run_cli(&args);
        let (q, m) = cli_quat_and_matrix(&cli);
        let conv = convert_input(&input).unwrap();
        for (a, b) in q.to_array().iter().zip(conv.quat.to_array()) {
            assert!(
                (a - b).abs() < 1e-12,
                "{args:?}: quat {q:?} vs {:?}",
                conv.quat
            );
        }
        assert!(m.max_abs_diff(&conv.matrix) < 1e-12, "{args:?}: matrix");
        let angles = f64s(&cli["euler"]["angles_deg"]);
        if input.kind == InputKind::Euler {
            for (a, b) in angles.iter().zip(conv.euler.angles_deg()) {
                assert!((a - b).abs() < 1e-9, "{args:?}: euler");
            }
        }
    }
}

#[test]
fn converter_shows_every_form_of_the_default_rotation() {
    let h = app("converter", DESKTOP, false);
    let conv = converter::convert_input(&converter::ConverterInput::default()).unwrap();
    let q = conv.quat;
    let f = converter::f6;
    assert_shows(
        &h,
        &format!("({}, {}, {}, {})", f(q.w), f(q.x), f(q.y), f(q.z)),
    );
    assert_shows(
        &h,
        &format!("({}, {}, {}, {})", f(q.x), f(q.y), f(q.z), f(q.w)),
    );
    assert_shows(&h, &format!("angle {}°", f(conv.angle.to_degrees())));
    for r in 0..3 {
        for c in 0..3 {
            assert_shows(&h, &f(conv.matrix.get(r, c)));
        }
    }
    assert_shows(&h, "ZYX intrinsic: (30.000000°, 45.000000°, 60.000000°)");
    let texts = converter::copy_texts(&conv);
    let three = &texts.iter().find(|(l, _)| *l == "Copy three.js").unwrap().1;
    assert_eq!(
        three,
        &format!("new THREE.Quaternion({}, {}, {}, {})", q.x, q.y, q.z, q.w)
    );
    let scipy = &texts.iter().find(|(l, _)| *l == "Copy scipy").unwrap().1;
    assert!(scipy.starts_with("Rotation.from_quat([") && scipy.ends_with(&format!("{}])", q.w)));
}

#[test]
fn converter_rejects_bad_text_and_keeps_the_last_good_result() {
    let mut h = app("converter", DESKTOP, false);
    let good = converter::convert_input(&converter::ConverterInput {
        kind: converter::InputKind::Quaternion,
        ..Default::default()
    })
    .unwrap()
    .quat;
    let w_first = format!(
        "({}, {}, {}, {})",
        converter::f6(good.w),
        converter::f6(good.x),
        converter::f6(good.y),
        converter::f6(good.z)
    );
    h.get_by_label("Quaternion").click_accesskit();
    h.run();
    assert_eq!(state(&h)["kind"], json!("Quaternion"));
    for (text, message) in [
        ("nan, 0, 0, 0", "Quaternion: NaN is not allowed"),
        ("0, 0, 0, 0", "the quaternion is zero"),
        ("1 2 3", "expected 4 numbers, found 3"),
        ("1, 2, x, 4", "'x' is not a number"),
        ("inf 0 0 0", "Quaternion: infinity is not allowed"),
        (
            "1e999 0 0 0",
            "'1e999' overflows (too large for a 64-bit float)",
        ),
    ] {
        h.get_by_label("Quaternion text")
            .set_text_value_accesskit(text);
        h.run();
        assert_eq!(state(&h)["quat_text"], json!(text));
        assert_shows(&h, message);
        assert_shows(&h, "showing the last valid one");
        assert_shows(&h, &w_first);
    }
    h.get_by_label("Quaternion text")
        .set_text_value_accesskit("[0, 0, 0, 2]");
    h.run();
    assert_shows(&h, "(0.000000, 0.000000, 0.000000, 1.000000)");
    assert_shows(&h, "You typed |q| = 2");
}

#[test]
fn converter_orthonormalizes_a_nearly_orthonormal_matrix() {
    let mut h = app("converter", DESKTOP, false);
    h.get_by_label("Matrix").click_accesskit();
    h.run();
    h.get_by_label("Matrix text")
        .set_text_value_accesskit("1 0 0\n0 1 0\n0 0 1.01");
    h.run();
    assert_shows(&h, "not orthonormal");
    click(&mut h, "Orthonormalize");
    let text = state(&h)["matrix_text"].as_str().unwrap().to_owned();
    let input = converter::ConverterInput {
        kind: converter::InputKind::Matrix,
        matrix_text: text,
        ..Default::default()
    };
    let conv = converter::convert_input(&input).expect("orthonormalized matrix is a rotation");
    assert!(conv.matrix.max_abs_diff(&Mat3::IDENTITY) < 1e-12);
    assert!(!shows(&h, "not orthonormal"));
    // a mirror gets no such button
    h.get_by_label("Matrix text")
        .set_text_value_accesskit("1 0 0 0 1 0 0 0 -1");
    h.run();
    assert_shows(&h, "determinant");
    assert!(h.query_by_label("Orthonormalize").is_none());
}

#[test]
fn converter_warns_at_gimbal_lock_and_explains_minus_q() {
    let mut h = app("converter", DESKTOP, false);
    set_state(
        &mut h,
        serde_json::to_value(converter::ConverterInput::gimbal_lock()).unwrap(),
    )
    .unwrap();
    assert_shows(&h, "Gimbal lock in these angles");
    click(&mut h, "Copy three.js");
    assert_shows(&h, "Copied: three.js");
    assert_shows(&h, "−q (all four signs flipped) is the same rotation");
}

// ---------------------------------------------------------------------------------------------
// errata

#[test]
fn errata_buttons_open_the_lessons_in_their_states() {
    let mut h = app("errata", DESKTOP, false);
    let cases: Vec<(&str, &str, Option<Value>)> = vec![
        (
            "Show the long way (q_a·q_b < 0)",
            "slerp",
            serde_json::to_value(slerp::State::far_apart()).ok(),
        ),
        (
            "Show NaN for equal ends",
            "slerp",
            serde_json::to_value(slerp::State::equal()).ok(),
        ),
        (
            "Show v perpendicular to the axis",
            "rotating-vectors",
            serde_json::to_value(rotating_vectors::State::perpendicular()).ok(),
        ),
        (
            "Show the two tables side by side",
            "quaternions",
            serde_json::to_value(rotlab::lessons::quaternions::State::essay_table()).ok(),
        ),
        ("Show the counts", "cost", None),
        ("Open: Rotation in two dimensions", "rotation-2d", None),
    ];
    for (button, lesson, want) in cases {
        h.state_mut().select("errata").unwrap();
        h.run();
        h.get_by_label(button).click_accesskit();
        h.run();
        assert_eq!(h.state().current_lesson().id(), lesson, "{button}");
        if let Some(want) = want {
            assert_eq!(state(&h), want, "{button}");
        }
    }
    // and the page that opened shows the mistake
    h.state_mut().select("errata").unwrap();
    h.run();
    h.get_by_label("Show NaN for equal ends").click_accesskit();
    h.run();
    assert_shows(&h, "NaN: the two quaternions are equal");
}

#[test]
fn errata_lists_every_entry_of_docs_errata_md() {
    let doc = include_str!("../docs/errata.md");
    let entries = rotlab::lessons::errata::errata();
    for e in &entries {
        if e.number > 0 {
            assert!(
                doc.contains(&format!("## {}. {}", e.number, e.section)),
                "docs/errata.md lacks #{}",
                e.number
            );
        }
    }
    let numbered = entries.iter().filter(|e| e.number > 0).count();
    let in_doc = doc
        .lines()
        .filter(|l| {
            l.starts_with("## ") && l[3..].chars().next().is_some_and(|c| c.is_ascii_digit())
        })
        .count();
    assert_eq!(numbered, in_doc, "one page entry per docs/errata.md entry");
}

// ---------------------------------------------------------------------------------------------
// every page, phone and dark: draws, and every control is named (kittest checks on each run)

#[test]
fn part2_pages_draw_on_a_phone_and_in_dark() {
    for id in [
        "quaternions",
        "rotating-vectors",
        "cost",
        "slerp",
        "converter",
        "errata",
    ] {
        let mut h = app(id, PHONE, true);
        h.run();
        assert_eq!(h.state().current_lesson().id(), id);
        let before = state(&h);
        h.state_mut().current_lesson_mut().reset();
        h.run();
        assert_eq!(
            state(&h),
            before,
            "{id}: reset returns to the starting figure"
        );
    }
}
