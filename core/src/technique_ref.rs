//! Any technique the tool can show: one of the built-ins, or a user-defined expression with the
//! values of its declared parameters. Everything that evaluates, draws, measures or exports a
//! technique takes a [`TechniqueRef`], so a user technique goes wherever a built-in goes.

use crate::expr::{Clamped, UserTechnique};
use crate::framework::{Cosines, Point};
use crate::grid::GridSize;
use crate::params::{Params, Quantity};
use crate::renderer::{Dots, Renderer};
use crate::technique::Technique;
use crate::techniques::Uses;
use glam::Vec3;
use std::fmt;
use std::hash::{Hash, Hasher};
use std::sync::Arc;

/// A user technique together with the values of its declared parameters.
#[derive(Clone, Debug)]
pub struct UserRef {
    /// The compiled technique.
    pub technique: Arc<UserTechnique>,
    /// One value per declared parameter (missing or non-finite ones read the default; all are
    /// clamped into the declared range, see [`UserTechnique::value`]).
    pub values: Vec<f32>,
}

impl UserRef {
    /// A user technique at its declared defaults.
    pub fn new(technique: UserTechnique) -> Self {
        let values = technique.defaults();
        Self {
            technique: Arc::new(technique),
            values,
        }
    }

    /// The same technique with other parameter values.
    pub fn with_values(&self, values: Vec<f32>) -> Self {
        Self {
            technique: self.technique.clone(),
            values,
        }
    }

    /// The values the expression reads: each declared parameter's value, clamped into range.
    pub fn effective_values(&self) -> Vec<f32> {
        (0..self.technique.params.len())
            .map(|k| self.technique.value(k, &self.values))
            .collect()
    }

    /// `name = value` for each declared parameter, for captions and metadata.
    pub fn values_summary(&self) -> String {
        self.technique
            .params
            .iter()
            .zip(self.effective_values())
            .map(|(p, v)| format!("{}={v}", p.name))
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// Equal when name, expression, declared parameters and values (bit for bit) are: two
/// compilations of the same text are the same technique, so caches keyed by it stay warm.
impl PartialEq for UserRef {
    fn eq(&self, other: &Self) -> bool {
        let (a, b) = (&self.technique, &other.technique);
        a.name == b.name
            && a.expr == b.expr
            && a.params == b.params
            && self
                .effective_values()
                .iter()
                .map(|v| v.to_bits())
                .eq(other.effective_values().iter().map(|v| v.to_bits()))
    }
}

impl Eq for UserRef {}

impl Hash for UserRef {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.technique.name.hash(state);
        self.technique.expr.hash(state);
        for p in &self.technique.params {
            p.name.hash(state);
            [p.min, p.max, p.default].map(f32::to_bits).hash(state);
        }
        for v in self.effective_values() {
            v.to_bits().hash(state);
        }
    }
}

/// A built-in technique or a user-defined one.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum TechniqueRef {
    /// One of the shipped techniques.
    Builtin(Technique),
    /// An expression written by the user.
    User(UserRef),
}

impl From<Technique> for TechniqueRef {
    fn from(t: Technique) -> Self {
        TechniqueRef::Builtin(t)
    }
}

impl From<UserRef> for TechniqueRef {
    fn from(u: UserRef) -> Self {
        TechniqueRef::User(u)
    }
}

impl From<&TechniqueRef> for TechniqueRef {
    fn from(t: &TechniqueRef) -> Self {
        t.clone()
    }
}

impl TechniqueRef {
    /// The built-in technique, if it is one.
    pub fn builtin(&self) -> Option<Technique> {
        match self {
            TechniqueRef::Builtin(t) => Some(*t),
            TechniqueRef::User(_) => None,
        }
    }

    /// Whether this is the given built-in.
    pub fn is(&self, t: Technique) -> bool {
        self.builtin() == Some(t)
    }

    /// The user technique, if it is one.
    pub fn user(&self) -> Option<&UserRef> {
        match self {
            TechniqueRef::User(u) => Some(u),
            TechniqueRef::Builtin(_) => None,
        }
    }

    /// The id: a built-in's command-line id, or the user technique's name.
    pub fn id(&self) -> &str {
        match self {
            TechniqueRef::Builtin(t) => t.id(),
            TechniqueRef::User(u) => &u.technique.name,
        }
    }

