//! User-defined terminators: a technique written as an expression over the framework's
//! variables, with its own declared parameters, loadable from a small TOML file.
//!
//! ```toml
//! name = "eq3-by-hand"
//! description = "Deshmukh & Green 2020, Eq. 3, written by hand"
//! expr = "smoothstep(0, sin(alpha), ng_wi)"
//!
//! [[param]]            # optional, any number; each becomes a slider
//! name = "k"
//! min = 0.0
//! max = 4.0
//! default = 1.0
//! ```
//!
//! Variables: `x`, `y` (planar), `ng_wi`, `ns_wi`, `ng_ns`, `sin_x` (the vector dot products),
//! `alpha`, `delta`, `pi` and the declared parameters. Functions: `sin cos tan asin acos atan
//! sqrt exp ln abs min max pow clamp lerp smoothstep step`, with GLSL's argument orders
//! (`clamp(v, lo, hi)`, `smoothstep(e0, e1, v)`, `step(edge, v)`, `lerp(a, b, t)` = `mix`).
//! Results that come out NaN, infinite or outside [0, 1] are clamped (NaN to 0) and counted.

pub mod parse;
pub mod program;

use crate::framework::{Cosines, Point};
use crate::grid::{Grid, GridSize};
use crate::params::{Params, Quantity};
use crate::tables::{Columns, Row};
use crate::{Error, Result};
pub use parse::ParseError;
pub use program::Program;
use program::slot;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A declared parameter of a user technique.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ParamDecl {
    /// Its name in the expression.
    pub name: String,
    /// The slider's lower end.
    #[serde(default)]
    pub min: f32,
    /// The slider's upper end.
    #[serde(default = "one")]
    pub max: f32,
    /// Its value until changed.
    #[serde(default)]
    pub default: f32,
}

fn one() -> f32 {
    1.0
}

#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: String,
    expr: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    param: Vec<ParamDecl>,
}

pub use crate::expr_error::ParamError;

/// Checks declared parameters: names of letters, digits and `_` that are not built-in variables
/// and not repeated; finite `min < max` with the default between them.
pub fn check_params(params: &[ParamDecl]) -> std::result::Result<(), ParamError> {
    for (k, p) in params.iter().enumerate() {
        let name_ok = !p.name.is_empty()
            && !p.name.starts_with(|c: char| c.is_ascii_digit())
            && p.name.chars().all(|c| c.is_alphanumeric() || c == '_');
        if !name_ok || program::VARIABLES.iter().any(|(n, _)| *n == p.name) || p.name == "pi" {
            return Err(ParamError::BadName(p.name.clone()));
        }
        if params[..k].iter().any(|q| q.name == p.name) {
            return Err(ParamError::Twice(p.name.clone()));
        }
        if !(p.min.is_finite()
            && p.max.is_finite()
            && p.min < p.max
            && (p.min..=p.max).contains(&p.default))
        {
            return Err(ParamError::BadRange {
                name: p.name.clone(),
                min: p.min,
                max: p.max,
                default: p.default,
            });
        }
    }
    Ok(())
}

/// A technique written as an expression.
#[derive(Clone, Debug, PartialEq)]
pub struct UserTechnique {
    /// Its name.
    pub name: String,
    /// What it is.
    pub description: String,
    /// The expression as written.
    pub expr: String,
    /// Declared parameters.
    pub params: Vec<ParamDecl>,
    /// The compiled expression.
    pub program: Program,
}

/// Values clamped into [0, 1] during an evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Clamped {
    /// Cells whose value was NaN or infinite.
    pub non_finite: usize,
    /// Cells whose finite value was below 0 or above 1.
    pub out_of_range: usize,
}

impl Clamped {
    /// All clamped cells.
    pub fn total(&self) -> usize {
        self.non_finite + self.out_of_range
    }

