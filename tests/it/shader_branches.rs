//! No branch in the shaders is steered by the frame uniform alone.
//!
//! Mesa 22's lavapipe inlines the uniform values that steer a branch and compiles the shader
//! again each time its pipeline is bound. While the curved 120-cell was dragged, that cost
//! more than half the CPU. So such choices are pipeline constants (`FLAGS`, `STRAIGHT`) or
//! `select`s. This test follows each entry point through the functions it calls, as the
//! driver sees it once they are inlined. It tracks what every branch condition depends on:
//! constants only, the uniform too, or per-vertex and per-pixel data.

use std::collections::HashMap;

use hyperarc::render::{BASELINE_WGSL, BLIT_WGSL, SCENE_WGSL, UI_WGSL};
use naga::{Block, Expression, Function, Handle, Statement};

/// What a value depends on, from least to most.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
enum Dep {
    /// Literals, constants and pipeline constants: settled when the pipeline is compiled.
    Const,
    /// The uniform too (the same for every invocation of a draw).
    Uniform,
    /// Vertex inputs, built-ins, textures: a branch on these is not the driver's to cut.
    Varying,
}

struct Checker<'m> {
    module: &'m naga::Module,
    /// What each function returns, given what its arguments depend on.
    returns: HashMap<(Handle<Function>, Vec<Dep>), Dep>,
    /// The branches steered by the uniform alone: "function: statement".
    found: Vec<String>,
}

/// The function each call-result expression comes from, and the call's arguments.
type Calls = HashMap<Handle<Expression>, (Handle<Function>, Vec<Handle<Expression>>)>;

/// What one function's values depend on, for given arguments.
struct Scope<'f> {
    function: &'f Function,
    args: Vec<Dep>,
    locals: Vec<Dep>,
    calls: Calls,
}

impl<'m> Checker<'m> {
    fn new(module: &'m naga::Module) -> Self {
        Self {
            module,
            returns: HashMap::new(),
            found: Vec::new(),
        }
    }

    /// Checks `function`'s branches for `args` and returns what its result depends on.
    fn function(&mut self, function: &Function, args: Vec<Dep>) -> Dep {
        let mut scope = Scope {
            function,
            args,
            locals: vec![Dep::Const; function.local_variables.len()],
            calls: HashMap::new(),
        };
        collect_calls(&function.body, &mut scope.calls);
        // A local depends on its initialiser and everything stored into it; iterate to a
        // fixed point, as a loop's counter feeds itself.
        loop {
            let before = scope.locals.clone();
            for (h, local) in function.local_variables.iter() {
                if let Some(init) = local.init {
                    let d = self.dep(&scope, init);
                    scope.locals[h.index()] = scope.locals[h.index()].max(d);
                }
            }
            self.stores(&mut scope, &function.body);
            if scope.locals == before {
                break;
            }
        }
        let name = function.name.clone().unwrap_or_default();
        self.block(&scope, &function.body, &name)
    }

    fn stores(&mut self, scope: &mut Scope<'_>, block: &Block) {
        for statement in block.iter() {
            // (A call could write a local through a pointer argument; the shaders pass none.)
            if let Statement::Store { pointer, value } = statement
                && let Some(local) = local_root(scope.function, *pointer)
            {
                let d = self.dep(scope, *value);
                scope.locals[local] = scope.locals[local].max(d);
            }
            for inner in inner_blocks(statement) {
                self.stores(scope, inner);
            }
        }
    }

    /// Records the uniform-steered branches of `block` and returns the most any returned
    /// value, or any branch around it, depends on.
    fn block(&mut self, scope: &Scope<'_>, block: &Block, name: &str) -> Dep {
        let mut most = Dep::Const;
        for statement in block.iter() {
            let condition = match statement {
                Statement::If { condition, .. } => Some(("if", *condition)),
                Statement::Switch { selector, .. } => Some(("switch", *selector)),
                Statement::Loop { break_if, .. } => break_if.map(|c| ("break if", c)),
                _ => None,
            };
            if let Some((kind, c)) = condition {
                let d = self.dep(scope, c);
                if d == Dep::Uniform {
                    let span = scope.function.expressions.get_span(c);
                    self.found.push(format!("{name}: {kind} at {span:?}"));
                }
                most = most.max(d);
            }
            match statement {
                Statement::Return { value: Some(v) } => most = most.max(self.dep(scope, *v)),
                Statement::Call {
                    function,
                    arguments,
                    result: None,
                } => {
                    let args = arguments.iter().map(|a| self.dep(scope, *a)).collect();
                    self.call(*function, args);
                }
                _ => {}
            }
            for inner in inner_blocks(statement) {
                most = most.max(self.block(scope, inner, name));
            }
        }
        most
    }

    fn call(&mut self, function: Handle<Function>, args: Vec<Dep>) -> Dep {
        let key = (function, args);
        if let Some(d) = self.returns.get(&key) {
            return *d;
        }
        let module = self.module;
        let d = self.function(&module.functions[function], key.1.clone());
        self.returns.insert(key, d);
        d
    }

