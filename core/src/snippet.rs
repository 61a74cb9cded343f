//! Code snippets: a self-contained `shadow_terminator(ng, ns, wi)` for a technique with its
//! parameters baked in, in C++, GLSL, HLSL, OSL or Rust, for TDs porting a fix into a renderer.
//!
//! Each built-in writes its body once in the small language of [`crate::ir`], following the
//! core's own evaluation step for step (the same clamps, guards and order of operations); a user
//! expression is lowered into the same language here; and this module prints a body in each
//! language's idiom. The printed functions therefore return the core's values for unit-length
//! vectors; the tests compile the C++ and Rust outputs and check that at sampled points.

use crate::expr::parse::{Ast, BinOp, Func};
use crate::expr::program::VARIABLES;
use crate::ir::{
    Body, Expr, add, clamp, cos_sin_x, cos_xy, cos_y, div, max, min, mul, num, select, sub, var,
};
use crate::params::Params;
use crate::technique::Technique;
use crate::technique_ref::{TechniqueRef, UserRef};
use crate::{Error, Result};
use std::fmt::Write;
use std::str::FromStr;

/// A target language.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Lang {
    /// C++17, with a minimal `Vec3` unless `SHADOW_TERMINATOR_HAVE_VEC3` is defined.
    Cpp,
    /// GLSL, `vec3`.
    Glsl,
    /// HLSL, `float3`.
    Hlsl,
    /// Open Shading Language, `vector`.
    Osl,
    /// Rust with glam's `Vec3`.
    Rust,
}

impl Lang {
    /// Every language.
    pub const ALL: [Lang; 5] = [Lang::Cpp, Lang::Glsl, Lang::Hlsl, Lang::Osl, Lang::Rust];

    /// The id on the command line.
    pub fn id(self) -> &'static str {
        match self {
            Lang::Cpp => "cpp",
            Lang::Glsl => "glsl",
            Lang::Hlsl => "hlsl",
            Lang::Osl => "osl",
            Lang::Rust => "rust",
        }
    }

    /// The usual extension of a source file in the language (a C++ snippet is a header).
    pub fn extension(self) -> &'static str {
        match self {
            Lang::Cpp => "h",
            Lang::Glsl => "glsl",
            Lang::Hlsl => "hlsl",
            Lang::Osl => "osl",
            Lang::Rust => "rs",
        }
    }

    /// A label for menus.
    pub fn label(self) -> &'static str {
        match self {
            Lang::Cpp => "C++",
            Lang::Glsl => "GLSL",
            Lang::Hlsl => "HLSL",
            Lang::Osl => "OSL",
            Lang::Rust => "Rust",
        }
    }
}

impl FromStr for Lang {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        let key = s.trim().to_ascii_lowercase();
        let key = match key.as_str() {
            "c++" | "cxx" => "cpp",
            "rs" => "rust",
            k => k,
        };
        Lang::ALL
            .into_iter()
            .find(|l| l.id() == key)
            .ok_or_else(|| Error::UnknownLanguage(s.to_owned()))
    }
}

/// The body of a technique with its parameters baked in (see [`crate::techniques::Spec::body`]).
pub fn body(technique: Technique, p: &Params) -> Body {
    technique.spec().body(p)
}

