//! Expressions compiled to a small stack program, evaluated either for one point or for a whole
//! grid row at once: each instruction then runs over a slice of the row, so the per-instruction
//! cost is paid once per row, not once per cell, and the loops vectorise.

use super::parse::{Ast, BinOp, Func, ParseError, parse};
use std::f32::consts::PI;

/// The built-in variables, in slot order.
pub const VARIABLES: [(&str, &str); 8] = [
    ("x", "∠(Ns, Ng), radians"),
    ("y", "signed ∠(Ns, ωi), radians, negative toward Ng"),
    ("ng_wi", "Ng·ωi = cos(x + y)"),
    ("ns_wi", "Ns·ωi = cos y"),
    ("ng_ns", "Ng·Ns = cos x"),
    ("sin_x", "|Ng × Ns| = sin x"),
    ("alpha", "α, radians"),
    ("delta", "δ, radians"),
];

/// Slots of the built-in variables.
pub mod slot {
    /// x
    pub const X: usize = 0;
    /// y
    pub const Y: usize = 1;
    /// Ng·ωi
    pub const NG_WI: usize = 2;
    /// Ns·ωi
    pub const NS_WI: usize = 3;
    /// Ng·Ns
    pub const NG_NS: usize = 4;
    /// sin x
    pub const SIN_X: usize = 5;
    /// α
    pub const ALPHA: usize = 6;
    /// δ
    pub const DELTA: usize = 7;
    /// The first declared parameter.
    pub const FIRST_PARAM: usize = 8;
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Op {
    Const(f32),
    Var(usize),
    Neg,
    Bin(BinOp),
    Call(Func),
}

/// A compiled expression.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    ops: Vec<Op>,
    depth: usize,
    /// The parameter names, slot order from [`slot::FIRST_PARAM`].
    pub params: Vec<String>,
    /// Which slots the program reads.
    pub reads: Vec<usize>,
    /// The expression tree after constant folding (what the snippet generator prints).
    pub ast: Ast,
}

fn apply1(f: Func, a: f32) -> f32 {
    match f {
        Func::Sin => a.sin(),
        Func::Cos => a.cos(),
        Func::Tan => a.tan(),
        Func::Asin => a.asin(),
        Func::Acos => a.acos(),
        Func::Atan => a.atan(),
        Func::Sqrt => a.sqrt(),
        Func::Exp => a.exp(),
        Func::Ln => a.ln(),
        Func::Abs => a.abs(),
        _ => unreachable!("not unary"),
    }
}

fn apply2(f: Func, a: f32, b: f32) -> f32 {
    match f {
        Func::Min => a.min(b),
        Func::Max => a.max(b),
        Func::Pow => a.powf(b),
        Func::Step => {
            if b < a {
                0.0
            } else {
                1.0
            }
        }
        _ => unreachable!("not binary"),
    }
}

fn apply3(f: Func, a: f32, b: f32, c: f32) -> f32 {
    match f {
        // max then min rather than f32::clamp, which panics when lo > hi.
        Func::Clamp => a.max(b).min(c),
        Func::Lerp => a + (b - a) * c,
        Func::Smoothstep => {
            let t = ((c - a) / (b - a)).clamp(0.0, 1.0);
            t * t * (3.0 - 2.0 * t)
        }
        _ => unreachable!("not ternary"),
    }
}

/// A function applied to its arguments, as the evaluator does it (GLSL's argument orders).
///
/// # Panics
/// If `args` does not hold exactly the function's arity.
pub fn apply(f: Func, args: &[f32]) -> f32 {
    match *args {
        [a] => apply1(f, a),
        [a, b] => apply2(f, a, b),
        [a, b, c] => apply3(f, a, b, c),
        _ => panic!("{} takes {} arguments", f.name(), f.arity()),
    }
}

fn binary(op: BinOp, a: f32, b: f32) -> f32 {
    match op {
        BinOp::Add => a + b,
        BinOp::Sub => a - b,
        BinOp::Mul => a * b,
        BinOp::Div => a / b,
        BinOp::Pow => a.powf(b),
    }
}