    /// A display name.
    pub fn name(&self) -> &str {
        match self {
            TechniqueRef::Builtin(t) => t.name(),
            TechniqueRef::User(u) => &u.technique.name,
        }
    }

    /// The label above its heatmap panel: "(d) Chiang" for a built-in, "(user) name" for an
    /// expression (letters belong to the talk's figure and the shipped extras).
    pub fn panel_label(&self) -> String {
        match self {
            TechniqueRef::Builtin(t) => t.panel_label(),
            TechniqueRef::User(u) => format!("(user) {}", u.technique.name),
        }
    }

    /// The formula as text: a built-in's, or the expression as written.
    pub fn formula(&self) -> String {
        match self {
            TechniqueRef::Builtin(t) => t.formula().to_owned(),
            TechniqueRef::User(u) => format!("G = {}", u.technique.expr),
        }
    }

    /// Which of the shared parameters it reads (a user technique: α and δ when its expression
    /// names them; its declared parameters are its own).
    pub fn uses(&self) -> Uses {
        match self {
            TechniqueRef::Builtin(t) => t.uses(),
            TechniqueRef::User(u) => Uses {
                alpha_delta: u.technique.reads_alpha_delta(),
                ..Uses::NOTHING
            },
        }
    }

    /// Which shared parameters it reads under a renderer profile (see [`Renderer::uses`]); a
    /// user technique reads the same under every profile.
    pub fn uses_under(&self, renderer: Renderer) -> Uses {
        match self {
            TechniqueRef::Builtin(t) => renderer.uses(*t),
            TechniqueRef::User(_) => self.uses(),
        }
    }

    /// `params` with every shared parameter it does not read under `params`' renderer set to
    /// its default (see [`Uses::mask`]): the parameters a cache of its results is keyed by.
    pub fn masked(&self, params: &Params) -> Params {
        self.uses_under(params.renderer).mask(params)
    }

    /// The hover text: a built-in's (see [`Technique::tooltip`]), or a user technique's name,
    /// expression, description and parameter values.
    pub fn tooltip(&self) -> String {
        match self {
            TechniqueRef::Builtin(t) => t.tooltip(),
            TechniqueRef::User(u) => {
                let t = &u.technique;
                let mut text = format!("{} (user-defined)\nG = {}", t.name, t.expr);
                if !t.description.is_empty() {
                    text += &format!("\n{}", t.description);
                }
                if !t.params.is_empty() {
                    text += &format!("\n{}", u.values_summary());
                }
                text + "\nEdit it in the Expression tab."
            }
        }
    }

    /// What it does at a point, in one line: a built-in's reason (see [`Technique::explain`]),
    /// or a user technique's expression and value.
    pub fn explain(&self, point: Point, p: &Params) -> String {
        match self {
            TechniqueRef::Builtin(t) => t.explain_value(point, p, self.g_planar(point, p)),
            TechniqueRef::User(u) => format!(
                "(user) {}: G = {:.3} — your expression {}",
                u.technique.name,
                self.g_planar(point, p),
                u.technique.expr
            ),
        }
    }

    /// Whether G reads a smooth (interpolated) normal beside Ng (see
    /// [`crate::techniques::Spec::reads_smooth_normal`]); no user technique does.
    pub fn reads_smooth_normal(&self) -> bool {
        self.builtin()
            .is_some_and(|t| t.spec().reads_smooth_normal())
    }

    /// The technique's band at a column, if it declares one (see
    /// [`crate::techniques::Spec::band`]); user techniques declare none.
    pub fn band(&self, cos_x: f32, p: &Params) -> Option<f32> {
        self.builtin().and_then(|t| t.spec().band(cos_x, p))
    }

    /// G from the shared cosines (see [`Technique::g`] and [`UserTechnique::g_cosines`]): a
    /// built-in as the chosen renderer profile ships it ([`Params::renderer`]), else by the
    /// paper's formula.
    pub fn g(&self, c: Cosines, p: &Params) -> f32 {
        match self {
            TechniqueRef::Builtin(t) => p
                .renderer
                .g(*t, Dots::from_cosines(c), p)
                .unwrap_or_else(|| t.g(c, p)),
            TechniqueRef::User(u) => u.technique.g_cosines(c, None, p, &u.values),
        }
    }

