//! The math subcommands of the `rotlab` command line (`convert`, `slerp`, `quat`).
//!
//! ```text
//! rotlab convert (--euler ORDER:A,B,C [--extrinsic] | --quat W,X,Y,Z | --axis-angle X,Y,Z:ANGLE
//!                 | --matrix M00,M01,M02,M10,M11,M12,M20,M21,M22)
//!                [--to-order ORDER] [--extrinsic] [--radians] [--json]
//! rotlab slerp --from W,X,Y,Z --to W,X,Y,Z --t T [--long] [--json]
//! rotlab quat (mul P Q | conj P | inv P | norm P) [--json]
//! ```
//!
//! * A flag's value is always the next argument, taken verbatim (so `--quat -0.5,0.5,0.5,0.5`
//!   and `--t -0` work). Numbers may be written in any form Rust's `f64` parser accepts
//!   (`-0.5`, `1e-17`, `90`, `+1`); NaN, infinities and overflow (`1e999`) are rejected.
//! * Angles are degrees unless `--radians`. Quaternions are `W,X,Y,Z`; matrices are 9 numbers,
//!   row by row. All math is `f64` (rotmath).
//! * Euler convention (rotmath's): the i-th angle turns about the i-th letter's axis; intrinsic
//!   `ZYX:A,B,C` = Rz(A)·Ry(B)·Rx(C); `--extrinsic` `ZYX:A,B,C` = Rx(C)·Ry(B)·Rz(A).
//!
//! ## `convert --json` output
//!
//! One JSON object:
//!
//! * `"input"`: `"euler"`, `"quat"`, `"axis_angle"` or `"matrix"`.
//! * `"quat"`: `[w, x, y, z]`, unit, canonical sign (w ≥ 0; if w = 0 the first nonzero of x, y, z
//!   is positive).
//! * `"matrix"`: three rows of three numbers (the matrix of that quaternion).
//! * `"axis_angle"`: `{"axis": [x, y, z], "angle_deg": a, "angle_rad": r}`, angle in [0°, 180°];
//!   the identity has axis `[1, 0, 0]` and angle 0.
//! * `"euler"`: `{"order": "ZYX", "intrinsic": true, "angles_deg": [..], "angles_rad": [..]}`.
//!   For `--euler` input without `--to-order` these are the input angles, unchanged. Otherwise
//!   they are extracted for `--to-order` (default `ZYX`) in the input's frame (Euler input) or
//!   intrinsic unless `--extrinsic` (other inputs): middle angle in [−90°, 90°] (Tait–Bryan) or
//!   [0°, 180°] (proper Euler); at gimbal lock the third angle is 0 and the coupled turn is all in
//!   the first.
//! * `"gimbal_lock"` (for that Euler triple): `{"locked": bool, "coupled": [0, 2] or [],
//!   "coupled_axes": ["Z", "X"] or [], "coupling": "sum" | "difference" | null, "margin_deg": m,
//!   "min_singular_value": s}`. `coupled` lists the **indices** (0-based, into `angles_deg`) of the
//!   two angles whose axes line up when locked — always the first and third — and `coupling` says
//!   whether only their sum or only their difference still matters. `margin_deg` is how far the
//!   middle angle is from the nearest lock value (±90° Tait–Bryan, 0°/180° proper Euler).
//!
//! `--radians` changes only how input angles are read: the `*_deg` keys are always degrees and
//! the `*_rad` keys always radians.
//!
//! ## `slerp`
//!
//! Inputs are normalized (zero is an error). Output `{"quat": [w, x, y, z], "t": t, "arc":
//! "shortest" | "long"}`: the point at `t` on the arc that starts at the normalized `--from`
//! (not sign-canonicalized, so a path stays continuous). `--long` takes the long way round. Any
//! finite `t` is accepted: outside [0, 1] it extrapolates along the same great circle.
//!
//! ## `quat`
//!
//! The raw algebra, no normalization or sign change: `{"result": [w, x, y, z]}` (mul, conj, inv)
//! or `{"result": n}` (norm). `mul P Q` is the Hamilton product P·Q; `inv` is q*/|q|² (zero is an
//! error).