    /// What was clamped, in one line, where anything was: "expr: 12 of 4096 cells were
    /// clamped into [0, 1] (0 not finite, 12 out of range)", `of` saying which grid (e.g. "of
    /// its heatmap"; empty for the output's). The command line notes it on stderr, the Python
    /// package warns with it.
    pub fn note(&self, technique: &str, cells: usize, of: &str) -> Option<String> {
        if self.total() == 0 {
            return None;
        }
        let of = if of.is_empty() {
            String::new()
        } else {
            format!(" {of}")
        };
        Some(format!(
            "{}: {} of {cells} cells{of} were clamped into [0, 1] ({} not finite, {} out of range)",
            crate::text::excerpt(technique, 40),
            self.total(),
            self.non_finite,
            self.out_of_range
        ))
    }
}

/// A value forced into [0, 1], NaN to 0, with the reason counted.
#[inline]
fn sanitize(v: f32, clamped: &mut Clamped) -> f32 {
    if !v.is_finite() {
        clamped.non_finite += 1;
        if v == f32::INFINITY { 1.0 } else { 0.0 }
    } else if !(0.0..=1.0).contains(&v) {
        clamped.out_of_range += 1;
        v.clamp(0.0, 1.0)
    } else {
        v
    }
}

impl UserTechnique {
    /// A technique from its parts; the expression is compiled and checked here.
    pub fn new(
        name: &str,
        expr: &str,
        params: Vec<ParamDecl>,
        description: &str,
    ) -> std::result::Result<Self, ParseError> {
        let names: Vec<String> = params.iter().map(|p| p.name.clone()).collect();
        let program = Program::compile(expr, &names)?;
        Ok(Self {
            name: name.to_owned(),
            description: description.to_owned(),
            expr: expr.to_owned(),
            params,
            program,
        })
    }

    /// Reads a technique file (TOML: `name`, `expr`, optional `description` and `[[param]]`).
    pub fn from_toml(text: &str, origin: &Path) -> Result<Self> {
        let bad = |message: String| Error::TechniqueFile {
            path: origin.to_path_buf(),
            message,
        };
        let f: File = toml::from_str(text).map_err(|e| bad(e.message().to_owned()))?;
        crate::text::check_name(&f.name).map_err(|e| bad(e.to_string()))?;
        crate::text::check_description(&f.description).map_err(|e| bad(e.to_string()))?;
        check_params(&f.param).map_err(|e| bad(e.to_string()))?;
        Self::new(&f.name, &f.expr, f.param, &f.description).map_err(|e| bad(format!("expr {e}")))
    }

    /// The technique as a technique file (what [`UserTechnique::from_toml`] reads back).
    pub fn to_toml(&self) -> String {
        let f = File {
            name: self.name.clone(),
            expr: self.expr.clone(),
            description: self.description.clone(),
            param: self.params.clone(),
        };
        toml::to_string(&f).unwrap_or_default()
    }

    /// Reads a technique file from disk.
    pub fn load(path: &Path) -> Result<Self> {
        let text = crate::read::read_text_bounded(
            path,
            crate::read::MAX_TECHNIQUE_FILE,
            "technique file",
        )?;
        Self::from_toml(&text, path)
    }

    /// The declared parameters' defaults.
    pub fn defaults(&self) -> Vec<f32> {
        self.params.iter().map(|p| p.default).collect()
    }

    /// The value of each declared parameter: `values[k]` where given and finite, clamped into
    /// the declared range; the default otherwise.
    pub fn value(&self, k: usize, values: &[f32]) -> f32 {
        let p = &self.params[k];
        match values.get(k) {
            Some(v) if v.is_finite() => v.clamp(p.min, p.max),
            _ => p.default,
        }
    }

    /// The slots after the framework's variables: α, δ, then the declared parameters.
    fn constants(&self, params: &Params, values: &[f32]) -> Vec<f32> {
        [params.alpha, params.delta]
            .into_iter()
            .chain((0..self.params.len()).map(|k| self.value(k, values)))
            .collect()
    }