impl Program {
    /// Parses and compiles `src` with the declared parameter names. Unknown names are errors
    /// naming the position and the names allowed.
    pub fn compile(src: &str, params: &[String]) -> Result<Program, ParseError> {
        let ast = fold(parse(src)?);
        let mut prog = Program {
            ops: Vec::new(),
            depth: 0,
            params: params.to_vec(),
            reads: Vec::new(),
            ast: Ast::Num(0.0),
        };
        let mut depth = 0usize;
        prog.emit(&ast, src, &mut depth)?;
        prog.ast = ast;
        prog.reads.sort_unstable();
        prog.reads.dedup();
        Ok(prog)
    }

    fn slot_of(&self, name: &str) -> Option<usize> {
        VARIABLES.iter().position(|(n, _)| *n == name).or_else(|| {
            self.params
                .iter()
                .position(|p| p == name)
                .map(|k| slot::FIRST_PARAM + k)
        })
    }

    fn push(&mut self, op: Op, depth: &mut usize, delta: isize) {
        self.ops.push(op);
        *depth = (*depth as isize + delta) as usize;
        self.depth = self.depth.max(*depth);
    }

    fn emit(&mut self, e: &Ast, src: &str, depth: &mut usize) -> Result<(), ParseError> {
        match e {
            Ast::Num(v) => self.push(Op::Const(*v), depth, 1),
            Ast::Var(name) if name == "pi" => self.push(Op::Const(PI), depth, 1),
            Ast::Var(name) => {
                let Some(s) = self.slot_of(name) else {
                    let mut names: Vec<&str> = VARIABLES.iter().map(|(n, _)| *n).collect();
                    names.extend(self.params.iter().map(String::as_str));
                    names.push("pi");
                    return Err(ParseError {
                        pos: find_name(src, name),
                        message: format!(
                            "unknown name '{name}': expected one of {}",
                            names.join(", ")
                        ),
                    });
                };
                self.reads.push(s);
                self.push(Op::Var(s), depth, 1);
            }
            Ast::Neg(a) => {
                self.emit(a, src, depth)?;
                self.push(Op::Neg, depth, 0);
            }
            Ast::Bin(op, a, b) => {
                self.emit(a, src, depth)?;
                self.emit(b, src, depth)?;
                self.push(Op::Bin(*op), depth, -1);
            }
            Ast::Call(f, args) => {
                for a in args {
                    self.emit(a, src, depth)?;
                }
                self.push(Op::Call(*f), depth, 1 - args.len() as isize);
            }
        }
        Ok(())
    }

    /// Evaluates at one point; `vars` holds every slot (built-ins then parameters).
    pub fn eval(&self, vars: &[f32]) -> f32 {
        let mut stack: Vec<f32> = Vec::with_capacity(self.depth);
        for op in &self.ops {
            match *op {
                Op::Const(v) => stack.push(v),
                Op::Var(s) => stack.push(vars.get(s).copied().unwrap_or(0.0)),
                Op::Neg => {
                    let a = stack.pop().expect("compiled");
                    stack.push(-a);
                }
                Op::Bin(b) => {
                    let (rhs, lhs) = (
                        stack.pop().expect("compiled"),
                        stack.pop().expect("compiled"),
                    );
                    stack.push(binary(b, lhs, rhs));
                }
                Op::Call(f) => {
                    let v = match f.arity() {
                        1 => {
                            let a = stack.pop().expect("compiled");
                            apply1(f, a)
                        }
                        2 => {
                            let (b, a) = (
                                stack.pop().expect("compiled"),
                                stack.pop().expect("compiled"),
                            );
                            apply2(f, a, b)
                        }
                        _ => {
                            let c = stack.pop().expect("compiled");
                            let b = stack.pop().expect("compiled");
                            let a = stack.pop().expect("compiled");
                            apply3(f, a, b, c)
                        }
                    };
                    stack.push(v);
                }
            }
        }
        stack.pop().unwrap_or(0.0)
    }

