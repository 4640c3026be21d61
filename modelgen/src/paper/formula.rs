//! The notation of the transcribed paper equations, parsed into the pool.
//!
//! Grammar: `expr = term (("+"|"-") term)*`; `term = factor (["*"|"/"] factor)*`
//! (juxtaposition multiplies, as printed: `l2 al1 sin th1`); `factor = "-"
//! factor | number | name ["^" integer] | ("sin"|"cos") factor | "(" expr ")"
//! ["^" integer]`. Names: the layout's parameters (`l2`); `thN` is coordinate
//! N (θ_N, from 1); `wN` its rate (the paper's ω_N = θ̇_N) and `alN` its
//! acceleration (α_N = θ̈_N); `thdN` and `thddN` are the same rate and
//! acceleration where the paper writes θ̇_N and θ̈_N (it prints some lines in
//! both notations). Any other name (the paper's misprinted `l_θ`) is an
//! unknown symbol, which never matches a derivation.
//!
//! A line the paper prints cut off (`… + l10 thd5 cos`, a function without
//! its argument) is split by [`split_truncated`] into its complete terms and
//! the dangling fragment.

use crate::expr::{ExprId, Pool, Var};

/// Parses `text`; `parameter` resolves parameter names, `unknown` makes a
/// fresh atom for a name that is neither a parameter nor a coordinate symbol.
pub(crate) fn parse(
    pool: &mut Pool,
    text: &str,
    parameter: &dyn Fn(&str) -> Option<usize>,
    unknown: &mut dyn FnMut(&mut Pool, &str) -> ExprId,
) -> Result<ExprId, String> {
    let tokens = tokenize(text)?;
    let mut p = Parser { tokens, at: 0, parameter, unknown };
    let e = p.expr(pool)?;
    if p.at != p.tokens.len() {
        return Err(format!("unexpected `{}` in `{text}`", p.tokens[p.at]));
    }
    Ok(e)
}

fn tokenize(text: &str) -> Result<Vec<String>, String> {
    let mut out = Vec::new();
    let chars: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_alphanumeric() || c == '_' || c == '.' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_' || chars[i] == '.') {
                i += 1;
            }
            out.push(chars[start..i].iter().collect());
        } else if "+-*/^()".contains(c) {
            out.push(c.to_string());
            i += 1;
        } else {
            return Err(format!("unexpected character `{c}` in `{text}`"));
        }
    }
    Ok(out)
}

struct Parser<'a> {
    tokens: Vec<String>,
    at: usize,
    parameter: &'a dyn Fn(&str) -> Option<usize>,
    unknown: &'a mut dyn FnMut(&mut Pool, &str) -> ExprId,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&str> {
        self.tokens.get(self.at).map(String::as_str)
    }

    fn expr(&mut self, pool: &mut Pool) -> Result<ExprId, String> {
        let mut acc = self.term(pool)?;
        while let Some(op @ ("+" | "-")) = self.peek() {
            let plus = op == "+";
            self.at += 1;
            let t = self.term(pool)?;
            acc = if plus { pool.add(acc, t) } else { pool.sub(acc, t) };
        }
        Ok(acc)
    }

    fn term(&mut self, pool: &mut Pool) -> Result<ExprId, String> {
        let mut acc = self.factor(pool)?;
        loop {
            match self.peek() {
                Some("*") => {
                    self.at += 1;
                    let f = self.factor(pool)?;
                    acc = pool.mul(acc, f);
                }
                Some("/") => {
                    self.at += 1;
                    let f = self.factor(pool)?;
                    acc = pool.div(acc, f);
                }
                Some(t) if t != "+" && t != "-" && t != ")" => {
                    let f = self.factor(pool)?;
                    acc = pool.mul(acc, f);
                }
                _ => return Ok(acc),
            }
        }
    }

    fn power(&mut self, pool: &mut Pool, base: ExprId) -> Result<ExprId, String> {
        if self.peek() != Some("^") {
            return Ok(base);
        }
        self.at += 1;
        let n: u32 = self.peek().and_then(|t| t.parse().ok()).ok_or("an integer exponent after `^`")?;
        self.at += 1;
        let mut acc = pool.one();
        for _ in 0..n {
            acc = pool.mul(acc, base);
        }
        Ok(acc)
    }

    fn factor(&mut self, pool: &mut Pool) -> Result<ExprId, String> {
        let token = self.peek().ok_or("the formula ends too early")?.to_string();
        self.at += 1;
        match token.as_str() {
            "-" => {
                let f = self.factor(pool)?;
                Ok(pool.neg(f))
            }
            "(" => {
                let e = self.expr(pool)?;
                if self.peek() != Some(")") {
                    return Err("missing `)`".into());
                }
                self.at += 1;
                self.power(pool, e)
            }
            "sin" | "cos" => {
                let arg = self.factor(pool)?;
                let i = match pool.node(arg) {
                    crate::expr::Node::Var(Var::Q(i)) => i,
                    _ => return Err(format!("`{token}` takes a coordinate `thN`")),
                };
                let f = if token == "sin" { pool.sin(i) } else { pool.cos(i) };
                self.power(pool, f)
            }
            t => {
                let atom = if let Ok(v) = t.parse::<f64>() {
                    pool.constant(v)
                } else if let Some(i) = (self.parameter)(t) {
                    pool.var(Var::Param(i as u32))
                } else if let Some(i) = coordinate(t, "th") {
                    pool.var(Var::Q(i))
                } else if let Some(i) = coordinate(t, "thd").or_else(|| coordinate(t, "w")) {
                    pool.var(Var::Qd(i))
                } else if let Some(i) = coordinate(t, "thdd").or_else(|| coordinate(t, "al")) {
                    pool.var(Var::Qdd(i))
                } else {
                    (self.unknown)(pool, t)
                };
                self.power(pool, atom)
            }
        }
    }
}

/// Splits a cut-off line at its last `+`/`-` outside parentheses: the
/// complete terms before it and the fragment from it on (`"+ l10 thd5
/// cos"`). `None` when the line has a single term (nothing complete to
/// compare).
pub(crate) fn split_truncated(text: &str) -> Option<(&str, &str)> {
    let mut depth = 0i32;
    let mut cut = None;
    for (i, c) in text.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            '+' | '-' if depth == 0 && !text[..i].trim().is_empty() => cut = Some(i),
            _ => {}
        }
    }
    cut.map(|i| (text[..i].trim_end(), text[i..].trim()))
}

fn coordinate(token: &str, prefix: &str) -> Option<u32> {
    let n: u32 = token.strip_prefix(prefix)?.parse().ok()?;
    n.checked_sub(1)
}