    /// G from the shared cosines, clamped into [0, 1]. A planar caller passes its exact x and y
    /// through `point`; otherwise they are [`Cosines::x`] and [`Cosines::y`], so `cos(x + y)` is
    /// `ng_wi` for 3D vectors as it is in the plane.
    pub fn g_cosines(
        &self,
        c: Cosines,
        point: Option<Point>,
        params: &Params,
        values: &[f32],
    ) -> f32 {
        let point = point.unwrap_or_else(|| Point::new(c.x(), c.y()));
        let mut vars = vec![point.x, point.y, c.cos_xy, c.cos_y, c.cos_x, c.sin_x];
        vars.extend(self.constants(params, values));
        sanitize(self.program.eval(&vars), &mut Clamped::default())
    }

    /// G for many configurations at once (as [`UserTechnique::g_cosines`] with no planar
    /// point, the same values), each instruction running over the whole slice.
    ///
    /// # Panics
    /// If `out` and `cosines` differ in length.
    pub fn g_many(&self, cosines: &[Cosines], params: &Params, values: &[f32], out: &mut [f32]) {
        assert_eq!(out.len(), cosines.len(), "one output per configuration");
        let consts = self.constants(params, values);
        let mut scratch = Vec::new();
        // Chunks keep the stack buffers small enough to stay in cache.
        for (chunk, cs) in out.chunks_mut(4096).zip(cosines.chunks(4096)) {
            // x and y only when the expression reads them (atan2 and acos are not free).
            self.program
                .eval_row(chunk, &mut scratch, |s, buf| match s {
                    slot::X => buf.iter_mut().zip(cs).for_each(|(b, c)| *b = c.x()),
                    slot::Y => buf.iter_mut().zip(cs).for_each(|(b, c)| *b = c.y()),
                    slot::NG_WI => buf.iter_mut().zip(cs).for_each(|(b, c)| *b = c.cos_xy),
                    slot::NS_WI => buf.iter_mut().zip(cs).for_each(|(b, c)| *b = c.cos_y),
                    slot::NG_NS => buf.iter_mut().zip(cs).for_each(|(b, c)| *b = c.cos_x),
                    slot::SIN_X => buf.iter_mut().zip(cs).for_each(|(b, c)| *b = c.sin_x),
                    s => buf.fill(consts.get(s - slot::ALPHA).copied().unwrap_or(0.0)),
                });
        }
        let mut clamped = Clamped::default();
        out.iter_mut().for_each(|v| *v = sanitize(*v, &mut clamped));
    }

    /// G at a planar point (clamped into the square first), clamped into [0, 1].
    pub fn g_planar(&self, point: Point, params: &Params, values: &[f32]) -> f32 {
        let p = point.clamped();
        self.g_cosines(Cosines::planar(p), Some(p), params, values)
    }

    /// G for vectors, through [`Cosines::from_vectors`] and [`UserTechnique::g_cosines`].
    /// A degenerate Ng or ωi (zero or non-finite) gives 0.
    pub fn g_vector(
        &self,
        ng: glam::Vec3,
        ns: glam::Vec3,
        wi: glam::Vec3,
        params: &Params,
        values: &[f32],
    ) -> f32 {
        Cosines::from_vectors(ng, ns, wi).map_or(0.0, |c| self.g_cosines(c, None, params, values))
    }

    /// Evaluates on a grid, a row at a time on the calling thread, clamping and counting what
    /// needed it.
    pub fn evaluate(&self, size: GridSize, params: &Params, values: &[f32]) -> (Grid, Clamped) {
        let mut out = vec![0.0f32; size.cells()];
        let clamped = self.evaluate_into(size, &mut out, params, values, Quantity::G, false);
        (Grid { size, values: out }, clamped)
    }

