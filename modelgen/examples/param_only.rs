//! How much of each emitted function depends on the parameters alone (and
//! could be computed once per parameter set): `cargo run --release -p modelgen --example param_only [LAYOUT]`.

use modelgen::expr::{Node, Var};
use modelgen::program::Program;

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| format!("{}/../generated/layouts/upper_limb.yaml", env!("CARGO_MANIFEST_DIR")));
    let layout = modelgen::Layout::from_file(&path).expect("valid layout");
    let model = modelgen::Model::new(&layout);
    let pool = &model.pool;
    let mut state = vec![false; pool.len()];
    // state[id] = depends on q, q̇, q̈ or an external input
    let roots: Vec<_> = modelgen::program::catalog(&model).iter().flat_map(|f| f.roots()).collect();
    for id in pool.reachable(roots.iter().copied()) {
        state[id.index()] = match pool.node(id) {
            Node::Var(Var::Param(_)) | Node::Const(_) => false,
            Node::Var(_) | Node::Sin(_) | Node::Cos(_) => true,
            n => n.children().any(|c| state[c.index()]),
        };
    }
    for f in modelgen::program::catalog(&model) {
        let program = Program::schedule(pool, &f.roots());
        let total = program.op_counts(pool).flops();
        let nodes = pool.reachable(f.roots());
        let param_only = nodes.iter().filter(|id| !state[id.index()] && !pool.node(**id).is_leaf()).count();
        println!("{:<28} flops {:>6}  parameter-only operations {:>5}", f.name, total, param_only);
    }
}
