//! The math subcommands, `convert`, `slerp` and `quat`: the essay's formulas on the command line.
//!
//! Flags that take numbers keep them as text: clap only splits the command line, and rotmath's
//! strict parser reads the numbers after, so a bad number is one line `error: ...` naming the
//! flag, as the Converter page says it. Every value may start with a minus sign
//! (`allow_hyphen_values`): a flag's value is always the next argument. What `--json` prints is
//! stated once, in `json.md` (the module's documentation below), and tests/app/cli/json.rs runs
//! every example in it.
//!
#![doc = include_str!("json.md")]

use clap::{ArgGroup, Args, Subcommand};
use rotmath::{
    slerp, AngleUnit, Arc, Euler, EulerOrder, EulerTarget, Frame, GimbalAnalysis, ListError,
    ListSyntax, Mat3, Quat, RotationInput, Vec3,
};
use serde_json::{json, Value};

const CONVERT_EXAMPLES: &str = "\
Examples:
  rotlab convert --euler ZYX:30,45,60 --json          # intrinsic: Rz(30°)·Ry(45°)·Rx(60°)
  rotlab convert --euler ZYX:30,45,60 --extrinsic     # fixed Z, then Y, then X: Rx·Ry·Rz
  rotlab convert --quat -0.5,0.5,0.5,0.5 --to-order ZXZ --json
  rotlab convert --axis-angle 0,0,1:90 --json
  rotlab convert --matrix 1,0,0,0,0,-1,0,1,0 --json
  rotlab convert --euler=ZYX:1.2,0.3,0 --radians";

const SLERP_EXAMPLES: &str = "\
Examples:
  rotlab slerp --from 1,0,0,0 --to 0,0,0,1 --t 0.5 --json
  rotlab slerp --from 1,0,0,0 --to 0,0,0,1 --t 0.5 --long
  rotlab slerp --from 1,0,0,0 --to 0,0,0,1 --t -0.25     # outside 0..1: extrapolates";

const QUAT_EXAMPLES: &str = "\
Examples:
  rotlab quat mul 0,1,0,0 0,0,1,0 --json     # i·j = k  →  {\"result\":[0.0,0.0,0.0,1.0]}
  rotlab quat conj 1,2,3,4
  rotlab quat inv -1,2,-3,4 --json
  rotlab quat norm 3,4,0,0";

/// The math subcommands; the `rotlab` parser (cli/mod.rs) flattens them into its subcommands.
#[derive(Debug, Subcommand)]
pub enum MathCommand {
    /// Convert one rotation into every representation, with the gimbal-lock analysis
    ///
    /// Give exactly one of --euler, --quat, --axis-angle, --matrix. Angles are degrees unless
    /// --radians; quaternions are W,X,Y,Z; matrices are 9 numbers, row by row. The i-th Euler
    /// angle turns about the i-th letter's axis: intrinsic ZYX:A,B,C is Rz(A)·Ry(B)·Rx(C), and
    /// with --extrinsic it is Rx(C)·Ry(B)·Rz(A).
    #[command(after_help = CONVERT_EXAMPLES)]
    Convert(ConvertArgs),
    /// Spherical linear interpolation between two quaternions
    ///
    /// Both are normalized (zero is an error). Prints the point at --t on the arc that starts
    /// at --from, the shortest one unless --long. Any finite --t is accepted: outside 0..1 it
    /// extrapolates along the same great circle.
    #[command(after_help = SLERP_EXAMPLES)]
    Slerp(SlerpArgs),
    /// Quaternion algebra, raw: no normalization or sign change
    #[command(after_help = QUAT_EXAMPLES)]
    Quat(QuatArgs),
}

impl MathCommand {
    /// Runs the subcommand: the text for stdout, or the message for one line `error: ...` on
    /// stderr (bad input: exit status 2).
    pub fn run(&self) -> Result<String, String> {
        match self {
            Self::Convert(a) => convert(a),
            Self::Slerp(a) => slerp_cmd(a),
            Self::Quat(a) => quat_cmd(a),
        }
    }
}

