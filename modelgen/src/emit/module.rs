//! The emitted module's items: constants, `Point`, `Size`, `Params`,
//! `JointTrig`, `Prepared`, and one function per [`FunctionPlan`] (two when it
//! has a `_with_trig` twin, from the same code path with another
//! [`TrigSource`] and the parameter-only values read from `Prepared`). Every
//! decision (programs, slots, batches, order) is the [`Plan`]'s; this file
//! writes it.

use super::code::Atom;
use super::expr::{index_atom, literal, ExprWriter, Names};
use super::scalar::retype;
use super::select::Selection;
use super::splice::Lets;
use super::trig::{self, TrigSource};
use super::EmitOptions;
use crate::layout::Layout;
use crate::model::Model;
use crate::program::{FunctionPlan, Plan, Shape, Timing};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

fn camel(name: &str) -> Ident {
    ident(&crate::layout::camel_case(name))
}

/// Every item of the module for `model` (what the proc macro expands to).
pub(super) fn items(model: &Model, options: &EmitOptions, selection: &Selection, plan: &Plan) -> TokenStream {
    let mut out = prelude(model, options, selection, plan, &Lets::Tokens);
    out.extend(function_items(model, options, plan, &plan.functions, &Lets::Tokens));
    out
}

/// The items before the functions: constants, `Params`, the elementary
/// functions, `PointKinematics`, `JointTrig`, `Prepared` and the solver
/// (the hand-written functions `selection` has), in `options.scalar`; the
/// `let` statements go to `lets`.
pub(super) fn prelude(
    model: &Model,
    options: &EmitOptions,
    selection: &Selection,
    plan: &Plan,
    lets: &Lets,
) -> TokenStream {
    let na = nalgebra_path(options);
    let layout = &model.layout;
    let header = constants(layout);
    let params = params(layout);
    let point_struct = {
        let n = Literal::usize_unsuffixed(layout.points.len());
        quote! {
            /// Positions, velocities and accelerations of every named point, indexed by [`Point`].
            #[derive(Debug, Clone, Copy, PartialEq)]
            pub struct PointKinematics {
                /// Positions \[m\], ground frame.
                pub position: [#na::Vector3<f64>; #n],
                /// Linear velocities \[m/s\], ground frame.
                pub velocity: [#na::Vector3<f64>; #n],
                /// Linear accelerations \[m/s²\], ground frame.
                pub acceleration: [#na::Vector3<f64>; #n],
            }
        }
    };
    let atoms = Atoms::new(model, options);
    let prepared = prepared(model, &atoms, plan, lets);
    let joint_trig = trig::joint_trig(&na);
    let dynamics = if layout.inertias.is_empty() {
        TokenStream::new()
    } else {
        let solve = if selection.has("solve_mass_matrix") {
            super::solve::solve_function(&super::solve::structural_zeros(model), &na)
        } else {
            TokenStream::new()
        };
        let hand_written = super::hand_written::items(&na, selection, options.no_std);
        // The named masks are `hybrid_dynamics` unrolled: they come with it.
        let (hybrid, named) = if selection.has("hybrid_dynamics") {
            (super::hybrid::items(&na), super::hybrid::named(layout, &na))
        } else {
            (TokenStream::new(), TokenStream::new())
        };
        let regressor = super::regressor_items::items(model);
        let inverse = if selection.has("invert_mass_matrix") {
            super::inverse::inverse_function(&super::solve::structural_zeros(model), &na)
        } else {
            TokenStream::new()
        };
        let derivatives = super::derivatives::items(&na, selection);
        quote!(#hand_written #solve #hybrid #named #regressor #inverse #derivatives)
    };
    let trig = super::elementary::items(options, &na);
    let grasp = super::grasp::items(layout, &na);
    let items = quote! {
        #header
        #params
        #trig
        #point_struct
        #joint_trig
        #prepared
        #dynamics
        #grasp
    };
    retype(items, options.scalar)
}

/// The items of `fs` (each plain function and its twin), reading `plan`'s
/// slots, in `options.scalar`; the `let` statements go to `lets`.
pub(super) fn function_items(
    model: &Model,
    options: &EmitOptions,
    plan: &Plan,
    fs: &[FunctionPlan],
    lets: &Lets,
) -> TokenStream {
    let na = nalgebra_path(options);
    let atoms = Atoms::new(model, options);
    let dispatch = super::dispatch::Dispatch { on: options.dispatch(), fma: options.fma };
    let items = fs.iter().flat_map(|f| function(model, &atoms, f, &na, plan, dispatch, lets)).collect();
    retype(items, options.scalar)
}

fn nalgebra_path(options: &EmitOptions) -> syn::Path {
    syn::parse_str(&options.nalgebra).unwrap_or_else(|_| syn::parse_quote!(::nalgebra))
}

fn constants(layout: &Layout) -> TokenStream {
    let dof = layout.dof();
    let n = layout.points.len();
    let nb = layout.bodies();
    let coords = layout.coordinates.iter().map(|c| c.name.as_str());
    let points = layout.points.iter().map(|p| p.name.as_str());
    let bodies = std::iter::once("ground").chain(layout.joints.iter().map(|j| j.name.as_str()));
    let variants: Vec<Ident> = layout.points.iter().map(|p| ident(&p.name)).collect();
    let indices = (0..n).map(Literal::usize_unsuffixed);
    let end = &variants[layout.end_point];
    let n_interaction = layout.interaction_points.len();
    let interaction = layout.interaction_points.iter().map(|&i| &variants[i]);
    let convention = format!("{:?}", layout.convention).to_lowercase();
    let side = format!("{:?}", layout.side).to_lowercase();
    let name = &layout.name;
    let folded = match layout.folded {
        Some(k) => format!(" Parameters folded to the `{}` preset: the functions ignore `p`.", layout.sizes[k].name),
        None => String::new(),
    };
    // The layout's doc says what the robot is; the convention and side are said
    // here once (the shipped layouts' docs no longer repeat them).
    let what = layout.doc.trim_end().trim_end_matches('.');
    let doc_model =
        crate::escape::rust_comment(&format!(" Model `{name}`: {what}; {convention} convention, {side} arm.{folded}"));
    let variant_docs = layout.points.iter().map(|p| {
        let body = if p.body == 0 { "ground".to_string() } else { layout.joints[p.body - 1].name.clone() };
        format!(" Point `{}`, fixed on the body of joint `{body}`.", p.name)
    });
    quote! {
        #[doc = #doc_model]
        pub const NAME: &str = #name;
        /// Degrees of freedom: the length of `q`, `qd` and `qdd`.
        pub const DOF: usize = #dof;
        /// Number of named points.
        pub const N_POINTS: usize = #n;
        /// Number of bodies, the ground included.
        pub const N_BODIES: usize = #nb;
        /// Coordinate names, in `q` order.
        pub const COORDINATES: [&str; DOF] = [#(#coords),*];
        /// Point names, in [`Point`] order.
        pub const POINT_NAMES: [&str; N_POINTS] = [#(#points),*];
        /// Body names: `ground`, then the joint that creates each body.
        pub const BODY_NAMES: [&str; N_BODIES] = [#(#bodies),*];

        /// The named points; `Point::X as usize` indexes the arrays the functions return.
        #[allow(non_camel_case_types)]
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Point {
            #(#[doc = #variant_docs] #variants = #indices,)*
        }

        impl Point {
            /// Every point, in index order.
            pub const ALL: [Point; N_POINTS] = [#(Point::#variants),*];
            /// The point's index in the returned arrays.
            pub const fn index(self) -> usize {
                self as usize
            }
            /// The point's name.
            pub const fn name(self) -> &'static str {
                POINT_NAMES[self as usize]
            }
        }

        /// The end point, whose geometric Jacobian [`end_jacobian`] returns.
        pub const END_POINT: Point = Point::#end;
        /// Number of interaction points, where external forces Γ act.
        pub const N_INTERACTION: usize = #n_interaction;
        /// The interaction points, in the order of the `forces` arguments.
        pub const INTERACTION_POINTS: [Point; N_INTERACTION] = [#(Point::#interaction),*];
    }
}

fn params(layout: &Layout) -> TokenStream {
    let fields: Vec<Ident> = layout.parameters.iter().map(|p| ident(&p.name)).collect();
    let field_docs = layout.parameters.iter().map(|p| {
        // Escaped: rustdoc would read `[m]` as a link to an item `m`.
        let unit = if p.unit.is_empty() { String::new() } else { format!(" \\[{}\\]", p.unit) };
        crate::escape::rust_comment(&format!(" {}{unit}", if p.doc.is_empty() { &p.name } else { &p.doc }))
    });
    let sizes: Vec<Ident> = layout.sizes.iter().map(|s| camel(&s.name)).collect();
    let ctors = layout.sizes.iter().enumerate().map(|(k, s)| {
        let name = ident(&s.name);
        let values = layout.parameters.iter().map(|p| literal(p.values[k]));
        let doc = crate::escape::rust_comment(&format!(" Parameters of the `{}` preset: {}.", s.name, s.doc));
        quote! {
            #[doc = #doc]
            pub const fn #name() -> Params {
                Params { #(#fields: #values),* }
            }
        }
    });
    let size_docs = layout.sizes.iter().map(|s| crate::escape::rust_comment(&format!(" {}", s.doc)));
    let size_names = layout.sizes.iter().map(|s| s.name.as_str());
    let ctor_names: Vec<Ident> = layout.sizes.iter().map(|s| ident(&s.name)).collect();
    let default = &ctor_names[layout.default_size];
    let default_size = &sizes[layout.default_size];
    let nsizes = layout.sizes.len();
    quote! {
        /// The size presets.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Size {
            #(#[doc = #size_docs] #sizes,)*
        }

        impl Size {
            /// Every preset, in layout order.
            pub const ALL: [Size; #nsizes] = [#(Size::#sizes),*];
            /// The preset used when none is named.
            pub const DEFAULT: Size = Size::#default_size;
            /// The preset's name in the layout.
            pub const fn name(self) -> &'static str {
                match self { #(Size::#sizes => #size_names,)* }
            }
        }

        /// The layout's parameters; every field may be set freely.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct Params {
            #(#[doc = #field_docs] pub #fields: f64,)*
        }

        impl Params {
            #(#ctors)*
            /// The parameters of `size`.
            pub const fn preset(size: Size) -> Params {
                match size { #(Size::#sizes => Params::#ctor_names(),)* }
            }
        }

        impl Default for Params {
            fn default() -> Self {
                Params::#default()
            }
        }
    }
}

/// How the emitted code reads the atoms: each parameter's field name and the
/// Rust of each external input (built once per module).
struct Atoms {
    params: Vec<Ident>,
    ext: Vec<Atom>,
    /// Square roots through `sqrt_core` (see `elementary`), not `f64::sqrt`.
    no_std: bool,
    /// Sums of products as `mul_add` chains (`EmitOptions::fma`).
    fma: bool,
}

impl Atoms {
    fn new(model: &Model, options: &EmitOptions) -> Atoms {
        let params = model.layout.parameters.iter().map(|p| ident(&p.name)).collect();
        Atoms { params, ext: external_atoms(model), no_std: options.no_std, fma: options.fma }
    }

    /// The module's writer (`tanh_fast`, not libm) over `names` and `timing`.
    fn writer<'a>(&'a self, model: &'a Model, names: &'a Names, timing: &'a Timing) -> ExprWriter<'a> {
        let (pool, params, ext) = (&model.pool, &self.params, &self.ext);
        ExprWriter { pool, names, timing, params, ext, libm: false, no_std: self.no_std, fma: self.fma }
    }
}

/// `let` statements for `lets` (`(k, id)`: the name index and node, in the
/// order written), naming each node in `names` as `name(k)`; operands are
/// ordered by `timing`. They go to `out` (the returned tokens are them or
/// their placeholders), in a block indented by `indent` spaces.
#[allow(clippy::too_many_arguments)]
fn write_lets(
    model: &Model,
    atoms: &Atoms,
    names: &mut Names,
    timing: &Timing,
    lets: impl Iterator<Item = (usize, crate::expr::ExprId)>,
    name: impl Fn(usize) -> Ident,
    out: &Lets,
    indent: usize,
) -> TokenStream {
    let mut statements = Vec::new();
    for (k, id) in lets {
        let value = atoms.writer(model, names, timing).definition_code(id);
        let n = name(k);
        names.bind(id, Atom::Name(n.clone()));
        statements.push((n, value));
    }
    out.write(statements, indent)
}

/// The name of the hoist program's `k`-th `let` (see [`prepared`]).
fn hoisted_name(k: usize) -> Ident {
    format_ident!("u{}", k)
}

/// The emitted `Prepared`: the parameters and every slot of the plan's hoist, and its constructor.
fn prepared(model: &Model, atoms: &Atoms, plan: &Plan, out: &Lets) -> TokenStream {
    let hoist = &plan.hoist;
    let mut names = Names::new(model.pool.len());
    let lets = hoist.program.lets.iter().copied().enumerate();
    let lets = write_lets(model, atoms, &mut names, &plan.hoist_timing, lets, hoisted_name, out, 8);
    let slots = hoist.slots.iter().map(|s| names.get(*s).cloned().expect("a slot is a root of the hoist program"));
    let n = Literal::usize_unsuffixed(hoist.slots.len());
    let counts = hoist.program.op_counts(&model.pool);
    let cost = format!(
        " Cost: {} additions, {} multiplications, {} divisions, {} square roots, once per parameter set.",
        counts.add, counts.mul, counts.div, counts.sqrt
    );
    quote! {
        /// The parameters with every parameter-only value the `_with_trig` twins
        /// read (lumped masses, first moments and inertias of the rigid groups,
        /// products of lengths…) computed once: build it when the parameters
        /// change, not at every control tick. `f(q, …, &p)` equals
        /// `f_with_trig(&JointTrig::new(q), …, &Prepared::new(&p))` bit for bit.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct Prepared {
            params: Params,
            h: [f64; #n],
        }

        impl Prepared {
            /// The parameter-only values of `p`.
            #[doc = ""]
            #[doc = #cost]
            #[allow(unused_variables, clippy::all)]
            pub fn new(p: &Params) -> Prepared {
                #lets
                Prepared { params: *p, h: [#(#slots),*] }
            }

            /// The parameters these values were computed from.
            pub const fn params(&self) -> &Params {
                &self.params
            }
        }

        impl From<Params> for Prepared {
            fn from(p: Params) -> Prepared {
                Prepared::new(&p)
            }
        }

        impl Default for Prepared {
            fn default() -> Prepared {
                Prepared::new(&Params::default())
            }
        }
    }
}

/// The plain function of `fp` (from `q` and `p: &Params`) and, when it is
/// twinned, its `_with_trig` twin (from a `JointTrig` and a `Prepared`). Both
/// run the plan's per-call lets, which read the hoist's slots: the plain
/// function first computes the ones it needs with the hoist program's own
/// `let`s, the twin reads them from `Prepared`, so both give the same bits.
fn function(
    model: &Model,
    atoms: &Atoms,
    fp: &FunctionPlan,
    na: &syn::Path,
    plan: &Plan,
    dispatch: super::dispatch::Dispatch,
    out_lets: &Lets,
) -> Vec<TokenStream> {
    let f = &fp.function;
    let hoist = &plan.hoist;
    let sources: &[TrigSource] =
        if fp.twinned() { &[TrigSource::Coordinates, TrigSource::Precomputed] } else { &[TrigSource::Coordinates] };
    let i = f.inputs;
    // The body is a nested `fn body` when dispatched (see `dispatch`).
    let indent = if dispatch.on { 8 } else { 4 };
    let mut out = Vec::new();
    for &source in sources {
        let mut names = Names::new(model.pool.len());
        let (preamble, counts) = match source {
            TrigSource::Precomputed => {
                for (k, s) in hoist.slots.iter().enumerate() {
                    names.bind(*s, index_atom("h", &[k]));
                }
                (quote!(let p = &k.params; let h = &k.h;), fp.per_call_counts)
            }
            TrigSource::Coordinates | TrigSource::Libm => {
                let lets = fp.hoisted.iter().map(|&k| (k, hoist.program.lets[k]));
                let lets =
                    write_lets(model, atoms, &mut names, &plan.hoist_timing, lets, hoisted_name, out_lets, indent);
                (lets, fp.plain_counts)
            }
        };
        let tanh = if fp.tanh_batch.is_empty() {
            TokenStream::new()
        } else {
            let statement = super::tanh_batch::statement(&atoms.writer(model, &names, &fp.timing), &fp.tanh_batch);
            for (k, &t) in fp.tanh_batch.iter().enumerate() {
                names.bind(t, super::tanh_batch::name(k));
            }
            statement
        };
        let lets = write_lets(
            model,
            atoms,
            &mut names,
            &fp.timing,
            fp.lets.iter().copied().enumerate(),
            |k| format_ident!("t{}", k),
            out_lets,
            indent,
        );
        let (body_value, ret) = body_value(model, atoms, f, &names, &fp.timing, na, out_lets);
        let q_arg = match source {
            TrigSource::Coordinates | TrigSource::Libm => (ident("q"), quote!(&#na::SVector<f64, DOF>)),
            TrigSource::Precomputed => (ident("trig"), quote!(&JointTrig)),
        };
        let mut args: Vec<(Ident, TokenStream)> = [
            (i.q, q_arg),
            (i.qd, (ident("qd"), quote!(&#na::SVector<f64, DOF>))),
            (i.qdd, (ident("qdd"), quote!(&#na::SVector<f64, DOF>))),
            (i.forces, (ident("forces"), quote!(&[#na::Vector3<f64>; N_INTERACTION]))),
            (i.disturbance, (ident("lambda"), quote!(&#na::SVector<f64, DOF>))),
        ]
        .into_iter()
        .filter_map(|(on, arg)| on.then_some(arg))
        .collect();
        let (name, doc, trig_calls, params_arg) = match source {
            TrigSource::Coordinates | TrigSource::Libm => {
                (ident(f.name), format!(" {}", f.doc), counts.trig, (ident("p"), quote!(&Params)))
            }
            TrigSource::Precomputed => {
                let name = f.trig_name().expect("a twin is emitted only when marked");
                let doc = format!(
                    " [`{0}`] for a control loop: the sines and cosines of `q` precomputed in `trig` \
                     ([`JointTrig::new`]) and the parameter-only values in `k` ([`Prepared::new`]). \
                     `{0}(q, …, &p)` is `{0}_with_trig(&JointTrig::new(q), …, &Prepared::new(&p))`, bit for bit.",
                    f.name
                );
                (ident(&name), doc, 0.0, (ident("k"), quote!(&Prepared)))
            }
        };
        let cost = format!(
            " Cost: {} additions, {} multiplications, {} divisions, {} square roots, {} sin/cos.",
            counts.add, counts.mul, counts.div, counts.sqrt, trig_calls
        );
        args.push(params_arg);
        let prologue = trig::prologue(source, &fp.program.trig);
        let arg_docs = super::hand_written::argument_docs(i.forces, i.disturbance);
        let attrs = quote! {
            #[doc = #doc]
            #arg_docs
            #[doc = ""]
            #[doc = #cost]
            #[allow(unused_variables, clippy::all)]
        };
        let body = quote!(#prologue #preamble #tanh #lets #body_value);
        out.push(super::dispatch::function(attrs, &name, &args, &ret, body, dispatch));
    }
    out
}

/// The returned value of `f` and its type, reading bound nodes by `bound`.
fn body_value(
    model: &Model,
    atoms: &Atoms,
    f: &crate::program::Function,
    names: &Names,
    timing: &Timing,
    na: &syn::Path,
    lets: &Lets,
) -> (TokenStream, TokenStream) {
    let writer = atoms.writer(model, names, timing);
    let mut values = Vec::new();
    let mut types = Vec::new();
    for out in &f.outputs {
        let (value, ty) = value(&writer, out.shape, &out.roots, na, model.layout.dof(), lets);
        values.push(value);
        types.push(ty);
    }
    match f.returns_struct {
        Some(name) => {
            let name = ident(name);
            let fields = f.outputs.iter().map(|o| ident(o.field.expect("struct outputs have fields")));
            (quote!(#name { #(#fields: #values),* }), quote!(#name))
        }
        None => (values.remove(0), types.remove(0)),
    }
}

/// Rust for each external atom: `forces[j][k]`, `lambda[i]`. Gravity atoms are
/// substituted by the layout's vector before emission and never reach here
/// (one that did would name an undefined variable, and fail to compile).
pub(super) fn external_atoms(model: &Model) -> Vec<Atom> {
    use crate::model::External;
    model
        .dynamics
        .externals
        .iter()
        .map(|e| match *e {
            External::Gravity(_) => Atom::name("modelgen_unsubstituted_gravity_atom"),
            External::Force { point, axis } => index_atom("forces", &[point, axis]),
            External::Disturbance(i) => index_atom("lambda", &[i]),
        })
        .collect()
}

fn value(
    w: &ExprWriter<'_>,
    shape: Shape,
    roots: &[crate::expr::ExprId],
    na: &syn::Path,
    dof: usize,
    lets: &Lets,
) -> (TokenStream, TokenStream) {
    let count = |n: usize| Literal::usize_unsuffixed(n);
    let e = |id| w.definition_or_name(id);
    let dim = |d: usize| {
        if d == dof {
            quote!(DOF)
        } else {
            let l = Literal::usize_unsuffixed(d);
            quote!(#l)
        }
    };
    let matrix = |rows: usize, cols: usize, roots: &[crate::expr::ExprId]| {
        let (r, c) = (dim(rows), dim(cols));
        let entries: Vec<_> = roots
            .iter()
            .enumerate()
            .filter(|(_, &id)| !w.pool.is_const(id, 0.0))
            .map(|(k, &id)| (k / cols, k % cols, w.code_or_name(id)))
            .collect();
        let value = if entries.is_empty() {
            quote!(#na::SMatrix::<f64, #r, #c>::zeros())
        } else {
            let sets = lets.write_entries(entries);
            quote!({ let mut m = #na::SMatrix::<f64, #r, #c>::zeros(); #sets m })
        };
        (value, quote!(#na::SMatrix<f64, #r, #c>))
    };
    match shape {
        Shape::Scalar => (e(roots[0]), quote!(f64)),
        Shape::Vector3 => {
            let (x, y, z) = (e(roots[0]), e(roots[1]), e(roots[2]));
            (quote!(#na::Vector3::new(#x, #y, #z)), quote!(#na::Vector3<f64>))
        }
        Shape::Vector3Array(n) => {
            let vs = roots.chunks(3).map(|c| {
                let (x, y, z) = (e(c[0]), e(c[1]), e(c[2]));
                quote!(#na::Vector3::new(#x, #y, #z))
            });
            let n = count(n);
            (quote!([#(#vs),*]), quote!([#na::Vector3<f64>; #n]))
        }
        Shape::Matrix3Array(n) => {
            let ms = roots.chunks(9).map(|c| {
                let v = c.iter().map(|&id| e(id));
                quote!(#na::Matrix3::new(#(#v),*))
            });
            let n = count(n);
            (quote!([#(#ms),*]), quote!([#na::Matrix3<f64>; #n]))
        }
        Shape::Matrix(rows, cols) => matrix(rows, cols, roots),
        Shape::MatrixArray(rows, cols, n) => {
            let ms: Vec<TokenStream> = roots.chunks(rows * cols).map(|c| matrix(rows, cols, c).0).collect();
            let ty = matrix(rows, cols, &[]).1;
            let n = count(n);
            (quote!([#(#ms),*]), quote!([#ty; #n]))
        }
        Shape::Vector(n) => {
            let (value, _) = matrix(n, 1, roots);
            let d = dim(n);
            (value, quote!(#na::SVector<f64, #d>))
        }
    }
}
