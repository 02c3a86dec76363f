//! CLI tests: run the real `rotlab` binary and check its answers against glam (an independent
//! implementation); that bad input exits 2 with a one-line `error: ` message and a usage error
//! with clap's message; `--help`, `--version`, `--flag=value`, suggestions, completions;
//! status 1 for a runtime failure; and the JSON contract (`json.rs`). Rendering for real is in
//! `render.rs`.

use std::process::Command;

use glam::{DMat3, DQuat};
use serde_json::Value;

mod help;
mod json;
mod math;
mod render;
mod usage;

pub struct Out {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

pub fn rotlab(args: &[&str]) -> Out {
    let o = Command::new(env!("CARGO_BIN_EXE_rotlab"))
        .args(args)
        .output()
        .expect("run rotlab");
    Out {
        code: o.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
    }
}

pub fn json(args: &[&str]) -> Value {
    let o = rotlab(args);
    assert_eq!(o.code, 0, "{args:?}: {}", o.stderr);
    assert_eq!(
        o.stdout.trim().lines().count(),
        1,
        "one JSON object on one line"
    );
    serde_json::from_str(o.stdout.trim()).unwrap_or_else(|e| panic!("{args:?}: {e}: {}", o.stdout))
}

pub fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap_or_else(|| panic!("not a number: {x}")))
        .collect()
}

pub fn matrix(v: &Value) -> DMat3 {
    let r: Vec<Vec<f64>> = v.as_array().unwrap().iter().map(nums).collect();
    assert_eq!(r.len(), 3);
    DMat3::from_cols_array_2d(&[
        [r[0][0], r[1][0], r[2][0]],
        [r[0][1], r[1][1], r[2][1]],
        [r[0][2], r[1][2], r[2][2]],
    ])
}

pub fn quat(v: &Value) -> DQuat {
    let q = nums(v);
    assert_eq!(q.len(), 4);
    DQuat::from_xyzw(q[1], q[2], q[3], q[0])
}

pub fn same_rotation(a: DQuat, b: DQuat, tol: f64) -> bool {
    a.abs_diff_eq(b, tol) || a.abs_diff_eq(-b, tol)
}

pub fn deg(d: f64) -> f64 {
    d.to_radians()
}