    /// G for many configurations at once, into `out` (as long as `c`): the values of
    /// [`TechniqueRef::g`], with the parameter-only work done once (a user expression runs over
    /// all of them an instruction at a time).
    pub fn g_many(&self, c: &[Cosines], p: &Params, out: &mut [f32]) {
        match self {
            TechniqueRef::Builtin(t) if p.renderer.ships_own(*t) => {
                for (g, c) in out.iter_mut().zip(c) {
                    *g = self.g(*c, p);
                }
            }
            TechniqueRef::Builtin(t) => t.g_many(c, p, out),
            TechniqueRef::User(u) => u.technique.g_many(c, p, &u.values, out),
        }
    }

    /// The planar form G(x, y); the point is clamped into the framework square first.
    pub fn g_planar(&self, point: Point, p: &Params) -> f32 {
        match self {
            TechniqueRef::Builtin(t) => p
                .renderer
                .g(*t, Dots::planar(point.clamped()), p)
                .unwrap_or_else(|| t.g_planar(point, p)),
            TechniqueRef::User(u) => u.technique.g_planar(point, p, &u.values),
        }
    }

    /// The vector form G(ng, ns, wi) (see [`Technique::g_vector`]).
    pub fn g_vector(&self, ng: Vec3, ns: Vec3, wi: Vec3, p: &Params) -> f32 {
        match self {
            TechniqueRef::Builtin(t) if p.renderer.ships_own(*t) => match Dots::of(ng, ns, wi) {
                Some(d) => p.renderer.g(*t, d, p).unwrap_or(0.0),
                None => t.g_degenerate(),
            },
            TechniqueRef::Builtin(t) => t.g_vector(ng, ns, wi, p),
            TechniqueRef::User(u) => u.technique.g_vector(ng, ns, wi, p, &u.values),
        }
    }

    /// The vector form with a smooth normal beside Ng (see [`Technique::g_vector_smooth`]); a
    /// user technique reads Ng alone, like every built-in but `estevez-smooth`.
    pub fn g_vector_smooth(&self, ng: Vec3, n_smooth: Vec3, ns: Vec3, wi: Vec3, p: &Params) -> f32 {
        match self {
            TechniqueRef::Builtin(t) if t.spec().reads_smooth_normal() => {
                t.g_vector_smooth(ng, n_smooth, ns, wi, p)
            }
            TechniqueRef::Builtin(_) | TechniqueRef::User(_) => self.g_vector(ng, ns, wi, p),
        }
    }

    /// The chosen quantity at a planar point: G or G · cos y.
    pub fn value_planar(&self, quantity: Quantity, point: Point, p: &Params) -> f32 {
        match self {
            TechniqueRef::Builtin(_) => {
                let cos_y = Cosines::planar(point).cos_y;
                quantity.apply(self.g_planar(point, p), cos_y)
            }
            TechniqueRef::User(u) => {
                let point = point.clamped();
                let c = Cosines::planar(point);
                let g = u.technique.g_cosines(c, Some(point), p, &u.values);
                quantity.apply(g, c.cos_y)
            }
        }
    }

    /// How many cells of a grid of this size come out NaN, infinite or outside [0, 1] before
    /// clamping: always zero for a built-in.
    pub fn clamped_cells(&self, size: GridSize, p: &Params) -> Clamped {
        match self {
            TechniqueRef::Builtin(_) => Clamped::default(),
            TechniqueRef::User(u) => u.technique.evaluate(size, p, &u.values).1,
        }
    }
}

