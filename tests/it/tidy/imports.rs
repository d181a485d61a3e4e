//! What a source file names, read from its syntax tree with `syn`: every `use` tree
//! (grouped, nested, renamed, globbed, over several lines, through `self` and `super`),
//! every `extern crate`, and every path written inline (`std::fs::read(…)`,
//! `crate::files::save(…)`), also inside macro calls, `macro_rules!` bodies and attributes
//! (`cfg_attr(…, derive(clap::ValueEnum))`), whose tokens syn leaves unparsed, and through
//! aliases (`use crate as c;`), each resolved to a top-level module of the crate or to an
//! external crate.

use std::collections::BTreeSet;

use syn::visit::Visit;

/// What one name leads to.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Target {
    /// A top-level module of this crate (`files` for `crate::files::x`).
    Module(String),
    /// An external crate (`wgpu`), or a part of std that does IO (`std::fs`,
    /// `std::net`, `std::process`), named as written.
    Crate(String),
}

impl std::fmt::Display for Target {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Module(m) => write!(f, "crate::{m}"),
            Self::Crate(c) => write!(f, "{c}"),
        }
    }
}

/// One name a file uses: where (1-based line) and what it leads to.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Import {
    /// The line it is written on.
    pub line: usize,
    /// What it reaches.
    pub target: Target,
}

/// The parts of std that reach the file system, the network, other processes or the
/// environment (`std::os` holds Unix sockets and file types).
const STD_IO: [&str; 5] = ["fs", "net", "process", "os", "env"];

/// std's standard streams: `std::io::stdin()` and the like are IO, `std::io::Write` is not.
const STD_STREAMS: [&str; 6] = ["stdin", "stdout", "stderr", "Stdin", "Stdout", "Stderr"];

/// Resolves paths as the file's module sees them.
struct Resolver<'a> {
    /// The module path of the file (`["app", "keys"]` for `app/keys.rs`), then the inline
    /// modules being visited.
    module: Vec<String>,
    /// External crates the crate depends on (`egui_wgpu`, not `egui-wgpu`).
    crates: &'a BTreeSet<String>,
    /// Names bound to a path by `use … as name` (`c` for `use crate as c`).
    aliases: std::collections::BTreeMap<String, Vec<String>>,
    out: BTreeSet<Import>,
}

impl Resolver<'_> {
    /// The target of a path given as segments, written on `line`.
    fn resolve(&mut self, segments: &[String], line: usize) {
        let Some(first) = segments.first() else {
            return;
        };
        if let Some(target) = self.aliases.get(first) {
            let expanded: Vec<String> = target.iter().chain(&segments[1..]).cloned().collect();
            if expanded.first() != segments.first() {
                self.resolve(&expanded, line);
            }
            return;
        }
        let absolute: Vec<String> = match first.as_str() {
            "crate" => segments[1..].to_vec(),
            "self" => self.module.iter().chain(&segments[1..]).cloned().collect(),
            "super" => {
                let ups = segments.iter().take_while(|s| *s == "super").count();
                let keep = self.module.len().saturating_sub(ups);
                self.module[..keep]
                    .iter()
                    .chain(&segments[ups..])
                    .cloned()
                    .collect()
            }
            "std" | "core" | "alloc" => {
                let part = segments.get(1).map(String::as_str);
                let streams = part == Some("io")
                    && segments
                        .get(2)
                        .is_some_and(|s| STD_STREAMS.contains(&s.as_str()));
                let target = match part {
                    Some(p) if STD_IO.contains(&p) => Some(format!("std::{p}")),
                    _ if streams => Some("std::io::stdio".to_owned()),
                    _ => None,
                };
                if let Some(t) = target {
                    self.out.insert(Import {
                        line,
                        target: Target::Crate(t),
                    });
                }
                return;
            }
            c if self.crates.contains(c) => {
                self.out.insert(Import {
                    line,
                    target: Target::Crate(c.to_owned()),
                });
                return;
            }
            _ => return,
        };
        if let Some(top) = absolute.first() {
            self.out.insert(Import {
                line,
                target: Target::Module(top.clone()),
            });
        }
    }

    /// Every path a `use` tree spells, with its prefix.
    fn use_tree(&mut self, tree: &syn::UseTree, prefix: &mut Vec<String>, line: usize) {
        match tree {
            syn::UseTree::Path(p) => {
                prefix.push(p.ident.to_string());
                self.use_tree(&p.tree, prefix, line);
                prefix.pop();
            }
            syn::UseTree::Name(n) => {
                let name = n.ident.to_string();
                if name == "self" {
                    self.resolve(prefix, line);
                } else {
                    prefix.push(name);
                    self.resolve(prefix, line);
                    prefix.pop();
                }
            }
            syn::UseTree::Rename(r) => {
                prefix.push(r.ident.to_string());
                self.resolve(prefix, line);
                // Paths through the new name resolve as through the old.
                self.aliases.insert(r.rename.to_string(), prefix.clone());
                prefix.pop();
            }
            syn::UseTree::Glob(_) => self.resolve(prefix, line),
            syn::UseTree::Group(g) => {
                for t in &g.items {
                    // A group's items are on their own lines when it spans several.
                    let line = first_line(t).unwrap_or(line);
                    self.use_tree(t, prefix, line);
                }
            }
        }
    }
}

