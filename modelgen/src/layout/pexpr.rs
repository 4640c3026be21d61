//! Parameter expressions: the small arithmetic a layout may write in a vector
//! component or gravity entry, e.g. `-l2`, `l6 + l7`, `0.5*l8`, `(l8 + l9)/2`.
//!
//! Grammar: `expr = term (("+"|"-") term)*`, `term = factor (("*"|"/") factor)*`,
//! `factor = "-" factor | number | name | "(" expr ")"`. Names are parameters.
//!
//! An expression has at most [`MAX_EXPRESSION_OPERATORS`] binary operators and
//! [`MAX_EXPRESSION_NESTING`] levels of parentheses and unary signs, so that
//! parsing, evaluating and lowering it (all recursive) stay shallow whatever
//! the file says.

use super::limits::{MAX_EXPRESSION_NESTING, MAX_EXPRESSION_OPERATORS};

/// A parsed parameter expression; `Param` holds the parameter's index.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamExpr {
    /// A number.
    Number(f64),
    /// Parameter number `i`, in layout order.
    Param(usize),
    /// `-a`.
    Neg(Box<ParamExpr>),
    /// `a + b`.
    Add(Box<ParamExpr>, Box<ParamExpr>),
    /// `a - b`.
    Sub(Box<ParamExpr>, Box<ParamExpr>),
    /// `a * b`.
    Mul(Box<ParamExpr>, Box<ParamExpr>),
    /// `a / b`.
    Div(Box<ParamExpr>, Box<ParamExpr>),
}

impl ParamExpr {
    /// The value with parameter values `params`.
    pub fn eval(&self, params: &[f64]) -> f64 {
        match self {
            ParamExpr::Number(v) => *v,
            ParamExpr::Param(i) => params[*i],
            ParamExpr::Neg(a) => -a.eval(params),
            ParamExpr::Add(a, b) => a.eval(params) + b.eval(params),
            ParamExpr::Sub(a, b) => a.eval(params) - b.eval(params),
            ParamExpr::Mul(a, b) => a.eval(params) * b.eval(params),
            ParamExpr::Div(a, b) => a.eval(params) / b.eval(params),
        }
    }

    /// The expression negated, folding numbers.
    pub fn negated(self) -> ParamExpr {
        match self {
            ParamExpr::Number(v) => ParamExpr::Number(-v),
            ParamExpr::Neg(a) => *a,
            other => ParamExpr::Neg(Box::new(other)),
        }
    }
}

/// Why an expression did not parse.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum ParseProblem {
    /// A name that is not a parameter.
    UnknownName(String),
    /// Anything else, described.
    Syntax(String),
}

struct Parser<'a> {
    chars: Vec<char>,
    at: usize,
    lookup: &'a dyn Fn(&str) -> Option<usize>,
    /// Binary operators read so far.
    operators: usize,
    /// Open parentheses and unary signs around the current factor.
    nesting: usize,
}

/// Parses `text`, resolving names with `lookup`.
pub(crate) fn parse(text: &str, lookup: &dyn Fn(&str) -> Option<usize>) -> Result<ParamExpr, ParseProblem> {
    let mut p = Parser { chars: text.chars().collect(), at: 0, lookup, operators: 0, nesting: 0 };
    let e = p.expr()?;
    p.skip_space();
    if p.at < p.chars.len() {
        return Err(ParseProblem::Syntax(format!("unexpected `{}`", p.chars[p.at..].iter().collect::<String>())));
    }
    Ok(e)
}

