//! The architecture invariants of the README's code map, as tests over `src/` (as
//! rust-analyzer's `tidy` does), on the files' syntax trees (`tidy/imports.rs`), not their
//! text: each top-level module uses only what the one "may use" table [`RULES`] allows
//! (modules of the crate and external crates), no pure layer reaches IO or the GPU through
//! another module, the top-level modules form no import loop, every module has a `//!`
//! doc, and the app and ui files stay small. Each check is also run on made-up trees that
//! break it, so none of them can pass by finding nothing; a failure names each file, its
//! line and the import that breaks the rule.

mod imports;

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use imports::{Import, Target, imports};

/// The most lines a file under `src/app` or `src/ui` may have.
const MAX_APP_UI_LINES: usize = 450;

/// What one top-level module may use.
struct Rule {
    module: &'static str,
    /// Pure: no GPU, no toolkit, no IO, not even through another module.
    pure: bool,
    /// Modules of this crate.
    modules: &'static [&'static str],
    /// External crates, and `std::fs`, `std::net`, `std::process`.
    crates: &'static [&'static str],
}

/// The "may use" table, written once (the README's code map shows it).
const RULES: [Rule; 11] = [
    Rule {
        module: "math",
        pure: true,
        modules: &[],
        crates: &["glam", "serde", "thiserror"],
    },
    Rule {
        module: "mesh",
        pure: true,
        modules: &["math"],
        crates: &[
            "glam",
            "serde",
            "thiserror",
            "exmex",
            "num_complex",
            "rayon",
        ],
    },
    Rule {
        module: "scene",
        pure: true,
        modules: &["math", "mesh"],
        crates: &["glam", "serde", "serde_json", "thiserror"],
    },
    Rule {
        module: "control",
        pure: true,
        modules: &["math", "scene"],
        crates: &["glam", "serde", "thiserror"],
    },
    Rule {
        module: "anim",
        pure: true,
        modules: &["math", "scene"],
        crates: &["glam", "serde", "serde_json", "thiserror"],
    },
    Rule {
        module: "state",
        pure: true,
        modules: &["math", "mesh", "scene", "anim", "control"],
        crates: &["glam", "serde", "serde_json", "thiserror"],
    },
    Rule {
        module: "render",
        pure: false,
        modules: &["math", "mesh", "scene"],
        crates: &["wgpu", "bytemuck", "pollster", "glam", "thiserror", "log"],
    },
    Rule {
        module: "ui",
        pure: false,
        modules: &["math", "mesh", "scene", "anim", "control", "state"],
        crates: &["egui", "glam", "serde"],
    },
    Rule {
        module: "files",
        pure: false,
        modules: &["math", "mesh", "scene", "anim", "control", "render"],
        crates: &[
            "std::fs",
            "std::process",
            "std::os",
            "std::env",
            "anyhow",
            "image",
            "gltf",
            "stl_io",
            "gilrs",
            "serde",
            "serde_json",
            "signal_hook",
            "glam",
            "thiserror",
            "log",
        ],
    },
    Rule {
        module: "app",
        pure: false,
        modules: &[
            "math", "mesh", "scene", "anim", "control", "state", "render", "ui", "files",
        ],
        crates: &[
            "std::fs",
            "std::process",
            "std::env",
            "std::io::stdio",
            "anyhow",
            "eframe",
            "egui",
            "egui_wgpu",
            "wgpu",
            "glam",
            "serde",
            "serde_json",
            "log",
            "bytemuck",
            "thiserror",
        ],
    },
    Rule {
        module: "cli",
        pure: false,
        modules: &[
            "math", "mesh", "scene", "anim", "control", "state", "render", "files", "app",
        ],
        crates: &[
            "std::fs",
            "std::process",
            "std::env",
            "std::io::stdio",
            "anyhow",
            "clap",
            "serde",
            "serde_json",
            "indicatif",
            "glam",
            "wgpu",
            "bytemuck",
            "thiserror",
            "log",
            "pollster",
        ],
    },
];

/// What no pure layer may reach, directly or through another module: the GPU, the
/// window toolkits, and the file system, network, processes, environment and streams.
const IMPURE: [&str; 11] = [
    "wgpu",
    "egui",
    "eframe",
    "winit",
    "egui_wgpu",
    "std::fs",
    "std::net",
    "std::process",
    "std::os",
    "std::env",
    "std::io::stdio",
];

/// One source file: its path under `src/` (with `/`) and its text.
struct Source {
    path: String,
    text: String,
}

