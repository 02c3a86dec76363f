//! The cost lesson (§3.5): counted operations, the live benchmark, drift.

use crate::common::*;

use egui_kittest::kittest::Queryable;
use serde_json::json;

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
    // Counted by hand (docs/errata.md, erratum 13): the unfactored quaternion matrix takes the
    // 9 products b², c², d², bc, ad, ac, bd, cd, ab and doubles each (18 ×), then 2 additions
    // on each diagonal entry and 1 on each other entry (12 +); the closed-form Euler matrix
    // takes the sines and cosines of three angles (6 trig).
    assert_eq!((q2m.mul, q2m.add), (18, 12));
    assert_eq!(e2m.trig, 6);
    assert_shows(&h, "the quaternion's matrix takes 18 ×, 12 +");
    assert_shows(
        &h,
        &format!("{} ×, {} +, 6 trig in closed form", e2m.mul, e2m.add),
    );
    assert_shows(&h, "Counted by running rotmath's own formulas");
    assert_shows(&h, "Nothing measured yet");
    // Building a quaternion from Euler angles needs the same sines and cosines of the three
    // half angles (6 trig, by hand); the quaternion's matrix needs none.
    let e2q = get("Euler → quaternion");
    assert_eq!((e2q.trig, q2m.trig), (6, 0));
    assert_shows(
        &h,
        "The Euler route calls sin/cos 6 times; a quaternion already in hand needs none, but building \
         it from Euler angles costs 6 trig calls too (Euler → quaternion, above).",
    );
    assert_shows(&h, "The two are not on one scale");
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
    for m in rotlab::lessons::cost::benchmark::BatchMethod::ALL {
        assert_shows(&h, &format!("{}: ", m.name()));
    }
    assert_eq!(
        h.query_all_by_label_contains("ns per point (").count(),
        rotlab::lessons::cost::benchmark::BatchMethod::ALL.len()
    );
    h.run(); // settles: no repaint requested once finished

    // cancel part-way
    click(&mut h, "1e7");
    h.get_by_label("Run benchmark").click_accesskit();
    h.step();
    h.step();
    click(&mut h, "Cancel benchmark");
    assert!(shows(&h, "(cancelled)") || shows(&h, "Nothing measured yet"));
    assert!(has_label(&h, "Run benchmark"));
}

#[test]
fn cost_bench_run_state_machine_finishes_with_positive_times() {
    let mut run = rotlab::lessons::cost::benchmark::BenchRun::new(2000);
    assert!(!run.done());
    run.run_to_completion();
    assert!(run.done());
    assert_eq!(run.progress(), 1.0);
    let r = run.results();
    assert_eq!(
        r.len(),
        rotlab::lessons::cost::benchmark::BatchMethod::ALL.len()
    );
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
    let a = rotmath::Drift::compose(10_000, 1.0, true);
    let b = rotmath::Drift::compose(10_000, 1.0, true);
    assert_eq!(a, b);
    let last = |v: &[[f64; 2]]| v.last().unwrap()[1];
    assert!(last(&a.matrix) > 1e-6, "plain f32 products drift");
    assert!(last(&a.matrix_renorm) < last(&a.matrix));
    assert!(last(&a.quat_renorm) < last(&a.quat));
    assert!(last(&a.quat_renorm) < 1e-6);

    let mut h = app("cost", DESKTOP, false);
    let d = rotmath::Drift::compose(10_000, 1.0, false);
    let e = last(&d.matrix);
    assert!(e > 1e-7 && e < 1e-3, "a visible f32 drift: {e}");
    assert_shows(
        &h,
        &format!(
            "matrix error {}",
            format!("{e:.1e}").replace('-', "\u{2212}")
        ),
    );
    click(&mut h, "Renormalize after every step");
    assert_eq!(state(&h)["renormalize"], json!(true));
    assert_shows(&h, "Renormalized every step:");
    set_number(&mut h, "Drift steps", f64::NAN);
    assert_eq!(state(&h)["drift_steps"], json!(10000.0));
    assert_shows(&h, "not a finite number");
    assert!(set_state(&mut h, json!({"bench_n": 5.0})).is_err());
}