impl Parser<'_> {
    fn skip_space(&mut self) {
        while self.chars.get(self.at).is_some_and(|c| c.is_whitespace()) {
            self.at += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_space();
        self.chars.get(self.at).copied()
    }

    fn operator(&mut self) -> Result<(), ParseProblem> {
        self.at += 1;
        self.operators += 1;
        if self.operators > MAX_EXPRESSION_OPERATORS {
            return Err(ParseProblem::Syntax(format!(
                "more than {MAX_EXPRESSION_OPERATORS} operators; split it into parameters"
            )));
        }
        Ok(())
    }

    /// Parses a nested factor (after a sign or an open parenthesis).
    fn nested<T>(&mut self, inner: impl FnOnce(&mut Self) -> Result<T, ParseProblem>) -> Result<T, ParseProblem> {
        self.at += 1;
        self.nesting += 1;
        if self.nesting > MAX_EXPRESSION_NESTING {
            return Err(ParseProblem::Syntax(format!(
                "more than {MAX_EXPRESSION_NESTING} nested parentheses or signs"
            )));
        }
        let out = inner(self);
        self.nesting -= 1;
        out
    }

    fn expr(&mut self) -> Result<ParamExpr, ParseProblem> {
        let mut acc = self.term()?;
        while let Some(op @ ('+' | '-')) = self.peek() {
            self.operator()?;
            let rhs = Box::new(self.term()?);
            acc = if op == '+' { ParamExpr::Add(Box::new(acc), rhs) } else { ParamExpr::Sub(Box::new(acc), rhs) };
        }
        Ok(acc)
    }

    fn term(&mut self) -> Result<ParamExpr, ParseProblem> {
        let mut acc = self.factor()?;
        while let Some(op @ ('*' | '/')) = self.peek() {
            self.operator()?;
            let rhs = Box::new(self.factor()?);
            acc = if op == '*' { ParamExpr::Mul(Box::new(acc), rhs) } else { ParamExpr::Div(Box::new(acc), rhs) };
        }
        Ok(acc)
    }

    fn factor(&mut self) -> Result<ParamExpr, ParseProblem> {
        match self.peek() {
            Some('-') => self.nested(|p| Ok(p.factor()?.negated())),
            Some('+') => self.nested(Self::factor),
            Some('(') => self.nested(|p| {
                let e = p.expr()?;
                if p.peek() != Some(')') {
                    return Err(ParseProblem::Syntax("missing `)`".into()));
                }
                p.at += 1;
                Ok(e)
            }),
            Some(c) if c.is_ascii_digit() || c == '.' => {
                let start = self.at;
                while self.chars.get(self.at).is_some_and(|c| c.is_ascii_alphanumeric() || *c == '.')
                    || (self.at > start
                        && matches!(self.chars.get(self.at), Some('+' | '-'))
                        && matches!(self.chars[self.at - 1], 'e' | 'E'))
                {
                    self.at += 1;
                }
                let s: String = self.chars[start..self.at].iter().collect();
                match s.parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(ParamExpr::Number(v)),
                    _ => Err(ParseProblem::Syntax(format!("`{s}` is not a finite number"))),
                }
            }
            Some(c) if c.is_alphabetic() || c == '_' => {
                let start = self.at;
                while self.chars.get(self.at).is_some_and(|c| c.is_alphanumeric() || *c == '_') {
                    self.at += 1;
                }
                let name: String = self.chars[start..self.at].iter().collect();
                (self.lookup)(&name).map(ParamExpr::Param).ok_or(ParseProblem::UnknownName(name))
            }
            Some(c) => Err(ParseProblem::Syntax(format!("unexpected `{c}`"))),
            None => Err(ParseProblem::Syntax("the expression ends too early".into())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_evaluates() {
        let names = ["l6", "l7", "l8"];
        let lookup = |n: &str| names.iter().position(|&k| k == n);
        let vals = [1.0, 2.0, 4.0];
        for (text, want) in
            [("l6 + l7", 3.0), ("-l8/2", -2.0), ("0.5*(l6+l7)", 1.5), ("2e-1", 0.2), ("l8 - l6 - l7", 1.0)]
        {
            assert_eq!(parse(text, &lookup).unwrap().eval(&vals), want, "{text}");
        }
        assert_eq!(parse("l9", &lookup), Err(ParseProblem::UnknownName("l9".into())));
        assert!(matches!(parse("l6 +", &lookup), Err(ParseProblem::Syntax(_))));
        assert!(matches!(parse("(l6", &lookup), Err(ParseProblem::Syntax(_))));
    }

    #[test]
    fn bounds_operators_and_nesting() {
        let lookup = |n: &str| (n == "l").then_some(0);
        let sum = |n: usize| vec!["l"; n + 1].join("+");
        assert!(parse(&sum(MAX_EXPRESSION_OPERATORS), &lookup).is_ok());
        let too_long = parse(&sum(MAX_EXPRESSION_OPERATORS + 1), &lookup);
        assert!(matches!(&too_long, Err(ParseProblem::Syntax(why)) if why.contains("operators")), "{too_long:?}");
        let nest = |n: usize| format!("{}l{}", "(".repeat(n), ")".repeat(n));
        assert!(parse(&nest(MAX_EXPRESSION_NESTING), &lookup).is_ok());
        assert!(matches!(parse(&nest(100_000), &lookup), Err(ParseProblem::Syntax(why)) if why.contains("nested")));
        assert!(
            matches!(parse(&"-".repeat(100_000), &lookup), Err(ParseProblem::Syntax(why)) if why.contains("nested"))
        );
    }
}
