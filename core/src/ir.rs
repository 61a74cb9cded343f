//! The small language snippet bodies are written in: expressions over the three vectors `ng`,
//! `ns`, `wi` and earlier `let`s, and a body of `let`s and a result. Each technique writes its
//! body once in it, following the core's own evaluation step for step (the same clamps, guards
//! and order of operations); [`crate::snippet`] prints a body in C++, GLSL, HLSL, OSL or Rust.

use crate::expr::parse::Func;

/// An expression over the three vectors `ng`, `ns`, `wi` and earlier `let`s.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A number.
    Num(f32),
    /// A named value.
    Var(&'static str),
    /// a · b of two of the vectors.
    Dot(&'static str, &'static str),
    /// |a × b| of two of the vectors.
    CrossLen(&'static str, &'static str),
    /// a + b.
    Add(Box<Expr>, Box<Expr>),
    /// a − b.
    Sub(Box<Expr>, Box<Expr>),
    /// a · b.
    Mul(Box<Expr>, Box<Expr>),
    /// a / b.
    Div(Box<Expr>, Box<Expr>),
    /// min(a, b).
    Min(Box<Expr>, Box<Expr>),
    /// max(a, b).
    Max(Box<Expr>, Box<Expr>),
    /// clamp(v, lo, hi).
    Clamp(Box<Expr>, Box<Expr>, Box<Expr>),
    /// √v.
    Sqrt(Box<Expr>),
    /// cos v.
    Cos(Box<Expr>),
    /// acos v.
    Acos(Box<Expr>),
    /// −v.
    Neg(Box<Expr>),
    /// atan2(y, x).
    Atan2(Box<Expr>, Box<Expr>),
    /// One of the expression language's functions (those without a node of their own).
    Call(Func, Vec<Expr>),
    /// lhs > rhs ? a : b, or lhs ≥ rhs when `or_equal`.
    Select {
        /// Left of the comparison.
        lhs: Box<Expr>,
        /// Right of the comparison.
        rhs: Box<Expr>,
        /// ≥ instead of >.
        or_equal: bool,
        /// Value when true.
        then: Box<Expr>,
        /// Value when false.
        otherwise: Box<Expr>,
    },
}

/// A number.
pub fn num(v: f32) -> Expr {
    Expr::Num(v)
}
/// A named value (a vector or an earlier `let`).
pub fn var(n: &'static str) -> Expr {
    Expr::Var(n)
}
/// a + b.
pub fn add(a: Expr, b: Expr) -> Expr {
    Expr::Add(a.into(), b.into())
}
/// a − b.
pub fn sub(a: Expr, b: Expr) -> Expr {
    Expr::Sub(a.into(), b.into())
}
/// a · b.
pub fn mul(a: Expr, b: Expr) -> Expr {
    Expr::Mul(a.into(), b.into())
}
/// a / b.
pub fn div(a: Expr, b: Expr) -> Expr {
    Expr::Div(a.into(), b.into())
}
/// min(a, b).
pub fn min(a: Expr, b: Expr) -> Expr {
    Expr::Min(a.into(), b.into())
}
/// max(a, b).
pub fn max(a: Expr, b: Expr) -> Expr {
    Expr::Max(a.into(), b.into())
}
/// clamp(v, lo, hi) with constant bounds.
pub fn clamp(v: Expr, lo: f32, hi: f32) -> Expr {
    Expr::Clamp(v.into(), num(lo).into(), num(hi).into())
}
/// `lhs > rhs ? then : otherwise` (`≥` when `or_equal`).
pub fn select(lhs: Expr, rhs: Expr, or_equal: bool, then: Expr, otherwise: Expr) -> Expr {
    Expr::Select {
        lhs: lhs.into(),
        rhs: rhs.into(),
        or_equal,
        then: then.into(),
        otherwise: otherwise.into(),
    }
}

/// A function body: `let`s, then a returned expression.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// Named intermediate values, in order.
    pub lets: Vec<(&'static str, Expr)>,
    /// The result.
    pub result: Expr,
}

