//! The expression language of user-defined terminators: tokens, a precedence-climbing parser
//! and its errors, which name the position and what was expected.
//!
//! Grammar (GLSL-like): `expr := term (('+' | '-') term)*`, `term := unary (('*' | '/') unary)*`,
//! `unary := '-' unary | power`, `power := atom ('^' unary)?` (right-associative),
//! `atom := number | name | name '(' expr (',' expr)* ')' | '(' expr ')'`.

use std::fmt;

/// A parsed expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Ast {
    /// A number literal.
    Num(f32),
    /// A variable or parameter.
    Var(String),
    /// −a.
    Neg(Box<Ast>),
    /// a op b.
    Bin(BinOp, Box<Ast>, Box<Ast>),
    /// A function call.
    Call(Func, Vec<Ast>),
}

/// A binary operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// +
    Add,
    /// −
    Sub,
    /// ×
    Mul,
    /// ÷
    Div,
    /// ^ (power)
    Pow,
}

/// The functions, with GLSL's argument orders.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    /// sin(v)
    Sin,
    /// cos(v)
    Cos,
    /// tan(v)
    Tan,
    /// asin(v)
    Asin,
    /// acos(v)
    Acos,
    /// atan(v)
    Atan,
    /// sqrt(v)
    Sqrt,
    /// exp(v)
    Exp,
    /// ln(v)
    Ln,
    /// abs(v)
    Abs,
    /// min(a, b)
    Min,
    /// max(a, b)
    Max,
    /// pow(a, b)
    Pow,
    /// step(edge, v) = v < edge ? 0 : 1
    Step,
    /// clamp(v, lo, hi)
    Clamp,
    /// lerp(a, b, t) = a + (b − a) t, GLSL's mix
    Lerp,
    /// smoothstep(e0, e1, v)
    Smoothstep,
}

impl Func {
    /// Every function and its name.
    pub const ALL: [(Func, &'static str); 17] = [
        (Func::Sin, "sin"),
        (Func::Cos, "cos"),
        (Func::Tan, "tan"),
        (Func::Asin, "asin"),
        (Func::Acos, "acos"),
        (Func::Atan, "atan"),
        (Func::Sqrt, "sqrt"),
        (Func::Exp, "exp"),
        (Func::Ln, "ln"),
        (Func::Abs, "abs"),
        (Func::Min, "min"),
        (Func::Max, "max"),
        (Func::Pow, "pow"),
        (Func::Step, "step"),
        (Func::Clamp, "clamp"),
        (Func::Lerp, "lerp"),
        (Func::Smoothstep, "smoothstep"),
    ];

    /// The function of a name.
    pub fn by_name(name: &str) -> Option<Func> {
        Func::ALL.iter().find(|(_, n)| *n == name).map(|(f, _)| *f)
    }

    /// Its name.
    pub fn name(self) -> &'static str {
        Func::ALL
            .iter()
            .find(|(f, _)| *f == self)
            .map(|(_, n)| *n)
            .expect("listed")
    }

    /// How many arguments it takes.
    pub fn arity(self) -> usize {
        match self {
            Func::Min | Func::Max | Func::Pow | Func::Step => 2,
            Func::Clamp | Func::Lerp | Func::Smoothstep => 3,
            _ => 1,
        }
    }
}

/// A parse error: where (0-based character index) and what was expected.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    /// The character index of the problem.
    pub pos: usize,
    /// What went wrong and what was expected.
    pub message: String,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "at column {}: {}", self.pos + 1, self.message)
    }
}

impl std::error::Error for ParseError {}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(f32),
    Name(String),
    Op(char),
    End,
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Num(v) => format!("the number {v}"),
        Tok::Name(n) => format!("'{n}'"),
        Tok::Op(c) => format!("'{c}'"),
        Tok::End => "the end of the expression".to_owned(),
    }
}

fn lex(src: &str) -> Result<Vec<(usize, Tok)>, ParseError> {
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit()
            || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
                i += 1;
            }
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    i = j;
                    while i < chars.len() && chars[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            let text: String = chars[start..i].iter().collect();
            let v = text.parse::<f32>().map_err(|_| ParseError {
                pos: start,
                message: format!("'{text}' is not a number"),
            })?;
            out.push((start, Tok::Num(v)));
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push((start, Tok::Name(chars[start..i].iter().collect())));
        } else if "+-*/^(),".contains(c) {
            out.push((i, Tok::Op(c)));
            i += 1;
        } else {
            return Err(ParseError {
                pos: i,
                message: format!(
                    "unexpected '{c}': expected a number, a name, an operator (+ - * / ^) or a parenthesis"
                ),
            });
        }
    }
    out.push((chars.len(), Tok::End));
    Ok(out)
}

/// The deepest nesting accepted, so that no input can exhaust the stack.
pub const MAX_DEPTH: usize = 64;

struct Parser {
    toks: Vec<(usize, Tok)>,
    at: usize,
    depth: usize,
}

impl Parser {
    fn peek(&self) -> &Tok {
        &self.toks[self.at].1
    }

    fn pos(&self) -> usize {
        self.toks[self.at].0
    }

    fn next(&mut self) -> Tok {
        let t = self.toks[self.at].1.clone();
        if self.at + 1 < self.toks.len() {
            self.at += 1;
        }
        t
    }