    /// Evaluates the quantity into a caller's buffer of `size.cells()` values (row-major, row 0
    /// on top), rows spread over rayon's threads when `parallel`. Every instruction of the
    /// compiled program runs over a whole row (see [`Program::eval_row`]).
    ///
    /// # Panics
    /// If `out.len() != size.cells()`.
    pub fn evaluate_into(
        &self,
        size: GridSize,
        out: &mut [f32],
        params: &Params,
        values: &[f32],
        quantity: Quantity,
        parallel: bool,
    ) -> Clamped {
        assert_eq!(
            out.len(),
            size.cells(),
            "buffer does not match the grid size"
        );
        let w = size.width as usize;
        let xs: Vec<f32> = (0..size.width).map(|i| size.x(i)).collect();
        // The kernels' tables: cos(x + y) stays exact near the horizon in a zoomed window.
        let cols = Columns::new(size, |_, _| 0.0);
        let consts = self.constants(params, values);
        let row = |j: usize, row: &mut [f32], scratch: &mut Vec<Vec<f32>>| -> Clamped {
            let y = size.y(j as u32);
            let r = Row::new(size, j as u32);
            let cy = r.cos_y;
            self.program.eval_row(row, scratch, |s, buf| match s {
                slot::X => buf.copy_from_slice(&xs),
                slot::Y => buf.fill(y),
                slot::NG_WI => {
                    let uv = cols.cos_u.iter().zip(&cols.sin_u);
                    for (b, (&cu, &su)) in buf.iter_mut().zip(uv) {
                        *b = r.cos_xy(cu, su);
                    }
                }
                slot::NS_WI => buf.fill(cy),
                slot::NG_NS => buf.copy_from_slice(&cols.cos_x),
                slot::SIN_X => buf.copy_from_slice(&cols.sin_x),
                s => buf.fill(consts.get(s - slot::ALPHA).copied().unwrap_or(0.0)),
            });
            let mut clamped = Clamped::default();
            let cos_y = cy.clamp(0.0, 1.0);
            for v in row.iter_mut() {
                *v = quantity.apply(sanitize(*v, &mut clamped), cos_y);
            }
            clamped
        };
        let add = |a: Clamped, b: Clamped| Clamped {
            non_finite: a.non_finite + b.non_finite,
            out_of_range: a.out_of_range + b.out_of_range,
        };
        if parallel {
            out.par_chunks_mut(w)
                .enumerate()
                .map_init(Vec::new, |scratch, (j, r)| row(j, r, scratch))
                .reduce(Clamped::default, add)
        } else {
            let mut scratch = Vec::new();
            out.chunks_mut(w)
                .enumerate()
                .map(|(j, r)| row(j, r, &mut scratch))
                .fold(Clamped::default(), add)
        }
    }

    /// Whether the expression reads α or δ.
    pub fn reads_alpha_delta(&self) -> bool {
        self.program
            .reads
            .iter()
            .any(|&s| s == slot::ALPHA || s == slot::DELTA)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Field, Quantity, Technique};

