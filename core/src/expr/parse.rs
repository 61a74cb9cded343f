//! The expression language of user-defined terminators: tokens, a precedence-climbing parser
//! and its errors, which name the position and what was expected.
//!
//! Grammar (GLSL-like): `expr := term (('+' | '-') term)*`, `term := unary (('*' | '/') unary)*`,
//! `unary := '-' unary | power`, `power := atom ('^' unary)?` (right-associative),
//! `atom := number | name | name '(' expr (',' expr)* ')' | '(' expr ')'`.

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

pub use crate::expr_error::ParseError;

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

/// The longest expression accepted, in characters.
pub const MAX_LEN: usize = 16_384;
/// The most nodes (numbers, names, operators, calls) an expression may have.
pub const MAX_NODES: usize = 4_096;
/// The deepest tree accepted: each operator, sign and call adds one level, so a sum of n terms
/// is n − 1 levels deep. Every pass over the tree (folding, compiling, printing snippets,
/// dropping it) recurses at most this deep, so no input can exhaust the stack.
pub const MAX_DEPTH: usize = 256;

/// A parsed subtree and its depth.
type Node = (Ast, usize);

struct Parser {
    toks: Vec<(usize, Tok)>,
    at: usize,
    /// How many parentheses, call arguments and exponents enclose the current position: the
    /// parser's own recursion.
    nesting: usize,
    /// Nodes built so far.
    nodes: usize,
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

    /// Builds a node `depth` levels deep, refusing one that makes the tree too deep or too big.
    fn node(&mut self, ast: Ast, depth: usize, pos: usize) -> Result<Node, ParseError> {
        self.nodes += 1;
        if self.nodes > MAX_NODES {
            return Err(ParseError {
                pos,
                message: format!(
                    "the expression has more than {MAX_NODES} numbers, names and operators"
                ),
            });
        }
        if depth > MAX_DEPTH {
            return Err(ParseError {
                pos,
                message: format!(
                    "the expression is more than {MAX_DEPTH} operations deep (each operator, sign and call counts; a sum of n terms is n − 1 deep)"
                ),
            });
        }
        Ok((ast, depth))
    }

    /// Runs `inner` one level of parentheses, call arguments or exponents further in.
    fn nested(
        &mut self,
        inner: impl FnOnce(&mut Self) -> Result<Node, ParseError>,
    ) -> Result<Node, ParseError> {
        self.nesting += 1;
        if self.nesting > MAX_DEPTH {
            return Err(ParseError {
                pos: self.pos(),
                message: format!(
                    "parentheses, calls and powers nest more than {MAX_DEPTH} levels deep"
                ),
            });
        }
        let out = inner(self);
        self.nesting -= 1;
        out
    }

    /// A binary node over two subtrees.
    fn binary(&mut self, op: BinOp, lhs: Node, rhs: Node, pos: usize) -> Result<Node, ParseError> {
        let depth = 1 + lhs.1.max(rhs.1);
        self.node(Ast::Bin(op, lhs.0.into(), rhs.0.into()), depth, pos)
    }

    fn expr(&mut self) -> Result<Node, ParseError> {
        let mut lhs = self.term()?;
        while let Tok::Op(c @ ('+' | '-')) = *self.peek() {
            let pos = self.pos();
            self.next();
            let rhs = self.term()?;
            let op = if c == '+' { BinOp::Add } else { BinOp::Sub };
            lhs = self.binary(op, lhs, rhs, pos)?;
        }
        Ok(lhs)
    }

    fn term(&mut self) -> Result<Node, ParseError> {
        let mut lhs = self.unary()?;
        while let Tok::Op(c @ ('*' | '/')) = *self.peek() {
            let pos = self.pos();
            self.next();
            let rhs = self.unary()?;
            let op = if c == '*' { BinOp::Mul } else { BinOp::Div };
            lhs = self.binary(op, lhs, rhs, pos)?;
        }
        Ok(lhs)
    }

    /// Signs are read in a loop, not by recursion, so a run of them cannot exhaust the stack.
    fn unary(&mut self) -> Result<Node, ParseError> {
        let mut signs = Vec::new();
        while *self.peek() == Tok::Op('-') {
            signs.push(self.pos());
            self.next();
        }
        let mut node = self.power()?;
        for pos in signs.into_iter().rev() {
            let depth = node.1 + 1;
            node = self.node(Ast::Neg(node.0.into()), depth, pos)?;
        }
        Ok(node)
    }

