//! Reads the s-expression form back (see `text.rs`), for one-line unit tests.
//!
//! `(+ a b c)` and `(* a b c)` take any number of operands, `(- a)` negates,
//! `(- a b)` subtracts. Everything is built through the smart constructors, so
//! a parsed expression is canonical.

use super::{ExprId, Pool, Var};

impl Pool {
    /// Parses an s-expression; the error names what was unexpected.
    pub fn parse(&mut self, text: &str) -> Result<ExprId, String> {
        let tokens: Vec<String> =
            text.replace('(', " ( ").replace(')', " ) ").split_whitespace().map(str::to_string).collect();
        let mut at = 0;
        let id = self.parse_at(&tokens, &mut at)?;
        if at != tokens.len() {
            return Err(format!("unexpected `{}` after the expression", tokens[at]));
        }
        Ok(id)
    }

    fn parse_at(&mut self, tokens: &[String], at: &mut usize) -> Result<ExprId, String> {
        let token = tokens.get(*at).ok_or("unexpected end of input")?.clone();
        *at += 1;
        if token != "(" {
            return self.parse_atom(&token);
        }
        let head = tokens.get(*at).ok_or("missing operator after `(`")?.clone();
        *at += 1;
        let mut args = Vec::new();
        while tokens.get(*at).map(String::as_str) != Some(")") {
            if *at >= tokens.len() {
                return Err("missing `)`".into());
            }
            args.push(self.parse_at(tokens, at)?);
        }
        *at += 1;
        let coordinate = |pool: &Pool, a: &[ExprId]| match a {
            [x] => match pool.node(*x) {
                super::Node::Var(Var::Q(i)) => Ok(i),
                _ => Err(format!("`{head}` takes a coordinate q<i>")),
            },
            _ => Err(format!("`{head}` takes one operand")),
        };
        match (head.as_str(), args.as_slice()) {
            ("+", _) => Ok(self.sum(args.iter().copied())),
            ("*", [first, rest @ ..]) => Ok(rest.iter().fold(*first, |acc, &x| self.mul(acc, x))),
            ("-", [a]) => Ok(self.neg(*a)),
            ("-", [a, b]) => Ok(self.sub(*a, *b)),
            ("/", [a, b]) => Ok(self.div(*a, *b)),
            ("sqrt", [a]) => Ok(self.sqrt(*a)),
            ("tanh", [a]) => Ok(self.tanh(*a)),
            ("sign", [a]) => Ok(self.sign(*a)),
            ("sin", _) => coordinate(self, &args).map(|i| self.sin(i)),
            ("cos", _) => coordinate(self, &args).map(|i| self.cos(i)),
            _ => Err(format!("bad operator or arity: `({head} …)` with {} operands", args.len())),
        }
    }

    fn parse_atom(&mut self, token: &str) -> Result<ExprId, String> {
        if let Ok(v) = token.parse::<f64>() {
            return Ok(self.constant(v));
        }
        let index = |prefix: &str| token.strip_prefix(prefix).and_then(|r| r.parse::<u32>().ok());
        let var = if let Some(i) = index("u") {
            Var::Ext(i)
        } else if let Some(i) = index("qdd") {
            Var::Qdd(i)
        } else if let Some(i) = index("qd") {
            Var::Qd(i)
        } else if let Some(i) = index("q") {
            Var::Q(i)
        } else if let Some(i) = index("p") {
            Var::Param(i)
        } else {
            return Err(format!("unknown atom `{token}`"));
        };
        Ok(self.var(var))
    }
}