use rotmath::{
    slerp, AngleUnit, Arc, Euler, EulerOrder, EulerTarget, Frame, GimbalAnalysis, ListError,
    ListSyntax, Mat3, Quat, RotationInput, Vec3,
};
use serde_json::{json, Value};

const USAGE: &str = "usage:
  rotlab convert (--euler ORDER:A,B,C | --quat W,X,Y,Z | --axis-angle X,Y,Z:ANGLE | --matrix M00,...,M22)
                 [--to-order ORDER] [--extrinsic] [--radians] [--json]
  rotlab slerp --from W,X,Y,Z --to W,X,Y,Z --t T [--long] [--json]
  rotlab quat (mul P Q | conj P | inv P | norm P) [--json]
angles are degrees unless --radians; quaternions W,X,Y,Z; matrices 9 numbers row by row";

/// Runs one math subcommand. `args[0]` is the subcommand name.
/// Returns the text for stdout, or the message for `error: ...` on stderr (exit status 2).
pub fn run(args: &[String]) -> Result<String, String> {
    let Some((sub, rest)) = args.split_first() else {
        return Err("missing subcommand: use convert, slerp or quat".into());
    };
    match sub.as_str() {
        "convert" => convert(rest),
        "slerp" => slerp_cmd(rest),
        "quat" => quat_cmd(rest),
        other => Err(format!(
            "unknown subcommand '{other}': use convert, slerp or quat"
        )),
    }
}

// ---------------------------------------------------------------------------------------------
// argument parsing

struct Parsed {
    values: Vec<(&'static str, String)>,
    switches: Vec<&'static str>,
    positional: Vec<String>,
}

impl Parsed {
    fn value(&self, name: &str) -> Option<&str> {
        self.values
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v.as_str())
    }
    fn has(&self, name: &str) -> bool {
        self.switches.contains(&name)
    }
}