impl Source {
    /// The top-level module it belongs to (`app` for `app/keys.rs`), or `None` for the
    /// crate root files.
    fn module(&self) -> Option<&str> {
        let first = self.path.split('/').next()?;
        match first {
            "lib.rs" | "main.rs" => None,
            f => Some(f.trim_end_matches(".rs")),
        }
    }
}

fn sources() -> Vec<Source> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut out = Vec::new();
    let mut stack = vec![root.clone()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).expect("src/ is readable") {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let rel = path
                    .strip_prefix(&root)
                    .expect("under src")
                    .to_string_lossy()
                    .replace('\\', "/");
                let text = std::fs::read_to_string(&path).expect("readable");
                out.push(Source { path: rel, text });
            }
        }
    }
    out.sort_by(|a, b| a.path.cmp(&b.path));
    assert!(out.len() > 20, "found only {} source files", out.len());
    out
}

/// The crate's external dependencies, as code names them (`egui_wgpu`), from Cargo.toml.
fn crates() -> BTreeSet<String> {
    let toml = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml"))
        .expect("Cargo.toml");
    let mut out = BTreeSet::new();
    let mut in_deps = false;
    for line in toml.lines() {
        let l = line.trim();
        if let Some(section) = l.strip_prefix('[').and_then(|s| s.strip_suffix(']')) {
            // `[dependencies]`, `[target.'cfg(…)'.dependencies]`, `[dependencies.name]`.
            in_deps = section == "dependencies" || section.ends_with(".dependencies");
            if let Some(name) = section.strip_prefix("dependencies.") {
                out.insert(name.trim().replace('-', "_"));
            }
            continue;
        }
        if in_deps && let Some((name, _)) = l.split_once('=') {
            out.insert(name.trim().replace('-', "_"));
        }
    }
    for must in ["wgpu", "egui", "eframe", "gilrs", "clap", "image"] {
        assert!(
            out.contains(must),
            "{must} not found in Cargo.toml: {out:?}"
        );
    }
    out
}

fn src(path: &str, text: &str) -> Source {
    Source {
        path: path.into(),
        text: text.into(),
    }
}

/// Each file's imports, parsed.
fn parsed(
    files: &[Source],
    crates: &BTreeSet<String>,
) -> Vec<(String, Option<String>, Vec<Import>)> {
    files
        .iter()
        .map(|f| {
            let imports = imports(&f.path, &f.text, crates).unwrap_or_else(|e| panic!("{e}"));
            (f.path.clone(), f.module().map(str::to_owned), imports)
        })
        .collect()
}

// ------------------------------------------------------------------ the checks

/// Imports the table does not allow: "file:line: module may not use target".
fn forbidden(files: &[Source], crates: &BTreeSet<String>) -> Vec<String> {
    let mut out = Vec::new();
    for (path, module, imports) in parsed(files, crates) {
        let Some(module) = module else { continue };
        let Some(rule) = RULES.iter().find(|r| r.module == module) else {
            out.push(format!(
                "{path}: the module {module} has no row in the may-use table"
            ));
            continue;
        };
        for i in imports {
            let allowed = match &i.target {
                Target::Module(m) => *m == module || rule.modules.contains(&m.as_str()),
                Target::Crate(c) => rule.crates.contains(&c.as_str()),
            };
            if !allowed {
                out.push(format!(
                    "{path}:{}: {module} may not use {}",
                    i.line, i.target
                ));
            }
        }
    }
    out
}

/// Which top-level modules each one imports, and which impure crates each names directly
/// (with the first place it does).
type Graph = BTreeMap<String, BTreeSet<String>>;

fn graph(files: &[Source], crates: &BTreeSet<String>) -> (Graph, BTreeMap<String, String>) {
    let mut graph: Graph = BTreeMap::new();
    let mut impure: BTreeMap<String, String> = BTreeMap::new();
    for (path, module, imports) in parsed(files, crates) {
        let Some(module) = module else { continue };
        let deps = graph.entry(module.clone()).or_default();
        for i in imports {
            match i.target {
                Target::Module(m) if m != module => {
                    deps.insert(m);
                }
                Target::Crate(c) if IMPURE.contains(&c.as_str()) => {
                    impure
                        .entry(module.clone())
                        .or_insert_with(|| format!("{path}:{}: {c}", i.line));
                }
                _ => {}
            }
        }
    }
    (graph, impure)
}