    /// Evaluates over a row of cells. `source(slot, out)` fills a buffer with a variable's
    /// values along the row; `scratch` holds the stack between calls.
    pub fn eval_row(
        &self,
        out: &mut [f32],
        scratch: &mut Vec<Vec<f32>>,
        mut source: impl FnMut(usize, &mut [f32]),
    ) {
        let n = out.len();
        if scratch.len() < self.depth.max(1) {
            scratch.resize_with(self.depth.max(1), Vec::new);
        }
        for buf in scratch.iter_mut() {
            buf.resize(n, 0.0);
        }
        let mut top = 0usize;
        for op in &self.ops {
            match *op {
                Op::Const(v) => {
                    scratch[top].fill(v);
                    top += 1;
                }
                Op::Var(s) => {
                    source(s, &mut scratch[top]);
                    top += 1;
                }
                Op::Neg => scratch[top - 1].iter_mut().for_each(|v| *v = -*v),
                Op::Bin(b) => {
                    let (lo, hi) = scratch.split_at_mut(top - 1);
                    let (lhs, rhs) = (&mut lo[top - 2], &hi[0]);
                    match b {
                        BinOp::Add => lhs.iter_mut().zip(rhs).for_each(|(a, b)| *a += b),
                        BinOp::Sub => lhs.iter_mut().zip(rhs).for_each(|(a, b)| *a -= b),
                        BinOp::Mul => lhs.iter_mut().zip(rhs).for_each(|(a, b)| *a *= b),
                        BinOp::Div => lhs.iter_mut().zip(rhs).for_each(|(a, b)| *a /= b),
                        BinOp::Pow => lhs.iter_mut().zip(rhs).for_each(|(a, b)| *a = a.powf(*b)),
                    }
                    top -= 1;
                }
                Op::Call(f) => match f.arity() {
                    1 => scratch[top - 1].iter_mut().for_each(|v| *v = apply1(f, *v)),
                    2 => {
                        let (lo, hi) = scratch.split_at_mut(top - 1);
                        let (a, b) = (&mut lo[top - 2], &hi[0]);
                        a.iter_mut()
                            .zip(b)
                            .for_each(|(a, b)| *a = apply2(f, *a, *b));
                        top -= 1;
                    }
                    _ => {
                        let (lo, hi) = scratch.split_at_mut(top - 2);
                        let (a, rest) = (&mut lo[top - 3], hi);
                        let (b, c) = (&rest[0], &rest[1]);
                        for ((a, b), c) in a.iter_mut().zip(b).zip(c) {
                            *a = apply3(f, *a, *b, *c);
                        }
                        top -= 2;
                    }
                },
            }
        }
        out.copy_from_slice(&scratch[0][..n]);
    }
}

