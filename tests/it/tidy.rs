//! The architecture invariants of the README's code map, as tests over `src/` (as
//! rust-analyzer's `tidy` does): pure layers stay pure, `ui` stays off wgpu and the app, the
//! top-level modules form no import loop, every module has a `//!` doc, and the app and ui
//! files stay small. Each check is also run on a made-up tree that breaks it, so none of
//! them can pass by finding nothing.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The most lines a file under `src/app` or `src/ui` may have.
const MAX_APP_UI_LINES: usize = 450;

/// Layers that hold no toolkit, GPU or IO: they compute, and fail only with errors.
const PURE: [&str; 6] = ["math", "mesh", "control", "anim", "scene", "state"];

/// What a pure layer may not name: the GPU, the window toolkits, and the file system,
/// network and processes.
const IMPURE: [&str; 10] = [
    "wgpu::",
    "egui::",
    "eframe::",
    "winit::",
    "egui_wgpu::",
    "std::fs",
    "File::",
    "std::net",
    "std::process",
    "OpenOptions",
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

    /// Its lines that are code, not comments.
    fn code_lines(&self) -> impl Iterator<Item = (usize, &str)> {
        self.text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim_start().starts_with("//"))
            .map(|(i, l)| (i + 1, l))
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

fn src(path: &str, text: &str) -> Source {
    Source {
        path: path.into(),
        text: text.into(),
    }
}

// ------------------------------------------------------------------ the checks

/// Pure layers naming the GPU, a toolkit or IO: "file:line: what".
fn impure_uses(files: &[Source]) -> Vec<String> {
    let mut out = Vec::new();
    for f in files {
        if !f.module().is_some_and(|m| PURE.contains(&m)) {
            continue;
        }
        for (n, line) in f.code_lines() {
            for bad in IMPURE {
                if line.contains(bad) {
                    out.push(format!("{}:{n}: {bad}", f.path));
                }
            }
        }
    }
    out
}

/// `ui` naming wgpu, the file system or the app; `render` naming egui.
fn layer_breaks(files: &[Source]) -> Vec<String> {
    let mut out = Vec::new();
    for f in files {
        let banned: &[&str] = match f.module() {
            Some("ui") => &["wgpu::", "egui_wgpu::", "crate::app", "std::fs"],
            Some("render") => &["egui::", "eframe::", "crate::ui", "crate::app"],
            _ => continue,
        };
        for (n, line) in f.code_lines() {
            for bad in banned {
                if line.contains(bad) {
                    out.push(format!("{}:{n}: {bad}", f.path));
                }
            }
        }
    }
    out
}

/// Which top-level modules each one imports (`crate::other`).
fn module_graph(files: &[Source]) -> BTreeMap<String, BTreeSet<String>> {
    let modules: BTreeSet<String> = files
        .iter()
        .filter_map(|f| f.module().map(str::to_owned))
        .collect();
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let Some(m) = f.module() else { continue };
        let deps = graph.entry(m.to_owned()).or_default();
        for (_, line) in f.code_lines() {
            for (i, _) in line.match_indices("crate::") {
                let rest = &line[i + "crate::".len()..];
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                if name != m && modules.contains(&name) {
                    deps.insert(name);
                }
            }
        }
    }
    graph
}

/// The first import loop among the top-level modules, as "a → b → … → a".
fn import_loop(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<String> {
    fn visit(
        m: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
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
fn pure_layers_use_no_gpu_toolkit_or_io() {
    let bad = impure_uses(&sources());
    assert!(bad.is_empty(), "pure layers that are not: {bad:#?}");
}

#[test]
fn ui_stays_off_wgpu_files_and_the_app_and_render_off_egui() {
    let bad = layer_breaks(&sources());
    assert!(bad.is_empty(), "layer breaks: {bad:#?}");
}

#[test]
fn the_top_level_modules_import_no_loop() {
    let graph = module_graph(&sources());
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

#[test]
fn the_checks_catch_made_up_breaks() {
    let tree = vec![
        src(
            "mesh/read.rs",
            "//! Doc.\nuse std::fs;\n// wgpu:: in a comment is fine\n",
        ),
        src("ui/panel.rs", "//! Doc.\nuse crate::app::ViewerApp;\n"),
        src("render/x.rs", "//! Doc.\nfn f(_: egui::Ui) {}\n"),
        src("app/mod.rs", "//! Doc.\nuse crate::ui::panel;\n"),
        src("state/mod.rs", "no doc here\n"),
        src("app/big.rs", &"//! Doc.\n".repeat(MAX_APP_UI_LINES + 1)),
    ];
    assert_eq!(impure_uses(&tree), ["mesh/read.rs:2: std::fs"]);
    assert_eq!(
        layer_breaks(&tree),
        ["ui/panel.rs:2: crate::app", "render/x.rs:2: egui::"]
    );
    let graph = module_graph(&tree);
    assert_eq!(
        import_loop(&graph).as_deref(),
        Some("app → ui → app"),
        "{graph:?}"
    );
    assert_eq!(undocumented(&tree), ["state/mod.rs"]);
    assert_eq!(oversized(&tree).len(), 1);
    // A loop round three modules is found too, and a tree without one has none.
    let three = vec![
        src("a/mod.rs", "use crate::b::X;"),
        src("b/mod.rs", "use crate::c::X;"),
        src("c/mod.rs", "use crate::a::X;"),
    ];
    assert_eq!(
        import_loop(&module_graph(&three)).as_deref(),
        Some("a → b → c → a")
    );
    let line = vec![
        src("a/mod.rs", "use crate::b::X;"),
        src("b/mod.rs", "use crate::c::X;"),
        src("c/mod.rs", ""),
    ];
    assert_eq!(import_loop(&module_graph(&line)), None);
}
