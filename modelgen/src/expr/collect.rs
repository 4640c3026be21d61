//! Like-term collection across whole sums: `Pool::add` merges `a x + b x` only
//! when the two meet in one call, but recursions build sums piecewise
//! (`((t + 0.2 x) − 0.1 y) + 0.3 x`), so equal terms can sit at different
//! depths of one sum tree. This pass flattens each sum through the sub-sums
//! nobody else uses and adds up the coefficients of equal terms, first by
//! numeric coefficient (`0.2 x + 0.3 x → 0.5 x`), then by a common
//! non-parameter factor with parameter coefficients (`l6 x + l7 x →
//! (l6 + l7) x`, the parameter-only sum computed once).

use super::{ExprId, Node, Pool, Var};
use std::collections::HashMap;

impl Pool {
    /// Rebuilds `roots` with like terms collected in every sum. Sub-sums used
    /// more than once (by two parents, or as a root) are kept whole, so no
    /// shared work is duplicated.
    pub fn collect_like_terms(&mut self, roots: &[ExprId]) -> Vec<ExprId> {
        let order = self.reachable(roots.iter().copied());
        let mut uses = vec![0u32; self.len()];
        let mut under_add = vec![false; self.len()];
        for &id in &order {
            let node = self.node(id);
            for child in node.children() {
                uses[child.index()] += 1;
                under_add[child.index()] |= matches!(node, Node::Add(..));
            }
        }
        for r in roots {
            uses[r.index()] += 1;
        }
        let mut map: Vec<Option<ExprId>> = vec![None; self.len()];
        let get = |map: &[Option<ExprId>], id: ExprId| map[id.index()].expect("children before parents");
        for id in order {
            let new = match self.node(id) {
                // Flattened into its one parent sum: rebuilding it alone too
                // would make a quadratic number of partial sums.
                Node::Add(..) if uses[id.index()] == 1 && under_add[id.index()] => continue,
                Node::Add(..) => {
                    let mut terms = Vec::new();
                    let mut stack = vec![id];
                    while let Some(e) = stack.pop() {
                        match self.node(e) {
                            Node::Add(a, b) if e == id || uses[e.index()] == 1 => {
                                stack.push(b);
                                stack.push(a);
                            }
                            _ => terms.push(get(&map, e)),
                        }
                    }
                    self.collected_sum(&terms)
                }
                Node::Mul(a, b) => self.mul(get(&map, a), get(&map, b)),
                Node::Div(a, b) => self.div(get(&map, a), get(&map, b)),
                Node::Call(f, a) => self.call(f, get(&map, a)),
                _ => id,
            };
            map[id.index()] = Some(new);
        }
        roots.iter().map(|&r| get(&map, r)).collect()
    }

    /// `Σ terms` with equal terms merged (deterministic: first occurrence order).
    fn collected_sum(&mut self, terms: &[ExprId]) -> ExprId {
        // Numeric coefficients: c₁ x + c₂ x → (c₁ + c₂) x.
        let mut constant = 0.0;
        let mut numeric: Vec<(ExprId, f64)> = Vec::new();
        let mut slot: HashMap<ExprId, usize> = HashMap::new();
        for &t in terms {
            match self.split_coefficient(t) {
                (c, None) => constant += c,
                (c, Some(x)) => match slot.get(&x) {
                    Some(&k) => numeric[k].1 += c,
                    None => {
                        slot.insert(x, numeric.len());
                        numeric.push((x, c));
                    }
                },
            }
        }
        // Parameter coefficients: p x + q x → (p + q) x, grouping on what is
        // left once the parameter factors at the top of the product are peeled
        // off (kept whole, so its sharing survives).
        struct Group {
            rest: ExprId,
            coefficient: ExprId,
            only: Option<ExprId>,
        }
        let mut groups: Vec<Group> = Vec::new();
        let mut group_of: HashMap<ExprId, usize> = HashMap::new();
        for &(x, c) in &numeric {
            if c == 0.0 {
                continue;
            }
            let k = self.constant(c);
            let term = self.mul(k, x);
            let (params, rest) = self.peel_parameters(x);
            let coefficient = params.into_iter().fold(k, |acc, f| self.mul(acc, f));
            match group_of.get(&rest) {
                Some(&g) => {
                    groups[g].coefficient = self.add(groups[g].coefficient, coefficient);
                    groups[g].only = None;
                }
                None => {
                    group_of.insert(rest, groups.len());
                    groups.push(Group { rest, coefficient, only: Some(term) });
                }
            }
        }
        let mut sum = self.constant(constant);
        for g in groups {
            let product = match g.only {
                Some(term) => term,
                None => self.mul(g.coefficient, g.rest),
            };
            sum = self.add(sum, product);
        }
        sum
    }

    /// `x = (Π params) · rest`, peeling parameter factors off the top of `x`'s
    /// product tree only.
    fn peel_parameters(&self, x: ExprId) -> (Vec<ExprId>, ExprId) {
        let is_param = |e: ExprId| matches!(self.node(e), Node::Var(Var::Param(_)));
        let mut params = Vec::new();
        let mut rest = x;
        while let Node::Mul(a, b) = self.node(rest) {
            match (is_param(a), is_param(b)) {
                (true, _) => {
                    params.push(a);
                    rest = b;
                }
                (false, true) => {
                    params.push(b);
                    rest = a;
                }
                _ => break,
            }
        }
        (params, rest)
    }
}