    fn dep(&mut self, scope: &Scope<'_>, expr: Handle<Expression>) -> Dep {
        let all = |this: &mut Self, es: &[Handle<Expression>]| {
            es.iter()
                .map(|e| this.dep(scope, *e))
                .max()
                .unwrap_or(Dep::Const)
        };
        match &scope.function.expressions[expr] {
            Expression::Literal(_)
            | Expression::Constant(_)
            | Expression::Override(_)
            | Expression::ZeroValue(_) => Dep::Const,
            Expression::Compose { components, .. } => all(self, components),
            Expression::Access { base, index } => all(self, &[*base, *index]),
            Expression::AccessIndex { base, .. } => self.dep(scope, *base),
            Expression::Splat { value, .. } => self.dep(scope, *value),
            Expression::Swizzle { vector, .. } => self.dep(scope, *vector),
            Expression::FunctionArgument(i) => scope.args[*i as usize],
            Expression::GlobalVariable(g) => match self.module.global_variables[*g].space {
                naga::AddressSpace::Uniform => Dep::Uniform,
                _ => Dep::Varying,
            },
            Expression::LocalVariable(l) => scope.locals[l.index()],
            Expression::Load { pointer } => self.dep(scope, *pointer),
            Expression::Unary { expr, .. } => self.dep(scope, *expr),
            Expression::Binary { left, right, .. } => all(self, &[*left, *right]),
            Expression::Select {
                condition,
                accept,
                reject,
            } => all(self, &[*condition, *accept, *reject]),
            Expression::Relational { argument, .. } => self.dep(scope, *argument),
            Expression::Math {
                arg,
                arg1,
                arg2,
                arg3,
                ..
            } => {
                let args: Vec<_> = [Some(*arg), *arg1, *arg2, *arg3]
                    .into_iter()
                    .flatten()
                    .collect();
                all(self, &args)
            }
            Expression::As { expr, .. } => self.dep(scope, *expr),
            Expression::CallResult(_) => match scope.calls.get(&expr) {
                Some((function, arguments)) => {
                    let args = arguments.iter().map(|a| self.dep(scope, *a)).collect();
                    self.call(*function, args)
                }
                None => Dep::Varying,
            },
            _ => Dep::Varying,
        }
    }
}

/// The blocks nested in `statement`.
fn inner_blocks(statement: &Statement) -> Vec<&Block> {
    match statement {
        Statement::Block(b) => vec![b],
        Statement::If { accept, reject, .. } => vec![accept, reject],
        Statement::Switch { cases, .. } => cases.iter().map(|c| &c.body).collect(),
        Statement::Loop {
            body, continuing, ..
        } => vec![body, continuing],
        _ => Vec::new(),
    }
}

fn collect_calls(block: &Block, calls: &mut Calls) {
    for statement in block.iter() {
        if let Statement::Call {
            function,
            arguments,
            result: Some(result),
        } = statement
        {
            calls.insert(*result, (*function, arguments.clone()));
        }
        for inner in inner_blocks(statement) {
            collect_calls(inner, calls);
        }
    }
}

/// The local variable a pointer expression points into, if any.
fn local_root(function: &Function, mut pointer: Handle<Expression>) -> Option<usize> {
    loop {
        match &function.expressions[pointer] {
            Expression::LocalVariable(l) => return Some(l.index()),
            Expression::Access { base, .. } | Expression::AccessIndex { base, .. } => {
                pointer = *base;
            }
            _ => return None,
        }
    }
}

/// The uniform-steered branches of every entry point of `source`.
fn uniform_steered(source: &str) -> Vec<String> {
    let module = naga::front::wgsl::parse_str(source).expect("the shader parses");
    let mut checker = Checker::new(&module);
    for entry in &module.entry_points {
        let args = vec![Dep::Varying; entry.function.arguments.len()];
        checker.function(&entry.function, args);
    }
    checker.found.sort();
    checker.found.dedup();
    checker.found
}

#[test]
fn no_branch_is_steered_by_the_uniform_alone() {
    for (name, source) in [
        ("scene", SCENE_WGSL),
        ("baseline", BASELINE_WGSL),
        ("blit", BLIT_WGSL),
        ("ui", UI_WGSL),
    ] {
        let found = uniform_steered(source);
        assert!(found.is_empty(), "{name}: {found:#?}");
    }
}

/// The checker finds what it is for: a branch on the uniform, directly, through a local,
/// through a helper's argument and as a loop's bound; and lets a pipeline constant, a
/// `select` and a per-vertex branch be.
#[test]
fn the_checker_finds_uniform_branches() {
    let source = "
        struct Frame { k: f32, n: u32 }
        @group(0) @binding(0) var<uniform> frame: Frame;
        override STRAIGHT: bool = false;
        fn helper(most: u32) -> u32 {
            if most <= 1u { return 1u; }
            return most;
        }
        fn pick(w: f32) -> f32 {
            if w > 0.0 { return 1.0; }
            return 0.0;
        }
        @vertex fn vs(@location(0) v: vec4<f32>) -> @builtin(position) vec4<f32> {
            var out = v;
            if frame.k > 0.0 { out.x = 1.0; }
            var k = frame.k;
            if k < 2.0 { out.y = 1.0; }
            let h = helper(frame.n);
            for (var i = 0u; i < frame.n; i++) { out.z += 1.0; }
            if STRAIGHT { out.w = 1.0; }
            out.x = select(out.x, 2.0, frame.k > 1.0);
            if v.w > frame.k { out.y = 2.0; }
            out.z += pick(v.x) + f32(helper(u32(v.y)) + h);
            return out;
        }
    ";
    let found = uniform_steered(source);
    let in_fn = |f: &str| {
        found
            .iter()
            .filter(|s| s.starts_with(&format!("{f}:")))
            .count()
    };
    // In `vs`: the direct branch, the local's, and the loop's bound; `helper` for frame.n.
    assert_eq!(in_fn("vs"), 3, "{found:#?}");
    assert_eq!(in_fn("helper"), 1, "{found:#?}");
    assert_eq!(in_fn("pick"), 0, "{found:#?}");
    assert_eq!(found.len(), 4, "{found:#?}");
}