/// `rotlab convert`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("input").required(true)))]
pub struct ConvertArgs {
    /// Euler angles, e.g. ZYX:30,45,60 (ORDER is three of X, Y, Z, no letter twice in a row)
    #[arg(
        long,
        value_name = "ORDER:A,B,C",
        group = "input",
        allow_hyphen_values = true
    )]
    pub euler: Option<String>,
    /// A quaternion W,X,Y,Z (normalized; need not be unit)
    #[arg(
        long,
        value_name = "W,X,Y,Z",
        group = "input",
        allow_hyphen_values = true
    )]
    pub quat: Option<String>,
    /// An axis and an angle, e.g. 0,0,1:90 (the axis need not be unit)
    #[arg(
        long,
        value_name = "X,Y,Z:ANGLE",
        group = "input",
        allow_hyphen_values = true
    )]
    pub axis_angle: Option<String>,
    /// A rotation matrix, 9 numbers row by row
    #[arg(
        long,
        value_name = "M00,...,M22",
        group = "input",
        allow_hyphen_values = true
    )]
    pub matrix: Option<String>,
    /// The Euler order to report [default: the --euler order, otherwise ZYX]
    #[arg(long, value_name = "ORDER", allow_hyphen_values = true)]
    pub to_order: Option<String>,
    /// Euler angles about the fixed axes (in and out); default intrinsic
    #[arg(long, overrides_with = "extrinsic")]
    pub extrinsic: bool,
    /// Read input angles as radians (the *_deg and *_rad keys stay what they say)
    #[arg(long, overrides_with = "radians")]
    pub radians: bool,
    /// Print one JSON object instead of text
    #[arg(long, overrides_with = "json")]
    pub json: bool,
}

/// `rotlab slerp`.
#[derive(Debug, Args)]
pub struct SlerpArgs {
    /// The start quaternion W,X,Y,Z
    #[arg(long, value_name = "W,X,Y,Z", allow_hyphen_values = true)]
    pub from: String,
    /// The end quaternion W,X,Y,Z
    #[arg(long, value_name = "W,X,Y,Z", allow_hyphen_values = true)]
    pub to: String,
    /// Where on the arc: 0 is --from, 1 is --to
    #[arg(long = "t", value_name = "T", allow_hyphen_values = true)]
    pub t: String,
    /// Take the long way round
    #[arg(long, overrides_with = "long")]
    pub long: bool,
    /// Print one JSON object instead of text
    #[arg(long, overrides_with = "json")]
    pub json: bool,
}

/// `rotlab quat`.
#[derive(Debug, Args)]
#[command(
    subcommand_required = true,
    arg_required_else_help = false,
    disable_help_subcommand = true
)]
pub struct QuatArgs {
    #[command(subcommand)]
    pub op: QuatOp,
    /// Print one JSON object instead of text
    #[arg(long, global = true, overrides_with = "json")]
    pub json: bool,
}