    fn power(&mut self) -> Result<Node, ParseError> {
        let base = self.atom()?;
        if *self.peek() == Tok::Op('^') {
            let pos = self.pos();
            self.next();
            let exp = self.nested(Self::unary)?;
            return self.binary(BinOp::Pow, base, exp, pos);
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Node, ParseError> {
        let pos = self.pos();
        match self.peek().clone() {
            Tok::Num(v) => {
                self.next();
                self.node(Ast::Num(v), 0, pos)
            }
            Tok::Op('(') => {
                self.next();
                let e = self.nested(Self::expr)?;
                if *self.peek() != Tok::Op(')') {
                    return self.err("')'");
                }
                self.next();
                Ok(e)
            }
            Tok::Name(name) => {
                self.next();
                if *self.peek() != Tok::Op('(') {
                    return self.node(Ast::Var(name), 0, pos);
                }
                self.call(&name, pos)
            }
            _ => self.err("a number, a name or '('"),
        }
    }

    /// A call of the function `name`, whose '(' is next.
    fn call(&mut self, name: &str, start: usize) -> Result<Node, ParseError> {
        let Some(f) = Func::by_name(name) else {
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
        let mut args = vec![self.nested(Self::expr)?];
        while *self.peek() == Tok::Op(',') {
            self.next();
            args.push(self.nested(Self::expr)?);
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
        let depth = 1 + args.iter().map(|a| a.1).max().unwrap_or(0);
        let args = args.into_iter().map(|a| a.0).collect();
        self.node(Ast::Call(f, args), depth, start)
    }
}

/// Parses an expression of at most [`MAX_LEN`] characters, [`MAX_NODES`] nodes and
/// [`MAX_DEPTH`] levels.
pub fn parse(src: &str) -> Result<Ast, ParseError> {
    let len = src.chars().count();
    if len > MAX_LEN {
        return Err(ParseError {
            pos: 0,
            message: format!(
                "the expression is {len} characters long: at most {MAX_LEN} are allowed"
            ),
        });
    }
    let mut p = Parser {
        toks: lex(src)?,
        at: 0,
        nesting: 0,
        nodes: 0,
    };
    let (e, _) = p.expr()?;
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
        assert!(
            parse(&deep)
                .unwrap_err()
                .message
                .contains("nest more than 256")
        );
        assert!(parse(&"-".repeat(10_000)).is_err());
    }

    #[test]
    fn size_and_depth_are_bounded_whatever_the_shape() {
        // A flat sum is as deep as it is long once parsed: refused past the depth limit, at the
        // operator that crossed it, never by exhausting the stack.
        let sum = |n: usize| vec!["x"; n].join("+");
        assert!(parse(&sum(MAX_DEPTH + 1)).is_ok());
        let e = parse(&sum(MAX_DEPTH + 2)).unwrap_err();
        assert!(e.message.contains("more than 256 operations deep"), "{e}");
        assert_eq!(e.pos, 2 * (MAX_DEPTH + 1) - 1, "{e}");
        for src in [
            sum(30_000),
            "-".repeat(20_000) + "x",
            "x^".repeat(8_000) + "x",
        ] {
            assert!(parse(&src).is_err(), "{}", &src[..20]);
        }
        let long = parse(&sum(MAX_LEN)).unwrap_err();
        assert!(long.message.contains("at most 16384"), "{long}");
        // 32 nested calls are 32 levels, not "deeper than 64".
        let calls = "sin(".repeat(32) + "x" + &")".repeat(32);
        assert!(parse(&calls).is_ok());
        let calls = "sin(".repeat(300) + "x" + &")".repeat(300);
        assert!(parse(&calls).unwrap_err().message.contains("256"));
        // Many shallow terms hit the node limit.
        // Many shallow terms (20 groups of 128, 146 deep) hit the node limit.
        let group = format!("({})", sum(128));
        let wide = vec![group.as_str(); 20].join("+");
        assert!(wide.len() < MAX_LEN);
        let e = parse(&wide).unwrap_err();
        assert!(e.message.contains("more than 4096"), "{e}");
    }
}
