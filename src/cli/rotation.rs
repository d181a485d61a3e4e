//! `hyperarc rotation`: a calculator that explains one 4D rotation.

use std::fmt::Write as _;

use anyhow::{Context, bail};
use glam::DMat4;
use serde::Serialize;

use crate::math::{Plane, QuatWxyz, Rot4};

/// Input: one of `--p/--q`, one or more `--plane/--angle`, or `--matrix`.
#[derive(Debug, clap::Args)]
#[command(after_help = "Examples:\n  \
    hyperarc rotation --plane xw --angle 30\n  \
    hyperarc rotation --p 0.5 -0.5 0.5 -0.5 --q 1 0 0 0 --json\n  \
    hyperarc rotation --plane xy --angle 90 --plane zw --angle 45\n  \
    hyperarc rotation --matrix 0 -1 0 0  1 0 0 0  0 0 1 0  0 0 0 1")]
pub struct RotationArgs {
    /// --p/--q or --plane/--angle.
    #[command(flatten)]
    pub orientation: OrientationArgs,
    /// 16 numbers, row-major, rows and columns in (x, y, z, w) order, v′ = M v. A slightly
    /// non-orthogonal matrix is repaired to the nearest rotation.
    #[arg(long, num_args = 16, value_name = "M", allow_negative_numbers = true)]
    pub matrix: Option<Vec<f64>>,
    /// Print exactly one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// An orientation on the command line: `--p W X Y Z --q W X Y Z`, or `--plane P --angle A`
/// pairs composed in order. Shared by every subcommand that takes one.
#[derive(Debug, Default, clap::Args)]
pub struct OrientationArgs {
    /// Left quaternion p, real part first (w x y z); normalised. Needs --q.
    #[arg(long, num_args = 4, value_names = ["W", "X", "Y", "Z"], allow_negative_numbers = true)]
    pub p: Option<Vec<f64>>,
    /// Right quaternion q, real part first (w x y z); normalised. Needs --p.
    #[arg(long, num_args = 4, value_names = ["W", "X", "Y", "Z"], allow_negative_numbers = true)]
    pub q: Option<Vec<f64>>,
    /// A coordinate plane (xy, xz, xw, yz, yw, zw); repeat with --angle to compose, the
    /// first given applied first.
    #[arg(long)]
    pub plane: Vec<String>,
    /// The angle for each --plane, in degrees (radians with --radians); turns the plane's
    /// first axis toward its second.
    #[arg(long, allow_negative_numbers = true)]
    pub angle: Vec<f64>,
    /// Read --angle in radians.
    #[arg(long)]
    pub radians: bool,
}

impl OrientationArgs {
    /// The orientation, or `None` when no flag was given.
    pub fn rot(&self) -> anyhow::Result<Option<Rot4>> {
        orientation_from_args(
            self.p.as_deref(),
            self.q.as_deref(),
            &self.plane,
            &self.angle,
            self.radians,
        )
    }
}

/// The JSON printed by `--json`.
#[derive(Debug, Serialize)]
pub struct RotationReport {
    /// Left quaternion.
    pub p: QuatWxyz,
    /// Right quaternion.
    pub q: QuatWxyz,
    /// Rows of the matrix in (x, y, z, w) order, v′ = M v.
    pub matrix: [[f64; 4]; 4],
    /// α ≥ β ≥ 0 in radians.
    pub angles: [f64; 2],
    /// identity, simple, left-isoclinic, right-isoclinic, double or central-inversion.
    pub kind: &'static str,
    /// An orthonormal basis (x, y, z, w) of each invariant plane, in the order of
    /// `angles`; each turns its first vector toward its second.
    pub planes: [[[f64; 4]; 2]; 2],
}

impl RotationReport {
    /// Everything there is to say about `r`.
    #[must_use]
    pub fn new(r: &Rot4) -> Self {
        let d = r.decompose();
        Self {
            p: r.p().into(),
            q: r.q().into(),
            matrix: rows(&r.to_mat4()),
            angles: d.angles,
            kind: d.kind.name(),
            planes: d.planes.map(|pl| pl.map(|v| v.to_array())),
        }
    }
}

fn rows(m: &DMat4) -> [[f64; 4]; 4] {
    m.transpose().to_cols_array_2d()
}

/// Runs the calculator, printing to stdout.
pub fn run(args: &RotationArgs) -> anyhow::Result<()> {
    let (rot, note) = parse_input(args)?;
    let report = RotationReport::new(&rot);
    if args.json {
        if let Some(note) = &note {
            super::output::note(&format!("note: {note}"));
        }
        super::output::line(&serde_json::to_string(&report)?)?;
    } else {
        super::output::text(&render_text(&report, note.as_deref()))?;
    }
    Ok(())
}

fn parse_input(args: &RotationArgs) -> anyhow::Result<(Rot4, Option<String>)> {
    let o = &args.orientation;
    let given = [
        o.p.is_some() || o.q.is_some(),
        !o.plane.is_empty() || !o.angle.is_empty(),
        args.matrix.is_some(),
    ];
    match given.iter().filter(|g| **g).count() {
        0 => bail!(
            "give a rotation: --p W X Y Z --q W X Y Z, --plane P --angle A, or --matrix with 16 numbers"
        ),
        1 => {}
        _ => bail!("give only one of --p/--q, --plane/--angle and --matrix"),
    }
    if let Some(values) = args.matrix.as_deref() {
        let Ok(entries) = <[f64; 16]>::try_from(values) else {
            bail!("--matrix takes 16 numbers, got {}", values.len());
        };
        let m = DMat4::from_cols_array(&entries).transpose();
        let rot = Rot4::from_mat4(m).context("--matrix is not a rotation")?;
        let off = rot.repair_distance(&m);
        let note = (off > 1e-9).then(|| {
            format!(
                "the matrix was not exactly orthogonal; this is the nearest rotation (entries moved by up to {off:.2e})"
            )
        });
        return Ok((rot, note));
    }
    Ok((o.rot()?.unwrap_or(Rot4::IDENTITY), None))
}

/// The largest angle `--angle` takes, in degrees.
pub const MAX_ANGLE_DEG: f64 = 1e6;

/// The orientation given by `--p/--q` or by `--plane/--angle` pairs (composed, the first
/// applied first), or `None` when neither was given. Shared by every subcommand that
/// takes an orientation.
pub fn orientation_from_args(
    p: Option<&[f64]>,
    q: Option<&[f64]>,
    planes: &[String],
    angles: &[f64],
    radians: bool,
) -> anyhow::Result<Option<Rot4>> {
    if p.is_some() || q.is_some() {
        if !planes.is_empty() || !angles.is_empty() {
            bail!("give either --p/--q or --plane/--angle, not both");
        }
        let (Some(p), Some(q)) = (p, q) else {
            bail!("--p and --q go together: give both quaternions, real part first");
        };
        return Ok(Some(
            Rot4::from_wxyz(four(p)?, four(q)?).context("bad quaternion")?,
        ));
    }
    if planes.len() != angles.len() {
        bail!(
            "each --plane needs one --angle: got {} planes and {} angles",
            planes.len(),
            angles.len()
        );
    }
    if planes.is_empty() {
        return Ok(None);
    }
    let mut rot = Rot4::IDENTITY;
    for (name, &angle) in planes.iter().zip(angles) {
        let plane: Plane = name.parse()?;
        let radians = if radians { angle } else { angle.to_radians() };
        // Beyond this an f64 angle has lost the precision that sin and cos need.
        if !radians.is_finite() || radians.abs() > MAX_ANGLE_DEG.to_radians() {
            bail!(
                "--angle {} is outside ±{MAX_ANGLE_DEG}° (±{:.1} rad): an angle that large has no precision left",
                crate::scene::limits::shown_number(angle),
                MAX_ANGLE_DEG.to_radians()
            );
        }
        rot = Rot4::from_plane_angle(plane, radians)
            .with_context(|| format!("bad angle {angle}"))?
            * rot;
    }
    Ok(Some(rot))
}

fn four(v: &[f64]) -> anyhow::Result<[f64; 4]> {
    <[f64; 4]>::try_from(v)
        .map_err(|_| anyhow::anyhow!("a quaternion takes 4 numbers (w x y z), got {}", v.len()))
}

/// Formats a number for people: 6 decimals, and no "-0.000000".
fn num(x: f64) -> String {
    let s = format!("{x:.6}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0.000000".into()
    } else {
        s
    }
}

fn render_text(r: &RotationReport, note: Option<&str>) -> String {
    let mut out = String::new();
    let quat = |q: &QuatWxyz| format!("({}, {}, {}, {})", num(q.w), num(q.x), num(q.y), num(q.z));
    let vec = |v: &[f64; 4]| {
        format!(
            "({}, {}, {}, {})",
            num(v[0]),
            num(v[1]),
            num(v[2]),
            num(v[3])
        )
    };
    let _ = writeln!(
        out,
        "4D rotation v' = p v q^-1  (quaternions as w, x, y, z)"
    );
    let _ = writeln!(out, "  p = {}", quat(&r.p));
    let _ = writeln!(out, "  q = {}", quat(&r.q));
    let _ = writeln!(out, "kind: {}", r.kind);
    for (i, (angle, [e1, e2])) in r.angles.iter().zip(&r.planes).enumerate() {
        let name = if i == 0 { "alpha" } else { "beta " };
        let _ = writeln!(
            out,
            "  {name} = {:>11} deg ({} rad) in the plane of e1 = {}, e2 = {} (e1 turns toward e2)",
            num(angle.to_degrees()),
            num(*angle),
            vec(e1),
            vec(e2)
        );
    }
    let _ = writeln!(
        out,
        "matrix, rows and columns in (x, y, z, w) order, v' = M v:"
    );
    for row in &r.matrix {
        let cells: Vec<String> = row.iter().map(|x| format!("{:>10}", num(*x))).collect();
        let _ = writeln!(out, "  [{} ]", cells.join(""));
    }
    if let Some(note) = note {
        let _ = writeln!(out, "note: {note}");
    }
    out
}