/// Where a name first stands in the source, for error positions.
fn find_name(src: &str, name: &str) -> usize {
    let chars: Vec<char> = src.chars().collect();
    let target: Vec<char> = name.chars().collect();
    (0..chars.len())
        .find(|&i| {
            chars[i..].starts_with(&target)
                && (i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_'))
                && chars
                    .get(i + target.len())
                    .is_none_or(|c| !(c.is_alphanumeric() || *c == '_'))
        })
        .unwrap_or(0)
}

/// Folds constant sub-expressions.
fn fold(e: Ast) -> Ast {
    let num = |e: &Ast| if let Ast::Num(v) = e { Some(*v) } else { None };
    match e {
        Ast::Neg(a) => {
            let a = fold(*a);
            match num(&a) {
                Some(v) => Ast::Num(-v),
                None => Ast::Neg(a.into()),
            }
        }
        Ast::Bin(op, a, b) => {
            let (a, b) = (fold(*a), fold(*b));
            match (num(&a), num(&b)) {
                (Some(x), Some(y)) => Ast::Num(binary(op, x, y)),
                _ => Ast::Bin(op, a.into(), b.into()),
            }
        }
        Ast::Call(f, args) => {
            let args: Vec<Ast> = args.into_iter().map(fold).collect();
            let vals: Option<Vec<f32>> = args.iter().map(num).collect();
            match vals.as_deref() {
                Some([a]) => Ast::Num(apply1(f, *a)),
                Some([a, b]) => Ast::Num(apply2(f, *a, *b)),
                Some([a, b, c]) => Ast::Num(apply3(f, *a, *b, *c)),
                _ => Ast::Call(f, args),
            }
        }
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(src: &str, vars: &[f32]) -> f32 {
        Program::compile(src, &["k".to_owned()]).unwrap().eval(vars)
    }

    #[test]
    fn evaluates_with_glsl_argument_orders() {
        let v = [0.5, 0.25, 0.3, 0.9, 0.8, 0.6, 0.05, 0.1, 2.0];
        assert_eq!(eval("x + y * 2", &v), 1.0);
        assert_eq!(eval("clamp(ng_wi, 0, 0.2)", &v), 0.2);
        assert_eq!(eval("step(0.5, ns_wi)", &v), 1.0);
        assert_eq!(eval("step(0.95, ns_wi)", &v), 0.0);
        assert!((eval("lerp(0, 10, 0.25)", &v) - 2.5).abs() < 1e-6);
        // smoothstep(0, 0.6, 0.3) = 0.5.
        assert!((eval("smoothstep(0, 0.6, ng_wi)", &v) - 0.5).abs() < 1e-6);
        assert_eq!(eval("k ^ 3", &v), 8.0);
        assert!((eval("cos(pi)", &v) + 1.0).abs() < 1e-6);
        assert_eq!(eval("-x", &v), -0.5);
    }

    #[test]
    fn unknown_names_are_errors_with_positions() {
        let e = Program::compile("ng_wi * kk", &["k".to_owned()]).unwrap_err();
        assert_eq!(e.pos, 8);
        assert!(
            e.message.contains("'kk'") && e.message.contains("ns_wi") && e.message.contains('k')
        );
    }

    #[test]
    fn row_evaluation_equals_point_evaluation() {
        let p = Program::compile(
            "smoothstep(0, sin(alpha + delta * (1 - ng_ns)), ng_wi) * max(ns_wi, k) / (1 + x^2)",
            &["k".to_owned()],
        )
        .unwrap();
        let n = 37;
        let xs: Vec<f32> = (0..n).map(|i| i as f32 / n as f32 * 1.5).collect();
        let mut out = vec![0.0; n];
        let mut scratch = Vec::new();
        let y = 0.4f32;
        let consts = [0.05f32, 0.1, 0.7];
        p.eval_row(&mut out, &mut scratch, |s, buf| match s {
            slot::X => buf.copy_from_slice(&xs),
            slot::Y => buf.fill(y),
            slot::NG_WI => buf
                .iter_mut()
                .zip(&xs)
                .for_each(|(b, x)| *b = (x + y).cos()),
            slot::NS_WI => buf.fill(y.cos()),
            slot::NG_NS => buf.iter_mut().zip(&xs).for_each(|(b, x)| *b = x.cos()),
            slot::SIN_X => buf.iter_mut().zip(&xs).for_each(|(b, x)| *b = x.sin()),
            s => buf.fill(consts[s - slot::ALPHA]),
        });
        for (i, &x) in xs.iter().enumerate() {
            let vars = [
                x,
                y,
                (x + y).cos(),
                y.cos(),
                x.cos(),
                x.sin(),
                0.05,
                0.1,
                0.7,
            ];
            assert!((out[i] - p.eval(&vars)).abs() < 1e-6);
        }
    }

    #[test]
    fn constants_fold() {
        let p = Program::compile("2 * 3 + sin(0)", &[]).unwrap();
        assert_eq!(p.ops, vec![Op::Const(6.0)]);
    }
}