/// `rotlab quat OP`: quaternions are W,X,Y,Z and may start with a minus sign.
#[derive(Debug, Subcommand)]
pub enum QuatOp {
    /// The Hamilton product P·Q
    #[command(after_help = "Example:\n  rotlab quat mul 0,1,0,0 0,0,1,0     # i·j = k")]
    Mul {
        #[arg(value_name = "P", allow_hyphen_values = true)]
        p: String,
        #[arg(value_name = "Q", allow_hyphen_values = true)]
        q: String,
    },
    /// The conjugate P* = (w, −x, −y, −z)
    #[command(after_help = "Example:\n  rotlab quat conj 1,2,3,4 --json")]
    Conj {
        #[arg(value_name = "P", allow_hyphen_values = true)]
        p: String,
    },
    /// The inverse P*/|P|² (zero is an error)
    #[command(after_help = "Example:\n  rotlab quat inv -1,2,-3,4")]
    Inv {
        #[arg(value_name = "P", allow_hyphen_values = true)]
        p: String,
    },
    /// The norm |P|
    #[command(after_help = "Example:\n  rotlab quat norm 3,4,0,0     # 5")]
    Norm {
        #[arg(value_name = "P", allow_hyphen_values = true)]
        p: String,
    },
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

/// The one rotation `convert` is given, as typed after its flag.
#[derive(Clone, Copy)]
enum ConvertInput<'a> {
    Euler(&'a str),
    Quat(&'a str),
    AxisAngle(&'a str),
    Matrix(&'a str),
}

impl ConvertInput<'_> {
    fn flag(self) -> &'static str {
        match self {
            Self::Euler(_) => "--euler",
            Self::Quat(_) => "--quat",
            Self::AxisAngle(_) => "--axis-angle",
            Self::Matrix(_) => "--matrix",
        }
    }
}

impl ConvertArgs {
    /// The input flag given (clap's group "input" allows exactly one).
    fn input(&self) -> Option<ConvertInput<'_>> {
        (self.euler.as_deref().map(ConvertInput::Euler))
            .or_else(|| self.quat.as_deref().map(ConvertInput::Quat))
            .or_else(|| self.axis_angle.as_deref().map(ConvertInput::AxisAngle))
            .or_else(|| self.matrix.as_deref().map(ConvertInput::Matrix))
    }
}

fn convert(a: &ConvertArgs) -> Result<String, String> {
    let (radians, extrinsic) = (a.radians, a.extrinsic);
    let input = a
        .input()
        .ok_or("no input: give one of --euler, --quat, --axis-angle or --matrix")?;
    let to_order = a
        .to_order
        .as_deref()
        .map(|s| parse_order(s, "--to-order"))
        .transpose()?;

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
        ConvertInput::Euler(value) => {
            let Some((order_s, angles_s)) = value.split_once(':') else {
                return Err(format!(
                    "--euler expects ORDER:A,B,C (e.g. ZYX:30,45,60), got '{}'",
                    rotmath::quote_input(value)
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
        ConvertInput::Quat(value) => (RotationInput::Quat(parse_quat(value, "--quat")?), "quat"),
        ConvertInput::AxisAngle(value) => {
            let Some((axis_s, angle_s)) = value.split_once(':') else {
                return Err(format!(
                    "--axis-angle expects X,Y,Z:ANGLE (e.g. 0,0,1:90), got '{}'",
                    rotmath::quote_input(value)
                ));
            };
            let a = parse_list(axis_s, 3, "--axis-angle", "X,Y,Z:ANGLE")?;
            let angle = parse_num(angle_s, "--axis-angle")?;
            let axis = Vec3::new(a[0], a[1], a[2]);
            (RotationInput::AxisAngle { axis, angle, unit }, "axis_angle")
        }
        ConvertInput::Matrix(value) => {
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
    let c = rotmath::convert(&rotation, target).map_err(|e| format!("{}: {e}", input.flag()))?;
    let (q, m, euler, g) = (c.quat, c.matrix, c.euler, c.gimbal);
    let (angles_deg, angles_rad) = (c.euler_deg, c.euler.angles);
    let (axis, ang) = (c.axis, c.angle);

    if a.json {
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

fn slerp_cmd(a: &SlerpArgs) -> Result<String, String> {
    let from = parse_quat(&a.from, "--from")?
        .normalize()
        .map_err(|e| format!("--from: {e}"))?;
    let to = parse_quat(&a.to, "--to")?
        .normalize()
        .map_err(|e| format!("--to: {e}"))?;
    let t = parse_num(&a.t, "--t")?;
    let arc = if a.long { Arc::Long } else { Arc::Shortest };
    let q = slerp(from, to, t, arc);
    if !q.is_finite() {
        return Err("the interpolated quaternion is not finite".into());
    }
    let arc_name = if arc == Arc::Long { "long" } else { "shortest" };
    if a.json {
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

fn quat_cmd(a: &QuatArgs) -> Result<String, String> {
    let result: Value = match &a.op {
        QuatOp::Mul { p, q } => {
            let (p, q) = (parse_quat(p, "P")?, parse_quat(q, "Q")?);
            quat_value(p.mul_quat(q))?
        }
        QuatOp::Conj { p } => quat_value(parse_quat(p, "P")?.conjugate())?,
        QuatOp::Inv { p } => {
            let inverse = parse_quat(p, "P")?.inverse();
            quat_value(inverse.map_err(|e| format!("inv: {e}"))?)?
        }
        QuatOp::Norm { p } => {
            let n = parse_quat(p, "P")?.norm();
            if !n.is_finite() {
                return Err("the norm overflows (too large for a 64-bit float)".into());
            }
            json!(n)
        }
    };
    if a.json {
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