    fn err<T>(&self, expected: &str) -> Result<T, ParseError> {
        Err(ParseError {
            pos: self.pos(),
            message: format!("expected {expected}, found {}", describe(self.peek())),
        })
    }

    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(ParseError {
                pos: self.pos(),
                message: format!("the expression nests deeper than {MAX_DEPTH} levels"),
            });
        }
        Ok(())
    }

    fn expr(&mut self) -> Result<Ast, ParseError> {
        self.enter()?;
        let mut lhs = self.term()?;
        while let Tok::Op(c @ ('+' | '-')) = *self.peek() {
            self.next();
            let rhs = self.term()?;
            let op = if c == '+' { BinOp::Add } else { BinOp::Sub };
            lhs = Ast::Bin(op, lhs.into(), rhs.into());
        }
        self.depth -= 1;
        Ok(lhs)
    }

    fn term(&mut self) -> Result<Ast, ParseError> {
        let mut lhs = self.unary()?;
        while let Tok::Op(c @ ('*' | '/')) = *self.peek() {
            self.next();
            let rhs = self.unary()?;
            let op = if c == '*' { BinOp::Mul } else { BinOp::Div };
            lhs = Ast::Bin(op, lhs.into(), rhs.into());
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> Result<Ast, ParseError> {
        self.enter()?;
        let out = if *self.peek() == Tok::Op('-') {
            self.next();
            Ast::Neg(self.unary()?.into())
        } else {
            self.power()?
        };
        self.depth -= 1;
        Ok(out)
    }

    fn power(&mut self) -> Result<Ast, ParseError> {
        let base = self.atom()?;
        if *self.peek() == Tok::Op('^') {
            self.next();
            let exp = self.unary()?;
            return Ok(Ast::Bin(BinOp::Pow, base.into(), exp.into()));
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Ast, ParseError> {
        match self.peek().clone() {
            Tok::Num(v) => {
                self.next();
                Ok(Ast::Num(v))
            }
            Tok::Op('(') => {
                self.next();
                let e = self.expr()?;
                if *self.peek() != Tok::Op(')') {
                    return self.err("')'");
                }
                self.next();
                Ok(e)
            }
            Tok::Name(name) => {
                let start = self.pos();
                self.next();
                if *self.peek() != Tok::Op('(') {
                    return Ok(Ast::Var(name));
                }
                let Some(f) = Func::by_name(&name) else {
                    let names: Vec<&str> = Func::ALL.iter().map(|(_, n)| *n).collect();
                    return Err(ParseError {
                        pos: start,
                        message: format!(
                            "unknown function '{name}': expected one of {}",
                            names.join(", ")
                        ),
                    });
                };
                self.next();
                let mut args = vec![self.expr()?];
                while *self.peek() == Tok::Op(',') {
                    self.next();
                    args.push(self.expr()?);
                }
                if *self.peek() != Tok::Op(')') {
                    return self.err("',' or ')'");
                }
                self.next();
                if args.len() != f.arity() {
                    return Err(ParseError {
                        pos: start,
                        message: format!(
                            "{}() takes {} argument(s), got {}",
                            f.name(),
                            f.arity(),
                            args.len()
                        ),
                    });
                }
                Ok(Ast::Call(f, args))
            }
            _ => self.err("a number, a name or '('"),
        }
    }
}

/// Parses an expression.
pub fn parse(src: &str) -> Result<Ast, ParseError> {
    let mut p = Parser {
        toks: lex(src)?,
        at: 0,
        depth: 0,
    };
    let e = p.expr()?;
    if *p.peek() != Tok::End {
        return p.err("an operator or the end of the expression");
    }
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn precedence_and_associativity() {
        let e = parse("1 + 2 * 3 ^ 2 ^ 0.5 - -x").unwrap();
        let Ast::Bin(BinOp::Sub, lhs, rhs) = e else {
            panic!("{e:?}")
        };
        assert_eq!(*rhs, Ast::Neg(Ast::Var("x".into()).into()));
        let Ast::Bin(BinOp::Add, _, mul) = *lhs else {
            panic!()
        };
        let Ast::Bin(BinOp::Mul, _, pow) = *mul else {
            panic!()
        };
        // 3 ^ (2 ^ 0.5)
        let Ast::Bin(BinOp::Pow, _, inner) = *pow else {
            panic!()
        };
        assert!(matches!(*inner, Ast::Bin(BinOp::Pow, ..)));
        assert_eq!(parse("1.5e-3").unwrap(), Ast::Num(1.5e-3));
        assert_eq!(parse(".5").unwrap(), Ast::Num(0.5));
    }

    #[test]
    fn errors_name_the_position_and_what_was_expected() {
        let cases = [
            ("1 +", 3, "expected a number, a name or '('"),
            ("clamp(x, 0)", 0, "clamp() takes 3 argument(s), got 2"),
            ("foo(x)", 0, "unknown function 'foo'"),
            ("(x", 2, "expected ')'"),
            ("x y", 2, "expected an operator or the end"),
            ("x $ 2", 2, "unexpected '$'"),
            ("max(1 2)", 6, "expected ',' or ')'"),
        ];
        for (src, pos, msg) in cases {
            let e = parse(src).unwrap_err();
            assert_eq!(e.pos, pos, "{src}: {e}");
            assert!(e.message.contains(msg), "{src}: {e}");
        }
        let deep = "(".repeat(500) + "x" + &")".repeat(500);
        assert!(parse(&deep).unwrap_err().message.contains("nests deeper"));
        assert!(parse(&"-".repeat(10_000)).is_err());
    }
}