impl Expr {
    /// Whether the expression reads the named value.
    pub fn reads(&self, name: &str) -> bool {
        match self {
            Expr::Num(_) => false,
            Expr::Var(n) => *n == name,
            Expr::Dot(a, b) | Expr::CrossLen(a, b) => *a == name || *b == name,
            Expr::Add(a, b)
            | Expr::Sub(a, b)
            | Expr::Mul(a, b)
            | Expr::Div(a, b)
            | Expr::Min(a, b)
            | Expr::Max(a, b)
            | Expr::Atan2(a, b) => a.reads(name) || b.reads(name),
            Expr::Clamp(a, b, c) => a.reads(name) || b.reads(name) || c.reads(name),
            Expr::Sqrt(a) | Expr::Cos(a) | Expr::Acos(a) | Expr::Neg(a) => a.reads(name),
            Expr::Call(_, args) => args.iter().any(|a| a.reads(name)),
            Expr::Select {
                lhs,
                rhs,
                then,
                otherwise,
                ..
            } => lhs.reads(name) || rhs.reads(name) || then.reads(name) || otherwise.reads(name),
        }
    }
}

impl Expr {
    /// Whether the expression calls `f`.
    pub fn calls(&self, f: Func) -> bool {
        let any = |es: &[&Expr]| es.iter().any(|e| e.calls(f));
        match self {
            Expr::Num(_) | Expr::Var(_) | Expr::Dot(..) | Expr::CrossLen(..) => false,
            Expr::Add(a, b)
            | Expr::Sub(a, b)
            | Expr::Mul(a, b)
            | Expr::Div(a, b)
            | Expr::Min(a, b)
            | Expr::Max(a, b)
            | Expr::Atan2(a, b) => any(&[a, b]),
            Expr::Clamp(a, b, c) => any(&[a, b, c]),
            Expr::Sqrt(a) | Expr::Cos(a) | Expr::Acos(a) | Expr::Neg(a) => a.calls(f),
            Expr::Call(g, args) => *g == f || args.iter().any(|a| a.calls(f)),
            Expr::Select {
                lhs,
                rhs,
                then,
                otherwise,
                ..
            } => any(&[lhs, rhs, then, otherwise]),
        }
    }
}

impl Body {
    /// A body of `let`s and a result, without the `let`s nothing reads.
    pub fn new(lets: Vec<(&'static str, Expr)>, result: Expr) -> Self {
        Self { lets, result }.pruned()
    }

    /// A body that is one expression.
    pub fn returning(result: Expr) -> Self {
        Self::new(Vec::new(), result)
    }

    /// Whether the body calls `f` anywhere.
    pub fn calls(&self, f: Func) -> bool {
        self.result.calls(f) || self.lets.iter().any(|(_, e)| e.calls(f))
    }

    /// Whether anything in the body reads the named value.
    pub fn reads(&self, name: &str) -> bool {
        self.result.reads(name) || self.lets.iter().any(|(_, e)| e.reads(name))
    }

    /// Drops the `let`s nothing reads (compilers warn about them).
    fn pruned(mut self) -> Self {
        while let Some(k) = self
            .lets
            .iter()
            .position(|(n, _)| !self.result.reads(n) && !self.lets.iter().any(|(_, e)| e.reads(n)))
        {
            self.lets.remove(k);
        }
        self
    }
}

/// The smallest positive normal f32, the core's guard on divisions.
pub const TINY: f32 = f32::MIN_POSITIVE;

/// cos x and sin x as the core forms them from unit vectors.
pub fn cos_sin_x(lets: &mut Vec<(&'static str, Expr)>) {
    lets.push(("dot_x", Expr::Dot("ng", "ns")));
    lets.push(("cos_x", clamp(var("dot_x"), 0.0, 1.0)));
    lets.push((
        "sin_x",
        select(
            var("dot_x"),
            num(0.0),
            true,
            min(Expr::CrossLen("ng", "ns"), num(1.0)),
            num(1.0),
        ),
    ));
}

/// cos(x + y) = Ng·ωi, clamped to [−1, 1] as [`crate::Cosines::from_vectors`] does.
pub fn cos_xy() -> Expr {
    clamp(Expr::Dot("ng", "wi"), -1.0, 1.0)
}

/// cos y = Ns·ωi, clamped to [0, 1] as [`crate::Cosines::from_vectors`] does.
pub fn cos_y() -> Expr {
    clamp(Expr::Dot("ns", "wi"), 0.0, 1.0)
}