fn parse_args(
    args: &[String],
    value_flags: &[&'static str],
    switch_flags: &[&'static str],
    allow_positional: bool,
) -> Result<Parsed, String> {
    let mut p = Parsed {
        values: Vec::new(),
        switches: Vec::new(),
        positional: Vec::new(),
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if let Some(&name) = value_flags.iter().find(|f| **f == a.as_str()) {
            let Some(v) = it.next() else {
                return Err(format!("missing value after {name}"));
            };
            if p.value(name).is_some() {
                return Err(format!("{name} given twice"));
            }
            p.values.push((name, v.clone()));
        } else if let Some(&name) = switch_flags.iter().find(|f| **f == a.as_str()) {
            if !p.switches.contains(&name) {
                p.switches.push(name);
            }
        } else if a.starts_with("--") {
            if let Some((flag, _)) = a.split_once('=') {
                if value_flags.contains(&flag) {
                    return Err(format!(
                        "write the value of {flag} as the next argument ('{flag} VALUE'), not '{a}'"
                    ));
                }
            }
            return Err(format!("unknown option '{}'", one_line(a)));
        } else if allow_positional {
            p.positional.push(a.clone());
        } else {
            return Err(format!("unexpected argument '{}'", one_line(a)));
        }
    }
    Ok(p)
}

/// Keeps error messages on one line whatever the user typed.
fn one_line(s: &str) -> String {
    let t: String = s
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    if t.chars().count() > 60 {
        format!("{}…", t.chars().take(60).collect::<String>())
    } else {
        t
    }
}

/// One number (rotmath's strict parser), the error naming the flag.
fn parse_num(s: &str, what: &str) -> Result<f64, String> {
    rotmath::parse_number(s).map_err(|e| format!("{what}: {e}"))
}

/// Exactly `n` comma-separated numbers (rotmath's strict parser), the error naming the flag and
/// the expected `shape`.
fn parse_list(s: &str, n: usize, what: &str, shape: &str) -> Result<Vec<f64>, String> {
    rotmath::parse_list(s, n, ListSyntax::Commas).map_err(|e| match e {
        ListError::Count { found, .. } => {
            format!("{what} needs {n} comma-separated numbers ({shape}), got {found}")
        }
        e => format!("{what}: {e}"),
    })
}

fn parse_quat(s: &str, what: &str) -> Result<Quat<f64>, String> {
    let v = parse_list(s, 4, what, "W,X,Y,Z")?;
    Ok(Quat::new(v[0], v[1], v[2], v[3]))
}

fn parse_order(s: &str, what: &str) -> Result<EulerOrder, String> {
    EulerOrder::parse(s).map_err(|e| format!("{what}: {e}"))
}

/// `-0.0` → `0.0`, so the JSON never shows `-0.0`.
fn clean(x: f64) -> f64 {
    if x == 0.0 {
        0.0
    } else {
        x
    }
}

fn cleaned<const N: usize>(a: [f64; N]) -> [f64; N] {
    a.map(clean)
}

/// For the human-readable table: fixed decimals, no `-0.000000`.
fn fmt6(x: f64) -> String {
    let s = format!("{x:.6}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

// ---------------------------------------------------------------------------------------------
// convert

fn convert(args: &[String]) -> Result<String, String> {
    let p = parse_args(
        args,
        &[
            "--euler",
            "--quat",
            "--axis-angle",
            "--matrix",
            "--to-order",
        ],
        &["--extrinsic", "--radians", "--json", "--help"],
        false,
    )?;
    if p.has("--help") {
        return Ok(USAGE.to_string());
    }
    let radians = p.has("--radians");
    let extrinsic = p.has("--extrinsic");
    let inputs: Vec<&str> = ["--euler", "--quat", "--axis-angle", "--matrix"]
        .into_iter()
        .filter(|f| p.value(f).is_some())
        .collect();
    let input = match inputs.as_slice() {
        [] => {
            return Err("no input: give one of --euler, --quat, --axis-angle or --matrix".into());
        }
        [one] => *one,
        many => {
            return Err(format!(
                "give exactly one input, got {}",
                many.join(" and ")
            ));
        }
    };
    let to_order = p
        .value("--to-order")
        .map(|s| parse_order(s, "--to-order"))
        .transpose()?;
    let value = p.value(input).unwrap_or_default();

    let frame = if extrinsic {
        Frame::Extrinsic
    } else {
        Frame::Intrinsic
    };
    let unit = if radians {
        AngleUnit::Radians
    } else {
        AngleUnit::Degrees
    };
    let (rotation, kind) = match input {
        "--euler" => {
            let Some((order_s, angles_s)) = value.split_once(':') else {
                return Err(format!(
                    "--euler expects ORDER:A,B,C (e.g. ZYX:30,45,60), got '{}'",
                    one_line(value)
                ));
            };
            let order = parse_order(order_s, "--euler")?;
            let a = parse_list(angles_s, 3, "--euler", "ORDER:A,B,C")?;
            let angles = [a[0], a[1], a[2]];
            (
                RotationInput::Euler {
                    order,
                    frame,
                    angles,
                    unit,
                },
                "euler",
            )
        }
        "--quat" => (RotationInput::Quat(parse_quat(value, "--quat")?), "quat"),
        "--axis-angle" => {
            let Some((axis_s, angle_s)) = value.split_once(':') else {
                return Err(format!(
                    "--axis-angle expects X,Y,Z:ANGLE (e.g. 0,0,1:90), got '{}'",
                    one_line(value)
                ));
            };
            let a = parse_list(axis_s, 3, "--axis-angle", "X,Y,Z:ANGLE")?;
            let angle = parse_num(angle_s, "--axis-angle")?;
            let axis = Vec3::new(a[0], a[1], a[2]);
            (RotationInput::AxisAngle { axis, angle, unit }, "axis_angle")
        }
        _ => {
            let v = parse_list(
                value,
                9,
                "--matrix",
                "M00,M01,M02,M10,M11,M12,M20,M21,M22, row by row",
            )?;
            let m = Mat3::from_rows([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]);
            (RotationInput::Matrix(m), "matrix")
        }
    };
    // The Euler triple reported: Euler input without --to-order as typed, anything else
    // extracted for --to-order (default ZYX) in the frame of --extrinsic.
    let target = match (to_order, rotation) {
        (Some(o), _) => EulerTarget::Extract(o, frame),
        (None, RotationInput::Euler { order, .. }) => EulerTarget::PreferTyped(order, frame),
        (None, _) => EulerTarget::Extract(EulerOrder::ZYX, frame),
    };
    let c = rotmath::convert(&rotation, target).map_err(|e| format!("{input}: {e}"))?;
    let (q, m, euler, g) = (c.quat, c.matrix, c.euler, c.gimbal);
    let (angles_deg, angles_rad) = (c.euler_deg, c.euler.angles);
    let (axis, ang) = (c.axis, c.angle);

    if p.has("--json") {
        let rows = m.to_rows();
        let obj = json!({
            "input": kind,
            "quat": cleaned(q.to_array()),
            "matrix": [cleaned(rows[0]), cleaned(rows[1]), cleaned(rows[2])],
            "axis_angle": {
                "axis": cleaned(axis.to_array()),
                "angle_deg": clean(ang.to_degrees()),
                "angle_rad": clean(ang),
            },
            "euler": {
                "order": euler.order.to_string(),
                "intrinsic": euler.frame == Frame::Intrinsic,
                "angles_deg": cleaned(angles_deg),
                "angles_rad": cleaned(angles_rad),
            },
            "gimbal_lock": gimbal_json(&euler, &g),
        });
        return Ok(obj.to_string());
    }

    let frame_name = |e: &Euler<f64>| match e.frame {
        Frame::Intrinsic => "intrinsic",
        Frame::Extrinsic => "extrinsic",
    };
    let mut out = String::new();
    out.push_str(&format!(
        "quaternion (w, x, y, z): {}\n",
        q.to_array().map(fmt6).join("  ")
    ));
    out.push_str("rotation matrix:\n");
    for row in m.to_rows() {
        out.push_str(&format!(
            "  {}\n",
            row.map(|v| format!("{:>10}", fmt6(v))).join(" ")
        ));
    }
    out.push_str(&format!(
        "axis-angle: axis ({}), angle {}°\n",
        axis.to_array().map(fmt6).join(", "),
        fmt6(ang.to_degrees())
    ));
    out.push_str(&format!(
        "Euler {} {} (degrees): {}\n",
        euler.order,
        frame_name(&euler),
        angles_deg.map(fmt6).join(", ")
    ));
    if g.locked {
        let ax = euler.order.axes();
        let [i, j] = g.coupled.unwrap_or([0, 2]);
        out.push_str(&format!(
            "gimbal lock: LOCKED — angles {} ({}) and {} ({}) turn about the same axis; only their {} matters",
            i + 1,
            ax[i],
            j + 1,
            ax[j],
            if g.coupled_sum == Some(true) { "sum" } else { "difference" }
        ));
    } else {
        out.push_str(&format!(
            "gimbal lock: no (middle angle {}° from the nearest lock)",
            fmt6(g.margin_deg)
        ));
    }
    Ok(out)
}

fn gimbal_json(e: &Euler<f64>, g: &GimbalAnalysis) -> Value {
    let axes = e.order.axes();
    let (coupled, names): (Vec<usize>, Vec<String>) = match g.coupled {
        Some([i, j]) => (vec![i, j], vec![axes[i].to_string(), axes[j].to_string()]),
        None => (vec![], vec![]),
    };
    let coupling = match g.coupled_sum {
        Some(true) => json!("sum"),
        Some(false) => json!("difference"),
        None => Value::Null,
    };
    json!({
        "locked": g.locked,
        "coupled": coupled,
        "coupled_axes": names,
        "coupling": coupling,
        "margin_deg": clean(g.margin_deg),
        "min_singular_value": clean(g.min_singular_value),
    })
}

// ---------------------------------------------------------------------------------------------
// slerp

fn slerp_cmd(args: &[String]) -> Result<String, String> {
    let p = parse_args(
        args,
        &["--from", "--to", "--t"],
        &["--long", "--json", "--help"],
        false,
    )?;
    if p.has("--help") {
        return Ok(USAGE.to_string());
    }
    let need = |f: &str| p.value(f).ok_or_else(|| format!("slerp needs {f}"));
    let from = parse_quat(need("--from")?, "--from")?
        .normalize()
        .map_err(|e| format!("--from: {e}"))?;
    let to = parse_quat(need("--to")?, "--to")?
        .normalize()
        .map_err(|e| format!("--to: {e}"))?;
    let t = parse_num(need("--t")?, "--t")?;
    let arc = if p.has("--long") {
        Arc::Long
    } else {
        Arc::Shortest
    };
    let q = slerp(from, to, t, arc);
    if !q.is_finite() {
        return Err("the interpolated quaternion is not finite".into());
    }
    let arc_name = if arc == Arc::Long { "long" } else { "shortest" };
    if p.has("--json") {
        return Ok(
            json!({ "quat": cleaned(q.to_array()), "t": clean(t), "arc": arc_name }).to_string(),
        );
    }
    Ok(format!(
        "slerp at t = {t} ({arc_name} arc): quaternion (w, x, y, z): {}",
        q.to_array().map(fmt6).join("  ")
    ))
}

// ---------------------------------------------------------------------------------------------
// quat

fn quat_cmd(args: &[String]) -> Result<String, String> {
    let p = parse_args(args, &[], &["--json", "--help"], true)?;
    if p.has("--help") {
        return Ok(USAGE.to_string());
    }
    let Some((op, operands)) = p.positional.split_first() else {
        return Err("quat needs an operation: mul P Q, conj P, inv P or norm P".into());
    };
    let arity = match op.as_str() {
        "mul" => 2,
        "conj" | "inv" | "norm" => 1,
        other => {
            return Err(format!(
                "unknown quat operation '{}': use mul, conj, inv or norm",
                one_line(other)
            ))
        }
    };
    if operands.len() != arity {
        let want = if arity == 2 {
            "two quaternions P Q"
        } else {
            "one quaternion P"
        };
        return Err(format!(
            "quat {op} takes {want} (W,X,Y,Z), got {}",
            operands.len()
        ));
    }
    let names = ["P", "Q"];
    let qs: Vec<Quat<f64>> = operands
        .iter()
        .zip(names)
        .map(|(s, n)| parse_quat(s, n))
        .collect::<Result<_, _>>()?;
    let result: Value = match op.as_str() {
        "mul" => quat_value(qs[0].mul(qs[1]))?,
        "conj" => quat_value(qs[0].conjugate())?,
        "inv" => quat_value(qs[0].inverse().map_err(|e| format!("inv: {e}"))?)?,
        _ => {
            let n = qs[0].norm();
            if !n.is_finite() {
                return Err("the norm overflows (too large for a 64-bit float)".into());
            }
            json!(n)
        }
    };
    if p.has("--json") {
        return Ok(json!({ "result": result }).to_string());
    }
    let text = match &result {
        Value::Array(a) => a
            .iter()
            .map(|v| v.to_string())
            .collect::<Vec<_>>()
            .join("  "),
        v => v.to_string(),
    };
    Ok(format!("result: {text}"))
}

fn quat_value(q: Quat<f64>) -> Result<Value, String> {
    if !q.is_finite() {
        return Err("the result overflows (too large for a 64-bit float)".into());
    }
    Ok(json!(cleaned(q.to_array())))
}