    fn examples() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../techniques")
    }

    fn max_diff(a: &Grid, b: &Grid) -> f32 {
        a.values
            .iter()
            .zip(&b.values)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f32::max)
    }

    #[test]
    fn the_shipped_examples_match_their_built_in_counterparts() {
        let size = GridSize::new(96, 192).unwrap();
        let eq3 = UserTechnique::load(&examples().join("eq3.toml")).unwrap();
        let p = Params {
            delta: 0.0,
            ..Params::default()
        };
        let (g, clamped) = eq3.evaluate(size, &p, &eq3.defaults());
        let builtin = Field::new(Technique::DreamWorks, p, Quantity::G).evaluate(size);
        assert!(max_diff(&g, &builtin) < 1e-5, "{}", max_diff(&g, &builtin));
        assert_eq!(clamped.total(), 0);

        let g1p = UserTechnique::load(&examples().join("schussler.toml")).unwrap();
        let (g, _) = g1p.evaluate(size, &Params::default(), &g1p.defaults());
        let builtin =
            Field::new(Technique::Schussler, Params::default(), Quantity::G).evaluate(size);
        assert!(max_diff(&g, &builtin) < 1e-5, "{}", max_diff(&g, &builtin));

        let power = UserTechnique::load(&examples().join("cosine-power.toml")).unwrap();
        assert_eq!(power.params[0].name, "k");
        let (g, _) = power.evaluate(size, &Params::default(), &[1.0]);
        // With k = 1 the cosine power is the plain cosine: the harsh cut.
        let harsh = Field::new(Technique::Harsh, Params::default(), Quantity::G).evaluate(size);
        let off: Vec<usize> = (0..g.values.len())
            .filter(|&n| (g.values[n] - harsh.values[n]).abs() > 1e-5)
            .collect();
        assert!(
            off.len() < size.height as usize,
            "{} cells differ",
            off.len()
        );
        let (soft, _) = power.evaluate(size, &Params::default(), &[2.0]);
        assert!(
            soft.values
                .iter()
                .zip(&g.values)
                .all(|(a, b)| a <= &(b + 1e-6)),
            "a higher power only darkens"
        );
    }

    #[test]
    fn planar_and_row_evaluations_agree() {
        let t = UserTechnique::new(
            "t",
            "smoothstep(0, sin(alpha + delta * (1 - ng_ns)), ng_wi)",
            vec![],
            "",
        )
        .unwrap();
        let size = GridSize::new(16, 32).unwrap();
        let (g, _) = t.evaluate(size, &Params::default(), &[]);
        for j in 0..size.height {
            for i in 0..size.width {
                let want = t.g_planar(size.point(i, j), &Params::default(), &[]);
                assert!((g.at(i, j) - want).abs() < 1e-5);
            }
        }
        let f = size.point(5, 9).frame();
        let v = t.g_vector(f.ng, f.ns, f.wi, &Params::default(), &[]);
        assert!((v - g.at(5, 9)).abs() < 1e-4);
    }

    #[test]
    fn many_at_once_equals_one_at_a_time() {
        let t = UserTechnique::new(
            "t",
            "0.5 + 0.3 * y - 0.2 * x + ng_wi * ns_wi * sin_x / max(ng_ns, 0.1)",
            vec![],
            "",
        )
        .unwrap();
        let mut rand = crate::test_rng::uniform(5);
        let cosines: Vec<Cosines> = (0..5000)
            .filter_map(|_| {
                let mut v = || glam::Vec3::new(rand(), rand(), rand());
                Cosines::from_vectors(v(), v(), v())
            })
            .collect();
        let p = Params::default();
        let mut many = vec![f32::NAN; cosines.len()];
        t.g_many(&cosines, &p, &[], &mut many);
        for (c, g) in cosines.iter().zip(&many) {
            assert!((t.g_cosines(*c, None, &p, &[]) - g).abs() < 1e-6);
        }
    }

    #[test]
    fn bad_values_are_clamped_and_counted() {
        let t = UserTechnique::new("t", "1 / (x - 0.5) + ln(y)", vec![], "").unwrap();
        let (g, clamped) = t.evaluate(GridSize::new(8, 8).unwrap(), &Params::default(), &[]);
        assert!(g.values.iter().all(|v| (0.0..=1.0).contains(v)));
        assert!(
            clamped.non_finite > 0 && clamped.out_of_range > 0,
            "{clamped:?}"
        );
    }

    #[test]
    fn bad_files_say_what_is_wrong() {
        let origin = Path::new("mine.toml");
        let cases = [
            ("name = 'a'", "expr"),
            ("name = 'a'\nexpr = 'ng_wi +'", "expr at column 8"),
            (
                "name = 'a'\nexpr = 'k'\n[[param]]\nname = 'x'",
                "not allowed",
            ),
            (
                "name = 'a'\nexpr = 'k'\n[[param]]\nname = 'k'\nmin = 1\nmax = 0",
                "min < max",
            ),
            ("not toml at all ===", "mine.toml"),
        ];
        for (text, want) in cases {
            let e = UserTechnique::from_toml(text, origin)
                .unwrap_err()
                .to_string();
            assert!(e.contains(want) && e.contains("mine.toml"), "{text:?}: {e}");
        }
    }
}
