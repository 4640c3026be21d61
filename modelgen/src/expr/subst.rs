//! Substitution: rebuild expressions with some atoms replaced.
//!
//! The replacement runs as one forward pass over the reachable nodes, rebuilding
//! each through the smart constructors so the result is canonical again (a
//! substituted zero removes every product it appears in). Used to set `q̈ = 0`
//! (giving `J̇ q̇` from an acceleration) and to fold numeric parameters.

use super::{ExprId, Node, Pool};

impl Pool {
    /// Rebuilds `roots` with every leaf for which `replace` answers `Some(e)` replaced by `e`.
    pub fn substitute(
        &mut self,
        roots: &[ExprId],
        mut replace: impl FnMut(&mut Self, Node) -> Option<ExprId>,
    ) -> Vec<ExprId> {
        let order = self.reachable(roots.iter().copied());
        let mut map = vec![None; self.len()];
        for id in order {
            let node = self.node(id);
            let new = match node {
                Node::Add(a, b) => self.add(mapped(&map, a), mapped(&map, b)),
                Node::Mul(a, b) => self.mul(mapped(&map, a), mapped(&map, b)),
                Node::Div(a, b) => self.div(mapped(&map, a), mapped(&map, b)),
                Node::Call(f, a) => self.call(f, mapped(&map, a)),
                leaf => replace(self, leaf).unwrap_or(id),
            };
            map[id.index()] = Some(new);
        }
        roots.iter().map(|&r| mapped(&map, r)).collect()
    }
}

fn mapped(map: &[Option<ExprId>], id: ExprId) -> ExprId {
    map[id.index()].expect("children are substituted before parents")
}