impl fmt::Display for TechniqueRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;
    use std::f32::consts::FRAC_PI_2;

    fn power(k: f32) -> TechniqueRef {
        let t = UserTechnique::from_toml(
            "name = 'power'\nexpr = 'max(ng_wi, 0) ^ k / max(ns_wi, 1e-6)'\n[[param]]\nname = 'k'\nmin = 0.5\nmax = 4\ndefault = 1",
            std::path::Path::new("power.toml"),
        )
        .unwrap();
        UserRef::new(t).with_values(vec![k]).into()
    }

    #[test]
    fn equal_texts_are_equal_techniques_and_values_tell_them_apart() {
        assert_eq!(power(2.0), power(2.0));
        assert_ne!(power(2.0), power(3.0));
        // Values are clamped into the declared range before comparing: 9 reads as 4.
        assert_eq!(power(9.0), power(4.0));
        let set: HashSet<TechniqueRef> = [power(2.0), power(2.0), power(3.0)].into();
        assert_eq!(set.len(), 2);
        assert_ne!(power(1.0), TechniqueRef::from(Technique::Harsh));
    }

    #[test]
    fn a_user_technique_reads_its_values() {
        let p = Params::default();
        let at = Point::new(0.3, 0.2);
        // k = 1: cos(x + y) / cos y; k = 2 darkens it.
        let one = power(1.0).g_planar(at, &p);
        let want = (0.5f32.cos() / 0.2f32.cos()).min(1.0);
        assert!((one - want).abs() < 1e-6, "{one} vs {want}");
        assert!(power(2.0).g_planar(at, &p) < one);
        assert!(!power(1.0).uses().alpha_delta);
        assert_eq!(power(1.0).panel_label(), "(user) power");
    }

    #[test]
    fn y_keeps_its_sign_in_the_vector_form() {
        // Linear in y, so a sign error would show at once: ωi on the far side of Ng (x + y < 0).
        let t: TechniqueRef =
            UserRef::new(UserTechnique::new("lin", "0.5 + 0.3 * y + 0.1 * x", vec![], "").unwrap())
                .into();
        let p = Params::default();
        for (x, y) in [(0.3, -0.9), (0.3, 0.9), (1.0, -1.5), (0.6, 0.0)] {
            let f = Point::new(x, y).frame();
            let want = 0.5 + 0.3 * y + 0.1 * x;
            let got = t.g_vector(f.ng, f.ns, f.wi, &p);
            assert!((got - want).abs() < 1e-4, "({x}, {y}): {got} vs {want}");
            // Out of the plane, x + y is still the angle to ωi: rotate ωi about Ng.
            let tilted = glam::Quat::from_axis_angle(f.ng, 0.4) * f.wi;
            let c = Cosines::from_vectors(f.ng, f.ns, tilted).unwrap();
            let got = t.g_vector(f.ng, f.ns, tilted, &p);
            let xy = if c.wi_t < 0.0 {
                -c.cos_xy.acos()
            } else {
                c.cos_xy.acos()
            };
            let want =
                (0.5 + 0.3 * (xy - x).clamp(-FRAC_PI_2, FRAC_PI_2) + 0.1 * x).clamp(0.0, 1.0);
            assert!(
                (got - want).abs() < 1e-4,
                "tilted ({x}, {y}): {got} vs {want}"
            );
        }
    }

    #[test]
    fn user_fields_match_the_planar_form_and_count_clamped_cells() {
        let size = GridSize::new(33, 47).unwrap();
        let p = Params::default();
        for q in Quantity::ALL {
            let field = crate::Field::new(power(2.0), p, q);
            let (par, clamped) = field.evaluate_counted(size);
            assert_eq!(par, field.evaluate_serial(size));
            for j in 0..size.height {
                for i in 0..size.width {
                    let want = power(2.0).value_planar(q, size.point(i, j), &p);
                    assert!((par.at(i, j) - want).abs() < 1e-5, "{q} ({i},{j})");
                }
            }
            // k = 2: cos²(x + y) / cos y exceeds 1 near y = 0 only where x is small; never NaN.
            assert_eq!(clamped.non_finite, 0);
            assert_eq!(clamped, power(2.0).clamped_cells(size, &p));
        }
        let wild: TechniqueRef =
            UserRef::new(UserTechnique::new("wild", "1 / (x - 0.5)", vec![], "").unwrap()).into();
        let c = wild.clamped_cells(size, &p);
        assert!(c.out_of_range > 0, "{c:?}");
    }

    #[test]
    fn vector_and_planar_forms_agree_for_user_techniques() {
        let p = Params::default();
        for (x, y) in [
            (0.3, 0.2),
            (1.2, -0.9),
            (0.3, -0.9),
            (0.0, 0.5),
            (1.5, 0.05),
        ] {
            let at = Point::new(x, y);
            let f = at.frame();
            let t = power(2.5);
            let (planar, vector) = (t.g_planar(at, &p), t.g_vector(f.ng, f.ns, f.wi, &p));
            assert!(
                (planar - vector).abs() < 1e-3,
                "({x}, {y}): {planar} vs {vector}"
            );
        }
    }
}