/// The framework's variables as the core's vector form of a user technique obtains them (see
/// [`crate::expr::UserTechnique::g_cosines`]), named as in the expression language.
fn user_variables(lets: &mut Vec<(&'static str, Expr)>) {
    use std::f32::consts::FRAC_PI_2;
    cos_sin_x(lets);
    lets.push(("ng_ns", var("cos_x")));
    lets.push(("ng_wi", cos_xy()));
    lets.push(("ns_wi", cos_y()));
    lets.push(("x", Expr::Atan2(var("sin_x").into(), var("cos_x").into())));
    // ωi·t̂, t̂ the direction Ns leans toward: its sign says on which side of Ng ωi lies.
    lets.push(("lean", Expr::CrossLen("ng", "ns")));
    let along = sub(
        Expr::Dot("ns", "wi"),
        mul(var("dot_x"), Expr::Dot("ng", "wi")),
    );
    lets.push((
        "wi_t",
        select(
            var("lean"),
            num(0.0),
            false,
            div(along, var("lean")),
            num(0.0),
        ),
    ));
    lets.push(("xy", Expr::Acos(var("ng_wi").into())));
    let signed = select(
        num(0.0),
        var("wi_t"),
        false,
        Expr::Neg(var("xy").into()),
        var("xy"),
    );
    lets.push(("y", clamp(sub(signed, var("x")), -FRAC_PI_2, FRAC_PI_2)));
}

/// A user expression as snippet IR, with α, δ and the declared parameters baked in as numbers.
fn lower(ast: &Ast, u: &UserRef, p: &Params) -> Expr {
    let go = |a: &Ast| lower(a, u, p);
    match ast {
        Ast::Num(v) => num(*v),
        Ast::Var(n) if n == "pi" => num(std::f32::consts::PI),
        Ast::Var(n) => match n.as_str() {
            "alpha" => num(p.alpha),
            "delta" => num(p.delta),
            // The framework's variables are `let`s of the same names (see `user_variables`).
            name => match VARIABLES.iter().find(|(v, _)| *v == name) {
                Some((v, _)) => var(v),
                None => {
                    let k = u.technique.params.iter().position(|d| d.name == name);
                    // Compiled programs only name declared parameters; 0 as the evaluator
                    // reads anything else.
                    num(k.map_or(0.0, |k| u.technique.value(k, &u.values)))
                }
            },
        },
        Ast::Neg(a) => Expr::Neg(go(a).into()),
        Ast::Bin(op, a, b) => {
            let (a, b) = (go(a), go(b));
            match op {
                BinOp::Add => add(a, b),
                BinOp::Sub => sub(a, b),
                BinOp::Mul => mul(a, b),
                BinOp::Div => div(a, b),
                BinOp::Pow => Expr::Call(Func::Pow, vec![a, b]),
            }
        }
        Ast::Call(f, args) => {
            let mut a: Vec<Expr> = args.iter().map(go).collect();
            match (f, a.len()) {
                (Func::Sqrt, 1) => Expr::Sqrt(a.remove(0).into()),
                (Func::Cos, 1) => Expr::Cos(a.remove(0).into()),
                (Func::Acos, 1) => Expr::Acos(a.remove(0).into()),
                (Func::Min, 2) => {
                    let b = a.pop().expect("two");
                    min(a.remove(0), b)
                }
                (Func::Max, 2) => {
                    let b = a.pop().expect("two");
                    max(a.remove(0), b)
                }
                // max then min, as the evaluator does (no undefined order when lo > hi).
                (Func::Clamp, 3) => {
                    let hi = a.pop().expect("three");
                    let lo = a.pop().expect("three");
                    min(max(a.remove(0), lo), hi)
                }
                (Func::Lerp, 3) => {
                    let t = a.pop().expect("three");
                    let b = a.pop().expect("three");
                    let a0 = a.remove(0);
                    add(a0.clone(), mul(sub(b, a0), t))
                }
                // step(edge, v) = v < edge ? 0 : 1.
                (Func::Step, 2) => {
                    let v = a.pop().expect("two");
                    let edge = a.remove(0);
                    select(edge, v, false, num(0.0), num(1.0))
                }
                _ => Expr::Call(*f, a),
            }
        }
    }
}

/// The body of a user technique: the variables it reads, then its expression clamped into
/// [0, 1] the way the core clamps it (NaN and −∞ to 0, +∞ to 1).
pub fn user_body(u: &UserRef, p: &Params) -> Body {
    let mut lets = Vec::new();
    user_variables(&mut lets);
    lets.push(("g", lower(&u.technique.program.ast, u, p)));
    let result = select(var("g"), num(0.0), false, min(var("g"), num(1.0)), num(0.0));
    Body::new(lets, result)
}

/// The body of any technique: under a renderer profile ([`Params::renderer`]), a built-in the
/// renderer ships is its code ([`crate::renderer::Renderer::body`]).
pub fn body_of(technique: &TechniqueRef, p: &Params) -> Body {
    match technique {
        TechniqueRef::Builtin(t) => p.renderer.body(*t, p).unwrap_or_else(|| body(*t, p)),
        TechniqueRef::User(u) => user_body(u, p),
    }
}

/// A float literal that reads back to exactly `v`.
fn literal(v: f32, lang: Lang) -> String {
    let mut s = if v == f32::MAX {
        "3.40282347e+38".to_owned()
    } else if v != 0.0 && (v.abs() < 1e-4 || v.abs() >= 1e7) {
        format!("{v:e}")
    } else {
        format!("{v:?}")
    };
    if !s.contains(['.', 'e']) {
        s += ".0";
    }
    match lang {
        Lang::Cpp | Lang::Hlsl => s + "f",
        Lang::Rust => s + "_f32",
        Lang::Glsl | Lang::Osl => s,
    }
}

/// Precedence of an expression's outermost operator: sums, products, then atoms and calls.
fn precedence(e: &Expr, lang: Lang) -> u8 {
    match e {
        Expr::Add(..) | Expr::Sub(..) => 1,
        Expr::Mul(..) | Expr::Div(..) | Expr::Neg(_) => 2,
        // A conditional needs parentheses inside any larger expression.
        Expr::Select { .. } => 0,
        Expr::Num(v) if *v < 0.0 && lang == Lang::Rust => 2,
        _ => 3,
    }
}

/// `e` printed, in parentheses when its precedence is below `min`.
fn operand(e: &Expr, lang: Lang, min: u8) -> String {
    let s = print(e, lang);
    if precedence(e, lang) < min {
        format!("({s})")
    } else {
        s
    }
}

fn print(e: &Expr, lang: Lang) -> String {
    let p = |e: &Expr| print(e, lang);
    let call = |f: &str, args: &[&Expr]| match lang {
        Lang::Rust => {
            let (first, rest) = args.split_first().expect("an argument");
            let rest: Vec<String> = rest.iter().map(|a| p(a)).collect();
            format!("{}.{f}({})", operand(first, lang, 3), rest.join(", "))
        }
        Lang::Cpp => format!(
            "std::{f}({})",
            args.iter().map(|a| p(a)).collect::<Vec<_>>().join(", ")
        ),
        _ => format!(
            "{f}({})",
            args.iter().map(|a| p(a)).collect::<Vec<_>>().join(", ")
        ),
    };
    let binary = |a: &Expr, op: &str, b: &Expr, prec: u8, right_strict: bool| {
        let rhs_min = if right_strict { prec + 1 } else { prec };
        format!(
            "{} {op} {}",
            operand(a, lang, prec),
            operand(b, lang, rhs_min)
        )
    };
    match e {
        Expr::Num(v) => literal(*v, lang),
        Expr::Var(n) => (*n).to_owned(),
        Expr::Dot(a, b) => match lang {
            Lang::Rust => format!("{a}.dot({b})"),
            Lang::Cpp => format!("st_dot({a}, {b})"),
            _ => format!("dot({a}, {b})"),
        },
        Expr::CrossLen(a, b) => match lang {
            Lang::Rust => format!("{a}.cross({b}).length()"),
            Lang::Cpp => format!("st_cross_length({a}, {b})"),
            _ => format!("length(cross({a}, {b}))"),
        },
        // Left to right, as the core evaluates: a + b + c is (a + b) + c.
        Expr::Add(a, b) => binary(a, "+", b, 1, true),
        Expr::Sub(a, b) => binary(a, "-", b, 1, true),
        Expr::Mul(a, b) => binary(a, "*", b, 2, true),
        Expr::Div(a, b) => binary(a, "/", b, 2, true),
        Expr::Min(a, b) => call("min", &[a, b]),
        Expr::Max(a, b) => call("max", &[a, b]),
        Expr::Clamp(v, lo, hi) => call("clamp", &[v, lo, hi]),
        Expr::Sqrt(v) => call("sqrt", &[v]),
        Expr::Cos(v) => call("cos", &[v]),
        Expr::Acos(v) => call("acos", &[v]),
        Expr::Neg(v) => format!("-{}", operand(v, lang, 3)),
        Expr::Atan2(y, x) => match lang {
            Lang::Glsl => format!("atan({}, {})", p(y), p(x)),
            _ => call("atan2", &[y, x]),
        },
        Expr::Call(f, args) => {
            let args: Vec<&Expr> = args.iter().collect();
            match (f, lang) {
                (Func::Smoothstep, Lang::Cpp | Lang::Rust) => format!(
                    "st_smoothstep({})",
                    args.iter().map(|a| p(a)).collect::<Vec<_>>().join(", ")
                ),
                (Func::Ln, Lang::Rust) => call("ln", &args),
                (Func::Ln, _) => call("log", &args),
                (Func::Pow, Lang::Rust) => call("powf", &args),
                (f, _) => call(f.name(), &args),
            }
        }
        Expr::Select {
            lhs,
            rhs,
            or_equal,
            then,
            otherwise,
        } => {
            let op = if *or_equal { ">=" } else { ">" };
            match lang {
                Lang::Rust => format!(
                    "if {} {op} {} {{ {} }} else {{ {} }}",
                    p(lhs),
                    p(rhs),
                    p(then),
                    p(otherwise)
                ),
                _ => format!(
                    "{} {op} {} ? {} : {}",
                    p(lhs),
                    p(rhs),
                    p(then),
                    p(otherwise)
                ),
            }
        }
    }
}

/// What a snippet of `technique` bakes in, in one line for a person: "alpha = 0.05 rad,
/// delta = 0.1 rad (…)", "smoothing on", the renderer's own constants, or `None` where it reads
/// no parameter. The snippet's header says the same.
pub fn baked_in(technique: &TechniqueRef, p: &Params) -> Option<String> {
    let baked = match technique {
        TechniqueRef::Builtin(t) => {
            if !p.renderer.snippet_notes(*t, p).is_empty() {
                return Some(format!(
                    "{}'s own constants, as it ships {}",
                    p.renderer.name(),
                    t.name()
                ));
            }
            t.uses().baked(p)
        }
        TechniqueRef::User(u) => user_baked(u, p),
    };
    (!baked.is_empty()).then(|| baked.join("; "))
}

/// The values a user technique's snippet bakes in: α and δ where it reads them, then its own
/// parameters.
fn user_baked(u: &UserRef, p: &Params) -> Vec<String> {
    let mut baked = Vec::new();
    if u.technique.reads_alpha_delta() {
        baked.push(format!("alpha = {} rad, delta = {} rad", p.alpha, p.delta));
    }
    if !u.technique.params.is_empty() {
        baked.push(u.values_summary());
    }
    baked
}

/// The comment block naming the technique, its source and the baked parameters.
fn header(technique: Technique, p: &Params, comment: &str) -> String {
    let mut h = String::new();
    let mut line = |s: &str| {
        // Writing to a String cannot fail.
        let _ = writeln!(h, "{comment} {s}");
    };
    line(&format!(
        "Shadow terminator fix: {} ({}).",
        technique.name(),
        technique.id()
    ));
    line(&format!("Source: {}.", technique.citation()));
    let shipped = p.renderer.snippet_notes(technique, p);
    if shipped.is_empty() {
        line(&format!("Formula: {}", technique.formula()));
        let baked = technique.uses().baked(p);
        if !baked.is_empty() {
            line(&format!("Parameters baked in: {}.", baked.join("; ")));
        }
    } else {
        line(&format!(
            "As {} ships it, step for step: its constants and guards, not the paper's.",
            p.renderer.name()
        ));
        for note in &shipped {
            line(note);
        }
    }
    line(
        "ng: geometric normal, ns: shading normal, wi: direction toward the light; all unit length.",
    );
    if shipped.is_empty() {
        for note in technique.spec().snippet_notes() {
            line(note);
        }
    }
    line("Multiply the light's contribution by the result (in [0, 1]).");
    line(concat!(
        "Generated by terminator-explorer ",
        env!("CARGO_PKG_VERSION"),
        "."
    ));
    h
}

/// The comment block of a user technique: its name, the expression as written and the values
/// baked in.
fn user_header(u: &UserRef, p: &Params, comment: &str) -> String {
    let mut h = String::new();
    let mut line = |s: &str| {
        // Writing to a String cannot fail.
        let _ = writeln!(h, "{comment} {s}");
    };
    let t = &u.technique;
    // Names, descriptions and expressions come from the user: each goes on one comment line
    // that cannot end the comment (see `text::comment_safe`).
    let safe = crate::text::comment_safe;
    line(&format!(
        "Shadow terminator fix: {} (user-defined).",
        safe(&t.name)
    ));
    if !t.description.is_empty() {
        line(&format!("{}.", safe(t.description.trim_end_matches('.'))));
    }
    line(&format!("Expression: G = {}", safe(&t.expr)));
    let baked = user_baked(u, p);
    if !baked.is_empty() {
        line(&format!("Parameters baked in: {}.", baked.join("; ")));
    }
    line(
        "ng: geometric normal, ns: shading normal, wi: direction toward the light; all unit length.",
    );
    line(
        "x = angle(Ns, Ng); x + y = signed angle(Ng, wi), negative on the far side of Ng from Ns.",
    );
    line("Multiply the light's contribution by the result (clamped to [0, 1], NaN to 0).");
    line(concat!(
        "Generated by terminator-explorer ",
        env!("CARGO_PKG_VERSION"),
        "."
    ));
    h
}

/// The snippet: a self-contained `shadow_terminator(ng, ns, wi)` in `lang`, for a built-in or
/// a user technique (its expression translated function for function; GLSL, HLSL and OSL use
/// their own `smoothstep`, the same formula for e0 < e1).
pub fn snippet(technique: impl Into<TechniqueRef>, p: &Params, lang: Lang) -> String {
    let technique = technique.into();
    let b = body_of(&technique, p);
    let mut out = String::new();
    out += &match &technique {
        TechniqueRef::Builtin(t) => header(*t, p, "//"),
        TechniqueRef::User(u) => user_header(u, p, "//"),
    };
    let smoothstep = b.calls(Func::Smoothstep);
    let stmt = |name: &str, e: &Expr| match lang {
        Lang::Cpp => format!("    const float {name} = {};\n", print(e, lang)),
        Lang::Glsl | Lang::Hlsl | Lang::Osl => format!("    float {name} = {};\n", print(e, lang)),
        Lang::Rust => format!("    let {name}: f32 = {};\n", print(e, lang)),
    };
    let unused = |v: &str| !b.reads(v);
    let mark = |v: &'static str| match lang {
        Lang::Rust if unused(v) => format!("_{v}"),
        _ => v.to_owned(),
    };
    let (ng, ns, wi) = (mark("ng"), mark("ns"), mark("wi"));
    match lang {
        Lang::Cpp => {
            out += "#include <algorithm>\n#include <cmath>\n\n";
            out +=
                "#ifndef SHADOW_TERMINATOR_HAVE_VEC3\nstruct Vec3 { float x, y, z; };\n#endif\n\n";
            out += "inline float st_dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }\n";
            out += "inline float st_cross_length(const Vec3& a, const Vec3& b) {\n";
            out += "    const float x = a.y * b.z - a.z * b.y, y = a.z * b.x - a.x * b.z, z = a.x * b.y - a.y * b.x;\n";
            out += "    return std::sqrt(x * x + y * y + z * z);\n}\n\n";
            if smoothstep {
                out += "inline float st_smoothstep(float e0, float e1, float v) {\n";
                out +=
                    "    const float t = std::min(std::max((v - e0) / (e1 - e0), 0.0f), 1.0f);\n";
                out += "    return t * t * (3.0f - 2.0f * t);\n}\n\n";
            }
            out += "inline float shadow_terminator(const Vec3& ng, const Vec3& ns, const Vec3& wi) {\n";
            if unused("ng") || unused("ns") || unused("wi") {
                out += "    (void)ng; (void)ns; (void)wi;\n";
            }
        }
        Lang::Glsl => out += "float shadow_terminator(vec3 ng, vec3 ns, vec3 wi) {\n",
        Lang::Hlsl => out += "float shadow_terminator(float3 ng, float3 ns, float3 wi) {\n",
        Lang::Osl => out += "float shadow_terminator(vector ng, vector ns, vector wi) {\n",
        Lang::Rust => {
            out += "\nuse glam::Vec3;\n\n";
            if smoothstep {
                out += "fn st_smoothstep(e0: f32, e1: f32, v: f32) -> f32 {\n";
                out += "    let t = ((v - e0) / (e1 - e0)).clamp(0.0, 1.0);\n";
                out += "    t * t * (3.0 - 2.0 * t)\n}\n\n";
            }
            out += "/// The shadow-terminator factor G(ng, ns, wi) in [0, 1].\n";
            out += &format!(
                "pub fn shadow_terminator({ng}: Vec3, {ns}: Vec3, {wi}: Vec3) -> f32 {{\n"
            );
        }
    }
    for (name, e) in &b.lets {
        out += &stmt(name, e);
    }
    out += &match lang {
        Lang::Rust => format!("    {}\n}}\n", print(&b.result, lang)),
        _ => format!("    return {};\n}}\n", print(&b.result, lang)),
    };
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    /// Evaluates a body in f32, in the same order the printed code would.
    fn eval(b: &Body, ng: Vec3, ns: Vec3, wi: Vec3) -> f32 {
        let mut env: Vec<(&str, f32)> = Vec::new();
        fn vec_of(n: &str, ng: Vec3, ns: Vec3, wi: Vec3) -> Vec3 {
            match n {
                "ng" => ng,
                "ns" => ns,
                _ => wi,
            }
        }
        fn go(e: &Expr, env: &[(&str, f32)], v: (Vec3, Vec3, Vec3)) -> f32 {
            let g = |e: &Expr| go(e, env, v);
            match e {
                Expr::Num(x) => *x,
                Expr::Var(n) => env.iter().rev().find(|(k, _)| k == n).expect("bound").1,
                Expr::Dot(a, b) => vec_of(a, v.0, v.1, v.2).dot(vec_of(b, v.0, v.1, v.2)),
                Expr::CrossLen(a, b) => vec_of(a, v.0, v.1, v.2)
                    .cross(vec_of(b, v.0, v.1, v.2))
                    .length(),
                Expr::Add(a, b) => g(a) + g(b),
                Expr::Sub(a, b) => g(a) - g(b),
                Expr::Mul(a, b) => g(a) * g(b),
                Expr::Div(a, b) => g(a) / g(b),
                Expr::Min(a, b) => g(a).min(g(b)),
                Expr::Max(a, b) => g(a).max(g(b)),
                Expr::Clamp(x, lo, hi) => g(x).clamp(g(lo), g(hi)),
                Expr::Sqrt(x) => g(x).sqrt(),
                Expr::Cos(x) => g(x).cos(),
                Expr::Acos(x) => g(x).acos(),
                Expr::Neg(x) => -g(x),
                Expr::Atan2(y, x) => g(y).atan2(g(x)),
                Expr::Call(f, args) => {
                    let vals: Vec<f32> = args.iter().map(g).collect();
                    crate::expr::program::apply(*f, &vals)
                }
                Expr::Select {
                    lhs,
                    rhs,
                    or_equal,
                    then,
                    otherwise,
                } => {
                    let c = if *or_equal {
                        g(lhs) >= g(rhs)
                    } else {
                        g(lhs) > g(rhs)
                    };
                    if c { g(then) } else { g(otherwise) }
                }
            }
        }
        for (name, e) in &b.lets {
            let value = go(e, &env, (ng, ns, wi));
            env.push((name, value));
        }
        go(&b.result, &env, (ng, ns, wi))
    }

    #[test]
    fn bodies_compute_the_core_values() {
        let params = Params::spread();
        let mut rand = crate::test_rng::uniform(12345);
        for _ in 0..3000 {
            let v = |r: &mut dyn FnMut() -> f32| Vec3::new(r(), r(), r()).normalize();
            let (ng, ns, wi) = (v(&mut rand), v(&mut rand), v(&mut rand));
            for p in &params {
                for t in Technique::ALL {
                    let want = t.g_vector(ng, ns, wi, p);
                    let got = eval(&body(t, p), ng, ns, wi);
                    assert!((want - got).abs() < 1e-5, "{t}: core {want}, snippet {got}");
                }
            }
        }
    }

    /// Expressions over every variable and function of the expression language.
    const USER_EXPRESSIONS: [&str; 4] = [
        "smoothstep(0, sin(alpha + delta), ng_wi)",
        "max(ng_wi, 0) ^ k / max(ns_wi, 1e-6)",
        "clamp(0.5 + y - x * 0.3, 0, 1) * step(0, ng_wi) + -abs(sin_x - ng_ns) * 0.1",
        "lerp(1, cos(x + y) / max(ns_wi, 0.001), k / 4) * exp(ln(max(sin_x, 0.5))) + atan(asin(0.5)) * tan(0.1) - min(pi, sqrt(k)) * 0.01",
    ];

    fn user(expr: &str, k: f32) -> UserRef {
        let decl = crate::expr::ParamDecl {
            name: "k".into(),
            min: 0.0,
            max: 4.0,
            default: 1.0,
        };
        let t = crate::expr::UserTechnique::new("mine", expr, vec![decl], "").unwrap();
        UserRef::new(t).with_values(vec![k])
    }

    #[test]
    fn user_bodies_compute_the_core_values() {
        let p = Params::default();
        let mut rand = crate::test_rng::uniform(987);
        for expr in USER_EXPRESSIONS {
            for k in [0.5, 2.5] {
                let t = TechniqueRef::from(user(expr, k));
                let b = body_of(&t, &p);
                for _ in 0..2000 {
                    let v = |r: &mut dyn FnMut() -> f32| Vec3::new(r(), r(), r()).normalize();
                    let (ng, ns, wi) = (v(&mut rand), v(&mut rand), v(&mut rand));
                    let want = t.g_vector(ng, ns, wi, &p);
                    let got = eval(&b, ng, ns, wi);
                    assert!(
                        (want - got).abs() < 1e-5,
                        "{expr}: core {want}, snippet {got}"
                    );
                }
            }
        }
    }

    #[test]
    fn user_snippets_name_the_expression_and_bake_the_values() {
        let p = Params::default();
        let u = user(USER_EXPRESSIONS[1], 2.5);
        for lang in Lang::ALL {
            let s = snippet(u.clone(), &p, lang);
            assert!(
                s.contains(USER_EXPRESSIONS[1]) && s.contains("k=2.5"),
                "{s}"
            );
            assert!(s.contains("2.5"), "{s}");
            assert_eq!(
                s.matches('(').count(),
                s.matches(')').count(),
                "{lang:?}:\n{s}"
            );
        }
        let glsl = snippet(user(USER_EXPRESSIONS[0], 1.0), &p, Lang::Glsl);
        assert!(
            glsl.contains("smoothstep(") && !glsl.contains("st_smoothstep"),
            "{glsl}"
        );
        let cpp = snippet(user(USER_EXPRESSIONS[0], 1.0), &p, Lang::Cpp);
        assert!(cpp.contains("inline float st_smoothstep"), "{cpp}");
        assert!(snippet(user(USER_EXPRESSIONS[3], 1.0), &p, Lang::Rust).contains(".ln()"));
        assert!(snippet(user(USER_EXPRESSIONS[3], 1.0), &p, Lang::Hlsl).contains("log("));
    }

    #[test]
    fn literals_read_back_exactly() {
        for v in [
            0.0f32,
            1.0,
            0.049_979_17,
            1e-9,
            f32::MIN_POSITIVE,
            f32::MAX,
            3.0,
            -1.0,
        ] {
            let s = literal(v, Lang::Glsl);
            assert_eq!(s.parse::<f32>().unwrap(), v, "{s}");
            assert!(s.contains(['.', 'e']), "{s} must read as a float");
            assert!(literal(v, Lang::Cpp).ends_with('f'));
            assert!(literal(v, Lang::Rust).ends_with("_f32"));
        }
    }

    #[test]
    fn every_language_has_the_signature_and_the_citation() {
        let p = Params::default();
        for t in Technique::ALL {
            for lang in Lang::ALL {
                let s = snippet(t, &p, lang);
                assert!(s.contains("shadow_terminator("), "{t} {lang:?}");
                assert!(s.contains(t.citation()), "{t} {lang:?}");
                assert_eq!(
                    s.matches('{').count(),
                    s.matches('}').count(),
                    "{t} {lang:?}:\n{s}"
                );
                assert_eq!(
                    s.matches('(').count(),
                    s.matches(')').count(),
                    "{t} {lang:?}:\n{s}"
                );
            }
        }
        let dw = snippet(Technique::DreamWorks, &p, Lang::Glsl);
        assert!(
            dw.contains("alpha = 0.05 rad") && dw.contains("vec3 ng"),
            "{dw}"
        );
        assert!(snippet(Technique::Chiang, &p, Lang::Hlsl).contains("float3 ns"));
        assert!(snippet(Technique::Chiang, &p, Lang::Osl).contains("vector wi"));
        assert!(snippet(Technique::Chiang, &p, Lang::Rust).contains("use glam::Vec3;"));
        assert!(
            snippet(Technique::Chiang, &p, Lang::Cpp)
                .contains("#ifndef SHADOW_TERMINATOR_HAVE_VEC3")
        );
        assert_eq!("c++".parse::<Lang>().unwrap(), Lang::Cpp);
        assert!(
            "fortran"
                .parse::<Lang>()
                .unwrap_err()
                .to_string()
                .contains("'fortran'")
        );
    }
}