/// The line a use tree starts on.
fn first_line(tree: &syn::UseTree) -> Option<usize> {
    use syn::spanned::Spanned;
    Some(tree.span().start().line)
}

impl Resolver<'_> {
    /// Every path spelled in raw tokens (a macro's arguments, an attribute): runs of
    /// `ident :: ident …`, also inside groups.
    fn tokens(&mut self, tokens: proc_macro2::TokenStream) {
        use proc_macro2::TokenTree;
        let mut run: Vec<String> = Vec::new();
        let mut line = 0;
        let mut colons = 0;
        let flush = |run: &mut Vec<String>, line: usize, me: &mut Self| {
            if run.len() > 1 {
                me.resolve(run, line);
            }
            run.clear();
        };
        for t in tokens {
            match t {
                TokenTree::Ident(i) => {
                    if run.is_empty() || colons == 2 {
                        if run.is_empty() {
                            line = i.span().start().line;
                        }
                        run.push(i.to_string());
                    } else {
                        flush(&mut run, line, self);
                        line = i.span().start().line;
                        run.push(i.to_string());
                    }
                    colons = 0;
                }
                TokenTree::Punct(p) if p.as_char() == ':' && !run.is_empty() && colons < 2 => {
                    colons += 1;
                }
                TokenTree::Group(g) => {
                    flush(&mut run, line, self);
                    colons = 0;
                    self.tokens(g.stream());
                }
                _ => {
                    flush(&mut run, line, self);
                    colons = 0;
                }
            }
        }
        flush(&mut run, line, self);
    }
}

impl<'ast> Visit<'ast> for Resolver<'_> {
    fn visit_macro(&mut self, m: &'ast syn::Macro) {
        use syn::spanned::Spanned;
        // The printing macros write to the standard streams.
        let printing = ["print", "println", "eprint", "eprintln", "dbg"];
        if printing.iter().any(|p| m.path.is_ident(p)) {
            self.out.insert(Import {
                line: m.path.span().start().line,
                target: Target::Crate("std::io::stdio".to_owned()),
            });
        }
        self.tokens(m.tokens.clone());
        syn::visit::visit_macro(self, m);
    }

    fn visit_item_use(&mut self, u: &'ast syn::ItemUse) {
        use syn::spanned::Spanned;
        let line = u.span().start().line;
        // `use ::wgpu::…` names the crate as `use wgpu::…` does.
        self.use_tree(&u.tree, &mut Vec::new(), line);
    }

    fn visit_item_extern_crate(&mut self, e: &'ast syn::ItemExternCrate) {
        use syn::spanned::Spanned;
        let name = e.ident.to_string();
        let line = e.span().start().line;
        self.resolve(&[name], line);
    }

    fn visit_item_mod(&mut self, m: &'ast syn::ItemMod) {
        self.module.push(m.ident.to_string());
        syn::visit::visit_item_mod(self, m);
        self.module.pop();
    }

    fn visit_attribute(&mut self, a: &'ast syn::Attribute) {
        use syn::spanned::Spanned;
        // A derive's paths (`#[derive(clap::ValueEnum)]`) are tokens to syn: read them.
        if !a.path().is_ident("derive") && !a.path().is_ident("doc") {
            // `cfg_attr(…, derive(clap::ValueEnum))`, `arg(value_parser = x::y)`: tokens.
            if let syn::Meta::List(list) = &a.meta {
                self.tokens(list.tokens.clone());
            }
        }
        if a.path().is_ident("derive") {
            let line = a.span().start().line;
            let mut paths = Vec::new();
            let _ = a.parse_nested_meta(|meta| {
                paths.push(
                    meta.path
                        .segments
                        .iter()
                        .map(|s| s.ident.to_string())
                        .collect(),
                );
                Ok(())
            });
            for p in paths {
                let p: Vec<String> = p;
                if p.len() > 1 {
                    self.resolve(&p, line);
                }
            }
        }
        syn::visit::visit_attribute(self, a);
    }

    fn visit_path(&mut self, p: &'ast syn::Path) {
        use syn::spanned::Spanned;
        if p.segments.len() > 1 {
            let segments: Vec<String> = p.segments.iter().map(|s| s.ident.to_string()).collect();
            self.resolve(&segments, p.span().start().line);
        }
        syn::visit::visit_path(self, p);
    }
}

/// The module path of a file under `src/` (`app/keys.rs` → `["app", "keys"]`,
/// `app/mod.rs` → `["app"]`, `lib.rs` → `[]`).
#[must_use]
pub fn module_path(file: &str) -> Vec<String> {
    let stem = file.trim_end_matches(".rs");
    let mut parts: Vec<String> = stem.split('/').map(str::to_owned).collect();
    if parts
        .last()
        .is_some_and(|p| p == "mod" || p == "lib" || p == "main")
    {
        parts.pop();
    }
    parts
}

/// Everything `text` (the file `file` under `src/`) names, or the parse error.
pub fn imports(file: &str, text: &str, crates: &BTreeSet<String>) -> Result<Vec<Import>, String> {
    let ast = syn::parse_file(text).map_err(|e| format!("{file}: does not parse: {e}"))?;
    let mut r = Resolver {
        module: module_path(file),
        crates,
        aliases: std::collections::BTreeMap::new(),
        out: BTreeSet::new(),
    };
    r.visit_file(&ast);
    Ok(r.out.into_iter().collect())
}