/// Pure layers that reach the GPU, a toolkit or IO through other modules.
fn reaches_impurity(files: &[Source], crates: &BTreeSet<String>) -> Vec<String> {
    let (graph, impure) = graph(files, crates);
    let mut out = Vec::new();
    for rule in RULES.iter().filter(|r| r.pure) {
        // Breadth first, remembering the way.
        let mut way: BTreeMap<String, String> = BTreeMap::new();
        let mut queue = vec![rule.module.to_owned()];
        while let Some(m) = queue.pop() {
            for d in graph.get(&m).into_iter().flatten() {
                if d != rule.module && !way.contains_key(d) {
                    way.insert(d.clone(), m.clone());
                    queue.push(d.clone());
                }
            }
        }
        for reached in way.keys() {
            if let Some(place) = impure.get(reached) {
                let mut chain = vec![reached.clone()];
                while let Some(prev) = way.get(chain.last().expect("non-empty")) {
                    chain.push(prev.clone());
                    if prev == rule.module {
                        break;
                    }
                }
                chain.reverse();
                out.push(format!(
                    "{} reaches {} ({place}) through {}",
                    rule.module,
                    place.rsplit(": ").next().unwrap_or(""),
                    chain.join(" → ")
                ));
            }
        }
    }
    out
}

/// The first import loop among the top-level modules, as "a → b → … → a".
fn import_loop(graph: &Graph) -> Option<String> {
    fn visit(
        m: &str,
        graph: &Graph,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<String> {
        if let Some(at) = path.iter().position(|p| p == m) {
            let mut cycle = path[at..].to_vec();
            cycle.push(m.to_owned());
            return Some(cycle.join(" → "));
        }
        if done.contains(m) {
            return None;
        }
        path.push(m.to_owned());
        for d in graph.get(m).into_iter().flatten() {
            if let Some(c) = visit(d, graph, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(m.to_owned());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|m| visit(m, graph, &mut Vec::new(), &mut done))
}

/// Files whose first line is not a `//!` module doc.
fn undocumented(files: &[Source]) -> Vec<String> {
    files
        .iter()
        .filter(|f| {
            !f.text
                .lines()
                .find(|l| !l.trim().is_empty())
                .is_some_and(|l| l.starts_with("//!"))
        })
        .map(|f| f.path.clone())
        .collect()
}

/// `app` and `ui` files over [`MAX_APP_UI_LINES`].
fn oversized(files: &[Source]) -> Vec<String> {
    files
        .iter()
        .filter(|f| matches!(f.module(), Some("app" | "ui")))
        .filter(|f| f.text.lines().count() > MAX_APP_UI_LINES)
        .map(|f| format!("{}: {} lines", f.path, f.text.lines().count()))
        .collect()
}

// ------------------------------------------------------------------ the tree as it is

#[test]
fn every_module_uses_only_what_the_table_allows() {
    let bad = forbidden(&sources(), &crates());
    assert!(
        bad.is_empty(),
        "imports the may-use table forbids: {bad:#?}"
    );
}

#[test]
fn no_pure_layer_reaches_io_or_the_gpu_through_another() {
    let bad = reaches_impurity(&sources(), &crates());
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn the_top_level_modules_import_no_loop() {
    let (graph, _) = graph(&sources(), &crates());
    // The graph is not empty: the app uses the renderer, the ui uses the state.
    assert!(graph["app"].contains("render"), "{graph:?}");
    assert!(graph["ui"].contains("state"), "{graph:?}");
    assert_eq!(import_loop(&graph), None, "{graph:#?}");
}

#[test]
fn every_module_has_a_doc() {
    let bad = undocumented(&sources());
    assert!(bad.is_empty(), "no //! doc: {bad:?}");
}

#[test]
fn app_and_ui_files_stay_small() {
    let bad = oversized(&sources());
    assert!(
        bad.is_empty(),
        "over {MAX_APP_UI_LINES} lines (split by concept): {bad:?}"
    );
}

// ------------------------------------------------------------------ each check can fail

fn made_up_crates() -> BTreeSet<String> {
    [
        "wgpu",
        "egui",
        "egui_wgpu",
        "clap",
        "glam",
        "gilrs",
        "image",
    ]
    .map(str::to_owned)
    .into()
}

#[test]
fn the_checks_catch_made_up_breaks() {
    let tree = vec![
        // The three plants of the issue, and forms a text search missed.
        src("ui/panel.rs", "//! Doc.\nuse crate::{app, state};\n"),
        src("scene/x.rs", "//! Doc.\nuse std::{fs, path::Path};\n"),
        src("state/y.rs", "//! Doc.\nuse crate::render;\n"),
        src(
            "mesh/read.rs",
            "//! Doc.\nuse std::{\n    collections::BTreeMap,\n    fs::File,\n};\n// wgpu:: in a comment is fine\nfn f() { let _ = std::process::id(); }\n",
        ),
        src(
            "scene/derive.rs",
            "//! Doc.\n#[derive(Clone, clap::ValueEnum)]\nenum E { A }\n",
        ),
        src("control/pad.rs", "//! Doc.\nfn f(_: gilrs::Gilrs) {}\n"),
        src(
            "render/x.rs",
            "//! Doc.\nuse egui_wgpu::Renderer;\nfn f(_: egui::Ui) {}\n",
        ),
        src(
            "ui/files.rs",
            "//! Doc.\nfn f() { crate::files::save(); }\n",
        ),
        src(
            "app/mod.rs",
            "//! Doc.\nmod inner { use super::super::ui::panel; }\n",
        ),
        src(
            "files/mod.rs",
            "//! Doc.\nextern crate image;\nuse self::x::*;\n",
        ),
        src("state/mod.rs", "// no doc here\n"),
        // Inside macros and attributes, through an alias, and std's other IO.
        src(
            "math/m.rs",
            "//! Doc.\nfn f() { let _ = format!(\"{}\", crate::files::x()); println!(\"hi\"); }\n",
        ),
        src(
            "anim/a.rs",
            "//! Doc.\n#[cfg_attr(test, derive(clap::ValueEnum))]\nenum E { A }\nuse crate as c;\nfn g() { c::render::go(); }\n",
        ),
        src(
            "control/io.rs",
            "//! Doc.\nuse std::os::unix::net::UnixStream;\nfn h() { let _ = std::env::var(\"X\"); let _ = std::io::stdin(); }\nmacro_rules! m { () => { wgpu::Device } }\n",
        ),
        src("app/big.rs", &"//! Doc.\n".repeat(MAX_APP_UI_LINES + 1)),
    ];
    let crates = made_up_crates();
    assert_eq!(
        forbidden(&tree, &crates),
        [
            "ui/panel.rs:2: ui may not use crate::app",
            "scene/x.rs:2: scene may not use std::fs",
            "state/y.rs:2: state may not use crate::render",
            "mesh/read.rs:4: mesh may not use std::fs",
            "mesh/read.rs:7: mesh may not use std::process",
            "scene/derive.rs:2: scene may not use clap",
            "control/pad.rs:2: control may not use gilrs",
            "render/x.rs:2: render may not use egui_wgpu",
            "render/x.rs:3: render may not use egui",
            "ui/files.rs:2: ui may not use crate::files",
            "math/m.rs:2: math may not use crate::files",
            "math/m.rs:2: math may not use std::io::stdio",
            "anim/a.rs:2: anim may not use clap",
            "anim/a.rs:5: anim may not use crate::render",
            "control/io.rs:2: control may not use std::os",
            "control/io.rs:3: control may not use std::env",
            "control/io.rs:3: control may not use std::io::stdio",
            "control/io.rs:4: control may not use wgpu",
        ]
    );
    // The file's own module (`self::x`) and a crate it may use (image in files) pass.
    let (g, _) = graph(&tree, &crates);
    assert_eq!(import_loop(&g).as_deref(), Some("app → ui → app"), "{g:?}");
    assert_eq!(undocumented(&tree), ["state/mod.rs"]);
    assert_eq!(oversized(&tree).len(), 1);
    // Reaching IO round another module: state → files, anim → render, control → render.
    let around = vec![
        src("state/a.rs", "use crate::files::save;"),
        src("anim/a.rs", "use crate::render::Gpu;"),
        src("control/a.rs", "fn f() { crate::render::go(); }"),
        src("files/a.rs", "use std::fs;"),
        src("render/a.rs", "use wgpu::Device;"),
    ];
    assert_eq!(
        reaches_impurity(&around, &crates),
        [
            "control reaches wgpu (render/a.rs:1: wgpu) through control → render",
            "anim reaches wgpu (render/a.rs:1: wgpu) through anim → render",
            "state reaches std::fs (files/a.rs:1: std::fs) through state → files",
        ]
    );
    // A loop round three modules is found too, and a tree without one has none.
    let three = vec![
        src("a/mod.rs", "use crate::b::X;"),
        src("b/mod.rs", "use crate::c::X;"),
        src("c/mod.rs", "use crate::a::X;"),
    ];
    assert_eq!(
        import_loop(&graph(&three, &crates).0).as_deref(),
        Some("a → b → c → a")
    );
    let line = vec![
        src("a/mod.rs", "use crate::b::X;"),
        src("b/mod.rs", "use crate::c::X;"),
        src("c/mod.rs", ""),
    ];
    assert_eq!(import_loop(&graph(&line, &crates).0), None);
}
